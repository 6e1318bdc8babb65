"""No --port: the one likely adapter is used and named; several or none are listed. The latency hint."""

import pytest

from dxlcli.bus.ports import PortInfo, pick_default_port
from dxlcli.errors import InputError
from tests.conftest import make_runner, stderr_of

U2D2 = PortInfo("/dev/ttyUSB0", "FT232H", "0403:6014", "FT1234", 16, "U2D2 (FTDI FT232H)")
OTHER = PortInfo("/dev/ttyS0", "ttyS0", None, None, None, None)


def test_one_adapter_is_chosen():
    assert pick_default_port([OTHER, U2D2]) is U2D2


def test_no_adapter_lists_what_is_there():
    with pytest.raises(InputError, match=r"no DYNAMIXEL adapter found \(serial ports: /dev/ttyS0\); give --port PATH, or --port sim://"):
        pick_default_port([OTHER])


def test_several_adapters_are_listed():
    second = PortInfo("/dev/ttyUSB1", "FT232H", "0403:6014", "FT9", 1, "U2D2 (FTDI FT232H)")
    with pytest.raises(InputError, match=r"several adapters found: /dev/ttyUSB0 \(U2D2 \(FTDI FT232H\)\), /dev/ttyUSB1"):
        pick_default_port([U2D2, second])


def test_cli_names_the_adapter_it_picked(monkeypatch, bench):
    import dxlcli.bus.ports as ports

    chosen = PortInfo(f"sim://{bench}", "simulated U2D2", "0403:6014", None, None, "U2D2 (FTDI FT232H)")
    monkeypatch.setattr(ports, "list_ports", lambda: [chosen])
    monkeypatch.delenv("DXL_PORT", raising=False)
    from dxlcli.cli import cli

    result = make_runner().invoke(cli, ["ping", "1", "--json"])
    assert result.exit_code == 0, stderr_of(result)
    assert f"using sim://{bench} (U2D2 (FTDI FT232H)); give --port to choose another" in stderr_of(result)


def test_latency_hint_once(monkeypatch, bench):
    import dxlcli.ops.connect as connect

    monkeypatch.setattr(connect, "latency_timer_ms", lambda url: 16)
    from dxlcli.cli import cli

    result = make_runner().invoke(cli, ["--port", f"sim://{bench}", "scan", "--baud", "57600", "--ids", "1", "--port", f"sim://{bench}", "--json"])
    hints = [line for line in stderr_of(result).splitlines() if "latency timer" in line]
    assert len(hints) == 1
    assert "holds received bytes up to 16 ms" in hints[0] and "latency_timer" in hints[0]
