"""The optional C speed-ups, when they were built: the stream parser's and the entry JSON writer's.

``pip install`` compiles ``_dxlcli_speedups`` (from ``_speedups.c`` and
``ops/_entry_json.c``) where a C compiler is present; without one, or with
``DXLCLI_PURE_PYTHON=1`` set, the parser runs in pure Python and gives the
same events, and entries are written by json. ``take_frames`` and
``compact_json`` are None then. The module is top-level, not inside the
package, so that a source checkout on ``sys.path`` (tests, ``python -m
dxlcli``) still finds the installed build. Imports only the stdlib.
"""

from __future__ import annotations

import os
from types import ModuleType
from typing import Callable, Optional

API_VERSION = 2  # must match _speedups.c: an older build is ignored, not trusted
PURE_ENV = "DXLCLI_PURE_PYTHON"

take_frames: Optional[Callable[..., int]] = None
compact_json: Optional[Callable[[object, Callable, Callable], str]] = None
why_not: str = ""


def _module() -> Optional[ModuleType]:
    """The built module when it may be used, else None (``why_not`` says why)."""
    global why_not
    if os.environ.get(PURE_ENV, "") not in ("", "0"):
        why_not = f"disabled by {PURE_ENV}"
        return None
    try:
        import _dxlcli_speedups as speedups
    except ImportError:
        why_not = "not built: no C compiler at install time"
        return None
    if getattr(speedups, "API_VERSION", None) != API_VERSION:
        why_not = f"built for another dxlcli (API {getattr(speedups, 'API_VERSION', '?')}, need {API_VERSION}): reinstall"
        return None
    return speedups


def load(frame: type, instruction: type, status: type, unstuff: Callable[[bytes], bytes]) -> None:
    """Called once by ``parser``, with the classes the events are built from."""
    global take_frames, compact_json
    take_frames = compact_json = None
    speedups = _module()
    if speedups is None:
        return
    speedups.configure(frame, instruction, status, unstuff)
    take_frames = speedups.take_frames
    compact_json = speedups.compact_json


def status() -> str:
    """One line for ``dxl doctor`` and the docs: whether the C speed-ups are in use."""
    return "C speed-up in use" if take_frames is not None else f"pure Python ({why_not})"
