"""Ctrl-C and SIGTERM in the middle of a change: the step in flight finishes, the report says where every servo is, exit 130.

The signal comes on cue from the simulator (``sim://FILE?interrupt=N``: right
after the Nth packet the host sends, as a user's Ctrl-C would land mid-
exchange), to the installed `dxl` process itself. Afterwards the bus file is
scanned by a second `dxl`, so the claims of the report are checked against
where the servos really are.
"""

from __future__ import annotations

import json
import signal
import subprocess

import pytest

from tests.json_contract import validate_output
from tests.outside import DXL, clean_env, error_line, no_traceback, run_dxl
from tests.sim.served import first_line

pytestmark = pytest.mark.slow  # many dxl subprocesses, shells or pty servers: -m 'not slow' skips it in a quick loop

FOUR = ["--servo", "1:XM430-W350", "--servo", "2:XM430-W350", "--servo", "3:XL430-W250", "--servo", "4:XM430-W350"]


@pytest.fixture
def bench(tmp_path):
    assert run_dxl(["sim", "init", "bench.yaml", *FOUR], cwd=tmp_path).returncode == 0
    return tmp_path


def where(folder) -> dict:
    """ID -> baud of every servo on the bus file, found by a real scan."""
    found = run_dxl(["--port", "sim://bench.yaml", "scan", "--baud", "57600,1M", "--json", "-q"], cwd=folder)
    return {servo["id"]: servo["baud"] for servo in json.loads(found.stdout)}


def interrupted(folder, argv, cue, *extra_env):
    env = clean_env(DXL_BACKUP_DIR=str(folder / "backups"))
    result = run_dxl(["--port", f"sim://bench.yaml?interrupt={cue}"] + argv, cwd=folder, env=env)
    assert no_traceback(result), result.stderr.decode()
    return result


@pytest.mark.parametrize("cue", ["4", "4:TERM"])
def test_set_baud_all_stops_between_servos_and_says_where_each_is(bench, cue):
    result = interrupted(bench, ["set-baud", "all", "1M", "--yes"], cue)
    assert result.returncode == 130
    message = error_line(result)
    assert message.startswith(f"Error: interrupted ({'SIGTERM' if 'TERM' in cue else 'SIGINT'}): ")
    now = where(bench)
    moved = sorted(i for i, baud in now.items() if baud == 1_000_000)
    stayed = sorted(i for i, baud in now.items() if baud == 57600)
    assert moved and stayed and sorted(moved + stayed) == [1, 2, 3, 4]  # stopped part-way, every servo found
    assert f"ID {', '.join(map(str, moved))} moved to 1 Mbps and verified" in message
    assert f"ID {', '.join(map(str, stayed))} not changed, still at 57600 bps" in message


def test_set_baud_json_gets_the_same_as_a_document(bench):
    result = interrupted(bench, ["set-baud", "all", "1M", "--yes", "--json"], "4")
    records = validate_output("set-baud", result.stdout)  # a list command: its list, not an object
    assert result.returncode == 130 and isinstance(records, list)
    reported = {servo["id"]: servo["baud"] for servo in records}
    assert reported == where(bench)
    moved = [r for r in records if "error" not in r]
    left = [r for r in records if "error" in r]
    assert moved and left and all(r["changes"] == [{"item": "Baud Rate", "old": 57600, "new": 1_000_000, "verified": True}] for r in moved)
    assert all(r["error"] == {"message": "not reached: interrupted (SIGINT)", "exit_code": 130} for r in left)


@pytest.mark.parametrize("cue", range(2, 9))
def test_set_id_is_finished_or_not_begun_never_half_done(bench, cue):
    result = interrupted(bench, ["set-id", "1", "7", "--yes"], cue)
    now = where(bench)
    assert result.returncode == 130, result.stderr.decode()
    if 7 in now:
        assert 1 not in now and "it answers as ID 7 at 57600 bps, verified" in error_line(result)
    else:
        assert 1 in now and error_line(result) == "Error: interrupted (SIGINT); nothing was changed"


