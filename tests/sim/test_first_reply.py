"""A freshly started `dxl sim serve` answers its very first request as it answers any other.

The first reply of 16 bytes or more used to wait while the CRC's 65,536-entry
table was built (20-45 ms), so ROBOTIS' SDK (dynamixel-sdk 4.1.0, about 34 ms
of patience) lost the first Fast Sync Read of a fresh server; the first write
that changes EEPROM waited for the bus file's first save (yaml's import and
dumper, tempfile's import) in the same way. Here each group
read is the first request of a new server, sent as soon as it has printed its
device, with the SDK's own timeouts (its LATENCY_TIMER is left at 16 ms).
The in-process tests pin what makes that so: ``open()`` warms the reply path
on a twin of the bus and leaves the bus itself as it was.
"""

import os
import sys
import time

import pytest
import yaml

from tests.sim.served import DXL_MODULE, start_serve, stop

sdk = pytest.importorskip("dynamixel_sdk")
pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="pseudo-terminals are posix only")

PRESENT_POSITION, PRESENT_VOLTAGE, PRESENT_TEMPERATURE = 132, 144, 146
TEMPERATURE_LIMIT = 31  # EEPROM, 1 byte (X series)
BAUD = 57600
BENCH = [{"id": 1, "model": "XM430-W350", "baud": BAUD}, {"id": 2, "model": "XL430-W250", "baud": BAUD}]


def fast_sync_read(port, ph):
    group = sdk.GroupSyncRead(port, ph, PRESENT_POSITION, 4)
    assert group.addParam(1) and group.addParam(2)
    return group.fastSyncRead(), [group.getData(i, PRESENT_POSITION, 4) for i in (1, 2)]


def sync_read(port, ph):
    group = sdk.GroupSyncRead(port, ph, PRESENT_POSITION, 4)
    assert group.addParam(1) and group.addParam(2)
    return group.txRxPacket(), [group.getData(i, PRESENT_POSITION, 4) for i in (1, 2)]


def bulk(fast):
    def read(port, ph):
        group = sdk.GroupBulkRead(port, ph)
        assert group.addParam(1, PRESENT_POSITION, 4) and group.addParam(2, PRESENT_VOLTAGE, 2)
        result = group.fastBulkRead() if fast else group.txRxPacket()
        return result, [group.getData(1, PRESENT_POSITION, 4), group.getData(2, PRESENT_VOLTAGE, 2)]
    return read


def eeprom_write(port, ph):
    # a change of EEPROM is saved to the bus file before the reply: yaml's and tempfile's first use
    result, error = ph.write1ByteTxRx(port, 1, TEMPERATURE_LIMIT, 75)
    return result, [error]


@pytest.mark.parametrize("first_read, values", [
    (fast_sync_read, [2048, 2048]),
    (bulk(fast=False), [2048, 120]),
    (sync_read, [2048, 2048]),
    (bulk(fast=True), [2048, 120]),
    (eeprom_write, [0]),
], ids=["fast sync read", "bulk read", "sync read", "fast bulk read", "eeprom write"])
def test_the_sdks_first_group_read_on_a_fresh_server_succeeds(tmp_path, first_read, values):
    busfile = tmp_path / "bench.yaml"
    busfile.write_text(yaml.safe_dump({"servos": BENCH}))
    process, device = start_serve(DXL_MODULE, tmp_path, str(busfile), "--timing", "wire")
    try:
        port = sdk.PortHandler(device)
        assert port.openPort() and port.setBaudRate(BAUD)
        try:
            result, data = first_read(port, sdk.PacketHandler(2.0))
        finally:
            port.closePort()
        assert result == sdk.COMM_SUCCESS, sdk.PacketHandler(2.0).getTxRxResult(result)
        assert data == values
        if first_read is eeprom_write:
            assert yaml.safe_load(busfile.read_text())["servos"][0]["values"]["Temperature Limit"] == 75
    finally:
        stop(process)
        process.stdout.close()
        process.stderr.close()


