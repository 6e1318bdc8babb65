"""SimServo: each instruction and firmware rule, driven through SimBus.transact.

Requests are built with the protocol core's builders, replies parsed with
parse_all, exactly as a host would see them. Addresses are the X series'
(XM430-W350 / XL430-W250), copied from the e-manual via our registry.
"""

import struct

import pytest

from dxlcli.protocol import BadFrame, Frame, InstructionPacket, StatusPacket, builders as b, encode, parse_all
from dxlcli.protocol.fast import split_fast_reply
from dxlcli.registry import ControlTable, Item, get_registry
from dxlcli.sim import buses, busfile, world
from dxlcli.sim.servo import SimServo

# X series control table (XM430-W350 / XL430-W250)
ID, BAUD, RETURN_DELAY, OPERATING_MODE = 7, 8, 9, 11
TEMPERATURE_LIMIT, MAX_VOLTAGE, MIN_VOLTAGE, VELOCITY_LIMIT = 31, 32, 34, 44
TORQUE, LED, SRL, REGISTERED, HW_ERROR = 64, 65, 68, 69, 70
GOAL_VELOCITY, PROFILE_VELOCITY, GOAL_POSITION = 104, 112, 116
MOVING, PRESENT_VELOCITY, PRESENT_POSITION, PRESENT_VOLTAGE, PRESENT_TEMPERATURE = 122, 128, 132, 144, 146
MODEL_NUMBER = 0

RESULT_FAIL, INSTRUCTION_ERROR, CRC_ERROR, DATA_RANGE, DATA_LENGTH, DATA_LIMIT, ACCESS = 1, 2, 3, 4, 5, 6, 7
ALERT = 0x80


@pytest.fixture(autouse=True)
def _fresh_world():
    buses.forget_buses()
    yield
    buses.forget_buses()


class FakeClock:
    def __init__(self, now: float = 1000.0) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now

    def advance(self, seconds: float) -> None:
        self.now += seconds


def make_bus(*entries, clock=None) -> world.SimBus:
    servos, ram = busfile.build_servos(list(entries), "test bench")
    bus = world.SimBus(servos, None, ram)
    if clock is not None:
        bus.clock = clock
    return bus


def xm(servo_id=1, baud=57600, **values):
    entry = {"id": servo_id, "model": "XM430-W350", "baud": baud}
    if values:
        entry["values"] = {name.replace("_", " "): v for name, v in values.items()}
    return entry


def events(bus, packet, baud=57600):
    """Everything the host receives for ``packet`` (an InstructionPacket or raw bytes)."""
    wire = packet if isinstance(packet, bytes) else encode(packet)
    return parse_all(b"".join(reply for _, reply in bus.transact(wire, baud)))


def statuses(bus, packet, baud=57600):
    found = events(bus, packet, baud)
    assert all(isinstance(e, Frame) for e in found), found
    return [e.packet for e in found]


def status(bus, packet, baud=57600) -> StatusPacket:
    """The one status packet ``packet`` gets."""
    got = statuses(bus, packet, baud)
    assert len(got) == 1, got
    return got[0]


def u32(value: int) -> bytes:
    return struct.pack("<i", value)


def read_value(bus, servo_id, address, size, signed=False, baud=57600) -> int:
    reply = status(bus, b.read(servo_id, address, size), baud)
    assert reply.error_number == 0, reply
    return int.from_bytes(reply.params, "little", signed=signed)


def write_ok(bus, servo_id, address, data, baud=57600) -> None:
    reply = status(bus, b.write(servo_id, address, data), baud)
    assert (reply.servo_id, reply.error) == (servo_id, 0), reply


# ---------------------------------------------------------------- ping, read, write
def test_ping_answers_model_number_and_firmware():
    bus = make_bus(xm(1), {"id": 2, "model": "XL430-W250"})
    one, two = status(bus, b.ping(1)), status(bus, b.ping(2))
    assert (one.servo_id, one.error, struct.unpack("<HB", one.params)) == (1, 0, (1020, 48))
    assert (two.servo_id, struct.unpack("<HB", two.params)) == (2, (1060, 48))
    assert events(bus, b.ping(9)) == []  # nobody at ID 9


