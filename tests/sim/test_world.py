"""SimBus and the world: buses by target, persistence, faults, wire timing, stagger models.

Reading and building bus files is tests/sim/test_busfile.py.

Wire timing is checked only from below: a reply must never be readable
before a real bus could deliver it. Nothing here asserts an upper bound.
"""

import struct
import time
from pathlib import Path

import pytest
import serial
import yaml

import dxlcli.sim
from dxlcli.protocol import BadFrame, Frame, builders as b, encode, parse_all
from dxlcli.protocol.parser import BAD_CRC, GARBAGE
from dxlcli.sim import buses, busfile, world

RETURN_DELAY, TEMPERATURE_LIMIT, LED, ID, BAUD = 9, 31, 65, 7, 8
PRESENT_POSITION = 132


@pytest.fixture(autouse=True)
def _fresh_world():
    dxlcli.sim.register()
    buses.forget_buses()
    yield
    buses.forget_buses()


def write_bus_file(path: Path, servos) -> Path:
    path.write_text(yaml.safe_dump({"servos": servos}), encoding="utf-8")
    return path


@pytest.fixture
def bench(tmp_path) -> Path:
    return write_bus_file(
        tmp_path / "bench.yaml",
        [
            {"id": 1, "model": "XM430-W350", "baud": 57600},
            {"id": 2, "model": "XL430-W250", "baud": 57600},
            {"id": 3, "model": "XM430-W350", "baud": 1000000},
        ],
    )


def open_sim(target: str, query: str = "", baud: int = 57600, timeout: float = 0.2):
    url = f"sim://{target}" + (f"?{query}" if query else "")
    return serial.serial_for_url(url, baudrate=baud, timeout=timeout)


def ask(port, packet):
    """Write ``packet`` and parse what is readable at once (timing=immediate: everything)."""
    port.write(encode(packet))
    return parse_all(port.read(port.in_waiting))


def frames(found):
    return [e.packet for e in found if isinstance(e, Frame)]


def offsets(bus, packet, baud=57600, stagger="back-to-back", faults=None):
    return bus.transact(encode(packet), baud, faults, stagger)


# ---------------------------------------------------------------- buses by target
def test_ports_on_one_target_share_one_bus(bench, monkeypatch):
    monkeypatch.chdir(bench.parent)
    first = open_sim("bench.yaml")
    assert frames(ask(first, b.write(1, LED, b"\x01")))[0].error == 0
    first.close()
    second = open_sim(str(bench))  # the same file, absolute: the same servos
    reply = frames(ask(second, b.read(1, LED, 1)))[0]
    assert reply.params == b"\x01"
    assert buses.get_bus("bench.yaml") is buses.get_bus(str(bench))


def test_forget_buses_reloads_from_the_file(bench):
    bus = buses.get_bus(str(bench))
    offsets(bus, b.write(1, LED, b"\x01"))
    buses.forget_buses()
    again = buses.get_bus(str(bench))
    assert again is not bus
    assert again.servos[0].memory[LED] == 0


def test_builtin_bench_is_the_default_bench():
    bus = buses.get_bus("")
    got = [(s.servo_id, s.table.model, s.baud) for s in bus.servos]
    assert got == [(e["id"], e["model"], e["baud"]) for e in busfile.DEFAULT_BENCH]


# ---------------------------------------------------------------- persistence
def test_eeprom_changes_are_written_to_the_bus_file_and_ram_is_not(bench):
    port = open_sim(str(bench))
    for packet in (
        b.write(1, TEMPERATURE_LIMIT, b"\x46"),  # EEPROM
        b.write(1, LED, b"\x01"),  # RAM
        b.write(2, ID, b"\x07"),  # EEPROM: the ID
        b.write(7, BAUD, b"\x03"),  # EEPROM: the rate (after the reply)
    ):
        assert frames(ask(port, packet))[0].error == 0
    port.close()
    saved = yaml.safe_load(bench.read_text())
    assert saved["servos"][0]["values"] == {"Temperature Limit": 70}
    assert saved["servos"][1]["id"] == 7 and saved["servos"][1]["baud"] == 1000000

    buses.forget_buses()  # as a second process would: read the file again
    again = open_sim(str(bench))
    assert frames(ask(again, b.read(1, TEMPERATURE_LIMIT, 1)))[0].params == b"\x46"
    assert frames(ask(again, b.read(1, LED, 1)))[0].params == b"\x00"
    assert ask(again, b.ping(7)) == []  # now at 1 Mbps
    again.baudrate = 1000000
    assert frames(ask(again, b.ping(7)))[0].servo_id == 7


