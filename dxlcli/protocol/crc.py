"""CRC-16 of Protocol 2.0: poly 0x8005, init 0, not reflected, no final xor.

Also known as CRC-16/BUYPASS (check value 0xFEE8 for b"123456789"). Table
driven; the stdlib has no such CRC (binascii.crc_hqx is poly 0x1021).
Imports only the stdlib.
"""

from __future__ import annotations

from typing import List

POLYNOMIAL = 0x8005


def _make_table() -> List[int]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ POLYNOMIAL) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return table


_TABLE = _make_table()


def crc16(data: bytes, crc: int = 0) -> int:
    """Return the CRC-16 of ``data``, continuing from ``crc`` (0 to start)."""
    table = _TABLE
    for byte in data:
        crc = ((crc << 8) & 0xFFFF) ^ table[(crc >> 8) ^ byte]
    return crc