def test_read_returns_the_control_table_bytes():
    bus = make_bus(xm(1))
    assert read_value(bus, 1, MODEL_NUMBER, 2) == 1020
    assert read_value(bus, 1, ID, 1) == 1
    assert read_value(bus, 1, RETURN_DELAY, 1) == 250
    several = status(bus, b.read(1, ID, 3))  # ID, Baud Rate, Return Delay Time in one read
    assert several.params == bytes((1, 1, 250))


def test_write_then_read_back():
    bus = make_bus(xm(1))
    write_ok(bus, 1, GOAL_POSITION, u32(1234))
    write_ok(bus, 1, LED, b"\x01")
    assert read_value(bus, 1, GOAL_POSITION, 4) == 1234
    assert read_value(bus, 1, LED, 1) == 1


def test_reg_write_waits_for_action_and_registered_goes_1_then_0():
    bus = make_bus(xm(1))
    assert read_value(bus, 1, REGISTERED, 1) == 0
    assert status(bus, b.reg_write(1, LED, b"\x01")).error == 0
    assert read_value(bus, 1, REGISTERED, 1) == 1
    assert read_value(bus, 1, LED, 1) == 0  # held, not applied
    assert status(bus, b.action(1)).error == 0
    assert read_value(bus, 1, REGISTERED, 1) == 0
    assert read_value(bus, 1, LED, 1) == 1


def test_broadcast_action_applies_every_registered_write_without_reply():
    bus = make_bus(xm(1), xm(2))
    status(bus, b.reg_write(1, LED, b"\x01"))
    status(bus, b.reg_write(2, LED, b"\x01"))
    assert events(bus, b.action()) == []
    assert read_value(bus, 1, LED, 1) == read_value(bus, 2, LED, 1) == 1


# ---------------------------------------------------------------- error numbers
def test_action_with_nothing_registered_is_instruction_error():
    bus = make_bus(xm(1))
    assert status(bus, b.action(1)).error == INSTRUCTION_ERROR


def test_unknown_instruction_is_instruction_error():
    bus = make_bus(xm(1))
    assert status(bus, InstructionPacket(1, 0x42)).error == INSTRUCTION_ERROR


def _bad_crc(packet) -> bytes:
    wire = bytearray(encode(packet))
    wire[-1] ^= 0x5A
    return bytes(wire)


def test_bad_crc_addressed_to_the_servo_gets_crc_error():
    bus = make_bus(xm(1))
    reply = status(bus, _bad_crc(b.write(1, LED, b"\x01")))
    assert (reply.servo_id, reply.error) == (1, CRC_ERROR)
    assert read_value(bus, 1, LED, 1) == 0  # the write was not carried out


def test_bad_crc_addressed_elsewhere_or_broadcast_gets_nothing():
    bus = make_bus(xm(1))
    assert events(bus, _bad_crc(b.ping(7))) == []
    assert events(bus, _bad_crc(b.ping(0xFE))) == []
    assert status(bus, b.ping(1)).error == 0  # and the servo still hears the next packet


def test_value_outside_min_max_is_data_range_error():
    bus = make_bus(xm(1))
    assert status(bus, b.write(1, TEMPERATURE_LIMIT, b"\x65")).error == DATA_RANGE  # 101 > max 100
    assert status(bus, b.write(1, SRL, b"\x03")).error == DATA_RANGE  # levels are 0..2
    assert read_value(bus, 1, TEMPERATURE_LIMIT, 1) == 80  # unchanged


def test_write_shorter_than_the_item_is_data_length_error():
    bus = make_bus(xm(1))
    assert status(bus, b.write(1, GOAL_POSITION, b"\x00\x02")).error == DATA_LENGTH
    assert status(bus, b.write(1, MAX_VOLTAGE, b"\x50")).error == DATA_LENGTH
    assert read_value(bus, 1, MAX_VOLTAGE, 2) == 160


