from hypothesis import given, strategies as st

from dxlcli.protocol import builders as b, crc16, decode_fields, encode_fast_reply, parse_all, split_fast_reply


def slots_strategy():
    return st.lists(
        st.tuples(st.integers(0, 252), st.integers(0, 255), st.binary(min_size=1, max_size=8)),
        min_size=1,
        max_size=6,
        unique_by=lambda s: s[0],
    )


def test_layout_and_running_crc():
    wire = encode_fast_reply([(1, 0, b"\x01\x02\x03\x04"), (2, 0x80, b"\x05\x06\x07\x08")])
    assert wire[:8] == bytes.fromhex("FF FF FD 00 FE 11 00 55")
    assert wire[5] == 1 + (4 + 4) * 2
    assert wire[8:10] == b"\x00\x01"  # first slot's ERR sits where a status error byte does
    assert crc16(wire[:14]) == wire[14] | (wire[15] << 8)  # slot 1 CRC: packet up to its data
    assert crc16(wire[:-2]) == wire[-2] | (wire[-1] << 8)  # last slot CRC is the packet CRC


@given(slots_strategy())
def test_split_with_lengths_is_exact(slots):
    reply = split_fast_reply(encode_fast_reply(slots), [len(d) for _, _, d in slots])
    assert reply.problem is None
    assert [(s.servo_id, s.error, s.data) for s in reply.slots] == [tuple(x) for x in slots]


@given(slots_strategy())
def test_split_without_lengths_is_self_consistent(slots):
    """Without the request, boundaries come from the running CRCs. A chance CRC match
    (1 in 65536 a position) can put one elsewhere, so what is checked is that every
    split reported clean is a valid reading of the same bytes."""
    wire = encode_fast_reply(slots)
    reply = split_fast_reply(wire)
    if reply.problem is None:
        assert all(s.crc_ok for s in reply.slots)
        assert encode_fast_reply([(s.servo_id, s.error, s.data) for s in reply.slots]) == wire


def test_split_without_lengths_on_ordinary_slots():
    slots = [(1, 0, (2048).to_bytes(4, "little")), (2, 0, (1000).to_bytes(4, "little")), (3, 0x80, b"\x07")]
    reply = split_fast_reply(encode_fast_reply(slots))
    assert reply.problem is None and [(s.servo_id, s.error, s.data) for s in reply.slots] == slots


def test_cut_short_chain_keeps_good_slots():
    wire = encode_fast_reply([(1, 0, b"\xaa\xbb"), (2, 0, b"\xcc\xdd"), (3, 0, b"\xee\xff")])
    cut = wire[: 8 + 6 + 3]  # first slot whole, the second cut inside its data
    reply = split_fast_reply(cut, [2, 2, 2])
    assert [s.servo_id for s in reply.good_slots] == [1]
    assert reply.problem == "slot 2 (ID 2) cut short"


def test_corrupt_slot_is_named_and_later_slots_untrusted():
    wire = bytearray(encode_fast_reply([(1, 0, b"\xaa\xbb"), (2, 0, b"\xcc\xdd"), (3, 0, b"\xee\xff")]))
    wire[8 + 6 + 2] ^= 0xFF  # ID 2's first data byte
    reply = split_fast_reply(bytes(wire), [2, 2, 2])
    assert [s.servo_id for s in reply.good_slots] == [1]
    assert reply.slots[1].servo_id == 2 and not reply.slots[1].crc_ok
    assert reply.problem == "slot 2 (ID 2) failed its CRC"


def test_fast_reply_fields_use_the_request():
    request = b.fast_sync_read(132, 4, [1, 2])
    wire = encode_fast_reply([(1, 0, (166).to_bytes(4, "little")), (2, 0, (2079).to_bytes(4, "little"))])
    (event,) = parse_all(wire)
    fields, problem = decode_fields(event.packet, request)
    assert problem is None
    assert [(s["id"], s["value"], s["crc_ok"]) for s in fields["slots"]] == [(1, 166, True), (2, 2079, True)]
    bulk = b.fast_bulk_read([(1, 132, 4), (2, 146, 1)])
    wire = encode_fast_reply([(1, 0, (7).to_bytes(4, "little")), (2, 0, b"\x24")])
    (event,) = parse_all(wire)
    fields, problem = decode_fields(event.packet, bulk)
    assert problem is None and [s["value"] for s in fields["slots"]] == [7, 36]
