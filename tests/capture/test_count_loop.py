"""capture.count_loop, --summary's pure-Python counter: the general path's counts, and it does count.

Each stream below is made to stop the counter at one of its checks (a header
it has seen but a first byte changed, a bad CRC behind a known header, a
stuffed status or instruction, a CRC Error status, a broadcast Ping, a fast
reply carrying FF FF FD unstuffed, an unknown instruction, a reply out of
order). Each is compared with the general path in every chunking, with the
C speed-up and in pure Python (``both_parsers``); in pure Python the counts
come from ``PyCounter``, so this holds three paths equal. The hostile-stream
fuzzers of test_counting.py run the same comparison on random streams.
"""

from __future__ import annotations

import struct

import pytest

from dxlcli.capture import counting
from dxlcli.capture.count_loop import PyCounter
from dxlcli.protocol import InstructionPacket, StreamParser
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from dxlcli.protocol.fast import encode_fast_reply
from dxlcli.protocol.parser import parse_all
from tests.capture.test_counting import _bench, counted, cut, general

pytestmark = pytest.mark.usefixtures("both_parsers")

READ = encode(b.read(1, 132, 4))


def reply(servo_id: int = 1, position: int = 100, error: int = 0) -> bytes:
    return encode_status(b.status(servo_id, error, struct.pack("<i", position) if not error else b""))


def flip(packet: bytes, at: int) -> bytes:
    return packet[:at] + bytes([packet[at] ^ 0x01]) + packet[at + 1 :]


STOPS = {
    # the same status header after one counted, its first FF changed: not a packet start
    "first byte": READ + reply() + READ + b"\xfe" + reply()[1:] + READ + reply(),
    # a header counted before, the CRC wrong
    "bad crc, known header": READ + reply(1, 5) + READ + flip(reply(1, 6), -1) + READ + reply(1, 7),
    # a status whose data holds FF FF FD: stuffed on the wire
    "stuffed status": READ + reply(1, 0x00FDFFFF) + READ + reply(1, 3),
    # an instruction whose data holds FF FF FD, and its reply
    "stuffed write": encode(b.write(1, 116, b"\xff\xff\xfd\x00")) + encode_status(b.status(1)) + READ + reply(),
    "crc error status": READ + reply(1, error=0x03) + READ + reply(),
    "broadcast ping": encode(b.ping(0xFE)) + encode_status(b.ping_reply(1, 1020, 52)) + encode_status(b.ping_reply(2, 1020, 52)) + READ + reply(),
    # a fast reply is sent unstuffed: FF FF FD in its data is no stuffing
    "fast reply": encode(b.fast_sync_read(132, 4, [1, 2])) + encode_fast_reply([(1, 0, b"\xff\xff\xfd\x00"), (2, 0, bytes(4))]) + READ + reply(),
    # an unknown instruction: the servo answers it (Instruction Error)
    "unknown instruction": encode(InstructionPacket(3, 0x77, b"\x01")) + encode_status(b.status(3, 0x02)) + READ + reply(),
    "out of order": encode(b.sync_read(132, 4, [1, 2])) + reply(2) + reply(1) + READ + reply(),
    # a retry that is lost too, closed by the next retry (counted as a retry when it closes early)
    "retry unanswered": READ + READ + READ + reply(),
    "too short a status": READ + b"\xff\xff\xfd\x00\x01\x03\x00\x55\x00" + READ + reply(),
}


@pytest.mark.parametrize("name", sorted(STOPS))
def test_each_stop_counts_as_the_general_path(name):
    data = STOPS[name] * 2
    for size in (1, 5, 13, len(data)):
        chunks = cut(data, range(size, len(data), size))
        assert counted(chunks) == general(chunks), f"{name}, chunks of {size}"


def test_a_packet_longer_than_max_length_is_not_counted_though_its_header_was():
    data = READ + reply()  # LEN 7 and 8
    counter = PyCounter()

    def count(max_length: int) -> int:
        state = [None, None, 0, 0, 0, *counting_arrays(), set(), {}, {}]
        return counter.count_frames(data, 0, 0, max_length, [], state)

    assert count(1024) == len(data)  # both counted (and their headers kept)
    assert count(7) == len(READ)  # the reply is past max_length: the parser's
    assert count(6) == 0
    assert count(1024) == len(data)