def test_value_outside_the_limit_items_is_data_limit_error():
    bus = make_bus(xm(1))
    assert status(bus, b.write(1, GOAL_VELOCITY, u32(201))).error == DATA_LIMIT  # Velocity Limit is 200
    assert status(bus, b.write(1, GOAL_VELOCITY, u32(200))).error == 0
    assert status(bus, b.write(1, GOAL_POSITION, u32(5000))).error == DATA_LIMIT  # Max Position Limit 4095


def test_writing_a_read_only_item_is_access_error():
    bus = make_bus(xm(1))
    assert status(bus, b.write(1, PRESENT_POSITION, u32(10))).error == ACCESS
    assert status(bus, b.write(1, MODEL_NUMBER, b"\x00\x00")).error == ACCESS
    assert read_value(bus, 1, MODEL_NUMBER, 2) == 1020


def test_writing_eeprom_while_torque_is_on_is_access_error():
    bus = make_bus(xm(1))
    write_ok(bus, 1, TORQUE, b"\x01")
    assert status(bus, b.write(1, RETURN_DELAY, b"\x00")).error == ACCESS
    assert status(bus, b.write(1, ID, b"\x05")).error == ACCESS
    assert read_value(bus, 1, RETURN_DELAY, 1) == 250
    write_ok(bus, 1, TORQUE, b"\x00")
    write_ok(bus, 1, RETURN_DELAY, b"\x00")
    assert read_value(bus, 1, RETURN_DELAY, 1) == 0


def test_reading_an_undefined_address_is_access_error():
    bus = make_bus(xm(1))
    assert status(bus, b.read(1, 148, 2)).error == ACCESS  # gap after Backup Ready (147)
    assert status(bus, b.read(1, 4000, 1)).error == ACCESS  # past the end of the table
    # the sim lets a read that starts on an item run on across a gap (see docs/simulator.md)
    assert status(bus, b.read(1, PRESENT_TEMPERATURE, 4)).error == 0


def _table_with_write_only_item() -> ControlTable:
    items = (
        Item("Model Number", 0, 2, "R", "EEPROM", initial=4242),
        Item("ID", 7, 1, "RW", "EEPROM", initial=1, min=0, max=252),
        Item("Baud Rate", 8, 1, "RW", "EEPROM", initial=1, min=0, max=1),
        Item("Torque Enable", 64, 1, "RW", "RAM", initial=0, min=0, max=1),
        Item("Unlock Key", 66, 2, "W", "RAM", initial=0),
    )
    return ControlTable("TEST-W", 4242, "TEST", items, baud_rates={0: 9600, 1: 57600})


def test_reading_a_write_only_item_is_access_error():
    servo = SimServo(_table_with_write_only_item(), 1, 57600)
    bus = world.SimBus([servo])
    assert status(bus, b.read(1, 66, 2)).error == ACCESS
    assert status(bus, b.read(1, 64, 4)).error == ACCESS  # a span that covers it
    assert status(bus, b.write(1, 66, b"\x12\x34")).error == 0
    assert status(bus, b.read(1, 64, 1)).error == 0


def test_clear_while_moving_is_result_fail_and_clears_once_stopped():
    clock = FakeClock()
    bus = make_bus(xm(1, Operating_Mode=4), clock=clock)  # extended position: multi-turn
    write_ok(bus, 1, TORQUE, b"\x01")
    write_ok(bus, 1, GOAL_POSITION, u32(9000))
    clock.advance(0.05)
    assert read_value(bus, 1, MOVING, 1) == 1
    assert status(bus, b.clear_multi_turn(1)).error == RESULT_FAIL
    clock.advance(10)
    assert read_value(bus, 1, PRESENT_POSITION, 4, signed=True) == 9000
    assert read_value(bus, 1, MOVING, 1) == 0
    assert status(bus, b.clear_multi_turn(1)).error == 0
    assert read_value(bus, 1, PRESENT_POSITION, 4, signed=True) == 9000 % 4096  # within one turn


def test_clear_with_a_wrong_key_is_instruction_error():
    bus = make_bus(xm(1))
    assert status(bus, InstructionPacket(1, 0x10, b"\x01\x00\x00\x00\x00")).error == INSTRUCTION_ERROR


