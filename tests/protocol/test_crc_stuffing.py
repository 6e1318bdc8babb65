from hypothesis import given, strategies as st

from dxlcli.protocol import Frame, InstructionPacket, builders as b, crc16, encode, parse_all, stuff, unstuff
from tests import vectors as v


def bitwise_crc16(data: bytes) -> int:
    """Reference: the textbook MSB-first loop, polynomial 0x8005."""
    crc = 0
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x8005) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def test_crc_check_value():
    assert crc16(v.CRC_CHECK_INPUT) == v.CRC_CHECK_VALUE


@given(st.binary(max_size=300), st.integers(0, 300))
def test_crc_matches_bitwise_reference_and_continues(data, split):
    assert crc16(data) == bitwise_crc16(data)
    assert crc16(data[split:], crc16(data[:split])) == crc16(data)


@given(st.binary(max_size=200), st.integers(0, 200), st.integers(0, 200), st.integers(0, 0xFFFF), st.booleans())
def test_the_parsers_crc_step_is_the_crc_of_the_span(data, start, stop, crc, wide):
    # crc16_from: the step protocol.parser and capture.count_loop take after a cached header prefix
    from dxlcli.protocol.crc import crc16_from, wide_table

    start, stop = min(start, len(data)), min(max(start, stop), len(data))
    assert crc16_from(data, start, stop, crc, wide_table() if wide else None) == crc16(data[start:stop], crc)


def test_stuffing_examples():
    assert stuff(b"\xff\xff\xfd") == b"\xff\xff\xfd\xfd"
    assert stuff(b"\xff\xff\xff\xfd\x00") == b"\xff\xff\xff\xfd\xfd\x00"
    assert stuff(b"\xff\xff\xfd\xff\xff\xfd") == b"\xff\xff\xfd\xfd\xff\xff\xfd\xfd"
    assert stuff(b"\xff\xff\xfd\xfd") == b"\xff\xff\xfd\xfd\xfd"
    assert unstuff(b"\xff\xff\xfd\xfd\xfd") == b"\xff\xff\xfd\xfd"


@given(st.binary(max_size=200))
def test_unstuff_inverts_stuff_and_no_header_survives(data):
    stuffed = stuff(data)
    assert unstuff(stuffed) == data
    # after stuffing every FF FF FD is followed by FD: no header inside
    at = stuffed.find(b"\xff\xff\xfd")
    while at >= 0:
        assert stuffed[at + 3 : at + 4] == b"\xfd"
        at = stuffed.find(b"\xff\xff\xfd", at + 1)


def test_stuffed_write_length_and_crc_cover_stuffed_bytes():
    packet = b.write(1, 0x0100, b"\xff\xff\xfd\x00")
    wire = encode(packet)
    # params 00 01 FF FF FD 00 -> 00 01 FF FF FD FD 00; LEN = 7 + 3
    assert wire[5] | (wire[6] << 8) == 10
    assert wire[7:-2] == b"\x03\x00\x01\xff\xff\xfd\xfd\x00"
    assert crc16(wire[:-2]) == wire[-2] | (wire[-1] << 8)
    (event,) = parse_all(wire)
    assert isinstance(event, Frame) and event.stuffed and event.packet == packet


@given(st.integers(0, 252), st.binary(min_size=1, max_size=64))
def test_stuffing_round_trip_through_parser(servo_id, data):
    packet = InstructionPacket(servo_id, 0x03, b"\x74\x00" + data)
    (event,) = parse_all(encode(packet))
    assert event.packet == packet
    assert event.stuffed == (b"\xff\xff\xfd" in packet.params or b"\xff\xff\xfd" in b"\x03" + packet.params)
