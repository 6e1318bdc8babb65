"""CRC-16 of Protocol 2.0: poly 0x8005, init 0, not reflected, no final xor.

Also known as CRC-16/BUYPASS (check value 0xFEE8 for b"123456789"). Table
driven; the stdlib has no such CRC (binascii.crc_hqx is poly 0x1021).
Imports only the stdlib.

Speed (decoding captures at many MB/s): short inputs go a byte at a time
through the 256-entry table. From ``WIDE_FROM`` bytes on, two bytes go at a
time through a 65536-entry table, built on first use (5-45 ms, by the
machine; ``dxl sim serve`` builds it before it serves, so no reply waits for
it): a 16-bit CRC shifts its whole register out in two bytes, so the next
state is ``WIDE[crc ^ (b0 << 8 | b1)]``. The words are unpacked by
``struct`` in C.
"""

from __future__ import annotations

import struct
from typing import Callable, Dict, List, Optional

POLYNOMIAL = 0x8005
WIDE_FROM = 16  # below this, the byte loop is as fast as unpacking words
_MAX_CACHED_WORDS = 512


def _make_table() -> List[int]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ POLYNOMIAL) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return table


_TABLE = _make_table()
_WIDE: Optional[List[int]] = None
_UNPACK: Dict[int, Callable] = {}  # word count -> Struct(">nH").unpack_from


def wide_table() -> List[int]:
    """The 65536-entry table (two bytes a step), built on first call."""
    global _WIDE
    if _WIDE is None:
        table = _TABLE
        _WIDE = [((c << 8) & 0xFFFF) ^ table[(c >> 8) ^ low] for c in table for low in range(256)]
    return _WIDE


def _words(count: int) -> Callable:
    unpack = _UNPACK.get(count)
    if unpack is None:
        unpack = struct.Struct(f">{count}H").unpack_from
        if count <= _MAX_CACHED_WORDS:
            _UNPACK[count] = unpack
    return unpack


def crc16(data: bytes, crc: int = 0) -> int:
    """Return the CRC-16 of ``data``, continuing from ``crc`` (0 to start)."""
    table = _TABLE
    if not isinstance(data, (bytes, bytearray, memoryview)) or len(data) < WIDE_FROM:
        for byte in data:
            crc = ((crc << 8) & 0xFFFF) ^ table[(crc >> 8) ^ byte]
        return crc
    if isinstance(data, memoryview) and (data.ndim != 1 or data.itemsize != 1):
        data = data.cast("B")
    start = len(data) & 1
    if start:
        crc = ((crc << 8) & 0xFFFF) ^ table[(crc >> 8) ^ data[0]]
    wide = _WIDE or wide_table()
    for word in _words(len(data) >> 1)(data, start):
        crc = wide[crc ^ word]
    return crc


# spans up to this many bytes go through a cached word unpacker in crc16_from
_MAX_UNROLLED = 64
_WORDS_AT = [None] + [struct.Struct(f">{count}H").unpack_from for count in range(1, _MAX_UNROLLED // 2 + 1)]


def crc16_from(data: bytes, start: int, stop: int, crc: int, wide: Optional[List[int]]) -> int:
    """The CRC of ``data[start:stop]`` continuing from ``crc``: the stream parsers' step after a cached header prefix
    (protocol.parser, capture.count_loop). ``wide``: the two-byte table, or None for a byte at a time (a short
    buffer, where building the table would cost more than it saves)."""
    span = stop - start
    if span & 1:
        crc = ((crc << 8) & 0xFFFF) ^ _TABLE[(crc >> 8) ^ data[start]]
        start += 1
    if span > 1:
        if wide is None or span > _MAX_UNROLLED:
            return crc16_at(data, start, stop, crc)
        for word in _WORDS_AT[span >> 1](data, start):
            crc = wide[crc ^ word]
    return crc


def crc16_at(data: bytes, start: int, stop: int, crc: int = 0) -> int:
    """The CRC of ``data[start:stop]`` (continuing from ``crc``) without copying the span."""
    table = _TABLE
    if stop - start < WIDE_FROM:
        for i in range(start, stop):
            crc = ((crc << 8) & 0xFFFF) ^ table[(crc >> 8) ^ data[i]]
        return crc
    if (stop - start) & 1:
        crc = ((crc << 8) & 0xFFFF) ^ table[(crc >> 8) ^ data[start]]
        start += 1
    wide = _WIDE or wide_table()
    for word in _words((stop - start) >> 1)(data, start):
        crc = wide[crc ^ word]
    return crc