# ---------------------------------------------------------------- Alert bit
def test_hardware_error_sets_the_alert_bit_in_every_reply():
    bus = make_bus(xm(1, Hardware_Error_Status=0x04), xm(2))
    assert status(bus, b.ping(1)).error == ALERT
    assert status(bus, b.write(1, LED, b"\x01")).error == ALERT
    assert status(bus, b.write(1, TEMPERATURE_LIMIT, b"\xff")).error == ALERT | DATA_RANGE
    reply = status(bus, b.read(1, HW_ERROR, 1))
    assert (reply.error, reply.params) == (ALERT, b"\x04")
    sync = statuses(bus, b.sync_read(PRESENT_POSITION, 4, [1, 2]))
    assert [(s.servo_id, s.error) for s in sync] == [(1, ALERT), (2, 0)]
    fast = status(bus, b.fast_sync_read(PRESENT_POSITION, 4, [1, 2]))
    slots = split_fast_reply(encode_fast(fast), [4, 4]).slots
    assert [(s.servo_id, s.error) for s in slots] == [(1, ALERT), (2, 0)]


def encode_fast(packet: StatusPacket) -> bytes:
    from dxlcli.protocol import encode_status

    return encode_status(packet, stuffing=False)


# ---------------------------------------------------------------- Status Return Level
@pytest.mark.parametrize(
    "level, answered",
    [
        (0, {"ping"}),
        (1, {"ping", "read", "sync_read", "bulk_read", "fast_sync_read"}),
        (2, {"ping", "read", "sync_read", "bulk_read", "fast_sync_read", "write", "reg_write", "reboot"}),
    ],
)
def test_status_return_level_decides_what_gets_a_reply(level, answered):
    bus = make_bus(xm(1, Status_Return_Level=level))
    requests = {
        "ping": b.ping(1),
        "read": b.read(1, PRESENT_POSITION, 4),
        "sync_read": b.sync_read(PRESENT_POSITION, 4, [1]),
        "bulk_read": b.bulk_read([(1, PRESENT_POSITION, 4)]),
        "fast_sync_read": b.fast_sync_read(PRESENT_POSITION, 4, [1]),
        "write": b.write(1, LED, b"\x01"),
        "reg_write": b.reg_write(1, LED, b"\x00"),
        "reboot": b.reboot(1),  # last: it puts RAM (and the level) back to 2
    }
    got = {name for name, packet in requests.items() if statuses(bus, packet)}
    assert got == answered


def test_silent_write_is_still_carried_out():
    bus = make_bus(xm(1, Status_Return_Level=1))
    assert events(bus, b.write(1, LED, b"\x01")) == []
    assert read_value(bus, 1, LED, 1) == 1


# ---------------------------------------------------------------- Return Delay Time
@pytest.mark.parametrize("raw, seconds", [(0, 0.0), (10, 20e-6), (250, 500e-6), (254, 508e-6)])
def test_return_delay_time_offsets_the_reply(raw, seconds):
    bus = make_bus(xm(1, Return_Delay_Time=raw))
    (offset, reply), = bus.transact(encode(b.ping(1)), 57600)
    assert offset == pytest.approx(seconds)
    assert parse_all(reply)[0].packet.servo_id == 1


# ---------------------------------------------------------------- ID and baud changes
def test_id_change_takes_effect_at_once_reply_from_new_id():
    bus = make_bus(xm(1))
    reply = status(bus, b.write(1, ID, b"\x07"))
    assert (reply.servo_id, reply.error) == (7, 0)
    assert events(bus, b.ping(1)) == []
    assert status(bus, b.ping(7)).servo_id == 7


def test_baud_change_takes_effect_after_the_reply():
    bus = make_bus(xm(1))
    reply = status(bus, b.write(1, BAUD, b"\x03"), baud=57600)  # 3 = 1 Mbps; the reply still at 57600
    assert (reply.servo_id, reply.error) == (1, 0)
    assert events(bus, b.ping(1), baud=57600) == []
    assert status(bus, b.ping(1), baud=1_000_000).servo_id == 1


def test_servo_at_another_rate_hears_nothing():
    bus = make_bus(xm(1, baud=1_000_000))
    assert events(bus, b.write(1, LED, b"\x01"), baud=57600) == []
    assert read_value(bus, 1, LED, 1, baud=1_000_000) == 0


