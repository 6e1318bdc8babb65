"""Output without records (capture.templated) writes what the general path writes, byte for byte.

The general path: an entry per record (capture.decode.record_entry), written
by the writer's own entry_text. The stream path: TemplatedStream, which
writes the common exchanges straight from parser events through the
templates and hands everything else to the general path, as `dxl frame
decode` runs it when nothing is filtered. They are compared in every output
mode, with and without --units, on the fuzzers' hostile streams (cut
anywhere, any max_length, a small hold limit, times or none, 1.0 packets
mixed in), on exchanges that must be handed over, and on the bench's
reference streams (the installed command: tests/outside/test_capture_outputs.py).
"""

from __future__ import annotations

import io
import random
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dxlcli.capture import pairing, templated
from dxlcli.capture.decode import entry_is_clean, record_entry
from dxlcli.capture.shapes import ShapeRenderer
from dxlcli.capture.templated import TemplatedStream, write_chunks
from dxlcli.cli.cmd_frame import entry_writer
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from dxlcli.protocol import protocol1 as p1
from tests.capture.test_shapes import cut  # (bytes, marks) chunks, times or none
from tests.examples import examples
from tests.fuzz import generators
from tests.fuzz.test_decode_fuzz import NAMED, exchanges

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

ROOT = Path(__file__).resolve().parents[2]
MODES = ["text", "json", "jsonl"]
FUZZ = settings(max_examples=examples(200), deadline=None, suppress_health_check=[HealthCheck.too_slow])


def general(chunks, mode, units=False, max_length=1024, protocol=2, hold_limit=pairing.HOLD_LIMIT):
    """(output, records, every record clean) of the general path."""
    writer = entry_writer(mode)
    writer.out = io.StringIO()
    namer = stream_namer()
    stream = pairing.RecordStream(max_length, hold_limit, protocol)
    count, clean = 0, True
    for records in [stream.feed(data, marks) for data, marks in chunks] + [stream.close()]:
        for record in records:
            entry = record_entry(record, namer, units)
            clean = clean and entry_is_clean(entry)
            writer.write(entry)
            count += 1
    writer.close()
    return writer.out.getvalue(), count, clean


def written(chunks, mode, units=False, max_length=1024, protocol=2, hold_limit=pairing.HOLD_LIMIT, shapes=None):
    """(output, records, every record clean) of TemplatedStream, as `frame decode` runs it."""
    writer = entry_writer(mode)
    writer.out = io.StringIO()
    shapes = shapes or ShapeRenderer(writer.entry_text, mode != "text", stream_namer(), units)
    stream = TemplatedStream(shapes, max_length, protocol, hold_limit=hold_limit)
    for data, marks in chunks:
        writer.write_texts(stream.feed(data, marks))
    writer.write_texts(stream.close())
    writer.close()
    return writer.out.getvalue(), stream.count, shapes.clean


def hand_offs() -> bytes:
    """Exchanges the stream must hand to the general path, each met often enough to have its templates: a lost
    reply and its retry, a write unanswered by an ID that answers writes, a CRC Error status, replies out of
    order, one answering nothing, a broadcast ping, a reply of another size, a lost reply then another request
    (what follows is no retry), and one still open at the end."""
    read, write = encode(b.read(1, 132, 4)), encode(b.write(2, 116, b"\x00\x00\x00\x00"))
    position = encode_status(b.status(1, 0, b"\x01\x00\x00\x00"))
    acked = write + encode_status(b.status(2))
    out = (read + position) * 3 + read + read + position  # answered, then lost and retried
    out += acked * 3 + write  # ID 2 answers writes, then is silent
    out += read + encode_status(b.status(1, 0x03)) + read + position  # CRC Error, retried
    other, answer = encode(b.read(3, 132, 4)), encode_status(b.status(3, 0, bytes(4)))
    out += (other + answer) * 2 + other + read + position + other + answer  # lost, then not retried: another read between
    sync = encode(b.sync_read(132, 4, [1, 2, 3]))
    replies = [encode_status(b.status(i, 0, bytes(4))) for i in (1, 2, 3)]
    out += (sync + b"".join(replies)) * 3 + sync + replies[1] + replies[0] + replies[2]  # out of order
    out += sync + replies[0] + encode_status(b.status(9)) + replies[1] + replies[2]  # one answering nothing
    out += sync + replies[0] + encode_status(b.status(2, 0, bytes(2))) + replies[2]  # a reply of another size
    out += encode(b.ping(0xFE)) + encode_status(b.ping_reply(4, 1020, 52))
    out += (read + position) * 2 + read + position[:-1] + b"\x00"  # a reply with a bad CRC
    return out + sync + replies[0]  # still open at the end