def test_ram_power_up_values_in_the_file_are_kept_on_save(tmp_path):
    path = write_bus_file(
        tmp_path / "b.yaml", [{"id": 1, "model": "XM430-W350", "values": {"Hardware Error Status": 4}}]
    )
    bus = buses.get_bus(str(path))
    offsets(bus, b.write(1, RETURN_DELAY, b"\x00"))
    saved = yaml.safe_load(path.read_text())
    assert saved["servos"][0]["values"] == {"Hardware Error Status": 4, "Return Delay Time": 0}


def test_builtin_bench_has_no_file_and_writes_none(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    port = open_sim("")
    assert frames(ask(port, b.write(1, TEMPERATURE_LIMIT, b"\x46")))[0].error == 0
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------- faults
def _bench_bus():
    return busfile.default_bus()


def test_drop_one_loses_every_reply():
    bus = _bench_bus()
    faults = world.Faults(drop=1.0, rng=__import__("random").Random(1))
    for packet in (b.ping(1), b.read(1, PRESENT_POSITION, 4), b.ping(0xFE), b.sync_read(PRESENT_POSITION, 4, [1, 2])):
        assert bus.transact(encode(packet), 57600, faults) == []


def test_corrupt_one_gives_crc_failures_only():
    port = open_sim("", "corrupt=1.0&seed=3")
    for _ in range(20):
        found = ask(port, b.read(1, PRESENT_POSITION, 4))
        assert found and not frames(found)
        assert all(isinstance(e, BadFrame) and e.kind == BAD_CRC for e in found), found


def test_noise_puts_garbage_before_a_good_packet():
    port = open_sim("", "noise=1.0&seed=5")
    for _ in range(10):
        found = ask(port, b.ping(1))
        assert isinstance(found[0], BadFrame) and found[0].kind == GARBAGE
        assert [p.servo_id for p in frames(found)] == [1]


def test_silent_id_never_answers_and_the_others_do():
    port = open_sim("", "silent=2")
    assert ask(port, b.ping(2)) == []
    assert [p.servo_id for p in frames(ask(port, b.ping(1)))] == [1]
    assert [p.servo_id for p in frames(ask(port, b.ping(0xFE)))] == [1]
    assert frames(ask(port, b.write(2, LED, b"\x01"))) == []
    assert buses.get_bus("").servos[1].memory[LED] == 1  # it still obeys: it only never speaks


def test_silent_servo_cuts_a_fast_read_chain_and_good_slots_stay_valid():
    from dxlcli.protocol.fast import split_fast_reply

    port = open_sim("", "silent=2")
    found = ask(port, b.fast_sync_read(PRESENT_POSITION, 4, [1, 2]))
    assert not frames(found)
    cut = split_fast_reply(found[0].raw, [4, 4])
    assert [s.servo_id for s in cut.good_slots] == [1] and cut.slots[0].crc_ok


def test_a_seed_repeats_the_same_faults():
    def run(seed):
        port = open_sim("", f"drop=0.3&corrupt=0.3&noise=0.3&seed={seed}")
        out = []
        for _ in range(30):
            port.write(encode(b.ping(1)))
            out.append(port.read(port.in_waiting))
        port.close()
        return out

    first = run(7)
    assert run(7) == first
    assert run(8) != first
    assert b"" in first and any(len(r) > 14 for r in first)  # some dropped, some noisy


# ---------------------------------------------------------------- wire timing
def _slow_bench(tmp_path, delay_raw=254):
    return write_bus_file(
        tmp_path / "slow.yaml",
        [{"id": 1, "model": "XM430-W350", "baud": 9600, "values": {"Return Delay Time": delay_raw}}],
    )


def test_immediate_timing_reply_is_readable_at_once(tmp_path):
    port = open_sim(str(_slow_bench(tmp_path)), baud=9600, timeout=0)
    port.write(encode(b.ping(1)))
    assert port.in_waiting == 14


def test_wire_timing_reply_not_readable_before_it_could_arrive(tmp_path):
    port = open_sim(str(_slow_bench(tmp_path)), "timing=wire", baud=9600, timeout=1.0)
    request = encode(b.ping(1))
    earliest = (len(request) + 14) * 10 / 9600 + 254 * 2e-6  # request + reply at 10 bits a byte + delay
    start = time.monotonic()
    port.write(request)
    reply = port.read(14)
    elapsed = time.monotonic() - start
    assert len(reply) == 14 and parse_all(reply)[0].packet.servo_id == 1
    assert elapsed >= earliest


def test_wire_timing_sync_read_second_reply_after_the_first(tmp_path):
    path = write_bus_file(
        tmp_path / "two.yaml",
        [{"id": 1, "model": "XM430-W350", "baud": 9600}, {"id": 2, "model": "XM430-W350", "baud": 9600}],
    )
    port = open_sim(str(path), "timing=wire", baud=9600, timeout=1.0)
    request = encode(b.sync_read(PRESENT_POSITION, 4, [1, 2]))
    start = time.monotonic()
    port.write(request)
    first = port.read(15)
    first_at = time.monotonic() - start
    second = port.read(15)
    second_at = time.monotonic() - start
    assert [p.servo_id for p in frames(parse_all(first + second))] == [1, 2]
    assert first_at >= (len(request) + 15) * 10 / 9600 + 500e-6
    assert second_at >= (len(request) + 30) * 10 / 9600 + 2 * 500e-6


# ---------------------------------------------------------------- stagger models
T14 = 14 * 10 / 57600  # a ping reply at 57600


def _ping_bus(delays, baud=57600):
    entries = [
        {"id": servo_id, "model": "XM430-W350", "baud": baud, "values": {"Return Delay Time": raw}}
        for servo_id, raw in delays.items()
    ]
    servos, ram = busfile.build_servos(entries, "test")
    return world.SimBus(servos, None, ram)


def test_back_to_back_each_reply_follows_the_previous():
    bus = _ping_bus({5: 0, 1: 250, 3: 100})  # listed out of order on purpose
    got = offsets(bus, b.ping(0xFE), stagger="back-to-back")
    assert [parse_all(r)[0].packet.servo_id for _, r in got] == [1, 3, 5]
    starts = [t for t, _ in got]
    assert starts == pytest.approx([500e-6, 500e-6 + T14 + 200e-6, 500e-6 + T14 + 200e-6 + T14])


def test_slot_each_id_has_its_own_turn():
    bus = _ping_bus({1: 250, 3: 100, 5: 0})
    starts = [t for t, _ in offsets(bus, b.ping(0xFE), stagger="slot")]
    assert starts == pytest.approx([1 * (T14 + 500e-6) + 500e-6, 3 * (T14 + 200e-6) + 200e-6, 5 * T14])


def test_3ms_each_id_answers_3ms_apart():
    bus = _ping_bus({1: 250, 3: 100, 5: 0})
    starts = [t for t, _ in offsets(bus, b.ping(0xFE), stagger="3ms")]
    assert starts == pytest.approx([0.003 + 500e-6, 0.009 + 200e-6, 0.015])


def test_3ms_turns_wait_for_a_reply_still_on_the_line():
    bus = _ping_bus({1: 0, 2: 0}, baud=9600)
    (t1, r1), (t2, _) = bus.transact(encode(b.ping(0xFE)), 9600, None, "3ms")  # a reply takes 14.6 ms
    assert t1 == pytest.approx(0.003)
    assert t2 == pytest.approx(t1 + len(r1) * 10 / 9600)


def test_wire_timing_broadcast_ping_arrives_in_id_order_after_each_offset(tmp_path):
    path = write_bus_file(
        tmp_path / "p.yaml", [{"id": i, "model": "XM430-W350", "values": {"Return Delay Time": 0}} for i in (1, 2)]
    )
    port = open_sim(str(path), "timing=wire&stagger=3ms", timeout=1.0)
    request = encode(b.ping(0xFE))
    start = time.monotonic()
    port.write(request)
    first = port.read(14)
    first_at = time.monotonic() - start
    second = port.read(14)
    second_at = time.monotonic() - start
    assert [p.servo_id for p in frames(parse_all(first + second))] == [1, 2]
    request_s = len(request) * 10 / 57600
    assert first_at >= request_s + 0.003 + T14
    assert second_at >= request_s + 0.006 + T14


def test_collision_never_passes_as_a_packet():
    # every pairing of IDs 0..30 with two models: the mix of two replies must never parse as a packet
    for servo_id in range(31):
        servos, _ = busfile.build_servos(
            [{"id": servo_id, "model": "XM430-W350"}, {"id": servo_id, "model": "XL430-W250"}], "test"
        )
        bus = world.SimBus(servos)
        raw = b"".join(r for _, r in bus.transact(encode(b.ping(servo_id)), 57600))
        assert raw and not frames(parse_all(raw)), servo_id


def test_garbage_before_a_packet_is_skipped():
    bus = busfile.default_bus()
    garbage = bytes(range(256)) + b"\xff\xff\xfd\x00"
    assert bus.transact(garbage, 57600) == []
    (_, reply), = bus.transact(encode(b.ping(1)), 57600)  # the bytes before a packet do not stop it
    assert parse_all(reply)[0].packet.servo_id == 1


def test_corrupted_status_packet_gets_no_crc_error_reply():
    bus = busfile.default_bus()
    status = bytearray(encode(b.status(1, 0, b"")))
    status[-1] ^= 0xFF
    assert bus.transact(bytes(status), 57600) == []


def test_eeprom_items_without_an_initial_value_persist_too(tmp_path):
    from dxlcli.registry import get_registry

    model = "PH54-200-S500-R"
    item = get_registry().model(model).item("Indirect Address 1")
    assert item.eeprom and item.initial is None  # the data has no out-of-the-box value for it
    path = write_bus_file(tmp_path / "p.yaml", [{"id": 1, "model": model}])
    bus = buses.get_bus(str(path))
    reply = parse_all(bus.transact(encode(b.write(1, item.address, struct.pack("<H", 600))), 57600)[0][1])
    assert reply[0].packet.error == 0
    buses.forget_buses()
    again = buses.get_bus(str(path))
    assert again.servos[0].get(item) == 600


def test_saving_keeps_the_bus_file_mode(bench):
    bench.chmod(0o640)
    bus = buses.get_bus(str(bench))
    bus.transact(encode(b.write(1, TEMPERATURE_LIMIT, b"\x46")), 57600)
    assert "Temperature Limit: 70" in bench.read_text()
    assert bench.stat().st_mode & 0o777 == 0o640
    # no temporary file left; only the lock of the bus this process holds, gone once it is dropped
    assert sorted(p.name for p in bench.parent.iterdir()) == [".bench.yaml.lock", "bench.yaml"]
    buses.forget_buses()
    assert [p.name for p in bench.parent.iterdir()] == ["bench.yaml"]


def test_a_second_process_sees_eeprom_but_not_ram(bench):
    import subprocess
    import sys

    port = open_sim(str(bench))
    assert frames(ask(port, b.write(1, TEMPERATURE_LIMIT, b"\x46")))[0].error == 0
    assert frames(ask(port, b.write(1, LED, b"\x01")))[0].error == 0
    probe = (
        "import sys; from pathlib import Path; from dxlcli.sim import busfile; "
        "s = busfile.load_bus_file(Path(sys.argv[1])).servos[0]; print(s.memory[31], s.memory[65])"
    )
    done = subprocess.run([sys.executable, "-c", probe, str(bench)], capture_output=True, text=True, timeout=30)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["70", "0"]