def cue_of(folder, argv, meaning: str) -> int:
    """The number of the packet, among those `dxl -v ARGV` sends, whose meaning starts with ``meaning`` (on a copy of the bench)."""
    import shutil

    copy = folder / "cue"
    copy.mkdir()
    shutil.copy(folder / "bench.yaml", copy / "bench.yaml")
    traced = run_dxl(["-v", "--port", "sim://bench.yaml"] + argv, cwd=copy, env=clean_env(DXL_BACKUP_DIR=str(copy / "backups")))
    sent = [line for line in traced.stderr.decode().splitlines() if line.startswith(">")]
    return next(number for number, line in enumerate(sent, 1) if f":: {meaning}" in line)


def test_reset_is_finished_and_names_its_backup(bench):
    cue = cue_of(bench, ["reset", "2", "--yes"], "Factory Reset")  # cut right after the reset itself went out
    result = interrupted(bench, ["reset", "2", "--yes"], str(cue))
    assert result.returncode == 130
    backups = list((bench / "backups").iterdir())
    assert len(backups) == 1 and str(backups[0]) in error_line(result)
    assert "the reset of ID 2 was finished first: it answers as ID 2 at 57600 bps" in error_line(result)


def test_reboot_all_stops_between_servos(bench):
    result = interrupted(bench, ["reboot", "all"], "4")
    assert result.returncode == 130 and "not rebooted" in error_line(result)


def test_apply_stops_between_servos_with_each_servos_backup(bench):
    plan = "servos:\n" + "".join(f"  - {{id: {i}, model: {m}, items: {{Return Delay Time: 20}}}}\n"
                                 for i, m in ((1, "XM430-W350"), (2, "XM430-W350"), (3, "XL430-W250"), (4, "XM430-W350")))
    (bench / "plan.yaml").write_text(plan)
    result = interrupted(bench, ["apply", "plan.yaml"], "12")
    message = error_line(result)
    assert result.returncode == 130 and "changed and verified" in message and "not touched" in message
    for backup in (bench / "backups").iterdir():
        assert str(backup) in message
    # what the report calls changed is changed, what it calls untouched is not
    for servo_id in (1, 2, 3, 4):
        value = json.loads(run_dxl(["--port", "sim://bench.yaml", "read", str(servo_id), "Return Delay Time", "--json"], cwd=bench).stdout)[0]["value"]
        assert (f"ID {servo_id} changed and verified" in message) == (value == 20)


def test_restore_stops_between_servos(bench):
    dumped = run_dxl(["--port", "sim://bench.yaml", "dump", "1,2", "--format", "yaml"], cwd=bench)
    (bench / "dump.yaml").write_bytes(dumped.stdout.replace(b"Return Delay Time: 250", b"Return Delay Time: 30"))
    result = interrupted(bench, ["restore", "dump.yaml"], "10")
    assert result.returncode == 130 and "ID 1 changed" in error_line(result) and "ID 2 not touched" in error_line(result)


def test_a_read_only_command_interrupted_says_nothing_changed(bench):
    result = interrupted(bench, ["dump", "1"], "2")
    assert result.returncode == 130 and error_line(result) == "Error: interrupted (SIGINT); nothing was changed"


def _ignore_sigint():
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # as a job started with & from a script inherits it


# what each prints once it is under way (a signal before that is an interrupted start, exit 130, not a stop)
@pytest.mark.parametrize("argv,ready_on,code", [
    (["read", "1", "Present Position", "--watch", "--json"], "stdout", 0),
    (["sniff", "--json"], "stderr", 0),  # "listening on ... Ctrl-C to stop"
    (["--verbose", "scan", "--thorough", "--baud", "all"], "stderr", 130),  # the first exchange logged
])
@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM])
def test_long_running_commands_stop_on_signals_even_with_sigint_ignored(argv, ready_on, code, stop):
    command = [DXL] + argv + ["--port", "sim://"] if argv[0] in ("sniff", "--verbose") else [DXL, "--port", "sim://"] + argv
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=clean_env(), preexec_fn=_ignore_sigint)
    try:
        first = first_line(process, 30.0, stderr=ready_on == "stderr")
        assert first, f"{argv[0]} printed nothing on {ready_on}"
        process.send_signal(stop)
        _, err = process.communicate(timeout=20)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == code, first + "\n" + err.decode()
    assert b"Traceback" not in err