def stream_path_events(monkeypatch) -> list:
    """Counts of the events TemplatedStream hands to the general path, as they are handed."""
    calls: list = []

    class Watched(pairing.RecordStream):
        def _push(self, events):
            calls.append(len(events))
            return pairing.RecordStream._push(self, events)

    monkeypatch.setattr(templated, "RecordStream", Watched)
    return calls


@FUZZ
@given(st.integers(0, 2**32), st.sampled_from(MODES), st.booleans(), st.sampled_from([pairing.HOLD_LIMIT, 3, 40]))
def test_hostile_streams_write_the_same(seed, mode, units, hold_limit):
    rng = random.Random(seed)
    data, cuts, max_length = generators.parser_input(rng)
    parts = [NAMED, exchanges(rng) * rng.randrange(1, 4), data]
    if rng.random() < 0.3:
        parts.insert(1, hand_offs())
    chunks = cut(b"".join(parts), cuts, timed=rng.random() < 0.2)
    options = dict(units=units, max_length=max(max_length, 16), hold_limit=hold_limit)
    assert written(chunks, mode, **options) == general(chunks, mode, **options)


@FUZZ
@given(st.integers(0, 2**32), st.sampled_from([1, 2, "auto"]), st.sampled_from(MODES))
def test_streams_with_protocol_1_packets_write_the_same(seed, protocol, mode):
    rng = random.Random(seed)
    data, cuts, _ = generators.parser_input(rng)
    one = p1.encode(p1.read(1, 43, 1)) + p1.encode_status(p1.status(1, 0, b"\x20")) + p1.encode(p1.ping(3))
    parts = [NAMED, exchanges(rng) * 2, one, data]
    rng.shuffle(parts)
    chunks = cut(b"".join(parts), cuts)
    assert written(chunks, mode, protocol=protocol) == general(chunks, mode, protocol=protocol)


@pytest.mark.parametrize("mode", MODES)
def test_the_hand_offs_write_the_same(mode, monkeypatch):
    data = NAMED + hand_offs() * 3
    for size in (1, 7, len(data)):
        chunks = cut(data, range(size, len(data), size))
        got = written(chunks, mode)
        assert got == general(chunks, mode)
    assert got[2] is False  # the bad CRC is seen, as the general path sees it
    handed = stream_path_events(monkeypatch)
    shapes = ShapeRenderer(entry_writer(mode).entry_text, mode != "text", stream_namer())
    written(cut(data, []), mode, shapes=shapes)
    assert 0 < sum(handed) < shapes.hits  # both paths wrote: the common exchanges from templates, the rest handed over


@pytest.mark.parametrize("name", ["pairs", "loop", "mixed"])
@pytest.mark.parametrize("mode", MODES)
def test_the_reference_streams_write_the_same_mostly_without_records(name, mode, monkeypatch):
    data = _bench(name, 60_000)
    chunks = cut(data, range(65536, len(data), 65536))
    units = name == "loop"
    assert written(chunks, mode, units) == general(chunks, mode, units)
    handed = stream_path_events(monkeypatch)
    got = written(chunks, mode, units)
    assert sum(handed) < (0.05 if name != "mixed" else 0.25) * got[1]  # the rest made no record


def test_a_capture_with_times_takes_the_general_path_and_writes_the_same(monkeypatch):
    data = NAMED + _bench("loop", 20_000)
    chunks = cut(data, range(500, len(data), 500), timed=True)
    handed = stream_path_events(monkeypatch)
    got = written(chunks, "jsonl")
    assert got == general(chunks, "jsonl")
    assert sum(handed) == got[1]  # latencies need the records


def test_write_chunks_counts_what_it_wrote():
    data = NAMED + hand_offs() * 2
    chunks = cut(data, range(100, len(data), 100))
    out: list = []
    writer = entry_writer("jsonl")
    shapes = ShapeRenderer(writer.entry_text, True, stream_namer())
    count = write_chunks(chunks, shapes, out.extend)
    assert count == len(out) == general(chunks, "jsonl")[1]


def _bench(name: str, size: int) -> bytes:
    sys.path.insert(0, str(ROOT / "bench"))
    import bench_decode

    return bench_decode.STREAMS[name][1](size)
