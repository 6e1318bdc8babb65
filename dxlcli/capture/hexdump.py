"""Dumps with an offset column: ``xxd``, ``hexdump -C`` (``hd``), ``hexdump``/``od -x`` and ``od -t x1``.

    xxd         00000000: ffff fd00 0103 0001 194e            ..........
    hexdump -C  00000000  ff ff fd 00 01 03 00 01  19 4e                    |..........|
    hexdump     0000000 ffff 00fd 0301 0100 4e19
    od -A x -t x1z  000000 ff ff fd 00 01 03 00 01 19 4e                    >..........<

The offsets and the ASCII column are dropped. A ``*`` line (a run of lines
equal to the one before, collapsed by hexdump and ``xxd -a``) is expanded up
to the next offset. ``hexdump`` without ``-C`` and ``od -x`` print 16-bit words
in the host's byte order (little-endian on x86 and ARM): their bytes are
swapped back, and the offset on the last line trims the pad byte of an odd
length. Imports only the stdlib and errors.
"""

from __future__ import annotations

import re
from typing import Iterable, Iterator, List, Optional, Tuple

from dxlcli.errors import InputError

CHUNK_BYTES = 1 << 16
_OFFSET = re.compile(r"^\s*([0-9A-Fa-f]+)(:?)(?=\s|$)")
_HEX_TOKEN = re.compile(r"^[0-9A-Fa-f]+$")
DUMP_LINE = re.compile(
    r"^\s*[0-9A-Fa-f]{4,16}(?::\s+[0-9A-Fa-f]{2}|\s+[0-9A-Fa-f]{2}(?:[0-9A-Fa-f]{2})?(?:\s|$))"
)


def looks_like_dump(lines: List[str]) -> bool:
    """True when the first lines with content have an offset column and hex groups."""
    content = [line for line in lines if line.strip() and line.strip() != "*"][:8]
    if not content:
        return False
    dumpish = [line for line in content if DUMP_LINE.match(line) or _offset_only(line)]
    if len(dumpish) != len(content):
        return False
    first = content[0]
    match = _OFFSET.match(first)
    if match.group(2):  # "00000000:" is xxd
        return True
    # without a colon, a line of plain hex pairs ("FF FF FD 00 ...") is hex text, not a dump:
    # a dump's first offset is 0 and it has more than one group after it
    return int(match.group(1), 16) == 0 and len(first.split()) > 1 and len(match.group(1)) >= 6


def _offset_only(line: str) -> bool:
    text = line.strip()
    return bool(text) and len(text) >= 6 and _HEX_TOKEN.match(text) is not None


def _line_bytes(line: str, line_no: int, what: str) -> Tuple[Optional[int], bytes, bool]:
    """(offset, bytes, words_swapped) of one dump line; offset None for a line with no offset."""
    match = _OFFSET.match(line)
    if match is None:
        raise InputError(f"{what}: line {line_no} is not a dump line (no offset column): {line.strip()[:40]!r}")
    offset = int(match.group(1), 16)
    rest = line[match.end():]
    colon = bool(match.group(2))
    if colon:  # xxd: two spaces before the ASCII column (which may itself hold a '|')
        rest = rest.lstrip(" ")
        rest = rest.split("  ", 1)[0]
    elif "|" in rest:  # hexdump -C: the ASCII column sits between bars
        rest = rest[: rest.index("|")]
    tokens = rest.split()
    groups: List[str] = []
    for token in tokens:
        if not _HEX_TOKEN.match(token) or len(token) % 2:
            break  # od's ">...<" or another ASCII column
        groups.append(token)
    if not groups:
        return offset, b"", False
    width = len(groups[0])
    swap = not colon and width == 4 and "|" not in line
    data = bytes.fromhex("".join(groups))
    if swap:
        swapped = bytearray(data)
        even = len(data) - len(data) % 2  # a last lone byte (odd group) stays where it is
        swapped[0:even:2] = data[1:even:2]
        swapped[1:even:2] = data[0:even:2]
        data = bytes(swapped)
    return offset, data, swap


def dump_chunks(lines: Iterable[str], what: str = "input") -> Iterator[Tuple[bytes, None]]:
    """``(bytes, None)`` chunks from the lines of a dump.

    Raises:
        InputError: a line that is not a dump line, naming it.
    """
    out = bytearray()
    at = 0  # stream offset of the next byte
    previous = b""  # bytes of the last data line, for "*"
    repeating = False
    swapped = False
    for line_no, line in enumerate(lines, 1):
        text = line.strip()
        if not text:
            continue
        if text == "*":
            repeating = True
            continue
        offset, data, swap = _line_bytes(line, line_no, what)
        swapped = swapped or swap
        if repeating and previous and offset > at:
            missing = offset - at
            whole, part = divmod(missing, len(previous))
            out += previous * whole + previous[:part]
            at += missing
        repeating = False
        if not data:  # the final offset line: the true length
            if swapped and at > offset:
                trim = at - offset
                del out[len(out) - trim :]
                at = offset
            continue
        out += data
        at += len(data)
        previous = data
        if len(out) >= CHUNK_BYTES + 64:
            keep = 1 if swapped else 0  # a pad byte may still have to be trimmed
            cut = len(out) - keep
            yield bytes(out[:cut]), None
            del out[:cut]
    if out:
        yield bytes(out), None
