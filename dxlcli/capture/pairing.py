"""Parser events -> records: each status packet tied to the instruction it answers.

A half-duplex bus carries one exchange at a time: an instruction, then the
status packets it implies (``protocol.instructions``: one from the addressed
ID, one per listed ID in order for Sync/Bulk Read, one combined packet from
0xFE for the Fast reads, any number for a broadcast Ping, none for broadcasts
and Sync/Bulk Write). A ``RecordStream`` keeps the exchange open until its
replies are in or the next instruction starts it over, then releases its
records in stream order, with:

- ``reply_to``/``latency_s`` on a status that answers (latency: the start
  of the reply's first byte minus the END of the request's last byte, when
  the capture has times, so that it compares with Return Delay Time; a Sync
  Read's later replies include the earlier ones). The end of a byte: its
  start plus its duration when the capture gives one (a logic analyser's
  duration column), else plus ``byte_s`` (10 bits at the baud rate, when
  known) when the capture times that byte on its own; a row of several bytes
  with no duration (``dxl sniff --save``, a live read) is timed as a whole,
  and its time is used as it is (see ``TimeIndex.end``),
- ``replies`` (indices) and ``missing`` (IDs that never answered) on the
  instruction; ``retry_of`` when it repeats, byte for byte, the instruction
  just before it, which went unanswered or got a bad (CRC) reply,
- ``unsolicited`` on a good status that answers nothing.

Status Return Level: a servo set to 0 or 1 never answers writes. So a write
(any instruction other than Ping and the reads) that goes unanswered is
flagged only for an ID seen answering such an instruction earlier in the
capture. A damaged (bad CRC) instruction may draw a CRC Error status from its
ID; its silence is never flagged. An exchange held open for ``HOLD_LIMIT``
records is closed, so memory stays bounded whatever the stream.
Imports only the stdlib and protocol.
"""

from __future__ import annotations

from collections import deque
from itertools import chain
from typing import Deque, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple

from dxlcli.capture.protocols import Protocol, make_parser, may_mix
from dxlcli.protocol import BROADCAST_ID, INSTRUCTIONS, MAX_ID, BadFrame, Event, Frame, Instruction, Reply, StatusPacket
from dxlcli.protocol import protocol1 as p1
from dxlcli.protocol.parser import BAD_CRC
from dxlcli.protocol.parser1 import BAD_CHECKSUM
from dxlcli.protocol.protocol1 import InstructionPacket1, StatusPacket1

# Longest length field taken for a packet in a capture. The protocol allows 65535, but
# ROBOTIS' SDK never sends or accepts a packet over 1024 bytes (TXPACKET_MAX_LEN and
# RXPACKET_MAX_LEN), and a header cut short by a collision reads the next packet's bytes
# as its length: with 65535 the parser would wait for 64 KB (seconds, live) and CRC them.
CAPTURE_MAX_LENGTH = 1024
HOLD_LIMIT = 4096
SHAPE_LIMIT = 4096  # requests whose implied replies are kept (a Sync Write's bytes change every cycle: past this, dropped)
_new = object.__new__
CRC_ERROR = 0x03  # status error number: the servo saw a bad CRC
_READS = {code for code, info in INSTRUCTIONS.items() if info.is_read} | {Instruction.PING}
_REPLY_OF = {code: info.reply for code, info in INSTRUCTIONS.items()}
# enum members bound once: the lookups are on the hot path of pairing
_ONE, _PER_ID, _COMBINED = Reply.ONE, Reply.PER_ID, Reply.COMBINED
_PING, _SYNC_READ = int(Instruction.PING), int(Instruction.SYNC_READ)
_ANY = -1  # expected-ID wildcard: a broadcast Ping, answered by whoever is there
CHECKSUM_ERROR_1 = 0x10  # 1.0 status error bit: the servo saw a bad checksum
_READS_1 = {int(p1.Instruction1.PING), int(p1.Instruction1.READ), int(p1.Instruction1.BULK_READ)}
_SYNC_WRITE_1 = int(p1.Instruction1.SYNC_WRITE)


