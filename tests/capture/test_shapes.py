"""Templates of repeated packet shapes (capture.shapes) write what the general path writes, byte for byte.

The general path: an entry per record (capture.decode.record_entry), written
by the writer's own entry_text. The template path: capture.shapes'
ShapeRenderer, as `dxl frame decode` runs it when nothing is filtered. They
are compared in every output mode (text, --json, --format jsonl), with and
without --units, with and without times, on the fuzzers' hostile streams,
and the bench's reference streams (the installed command: tests/outside/test_capture_outputs.py).
"""

from __future__ import annotations

import io
import random
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dxlcli.capture.decode import record_entry
from dxlcli.capture.pairing import iter_records, record_batches
from dxlcli.capture.shapes import ShapeRenderer
from dxlcli.cli.cmd_frame import entry_writer
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from tests.examples import examples
from tests.fuzz import generators
from tests.fuzz.test_decode_fuzz import NAMED, exchanges

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

ROOT = Path(__file__).resolve().parents[2]
MODES = ["text", "json", "jsonl"]
FUZZ = settings(max_examples=examples(200), deadline=None, suppress_health_check=[HealthCheck.too_slow])


def cut(data, points, timed=False):
    """``(bytes, marks)`` chunks; ``timed``: a mark every 3 bytes, 10 us a byte, so replies get latencies."""
    points = sorted({0, len(data), *[c for c in points if c <= len(data)]})
    out = []
    for a, z in zip(points, points[1:]):
        marks = [(i - a, i * 1e-5) for i in range(a, z) if i % 3 == 0] if timed else None
        out.append((data[a:z], marks or None))
    return out


def general(chunks, mode, units=False):
    writer = entry_writer(mode)
    writer.out = io.StringIO()
    namer = stream_namer()
    for record in iter_records(chunks):
        writer.write(record_entry(record, namer, units))
    writer.close()
    return writer.out.getvalue()


def templated(chunks, mode, units=False):
    writer = entry_writer(mode)
    writer.out = io.StringIO()
    shapes = ShapeRenderer(writer.entry_text, mode != "text", stream_namer(), units)
    for records in record_batches(chunks):
        writer.write_texts(shapes.texts(records))
    writer.close()
    return writer.out.getvalue(), shapes.hits


def signed_and_odd() -> bytes:
    """Shapes whose output changes form with the value or stands apart: signed values (Present Current,
    Goal Position -1024), an error status, a stuffed reply, a Sync Write to a model and to an unknown ID."""
    out = encode(b.read(1, 126, 2)) + encode_status(b.status(1, 0, (65536 - 5).to_bytes(2, "little")))
    out += encode(b.read(1, 126, 2)) + encode_status(b.status(1, 0, (5).to_bytes(2, "little")))
    out += encode(b.read(2, 132, 4)) + encode_status(b.status(2, 0x80, (2**32 - 1024).to_bytes(4, "little")))
    out += encode(b.read(2, 132, 4)) + encode_status(b.status(2, 0, b"\xff\xff\xfd\x00"))  # stuffed
    out += encode(b.sync_write(116, 4, {1: (2**32 - 9).to_bytes(4, "little"), 2: (9).to_bytes(4, "little")}))
    out += encode(b.sync_write(116, 4, {1: (3).to_bytes(4, "little"), 7: (9).to_bytes(4, "little")}))
    return out


@FUZZ
@given(st.integers(0, 2**32), st.sampled_from(MODES), st.booleans(), st.booleans())
def test_hostile_streams_write_the_same(seed, mode, units, timed):
    rng = random.Random(seed)
    data, cuts, _ = generators.parser_input(rng)
    parts = [NAMED, exchanges(rng) * rng.randrange(1, 4), data]
    if rng.random() < 0.5:
        parts.insert(1, signed_and_odd() * 2)
    blob = b"".join(parts)
    chunks = cut(blob, cuts, timed)
    assert templated(chunks, mode, units)[0] == general(chunks, mode, units)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("units", [False, True])
def test_signed_stuffed_and_unknown_shapes_write_the_same(mode, units):
    data = NAMED + signed_and_odd() * 3
    for timed in (False, True):
        chunks = cut(data, range(40, len(data), 40), timed)
        got, hits = templated(chunks, mode, units)
        assert got == general(chunks, mode, units)
        assert hits > 0


def _bench(name: str, size: int) -> bytes:
    sys.path.insert(0, str(ROOT / "bench"))
    import bench_decode

    return bench_decode.STREAMS[name][1](size)


@pytest.mark.parametrize("name", ["pairs", "loop", "mixed"])
@pytest.mark.parametrize("mode", MODES)
def test_the_reference_streams_write_the_same_mostly_from_templates(name, mode):
    data = _bench(name, 60_000)
    chunks = cut(data, range(65536, len(data), 65536))
    got, hits = templated(chunks, mode, units=name == "loop")
    assert got == general(chunks, mode, units=name == "loop")
    packets = sum(1 for _ in iter_records(chunks))
    assert hits > (0.95 if name != "mixed" else 0.8) * packets  # the templates are what writes them


def test_a_renderer_a_template_cannot_follow_leaves_the_shape_to_the_general_path():
    writer = entry_writer("text")

    def shouting(entry):  # does to values what no slot can say
        return writer.entry_text(entry).upper() + str(hash(str(entry.get("offset"))) % 7)

    data = _bench("loop", 20_000)
    chunks = cut(data, [])
    shapes = ShapeRenderer(shouting, False, stream_namer())
    texts = [t for records in record_batches(chunks) for t in shapes.texts(records)]
    namer = stream_namer()
    assert texts == [shouting(record_entry(r, namer)) for r in iter_records(chunks)]
    assert shapes.hits == 0


@settings(max_examples=examples(300), deadline=None)
@given(st.binary(max_size=12), st.one_of(st.none(), st.integers(-40, 40)), st.one_of(st.none(), st.integers(-40, 40)))
def test_a_cut_of_hex_text_at_byte_bounds_is_the_same_cut_of_the_bytes(data, start, stop):
    from dxlcli.capture.shapes import _byte_bounds

    text, cut = data.hex(" ").upper(), slice(start, stop)
    bounds = _byte_bounds(cut)
    if bounds is not None:
        assert data[slice(*bounds)].hex(" ").upper() == text[cut]
    assert _byte_bounds(slice(-5, None)) == (-2, None)  # the CRC of a text block
    assert _byte_bounds(slice(1, None)) is None and _byte_bounds(slice(None, -4)) is None  # inside a byte, at a space