def test_two_servos_with_one_id_collide_into_garbage():
    bus = make_bus(xm(1), {"id": 1, "model": "XL430-W250"}, xm(2))
    raw = b"".join(r for _, r in bus.transact(encode(b.ping(1)), 57600))
    assert raw  # bytes did arrive ...
    found = parse_all(raw)
    assert found and not any(isinstance(e, Frame) for e in found)  # ... but no packet
    assert all(isinstance(e, BadFrame) for e in found)
    ping_all = parse_all(b"".join(r for _, r in bus.transact(encode(b.ping(0xFE)), 57600)))
    good = [e.packet.servo_id for e in ping_all if isinstance(e, Frame)]
    assert good == [2]
    assert any(isinstance(e, BadFrame) for e in ping_all)


# ---------------------------------------------------------------- factory reset, reboot
def _customised_bus():
    bus = make_bus(xm(1))
    write_ok(bus, 1, RETURN_DELAY, b"\x00")
    write_ok(bus, 1, TEMPERATURE_LIMIT, b"\x46")
    assert status(bus, b.write(1, ID, b"\x05")).servo_id == 5
    write_ok(bus, 5, BAUD, b"\x02")  # 115200
    return bus


@pytest.mark.parametrize(
    "option, servo_id, baud",
    [(0xFF, 1, 57600), (0x01, 5, 57600), (0x02, 5, 115200)],
    ids=["all", "all-but-id", "all-but-id-and-baud"],
)
def test_factory_reset_options_keep_what_they_say(option, servo_id, baud):
    bus = _customised_bus()
    reply = status(bus, b.factory_reset(5, option), baud=115200)  # answered from the old ID at the old rate
    assert (reply.servo_id, reply.error) == (5, 0)
    assert status(bus, b.ping(servo_id), baud=baud).servo_id == servo_id
    assert read_value(bus, servo_id, RETURN_DELAY, 1, baud=baud) == 250
    assert read_value(bus, servo_id, TEMPERATURE_LIMIT, 1, baud=baud) == 80


def test_broadcast_factory_reset_all_does_nothing():
    bus = _customised_bus()
    assert events(bus, b.factory_reset(0xFE, 0xFF), baud=115200) == []
    assert read_value(bus, 5, TEMPERATURE_LIMIT, 1, baud=115200) == 70


def test_broadcast_factory_reset_but_id_resets_everyone_silently():
    bus = make_bus(xm(1), xm(2))
    write_ok(bus, 1, TEMPERATURE_LIMIT, b"\x46")
    write_ok(bus, 2, TEMPERATURE_LIMIT, b"\x46")
    assert events(bus, b.factory_reset(0xFE, 0x01)) == []
    assert read_value(bus, 1, TEMPERATURE_LIMIT, 1) == read_value(bus, 2, TEMPERATURE_LIMIT, 1) == 80


def test_factory_reset_keeps_the_horn_where_it_is():
    clock = FakeClock()
    bus = make_bus(xm(1), clock=clock)
    write_ok(bus, 1, TORQUE, b"\x01")
    write_ok(bus, 1, GOAL_POSITION, u32(3000))
    clock.advance(5)
    status(bus, b.factory_reset(1, 0x02))
    assert read_value(bus, 1, TORQUE, 1) == 0
    assert read_value(bus, 1, PRESENT_POSITION, 4) == 3000


def test_reboot_resets_ram_turns_torque_off_and_keeps_eeprom():
    clock = FakeClock()
    bus = make_bus(xm(1), clock=clock)
    write_ok(bus, 1, RETURN_DELAY, b"\x0a")
    write_ok(bus, 1, LED, b"\x01")
    write_ok(bus, 1, TORQUE, b"\x01")
    write_ok(bus, 1, GOAL_POSITION, u32(3000))
    clock.advance(5)
    status(bus, b.reg_write(1, LED, b"\x00"))
    assert status(bus, b.reboot(1)).error == 0
    assert read_value(bus, 1, TORQUE, 1) == 0
    assert read_value(bus, 1, LED, 1) == 0
    assert read_value(bus, 1, REGISTERED, 1) == 0
    assert status(bus, b.action(1)).error == INSTRUCTION_ERROR  # the Reg Write is gone
    assert read_value(bus, 1, RETURN_DELAY, 1) == 10  # EEPROM kept
    assert read_value(bus, 1, PRESENT_POSITION, 4) == 3000  # the horn did not move
    assert read_value(bus, 1, GOAL_POSITION, 4) == 3000


