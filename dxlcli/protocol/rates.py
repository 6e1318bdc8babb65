"""Baud rates as people write them: ``57600``, ``57.6k``, ``1M``, ``4.5M``.

Here rather than in ops so that the simulator's ``--servo ID:MODEL@BAUD``
reads rates with the same rules as every other option (sim may not import ops).
``wire_time`` is here for the same reason: the Bus's windows and the
simulator's reply times come from one formula.
"""

from __future__ import annotations

import re

from dxlcli.errors import InputError

_RATE = re.compile(r"^\s*([0-9]+)(?:\.([0-9]+))?\s*([kKmM]?)(?:bps)?\s*$")
_SCALE = {"": 1, "k": 1_000, "m": 1_000_000}
# The slowest and fastest rates any DYNAMIXEL's Baud Rate table offers; outside them
# nothing can answer, and at --baud 3 one exchange would wait over a minute.
SLOWEST_RATE = 9600
FASTEST_RATE = 10_500_000
VALID_RATES_TEXT = "9600 to 10.5M bps (X series: 9600, 57600, 115200, 1M, 2M, 3M, 4M, 4.5M; PRO also 6M and 10.5M)"


def parse_baud(text: str) -> int:
    """``57600``, ``57.6k``, ``1M``, ``1000000``, ``4.5M`` -> bps, in whole-number arithmetic.

    Raises:
        InputError: not a rate, not a whole number of bps, or outside what any DYNAMIXEL supports.
    """
    if len(str(text)) > 32:
        raise InputError(f"baud rate {str(text)[:20]!r}... is too long to be a rate; use e.g. 57600, 1M or 4.5M")
    match = _RATE.match(str(text))
    if not match:
        raise InputError(f"baud rate {text!r} is not a number; use e.g. 57600, 1M or 4.5M")
    whole, fraction, suffix = match.group(1), match.group(2) or "", match.group(3).lower()
    scale = _SCALE[suffix]
    # the fraction as an exact integer: "4.5M" is 4 * 10**6 + 5 * 10**5, never a float
    numerator = int(whole + fraction) * scale
    denominator = 10 ** len(fraction)
    if numerator % denominator:
        raise InputError(f"baud rate {text!r} is not a whole number of bps")
    rate = numerator // denominator
    if not SLOWEST_RATE <= rate <= FASTEST_RATE:
        shown = repr(text) if str(text).strip() == str(rate) else f"{text!r} ({rate} bps)"
        raise InputError(f"baud rate {shown} is not one a DYNAMIXEL uses; give {VALID_RATES_TEXT}")
    return rate


def wire_time(n_bytes: int, baud: int) -> float:
    """Seconds to move ``n_bytes`` at ``baud``: 10 bits a byte (start, 8 data, stop)."""
    return n_bytes * 10.0 / baud
