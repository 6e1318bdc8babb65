"""The port under a dxl command: taken by another dxl, or gone mid-command.

A `dxl sim serve` subprocess stands in for the adapter (a pty, as a U2D2 is
a tty). Busy: the port is opened with pyserial's ``exclusive=True``, a
non-blocking ``flock`` that holds on a pty as on /dev/ttyUSB0, so a second
dxl is refused with exit 4 and "busy" before it sends a byte. Gone: the
server is killed (SIGKILL, like pulling the USB plug) while a command uses
the port; the command must end with exit 4 (or 3), one ``Error:`` line, no
traceback, and never report a servo as changed when its writes did not all
read back.
"""

from __future__ import annotations

import fcntl
import json
import os
import sys

import pytest
import yaml

from tests.conftest import Dxl, stderr_of
from tests.remote.processes import StderrWatch, dxl_process, error_lines, read_lines, start_sim, stop, wait_for

pytestmark = [pytest.mark.skipif(sys.platform == "win32", reason="pseudo-terminals are posix only"), pytest.mark.slow]

BUS = {"servos": [{"id": i, "model": "XM430-W350", "baud": 57600} for i in (1, 2, 3)]}
SLOW_BUS = {"servos": [{"id": i, "model": "XM430-W350", "baud": 9600} for i in (1, 2, 3)]}
# at 9600 bps with wire timing each write and its read-back take ~40 ms: the kill lands mid-plan
PLAN = """\
bus:
  baud: 9600
  search: []
defaults:
  Return Delay Time: 0
  Max Position Limit: 3000
  Min Position Limit: 1000
  Position P Gain: 900
  Position I Gain: 10
  Position D Gain: 50
  Profile Velocity: 30
  Profile Acceleration: 5
servos:
  - {id: 1, model: XM430-W350}
  - {id: 2, model: XM430-W350}
  - {id: 3, model: XM430-W350}
"""
WRITES_PER_SERVO = 8


def _serve(folder, bus, *options):
    busfile = folder / "bus.yaml"
    busfile.write_text(yaml.safe_dump(bus))
    process, link = start_sim(folder, busfile, *options)
    try:
        yield {"link": link, "device": os.path.realpath(link), "process": process, "busfile": busfile}
    finally:
        stop(process)


@pytest.fixture
def served(tmp_path):
    """`dxl sim serve` on a pty: {"link", "device", "process", "busfile"}; always stopped."""
    yield from _serve(tmp_path, BUS)


@pytest.fixture
def served_slow(tmp_path):
    """The same at 9600 bps, replies paced as on a real bus."""
    yield from _serve(tmp_path, SLOW_BUS, "--timing", "wire")


def busy_message(port: str) -> str:
    return f"Error: port {port} is busy: another program (or another dxl) has it open; close it and retry"


