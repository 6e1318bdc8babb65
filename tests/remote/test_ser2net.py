"""dxl through a real ser2net: `dxl sim serve` on a pty, served over RFC 2217 on 127.0.0.1.

The bench of docs/remote.md, on one machine: ``dxl sim serve BUSFILE --link
TMP/ttyDXL`` makes the pty, ser2net (Debian's package, 4.x) serves it with
``accepter: telnet(rfc2217),tcp,127.0.0.1,PORT``, and dxl opens
``rfc2217://127.0.0.1:PORT``. Baud changes travel as RFC 2217 SET-BAUDRATE,
ser2net sets them on the pty with termios, and the simulator answers only at
each servo's own rate: so ``set-baud`` then ``--baud 1M ping`` working proves
the rate reached the far end. Each test gets its own server pair; the slow
link tests put a proxy that holds every chunk (``tests/remote/delay.py``)
between dxl and ser2net, and a socket:// test serves the pty as plain TCP.
Nothing here asserts how fast anything is (bench/ measures that): only what is
found, sent, learnt and reported.
"""

from __future__ import annotations

import sys

import pytest
import yaml

from tests.conftest import Dxl, stderr_of
from tests.remote.delay import DelayProxy
from tests.remote.processes import (
    RAW_TCP, RFC2217, StderrWatch, dxl_process, error_lines, read_lines, ser2net_path, start_ser2net, start_sim, stop,
)

pytestmark = pytest.mark.slow  # many dxl subprocesses, shells or pty servers: -m 'not slow' skips it in a quick loop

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


SLOW_ONE_WAY_S = 0.040  # each way: an 80 ms round trip, past the 30 ms a network link got before it was learnt
LEARNT_AT_LEAST_S = 1.5 * SLOW_ONE_WAY_S  # most of the 80 ms (a sample is less the wire time, which the pty does not take)


def _serve(tmp_path, accepter: str = RFC2217, one_way_s: float = 0.0):
    """A `dxl sim serve` pty behind ser2net (behind a DelayProxy when ``one_way_s``); yields the URL's
    parts. Everything is always stopped."""
    busfile = tmp_path / "bench.yaml"
    busfile.write_text(yaml.safe_dump(BUS))
    sim, link = start_sim(tmp_path, busfile)
    try:
        server, port, log = start_ser2net(tmp_path, link, accepter=accepter)
    except BaseException:
        stop(sim)
        raise
    proxy = DelayProxy(port, one_way_s) if one_way_s else None
    scheme = "rfc2217" if accepter == RFC2217 else "socket"
    try:
        yield {"url": f"{scheme}://127.0.0.1:{proxy.port if proxy else port}", "sim": sim, "ser2net": server, "busfile": busfile}
    finally:
        if proxy:
            proxy.close()
        stop(server)
        log.close()
        stop(sim)


@pytest.fixture
def remote(tmp_path):
    """A `dxl sim serve` pty behind ser2net; yields the rfc2217:// URL. Both always stopped."""
    yield from _serve(tmp_path)


@pytest.fixture
def slow_remote(tmp_path):
    """The same, through a link with an 80 ms round trip."""
    yield from _serve(tmp_path, one_way_s=SLOW_ONE_WAY_S)


@pytest.fixture
def slow_socket(tmp_path):
    """The pty served as plain TCP (socket://: no control channel to time), through the slow link."""
    yield from _serve(tmp_path, accepter=RAW_TCP, one_way_s=SLOW_ONE_WAY_S)


def requests_sent(stderr: str):
    """The requests `-v` showed, in order (``> hex :: what``)."""
    return [line for line in stderr.splitlines() if line.startswith("> ")]


def assert_no_retries(result) -> None:
    """A retry sends the same request again at once; no request may follow itself."""
    sent = requests_sent(stderr_of(result))
    assert sent, stderr_of(result)
    repeated = [a for a, b in zip(sent, sent[1:]) if a == b]
    assert not repeated, f"retried: {repeated}"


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


def test_scan_through_ser2net_reports_a_clean_line(dxl_remote, remote):
    """The reported bug: every servo found, yet most test pings "lost" (87 %) and --retries 75 advised.
    The window was counted from before the input purge, an RFC 2217 round trip that TCP's delayed
    ACK (behind ser2net's Nagle) sometimes held ~40 ms; and each miss left a late reply that held
    up the next one the same way."""
    result = dxl_remote("scan", "--baud", "57600,1M")
    stderr = stderr_of(result)
    assert result.exit_code == 0, stderr
    assert "warning" not in stderr.lower(), stderr  # no loss, nothing unsure, no --retries advice
    assert "3 servo(s) found" in stderr


