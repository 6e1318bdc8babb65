"""The stream parser: whole, byte by byte, inside garbage, and hostile input."""

import pytest
from hypothesis import given, settings, strategies as st

from dxlcli.protocol import BadFrame, Frame, InstructionPacket, StatusPacket, StreamParser, builders as b, encode, parse_all
from dxlcli.protocol.parser import BAD_CRC, BAD_LENGTH, GARBAGE, TRUNCATED
from tests import vectors as v
from tests.examples import examples

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

STREAM = v.PING_1 + v.PING_1_STATUS + v.SYNC_READ_132_4_1_2 + v.SYNC_READ_STATUS_2_2079 + v.BULK_WRITE


def frames(events):
    return [e for e in events if isinstance(e, Frame)]


def bad(events):
    return [e for e in events if isinstance(e, BadFrame)]


def feed_in_chunks(data, sizes):
    parser = StreamParser()
    events, pos, i = [], 0, 0
    while pos < len(data):
        size = sizes[i % len(sizes)] if sizes else len(data)
        events += parser.feed(data[pos : pos + size])
        pos += size
        i += 1
    return events + parser.close()


def test_whole_stream_gives_every_packet_with_offsets():
    events = parse_all(STREAM)
    assert not bad(events)
    assert [e.raw for e in events] == [
        v.PING_1,
        v.PING_1_STATUS,
        v.SYNC_READ_132_4_1_2,
        v.SYNC_READ_STATUS_2_2079,
        v.BULK_WRITE,
    ]
    assert [e.offset for e in events] == [0, 10, 24, 40, 55]


def test_byte_by_byte_equals_whole():
    assert feed_in_chunks(STREAM, [1]) == parse_all(STREAM)


def test_packet_held_until_complete():
    parser = StreamParser()
    assert parser.feed(v.PING_1[:9]) == []
    assert parser.buffered == 9
    (event,) = parser.feed(v.PING_1[9:])
    assert event.raw == v.PING_1 and parser.buffered == 0


def test_garbage_before_between_and_after():
    data = b"\x00\x13\x37" + v.PING_1 + b"\xff\xaa" + v.WRITE_1_STATUS + b"\x01\xff"
    events = parse_all(data)
    kinds = [(type(e).__name__, getattr(e, "kind", None), e.raw) for e in events]
    assert kinds == [
        ("BadFrame", GARBAGE, b"\x00\x13\x37"),
        ("Frame", None, v.PING_1),
        ("BadFrame", GARBAGE, b"\xff\xaa"),
        ("Frame", None, v.WRITE_1_STATUS),
        ("BadFrame", GARBAGE, b"\x01\xff"),
    ]
    assert events[2].offset == 13


def test_bad_crc_reported_with_header_fields_and_no_values():
    corrupt = bytearray(v.READ_1_STATUS_166)
    corrupt[9] ^= 0x01  # a data byte
    (event,) = parse_all(bytes(corrupt))
    assert isinstance(event, BadFrame) and event.kind == BAD_CRC
    assert event.servo_id == 1 and event.instruction == 0x55
    assert event.crc_received == 0xC08C and event.crc_expected != event.crc_received
    assert event.reason.startswith("CRC bad: expected 0x")
    assert not hasattr(event, "packet")


def test_truncated_packet_does_not_swallow_the_next():
    # a status cut short by a collision, then a good packet
    data = v.READ_1_STATUS_166[:9] + v.PING_1_STATUS
    events = parse_all(data)
    assert [e.raw for e in frames(events)] == [v.PING_1_STATUS]
    (first,) = bad(events)
    assert first.kind == BAD_CRC and first.raw == v.READ_1_STATUS_166[:9]


def test_truncated_at_end_of_stream():
    events = parse_all(v.PING_1 + v.READ_1_132_4[:11])
    assert frames(events)[0].raw == v.PING_1
    (last,) = bad(events)
    assert last.kind == TRUNCATED and last.raw == v.READ_1_132_4[:11]
    assert "only 4 arrived" in last.reason