# ---------------------------------------------------------------- busy
def test_pyserial_exclusive_flock_takes_effect_on_a_pty(served):
    """What the busy check rests on: while dxl holds the pty, nobody else gets its flock."""
    from dxlcli.bus import open_port

    port = open_port(str(served["link"]), 57600)
    fd = os.open(served["device"], os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    try:
        with pytest.raises(BlockingIOError):
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        port.close()
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # released with the port
    finally:
        os.close(fd)


def test_port_held_exclusively_by_another_program_is_busy(served):
    import serial

    link = str(served["link"])
    holder = serial.Serial(served["device"], 57600, exclusive=True)
    try:
        result = Dxl(link)("ping", "1")
    finally:
        holder.close()
    assert result.exit_code == 4
    assert stderr_of(result).strip().splitlines() == [busy_message(link)]
    assert Dxl(link)("ping", "1").exit_code == 0


def test_second_dxl_is_refused_and_the_first_runs_on_untouched(served, tmp_path):
    link = str(served["link"])
    first = dxl_process("--port", link, "read", "1", "Present Position", "--watch", "0.02", "--json")
    errors = StderrWatch(first)
    try:
        before = read_lines(first, 2)
        assert len(before) == 2, errors.text(0)  # the first has the port and is reading
        second = [Dxl(link)("ping", "1") for _ in range(3)]
        after = read_lines(first, 3)
        first.terminate()
        out, _ = first.communicate(timeout=10)
    finally:
        stop(first)
    for result in second:
        assert result.exit_code == 4
        assert stderr_of(result).strip().splitlines() == [busy_message(link)]
    lines = [line.strip() for line in before + after] + out.splitlines()
    assert len(lines) >= 5
    # never interleaved: every sample of the first is whole and right
    assert all(json.loads(line)["values"][0]["value"] == 2048 for line in lines)
    assert "Error" not in errors.text()


# ---------------------------------------------------------------- gone
def test_port_vanishing_mid_watch_exits_4_with_one_line(served):
    link = str(served["link"])
    watch = dxl_process("--port", link, "read", "1", "Present Position", "--watch", "0.05", "--json")
    errors = StderrWatch(watch)
    try:
        samples = read_lines(watch, 3)
        assert len(samples) == 3, errors.text(0)  # it is reading
        served["process"].kill()
        watch.wait(timeout=15)
        stderr = errors.text()
        out = "".join(samples) + watch.stdout.read()
    finally:
        stop(watch)
    assert watch.returncode == 4, stderr
    assert "Traceback" not in stderr
    [line] = error_lines(stderr)
    assert line.startswith(f"Error: port {link} failed while ")
    assert all(json.loads(sample)["values"][0]["value"] == 2048 for sample in out.splitlines())


def test_port_gone_before_the_command_exits_4(served):
    link = str(served["link"])
    served["process"].kill()
    served["process"].wait(timeout=5)
    assert wait_for(lambda: not os.path.exists(served["device"]), 5)
    result = Dxl(link)("ping", "1")
    assert result.exit_code == 4
    [line] = stderr_of(result).strip().splitlines()
    assert line.startswith("Error: port ") and "does not exist" in line


@pytest.mark.parametrize("after_writes", [1, WRITES_PER_SERVO + 3, 2 * WRITES_PER_SERVO + 2])
def test_port_vanishing_mid_apply_never_reports_a_half_written_servo_as_changed(served_slow, tmp_path, after_writes):
    served = served_slow
    plan = tmp_path / "plan.yaml"
    plan.write_text(PLAN)
    apply = dxl_process("--port", str(served["link"]), "-v", "apply", str(plan), "--json")
    errors = StderrWatch(apply)
    try:
        wrote = wait_for(lambda: sum(":: Write" in line for line in list(errors.lines)) >= after_writes, 15, 0.001)
        served["process"].kill()  # the adapter unplugged
        apply.wait(timeout=20)
        stderr = errors.text()
        out = apply.stdout.read()
    finally:
        stop(apply)
    assert wrote, stderr
    assert "Traceback" not in stderr
    assert apply.returncode in (3, 4), (apply.returncode, error_lines(stderr), out)
    [line] = [text for text in error_lines(stderr) if ": settings backed up to " not in text]
    assert line.startswith("Error: ")
    if out.strip():  # a report, if any, may call a servo changed only when every write read back
        from tests.json_contract import validate_output

        report = validate_output("apply", out if isinstance(out, bytes) else out.encode())  # the contract holds on a port failure too
        failed = [s for s in report["servos"] if s["error"] is not None]
        # the exit code is the first failure's; a servo that timed out before the port went (exit 3) may come first
        failures = [(s["id"], s["error"]) for s in failed]
        assert failed and failed[0]["error"]["exit_code"] == apply.returncode, failures
        assert all(s["error"]["exit_code"] in (3, 4) for s in failed), failures
        for servo in report["servos"]:
            if servo["status"] == "changed":
                assert all(change["verified"] for change in servo["changes"]), servo