class Record:
    """One parser event and what pairing found out about it (plain attributes, set when known)."""

    reply_to: Optional[int] = None
    latency_s: Optional[float] = None
    replies: Optional[List[int]] = None
    missing: Optional[List[int]] = None
    retry_of: Optional[int] = None
    unsolicited = False
    request = None  # the InstructionPacket a status answers, to decode its data
    status1: Optional[bool] = None  # a 1.0 packet that failed its checksum: taken for a status (True) or an instruction

    def __init__(self, index: int, event: Event, time: Optional[float]) -> None:
        self.index = index
        self.event = event
        self.time = time

    def __repr__(self) -> str:
        return f"Record({self.index}, {type(self.event).__name__} @{self.event.offset})"


class TimeIndex:
    """Stream offset -> time of the latest mark at or before it (queried in rising order).

    A mark is ``(offset, time)``: the time of the first byte of a row of
    bytes (a logic analyser's row, a read); a list of marks with a
    ``durations`` attribute (capture.logic_csv.DurationMarks) says how long
    each row lasted on the wire too. Each mark is kept as ``(offset, time,
    duration or None, bytes in the row)``.
    """

    def __init__(self) -> None:
        self._marks: Deque[Tuple[int, float, Optional[float], int]] = deque()

    def add(self, base: int, marks: Sequence[Tuple[int, float]], size: Optional[int] = None) -> None:
        """Marks of a chunk of ``size`` bytes starting at stream offset ``base`` (rows end at the next mark)."""
        if not marks:
            return
        durations = getattr(marks, "durations", None) or [None] * len(marks)
        ends = [mark[0] for mark in marks[1:]] + [size if size is not None else marks[-1][0] + 1]
        self._marks.extend(
            (base + mark[0], mark[1], duration, max(1, end - mark[0])) for mark, duration, end in zip(marks, durations, ends)
        )

    def at(self, offset: int) -> Optional[float]:
        marks = self._marks
        while len(marks) > 1 and marks[1][0] <= offset:
            marks.popleft()
        if marks and marks[0][0] <= offset:
            return marks[0][1]
        return None

    def end(self, offset: int, byte_s: Optional[float] = None) -> Optional[float]:
        """When the byte at ``offset`` ended on the wire, as well as the capture tells.

        Its row's end (time plus duration) when it is the row's last byte and
        the row has a duration; its start plus ``byte_s`` when its row is that
        byte alone; else the time of its row, as it is.
        """
        marks = self._marks
        while len(marks) > 1 and marks[1][0] <= offset:
            marks.popleft()
        if not marks or marks[0][0] > offset:
            return None
        start, time, duration, count = marks[0]
        if duration is not None and offset == start + count - 1:
            return time + duration
        if count == 1 and byte_s:
            return time + byte_s
        return time


class _Exchange:
    """An instruction waiting for its replies."""

    __slots__ = ("record", "expected", "flag_missing", "end_time", "failed", "raw", "is_read", "seen", "protocol")

    def __init__(self, record: Record, expected: List[int], flag_missing: bool, end_time: Optional[float], raw: Optional[bytes], is_read: bool,
                 protocol: int = 2) -> None:
        self.protocol = protocol
        self.record = record
        self.expected = expected
        self.flag_missing = flag_missing
        self.end_time = end_time
        self.failed = False
        self.raw = raw
        self.is_read = is_read
        self.seen = set() if expected == [_ANY] else None  # IDs that answered a broadcast Ping


def expected_replies1(packet: InstructionPacket1) -> List[int]:
    """IDs whose status packets a 1.0 instruction implies, in order (a broadcast: none; a Bulk Read: each ID listed)."""
    replies = p1.reply_lengths(packet)
    if replies is not None:
        return [servo_id for servo_id, _ in replies]
    if packet.servo_id == BROADCAST_ID or packet.instruction == _SYNC_WRITE_1:
        return []
    return [packet.servo_id]  # unknown or malformed: a servo answers with an Instruction or Range Error


