"""Sharing a bus file, and a `dxl sim serve --link` name, between processes.

Everything runs the installed `dxl` as subprocesses, as users do. A process
that opens ``sim://FILE`` (or serves FILE) holds FILE's lock until it exits:
another one waits DXL_SIM_LOCK_WAIT seconds, then is refused with exit 4,
never saving its stale copy over the first one's change. A killed holder
blocks nobody (the kernel drops its lock). A live server's link is never
taken over; a stale one is.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, List

import pytest
import yaml

from tests.sim.served import child_env, installed_dxl, start_serve, stop

pytestmark = [pytest.mark.skipif(sys.platform == "win32", reason="pseudo-terminals and flock are posix only"), pytest.mark.slow]

DXL = installed_dxl()
needs_dxl = pytest.mark.skipif(DXL is None, reason="no installed dxl command (pip install -e .)")
RUN_TIMEOUT_S = 60.0
TEMPERATURE_LIMIT = "Temperature Limit"
BUS = {"servos": [{"id": 1, "model": "XM430-W350", "baud": 57600}, {"id": 2, "model": "XL430-W250", "baud": 57600}]}


@pytest.fixture
def busfile(tmp_path: Path) -> Path:
    path = tmp_path / "bench.yaml"
    path.write_text(yaml.safe_dump(BUS))
    return path


@pytest.fixture
def processes():
    """Every process a test starts: stopped (then killed) and its pipes closed, whatever happened."""
    started: List[subprocess.Popen] = []
    yield started
    for process in started:
        stop(process)
        for stream in (process.stdout, process.stderr):
            if stream is not None:
                stream.close()


def env(wait_s: float) -> Dict[str, str]:
    out = child_env()
    out.pop("DXL_PORT", None)
    out["DXL_SIM_LOCK_WAIT"] = str(wait_s)
    return out


def run(folder: Path, *args: str, wait_s: float = 0.0) -> subprocess.CompletedProcess:
    assert DXL is not None
    return subprocess.run([DXL, *args], capture_output=True, text=True, timeout=RUN_TIMEOUT_S, cwd=str(folder), env=env(wait_s))


def serve(processes: List[subprocess.Popen], folder: Path, *args: str):
    assert DXL is not None
    process, device = start_serve(DXL, folder, *args, env=env(0))
    processes.append(process)
    return process, device


def temperature_limits(path: Path) -> Dict[int, object]:
    doc = yaml.safe_load(path.read_text())
    return {s["id"]: (s.get("values") or {}).get(TEMPERATURE_LIMIT) for s in doc["servos"]}


def error_lines(stderr: str) -> List[str]:
    return [line for line in stderr.splitlines() if line.strip()]


def bus_busy_tail(shown: str, pid: int, link: Path) -> str:
    return f"bus file {shown} is in use by dxl sim serve (PID {pid}); use --port {link} while it serves, or stop it and retry"


# ---------------------------------------------------------------- bus files
@needs_dxl
def test_two_commands_at_once_both_keep_their_change_or_one_is_refused(busfile, processes):
    """Each write takes ~1.5 s (300 ms adapter latency a reply), so both load the file before
    either saves: without a lock both said "verified" and the last save lost the other's change."""
    assert DXL is not None
    url = f"sim://{busfile.name}?timing=wire&latency=300"
    writers = []
    for servo_id, value in ((1, 66), (2, 67)):
        process = subprocess.Popen([DXL, "--port", url, "write", str(servo_id), TEMPERATURE_LIMIT, str(value)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=str(busfile.parent), env=env(30))
        processes.append(process)
        writers.append((servo_id, value, process))
    saved_outcomes = []
    for servo_id, value, process in writers:
        out, err = process.communicate(timeout=RUN_TIMEOUT_S)
        saved_outcomes.append((servo_id, value, process.returncode, out, err))
    limits = temperature_limits(busfile)
    for servo_id, value, code, out, err in saved_outcomes:
        if code == 0:
            assert f"ID {servo_id}: {TEMPERATURE_LIMIT} = {value} verified" in out
            assert limits[servo_id] == value, f"ID {servo_id}'s change was reported verified, then lost: {limits}"
        else:
            assert code == 4, err
            [line] = error_lines(err)
            assert line.startswith("Error: ") and f"bus file {busfile.name} is in use by PID " in line, line
            assert limits[servo_id] is None


@needs_dxl
def test_a_command_is_refused_while_sim_serve_holds_the_file(busfile, processes, tmp_path):
    link = tmp_path / "ttyDXL"
    server, _ = serve(processes, tmp_path, busfile.name, "--link", str(link))
    began = time.monotonic()
    refused = run(tmp_path, "--port", f"sim://{busfile.name}", "write", "1", TEMPERATURE_LIMIT, "66", wait_s=1.0)
    waited = time.monotonic() - began
    assert refused.returncode == 4, refused.stderr
    [line] = error_lines(refused.stderr)
    assert line.startswith(f"Error: cannot open sim://{busfile.name}")
    assert line.endswith(bus_busy_tail(busfile.name, server.pid, link)), line
    assert "verified" not in refused.stdout
    assert waited >= 1.0  # it waited DXL_SIM_LOCK_WAIT for the holder before giving up
    through_server = run(tmp_path, "--port", str(link), "write", "2", TEMPERATURE_LIMIT, "67")
    assert through_server.returncode == 0, through_server.stderr
    stop(server)
    assert temperature_limits(busfile) == {1: None, 2: 67}
    assert not (tmp_path / ".bench.yaml.lock").exists()  # removed by the server on its way out


@needs_dxl
def test_a_killed_holder_blocks_nobody(busfile, processes, tmp_path):
    server, _ = serve(processes, tmp_path, busfile.name)
    assert run(tmp_path, "--port", f"sim://{busfile.name}", "ping", "1").returncode == 4  # held while it lives
    server.send_signal(signal.SIGKILL)
    server.wait(timeout=10)
    assert (tmp_path / ".bench.yaml.lock").exists()  # left behind by the kill: it must not count
    done = run(tmp_path, "--port", f"sim://{busfile.name}", "write", "1", TEMPERATURE_LIMIT, "66")
    assert done.returncode == 0, done.stderr
    assert temperature_limits(busfile)[1] == 66
    assert not (tmp_path / ".bench.yaml.lock").exists()


@needs_dxl
def test_sim_init_force_is_refused_while_the_file_is_served(busfile, processes, tmp_path):
    link = tmp_path / "ttyDXL"
    server, _ = serve(processes, tmp_path, busfile.name, "--link", str(link))
    done = run(tmp_path, "sim", "init", busfile.name, "--force")
    assert done.returncode == 4
    assert error_lines(done.stderr) == [f"Error: {bus_busy_tail(busfile.name, server.pid, link)}"]
    assert yaml.safe_load(busfile.read_text()) == BUS


# ---------------------------------------------------------------- links
@needs_dxl
def test_a_second_server_is_refused_a_live_servers_link(processes, tmp_path):
    link = tmp_path / "ttyDXL"
    first, device = serve(processes, tmp_path, "--link", str(link))
    assert DXL is not None
    second = subprocess.Popen([DXL, "sim", "serve", "--link", str(link)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, cwd=str(tmp_path), env=env(0))
    processes.append(second)
    try:
        _, err = second.communicate(timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        pytest.fail("the second server took the live link over and went on serving")
    assert second.returncode == 4, err
    assert error_lines(err) == [
        f"Error: --link {link} is in use by dxl sim serve (PID {first.pid}) on {device}; "
        "use it as the port, stop that server, or choose another --link name"
    ]
    assert os.readlink(link) == device  # untouched, and not removed by the second one's exit
    ping = run(tmp_path, "--port", str(link), "ping", "1")
    assert ping.returncode == 0, ping.stderr
    stop(first)
    assert not link.is_symlink()


@pytest.mark.parametrize("stale", ["killed server", "dangling", "recycled pty"])
@needs_dxl
def test_a_stale_link_is_replaced_and_then_guarded(processes, tmp_path, stale):
    link = tmp_path / "ttyDXL"
    held = []
    if stale == "killed server":
        old, _ = serve(processes, tmp_path, "--link", str(link))
        old.send_signal(signal.SIGKILL)
        old.wait(timeout=10)
    elif stale == "dangling":
        os.symlink("/dev/pts/999999", link)
    else:  # a live pty nobody serves (a killed server's pts number, given to another terminal)
        master, slave = os.openpty()
        held += [master, slave]
        os.symlink(os.ttyname(slave), link)
    try:
        assert link.is_symlink()
        server, device = serve(processes, tmp_path, "--link", str(link))
        assert os.readlink(link) == device
        ping = run(tmp_path, "--port", str(link), "ping", "1")
        assert ping.returncode == 0, ping.stderr
        intruder = run(tmp_path, "sim", "serve", "--link", str(link))
        assert intruder.returncode == 4
        assert f"is in use by dxl sim serve (PID {server.pid})" in intruder.stderr
        assert os.readlink(link) == device
    finally:
        for fd in held:
            os.close(fd)


# ---------------------------------------------------------------- the lock itself (in process)
def test_a_lock_held_by_a_helper_gives_the_busy_message(busfile, monkeypatch):
    """The deterministic setup for the error catalogue: hold the lock, no record, no wait."""
    from dxlcli.sim import locks
    from tests.conftest import Dxl, stderr_of

    monkeypatch.chdir(busfile.parent)
    monkeypatch.setenv("DXL_SIM_LOCK_WAIT", "0")
    holder = locks.FileLock(locks.lock_path(busfile))
    assert holder.acquire(0)
    try:
        result = Dxl(f"sim://{busfile.name}")("ping", "1")
    finally:
        holder.release()
    assert result.exit_code == 4
    assert stderr_of(result).strip().splitlines() == [
        f"Error: cannot open sim://{busfile.name} at 57600 bps: bus file {busfile.name} is in use by another process; "
        "wait for it to finish and retry"
    ]
    assert not locks.lock_path(busfile).exists()
    assert Dxl(f"sim://{busfile.name}")("ping", "1").exit_code == 0


def test_a_process_keeps_its_lock_across_reopens_and_lets_go_when_the_bus_is_dropped(busfile):
    from dxlcli.sim import buses, locks

    buses.get_bus(str(busfile))
    buses.get_bus(str(busfile))  # a reopen: the same bus, the same lock
    other = locks.FileLock(locks.lock_path(busfile))
    assert not other.acquire(0)
    assert locks.read_record(locks.lock_path(busfile)) == {"bus": str(busfile.resolve()), "pid": os.getpid(), "role": "command"}
    buses.forget_buses()
    assert other.acquire(0)
    other.release()


def test_a_bad_lock_wait_is_one_line(busfile, monkeypatch):
    from tests.conftest import Dxl, stderr_of

    monkeypatch.setenv("DXL_SIM_LOCK_WAIT", "soon")
    result = Dxl(f"sim://{busfile}")("ping", "1")
    assert result.exit_code == 4
    assert stderr_of(result).strip().endswith("DXL_SIM_LOCK_WAIT='soon' is not a number of seconds >= 0; unset it or give e.g. 2")
