"""Hex text -> bytes, in the shapes people paste.

Accepted: spaced pairs (``FF FF FD 00``), unspaced runs (``FFFFFD00``), ``0x``
prefixed bytes (``0xFF,0xFF``), separated by white space, commas, semicolons
or colons, optionally inside ``[]`` or ``{}``; several lines make one stream.
Anything else is refused with its line and column. Imports only the stdlib.

``hex_chunks`` reads a large hex file line by line: each block of lines goes
through ``bytes.fromhex`` (C speed) and only a block it refuses is read token
by token, to accept the other shapes or name the bad character.
"""

from __future__ import annotations

import re
from typing import Iterable, Iterator, Tuple

from dxlcli.errors import InputError

_HEX = set("0123456789abcdefABCDEF")
_SEPARATORS = set(" \t\r,;:[]{}")
_TOKEN = re.compile(r"[^\s,;:\[\]{}]+")
BLOCK_CHARS = 1 << 17  # about 40 KB of bytes per chunk from spaced hex


def _where(line_no: int, column: int, multiline: bool) -> str:
    return f"line {line_no}, column {column}" if multiline else f"column {column}"


def _parse_line(line: str, line_no: int, multiline: bool, what: str, out: bytearray) -> None:
    """Append the bytes of one line to ``out``.

    Raises:
        InputError: naming the line (when ``multiline``) and column.
    """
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


def parse_hex(text: str, what: str = "input") -> bytes:
    """Bytes from hex text.

    Raises:
        InputError: "not hex at column 17: 'G'" (with the line when there are several).
    """
    out = bytearray()
    lines = text.splitlines() or [""]
    multiline = len(lines) > 1
    for line_no, line in enumerate(lines, 1):
        _parse_line(line, line_no, multiline, what, out)
    return bytes(out)


def parse_hex_token(token: str, what: str = "data") -> bytes:
    """Bytes of one command-line DATA argument (same shapes as ``parse_hex``)."""
    data = parse_hex(token, what)
    if not data:
        raise InputError(f"{what}: no bytes in {token!r}; give hex bytes like 00020000 or '00 02 00 00'")
    return data


def hex_chunks(lines: Iterable[str], what: str = "input") -> Iterator[Tuple[bytes, None]]:
    """``(bytes, None)`` chunks from lines of hex text (each line with or without its newline).

    Raises:
        InputError: as ``parse_hex``, with the line number in the whole input.
    """
    block = []
    size = 0
    first_line = 1  # line number of block[0]
    line_no = 0
    for line in lines:
        line_no += 1
        block.append(line)
        size += len(line)
        if size >= BLOCK_CHARS:
            yield _block_bytes(block, first_line, True, what), None
            block, size, first_line = [], 0, line_no + 1
    if block:
        data = _block_bytes(block, first_line, line_no > 1, what)
        if data:
            yield data, None


def _block_bytes(block: list, first_line: int, multiline: bool, what: str) -> bytes:
    text = "".join(block)
    try:
        return bytes.fromhex(text)  # spaced or unspaced pairs: the shape of big captures
    except ValueError:
        pass
    out = bytearray()
    for line_no, line in enumerate(block, first_line):
        _parse_line(line.rstrip("\r\n"), line_no, multiline, what, out)
    return bytes(out)
