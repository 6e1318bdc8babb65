"""Byte stuffing: the only module that knows FF FF FD FD.

Wherever FF FF FD occurs in INST..PARAMS, an extra FD follows it on the wire,
so the header never appears inside a packet. The pattern cannot overlap
itself (FD is not FF), so bytes.replace is exact and runs at C speed.
Imports only the stdlib.
"""

from __future__ import annotations

HEADER = b"\xff\xff\xfd"
STUFFED = b"\xff\xff\xfd\xfd"


def stuff(data: bytes) -> bytes:
    """Insert FD after every FF FF FD in ``data``."""
    return bytes(data).replace(HEADER, STUFFED)


def unstuff(data: bytes) -> bytes:
    """Remove the FD that stuffing inserted after every FF FF FD."""
    return bytes(data).replace(STUFFED, HEADER)


def is_stuffed(data: bytes) -> bool:
    """True when ``data`` (as received) contains a stuffed sequence."""
    return STUFFED in data
