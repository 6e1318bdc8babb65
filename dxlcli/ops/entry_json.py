"""An entry as compact JSON: the text of ``json.dumps(entry, separators=(",", ":"))``, faster when built.

json's encoder takes about 6 us an entry, longer than building a reply's
entry: it is general (any mapping, ``default=``, indenting) and pays for
that on every call. The optional C speed-up (``_dxlcli_entry_json``, built
from ``_entry_json.c`` here; see ``dxlcli.protocol.accel`` for when a build
is trusted) writes the few types an entry holds and hands anything else to
json itself, so the text is json's whichever way it was written
(tests/ops/test_entry_json.py compares them). Without the build, this is json.
"""

from __future__ import annotations

from json.encoder import JSONEncoder, encode_basestring_ascii
from pathlib import Path
from typing import Any, Callable, Optional

from dxlcli.protocol import accel

WRITER_MODULE = "_dxlcli_entry_json"
WRITER_SOURCES = (Path(__file__).with_name("_entry_json.c"),)

_json: Callable[[Any], str] = JSONEncoder(separators=(",", ":")).encode

_writer, why_not = accel.built(WRITER_MODULE, WRITER_SOURCES)
compact_json: Optional[Callable[[object, Callable, Callable], str]] = None if _writer is None else _writer.compact_json


def entry_json(entry: Any) -> str:
    """``entry`` (or any JSON-able value) as one line of compact JSON, without the newline."""
    fast = compact_json
    if fast is None:
        return _json(entry)
    return fast(entry, _json, encode_basestring_ascii)


def status() -> str:
    """One line for ``dxl doctor``: whether the JSON writer's C speed-up is in use."""
    return "C speed-up in use" if compact_json is not None else f"pure Python ({why_not})"