def expected_replies(frame: Frame) -> List[int]:
    """IDs whose status packets ``frame`` (an instruction) implies, in order; [_ANY] for a broadcast Ping."""
    packet = frame.packet
    if packet.__class__ is InstructionPacket1:
        return expected_replies1(packet)
    code = packet.instruction
    reply = _REPLY_OF.get(code)
    if reply is None:  # unknown instruction: a servo answers it with Instruction Error
        return [] if packet.servo_id == BROADCAST_ID else [packet.servo_id]
    if reply is _ONE:
        if packet.servo_id == BROADCAST_ID:
            return [_ANY] if code == _PING else []
        return [packet.servo_id]
    if reply is _PER_ID:
        params = packet.params
        if code == _SYNC_READ:
            return list(params[4:]) if len(params) >= 5 else []
        return list(params[0::5]) if params and len(params) % 5 == 0 else []
    if reply is _COMBINED:
        return [BROADCAST_ID]
    return []


class RecordStream:
    """Bytes (and times) in, records out, in stream order. Push-based: ``feed``, ``expire``, ``close``."""

    def __init__(self, max_length: int = CAPTURE_MAX_LENGTH, hold_limit: int = HOLD_LIMIT, protocol: Protocol = 2,
                 byte_s: Optional[float] = None) -> None:
        self.parser = make_parser(protocol, max_length)
        self.byte_s = byte_s  # one byte's time on the wire (10 bits at the baud rate), when known: see TimeIndex.end
        self.hold_limit = hold_limit
        self.timeline: Optional[TimeIndex] = None
        self.bytes_in = 0
        self._index = 0
        self._open: Optional[_Exchange] = None
        self._held: List[Record] = []
        self._held_extra = 0  # replies of the open exchange counted but not held (capture.counting)
        self._last: Optional[Tuple[bytes, bool, int]] = None  # (raw, failed, index) of the last instruction
        self._answers_writes = set()  # IDs seen answering a non-read instruction (Status Return Level 2)
        self._answers_writes1 = set()  # the same for 1.0 (a line that mixes the protocols has an ID 1 in each)
        self._shapes: Dict[bytes, Tuple[int, Tuple[int, ...], bool, int]] = {}  # request bytes -> request_shape

    # ------------------------------------------------------------ input
    def feed(self, data: bytes, marks: Optional[List[Tuple[int, float]]] = None) -> List[Record]:
        """Records completed by ``data``; ``marks`` time its bytes (offsets within ``data``)."""
        if marks:
            if self.timeline is None:
                self.timeline = TimeIndex()
            self.timeline.add(self.bytes_in, marks, len(data))
        self.bytes_in += len(data)
        events = self.parser.feed(data)
        return self._push(events) if events else []

    def add_events(self, events: List[Event]) -> List[Record]:
        """Records for parser events already in hand (no bytes, no times)."""
        return self._push(events)

    def expire(self) -> List[Record]:
        """The line went quiet: close the open exchange (its missing replies are final)."""
        out: List[Record] = []
        if self._open is not None:
            self._close(out)
        return out

    def close(self) -> List[Record]:
        """End of the stream: the parser's last events, then the open exchange."""
        out = self._push(self.parser.close())
        if self._open is not None:
            self._close(out)
        return out

    # ------------------------------------------------------------ pairing
    def _push(self, events: List[Event]) -> List[Record]:
        # The hot path of --summary: the common case (a good reply the open exchange
        # expects) is handled inline; the rest goes to the methods below.
        out: List[Record] = []
        timeline = self.timeline
        # the shortcut below knows 2.0 only: with 1.0 packets about, the general path
        shortcut = timeline is None and not may_mix(self.parser) and (self._open is None or self._open.protocol == 2)
        index = self._index
        for event in events:
            record = _new(Record)  # no __init__ call; attribute stores keep 3.11's inline values
            record.index = index
            record.event = event
            record.time = timeline.at(event.offset) if timeline is not None else None
            index += 1
            if event.__class__ is Frame:
                packet = event.packet
                if packet.__class__ is StatusPacket:
                    exchange = self._open
                    servo_id = packet.servo_id
                    if (
                        exchange is not None
                        and exchange.is_read
                        and exchange.raw is not None
                        and exchange.expected
                        and exchange.expected[0] == servo_id  # the reply next in order
                        and packet.error & 0x7F != CRC_ERROR
                        and shortcut
                    ):
                        expected = exchange.expected
                        del expected[0]
                        request = exchange.record
                        record.reply_to = request.index
                        record.request = request.event.packet
                        request.replies.append(index - 1)
                        self._held.append(record)
                        if not expected:
                            self._close(out)
                    else:
                        self._status(record, servo_id, packet.error, True, out)
                elif packet.__class__ is StatusPacket1:
                    self._status(record, packet.servo_id, packet.error, True, out, 1)
                elif packet.__class__ is InstructionPacket1:
                    shortcut = False
                    self._instruction(record, event, out)
                else:
                    self._instruction(record, event, out)
            elif event.kind == BAD_CRC:
                if event.instruction == Instruction.STATUS:
                    self._status(record, event.servo_id, 0, False, out)
                else:
                    self._damaged_instruction(record, event, out)
            elif event.kind == BAD_CHECKSUM:
                shortcut = False
                self._damaged1(record, event, out)
            elif self._open is not None:
                self._held.append(record)
                if len(self._held) + self._held_extra >= self.hold_limit:
                    self._close(out)
            else:
                out.append(record)
        self._index = index
        return out

    def _end_time(self, event: Event) -> Optional[float]:
        timeline = self.timeline
        return timeline.end(event.offset + len(event.raw) - 1, self.byte_s) if timeline is not None else None

    def _instruction(self, record: Record, frame: Frame, out: List[Record]) -> None:
        if self._open is not None:
            self._close(out)
        raw = frame.raw
        last = self._last
        if last is not None and last[1] and last[0] == raw:
            record.retry_of = last[2]
        record.replies = []
        record.missing = []
        shape = self._shapes.get(raw)
        if shape is None:
            shape = self.request_shape(frame)
        if not shape[1]:
            self._last = (raw, False, record.index)
            out.append(record)
            return
        end_time = self._end_time(frame) if self.timeline is not None else None
        self._open = _Exchange(record, list(shape[1]), True, end_time, raw, shape[2], shape[3])
        self._held = [record]

    def request_shape(self, frame: Frame) -> Tuple[int, Tuple[int, ...], bool, int]:
        """``(ID, the IDs whose replies it implies in order, whether it is a read, protocol)`` of a request,
        kept by its bytes (a control loop sends the same request every cycle; a bounded cache)."""
        packet = frame.packet
        if packet.__class__ is InstructionPacket1:
            shape = (packet.servo_id, tuple(expected_replies(frame)), packet.instruction in _READS_1, 1)
        else:
            shape = (packet.servo_id, tuple(expected_replies(frame)), packet.instruction in _READS, 2)
        if len(self._shapes) >= SHAPE_LIMIT:
            self._shapes.clear()
        self._shapes[frame.raw] = shape
        return shape

    def _damaged_instruction(self, record: Record, bad: BadFrame, out: List[Record], protocol: int = 2) -> None:
        if self._open is not None:
            self._close(out)
        self._last = None
        record.replies = []
        record.missing = []
        if bad.servo_id is not None and bad.servo_id <= (MAX_ID if protocol == 2 else p1.MAX_ID_1):
            self._open = _Exchange(record, [bad.servo_id], False, self._end_time(bad), None, False, protocol)
            self._held = [record]
        else:
            out.append(record)

    def _damaged1(self, record: Record, bad: BadFrame, out: List[Record]) -> None:
        """A 1.0 packet that failed its checksum: a status the open exchange awaits, an instruction by its code, else a status."""
        exchange = self._open
        awaited = exchange is not None and exchange.protocol == 1 and bad.servo_id in exchange.expected
        record.status1 = awaited or bad.instruction not in p1.TITLES
        if record.status1:
            self._status(record, bad.servo_id, 0, False, out, 1)
        else:
            self._damaged_instruction(record, bad, out, 1)

    def _status(self, record: Record, servo_id: Optional[int], error: int, good: bool, out: List[Record], protocol: int = 2) -> None:
        exchange = self._open
        if exchange is not None and exchange.protocol == protocol:
            expected = exchange.expected
            if servo_id in expected:
                expected.remove(servo_id)
                answered = True
            elif expected and expected[0] == _ANY and servo_id not in exchange.seen:
                exchange.seen.add(servo_id)
                answered = True
            else:
                answered = False
        else:
            answered = False
        if answered:
            request = exchange.record
            record.reply_to = request.index
            request.replies.append(record.index)
            if good:
                if exchange.raw is not None:
                    record.request = request.event.packet
                if not exchange.is_read and exchange.raw is not None:
                    (self._answers_writes if protocol == 2 else self._answers_writes1).add(servo_id)
                if (error & 0x7F == CRC_ERROR) if protocol == 2 else (error & CHECKSUM_ERROR_1):
                    exchange.failed = True
            else:
                exchange.failed = True
            if record.time is not None and exchange.end_time is not None:
                record.latency_s = round(record.time - exchange.end_time, 9)
            self._held.append(record)
            if not expected:
                self._close(out)
            return
        if good:
            record.unsolicited = True
        if exchange is not None:
            self._held.append(record)
            if len(self._held) + self._held_extra >= self.hold_limit:
                self._close(out)
        else:
            out.append(record)

    def _close(self, out: List[Record]) -> None:
        exchange = self._open
        self._open = None
        request = exchange.record
        if exchange.flag_missing and exchange.expected:  # (request.missing is [] already)
            answers_writes = self._answers_writes if exchange.protocol == 2 else self._answers_writes1
            missing = [
                i for i in exchange.expected
                if i != _ANY and (exchange.is_read or i in answers_writes)
            ]
            request.missing = missing
            if missing:
                exchange.failed = True
        if exchange.raw is not None:
            self._last = (exchange.raw, exchange.failed, request.index)
        out.extend(self._held)
        self._held = []
        self._held_extra = 0


def record_batches(chunks: Iterable[Tuple[bytes, Optional[List[Tuple[int, float]]]]], max_length: int = CAPTURE_MAX_LENGTH,
                   protocol: Protocol = 2, byte_s: Optional[float] = None) -> Iterator[List[Record]]:
    """The records of a whole capture given as ``(bytes, marks)`` chunks, a list per chunk, streaming."""
    stream = RecordStream(max_length, protocol=protocol, byte_s=byte_s)
    for data, marks in chunks:
        records = stream.feed(data, marks)
        if records:
            yield records
    yield stream.close()


def iter_records(chunks: Iterable[Tuple[bytes, Optional[List[Tuple[int, float]]]]], max_length: int = CAPTURE_MAX_LENGTH,
                 protocol: Protocol = 2, byte_s: Optional[float] = None) -> Iterator[Record]:
    """Records for a whole capture given as ``(bytes, marks)`` chunks, streaming (``protocol``: 1, 2 or "auto";
    ``byte_s``: one byte's time on the wire, 10 / baud, to find where a request ends when the capture has no durations)."""
    # chain walks each batch in C: a generator resumed per record costs more than the counting
    return chain.from_iterable(record_batches(chunks, max_length, protocol, byte_s))
