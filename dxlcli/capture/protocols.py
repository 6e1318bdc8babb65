"""Which protocol a capture speaks: the parser of ``--protocol 1|2|auto``.

    2     protocol.parser.StreamParser: Protocol 2.0 only (what dxl did before 1.0)
    1     protocol.parser1.StreamParser1("auto"): Protocol 1.0 only, instruction
          or status inferred (a 1.0 status has the shape of an instruction)
    auto  AutoParser: read as 2.0 until a well-formed 1.0 packet turns up in the
          bytes that are no 2.0 packet within the first ``WINDOW`` bytes; from
          the run of bytes that holds it on, both protocols
          (StreamParser1("auto", both=True)), to the end of the stream

A well-formed 1.0 packet: FF FF, an ID other than FF, a length of at least
2, and its checksum right (FF FF FD 00, a 2.0 header, has length 0). Only
bytes the 2.0 parser could not take are searched: the parameters of a 2.0
packet (a written -1 is FF FF FF FF) never count, nor a span that failed its
CRC. So a 2.0 capture gives exactly the 2.0 parser's events, whatever its
chunking, and a mixed one switches at the same byte however it is chunked.

``normalise`` reads the spellings of a choice (the CLI's `--protocol`, or
``DXL_PROTOCOL``, resolved by cli.context). Imports protocol and errors.
"""

from __future__ import annotations

from typing import Any, List, Optional, Tuple, Union

from dxlcli.protocol.numbers import parse_protocol
from dxlcli.protocol.parser import BAD_CRC, Event, Frame, StreamParser
from dxlcli.protocol.parser1 import StreamParser1

WINDOW = 1 << 16  # a 1.0 packet starting in the first 64 KiB switches auto to both protocols
CHOICES = ("1", "2", "auto")
Protocol = Union[int, str]  # 1, 2 or "auto" (or their spelling as text)
_HEADER2 = b"\xff\xff\xfd\x00"


def normalise(protocol: Protocol) -> Union[int, str]:
    """1, 2 or "auto" from any of ``1``, ``"1"``, ``"1.0"``, ``2``, ``"2"``, ``"2.0"``, ``"auto"``, None (auto).

    Raises:
        ValueError: anything else.
    """
    chosen = parse_protocol(protocol)
    return "auto" if chosen is None else chosen


def checksum_ok(data: bytes, idx: int, end: int) -> bool:
    return (~sum(data[idx + 2 : end - 1])) & 0xFF == data[end - 1]


def find_packet1(data: bytes, start: int = 0, stop: Optional[int] = None, before: Optional[int] = None) -> int:
    """Index of the first well-formed 1.0 packet lying wholly in ``data[start:stop]`` that starts before ``before``; -1 if none."""
    stop = len(data) if stop is None else stop
    before = stop if before is None else min(before, stop)
    idx = data.find(b"\xff\xff", start, stop)
    while 0 <= idx < before:
        if idx + 4 <= stop:
            servo_id, length = data[idx + 2], data[idx + 3]
            end = idx + 4 + length
            if servo_id != 0xFF and length >= 2 and end <= stop and checksum_ok(data, idx, end):
                return idx
        idx = data.find(b"\xff\xff", idx + 1, stop)
    return -1


