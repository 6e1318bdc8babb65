"""Start-up stays light: --help of the root and of `table`/`models` imports no yaml, rich or serial.

Each check runs in a fresh interpreter, since this test process has long
imported all three.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
HEAVY = ("yaml", "rich", "serial")
PROBE = """
import json, sys
from dxlcli.cli import cli
code = cli(json.loads(sys.argv[1]), standalone_mode=False)
print(json.dumps({"code": code, "loaded": [m for m in %r if m in sys.modules]}))
""" % (HEAVY,)


@pytest.mark.parametrize("argv", [["--help"], ["table", "--help"], ["models", "--help"]], ids=" ".join)
def test_help_imports_nothing_heavy(argv):
    env = {k: v for k, v in os.environ.items() if k != "DXL_MODELS_PATH"}
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    done = subprocess.run(
        [sys.executable, "-c", PROBE, json.dumps(argv)], cwd=REPO, env=env, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    *help_lines, last = done.stdout.strip().splitlines()
    assert any(line.startswith("Usage: ") for line in help_lines)
    assert json.loads(last) == {"code": 0, "loaded": []}
