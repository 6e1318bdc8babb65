"""Rewrite dxlcli/registry/models/index.json and each data file's parsed twin (NAME.parsed.json).

    python tools/make_registry_index.py

Both are derived from the YAML data files, which stay the truth; a test
(tests/registry/test_structure.py) fails when either is out of date.
"""

import json
from pathlib import Path
from typing import Dict

from dxlcli.registry.loader import (
    INDEX_FILE, MODELS_DIR, _safe_load, build_index, load_all, parsed_twin, source_sha256, to_json_document,
)


def index_text() -> str:
    return json.dumps(build_index(load_all([], use_index=False)), indent=1) + "\n"


def twin_texts() -> Dict[Path, str]:
    """Each packaged data file's twin: the SHA-256 of its YAML text and the parsed document."""
    texts = {}
    for path in sorted(MODELS_DIR.glob("*.yaml")):
        text = path.read_text(encoding="utf-8")
        twin = {"source": path.name, "source_sha256": source_sha256(text), "document": to_json_document(_safe_load(text))}
        texts[parsed_twin(path)] = json.dumps(twin, separators=(",", ":"), ensure_ascii=False) + "\n"
    return texts


if __name__ == "__main__":
    INDEX_FILE.write_text(index_text())
    for twin, text in twin_texts().items():
        twin.write_text(text, encoding="utf-8")