def counting_arrays():
    from array import array

    return array("q", bytes(8 << 16)), array("q", bytes(8 << 16))


def watched_events(monkeypatch) -> list:
    """The events the parser builds while a CountingStream counts (all pass CountingStream._push): the packets
    its counter left to the events' path."""
    events = []
    real = counting.CountingStream._push

    def push(self, batch):
        events.extend(batch)
        return real(self, batch)

    monkeypatch.setattr(counting.CountingStream, "_push", push)
    return events


@pytest.mark.parametrize("name", ["pairs", "loop"])
def test_the_counter_counts_almost_every_packet_itself(name, monkeypatch):
    data = _bench(name, 100_000)
    chunks = cut(data, range(65536, len(data), 65536))
    handed = watched_events(monkeypatch)
    got = counted(chunks)
    monkeypatch.undo()
    assert got == general(chunks)
    packets = len(parse_all(data))
    assert got[1]["packets"] >= packets - 1 and len(handed) < packets * 0.02, (len(handed), packets)


def test_without_the_c_counter_the_parser_gets_the_python_one(both_parsers):
    from dxlcli.capture.summary import CaptureSummary
    from dxlcli.protocol import accel

    stream = counting.CountingStream(CaptureSummary())
    stream.feed(READ)
    hook = stream._hook
    if both_parsers == "python":
        assert hook.count_frames.__self__.__class__ is PyCounter
    else:
        assert hook.count_frames is accel.count_frames
    assert isinstance(stream.parser, StreamParser)


def test_fast_replies_are_counted_without_the_general_path(monkeypatch):
    # FF FF FD FD in a fast reply's data is no stuffing (it is sent unstuffed): the counter takes it
    cycle = encode(b.fast_sync_read(132, 4, [1, 2])) + encode_fast_reply([(1, 0, b"\xff\xff\xfd\xfd"), (2, 0, bytes(4))])
    chunks = cut(cycle * 200, [])
    handed = watched_events(monkeypatch)
    got = counted(chunks)
    monkeypatch.undo()
    assert got == general(chunks) and got[1]["packets"] == 400
    assert len(handed) <= 2  # (with the C speed-up: its first request and reply, events before it counts)


def test_a_small_capture_is_counted_without_building_the_wide_crc_table(both_parsers):
    # the 65536-entry table costs 5-45 ms to build: not for a capture of a few packets (as the parser)
    import subprocess
    import sys

    if both_parsers == "c":
        pytest.skip("a pure-Python process: run once, with the pure-Python half")

    code = (
        "from dxlcli.capture.counting import count_chunks\n"
        "from dxlcli.capture.summary import CaptureSummary\n"
        "from dxlcli.protocol import crc\n"
        f"data = {(READ + reply()) * 3!r}\n"
        "totals = CaptureSummary()\n"
        "print(count_chunks([(data, None)], totals), totals.document()['packets'], crc._WIDE is None)\n"
    )
    env = {**__import__("os").environ, "DXLCLI_PURE_PYTHON": "1"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60, check=True)
    assert out.stdout.split() == ["6", "6", "True"]


@pytest.mark.parametrize("name", ["pairs", "loop"])
def test_with_protocol_auto_the_parser_counts_once_the_capture_proved_2_0(name, monkeypatch):
    # `dxl frame decode`'s default: the first 64 KiB decide (events), then its 2.0 parser counts
    data = _bench(name, 400_000)
    chunks = cut(data, range(65536, len(data), 65536))
    handed = watched_events(monkeypatch)
    got = counted(chunks, protocol="auto")
    monkeypatch.undo()
    assert got == general(chunks, protocol="auto")
    assert len(handed) < len(parse_all(data)) * 0.4  # the first two chunks, about a third


def test_with_protocol_auto_a_1_0_packet_in_the_window_keeps_the_events_path(monkeypatch):
    from dxlcli.protocol import protocol1 as p1

    data = p1.encode(p1.read(1, 43, 1)) + p1.encode_status(p1.status(1, 0, b"\x20")) + _bench("loop", 200_000)
    chunks = cut(data, range(65536, len(data), 65536))
    handed = watched_events(monkeypatch)
    got = counted(chunks, protocol="auto")
    monkeypatch.undo()
    assert got == general(chunks, protocol="auto")
    assert len(handed) == got[0]  # mixed: every packet an event (and record)