def test_reboot_clears_a_hardware_error():
    bus = make_bus(xm(1, Hardware_Error_Status=0x20))
    assert status(bus, b.reboot(1)).error == ALERT  # the reply goes out before the reboot
    assert status(bus, b.ping(1)).error == 0


# ---------------------------------------------------------------- motion and sensors
def test_goal_position_moves_present_position_over_time():
    clock = FakeClock()
    bus = make_bus(xm(1), clock=clock)
    start = read_value(bus, 1, PRESENT_POSITION, 4)
    assert start == 2048 and read_value(bus, 1, MOVING, 1) == 0
    write_ok(bus, 1, GOAL_POSITION, u32(3000))
    clock.advance(1.0)
    assert read_value(bus, 1, PRESENT_POSITION, 4) == start  # torque off: it cannot move
    write_ok(bus, 1, TORQUE, b"\x01")
    assert read_value(bus, 1, GOAL_POSITION, 4) == start  # torque on holds where it is
    write_ok(bus, 1, GOAL_POSITION, u32(3000))
    clock.advance(0.05)
    halfway = read_value(bus, 1, PRESENT_POSITION, 4)
    assert start < halfway < 3000
    assert read_value(bus, 1, MOVING, 1) == 1
    assert read_value(bus, 1, PRESENT_VELOCITY, 4, signed=True) > 0
    clock.advance(0.05)
    assert halfway < read_value(bus, 1, PRESENT_POSITION, 4) < 3000
    clock.advance(5)
    assert read_value(bus, 1, PRESENT_POSITION, 4) == 3000
    assert read_value(bus, 1, MOVING, 1) == 0
    assert read_value(bus, 1, PRESENT_VELOCITY, 4) == 0


def test_profile_velocity_sets_the_speed():
    travelled = {}
    for profile in (0, 20):  # 0: the sim's default top speed; 20 x 0.229 rpm is slower
        buses.forget_buses()
        clock = FakeClock()
        bus = make_bus(xm(1, Profile_Velocity=profile), clock=clock)
        write_ok(bus, 1, TORQUE, b"\x01")
        write_ok(bus, 1, GOAL_POSITION, u32(4000))
        clock.advance(0.1)  # past the start, where the servo lags its trajectory (P-only following error)
        started = read_value(bus, 1, PRESENT_POSITION, 4)
        clock.advance(0.1)
        travelled[profile] = read_value(bus, 1, PRESENT_POSITION, 4) - started
    assert 0 < travelled[20] < travelled[0]
    assert travelled[20] == pytest.approx(20 * 0.229 / 60 * 4096 * 0.1, abs=2)


@pytest.mark.parametrize("model", ["XM430-W350", "XL430-W250", "XL330-M288", "H42-20-S300-R", "XL-320"])
def test_temperature_and_voltage_are_plausible(model):
    table = get_registry().model(model)
    bus = make_bus({"id": 1, "model": model})
    temperature = table.role("temperature")
    volts = table.role("voltage")
    assert 15 <= read_value(bus, 1, temperature.address, temperature.size) <= 50
    volts_value = read_value(bus, 1, volts.address, volts.size) * volts.scale
    low, high = table.find("Min Voltage Limit"), table.find("Max Voltage Limit")
    assert low.initial * low.scale <= volts_value <= high.initial * high.scale


# ---------------------------------------------------------------- group instructions
def test_sync_write_and_sync_read():
    bus = make_bus(xm(1), xm(2), xm(3))
    assert events(bus, b.sync_write(GOAL_POSITION, 4, {1: u32(150), 3: u32(170)})) == []
    replies = statuses(bus, b.sync_read(GOAL_POSITION, 4, [3, 1, 2]))
    assert [(r.servo_id, struct.unpack("<i", r.params)[0]) for r in replies] == [(3, 170), (1, 150), (2, 2048)]


