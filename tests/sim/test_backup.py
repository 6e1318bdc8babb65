"""SimServo: Control Table Backup (0x20), Startup Configuration at reboot, and the Clear options.

Rules from the e-manual (protocol2.md "Control Table Backup" and "Clear",
x/startup_configuration, y/clear_packet): store copies EEPROM and some RAM
items to a backup area and sets Backup Ready; restore brings EEPROM back and
reboots; both need torque off (Result Fail); X430/540 from firmware 45, X330
from 46; Error Clear (Clear 02 "ERCL") only on DYNAMIXEL-Y.
X series addresses (XC330-T288, XM430-W350), copied from the registry.
"""

import pytest

from dxlcli.protocol import InstructionPacket, StatusPacket, builders as b, encode, parse_all
from dxlcli.sim import buses, busfile, world
ID, TEMPERATURE_LIMIT, STARTUP_CONFIGURATION = 7, 31, 60
TORQUE, LED, PROFILE_VELOCITY, BACKUP_READY = 64, 65, 112, 147
Y_ERROR_CODE = 153
RESULT_FAIL, INSTRUCTION_ERROR = 1, 2
STORE, RESTORE = 0x01, 0x02


@pytest.fixture(autouse=True)
def _fresh_world():
    buses.forget_buses()
    yield
    buses.forget_buses()


def make_bus(*entries) -> world.SimBus:
    servos, ram = busfile.build_servos(list(entries), "test bench")
    return world.SimBus(servos, None, ram)


def servo(model="XC330-T288", servo_id=1, **extra):
    return {"id": servo_id, "model": model, "baud": 57600, **extra}


def status(bus, packet) -> StatusPacket:
    events = parse_all(b"".join(reply for _, reply in bus.transact(encode(packet), 57600)))
    assert len(events) == 1, events
    return events[0].packet


def silent(bus, packet) -> bool:
    return not bus.transact(encode(packet), 57600)


def read1(bus, address, servo_id=1) -> int:
    reply = status(bus, b.read(servo_id, address, 1))
    assert reply.error == 0, reply
    return reply.params[0]


def write_ok(bus, address, data, servo_id=1):
    reply = status(bus, b.write(servo_id, address, data))
    assert reply.error == 0, reply


def backup(bus, option, servo_id=1) -> StatusPacket:
    return status(bus, b.control_table_backup(servo_id, option))


# ---------------------------------------------------------------- store and restore
def test_store_sets_backup_ready():
    bus = make_bus(servo())
    assert read1(bus, BACKUP_READY) == 0
    reply = backup(bus, STORE)
    assert (reply.servo_id, reply.error, reply.params) == (1, 0, b"")
    assert read1(bus, BACKUP_READY) == 1


def test_restore_brings_eeprom_back_and_reboots():
    bus = make_bus(servo())
    assert read1(bus, TEMPERATURE_LIMIT) == 70
    assert backup(bus, STORE).error == 0
    write_ok(bus, TEMPERATURE_LIMIT, b"\x3c")  # 60
    write_ok(bus, LED, b"\x01")
    assert (read1(bus, TEMPERATURE_LIMIT), read1(bus, LED)) == (60, 1)
    assert backup(bus, RESTORE).error == 0
    assert read1(bus, TEMPERATURE_LIMIT) == 70  # EEPROM from the backup
    assert read1(bus, LED) == 0  # it rebooted: RAM at its initial values
    assert read1(bus, BACKUP_READY) == 1  # the backup is still there


def test_restore_brings_back_eeprom_only():
    bus = make_bus(servo())
    write_ok(bus, PROFILE_VELOCITY, (100).to_bytes(4, "little"))
    assert backup(bus, STORE).error == 0
    write_ok(bus, PROFILE_VELOCITY, (5).to_bytes(4, "little"))
    assert backup(bus, RESTORE).error == 0
    assert read1(bus, PROFILE_VELOCITY) == 0  # RAM is not restored by the instruction: initial after reboot


def test_restore_takes_the_saved_id_back_after_its_reply():
    bus = make_bus(servo())
    assert backup(bus, STORE).error == 0
    write_ok(bus, ID, b"\x05")
    assert read1(bus, ID, servo_id=5) == 5
    reply = backup(bus, RESTORE, servo_id=5)
    assert (reply.servo_id, reply.error) == (5, 0)  # answered before restoring
    assert silent(bus, b.ping(5))
    assert status(bus, b.ping(1)).error == 0


@pytest.mark.parametrize("option", [STORE, RESTORE])
def test_torque_on_is_result_fail(option):
    bus = make_bus(servo())
    if option == RESTORE:
        assert backup(bus, STORE).error == 0
    write_ok(bus, TEMPERATURE_LIMIT, b"\x3c")
    write_ok(bus, TORQUE, b"\x01")
    assert backup(bus, option).error == RESULT_FAIL
    assert read1(bus, TORQUE) == 1  # nothing happened: no reboot
    assert read1(bus, TEMPERATURE_LIMIT) == 60
    assert read1(bus, BACKUP_READY) == (1 if option == RESTORE else 0)


