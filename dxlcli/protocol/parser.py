"""An incremental stream parser: bytes in any chunking -> packets and skipped runs.

``StreamParser.feed(data)`` returns the events completed by ``data``;
``close()`` ends the stream and reports what was left. Events are ``Frame``
(a packet that passed its CRC) or ``BadFrame`` (bytes that are not one, and
why). It never raises on wire bytes and resynchronises at the next header.

Rules (Protocol 2.0, "Receiving"): a header is FF FF FD followed by 00; FF FF
FD FD is stuffing, never a header. The CRC is checked over the bytes as
received, and only then is the stuffing removed. A status packet from ID 0xFE
is a Fast Sync/Bulk Read reply, which is not stuffed. When a CRC fails and a
header starts inside the rejected span, parsing resumes there, so a packet cut
short by a collision does not swallow the next one.

The same stream gives the same events whatever the chunking, except that a
garbage run longer than ``GARBAGE_FLUSH`` bytes is reported in pieces so memory
stays bounded. Imports only the stdlib.

Speed: ``_parse`` is the hot path of decoding captures (see bench/): the header
checks are inlined, the CRC of a header prefix is cached (the rest is
``crc.crc16_from``, two bytes a step), and the events are built without the
frozen dataclasses' ``__init__`` (same objects, equal and hashable as before). The buffer is ``bytes``, so each packet's raw
bytes and params are one slice each.

``clean_status`` is the parser's shortcut for one reply read whole (the Bus's
unicast exchanges): the status packet the parser would give, or None when the
parser is needed. It shares the parser's cache of header-prefix CRCs.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Union

from dxlcli.protocol import accel
from dxlcli.protocol import crc as _crc
from dxlcli.protocol.crc import crc16, crc16_at, crc16_from, wide_table
from dxlcli.protocol.instructions import BROADCAST_ID, Instruction
from dxlcli.protocol.packets import InstructionPacket, Packet, StatusPacket
from dxlcli.protocol.stuffing import STUFFED, unstuff

HEADER3 = b"\xff\xff\xfd"
_new = object.__new__
# (ID, LEN, INST; ERR for a status) -> CRC of FF FF FD 00 ID LEN LEN INST (ERR): for the parser and clean_status
_PREFIX_CRC: Dict[int, int] = {}
_PREFIX_CACHE_SIZE = 1 << 16
_HEAD = struct.Struct("<BBHB").unpack_from  # reserved, ID, LEN, INST after FF FF FD
_WIDE_BUFFER = 512  # from this buffer size on, build the two-byte CRC table (once, ~5 ms)
DEFAULT_MAX_LENGTH = 0xFFFF
GARBAGE_FLUSH = 1 << 16

# BadFrame kinds (stable: they appear in JSON as "reason_code")
GARBAGE = "garbage"
BAD_CRC = "bad_crc"
BAD_LENGTH = "bad_length"
TRUNCATED = "truncated"


@dataclass(frozen=True)
class Frame:
    """A packet that passed its CRC. ``raw`` is the bytes as received."""

    packet: Packet
    raw: bytes
    offset: int
    stuffed: bool

    @property
    def fast_reply(self) -> bool:
        return isinstance(self.packet, StatusPacket) and self.packet.servo_id == BROADCAST_ID


@dataclass(frozen=True)
class BadFrame:
    """Bytes that are not a valid packet. Header fields are given when known,
    but never values: a packet that failed its CRC carries no trustworthy data."""

    kind: str
    reason: str
    raw: bytes
    offset: int
    servo_id: Optional[int] = None
    instruction: Optional[int] = None
    crc_expected: Optional[int] = None
    crc_received: Optional[int] = None


Event = Union[Frame, BadFrame]


def _header_at(buf: bytes, start: int, end: int) -> int:
    """Index of the first header candidate (FF FF FD not followed by FD) in buf[start:end], or -1."""
    while True:
        idx = buf.find(HEADER3, start, end)
        if idx < 0 or idx + 3 >= len(buf) or buf[idx + 3] != 0xFD:
            return idx
        start = idx + 1


class StreamParser:
    """Feed bytes, get ``Frame`` and ``BadFrame`` events. Never raises on data."""

    def __init__(self, max_length: int = DEFAULT_MAX_LENGTH) -> None:
        self.max_length = max_length
        self._buf = b""  # bytes, not a bytearray: slices of it are the events' raw bytes, copied once
        self._base = 0  # stream offset of _buf[0]
        self._reason: Optional[str] = None  # why the pending garbage run was rejected
        # --summary's counter (capture.counting), when it may count packets instead of building them:
        # ``count_frames`` (the C speed-up's, or capture.count_loop's in pure Python) with its ``state``,
        # and ``hand(events)`` for the events before each run it counts. None: every packet is an event.
        self.counting: Any = None

    @property
    def buffered(self) -> int:
        """Bytes held back, waiting for the rest of a packet."""
        return len(self._buf)

    def wanted(self) -> int:
        """How many more bytes would complete the packet being received (at least 1).

        Lets a reader ask the port for exactly that much, instead of spinning
        or waiting for a length that an error status (shorter) never reaches.
        """
        buf = self._buf
        idx = _header_at(buf, 0, len(buf))
        if idx < 0:
            return 10  # nothing started: the shortest packet
        if idx + 7 > len(buf):
            return idx + 10 - len(buf)
        length = buf[idx + 5] | (buf[idx + 6] << 8)
        return max(1, idx + 7 + length - len(buf))

    def feed(self, data: bytes) -> List[Event]:
        """Add bytes; return the events they complete."""
        self._buf = self._buf + data if self._buf else bytes(data)
        return self._parse(final=False)

    def close(self) -> List[Event]:
        """End of stream: report a packet cut short and trailing garbage."""
        return self._parse(final=True)

    def _parse(self, final: bool) -> List[Event]:
        # The hot path of every decode: header checks, the CRC (header prefix from a
        # cache, the rest two bytes a step) and the event objects are inlined here.
        buf = self._buf
        n = len(buf)
        events: List[Event] = []
        append = events.append
        find = buf.find
        base = self._base
        max_length = self.max_length
        wide = _crc._WIDE if _crc._WIDE is not None or n < _WIDE_BUFFER else wide_table()
        prefixes = _PREFIX_CRC
        stuff_at = -1  # first FF FF FD FD at or after the packet's INST (n: none)
        pos = 0  # start of unconsumed bytes (garbage run so far: buf[pos:scan])
        scan = 0
        take_frames = accel.take_frames
        counting = self.counting
        count_frames = counting.count_frames if counting is not None else None
        while True:
            if scan == pos and (take_frames is not None or counting is not None):
                # the C speed-up takes the run of clean packets starting here; anything
                # else (garbage, bad header or CRC, a packet not complete) comes below.
                # With ``counting`` (capture.counting), its counter (C's or Python's)
                # counts the common ones instead.
                if counting is not None:
                    if events:  # the counter takes these now, so that what follows is counted after them
                        counting.hand(events)
                        events = []
                        append = events.append
                    taken = count_frames(buf, pos, base, max_length, events, counting.state)
                else:
                    taken = take_frames(buf, pos, base, max_length, events)
                if taken != pos:
                    pos = scan = taken
                    self._reason = None
            idx = find(HEADER3, scan)
            if idx < 0:
                break
            if idx + 8 > n:  # the shortest packet is 10 bytes: wait for ID, LEN and INST
                if idx + 3 < n and buf[idx + 3] == 0xFD:
                    scan = idx + 1  # FF FF FD FD: stuffing, not a header
                    continue
                if not final:
                    break
                self._note("truncated: a header at the very end of the stream")
                idx = -1
                break
            reserved, servo_id, length, instruction = _HEAD(buf, idx + 3)
            if reserved:
                if reserved != 0xFD:  # FD: stuffing, not a header
                    self._note(f"reserved byte after header is 0x{reserved:02X}, not 0x00")
                scan = idx + 1
                continue
            if (
                servo_id == 0xFD
                or servo_id == 0xFF
                or length < 4
                and (length < 3 or instruction == 0x55)
                or length > max_length
            ):
                self._note(self._check_header(buf, idx))
                scan = idx + 1
                continue
            end = idx + 7 + length
            if end > n:
                if not final:
                    break
                pos = scan = self._truncated(events, buf, pos, idx, length)
                continue
            if idx > pos:
                self._flush_garbage(events, buf, pos, idx)
            elif self._reason is not None:
                self._reason = None
            # CRC: the first 8 bytes (9 with a status's error byte) from the cache, then the rest (crc16_from)
            stop = end - 2
            if instruction == 0x55:
                i = idx + 9
                key = (servo_id << 32) | (length << 16) | (buf[idx + 8] << 8) | 0x55
            else:
                i = idx + 8
                key = (servo_id << 32) | (length << 16) | instruction
            crc = prefixes.get(key)
            if crc is None:
                crc = _prefix_crc(buf, idx, key, i)
            crc = crc16_from(buf, i, stop, crc, wide)
            if crc != buf[stop] | (buf[stop + 1] << 8):
                if end == n and not final and buf.endswith(HEADER3):
                    # FF FF FD ends the span: whether a header starts inside it (resume
                    # there) depends on the next byte (FD would be stuffing): wait for it
                    pos = scan = idx
                    break
                pos = scan = self._bad_crc(events, buf, idx, end, crc)
                continue
            # stuffing: FF FF FD FD inside INST..PARAMS (found once per run of the buffer)
            if stuff_at < idx + 7:
                stuff_at = find(STUFFED, idx + 7)
                if stuff_at < 0:
                    stuff_at = n
            if instruction == 0x55:
                packet = _new(StatusPacket)
                # ID 0xFE: a fast reply, sent unstuffed
                stuffed = stuff_at + 4 <= stop and servo_id != BROADCAST_ID
                fields = packet.__dict__
                fields["servo_id"] = servo_id
                if stuffed:
                    body = unstuff(buf[idx + 7 : stop])
                    fields["error"] = body[1]
                    fields["params"] = body[2:]
                else:
                    fields["error"] = buf[idx + 8]
                    fields["params"] = buf[idx + 9 : stop]
            else:
                packet = _new(InstructionPacket)
                stuffed = stuff_at + 4 <= stop
                fields = packet.__dict__
                fields["servo_id"] = servo_id
                fields["instruction"] = instruction
                fields["params"] = unstuff(buf[idx + 7 : stop])[1:] if stuffed else buf[idx + 8 : stop]
            frame = _new(Frame)
            fields = frame.__dict__
            fields["packet"] = packet
            fields["raw"] = buf[idx:end]
            fields["offset"] = base + idx
            fields["stuffed"] = stuffed
            append(frame)
            pos = scan = end
        if final:
            self._flush_garbage(events, buf, pos, n)
            pos = n
        elif idx < 0:
            # keep a possible header start (FF or FF FF, or FF FF FD awaiting its 4th byte)
            keep = n
            for tail in (b"\xff\xff\xfd", b"\xff\xff", b"\xff"):
                if buf.endswith(tail):
                    keep = n - len(tail)
                    break
            if keep - pos >= GARBAGE_FLUSH:
                self._flush_garbage(events, buf, pos, keep)
                pos = keep
        else:
            if idx - pos >= GARBAGE_FLUSH:
                self._flush_garbage(events, buf, pos, idx)
                pos = idx
        if pos:
            self._buf = buf[pos:]
            self._base += pos
        return events

    def _check_header(self, buf: bytes, idx: int) -> Optional[str]:
        """Why the candidate at idx is not a packet start, or None."""
        if buf[idx + 3] != 0x00:
            return f"reserved byte after header is 0x{buf[idx + 3]:02X}, not 0x00"
        servo_id = buf[idx + 4]
        if servo_id in (0xFD, 0xFF):
            return f"ID 0x{servo_id:02X} is not a valid ID"
        length = buf[idx + 5] | (buf[idx + 6] << 8)
        if length < 3:
            return f"impossible length {length} (at least 3: instruction and CRC)"
        if length > self.max_length:
            return f"impossible length {length} (more than {self.max_length})"
        if length < 4 and buf[idx + 7] == Instruction.STATUS:
            return f"impossible length {length} for a status packet (at least 4)"
        return None

    def _note(self, reason: Optional[str]) -> None:
        if self._reason is None:
            self._reason = reason

    def _flush_garbage(self, events: List[Event], buf: bytes, start: int, end: int) -> None:
        if end > start:
            reason = self._reason or "no packet header (FF FF FD 00) in these bytes"
            kind = GARBAGE
            if reason.startswith("impossible length"):
                kind = BAD_LENGTH
            elif reason.startswith("truncated"):
                kind = TRUNCATED
            events.append(BadFrame(kind, reason, bytes(buf[start:end]), self._base + start))
        self._reason = None

    def _truncated(self, events: List[Event], buf: bytes, pos: int, idx: int, length: int) -> int:
        """At the end of the stream: the packet at idx is cut short. Return where parsing resumes."""
        nxt = _header_at(buf, idx + 1, len(buf))
        cut = nxt if nxt >= 0 else len(buf)
        self._flush_garbage(events, buf, pos, idx)
        events.append(
            BadFrame(
                TRUNCATED,
                f"truncated: length field says {length} bytes after it, only {cut - idx - 7} arrived",
                bytes(buf[idx:cut]),
                self._base + idx,
                servo_id=buf[idx + 4],
                instruction=buf[idx + 7] if cut > idx + 7 else None,
            )
        )
        return cut

    def _bad_crc(self, events: List[Event], buf: bytes, idx: int, end: int, expected: int) -> int:
        """The packet at buf[idx:end] failed its CRC: report it; return where parsing resumes."""
        received = buf[end - 2] | (buf[end - 1] << 8)
        nxt = _header_at(buf, idx + 1, end)
        cut = nxt if nxt >= 0 else end
        note = "" if cut == end else f"; a header starts {cut - idx} bytes in, resuming there"
        events.append(
            BadFrame(
                BAD_CRC,
                f"CRC bad: expected 0x{expected:04X}, received 0x{received:04X}{note}",
                bytes(buf[idx:cut]),
                self._base + idx,
                servo_id=buf[idx + 4],
                instruction=buf[idx + 7],
                crc_expected=expected,
                crc_received=received,
            )
        )
        return cut


def _prefix_crc(buf: bytes, idx: int, key: int, stop: int) -> int:
    """The CRC of ``buf[idx:stop]``, a header prefix that ``key`` names, from the cache (bounded)."""
    crc = _PREFIX_CRC.get(key)
    if crc is None:
        if len(_PREFIX_CRC) >= _PREFIX_CACHE_SIZE:
            _PREFIX_CRC.clear()
        crc = _PREFIX_CRC[key] = crc16_at(buf, idx, stop)
    return crc


def frame_of(buf: bytes, start: int, end: int, base: int) -> Frame:
    """The Frame of the clean, unstuffed 2.0 instruction ``buf[start:end]``, as ``_parse`` builds it (for a counter
    that skipped building it and needs it after all: capture.count_loop's open request)."""
    raw = buf[start:end]
    packet = _new(InstructionPacket)
    fields = packet.__dict__
    fields["servo_id"], fields["instruction"], fields["params"] = raw[4], raw[7], raw[8:-2]
    frame = _new(Frame)
    fields = frame.__dict__
    fields["packet"], fields["raw"], fields["offset"], fields["stuffed"] = packet, raw, base + start, False
    return frame


def clean_status(raw: bytes, servo_id: int, data_length: int, max_length: int = DEFAULT_MAX_LENGTH) -> Optional[StatusPacket]:
    """The status packet from ``servo_id`` that ``raw`` starts with, decoded without a StreamParser.

    Returns the packet (equal, field for field, to the one in the parser's
    Frame at offset 0) when ``raw`` starts with a status packet from
    ``servo_id`` that passes its CRC, is stuffed correctly (every FF FF FD
    inside it followed by its FD; from ID 0xFE, a fast reply, none at all) and
    carries ``data_length`` bytes of data (or an error number: an error status
    has none). Bytes after the packet are ignored, as a caller that has its
    reply ignores them. Returns None for anything else (another ID or
    instruction, a bad CRC or length, an unstuffed FF FF FD, the wrong size):
    the caller hands the same bytes to the parser, so results never differ.
    Never raises on bytes.
    """
    if type(raw) is not bytes:
        raw = bytes(raw)  # the parser's packets hold bytes
    if len(raw) < 11 or raw[7] != 0x55 or raw[4] != servo_id or raw[:4] != b"\xff\xff\xfd\x00":
        return None
    length = raw[5] | (raw[6] << 8)
    stop = 5 + length  # where the CRC starts
    if length < 4 or length > max_length or stop + 2 > len(raw) or servo_id == 0xFD or servo_id == 0xFF:
        return None
    error = raw[8]
    # the same key as the parser's: one cache of FF FF FD 00 ID LEN LEN 55 ERR CRCs for both
    key = (servo_id << 32) | (length << 16) | (error << 8) | 0x55
    crc = _PREFIX_CRC.get(key)
    if crc is None:
        crc = _prefix_crc(raw, 0, key, 9)
    if crc16(raw[9:stop], crc) != raw[stop] | (raw[stop + 1] << 8):
        return None
    if raw.find(HEADER3, 8, stop) < 0:
        params = raw[9:stop]
    else:
        body = raw[7:stop]
        # FF FF FD FD in the body is what makes the parser unstuff: with every FF FF FD
        # stuffed, it finds one and removes the same FDs as here
        if servo_id == BROADCAST_ID or body.count(HEADER3) != body.count(STUFFED):
            return None
        params = unstuff(body)[2:]
    if not error & 0x7F and len(params) != data_length:
        return None
    packet = _new(StatusPacket)  # frozen dataclass: filled as the parser fills its own
    fields = packet.__dict__
    fields["servo_id"] = servo_id
    fields["error"] = error
    fields["params"] = params
    return packet


accel.load(Frame, InstructionPacket, StatusPacket, unstuff)


def parse_all(data: bytes, max_length: int = DEFAULT_MAX_LENGTH) -> List[Event]:
    """Parse a whole stream at once."""
    parser = StreamParser(max_length)
    return parser.feed(data) + parser.close()
