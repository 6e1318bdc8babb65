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
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Union

from dxlcli.protocol.crc import crc16
from dxlcli.protocol.instructions import BROADCAST_ID, Instruction
from dxlcli.protocol.packets import InstructionPacket, Packet, StatusPacket
from dxlcli.protocol.stuffing import STUFFED, unstuff

HEADER3 = b"\xff\xff\xfd"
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


def _header_at(buf: bytearray, start: int, end: int) -> int:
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
        self._buf = bytearray()
        self._base = 0  # stream offset of _buf[0]
        self._reason: Optional[str] = None  # why the pending garbage run was rejected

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
        self._buf += data
        return self._parse(final=False)

    def close(self) -> List[Event]:
        """End of stream: report a packet cut short and trailing garbage."""
        return self._parse(final=True)

    def _parse(self, final: bool) -> List[Event]:
        buf = self._buf
        events: List[Event] = []
        pos = 0  # start of unconsumed bytes (garbage run so far: buf[pos:scan])
        scan = 0
        while True:
            idx = _header_at(buf, scan, len(buf))
            if idx < 0 or (idx + 8 > len(buf) and not final):
                break  # the shortest packet is 10 bytes: wait for ID, LEN and INST
            if idx + 8 > len(buf):  # final: a header with no room for ID, length, instruction
                self._note("truncated: a header at the very end of the stream")
                idx = -1
                break
            reject = self._check_header(buf, idx)
            if reject:
                self._note(reject)
                scan = idx + 1
                continue
            length = buf[idx + 5] | (buf[idx + 6] << 8)
            end = idx + 7 + length
            if end > len(buf):
                if not final:
                    break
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
                pos = scan = cut
                continue
            self._flush_garbage(events, buf, pos, idx)
            pos = scan = self._take_packet(events, buf, idx, end)
        if final:
            self._flush_garbage(events, buf, pos, len(buf))
            pos = len(buf)
        elif idx < 0:
            # keep a possible header start (FF or FF FF, or FF FF FD awaiting its 4th byte)
            keep = len(buf)
            for tail in (b"\xff\xff\xfd", b"\xff\xff", b"\xff"):
                if buf.endswith(tail):
                    keep = len(buf) - len(tail)
                    break
            if keep - pos >= GARBAGE_FLUSH:
                self._flush_garbage(events, buf, pos, keep)
                pos = keep
        else:
            if idx - pos >= GARBAGE_FLUSH:
                self._flush_garbage(events, buf, pos, idx)
                pos = idx
        del buf[:pos]
        self._base += pos
        return events

    def _check_header(self, buf: bytearray, idx: int) -> Optional[str]:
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

    def _note(self, reason: str) -> None:
        if self._reason is None:
            self._reason = reason

    def _flush_garbage(self, events: List[Event], buf: bytearray, start: int, end: int) -> None:
        if end > start:
            reason = self._reason or "no packet header (FF FF FD 00) in these bytes"
            kind = GARBAGE
            if reason.startswith("impossible length"):
                kind = BAD_LENGTH
            elif reason.startswith("truncated"):
                kind = TRUNCATED
            events.append(BadFrame(kind, reason, bytes(buf[start:end]), self._base + start))
        self._reason = None

    def _take_packet(self, events: List[Event], buf: bytearray, idx: int, end: int) -> int:
        """Emit the packet at buf[idx:end] (or why it is bad); return where parsing resumes."""
        servo_id = buf[idx + 4]
        instruction = buf[idx + 7]
        expected = crc16(memoryview(buf)[idx : end - 2])
        received = buf[end - 2] | (buf[end - 1] << 8)
        if expected != received:
            nxt = _header_at(buf, idx + 1, end)
            cut = nxt if nxt >= 0 else end
            note = "" if cut == end else f"; a header starts {cut - idx} bytes in, resuming there"
            events.append(
                BadFrame(
                    BAD_CRC,
                    f"CRC bad: expected 0x{expected:04X}, received 0x{received:04X}{note}",
                    bytes(buf[idx:cut]),
                    self._base + idx,
                    servo_id=servo_id,
                    instruction=instruction,
                    crc_expected=expected,
                    crc_received=received,
                )
            )
            return cut
        raw = bytes(buf[idx:end])
        body = raw[7:-2]
        if instruction == Instruction.STATUS and servo_id == BROADCAST_ID:
            stuffed = False  # fast reply: sent unstuffed
        else:
            stuffed = STUFFED in body
            if stuffed:
                body = unstuff(body)
        if instruction == Instruction.STATUS:
            packet: Packet = StatusPacket(servo_id, body[1], body[2:])
        else:
            packet = InstructionPacket(servo_id, instruction, body[1:])
        events.append(Frame(packet, raw, self._base + idx, stuffed))
        return end


def parse_all(data: bytes, max_length: int = DEFAULT_MAX_LENGTH) -> List[Event]:
    """Parse a whole stream at once."""
    parser = StreamParser(max_length)
    return parser.feed(data) + parser.close()
