"""--summary's counting in pure Python: the twin of the C speed-up's ``count_frames``.

Without the C speed-up, ``CountingStream`` (capture.counting) gives the
parser a ``PyCounter``: its ``count_frames`` walks the run of clean packets
at the parser's position and counts the common ones on the stream's state
list, exactly as ``count_frames`` in protocol/_speedups.c does, building no
event for them:

- a good, unstuffed 2.0 instruction (its implied replies by the rules of
  capture.pairing.expected_replies, but a broadcast Ping's), and
- a good, unstuffed status that is the reply next in order of the open
  exchange and is not a CRC Error status.

It stops at the first byte that is anything else and returns that position;
the parser then makes the event, and hands it (``CountingStream.hand``) to
the general path before counting goes on, so the counts are made in stream
order. What makes it faster than the events' path (2.3-2.8x fewer
instructions a byte on the bench streams, docs/performance.md section 8): no
objects per packet; a cache of the headers seen (bytes 1-8 as one number:
whether the parser takes the header, and its prefix CRC, in one lookup); a
cache of the instructions seen, by their bytes (a control loop sends the same
request every cycle: one lookup proves it clean, no CRC).

tests/capture/test_counting.py and test_count_loop.py hold the counts equal
to the general path's (and so to the C code's) on the hostile-stream fuzzers
and on streams made to stop it at each of its checks. Imports protocol and
capture.pairing.
"""

from __future__ import annotations

import struct
from typing import Any, Dict, List, Optional, Set, Tuple, Union

from dxlcli.capture.pairing import _ANY, _READS, CRC_ERROR, SHAPE_LIMIT, expected_replies
from dxlcli.protocol import Instruction
from dxlcli.protocol import crc as _crc
from dxlcli.protocol.crc import crc16_at, crc16_from, wide_table
from dxlcli.protocol.parser import _PREFIX_CRC, _WIDE_BUFFER, _prefix_crc, frame_of
from dxlcli.protocol.stuffing import STUFFED

# the slots of CountingStream's state list, in the C code's order (count_frames in protocol/_speedups.c)
_FAST, _LAST, _INDEX, _SIZE, _COUNT, _SENT, _STATUS, _WRITES, _RETRIES, _MISSING = range(10)
_HEAD = struct.Struct("<BQ").unpack_from  # the first FF; the next 8 bytes (FF FD 00 ID LEN LEN INST ERR) as one number
_MAGIC = 0x00FDFF  # FF FD 00 after the first FF, little-endian
_HEADS_LIMIT = 4096
_STATUS_CODE = int(Instruction.STATUS)
_BROADCAST = 0xFE
_NOT_COUNTED = None  # a known instruction this does not count (a broadcast Ping): the parser's
# what an instruction is to count: (the IDs it implies replies from, in order; whether it is a read), or _NOT_COUNTED
_Shape = Optional[Tuple[Tuple[int, ...], bool]]
# what a header is to count: (is a status, ID, LEN, the status counter's key (ID << 8 | ERR) or the instruction,
# the CRC of the packet's bytes 0-8 (a status) or 0-7 (an instruction))
_Head = Tuple[bool, int, int, int, int]


def close_early(sent: Any, retries: Any, missing: Any, answers_writes: Set[int], request_raw: bytes, retry: bool,
                expected: Tuple[int, ...], answered: int, is_read: bool) -> bool:
    """Count an exchange that closes before all its replies came (a new instruction, or the line went quiet):
    its request, its retry, and each reply missing from an ID that would have sent it; return whether it failed.
    Both counting paths' (PyCounter, CountingStream._close_fast), as the C code's close_exchange."""
    servo_id = request_raw[4]
    sent[(servo_id << 8) | request_raw[7]] += 1
    if retry:
        retries[servo_id] += 1
    failed = False
    for missing_id in expected[answered:]:
        if is_read or missing_id in answers_writes:  # a write unanswered by an ID that answers no writes is not missing
            missing[missing_id] += 1
            failed = True
    return failed


