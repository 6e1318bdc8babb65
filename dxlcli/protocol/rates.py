"""Baud rates as people write them: ``57600``, ``57.6k``, ``1M``, ``4.5M``.

Here rather than in ops so that the simulator's ``--servo ID:MODEL@BAUD``
reads rates with the same rules as every other option (sim may not import ops).
"""

from __future__ import annotations

import re

from dxlcli.errors import InputError

_RATE = re.compile(r"^\s*(\d+(?:\.\d+)?)\s*([kKmM]?)(?:bps)?\s*$")


def parse_baud(text: str) -> int:
    """``57600``, ``57.6k``, ``1M``, ``1000000``, ``4.5M`` -> bps.

    Raises:
        InputError: not a rate.
    """
    if len(str(text)) > 32:
        raise InputError(f"baud rate {str(text)[:20]!r}... is too long to be a rate; use e.g. 57600, 1M or 4.5M")
    match = _RATE.match(str(text))
    if not match:
        raise InputError(f"baud rate {text!r} is not a number; use e.g. 57600, 1M or 4.5M")
    number, suffix = float(match.group(1)), match.group(2).lower()
    rate = number * {"": 1, "k": 1_000, "m": 1_000_000}[suffix]
    if rate != int(rate) or rate <= 0:
        raise InputError(f"baud rate {text!r} is not a whole number of bps")
    return int(rate)
