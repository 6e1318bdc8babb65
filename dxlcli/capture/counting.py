"""--summary without records: the common exchanges counted straight from parser events.

`dxl frame decode --summary` needs counters, not records. A
``CountingStream`` is a ``RecordStream`` (capture.pairing) whose ``_push``
counts the common events into a ``CaptureSummary`` itself, making no Record
and no _Exchange for them:

- a good 2.0 instruction: the replies it implies come from a small cache
  keyed by its bytes (RecordStream.request_shape: a control loop sends the
  same request every cycle), and the open exchange is kept as a few plain
  values;
- a good 2.0 status that is the reply next in order of that exchange.

Better still, the parser counts the same packets inside its run of clean
packets, on this stream's own state (a list: count_loop's ``_FAST`` ...
``_MISSING``), so that no event is built for them at all: with the C
speed-up its ``count_frames`` (protocol/_speedups.c), else count_loop's
``PyCounter``, its pure-Python twin. The parser hands the events it does
build to ``hand`` before each run it counts, so every count is made in
stream order.

Anything else goes to the general path, RecordStream's own methods, after
the open exchange has been handed to it as the Record and _Exchange it
would have built: a damaged packet, skipped bytes, a reply out of order or
answering nothing, a CRC Error status, a broadcast Ping, a 1.0 packet, or a
capture with times (latency needs the records). The records it makes are
counted by ``CaptureSummary.add_all``. So the document is the general
path's, count for count (tests/capture/test_counting.py compares them on the
hostile-stream fuzzers and the reference captures). Imports protocol and
capture.
"""

from __future__ import annotations

from array import array
from typing import Any, List, Optional, Tuple

from dxlcli.capture.count_loop import _COUNT, _FAST, _INDEX, _LAST, _SIZE, PyCounter, close_early
from dxlcli.capture.pairing import _ANY, _READS, _REPLY_OF, CAPTURE_MAX_LENGTH, CRC_ERROR, HOLD_LIMIT, _Exchange, Record, RecordStream
from dxlcli.capture.protocols import AutoParser, Protocol, may_mix
from dxlcli.capture.summary import CaptureSummary
from dxlcli.protocol import Frame, Instruction, InstructionPacket, Reply, StatusPacket, StreamParser, accel

_KINDS = {Reply.NONE: 0, Reply.ONE: 1, Reply.PER_ID: 2, Reply.COMBINED: 3}
_configured: List[bool] = []


def _configure() -> Optional[bool]:
    """Give the C speed-up the tables it implies replies from (pairing's own); None without it."""
    if accel.count_frames is None or accel.configure_counting is None:
        return None
    if not _configured:
        kinds = bytes(_KINDS[_REPLY_OF[code]] if code in _REPLY_OF else 4 for code in range(256))
        reads = bytes(1 if code in _READS else 0 for code in range(256))
        accel.configure_counting(kinds, reads, int(Instruction.SYNC_READ), int(Instruction.PING))
        _configured.append(True)
    return True

_new = object.__new__
_NO_COUNTS = array("q", bytes(8 << 8))  # one ID's block of counts, zeroed
# the open exchange while it is counted here: (request frame, its index, whether it retries the last one,
# the IDs it expects in order, how many have answered, whether it is a read); None when there is none
_Open = Optional[Tuple[Frame, int, bool, Tuple[int, ...], int, bool]]


class _Hook:
    """What the parser counts with: ``count_frames`` (the C speed-up's or count_loop's), its ``state``, and
    ``hand(events)`` (CountingStream.hand)."""

    __slots__ = ("count_frames", "state", "hand")

    def __init__(self, count_frames: Any, state: list, hand: Any) -> None:
        self.count_frames = count_frames
        self.state = state
        self.hand = hand