def test_ping_read_and_dump_through_ser2net_are_never_retried(dxl_remote):
    for args in (["ping", "1,2"], ["read", "1,2", "Present Position"], ["dump", "1"]):
        result = dxl_remote("-v", *args)
        assert result.exit_code == 0, stderr_of(result)
        assert_no_retries(result)


def test_a_slow_rfc2217_link_is_learnt_before_the_first_request(slow_remote):
    from dxlcli.ops.connect import connect

    bus = connect(slow_remote["url"], 57600)
    try:
        assert bus.port.round_trip_s >= 2 * SLOW_ONE_WAY_S  # timed from the server's acknowledgements at open
        assert bus.latency_s >= 2 * bus.port.round_trip_s
        for servo_id in (1, 2, 1, 2):
            bus.ping(servo_id)
        assert bus.transactions == 4  # no retries
        assert bus.round_trip.median_s >= LEARNT_AT_LEAST_S
    finally:
        bus.close()


def test_commands_over_a_slow_rfc2217_link_find_and_read_without_retries(slow_remote):
    dxl = Dxl(slow_remote["url"])
    found = dxl.json("scan", "--baud", "57600,1M", "--ids", "0-5", "--retries", "0")  # no line test: 147 pings of 160 ms
    assert [(s["id"], s["baud"]) for s in found] == [(1, 57600), (2, 57600), (3, 1000000)]  # a 30 ms window heard none
    for args in (["ping", "1"], ["read", "1,2", "Present Position"], ["dump", "2"]):
        result = dxl("-v", *args)
        assert result.exit_code == 0, stderr_of(result)
        assert_no_retries(result)


def test_a_slow_socket_link_is_learnt_from_its_first_reply(slow_socket):
    from dxlcli.ops.connect import connect

    bus = connect(slow_socket["url"], 57600)
    try:
        assert bus.round_trip.learning  # nothing to time before the first reply: it gets the ceiling
        assert bus.ping(1).servo_id == 1
        for _ in range(3):
            assert bus.read(2, 132, 4) == (2048).to_bytes(4, "little")
        assert bus.transactions == 4  # no retries
        assert bus.round_trip.median_s >= LEARNT_AT_LEAST_S
    finally:
        bus.close()
    result = Dxl(slow_socket["url"])("-v", "read", "1", "Present Position")
    assert result.exit_code == 0, stderr_of(result)
    assert_no_retries(result)


def test_read_through_ser2net(dxl_remote):
    assert dxl_remote.json("read", "1", "Present Position") == [
        {"id": 1, "item": "Present Position", "address": 132, "size": 4, "value": 2048}
    ]
    assert [r["value"] for r in dxl_remote.json("read", "1,2", "Present Input Voltage")] == [120, 120]  # raw, 0.1 V


def test_set_baud_is_carried_to_the_far_end(dxl_remote, remote):
    moved = dxl_remote.json("set-baud", "1", "1M", "--yes")
    assert [(m["id"], m["changes"][0]["old"], m["baud"], m["changes"][0]["verified"]) for m in moved] == [(1, 57600, 1000000, True)]
    assert [p["id"] for p in dxl_remote.json("--baud", "1M", "ping", "1")] == [1]
    silent = dxl_remote("--baud", "57600", "ping", "1")
    assert silent.exit_code == 3, stderr_of(silent)
    assert yaml.safe_load(remote["busfile"].read_text())["servos"][0]["baud"] == 1000000


def test_exchanges_do_not_renegotiate_rfc2217_settings(remote):
    """pyserial's own client renegotiated every setting on each read (>100 ms, so every reply
    window was missed); ours sends settings only when they change: a ping sends one PURGE."""
    from serial import rfc2217

    from dxlcli.ops.connect import connect

    bus = connect(remote["url"], 57600)
    sent = []
    real = bus.port.rfc2217_send_subnegotiation
    bus.port.rfc2217_send_subnegotiation = lambda option, value=b"": (sent.append(option), real(option, value))[1]
    try:
        bus.ping(1)
        for _ in range(20):
            bus.ping(2)
        bus.set_baud(57600)  # unchanged: nothing to send
    finally:
        bus.close()
    assert sent == [rfc2217.PURGE_DATA] * 21
    assert bus.transactions == 21  # no retries
    assert bus.latency_s >= 0.030  # the network allowance is the least a window gets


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