def test_restore_without_a_backup_is_result_fail():
    bus = make_bus(servo())
    assert backup(bus, RESTORE).error == RESULT_FAIL


def test_backup_ready_outlives_reboot_and_factory_reset():
    bus = make_bus(servo())
    assert backup(bus, STORE).error == 0
    assert status(bus, b.reboot(1)).error == 0
    assert read1(bus, BACKUP_READY) == 1
    assert status(bus, b.factory_reset(1, 0x02)).error == 0
    assert read1(bus, BACKUP_READY) == 1


@pytest.mark.parametrize("params", [b"\x01CTRX", b"\x01CTR", b"\x03CTRL", b"", b"\x02CTRL\x00"])
def test_bad_option_or_key_is_instruction_error(params):
    bus = make_bus(servo())
    assert status(bus, InstructionPacket(1, 0x20, params)).error == INSTRUCTION_ERROR
    assert read1(bus, BACKUP_READY) == 0


# ---------------------------------------------------------------- which models and firmware
@pytest.mark.parametrize("entry, supported", [
    (servo("XC330-T288", firmware=46), True),
    (servo("XC330-T288", firmware=45), False),  # X330 from v46
    (servo("XM430-W350", firmware=45), True),
    (servo("XM430-W350", firmware=44), False),  # X430 from v45
    (servo("XL430-W250"), True),
    (servo("MX-28(2.0)"), False),  # no Backup Ready in its table
    (servo("XC335-T332"), False),  # Startup Configuration but no Backup Ready
    (servo("XL-320"), False),
])
def test_only_models_and_firmware_with_it_take_the_instruction(entry, supported):
    bus = make_bus(entry)
    assert backup(bus, STORE).error == (0 if supported else INSTRUCTION_ERROR)


def test_broadcast_store_gets_no_reply_but_is_done():
    bus = make_bus(servo(servo_id=1), servo(servo_id=2))
    assert silent(bus, b.control_table_backup(254, STORE))
    assert (read1(bus, BACKUP_READY, 1), read1(bus, BACKUP_READY, 2)) == (1, 1)


# ---------------------------------------------------------------- Startup Configuration at reboot
def test_ram_restore_bit_brings_the_backups_ram_items_back_at_reboot():
    bus = make_bus(servo())
    write_ok(bus, PROFILE_VELOCITY, (100).to_bytes(4, "little"))
    write_ok(bus, STARTUP_CONFIGURATION, b"\x02")
    assert backup(bus, STORE).error == 0
    write_ok(bus, PROFILE_VELOCITY, (5).to_bytes(4, "little"))
    assert status(bus, b.reboot(1)).error == 0
    assert read1(bus, PROFILE_VELOCITY) == 100
    assert read1(bus, TORQUE) == 0
    write_ok(bus, STARTUP_CONFIGURATION, b"\x00")
    assert status(bus, b.reboot(1)).error == 0
    assert read1(bus, PROFILE_VELOCITY) == 0


def test_startup_torque_bit_turns_torque_on_at_reboot():
    bus = make_bus(servo())
    write_ok(bus, STARTUP_CONFIGURATION, b"\x01")
    assert status(bus, b.reboot(1)).error == 0
    assert read1(bus, TORQUE) == 1
    assert status(bus, b.read(1, 116, 4)).params == status(bus, b.read(1, 132, 4)).params  # holds where it is


def test_startup_configuration_needs_the_firmware_that_has_it():
    bus = make_bus(servo(firmware=45))  # X330: v46+
    write_ok(bus, STARTUP_CONFIGURATION, b"\x01")
    assert status(bus, b.reboot(1)).error == 0
    assert read1(bus, TORQUE) == 0


# ---------------------------------------------------------------- Clear options
def test_error_clear_on_y_clears_error_code():
    bus = make_bus(servo("YM070-210-M001-RH", values={"Error Code": 5}))
    assert read1(bus, Y_ERROR_CODE) == 5
    assert status(bus, b.clear_errors(1)).error == 0
    assert read1(bus, Y_ERROR_CODE) == 0


@pytest.mark.parametrize("model", ["XM430-W350", "XC330-T288", "MX-28(2.0)"])
def test_error_clear_elsewhere_is_instruction_error(model):
    bus = make_bus(servo(model))
    assert status(bus, b.clear_errors(1)).error == INSTRUCTION_ERROR


@pytest.mark.parametrize("params", [b"\x02DXL\"", b"\x02ERC", b"\x01ERCL", b"\x03DXL\"", b"\x01"])
def test_clear_with_a_key_of_another_option_or_none_is_instruction_error(params):
    bus = make_bus(servo("YM070-210-M001-RH", values={"Error Code": 5}))
    assert status(bus, InstructionPacket(1, 0x10, params)).error == INSTRUCTION_ERROR
    assert read1(bus, Y_ERROR_CODE) == 5


def test_multi_turn_clear_is_kept():
    bus = make_bus(servo("XM430-W350"))
    assert status(bus, b.clear_multi_turn(1)).error == 0
