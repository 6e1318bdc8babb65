"""The sim:// URL handler: pyserial finds it, options are checked, targets resolve.

pyserial hides ImportErrors inside a handler as "protocol 'sim' not known",
so the first test is that ``sim://`` opens at all.
"""

import time

import pytest
import serial
import yaml

import dxlcli.sim
from dxlcli.protocol import Frame, builders as b, encode, parse_all
from dxlcli.sim import buses, protocol_sim

FORM = protocol_sim.URL_FORM


@pytest.fixture(autouse=True)
def _fresh_world():
    dxlcli.sim.register()
    buses.forget_buses()
    yield
    buses.forget_buses()


def ping(port, servo_id):
    port.write(encode(b.ping(servo_id)))
    return [e.packet.servo_id for e in parse_all(port.read(port.in_waiting)) if isinstance(e, Frame)]


def test_register_adds_the_package_once():
    dxlcli.sim.register()
    assert serial.protocol_handler_packages.count("dxlcli.sim") == 1


def test_sim_url_opens_through_serial_for_url():
    port = serial.serial_for_url("sim://", baudrate=57600, timeout=0)
    assert isinstance(port, protocol_sim.Serial)
    assert port.is_open
    assert ping(port, 1) == [1]
    port.close()
    assert not port.is_open


def test_port_rate_decides_who_hears():
    port = serial.serial_for_url("sim://", baudrate=57600, timeout=0)
    assert ping(port, 3) == []  # ID 3 of the bench is at 1 Mbps
    port.baudrate = 1_000_000
    assert ping(port, 3) == [3]
    assert ping(port, 1) == []


def test_read_honours_the_timeout_when_nothing_comes():
    port = serial.serial_for_url("sim://", baudrate=57600, timeout=0.05)
    start = time.monotonic()
    assert port.read(10) == b""
    assert time.monotonic() - start >= 0.05


def test_unknown_option_is_refused_quoting_the_form():
    with pytest.raises(serial.SerialException) as caught:
        serial.serial_for_url("sim://?colour=red")
    message = str(caught.value)
    assert "unknown sim:// option 'colour'" in message
    assert FORM in message
    for option in ("timing", "stagger", "drop", "corrupt", "noise", "silent", "seed"):
        assert option in FORM


@pytest.mark.parametrize(
    "query",
    [
        "timing=fast",
        "stagger=random",
        "drop=1.5",
        "drop=-0.1",
        "corrupt=lots",
        "noise=nan",
        "silent=abc",
        "silent=300",
        "seed=x",
        "seed=",
    ],
)
def test_bad_values_are_refused(query):
    key, _, value = query.partition("=")
    with pytest.raises(serial.SerialException) as caught:
        serial.serial_for_url(f"sim://?{query}")
    assert f"bad value {value!r} for sim:// option {key!r}" in str(caught.value)
    assert FORM in str(caught.value)


@pytest.mark.parametrize(
    "query", ["timing=wire", "timing=immediate&stagger=slot", "stagger=3ms&drop=0.5&corrupt=0&noise=1&silent=1,2&seed=9"]
)
def test_good_options_open(query):
    port = serial.serial_for_url(f"sim://?{query}", baudrate=57600)
    assert port.is_open


def test_options_reach_the_port():
    port = serial.serial_for_url("sim://?timing=wire&stagger=slot&drop=0.25&silent=2,3&seed=4")
    assert (port.timing, port.stagger) == ("wire", "slot")
    assert port.faults.drop == 0.25 and port.faults.silent == {2, 3}


def _bus_file(path):
    path.write_text(yaml.safe_dump({"servos": [{"id": 9, "model": "XL430-W250", "baud": 57600}]}))
    return path


def test_relative_bus_file_target(tmp_path, monkeypatch):
    _bus_file(tmp_path / "bench.yaml")
    monkeypatch.chdir(tmp_path)
    port = serial.serial_for_url("sim://bench.yaml", baudrate=57600, timeout=0)
    assert ping(port, 9) == [9]
    assert ping(port, 1) == []  # not the built-in bench


def test_relative_bus_file_in_a_subfolder(tmp_path, monkeypatch):
    (tmp_path / "benches").mkdir()
    _bus_file(tmp_path / "benches" / "arm.yaml")
    monkeypatch.chdir(tmp_path)
    port = serial.serial_for_url("sim://benches/arm.yaml", baudrate=57600, timeout=0)
    assert ping(port, 9) == [9]


def test_absolute_bus_file_target(tmp_path):
    path = _bus_file(tmp_path / "abs.yaml")
    assert str(path).startswith("/")
    port = serial.serial_for_url(f"sim://{path}?seed=1", baudrate=57600, timeout=0)
    assert ping(port, 9) == [9]
    assert buses.get_bus(str(path)) is port.bus


def test_missing_bus_file_says_how_to_make_one(tmp_path):
    with pytest.raises(serial.SerialException) as caught:
        serial.serial_for_url(f"sim://{tmp_path}/none.yaml")
    assert "does not exist; create one with 'dxl sim init" in str(caught.value)


def test_open_port_of_the_bus_layer_opens_sim():
    from dxlcli.bus.ports import open_port

    port = open_port("sim://", 57600)
    assert isinstance(port, protocol_sim.Serial) and port.baudrate == 57600
