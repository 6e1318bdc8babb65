"""What every fuzz test asserts: the contract held, or the failure is a bug already reported."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any, Callable

from tests.fuzz import contracts

LIMIT_S = 2.0  # an example that runs longer is a hang


def assert_holds(target: str, check: Callable[..., str], *args: Any) -> str:
    """Run one example; fail on a crash, violation or hang that ``contracts.KNOWN`` does not list."""
    outcome = contracts.run_one(target, check, *args, limit_s=LIMIT_S)
    if outcome.kind in ("ok", "rejected") or outcome.known:
        return outcome.kind
    raise AssertionError(f"{target}: {outcome.kind} {outcome.signature}: {outcome.message} (input: {args!r})"[:2000])


def code_state() -> str:
    """The commit under test and how many tracked files differ from it (read-only git), for bench headers."""
    root = str(Path(__file__).resolve().parents[2])
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=10).stdout.splitlines()
    except (OSError, subprocess.SubprocessError):
        return "unknown (no git)"
    return f"commit {head or '?'}" + (f" + {len(dirty)} modified files" if dirty else "")