# ---------------------------------------------------------------- in process: what open() does first
@pytest.fixture
def bench_bus(tmp_path):
    from dxlcli.sim.busfile import load_bus_file

    busfile = tmp_path / "bench.yaml"
    busfile.write_text(yaml.safe_dump({"servos": BENCH + [{"id": 3, "model": "XM430-W350", "baud": 1000000}],
                                       "protocol1": [{"id": 9, "model_number": 12, "baud": BAUD}]}))
    return load_bus_file(busfile)


def test_open_builds_the_wide_crc_table_before_the_pty_exists(bench_bus, monkeypatch):
    from dxlcli.protocol import crc
    from dxlcli.sim import pty

    monkeypatch.setattr(crc, "_WIDE", None)  # as in a new process
    built_before_pty = []
    real_openpty = os.openpty
    monkeypatch.setattr(pty.os, "openpty", lambda: (built_before_pty.append(crc._WIDE is not None), real_openpty())[1])
    with pty.PtyServer(bench_bus, timing="wire") as server:
        assert server.device.startswith("/dev/")
    assert built_before_pty == [True]


def test_warming_up_leaves_the_bus_its_file_and_the_fault_draws_alone(bench_bus):
    import random

    from dxlcli.sim import pty, world

    path = bench_bus.path
    text, mtime = path.read_text(), path.stat().st_mtime_ns
    memories = [bytes(servo.memory) for servo in bench_bus.servos]
    document = bench_bus.to_document()
    faults = world.Faults(drop=0.5, rng=random.Random(7))
    with pty.PtyServer(bench_bus, timing="wire", faults=faults):
        pass
    assert [bytes(servo.memory) for servo in bench_bus.servos] == memories
    assert bench_bus.to_document() == document
    assert (path.read_text(), path.stat().st_mtime_ns) == (text, mtime)
    assert faults.rng.random() == random.Random(7).random()  # no draw was spent


def test_a_request_written_in_pieces_is_answered_after_its_whole_length_on_the_wire():
    """The modelled wire carries the request's bytes one after the other: its end is
    T(whole request) after its first byte arrived, however the client split its writes."""
    import threading

    import serial

    from dxlcli.protocol import builders as b, encode, parse_all
    from dxlcli.sim import pty, world
    from dxlcli.sim.busfile import build_servos

    servos, _ = build_servos([{"id": 1, "model": "XM430-W350", "baud": 9600}], "test")  # a slow wire: a wide gap
    server = pty.PtyServer(world.SimBus(servos), timing="wire")
    server.open()
    thread = threading.Thread(target=server.serve, daemon=True)
    thread.start()
    client = serial.Serial(server.device, 9600, timeout=1.0)
    try:
        request = encode(b.ping(1))
        earliest = (len(request) + 14) * 10 / 9600 + servos[0].return_delay_s
        start = time.monotonic()
        client.write(request[:5])
        client.flush()
        time.sleep(0.001)
        client.write(request[5:])
        reply = client.read(14)
        assert time.monotonic() - start >= earliest
        assert parse_all(reply)[0].packet.servo_id == 1
    finally:
        client.close()
        server.stop()
        thread.join(timeout=5)
        server.close()


def test_warming_up_pays_for_a_saves_imports_which_a_command_that_only_reads_never_makes(bench_bus):
    # a fresh process: tempfile (shutil, the compressors) is not loaded by a bus file's load, only by a save,
    # and `dxl sim serve` loads it before it serves, so a first EEPROM write is answered in time
    import subprocess

    code = (
        "import sys\n"
        "from dxlcli.sim.busfile import load_bus_file\n"
        "from dxlcli.sim import pty\n"
        f"bus = load_bus_file({str(bench_bus.path)!r})\n"
        "before = 'tempfile' in sys.modules\n"
        "pty.warm_up(bus)\n"
        "print(before, 'tempfile' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True)
    assert done.stdout.split() == ["False", "True"]