class PyCounter:
    """``count_frames(buf, pos, base, max_length, events, state) -> int``, as the C speed-up's, in Python."""

    __slots__ = ("_known", "_heads", "_max_length")

    def __init__(self) -> None:
        # a packet's bytes 1-8 as one number -> _Head, for the headers this counts at ``_max_length``; bounded
        # (an instruction's 9th byte is its first parameter, and a Sync Write's changes every cycle)
        self._heads: Dict[int, _Head] = {}
        self._max_length = -1
        # bytes of a clean, unstuffed 2.0 instruction -> _Shape; bounded as capture.pairing's shapes are
        self._known: Dict[bytes, _Shape] = {}

    def count_frames(self, buf: bytes, pos: int, base: int, max_length: int, events: List[object], state: list) -> int:
        """Count the common packets of the run of clean packets at ``buf[pos]``; return where it stopped."""
        fast = state[_FAST]
        if events or fast is False:  # an event pending, or the general path holds the exchange: not here
            return pos
        sent, status = state[_SENT], state[_STATUS]
        if fast is not None:
            request, request_index, retry, expected, answered, is_read = fast
            request_raw, request_at = request.raw, -1
            waiting = len(expected) - answered
        else:
            request = None
            request_raw, request_at, request_index, retry, expected, answered, is_read = b"", -1, 0, False, (), 0, False
            waiting = 0
        last = state[_LAST]
        last_raw, last_failed, last_index = last if last is not None else (b"", False, 0)
        has_last = last is not None
        index = state[_INDEX]
        known = self._known
        if max_length != self._max_length:
            self._heads.clear()
            self._max_length = max_length
        heads = self._heads
        head = _HEAD
        n = len(buf)
        wide = _crc._WIDE if _crc._WIDE is not None or n < _WIDE_BUFFER else wide_table()  # as the parser does
        find = buf.find
        size = count = 0
        stuff_at = -1  # the first FF FF FD FD at or after the packet's INST (n: none)
        open_ = fast is not None
        while pos + 10 <= n:
            first, header = head(buf, pos)
            if first != 0xFF:
                break
            info = heads.get(header)
            if info is None:
                info = self._header(buf, pos, header, max_length)
                if info is None:
                    break
            is_status, servo_id, length, code, crc = info
            end = pos + 7 + length
            if end > n:
                break
            if is_status:
                if not waiting or expected[answered] != servo_id:
                    break
                # the CRC: the header prefix's from the cache, then the rest (the parser's step)
                stop = end - 2
                if crc16_from(buf, pos + 9, stop, crc, wide) != buf[stop] | (buf[stop + 1] << 8):
                    break
                if servo_id != _BROADCAST:  # a fast reply (status from 0xFE) is sent unstuffed
                    if stuff_at < pos + 7:
                        stuff_at = find(STUFFED, pos + 7)
                        if stuff_at < 0:
                            stuff_at = n
                    if stuff_at + 4 <= stop:
                        break  # stuffed: the parser's, as in the C twin (the counts would not differ: its data is not counted)
                status[code] += 1
                size += end - pos
                count += 1
                index += 1
                answered += 1
                waiting -= 1
                if not is_read:
                    state[_WRITES].add(servo_id)
                if not waiting:  # every reply in: the exchange closes, not failed
                    sent[(request_raw[4] << 8) | request_raw[7]] += 1
                    size += len(request_raw)
                    count += 1
                    if retry:
                        retries = state[_RETRIES]
                        retries[request_raw[4]] += 1
                    has_last, last_raw, last_failed, last_index = True, request_raw, False, request_index
                    open_ = False
                    request = None
                pos = end
                continue
            raw = buf[pos:end]
            shape = known.get(raw, False)  # seen before: clean and unstuffed, no CRC to check
            if shape is False:
                shape = self._learn(buf, pos, raw, servo_id, length, code, crc)
                if shape is False:
                    break
            if shape is None:  # a broadcast Ping: the general path (any ID may answer)
                break
            if open_:
                last_failed = close_early(sent, state[_RETRIES], state[_MISSING], state[_WRITES], request_raw, retry,
                                          expected, answered, is_read)
                size += len(request_raw)
                count += 1
                has_last, last_raw, last_index = True, request_raw, request_index
                open_ = False
                request = None
            is_retry = has_last and last_failed and last_raw == raw
            implied, reads = shape
            if implied:  # counted when it closes (or by the general path, if it is handed over)
                open_, request_raw, request_at, request_index, retry = True, raw, pos, index, is_retry
                expected, answered, waiting, is_read = implied, 0, len(implied), reads
            else:  # nothing to wait for: counted now
                sent[(servo_id << 8) | code] += 1
                size += end - pos
                count += 1
                if is_retry:
                    retries = state[_RETRIES]
                    retries[servo_id] += 1
                has_last, last_raw, last_failed, last_index = True, raw, False, index
            index += 1
            pos = end
        if open_:
            if request is None or request.raw is not request_raw:
                request = frame_of(buf, request_at, request_at + len(request_raw), base)
            state[_FAST] = (request, request_index, retry, expected, answered, is_read)
        else:
            state[_FAST] = None
        state[_LAST] = (last_raw, last_failed, last_index) if has_last else None
        state[_INDEX] = index
        state[_SIZE] += size
        state[_COUNT] += count
        return pos

    def _header(self, buf: bytes, pos: int, header: int, max_length: int) -> Optional[_Head]:
        """What ``_heads`` keeps of the header at ``buf[pos]`` (``header``: its bytes 1-8), or None: one the parser
        rejects, a status too short or answering a bad CRC (CRC Error), all left to the parser."""
        servo_id, length, code, error = (header >> 24) & 0xFF, (header >> 32) & 0xFFFF, (header >> 48) & 0xFF, header >> 56
        if header & 0xFFFFFF != _MAGIC or servo_id == 0xFD or servo_id == 0xFF or length > max_length or length < 3:
            return None
        if code == _STATUS_CODE:
            if length < 4 or error & 0x7F == CRC_ERROR:
                return None
            key = (servo_id << 32) | (length << 16) | (error << 8) | 0x55  # the parser's key for the prefix CRC
            crc = _PREFIX_CRC.get(key)
            info = (True, servo_id, length, (servo_id << 8) | error, crc if crc is not None else _prefix_crc(buf, pos, key, pos + 9))
        else:
            key = (servo_id << 32) | (length << 16) | code
            crc = _PREFIX_CRC.get(key)
            info = (False, servo_id, length, code, crc if crc is not None else _prefix_crc(buf, pos, key, pos + 8))
        heads = self._heads
        if len(heads) >= _HEADS_LIMIT:
            heads.clear()
        heads[header] = info
        return info

    def _learn(self, buf: bytes, pos: int, raw: bytes, servo_id: int, length: int, instruction: int,
               crc: int) -> Union[_Shape, bool]:
        """What the instruction ``raw`` at ``buf[pos]`` is to count, kept by its bytes once it proved clean and
        unstuffed: its implied replies and whether it is a read, or _NOT_COUNTED (a broadcast Ping); False
        when it is not clean or is stuffed (the parser's). ``crc``: that of its bytes 0-7."""
        stop = pos + 5 + length
        if crc16_at(buf, pos + 8, stop, crc) != buf[stop] | (buf[stop + 1] << 8):
            return False
        if buf.find(STUFFED, pos + 7, stop) >= 0:
            return False
        implied = expected_replies(frame_of(buf, pos, stop + 2, 0))  # (once per new request bytes: cached below)
        shape = _NOT_COUNTED if implied == [_ANY] else (tuple(implied), instruction in _READS)
        known = self._known
        if len(known) >= SHAPE_LIMIT:
            known.clear()
        known[raw] = shape
        return shape
