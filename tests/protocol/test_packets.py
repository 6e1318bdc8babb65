"""protocol/packets.py: the packet types, their wire bytes, and the checks before encoding."""

from __future__ import annotations

import struct

import pytest
from hypothesis import given, settings, strategies as st

from dxlcli.errors import InputError
from dxlcli.protocol import crc16, parse_all
from dxlcli.protocol.packets import (
    HEADER,
    MAX_LENGTH_FIELD,
    InstructionPacket,
    StatusPacket,
    check_id,
    encode,
    encode_instruction,
    encode_status,
)
from tests import vectors as v
from tests.examples import examples


def length_field(wire: bytes) -> int:
    return struct.unpack_from("<H", wire, 5)[0]


# ---------------------------------------------------------------- building
@pytest.mark.parametrize(
    "packet, wire",
    [
        (InstructionPacket(1, 0x01), v.PING_1),
        (InstructionPacket(0xFE, 0x01), v.PING_BROADCAST),
        (InstructionPacket(1, 0x02, bytes.fromhex("84 00 04 00")), v.READ_1_132_4),
        (InstructionPacket(1, 0x05), v.ACTION_1),
        (StatusPacket(1, 0, bytes.fromhex("06 04 26")), v.PING_1_STATUS),
        (StatusPacket(1, 0, bytes.fromhex("A6 00 00 00")), v.READ_1_STATUS_166),
        (StatusPacket(1), v.WRITE_1_STATUS),
    ],
)
def test_encode_gives_the_digest_bytes(packet, wire):
    assert encode(packet) == wire


def test_encode_dispatches_on_the_packet_type():
    assert encode(StatusPacket(1)) == encode_status(StatusPacket(1))
    assert encode(InstructionPacket(1, 0x01)) == encode_instruction(InstructionPacket(1, 0x01))
    # an instruction packet whose code is 0x55 is still encoded as one: no error byte is added
    assert encode(InstructionPacket(1, 0x55, b"\x07")) == encode_status(StatusPacket(1, 7))
    assert encode(StatusPacket(1, 7, b"\x01"))[8:10] == b"\x07\x01"


def test_defaults_are_an_empty_status_and_no_params():
    assert StatusPacket(3) == StatusPacket(3, 0, b"")
    assert InstructionPacket(3, 0x01).params == b""


def test_packets_are_frozen_and_hashable():
    packet = StatusPacket(1, 0, b"\x01")
    with pytest.raises(AttributeError):
        packet.error = 1  # type: ignore[misc]
    assert {packet, StatusPacket(1, 0, b"\x01")} == {packet}


def test_status_error_byte_views():
    status = StatusPacket(1, 0x80 | 0x02)
    assert status.alert and status.error_number == 2
    assert status.error_name is not None and status.error_text
    assert not StatusPacket(1, 0x02).alert
    assert StatusPacket(1, 0).error_name is None
    assert StatusPacket(1).instruction == 0x55 and StatusPacket(1).key == "status" and StatusPacket(1).title == "Status"


def test_instruction_packet_names_its_instruction():
    assert InstructionPacket(1, 0x01).key == "ping"
    assert InstructionPacket(1, 0x02).title != InstructionPacket(1, 0x03).title


# ---------------------------------------------------------------- lengths
@settings(max_examples=examples(60), deadline=None)
@given(st.integers(0, 252), st.integers(0, 255), st.binary(max_size=40))
def test_length_field_counts_instruction_params_and_crc(servo_id, instruction, params):
    wire = encode_instruction(InstructionPacket(servo_id, instruction, params))
    assert wire[:4] == HEADER and wire[4] == servo_id
    assert length_field(wire) == len(wire) - 7
    assert crc16(wire[:-2]) == struct.unpack("<H", wire[-2:])[0]


def test_length_field_of_an_empty_status_is_four():
    wire = encode_status(StatusPacket(1))
    assert length_field(wire) == 4 and len(wire) == 11


