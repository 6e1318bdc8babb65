"""The optional C speed-up of the stream parser, when it was built.

``pip install`` compiles ``_dxlcli_speedups`` (from ``_speedups.c``) where a C
compiler is present; without one, or with ``DXLCLI_PURE_PYTHON=1`` set, the
parser runs in pure Python and gives the same events. ``take_frames`` is
None then. The module is top-level, not inside the package, so that a source
checkout on ``sys.path`` (tests, ``python -m dxlcli``) still finds the
installed build. Imports only the stdlib.
"""

from __future__ import annotations

import os
from typing import Callable, Optional

API_VERSION = 1  # must match _speedups.c: an older build is ignored, not trusted
PURE_ENV = "DXLCLI_PURE_PYTHON"

take_frames: Optional[Callable[..., int]] = None
why_not: str = ""


def load(frame: type, instruction: type, status: type, unstuff: Callable[[bytes], bytes]) -> None:
    """Called once by ``parser``, with the classes the events are built from."""
    global take_frames, why_not
    take_frames = None
    if os.environ.get(PURE_ENV, "") not in ("", "0"):
        why_not = f"disabled by {PURE_ENV}"
        return
    try:
        import _dxlcli_speedups as speedups
    except ImportError:
        why_not = "not built: no C compiler at install time"
        return
    if getattr(speedups, "API_VERSION", None) != API_VERSION:
        why_not = f"built for another dxlcli (API {getattr(speedups, 'API_VERSION', '?')}, need {API_VERSION}): reinstall"
        return
    speedups.configure(frame, instruction, status, unstuff)
    take_frames = speedups.take_frames


def status() -> str:
    """One line for ``dxl doctor`` and the docs: whether the C parser is in use."""
    return "C speed-up in use" if take_frames is not None else f"pure Python ({why_not})"
