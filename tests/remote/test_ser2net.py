"""dxl through a real ser2net: `dxl sim serve` on a pty, served over RFC 2217 on 127.0.0.1.

The bench of docs/remote.md, on one machine: ``dxl sim serve BUSFILE --link
TMP/ttyDXL`` makes the pty, ser2net (Debian's package, 4.x) serves it with
``accepter: telnet(rfc2217),tcp,127.0.0.1,PORT``, and dxl opens
``rfc2217://127.0.0.1:PORT``. Baud changes travel as RFC 2217 SET-BAUDRATE,
ser2net sets them on the pty with termios, and the simulator answers only at
each servo's own rate: so ``set-baud`` then ``--baud 1M ping`` working proves
the rate reached the far end. Each test gets its own server pair.
"""

from __future__ import annotations

import sys
import time

import pytest
import yaml

from tests.conftest import Dxl, stderr_of
from tests.remote.processes import (
    StderrWatch, dxl_process, error_lines, read_lines, ser2net_path, start_ser2net, start_sim, stop,
)

if sys.platform == "win32":
    pytest.skip("pseudo-terminals are posix only", allow_module_level=True)
if ser2net_path() is None:
    pytest.skip("ser2net not installed (apt-get install ser2net)", allow_module_level=True)

BUS = {
    "servos": [
        {"id": 1, "model": "XM430-W350", "baud": 57600},
        {"id": 2, "model": "XL430-W250", "baud": 57600},
        {"id": 3, "model": "XM430-W350", "baud": 1000000},
    ]
}


@pytest.fixture
def remote(tmp_path):
    """A `dxl sim serve` pty behind ser2net; yields the rfc2217:// URL. Both always stopped."""
    busfile = tmp_path / "bench.yaml"
    busfile.write_text(yaml.safe_dump(BUS))
    sim, link = start_sim(tmp_path, busfile)
    try:
        server, port, log = start_ser2net(tmp_path, link)
    except BaseException:
        stop(sim)
        raise
    try:
        yield {"url": f"rfc2217://127.0.0.1:{port}", "sim": sim, "ser2net": server, "busfile": busfile}
    finally:
        stop(server)
        log.close()
        stop(sim)


@pytest.fixture
def dxl_remote(remote):
    return Dxl(remote["url"])


def test_scan_finds_both_rates_through_ser2net(dxl_remote, remote):
    found = dxl_remote.json("scan", "--baud", "57600,1M", "--ids", "0-5")
    assert [(s["id"], s["model"], s["baud"]) for s in found] == [
        (1, "XM430-W350", 57600),
        (2, "XL430-W250", 57600),
        (3, "XM430-W350", 1000000),  # found only because the rate change reached the pty
    ]
    assert {s["port"] for s in found} == {remote["url"]}


def test_read_through_ser2net(dxl_remote):
    assert dxl_remote.json("read", "1", "Present Position") == [
        {"id": 1, "item": "Present Position", "address": 132, "size": 4, "value": 2048}
    ]
    assert [r["value"] for r in dxl_remote.json("read", "1,2", "Present Input Voltage")] == [120, 120]  # raw, 0.1 V


def test_set_baud_is_carried_to_the_far_end(dxl_remote, remote):
    moved = dxl_remote.json("set-baud", "1", "1M", "--yes")
    assert [(m["id"], m["old_baud"], m["baud"], m["verified"]) for m in moved] == [(1, 57600, 1000000, True)]
    assert [p["id"] for p in dxl_remote.json("--baud", "1M", "ping", "1")] == [1]
    silent = dxl_remote("--baud", "57600", "ping", "1")
    assert silent.exit_code == 3, stderr_of(silent)
    assert yaml.safe_load(remote["busfile"].read_text())["servos"][0]["baud"] == 1000000


def test_exchanges_are_not_slowed_by_rfc2217_negotiation(remote):
    """pyserial's own client renegotiated every setting on each read (>100 ms, so every reply
    window was missed); ours sends settings only when they change."""
    from dxlcli.ops.connect import connect

    bus = connect(remote["url"], 57600)
    try:
        bus.ping(1)
        start = time.monotonic()
        for _ in range(20):
            bus.ping(2)
        per_ping_s = (time.monotonic() - start) / 20
    finally:
        bus.close()
    assert bus.latency_s == pytest.approx(0.030)
    assert per_ping_s < 0.030, f"{per_ping_s * 1000:.1f} ms per ping through ser2net on 127.0.0.1"


def test_second_client_is_refused_as_busy(remote, dxl_remote):
    from dxlcli.bus import open_port

    holder = open_port(remote["url"], 57600)
    try:
        result = dxl_remote("ping", "1")
    finally:
        holder.close()
    assert result.exit_code == 4
    assert stderr_of(result).strip().splitlines() == [
        f"Error: port {remote['url']} is busy: another program (or another dxl) has it open; close it and retry"
    ]
    assert dxl_remote("ping", "1").exit_code == 0  # free again once the first client left


@pytest.mark.parametrize("victim", ["ser2net", "sim"])
def test_server_vanishing_mid_watch_ends_with_exit_4(remote, victim):
    watch = dxl_process("--port", remote["url"], "read", "2", "Present Position", "--watch", "0.05", "--json")
    errors = StderrWatch(watch)
    try:
        assert len(read_lines(watch, 3)) == 3, errors.text(0)  # it is reading
        remote[victim].kill()
        watch.wait(timeout=15)
        stderr = errors.text()
    finally:
        stop(watch)
    assert watch.returncode == 4, stderr
    assert "Traceback" not in stderr
    [line] = error_lines(stderr)
    assert line.startswith(f"Error: port {remote['url']} failed while ")
