"""--summary's counting path (capture.counting) gives the general path's document, count for count.

The general path: records from capture.pairing counted by CaptureSummary.add_all.
The counting path: CountingStream, which makes no record for the common
exchanges and hands everything else to the general path. They are compared
on the fuzzers' hostile streams (cut anywhere, any max_length, a small hold
limit, times or none, 1.0 packets mixed in) and on the bench's reference
streams (`dxl frame decode --summary` itself: tests/outside/test_capture_outputs.py).
"""

from __future__ import annotations

import random
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dxlcli.capture import iter_records
from dxlcli.capture.counting import CountingStream, count_chunks
from dxlcli.capture.pairing import RecordStream
from dxlcli.capture.summary import CaptureSummary
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from dxlcli.protocol import protocol1 as p1
from tests.examples import examples
from tests.fuzz import generators
from tests.fuzz.test_decode_fuzz import NAMED, exchanges

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

ROOT = Path(__file__).resolve().parents[2]
FUZZ = settings(max_examples=examples(300), deadline=None, suppress_health_check=[HealthCheck.too_slow])


def general(chunks, max_length=1024, protocol=2, hold_limit=None):
    totals = CaptureSummary()
    if hold_limit is None:
        count = totals.add_all(iter_records(chunks, max_length, protocol))
    else:
        stream = RecordStream(max_length, hold_limit=hold_limit, protocol=protocol)
        count = 0
        for data, marks in chunks:
            count += totals.add_all(stream.feed(data, marks))
        count += totals.add_all(stream.close())
    return count, totals.document()


def counted(chunks, max_length=1024, protocol=2, hold_limit=None):
    totals = CaptureSummary()
    if hold_limit is None:
        return count_chunks(chunks, totals, max_length, protocol), totals.document()
    stream = CountingStream(totals, max_length, protocol, hold_limit=hold_limit)
    for data, marks in chunks:
        assert stream.feed(data, marks) == []
    assert stream.close() == []
    return stream.count, totals.document()


def cut(data, points, marks=False):
    points = sorted({0, len(data), *[c for c in points if c <= len(data)]})
    return [(data[a:z], [(0, a * 1e-5)] if marks else None) for a, z in zip(points, points[1:])]


def retries_and_silence() -> bytes:
    """Exchanges the counting path must close as the general path does: a lost reply and its retry, a write
    unanswered by an ID that answers writes, a CRC Error status, a reply out of order, one answering nothing."""
    read, write = encode(b.read(1, 132, 4)), encode(b.write(2, 116, b"\x00\x00\x00\x00"))
    out = read + read + encode_status(b.status(1, 0, b"\x01\x00\x00\x00"))  # lost, retried
    out += write + encode_status(b.status(2)) + write  # ID 2 answers writes, then is silent
    out += read + encode_status(b.status(1, 0x03)) + read + encode_status(b.status(1, 0, bytes(4)))  # CRC Error, retried
    out += encode(b.sync_read(132, 4, [1, 2, 3])) + encode_status(b.status(2, 0, bytes(4))) + encode_status(b.status(1, 0, bytes(4)))
    out += encode_status(b.status(9)) + encode(b.ping(0xFE)) + encode_status(b.ping_reply(4, 1020, 52))
    return out + encode(b.sync_read(132, 4, [1, 2]))  # still open at the end


@FUZZ
@given(st.integers(0, 2**32), st.sampled_from([None, 3, 40]), st.booleans())
def test_hostile_streams_count_the_same(seed, hold_limit, marks):
    rng = random.Random(seed)
    data, cuts, max_length = generators.parser_input(rng)
    data = NAMED + (exchanges(rng) + data if rng.random() < 0.7 else data)
    if rng.random() < 0.3:
        data = retries_and_silence() + data
    chunks = cut(data, cuts, marks and rng.random() < 0.3)
    assert counted(chunks, max(max_length, 16), hold_limit=hold_limit) == general(chunks, max(max_length, 16), hold_limit=hold_limit)


@FUZZ
@given(st.integers(0, 2**32), st.sampled_from([1, 2, "auto"]))
def test_streams_with_protocol_1_packets_count_the_same(seed, protocol):
    rng = random.Random(seed)
    data, cuts, _ = generators.parser_input(rng)
    one = p1.encode(p1.read(1, 43, 1)) + p1.encode_status(p1.status(1, 0, b"\x20")) + p1.encode(p1.ping(3))
    parts = [NAMED, exchanges(rng), one, data]
    rng.shuffle(parts)
    blob = b"".join(parts)
    chunks = cut(blob, cuts)
    assert counted(chunks, protocol=protocol) == general(chunks, protocol=protocol)


def test_the_hand_offs_count_the_same_and_are_tested():
    data = retries_and_silence() * 3
    for size in (1, 7, len(data)):
        chunks = cut(data, range(size, len(data), size))
        got = counted(chunks)
        assert got == general(chunks)
    doc = got[1]
    assert doc["retries"] == 6 and doc["missing_replies"] == 15 and doc["unsolicited_replies"] == 3  # each case was hit


def test_replies_counted_before_a_hand_off_count_towards_the_hold_limit():
    replies = [encode_status(b.status(i, 0, bytes(4))) for i in (1, 2, 3)]
    data = encode(b.sync_read(132, 4, [1, 2, 3])) + replies[0] + b"\x00\x01\x02" + replies[1] + replies[2]
    got = counted(cut(data, []), hold_limit=3)
    assert got == general(cut(data, []), hold_limit=3)
    assert got[1]["missing_replies"] == 2 and got[1]["unsolicited_replies"] == 2  # closed at the skipped run


def _bench(name: str, size: int) -> bytes:
    sys.path.insert(0, str(ROOT / "bench"))
    import bench_decode

    return bench_decode.STREAMS[name][1](size)


@pytest.mark.parametrize("name", ["pairs", "loop", "mixed"])
def test_the_reference_streams_count_the_same(name):
    data = _bench(name, 150_000)
    chunks = cut(data, range(65536, len(data), 65536))
    got = counted(chunks)
    assert got == general(chunks) and got[1]["packets"] > 5_000
