"""The parser's optional C speed-up gives the same events as the pure-Python parser.

Differential: the same stream, in the same chunking, through both paths, on
clean, damaged and hostile input; the events must be equal field for field
(and carry the same attributes). Skipped where the speed-up was not built.
"""

from __future__ import annotations

import importlib
import os
import subprocess
import sys

import pytest
from hypothesis import given, settings, strategies as st

from dxlcli.protocol import StreamParser, accel, builders as b, crc16, encode, encode_status
from dxlcli.protocol.fast import encode_fast_reply
from dxlcli.protocol.packets import InstructionPacket, StatusPacket
from tests.examples import examples

try:
    import _dxlcli_speedups as speedups
except ImportError:  # no compiler at install time
    speedups = None

needs_speedups = pytest.mark.skipif(speedups is None or accel.take_frames is None, reason=f"C speed-up not in use: {accel.why_not}")


def events_of(data: bytes, sizes, max_length: int, use_c: bool):
    saved = accel.take_frames
    accel.take_frames = saved if use_c else None
    try:
        parser = StreamParser(max_length)
        events, pos, i = [], 0, 0
        while pos < len(data):
            size = sizes[i % len(sizes)]
            events += parser.feed(data[pos : pos + size])
            pos += size
            i += 1
        return events + parser.close()
    finally:
        accel.take_frames = saved


def same_events(data: bytes, sizes=(1 << 16,), max_length: int = 1024) -> list:
    fast = events_of(data, sizes, max_length, True)
    pure = events_of(data, sizes, max_length, False)
    assert fast == pure
    for a, p in zip(fast, pure):  # same classes and the same attributes, not only equal fields
        assert type(a) is type(p) and vars(a) == vars(p)
        if hasattr(a, "packet"):
            assert type(a.packet) is type(p.packet) and vars(a.packet) == vars(p.packet)
    return fast


STUFFY = st.sampled_from([b"\xff\xff\xfd", b"\xff\xff\xfd\xfd", b"\xff\xff\xfd\x00", b"\xff\xff", b"\xfd"])
params = st.lists(st.one_of(st.binary(max_size=6), STUFFY), max_size=6).map(b"".join)
ids = st.one_of(st.integers(0, 252), st.just(254))
instruction = st.builds(InstructionPacket, ids, st.integers(0, 255), params)
status = st.builds(StatusPacket, ids, st.integers(0, 255), params)
wire_packet = st.one_of(
    instruction.map(encode),
    status.map(encode_status),
    st.lists(st.tuples(st.integers(0, 252), st.integers(0, 255), params), min_size=1, max_size=4).map(encode_fast_reply),
)


@st.composite
def hostile_stream(draw) -> bytes:
    out = bytearray()
    for packet in draw(st.lists(wire_packet, max_size=10)):
        fault = draw(st.sampled_from(["none", "none", "none", "flip", "cut", "noise", "header", "length"]))
        if fault == "flip" and len(packet) > 7:
            i = draw(st.integers(0, len(packet) - 1))
            packet = packet[:i] + bytes((packet[i] ^ (1 << draw(st.integers(0, 7))),)) + packet[i + 1 :]
        elif fault == "cut":
            packet = packet[: draw(st.integers(1, len(packet)))]
        elif fault == "noise":
            out += draw(st.one_of(st.binary(max_size=8), STUFFY))
        elif fault == "header":  # a header with an impossible ID or reserved byte
            out += b"\xff\xff\xfd" + draw(st.sampled_from([b"\x00\xfd", b"\x00\xff", b"\x01\x01", b"\xfd\x01"]))
        elif fault == "length":  # a length field too small or past max_length
            packet = packet[:5] + draw(st.sampled_from([b"\x00\x00", b"\x02\x00", b"\x03\x00", b"\x01\x04", b"\xff\xff"])) + packet[7:]
        out += packet
    return bytes(out)


@needs_speedups
@settings(max_examples=examples(400), deadline=None)
@given(hostile_stream(), st.lists(st.integers(1, 40), min_size=1, max_size=4), st.sampled_from([1024, 0xFFFF, 12]))
def test_same_events_on_hostile_streams_in_any_chunking(data, sizes, max_length):
    events = same_events(data, sizes, max_length)
    assert b"".join(e.raw for e in events) == data  # and every byte accounted for


@needs_speedups
@settings(max_examples=examples(200), deadline=None)
@given(st.lists(wire_packet, min_size=1, max_size=12))
def test_clean_streams_give_every_packet(packets):
    data = b"".join(packets)
    events = same_events(data)
    assert [e.raw for e in events] == packets