def test_truncated_at_end_then_a_complete_packet_inside_it():
    # a header claiming 200 bytes, followed by a complete ping: at close the ping is still found
    data = b"\xff\xff\xfd\x00\x01\xc8\x00\x02" + v.PING_1
    events = parse_all(data)
    assert [e.raw for e in frames(events)] == [v.PING_1]
    assert bad(events)[0].kind == TRUNCATED


def test_reserved_byte_and_impossible_length():
    events = parse_all(b"\xff\xff\xfd\x01\x01\x03\x00\x01\x00\x00" + v.PING_1)
    assert frames(events)[0].raw == v.PING_1
    assert "reserved byte" in bad(events)[0].reason
    events = parse_all(b"\xff\xff\xfd\x00\x01\x02\x00\x01\x00\x00" + v.PING_1)
    assert bad(events)[0].kind == BAD_LENGTH and "impossible length 2" in bad(events)[0].reason
    events = parse_all(b"\xff\xff\xfd\x00\x01\x03\x00\x55\x00\x00" + v.PING_1)
    assert "for a status packet" in bad(events)[0].reason
    assert frames(events)[0].raw == v.PING_1


def test_max_length_rejects_oversized_claims():
    claim = b"\xff\xff\xfd\x00\x01\x00\x10\x03"  # LEN 4096
    events = StreamParser(max_length=1024).feed(claim + v.PING_1)
    assert [e.raw for e in frames(events)] == [v.PING_1]


def test_stuffed_sequence_is_not_a_header():
    packet = b.write(1, 116, b"\xff\xff\xfd\x00\x01\x03\x00\x01")  # a ping inside the data
    wire = encode(packet)
    events = feed_in_chunks(wire, [3])
    assert [e.packet for e in events] == [packet]
    assert events[0].stuffed


def test_fast_reply_is_not_unstuffed():
    from dxlcli.protocol import encode_fast_reply

    wire = encode_fast_reply([(1, 0, b"\xff\xff\xfd\xfd"), (2, 0, b"\x01\x02\x03\x04")])
    (event,) = parse_all(wire)
    assert event.fast_reply and not event.stuffed
    assert event.packet.params[1:5] == b"\xff\xff\xfd\xfd"


packets = st.one_of(
    st.builds(b.ping, st.integers(0, 252)),
    st.builds(b.read, st.integers(0, 252), st.integers(0, 65535), st.integers(1, 65535)),
    st.builds(b.write, st.integers(0, 252), st.integers(0, 65535), st.binary(min_size=1, max_size=40)),
    st.builds(b.status, st.integers(0, 252), st.integers(0, 255), st.binary(max_size=40)),
)


@given(st.lists(packets, max_size=8), st.lists(st.binary(max_size=6), max_size=9), st.lists(st.integers(1, 17), min_size=1, max_size=5))
def test_any_chunking_gives_the_same_events(pkts, noise, sizes):
    data = bytearray()
    for i, packet in enumerate(pkts):
        data += noise[i] if i < len(noise) else b""
        data += encode(packet)
    whole = parse_all(bytes(data))
    assert feed_in_chunks(bytes(data), sizes) == whole
    # every byte is accounted for exactly once, in order
    assert b"".join(e.raw for e in whole) == bytes(data)


@given(st.lists(packets, min_size=1, max_size=6))
def test_clean_stream_yields_exactly_the_packets(pkts):
    data = b"".join(encode(p) for p in pkts)
    assert [e.packet for e in parse_all(data)] == pkts


@settings(max_examples=examples(300))
@given(st.binary(max_size=600), st.lists(st.integers(1, 64), min_size=1, max_size=4))
def test_arbitrary_bytes_never_crash_and_account_for_every_byte(data, sizes):
    events = feed_in_chunks(data, sizes)
    assert b"".join(e.raw for e in events) == data
    for event in events:
        if isinstance(event, Frame):
            assert isinstance(event.packet, (InstructionPacket, StatusPacket))


@given(st.binary(max_size=200))
def test_bytes_with_headers_sprinkled_never_crash(data):
    hostile = data.replace(b"\x00", b"\xff\xff\xfd\x00")
    events = parse_all(hostile)
    assert b"".join(e.raw for e in events) == hostile