class AutoParser:
    """A 2.0 stream parser that turns into the both-protocols one at the first 1.0 packet (see the module).

    The interface of the parsers it wraps: ``feed``, ``close``, ``buffered``,
    ``wanted``; ``mixed`` says whether it switched, ``switched_at`` where.
    """

    def __init__(self, max_length: int, window: int = WINDOW) -> None:
        self.max_length = max_length
        self.window = window
        self._active: Any = StreamParser(max_length)
        self.mixed = False
        self.switched_at: Optional[int] = None
        self._deciding = True  # still looking for a 1.0 packet
        self._pending = b""  # the bytes the 2.0 parser holds (not yet in an event), while deciding
        self._pending_at = 0  # their stream offset

    @property
    def buffered(self) -> int:
        return self._active.buffered

    @property
    def settled_2(self) -> Optional[StreamParser]:
        """The 2.0 parser every byte now goes to, once the window held no 1.0 packet; None while deciding or once
        mixed. Feeding it is feeding this parser (capture.counting gives it its counter)."""
        if self._deciding or self.mixed:
            return None
        return self._active

    def wanted(self) -> int:
        return self._active.wanted()

    def feed(self, data: bytes) -> List[Event]:
        if not self._deciding:
            return self._active.feed(data)
        events = self._active.feed(data)
        return self._decide(events, self._pending + bytes(data), final=False)

    def close(self) -> List[Event]:
        if not self._deciding:
            return self._active.close()
        events = self._active.close()
        self._deciding = False
        return self._decide(events, self._pending, final=True)

    # ------------------------------------------------------------ deciding
    def _decide(self, events: List[Event], held: bytes, final: bool) -> List[Event]:
        """``events`` of the 2.0 parser, which covered ``held`` from its start: as they are, or re-read from a 1.0 packet on."""
        start = self._pending_at
        covered = 0
        for event in events:
            covered = event.offset + len(event.raw) - start
        tail = held[covered:] if covered else held  # what the 2.0 parser still holds
        found = self._find(events, tail, start + covered, final)
        if found is not None:
            first, offset = found
            rest = b"".join(event.raw for event in events[first:]) + tail
            return events[:first] + self._switch(offset, rest, final)
        self._pending = tail
        self._pending_at = start + covered
        if self._pending_at >= self.window:
            self._deciding = False  # every byte of the window is in an event, and none was a 1.0 packet
            self._pending = b""
        return events

    def _find(self, events: List[Event], tail: bytes, tail_at: int, final: bool) -> Optional[Tuple[int, int]]:
        """``(index of the first event re-read, its offset)`` when a 1.0 packet is in the bytes no 2.0 packet took."""
        window = self.window
        run_first: Optional[int] = None  # the run of bytes no 2.0 packet took, in events
        run: List[bytes] = []
        run_at = 0
        for index, event in enumerate(events):
            if event.__class__ is Frame or event.kind == BAD_CRC:
                if run and self._holds(b"".join(run), run_at):
                    return run_first, run_at
                run_first, run = None, []
                continue
            if run_first is None:
                run_first, run_at = index, event.offset
            run.append(event.raw)
        # the held tail, up to the first 2.0 header in it (what follows may yet be a 2.0 packet's)
        cut = tail.find(_HEADER2)
        searched = tail if cut < 0 or final else tail[:cut]
        if run_first is None:
            run_first, run_at = len(events), tail_at
        joined = b"".join(run) + searched
        if joined and run_at < window and self._holds(joined, run_at):
            return run_first, run_at
        return None

    def _holds(self, data: bytes, at: int) -> bool:
        return at < self.window and find_packet1(data, before=self.window - at) >= 0

    def _switch(self, offset: int, rest: bytes, final: bool) -> List[Event]:
        parser = StreamParser1("auto", both=True, max_length_2=self.max_length)
        parser._base = offset  # its events' offsets are stream offsets, as the 2.0 parser's were
        self._active = parser
        self.mixed = True
        self.switched_at = offset
        self._deciding = False
        self._pending = b""
        events = parser.feed(rest)
        return events + parser.close() if final else events


def make_parser(protocol: Protocol, max_length: int) -> Any:
    """The stream parser of ``protocol`` (1, 2 or "auto"): StreamParser, StreamParser1 or AutoParser."""
    chosen = normalise(protocol)
    if chosen == 2:
        return StreamParser(max_length)
    if chosen == 1:
        return StreamParser1("auto", max_length_2=max_length)
    return AutoParser(max_length)


def may_mix(parser: Any) -> bool:
    """Whether ``parser`` may give 1.0 packets (pairing then leaves its 2.0-only shortcut)."""
    return parser.__class__ is not StreamParser and (parser.__class__ is not AutoParser or parser.mixed)
