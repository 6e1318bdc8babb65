"""Helpers for tests that run `dxl sim serve` (and friends) as subprocesses."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Dict

REPO = Path(__file__).resolve().parents[2]


def child_env() -> Dict[str, str]:
    """The environment for a `python -m dxlcli` child: this checkout first on its path."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def stop(process: subprocess.Popen) -> None:
    """Terminate ``process`` (SIGTERM, then SIGKILL after 5 s) and reap it."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
