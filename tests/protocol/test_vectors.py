"""Every vector of the spec digest encodes exactly and decodes to its stated fields."""

import pytest

from dxlcli.protocol import (
    BROADCAST_ID,
    Frame,
    InstructionPacket,
    StatusPacket,
    builders as b,
    decode_fields,
    encode,
    parse_all,
)
from tests import vectors as v


def le(value: int, size: int) -> bytes:
    return value.to_bytes(size, "little")


ENCODE_CASES = [
    (b.ping(1), v.PING_1),
    (b.ping(BROADCAST_ID), v.PING_BROADCAST),
    (b.read(1, 132, 4), v.READ_1_132_4),
    (b.write(1, 116, le(512, 4)), v.WRITE_1_116_512),
    (b.reg_write(1, 104, le(200, 4)), v.REG_WRITE_1_104_200),
    (b.action(1), v.ACTION_1),
    (b.factory_reset(1, 0x01), v.FACTORY_RESET_1_01),
    (b.reboot(1), v.REBOOT_1),
    (b.clear_multi_turn(1), v.CLEAR_1),
    (b.sync_read(132, 4, [1, 2]), v.SYNC_READ_132_4_1_2),
    (b.sync_write(116, 4, {1: le(150, 4), 2: le(170, 4)}), v.SYNC_WRITE_116_4),
    (b.bulk_read([(1, 144, 2), (2, 146, 1)]), v.BULK_READ),
    (b.bulk_write([(1, 32, le(160, 2)), (2, 31, le(80, 1))]), v.BULK_WRITE),
    (b.ping_reply(1, v.XM430_W210_MODEL, v.XM430_W210_FIRMWARE), v.PING_1_STATUS),
    (b.ping_reply(2, v.XM430_W210_MODEL, v.XM430_W210_FIRMWARE), v.PING_BROADCAST_STATUS_2),
    (b.status(1, 0, le(166, 4)), v.READ_1_STATUS_166),
    (b.status(1), v.WRITE_1_STATUS),
    (b.status(2, 0, le(2079, 4)), v.SYNC_READ_STATUS_2_2079),
    (b.status(1, 0, le(119, 2)), v.BULK_READ_STATUS_1_119),
    (b.status(2, 0, le(36, 1)), v.BULK_READ_STATUS_2_36),
]


@pytest.mark.parametrize("packet,wire", ENCODE_CASES, ids=[c[0].key + str(i) for i, c in enumerate(ENCODE_CASES)])
def test_encode_matches_vector(packet, wire):
    assert encode(packet) == wire


@pytest.mark.parametrize("packet,wire", ENCODE_CASES, ids=[c[0].key + str(i) for i, c in enumerate(ENCODE_CASES)])
def test_vector_parses_back_to_packet(packet, wire):
    (event,) = parse_all(wire)
    assert isinstance(event, Frame)
    assert event.packet == packet
    assert event.raw == wire and event.offset == 0 and not event.stuffed


def only_packet(wire):
    (event,) = parse_all(wire)
    return event.packet


def test_decoded_fields_of_instructions():
    assert decode_fields(only_packet(v.READ_1_132_4)) == ({"address": 132, "length": 4}, None)
    fields, problem = decode_fields(only_packet(v.WRITE_1_116_512))
    assert problem is None and fields == {"address": 116, "length": 4, "data": "00 02 00 00", "value": 512}
    fields, _ = decode_fields(only_packet(v.REG_WRITE_1_104_200))
    assert (fields["address"], fields["value"]) == (104, 200)
    assert decode_fields(only_packet(v.FACTORY_RESET_1_01))[0]["option"] == 1
    fields, problem = decode_fields(only_packet(v.CLEAR_1))
    assert problem is None and fields["meaning"] == "reset multi-turn revolutions"
    assert decode_fields(only_packet(v.SYNC_READ_132_4_1_2)) == ({"address": 132, "length": 4, "ids": [1, 2]}, None)
    fields, _ = decode_fields(only_packet(v.SYNC_WRITE_116_4))
    assert [(w["id"], w["value"]) for w in fields["writes"]] == [(1, 150), (2, 170)]
    fields, _ = decode_fields(only_packet(v.BULK_READ))
    assert fields["reads"] == [{"id": 1, "address": 144, "length": 2}, {"id": 2, "address": 146, "length": 1}]
    fields, _ = decode_fields(only_packet(v.BULK_WRITE))
    assert [(w["id"], w["address"], w["length"], w["value"]) for w in fields["writes"]] == [
        (1, 32, 2, 160),
        (2, 31, 1, 80),
    ]


def test_status_fields_in_the_light_of_the_request():
    fields, problem = decode_fields(only_packet(v.PING_1_STATUS), only_packet(v.PING_1))
    assert problem is None
    assert (fields["model_number"], fields["firmware"]) == (1030, 38)
    fields, _ = decode_fields(only_packet(v.READ_1_STATUS_166), only_packet(v.READ_1_132_4))
    assert (fields["address"], fields["value"]) == (132, 166)
    fields, _ = decode_fields(only_packet(v.SYNC_READ_STATUS_2_2079), only_packet(v.SYNC_READ_132_4_1_2))
    assert (fields["address"], fields["value"]) == (132, 2079)
    bulk = only_packet(v.BULK_READ)
    assert decode_fields(only_packet(v.BULK_READ_STATUS_1_119), bulk)[0]["address"] == 144
    fields, _ = decode_fields(only_packet(v.BULK_READ_STATUS_2_36), bulk)
    assert (fields["address"], fields["value"]) == (146, 36)


def test_status_reply_shorter_than_requested_is_a_problem():
    short = b.status(1, 0, le(166, 2))
    _, problem = decode_fields(short, only_packet(v.READ_1_132_4))
    assert problem == "2 data bytes, the request asked for 4"


def test_packet_types_are_distinct():
    assert isinstance(only_packet(v.WRITE_1_STATUS), StatusPacket)
    assert isinstance(only_packet(v.WRITE_1_116_512), InstructionPacket)
