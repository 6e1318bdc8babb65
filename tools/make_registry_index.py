"""Rewrite dxlcli/registry/models/index.json from the data files (a test keeps it in sync).

    python tools/make_registry_index.py
"""

import json

from dxlcli.registry.loader import INDEX_FILE, build_index, load_all


def index_text() -> str:
    return json.dumps(build_index(load_all([], use_index=False)), indent=1) + "\n"


if __name__ == "__main__":
    INDEX_FILE.write_text(index_text())