@needs_speedups
def test_stuffed_packets_and_fast_replies_are_built_as_in_python():
    data = (
        encode(b.write(1, 116, b"\xff\xff\xfd\x01"))  # stuffed instruction
        + encode_status(StatusPacket(2, 0, b"\xff\xff\xfd\x07"))  # stuffed status
        + encode_fast_reply([(1, 0, b"\xff\xff\xfd\xfd"), (2, 0, b"\x01\x02\x03\x04")])  # never unstuffed
    )
    write, reply, fast = same_events(data, sizes=(len(data),))
    assert write.stuffed and write.packet.params[2:] == b"\xff\xff\xfd\x01"
    assert reply.stuffed and reply.packet.params == b"\xff\xff\xfd\x07"
    assert not fast.stuffed and fast.packet.servo_id == 0xFE and b"\xff\xff\xfd\xfd" in fast.packet.params


@needs_speedups
def test_take_frames_stops_at_the_first_byte_that_is_not_a_clean_packet():
    ping, read = encode(b.ping(1)), encode(b.read(2, 132, 4))
    damaged = read[:-1] + bytes((read[-1] ^ 1,))
    events: list = []
    assert speedups.take_frames(ping + ping + damaged + ping, 0, 100, 1024, events) == 2 * len(ping)
    assert [e.offset for e in events] == [100, 100 + len(ping)]
    assert speedups.take_frames(b"\x00" + ping, 0, 0, 1024, []) == 0  # garbage first: left to Python
    assert speedups.take_frames(ping[:-1], 0, 0, 1024, []) == 0  # not complete yet
    assert speedups.take_frames(ping, len(ping), 0, 1024, []) == len(ping)  # nothing left
    assert speedups.take_frames(read, 0, 0, len(read) - 8, []) == 0  # longer than max_length
    assert speedups.take_frames(read, 0, 0, len(read) - 7, []) == len(read)  # exactly max_length


@needs_speedups
def test_take_frames_rejects_bad_arguments_instead_of_reading_outside_the_buffer():
    with pytest.raises(ValueError):
        speedups.take_frames(b"\xff\xff\xfd\x00", 5, 0, 1024, [])
    with pytest.raises(ValueError):
        speedups.take_frames(b"\xff\xff\xfd\x00", -1, 0, 1024, [])
    with pytest.raises(TypeError):
        speedups.take_frames(bytearray(b"\xff"), 0, 0, 1024, [])


@needs_speedups
@given(st.binary(max_size=300))
def test_c_crc_equals_python_crc(data):
    assert speedups.crc16(data) == crc16(data)


def test_pure_python_when_asked_by_environment():
    code = (
        "from dxlcli.protocol import accel, parser; from dxlcli.ops import entry_json;"
        "print(accel.take_frames is None, entry_json.compact_json is None, accel.status())"
    )
    env = dict(os.environ, **{accel.PURE_ENV: "1"})
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60, check=True)
    assert done.stdout.strip() == f"True True pure Python (disabled by {accel.PURE_ENV})"


@needs_speedups
def test_status_says_the_speed_up_is_in_use():
    assert accel.status() == "C speed-up in use"


@pytest.mark.skipif(os.environ.get("DXLCLI_EXPECT_SPEEDUPS") != "1", reason="DXLCLI_EXPECT_SPEEDUPS=1 not set (.ci/run sets it where a C compiler is present)")
def test_the_speed_ups_were_built_where_ci_expects_them():
    """A compiler was present, so a build that failed or went stale must fail CI, not skip every C test."""
    from dxlcli.ops import entry_json

    assert accel.status() == "C speed-up in use"
    assert entry_json.status() == "C speed-up in use"


@pytest.mark.skipif(os.environ.get("DXLCLI_EXPECT_SPEEDUPS") != "1", reason="DXLCLI_EXPECT_SPEEDUPS=1 not set (.ci/run sets it where a C compiler is present)")
def test_the_installed_package_uses_its_speed_ups(tmp_path):
    """What the installed `dxl` imports (not this checkout): its C sources were installed beside it and match."""
    code = (
        "import dxlcli.protocol.parser; from dxlcli.protocol import accel; from dxlcli.ops import entry_json;"
        "print(accel.status()); print(entry_json.status())"
    )
    env = {key: value for key, value in os.environ.items() if key not in ("PYTHONPATH", accel.PURE_ENV)}
    done = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path, timeout=60)
    assert done.stdout.splitlines() == ["C speed-up in use", "C speed-up in use"], done.stderr


