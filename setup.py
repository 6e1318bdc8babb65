"""Only the optional C speed-ups live here; everything else is in pyproject.toml.

Each extension gets SOURCE_HASH, the hash of its own C sources (the function
is dxlcli.protocol.accel.source_hash, loaded from its file so that one
definition serves the build and the check at run time). A build whose hash
does not match the sources beside the installed code is not used.

``optional=True``: with no C compiler (or no Python headers) the build says
so and goes on, and dxlcli runs its pure-Python paths (same results, slower).
"""

import importlib.util
from pathlib import Path

from setuptools import Extension, setup

ROOT = Path(__file__).resolve().parent


def _source_hash(sources):
    spec = importlib.util.spec_from_file_location("_dxlcli_accel_for_build", ROOT / "dxlcli" / "protocol" / "accel.py")
    accel = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(accel)
    return accel.source_hash([ROOT / source for source in sources])


def speedup(name, sources):
    return Extension(name, sources, define_macros=[("SOURCE_HASH", '"%s"' % _source_hash(sources))], optional=True)


setup(
    ext_modules=[
        speedup("_dxlcli_speedups", ["dxlcli/protocol/_speedups.c"]),
        speedup("_dxlcli_entry_json", ["dxlcli/ops/_entry_json.c"]),
    ]
)