def test_bulk_write_and_bulk_read():
    bus = make_bus(xm(1), {"id": 2, "model": "XL430-W250"})
    assert events(bus, b.bulk_write([(1, TEMPERATURE_LIMIT, b"\x46"), (2, LED, b"\x01")])) == []
    replies = statuses(bus, b.bulk_read([(2, LED, 1), (1, TEMPERATURE_LIMIT, 1)]))
    assert [(r.servo_id, r.params) for r in replies] == [(2, b"\x01"), (1, b"\x46")]


def test_group_write_with_a_bad_value_changes_only_the_good_ones():
    bus = make_bus(xm(1), xm(2))
    events(bus, b.sync_write(TEMPERATURE_LIMIT, 1, {1: b"\xff", 2: b"\x46"}))  # 255 is out of range
    assert read_value(bus, 1, TEMPERATURE_LIMIT, 1) == 80
    assert read_value(bus, 2, TEMPERATURE_LIMIT, 1) == 70


def test_sync_read_replies_follow_each_other_in_request_order():
    bus = make_bus(xm(1, Return_Delay_Time=0), xm(2, Return_Delay_Time=50))
    (t1, r1), (t2, r2) = bus.transact(encode(b.sync_read(PRESENT_POSITION, 4, [1, 2])), 57600)
    assert t1 == 0.0
    assert t2 == pytest.approx(len(r1) * 10 / 57600 + 100e-6)  # after the first reply, plus its own delay


def test_fast_sync_read_is_one_combined_reply():
    bus = make_bus(xm(1), xm(2), xm(3))
    write_ok(bus, 2, GOAL_POSITION, u32(100))
    reply = status(bus, b.fast_sync_read(GOAL_POSITION, 4, [2, 3, 1]))
    assert reply.servo_id == 0xFE
    fast = split_fast_reply(encode_fast(reply), [4, 4, 4])
    assert fast.problem is None
    assert [(s.servo_id, s.error, struct.unpack("<i", s.data)[0], s.crc_ok) for s in fast.slots] == [
        (2, 0, 100, True),
        (3, 0, 2048, True),
        (1, 0, 2048, True),
    ]


def test_fast_bulk_read_is_one_combined_reply():
    bus = make_bus(xm(1), {"id": 2, "model": "XL430-W250"})
    reply = status(bus, b.fast_bulk_read([(1, MODEL_NUMBER, 2), (2, ID, 2)]))
    fast = split_fast_reply(encode_fast(reply), [2, 2])
    assert fast.problem is None
    assert [(s.servo_id, s.data) for s in fast.slots] == [(1, struct.pack("<H", 1020)), (2, bytes((2, 1)))]


def test_fast_read_chain_is_cut_by_a_servo_that_does_not_answer():
    # ID 2 is at another rate: it never hears the request, so the chain stops after ID 1
    bus = make_bus(xm(1), xm(2, baud=1_000_000), xm(3))
    raw = b"".join(r for _, r in bus.transact(encode(b.fast_sync_read(PRESENT_POSITION, 4, [1, 2, 3])), 57600))
    found = parse_all(raw)
    assert len(found) == 1 and isinstance(found[0], BadFrame)  # the length field promised more
    cut = split_fast_reply(found[0].raw, [4, 4, 4])
    assert [(s.servo_id, s.data) for s in cut.good_slots] == [(1, u32(2048))]
    assert cut.problem


def test_fast_read_with_the_first_servo_missing_gets_nothing():
    bus = make_bus(xm(1), xm(3))
    assert events(bus, b.fast_sync_read(PRESENT_POSITION, 4, [2, 1, 3])) == []


def test_broadcast_ping_every_servo_answers_in_id_order():
    bus = make_bus(xm(5), {"id": 2, "model": "XL430-W250"}, xm(9), xm(7, baud=1_000_000))
    replies = statuses(bus, b.ping(0xFE))
    assert [(r.servo_id, struct.unpack("<HB", r.params)[0]) for r in replies] == [(2, 1060), (5, 1020), (9, 1020)]