def _reload_with(monkeypatch, module) -> None:
    monkeypatch.setitem(sys.modules, accel.PARSER_MODULE, module)
    monkeypatch.delenv(accel.PURE_ENV, raising=False)
    for name in (*accel.ENTRY_POINTS, "why_not"):
        monkeypatch.setattr(accel, name, getattr(accel, name))  # restored after the test
    from dxlcli.protocol import parser

    accel.load(parser.Frame, InstructionPacket, StatusPacket, lambda data: data)


class _Build:
    """Stands in for a built module: configure() must only be called on a trusted one."""

    def __init__(self, source_hash):
        self.__name__ = accel.PARSER_MODULE
        self.SOURCE_HASH = source_hash
        self.configured = False
        self.take_frames = lambda *args: 0
        self.count_frames = lambda *args: 0
        self.configure_counting = lambda *args: None
        self.fill_template = lambda *args: ""

    def configure(self, *_):
        self.configured = True


def test_a_build_of_these_sources_is_trusted(monkeypatch):
    build = _Build(accel.source_hash(accel.PARSER_SOURCES))
    _reload_with(monkeypatch, build)
    assert build.configured and accel.take_frames is build.take_frames and accel.count_frames is build.count_frames
    assert accel.fill_template is build.fill_template


def test_a_build_from_other_sources_is_not_trusted(monkeypatch, tmp_path):
    """The sources change after the build (an edit in a checkout): the hash no longer matches."""
    build = _Build(accel.source_hash(accel.PARSER_SOURCES))
    edited = tmp_path / accel.PARSER_SOURCES[0].name
    edited.write_bytes(accel.PARSER_SOURCES[0].read_bytes() + b"/* one more line */\n")
    monkeypatch.setattr(accel, "PARSER_SOURCES", (edited,))
    _reload_with(monkeypatch, build)
    assert not build.configured and accel.take_frames is None
    assert accel.status() == f"pure Python (stale build ({accel.PARSER_MODULE} was built from other C sources): reinstall dxlcli)"


def test_a_build_without_a_hash_is_not_trusted(monkeypatch):
    build = _Build(None)
    _reload_with(monkeypatch, build)
    assert not build.configured and accel.take_frames is None and "stale build" in accel.why_not


def test_the_hash_covers_names_and_bytes(tmp_path):
    one, two = tmp_path / "a.c", tmp_path / "b.c"
    one.write_bytes(b"int x;")
    two.write_bytes(b"int x;")
    assert accel.source_hash([one]) != accel.source_hash([two])
    before = accel.source_hash([one])
    one.write_bytes(b"int y;")
    assert accel.source_hash([one]) != before
    import hashlib  # the interpreter's own SHA-256 that accel prefers is the same function

    assert accel.source_hash([one, two]) == hashlib.sha256(b"a.c\0int y;\0b.c\0int x;\0").hexdigest()


@needs_speedups
def test_the_installed_build_carries_the_hash_of_these_sources():
    assert speedups.SOURCE_HASH == accel.source_hash(accel.PARSER_SOURCES)


def test_no_build_means_pure_python(monkeypatch):
    _reload_with(monkeypatch, None)  # import raises ImportError
    assert accel.take_frames is None and accel.status().startswith("pure Python (not built: ")
    assert importlib.import_module("dxlcli.protocol").parse_all(encode(b.ping(3)))[0].packet.servo_id == 3


def damaged_capture(seed: int = 5, cycles: int = 300) -> bytes:
    """A control loop with faults: Sync Read + replies, Sync Write, reads; flipped bytes, cuts, noise."""
    import random
    import struct

    rng = random.Random(seed)
    out = bytearray()
    for cycle in range(cycles):
        packets = [encode(b.sync_read(132, 4, [1, 2, 3]))]
        packets += [encode_status(StatusPacket(i, 0, struct.pack("<i", rng.randrange(-5000, 5000)))) for i in (1, 2, 3)]
        packets.append(encode(b.sync_write(116, 4, {i: struct.pack("<i", rng.randrange(4096)) for i in (1, 2, 3)})))
        if cycle % 7 == 0:
            packets += [encode(b.write(2, 116, b"\xff\xff\xfd\x00")), encode_status(StatusPacket(2, 0, b""))]
        for packet in packets:
            roll = rng.random()
            if roll < 0.03:
                i = rng.randrange(len(packet))
                packet = packet[:i] + bytes((packet[i] ^ 0x10,)) + packet[i + 1 :]
            elif roll < 0.05:
                packet = packet[: rng.randrange(1, len(packet))]
            elif roll < 0.07:
                out += bytes(rng.randrange(256) for _ in range(rng.randrange(1, 9)))
            out += packet
    return bytes(out)