class CountingStream(RecordStream):
    """Bytes in, counts out: ``feed``/``expire``/``close`` return no records, ``totals`` holds the counts."""

    def __init__(self, totals: CaptureSummary, max_length: int = CAPTURE_MAX_LENGTH, protocol: Protocol = 2,
                 byte_s: Optional[float] = None, hold_limit: int = HOLD_LIMIT) -> None:
        super().__init__(max_length, hold_limit, protocol, byte_s)
        self.totals = totals
        self.count = 0  # records counted (events taken)
        self._fast: _Open = None
        self._state: Optional[list] = None  # the parser's counter's state (_counting_state), once it counts
        self._hook: Optional[_Hook] = None  # what the parser is given: that state and ``hand``
        # counts of both the Python and the C counting, until merged: [ID << 8 | instruction] -> instructions,
        # [ID << 8 | error] -> statuses answering in order
        self._sent_counts = array("q", bytes(8 << 16))
        self._status_counts = array("q", bytes(8 << 16))

    # ------------------------------------------------------------ input
    def feed(self, data: bytes, marks: Optional[List[Tuple[int, float]]] = None) -> List[Record]:
        """Count what ``data`` completes; the parser's counter counts the common packets itself.

        The parser hands over (``hand``) the events it made before each run of
        packets it counts, so that they are counted in stream order; while the
        general path holds an exchange, the counter counts nothing (``_FAST`` is
        False), so each packet goes to the general path until the exchange closes.
        """
        parser = self.parser
        if parser.__class__ is AutoParser:  # --protocol auto, the default: once it settled on 2.0, its 2.0 parser
            parser = parser.settled_2
        if marks or self.timeline is not None or parser.__class__ is not StreamParser:
            return super().feed(data, marks)
        self._counting_state()
        self.bytes_in += len(data)
        self._to_state()
        parser.counting = self._hook
        try:
            events = parser.feed(data)
        finally:
            parser.counting = None
            self._from_state()
        return self._push(events) if events else []

    def hand(self, events: List[Any]) -> None:
        """The parser's events before a run it counts: counted now, in order."""
        self._from_state()
        self._push(events)
        self._to_state()

    def _to_state(self) -> None:
        state = self._state
        state[_FAST] = False if self._open is not None else self._fast
        state[_LAST], state[_INDEX] = self._last, self._index

    def _from_state(self) -> None:
        state = self._state
        if state[_FAST] is not False:
            self._fast = state[_FAST]
        self._last, self._index = state[_LAST], state[_INDEX]
        self.totals.bytes += state[_SIZE]
        self.count += state[_COUNT]
        state[_SIZE] = state[_COUNT] = 0

    def _counting_state(self) -> list:
        """The state the parser's counter counts into (the C code's layout: _FAST ... _MISSING); made on first use,
        with the C speed-up's counter where it is in use, else count_loop's."""
        if self._state is None:
            count_frames = accel.count_frames if _configure() else PyCounter().count_frames
            totals = self.totals
            self._state = [None, None, 0, 0, 0, self._sent_counts, self._status_counts, self._answers_writes,
                           totals._retries, totals._missing]
            self._hook = _Hook(count_frames, self._state, self.hand)
        return self._state

    def expire(self) -> List[Record]:
        self._finish()
        self._count(super().expire())
        self._merge()
        return []

    def close(self) -> List[Record]:
        self._push(self.parser.close())  # (parser.counting is None here: the last events are the Python code's)
        return self.expire()

    # ------------------------------------------------------------ counting
    def _push(self, events: List[Any]) -> List[Record]:
        if self.timeline is not None or may_mix(self.parser):
            self._hand_over()
            self._count(RecordStream._push(self, events))
            return []
        general: List[Record] = []  # records the general path made, counted below
        sent, status, shapes = self._sent_counts, self._status_counts, self._shapes
        answers_writes = self._answers_writes
        fast = self._fast
        if fast is not None:
            request, request_index, retry, expected, answered, is_read = fast
        else:
            request = None
            request_index, retry, expected, answered, is_read = 0, False, (), 0, False
        index, last, size, taken = self._index, self._last, 0, 0
        for event in events:
            if event.__class__ is Frame:
                packet = event.packet
                cls = packet.__class__
                if cls is StatusPacket:
                    if (request is not None and answered < len(expected) and expected[answered] == packet.servo_id
                            and packet.error & 0x7F != CRC_ERROR):
                        key = packet.servo_id << 8 | packet.error
                        status[key] += 1
                        size += len(event.raw)
                        index += 1
                        taken += 1
                        answered += 1
                        if not is_read:
                            answers_writes.add(packet.servo_id)
                        if answered == len(expected):  # every reply in: the exchange closes
                            key = request.packet.servo_id << 8 | request.packet.instruction
                            sent[key] += 1
                            if retry:
                                self.totals._retries[request.packet.servo_id] += 1
                            last = (request.raw, False, request_index)
                            size += len(request.raw)
                            taken += 1
                            request = None
                        continue
                elif cls is InstructionPacket:
                    raw = event.raw
                    shape = shapes.get(raw)
                    if shape is None:
                        shape = self.request_shape(event)
                    if not shape[1] or shape[1][0] != _ANY:  # a broadcast Ping: the general path (any ID may answer)
                        if request is not None:
                            last = self._close_fast(request, request_index, retry, expected, answered, is_read)
                            request = None
                        elif self._open is not None:
                            self._close(general)
                            last = self._last
                        retry = last is not None and last[1] and last[0] == raw
                        if shape[1]:  # counted when it closes (or by the general path, if it is handed over)
                            request, request_index, expected, answered, is_read = event, index, shape[1], 0, shape[2]
                        else:  # nothing to wait for: counted now
                            size += len(raw)
                            taken += 1
                            key = packet.servo_id << 8 | packet.instruction
                            sent[key] += 1
                            if retry:
                                self.totals._retries[packet.servo_id] += 1
                            last = (raw, False, index)
                        index += 1
                        continue
            # anything else: the general path, with the open exchange handed over as it would have built it
            self._index, self._last = index, last
            if request is not None:
                self._open_general(request, request_index, retry, expected, answered, is_read)
                request = None
            general += RecordStream._push(self, [event])
            index, last = self._index, self._last
        self._index, self._last = index, last
        self._fast = (request, request_index, retry, expected, answered, is_read) if request is not None else None
        self.totals.bytes += size
        self.count += taken
        self._count(general)
        return []

    def _close_fast(self, request: Frame, request_index: int, retry: bool, expected: Tuple[int, ...], answered: int,
                    is_read: bool) -> Tuple[bytes, bool, int]:
        """Close the exchange counted here before all its replies came (as RecordStream._close): the new ``_last``."""
        totals = self.totals
        failed = close_early(self._sent_counts, totals._retries, totals._missing, self._answers_writes, request.raw, retry,
                             expected, answered, is_read)
        totals.bytes += len(request.raw)
        self.count += 1
        return (request.raw, failed, request_index)

    def _open_general(self, request: Frame, request_index: int, retry: bool, expected: Tuple[int, ...], answered: int,
                      is_read: bool) -> None:
        """The exchange counted here as RecordStream would hold it: its Record and _Exchange, the replies already counted."""
        record = _new(Record)
        record.index, record.event, record.time = request_index, request, None
        record.replies, record.missing = [], []
        if retry:
            record.retry_of = self._last[2]
        self._open = _Exchange(record, list(expected[answered:]), True, None, request.raw, is_read)
        self._held = [record]
        self._held_extra = answered  # replies counted here, held there: they count towards the hold limit

    def _hand_over(self) -> None:
        fast, self._fast = self._fast, None
        if fast is not None:
            self._open_general(*fast)

    def _finish(self) -> None:
        """The line went quiet or the stream ended: close the exchange counted here."""
        fast, self._fast = self._fast, None
        if fast is not None:
            self._last = self._close_fast(*fast)

    def _count(self, records: List[Record]) -> None:
        if records:
            self.count += self.totals.add_all(records)

    def _merge(self) -> None:
        """Hand the counts kept here by small integer keys to the summary's own counters."""
        for counts, into, extra in ((self._sent_counts, self.totals._sent, ()), (self._status_counts, self.totals._status, (False,))):
            for servo_id in range(256):  # a block of 256 keys per ID: most IDs have none (a loop over all 65536 took 30 ms)
                start = servo_id << 8
                block = counts[start : start + 256]
                if block.count(0) == 256:
                    continue
                for low, count in enumerate(block):
                    if count:
                        into[(servo_id, low) + extra] += count
                counts[start : start + 256] = _NO_COUNTS


def count_chunks(chunks: Any, totals: CaptureSummary, max_length: int = CAPTURE_MAX_LENGTH, protocol: Protocol = 2,
                 byte_s: Optional[float] = None) -> int:
    """Count a whole capture given as ``(bytes, marks)`` chunks into ``totals``; return how many records it held."""
    stream = CountingStream(totals, max_length, protocol, byte_s)
    for data, marks in chunks:
        stream.feed(data, marks)
    stream.close()
    return stream.count
