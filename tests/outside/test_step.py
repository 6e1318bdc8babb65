"""`dxl step` as a user runs it: the installed `dxl`, on simulated buses, output read back from stdout and files.

Gains and goals are RAM, which a bus file does not keep between two `dxl`
processes; the tests that write them first (or read the start back after)
go through one `dxl sim serve`, which holds the bus for the whole module, as
a bench would.
"""

from __future__ import annotations

import csv
import json
import sys

import pytest

from tests.json_contract import validate_output
from tests.outside import clean_env, error_line, no_traceback, run_dxl
from tests.sim.served import installed_dxl, start_serve, stop

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="dxl sim serve needs pseudo-terminals (posix)")

BUS = "servos:\n- {id: 1, model: XM430-W350, values: {Return Delay Time: 0}}\n- {id: 2, model: XM430-W350, values: {Return Delay Time: 0}}\n"
VELOCITY_BUS = "servos:\n- {id: 1, model: XM430-W350, values: {Operating Mode: 1, Return Delay Time: 0}}\n"


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """The pty of a `dxl sim serve` of BUS (two XM430-W350), for the whole module."""
    folder = tmp_path_factory.mktemp("step")
    (folder / "bench.yaml").write_text(BUS)
    process, device = start_serve(installed_dxl(), folder, "bench.yaml")
    try:
        yield device
    finally:
        stop(process)
        process.stdout.close()
        process.stderr.close()


def dxl_on(port: str, *args: str, cwd=None):
    result = run_dxl(["--port", port, *args], cwd=cwd)
    assert no_traceback(result), result.stderr.decode()
    return result


def step_json(port: str, *args: str, cwd=None) -> dict:
    result = dxl_on(port, "step", *args, "--json", cwd=cwd)
    assert result.returncode == 0, result.stderr.decode()
    return validate_output("step", result.stdout)


def read_value(port: str, servo_id: int, item: str) -> int:
    result = dxl_on(port, "read", str(servo_id), item, "--json")
    assert result.returncode == 0, result.stderr.decode()
    return json.loads(result.stdout)[0]["value"]


def test_overshoot_grows_with_position_p_gain(served):
    overshoot = {}
    for gain in (800, 3200):  # 3200: ~11 % on the simulator, over 5 % for ~30 ms (time for a loaded machine to sample it)
        assert dxl_on(served, "write", "2", "Position P Gain", str(gain)).returncode == 0
        report = step_json(served, "2", "--from", "2000", "--to", "2100", "--duration", "0.5")
        assert report["item"] == "Goal Position" and report["response_item"] == "Present Position"
        overshoot[gain] = report["metrics"]["overshoot_pct"]
    assert overshoot[800] <= 1.0
    assert overshoot[3200] >= overshoot[800] + 5.0


def test_the_starting_goal_and_torque_are_put_back(served):
    # torque on, holding at 1500
    assert dxl_on(served, "torque", "1", "on").returncode == 0
    assert dxl_on(served, "write", "1", "Goal Position", "1500").returncode == 0
    report = step_json(served, "1", "--from", "90deg", "--to", "100deg", "--duration", "0.3")
    assert (report["from"], report["to"]) == (round(90 / 0.088), round(100 / 0.088))
    assert report["restored"] == {"goal": 1500, "torque": True, "goal_read": 1500, "torque_read": True, "verified": True}
    assert read_value(served, 1, "Goal Position") == 1500 and read_value(served, 1, "Torque Enable") == 1
    # torque off, the horn at rest where it is: put back there, torque off again, the old goal kept
    assert dxl_on(served, "torque", "1", "off").returncode == 0
    here = read_value(served, 1, "Present Position")
    goal = read_value(served, 1, "Goal Position")
    report = step_json(served, "1", "--from", "2500", "--to", "2600", "--duration", "0.3")
    assert report["restored"]["verified"] and report["restored"]["torque"] is False
    assert read_value(served, 1, "Torque Enable") == 0
    assert read_value(served, 1, "Goal Position") == goal
    assert abs(read_value(served, 1, "Present Position") - here) <= 2


def test_a_velocity_step_follows_goal_velocity(tmp_path):
    (tmp_path / "bus.yaml").write_text(VELOCITY_BUS)
    report = step_json("sim://bus.yaml", "1", "--item", "Goal Velocity", "--from", "0", "--to", "20rpm", "--duration", "1.5", cwd=tmp_path)
    assert report["response_item"] == "Present Velocity" and report["unit"] == "rpm"
    assert report["to"] == round(20 / 0.229)
    metrics = report["metrics"]
    assert abs(metrics["steady_state_error"]) <= 2 and metrics["settling_time_s"] is not None
    assert 0 < metrics["rise_time_s"] < 1.0
    assert report["restored"]["goal"] == 0 and report["restored"]["verified"]