def test_stuffing_counts_in_the_length_and_parses_back():
    params = b"\x00\xff\xff\xfd\x01"
    wire = encode_status(StatusPacket(1, 0, params))
    assert b"\xff\xff\xfd\xfd" in wire
    assert length_field(wire) == 4 + len(params) + 1  # the inserted FD is on the wire
    (frame,) = parse_all(wire)
    assert frame.stuffed and frame.packet == StatusPacket(1, 0, params)


def test_status_without_stuffing_is_what_a_fast_reply_sends():
    params = b"\xff\xff\xfd"
    assert b"\xff\xff\xfd\xfd" not in encode_status(StatusPacket(1, 0, params), stuffing=False)
    assert len(encode_status(StatusPacket(1, 0, params), stuffing=False)) == len(encode_status(StatusPacket(1, 0, params))) - 1


def test_the_longest_packet_the_length_field_holds():
    params = bytes(MAX_LENGTH_FIELD - 3)  # + INST + CRC = 0xFFFF
    wire = encode_instruction(InstructionPacket(1, 0x03, params))
    assert length_field(wire) == MAX_LENGTH_FIELD


def test_one_byte_more_is_refused_with_the_limit_named():
    with pytest.raises(InputError, match=f"at most {MAX_LENGTH_FIELD - 3}"):
        encode_instruction(InstructionPacket(1, 0x03, bytes(MAX_LENGTH_FIELD - 2)))


def test_stuffing_that_overflows_the_length_field_is_refused():
    # fits before stuffing (0xFFFF), one FD too many after it
    params = b"\xff\xff\xfd" + bytes(MAX_LENGTH_FIELD - 3 - 3)
    with pytest.raises(InputError, match="packet too long"):
        encode_instruction(InstructionPacket(1, 0x03, params))


# ---------------------------------------------------------------- validation
@pytest.mark.parametrize("error", [-1, 256, 0x1FF])
def test_status_error_byte_must_fit(error):
    with pytest.raises(InputError, match=f"error byte {error} does not fit"):
        encode_status(StatusPacket(1, error))


@pytest.mark.parametrize("instruction", [-1, 256])
def test_instruction_code_must_fit(instruction):
    with pytest.raises(InputError, match=f"instruction code {instruction} does not fit"):
        encode_instruction(InstructionPacket(1, instruction))


@pytest.mark.parametrize("servo_id", [-1, 253, 255, 256])
def test_encode_refuses_ids_no_packet_may_carry(servo_id):
    with pytest.raises(InputError, match=f"ID {servo_id} is out of range"):
        encode_instruction(InstructionPacket(servo_id, 0x01))
    with pytest.raises(InputError, match=f"ID {servo_id} is out of range"):
        encode_status(StatusPacket(servo_id))


# ---------------------------------------------------------------- check_id
@pytest.mark.parametrize("servo_id", [0, 1, 251, 252])
def test_check_id_accepts_every_device_id_with_or_without_broadcast(servo_id):
    assert check_id(servo_id) == servo_id
    assert check_id(servo_id, broadcast=False) == servo_id


def test_check_id_broadcast_only_when_allowed():
    assert check_id(254) == 254
    with pytest.raises(InputError, match=r"ID 254 is out of range; use 0\.\.252$"):
        check_id(254, broadcast=False)


@pytest.mark.parametrize("servo_id", [-1, 253, 255, 256, 10**6])
def test_check_id_edges_outside_the_range(servo_id):
    with pytest.raises(InputError, match=rf"^ID {servo_id} is out of range; use 0\.\.252 or 254 \(broadcast\)$"):
        check_id(servo_id)


@pytest.mark.parametrize("value", [True, False, 1.0, "1", None, b"\x01"])
def test_check_id_refuses_what_is_not_a_whole_number(value):
    with pytest.raises(InputError, match="must be a whole number"):
        check_id(value)  # type: ignore[arg-type]


def test_check_id_names_what_it_checks():
    with pytest.raises(InputError, match="^new ID 300 is out of range"):
        check_id(300, what="new ID")
    with pytest.raises(InputError, match="^new ID must be a whole number"):
        check_id("x", what="new ID")  # type: ignore[arg-type]


def test_check_id_errors_are_one_line():
    for bad in (-1, 253, True):
        with pytest.raises(InputError) as caught:
            check_id(bad)
        assert "\n" not in str(caught.value)
