"""Hex text -> bytes, in the shapes people paste.

Accepted: spaced pairs (``FF FF FD 00``), unspaced runs (``FFFFFD00``), ``0x``
prefixed bytes (``0xFF,0xFF``), separated by white space, commas, semicolons
or colons, optionally inside ``[]`` or ``{}``; several lines make one stream.
Anything else is refused with its line and column. Imports only the stdlib.
"""

from __future__ import annotations

import re

from dxlcli.errors import InputError

_HEX = set("0123456789abcdefABCDEF")
_SEPARATORS = set(" \t\r,;:[]{}")
_TOKEN = re.compile(r"[^\s,;:\[\]{}]+")


def _where(line_no: int, column: int, multiline: bool) -> str:
    return f"line {line_no}, column {column}" if multiline else f"column {column}"


def parse_hex(text: str, what: str = "input") -> bytes:
    """Bytes from hex text.

    Raises:
        InputError: "not hex at column 17: 'G'" (with the line when there are several).
    """
    out = bytearray()
    lines = text.splitlines() or [""]
    multiline = len(lines) > 1
    for line_no, line in enumerate(lines, 1):
        for match in _TOKEN.finditer(line):
            token, start = match.group(), match.start()
            body, offset = token, 0
            if token[:2] in ("0x", "0X"):
                body, offset = token[2:], 2
                if not body:
                    raise InputError(f"{what}: '0x' with no digits at {_where(line_no, start + 1, multiline)}")
            for i, char in enumerate(body):
                if char not in _HEX:
                    col = start + offset + i + 1
                    raise InputError(f"{what}: not hex at {_where(line_no, col, multiline)}: {char!r}")
            if offset and len(body) == 1:
                body = "0" + body  # 0xF means one byte
            if len(body) % 2:
                raise InputError(
                    f"{what}: odd number of hex digits in {token!r} at {_where(line_no, start + 1, multiline)}; "
                    "write each byte as two digits"
                )
            out += bytes.fromhex(body)
    return bytes(out)


def parse_hex_token(token: str, what: str = "data") -> bytes:
    """Bytes of one command-line DATA argument (same shapes as ``parse_hex``)."""
    data = parse_hex(token, what)
    if not data:
        raise InputError(f"{what}: no bytes in {token!r}; give hex bytes like 00020000 or '00 02 00 00'")
    return data