def test_csv_has_the_header_and_a_row_per_item_and_sample(tmp_path):
    (tmp_path / "bus.yaml").write_text(BUS)
    result = dxl_on("sim://bus.yaml", "step", "1", "--from", "2000", "--to", "2200", "--duration", "0.3", "--csv", "step.csv", "--json",
                    cwd=tmp_path)
    assert result.returncode == 0, result.stderr.decode()
    report = validate_output("step", result.stdout)
    lines = (tmp_path / "step.csv").read_text().splitlines()
    assert lines[0] == "time_s,id,item,value,value_in_unit"
    rows = list(csv.DictReader(lines))
    samples = report["samples"] + report["baseline_samples"]
    assert len(rows) == 3 * samples  # Present Current, Velocity and Position each sample
    assert {row["item"] for row in rows} == {"Present Current", "Present Velocity", "Present Position"}
    positions = [row for row in rows if row["item"] == "Present Position"]
    assert float(positions[0]["time_s"]) < 0 <= float(positions[-1]["time_s"])  # the baseline, then the step
    assert all(row["id"] == "1" for row in rows)
    last = positions[-1]
    assert float(last["value_in_unit"]) == pytest.approx(int(last["value"]) * 0.088, abs=0.01)
    assert int(last["value"]) == report["trace"][-1]["values"]["Present Position"]


def test_human_output_is_a_table_of_the_metrics(tmp_path):
    (tmp_path / "bus.yaml").write_text(BUS)
    result = dxl_on("sim://bus.yaml", "step", "1", "--from", "2000", "--to", "2100", "--duration", "0.3", cwd=tmp_path)
    assert result.returncode == 0, result.stderr.decode()
    text = result.stdout.decode()
    for label in ("rise time (10-90 %)", "overshoot", "settling time (2 % band)", "steady-state error", "peak", "samples"):
        assert label in text
    assert "Goal Position back to 2048, torque off, verified" in result.stderr.decode()


@pytest.mark.parametrize("args, message", [
    (["--item", "Present Position", "--from", "0", "--to", "10"], "Error: --item must be 'Goal Position' or 'Goal Velocity', not 'Present Position'"),
    (["--item", "Goal Positon", "--from", "0", "--to", "10"], "Error: no item 'Goal Positon' on XM430-W350; did you mean"),
    (["--from", "2000", "--to", "5000"], "Error: Goal Position 5000 is outside ID 1's Min/Max Position Limit 0..4095; nothing was moved"),
    (["--from", "2000", "--to", "5000000"], "Error: 5000000 is out of range for Goal Position"),
    (["--from", "2000", "--to", "30rpm"], "Error: Goal Position is in deg, not 'rpm'"),
    (["--item", "Goal Velocity", "--from", "0", "--to", "10"], "Error: ID 1 is in Position Control (Operating Mode 3); a step of Goal Velocity needs Velocity (1)"),
])
def test_bad_arguments_are_one_line_errors_with_exit_2(tmp_path, args, message):
    (tmp_path / "bus.yaml").write_text(BUS)
    result = dxl_on("sim://bus.yaml", "step", "1", *args, cwd=tmp_path)
    assert result.returncode == 2
    assert error_line(result).startswith(message), result.stderr.decode()
    assert [line for line in result.stderr.decode().splitlines() if line.startswith("Error:")] == [error_line(result)]
    assert result.stdout == b""


def test_ctrl_c_puts_the_start_back_then_exits_130(tmp_path):
    (tmp_path / "bus.yaml").write_text(BUS)
    # the simulator signals `dxl` itself right after its 1500th packet: well into the recording
    result = dxl_on("sim://bus.yaml?interrupt=1500", "step", "1", "--from", "2000", "--to", "2400", "--duration", "30", "--json", cwd=tmp_path)
    assert result.returncode == 130
    report = validate_output("step", result.stdout)
    assert report["interrupted"] is True and report["error"]["exit_code"] == 130
    assert report["restored"] == {"goal": 2048, "torque": False, "goal_read": 2048, "torque_read": False, "verified": True}
    assert report["duration_s"] < 30
    assert error_line(result) == "Error: interrupted (SIGINT): ID 1: the step was stopped; Goal Position back to 2048 and torque off, verified"


def test_without_plotext_the_metrics_print_and_a_note_says_why_there_is_no_chart(tmp_path):
    (tmp_path / "bus.yaml").write_text(BUS)
    shim = tmp_path / "shim"
    shim.mkdir()
    (shim / "plotext.py").write_text("raise ImportError('hidden by the test')\n")
    result = run_dxl(["--port", "sim://bus.yaml", "step", "1", "--from", "1000", "--to", "1100", "--duration", "0.3"],
                     cwd=tmp_path, env=clean_env(PYTHONPATH=str(shim)))
    assert result.returncode == 0 and no_traceback(result), result.stderr.decode()
    assert b"rise time (10-90 %)" in result.stdout and b"\xe2\x94\x8c" not in result.stdout  # the metrics, no chart frame
    assert "no chart: it needs plotext: pip install 'dxlcli[plot]'" in result.stderr.decode()


def test_a_csv_path_that_cannot_be_written_fails_before_anything_moves(tmp_path):
    (tmp_path / "bus.yaml").write_text(BUS)
    result = run_dxl(["--port", "sim://bus.yaml", "step", "1", "--from", "1000", "--to", "1100", "--csv", str(tmp_path / "missing" / "s.csv")],
                     cwd=tmp_path)
    assert result.returncode == 74 and no_traceback(result)
    assert error_line(result) == f"Error: cannot write the CSV file {tmp_path / 'missing' / 's.csv'}: No such file or directory"
    assert "torque on for the step" not in result.stderr.decode()  # nothing was written to the servo
