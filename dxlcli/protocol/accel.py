"""The optional C speed-ups, when they were built and match these sources.

``pip install`` compiles two top-level modules where a C compiler is
present: ``_dxlcli_speedups`` (the stream parser's, from ``_speedups.c``
here, with --summary's counting and the output templates' filling) and
``_dxlcli_entry_json`` (the entry JSON writer's, from
``ops/_entry_json.c``, loaded by ``dxlcli.ops.entry_json``). Without one,
or with ``DXLCLI_PURE_PYTHON=1`` set, the pure-Python paths run and give the
same results. They are top-level, not inside the package, so that a source
checkout on ``sys.path`` (tests, ``python -m dxlcli``) still finds the
installed build.

A build is trusted only when it carries the hash of the very C sources next
to this code (``setup.py`` bakes ``SOURCE_HASH`` in, computed by
``source_hash`` below): an old build beside edited sources is not used, and
``why_not`` says to reinstall. Imports only the stdlib.
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path
from types import ModuleType
from typing import Any, Callable, Optional, Sequence, Tuple

PURE_ENV = "DXLCLI_PURE_PYTHON"
PARSER_MODULE = "_dxlcli_speedups"
PARSER_SOURCES = (Path(__file__).with_name("_speedups.c"),)

take_frames: Optional[Callable[..., int]] = None
count_frames: Optional[Callable[..., int]] = None  # --summary's counting in C (capture.counting); None with take_frames
configure_counting: Optional[Callable[..., None]] = None
fill_template: Optional[Callable[..., str]] = None  # a template's filling in C (capture.shapes); None with take_frames
why_not: str = ""
# the entry points above, which load() sets together (tests and benches switch them off together for pure Python)
ENTRY_POINTS = ("take_frames", "count_frames", "configure_counting", "fill_template")
_loaded = False  # load() ran: the parser was imported (it calls load)


def _sha256() -> Any:
    """A SHA-256 object; the interpreter's own module first: hashlib starts OpenSSL, 6 ms of every command's start."""
    try:
        from _sha2 import sha256  # Python 3.12+
    except ImportError:
        try:
            from _sha256 import sha256  # Python 3.9-3.11
        except ImportError:
            from hashlib import sha256
    return sha256()


def source_hash(sources: Sequence[Path]) -> str:
    """SHA-256 over each source's file name and bytes, in order (setup.py bakes the same in)."""
    digest = _sha256()
    for path in sources:
        digest.update(Path(path).name.encode() + b"\0")
        digest.update(Path(path).read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def built(module_name: str, sources: Sequence[Path]) -> Tuple[Optional[ModuleType], str]:
    """The built module when it may be used, else None and the reason why not."""
    if os.environ.get(PURE_ENV, "") not in ("", "0"):
        return None, f"disabled by {PURE_ENV}"
    try:
        module = importlib.import_module(module_name)
    except ImportError:
        return None, "not built: no C compiler at install time"
    try:
        expected = source_hash(sources)
    except OSError:
        return None, "its C sources are not installed beside dxlcli, so the build cannot be checked: reinstall"
    if getattr(module, "SOURCE_HASH", None) != expected:
        return None, f"stale build ({module.__name__} was built from other C sources): reinstall dxlcli"
    return module, ""


def load(frame: type, instruction: type, status: type, unstuff: Callable[[bytes], bytes]) -> None:
    """Called once by ``parser``, with the classes the events are built from."""
    global why_not, _loaded
    points = globals()
    for name in ENTRY_POINTS:
        points[name] = None
    _loaded = True
    speedups, why_not = built(PARSER_MODULE, PARSER_SOURCES)
    if speedups is None:
        return
    speedups.configure(frame, instruction, status, unstuff)
    for name in ENTRY_POINTS:
        points[name] = getattr(speedups, name)


def status() -> str:
    """One line for the docs and bug reports: whether the parser's C speed-up is in use."""
    if not _loaded:  # the parser loads the speed-up when it is first imported
        importlib.import_module("dxlcli.protocol.parser")
    return "C speed-up in use" if take_frames is not None else f"pure Python ({why_not})"
