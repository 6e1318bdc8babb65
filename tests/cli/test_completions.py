"""Shell completion: the shipped scripts match click's, and words complete from the registry."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import make_completions  # noqa: E402


@pytest.mark.parametrize("shell", ["bash", "zsh", "fish"])
def test_shipped_script_is_what_click_generates(shell):
    shipped = (ROOT / "completions" / f"dxl.{shell}").read_text()
    made_with = shipped.splitlines()[0].rsplit(" ", 1)[-1]
    if made_with.split(".")[:2] != make_completions.click_version().split(".")[:2]:
        pytest.skip(f"shipped scripts come from click {made_with}; this is click {make_completions.click_version()}")
    assert shipped == make_completions.source(shell), "run: python tools/make_completions.py"


def complete(words, cword=None):
    """What bash completion offers for ``dxl WORDS``, by running the real entry point."""
    env = dict(os.environ, _DXL_COMPLETE="bash_complete", COMP_WORDS=" ".join(["dxl"] + words), COMP_CWORD=str(cword if cword is not None else len(words)))
    out = subprocess.run([sys.executable, "-m", "dxlcli"], env=env, capture_output=True, text=True, timeout=30)
    return [line.split(",", 1)[1] for line in out.stdout.splitlines() if "," in line]


def test_commands_complete():
    assert "scan" in complete(["sc"]) and "set-id" not in complete(["sc"])


def test_item_names_complete_from_the_registry():
    offered = complete(["read", "1", "Goal"])
    assert "Goal Position" in offered and "Goal Velocity" in offered


def test_model_names_complete():
    assert "XM430-W350" in complete(["table", "xm430-w3"])


def test_ports_complete_with_the_simulator():
    assert "sim://" in complete(["scan", "--port", "si"])