@needs_speedups
@pytest.mark.parametrize("mode", [["--format", "jsonl"], ["--summary", "--json"]])
def test_dxl_frame_decode_prints_the_same_with_and_without_the_speed_up(tmp_path, mode):
    capture = tmp_path / "bus.bin"
    capture.write_bytes(damaged_capture())
    command = [sys.executable, "-m", "dxlcli", "frame", "decode", "--file", str(capture), *mode]
    outputs = []
    for pure in ("0", "1"):
        env = dict(os.environ, **{accel.PURE_ENV: pure})
        done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=120)
        assert done.returncode == 1, done.stderr  # 1: the capture has damaged packets
        outputs.append(done.stdout)
        status = subprocess.run([sys.executable, "-c", "from dxlcli.protocol import accel; print(accel.status())"],
                                capture_output=True, text=True, env=env, timeout=60, check=True).stdout
        assert status.startswith("C speed-up" if pure == "0" else "pure Python")  # the two runs differ as meant
    assert outputs[0] == outputs[1]
    assert outputs[0].count("\n") > (1 if "--summary" in mode else 1000)


# ---------------------------------------------------------------- fill_template (capture.shapes' templates)
def _text_of(value, where):
    """What fill_template writes for a value: str(), but bytes as hex ("FF FD"), a cut of bytes as its part's hex."""
    if isinstance(where, tuple):
        return value[where[1] : where[2]].hex(" ").upper()
    return value.hex(" ").upper() if type(value) is bytes else str(value)


_VALUES = st.one_of(
    st.integers(), st.integers(-(2**70), 2**70), st.booleans(), st.none(), st.floats(allow_nan=False),
    st.text(max_size=8), st.binary(max_size=12),
)


@needs_speedups
@settings(max_examples=examples(300), deadline=None)
@given(st.lists(_VALUES, min_size=1, max_size=12), st.data())
def test_fill_template_writes_each_value_as_str_and_bytes_as_hex(values, data):
    count = data.draw(st.integers(0, 20))
    where = []
    for _ in range(count):
        at = data.draw(st.integers(0, len(values) - 1))
        if type(values[at]) is bytes and data.draw(st.booleans()):  # a cut of a bytes value, as (index, start, stop)
            bound = st.one_of(st.none(), st.integers(-14, 14))
            where.append((at, data.draw(bound), data.draw(bound)))
        else:
            where.append(at)
    literals = data.draw(st.lists(st.text(max_size=6), min_size=count + 1, max_size=count + 1))
    expected = literals[0] + "".join(_text_of(values[w if isinstance(w, int) else w[0]], w) + literal
                                     for w, literal in zip(where, literals[1:]))
    assert speedups.fill_template(tuple(literals), tuple(where), tuple(values)) == expected


@needs_speedups
def test_fill_template_fills_a_template_as_the_percent_format_does():
    literals = ('{"offset":', ',"raw":"', '","value":', ',"summary":"Position = ', ' (°)"}')
    values = (1234, b"\xff\xff\xfd\x00", -5, "-5 (0.44 deg)")
    expected = '%s'.join(literal.replace("%", "%%") for literal in literals) % (1234, "FF FF FD 00", -5, "-5 (0.44 deg)")
    assert speedups.fill_template(literals, (0, 1, 2, 3), values) == expected


@needs_speedups
@pytest.mark.parametrize("args, error", [
    ((("a",), (0,), (1,)), ValueError),  # one literal more than slots
    ((("a", "b"), (3,), (1,)), IndexError),
    ((("a", "b"), (-1,), (1,)), IndexError),
    ((("a", "b"), ((0, 1, 2),), ("text",)), TypeError),  # only bytes are cut
    ((("a", "b"), ((0, 1),), (b"x",)), ValueError),
    ((("a", "b"), ("0",), (1,)), TypeError),
    ((("a", 1), (0,), (1,)), TypeError),  # literals are str
    ((["a", "b"], (0,), (1,)), TypeError),  # tuples only
    ((("a", "b"), (0,)), TypeError),
])
def test_fill_template_rejects_bad_arguments_with_an_error(args, error):
    with pytest.raises(error):
        speedups.fill_template(*args)


@needs_speedups
def test_fill_template_fills_templates_of_any_size():  # a Sync Write to many IDs has hundreds of slots
    values = tuple(range(600)) + (b"\x01\xab",)
    indices = tuple(range(600)) + ((600, -1, None),)
    literals = tuple(f"<{i}>" for i in range(602))
    expected = "".join(f"<{i}>{i}" for i in range(600)) + "<600>AB<601>"
    assert speedups.fill_template(literals, indices, values) == expected
