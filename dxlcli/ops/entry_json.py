"""An entry as compact JSON: the text of ``json.dumps(entry, separators=(",", ":"))``, faster when built.

json's encoder takes about 6 us an entry, longer than building a reply's
entry: it is general (any mapping, ``default=``, indenting) and pays for
that on every call. The optional C speed-up (``compact_json`` in
``_dxlcli_speedups``, from ``ops/_entry_json.c``) writes the few types an
entry holds and hands anything else to json itself, so the text is json's
whichever way it was written (tests/ops/test_entry_json.py compares them).
Without the build, this is json.
"""

from __future__ import annotations

from json.encoder import JSONEncoder, encode_basestring_ascii
from typing import Any, Callable

from dxlcli.protocol import accel

_json: Callable[[Any], str] = JSONEncoder(separators=(",", ":")).encode


def entry_json(entry: Any) -> str:
    """``entry`` (or any JSON-able value) as one line of compact JSON, without the newline."""
    fast = accel.compact_json
    if fast is None:
        return _json(entry)
    return fast(entry, _json, encode_basestring_ascii)
