"""`dxl plot` and `dxl read --watch --csv` as a user runs them: off a terminal, on a pseudo-terminal, with plotext missing.

Each runs the installed `dxl` on a `sim://` bus file (IDs 1 and 2 at 57600).
"""

from __future__ import annotations

import csv
import fcntl
import io
import math
import os
import pty
import re
import select
import signal
import struct
import subprocess
import termios
import time

import pytest

from tests.outside import DXL, clean_env, error_line, no_traceback, run_dxl

pytest.importorskip("plotext")

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")


@pytest.fixture
def bench(tmp_path):
    assert run_dxl(["sim", "init", "bench.yaml", "--servo", "1:XM430-W350", "--servo", "2:XL430-W250"], cwd=tmp_path).returncode == 0
    return tmp_path


def dxl(folder, *args, env=None):
    result = run_dxl(["--port", "sim://bench.yaml", *args], cwd=folder, env=env)
    assert no_traceback(result), result.stderr.decode()
    return result


def csv_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def check_times(rows, per_sample):
    """The rows come in samples of ``per_sample`` rows sharing one time_s; the samples' times go up."""
    times = [float(row[0]) for row in rows]
    samples = [times[i : i + per_sample] for i in range(0, len(times), per_sample)]
    assert all(len(set(group)) == 1 for group in samples), times
    firsts = [group[0] for group in samples]
    assert all(later > earlier for earlier, later in zip(firsts, firsts[1:])), firsts
    return firsts


def test_plot_off_a_terminal_prints_one_chart_with_items_and_axis(bench):
    result = dxl(bench, "plot", "1,2", "Present Position", "Goal Position", "--every", "0.02", "--count", "5")
    assert result.returncode == 0, result.stderr.decode()
    out = result.stdout.decode()
    for name in ["ID 1 Present Position", "ID 1 Goal Position", "ID 2 Present Position", "ID 2 Goal Position"]:
        assert name in out
    assert "time (s)" in out and "5 sample(s)" in out
    assert "\x1b[" not in out  # plain text off a terminal
    assert out.count("time (s)") == 1  # one chart, not a frame per sample
    assert "5 sample(s) of 4 series" in result.stderr.decode()


def test_plot_csv_has_a_row_per_sample_id_and_item(bench):
    result = dxl(bench, "plot", "1,2", "Present Position", "Goal Position", "--every", "0.02", "--count", "5", "--csv", "log.csv")
    assert result.returncode == 0, result.stderr.decode()
    header, *rows = csv_rows(bench / "log.csv")
    assert header == ["time_s", "id", "item", "value"]
    assert len(rows) == 5 * 2 * 2
    assert [(row[1], row[2]) for row in rows[:4]] == [("1", "Present Position"), ("1", "Goal Position"), ("2", "Present Position"), ("2", "Goal Position")]
    firsts = check_times(rows, 4)
    assert firsts[-1] - firsts[0] >= 4 * 0.02 * 0.9  # paced by --every
    assert "20 row(s) in log.csv" in result.stderr.decode()


def test_plot_units_adds_value_in_unit(bench):
    result = dxl(bench, "plot", "1", "Present Position", "--units", "--count", "3", "--every", "0.02", "--csv", "log.csv")
    assert result.returncode == 0, result.stderr.decode()
    header, *rows = csv_rows(bench / "log.csv")
    assert header == ["time_s", "id", "item", "value", "value_in_unit"]
    assert len(rows) == 3
    assert float(rows[0][4]) == pytest.approx(int(rows[0][3]) * 0.088, rel=1e-3)  # XM430 position: 0.088 deg a step
    assert "value (deg)" in result.stdout.decode()


def test_read_watch_csv_logs_every_sample(bench):
    result = dxl(bench, "read", "1,2", "Present Position", "--watch", "0.02", "--count", "3", "--csv", "log.csv")
    assert result.returncode == 0, result.stderr.decode()
    assert result.stdout.decode().count("ID 1 Present Position=") == 3  # the plain lines are as before
    header, *rows = csv_rows(bench / "log.csv")
    assert header == ["time_s", "id", "item", "value"]
    assert len(rows) == 3 * 2
    check_times(rows, 2)


def test_read_watch_csv_with_units_and_json_lines_unchanged(bench):
    result = dxl(bench, "read", "1", "Present Position", "--watch", "0.02", "--count", "2", "--units", "--json", "--csv", "log.csv")
    assert result.returncode == 0, result.stderr.decode()
    import json

    lines = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert len(lines) == 2 and set(lines[0]) == {"time", "values"}
    assert csv_rows(bench / "log.csv")[0] == ["time_s", "id", "item", "value", "value_in_unit"]


@pytest.mark.parametrize("argv", [["plot", "1", "Present Position", "--count", "2"], ["read", "1", "Present Position", "--watch", "--count", "2"]],
                         ids=["plot", "read"])
def test_a_csv_in_a_missing_folder_is_one_line(bench, argv):
    result = dxl(bench, *argv, "--csv", "nowhere/log.csv")
    assert result.returncode == 74
    assert error_line(result) == "Error: cannot write the CSV file nowhere/log.csv: No such file or directory"
    assert result.stderr.decode().count("\n") == 1
    assert result.stdout == b""


def test_csv_without_watch_is_a_usage_error(bench):
    result = dxl(bench, "read", "1", "Present Position", "--csv", "log.csv")
    assert result.returncode == 2 and "--csv logs a watch" in error_line(result)
    assert not (bench / "log.csv").exists()


def test_plot_without_plotext_says_how_to_install_it(bench, tmp_path):
    shim = tmp_path / "shim"
    shim.mkdir()
    (shim / "plotext.py").write_text("raise ImportError('hidden by the test')\n")
    env = clean_env(PYTHONPATH=str(shim))
    result = dxl(bench, "plot", "1", "Present Position", "--count", "2", "--csv", "log.csv", env=env)
    assert result.returncode == 2
    assert result.stderr.decode().strip() == "Error: dxl plot needs plotext: pip install 'dxlcli[plot]'"
    assert not (bench / "log.csv").exists()  # nothing opened, nothing read


def test_help_lists_plot(bench):
    result = run_dxl(["--help"], cwd=bench)
    assert re.search(r"^\s+plot\s+Chart items", result.stdout.decode(), re.M)


# ---------------------------------------------------------------- live, on a pseudo-terminal
def start_on_pty(folder, argv, env):
    """`dxl ARGV` with stdout on a 30 x 100 pseudo-terminal (stderr piped); returns the process and the pty's master end."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    process = subprocess.Popen([DXL, "--port", "sim://bench.yaml", *argv], cwd=folder, env=env, stdin=subprocess.DEVNULL,
                               stdout=slave, stderr=subprocess.PIPE, start_new_session=True)
    os.close(slave)
    return process, master


def read_until(master, pattern, timeout=30.0):
    """What the terminal showed (ANSI codes removed) until ``pattern`` matches it."""
    seen = io.StringIO()
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, _, _ = select.select([master], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # the child closed the terminal
                break
            seen.write(chunk.decode("utf-8", "replace"))
            if re.search(pattern, ANSI.sub("", seen.getvalue())):
                break
    return ANSI.sub("", seen.getvalue())


def drain(master):
    try:
        while select.select([master], [], [], 0.2)[0]:
            if not os.read(master, 65536):
                break
    except OSError:
        pass


def stop_with_sigint(process, master):
    process.send_signal(signal.SIGINT)
    try:
        drain(master)
        _, err = process.communicate(timeout=20)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
        os.close(master)
    return err.decode()


def test_plot_live_on_a_terminal_redraws_says_ctrl_c_and_stops_on_sigint(bench):
    env = clean_env(TERM="xterm")
    process, master = start_on_pty(bench, ["plot", "1,2", "Present Position", "--every", "0.02", "--csv", "log.csv"], env)
    shown = read_until(master, r"Ctrl-C to stop[\s\S]*Ctrl-C to stop")  # at least two frames
    assert "Ctrl-C to stop" in shown and "ID 1 Present Position" in shown and "time (s)" in shown
    assert re.search(r"\d+ sample\(s\), \d+\.\d s", shown)
    err = stop_with_sigint(process, master)
    assert process.returncode == 0, err
    found = re.search(r"stopped: (\d+) sample\(s\) of 2 series in [\d.]+ s .*; (\d+) row\(s\) in log.csv", err)
    assert found, err
    samples, rows = int(found.group(1)), int(found.group(2))
    assert samples >= 2 and rows == 2 * samples == len(csv_rows(bench / "log.csv")) - 1


def test_read_watch_live_table_has_sample_count_time_and_ctrl_c(bench):
    env = {k: v for k, v in clean_env(TERM="xterm").items() if k != "NO_COLOR"}  # the live table is for a colour terminal
    process, master = start_on_pty(bench, ["read", "1,2", "Present Position", "--watch", "0.05"], env)
    shown = read_until(master, r"sample 3 at")
    assert re.search(r"sample 3 at \d\d:\d\d:\d\d\.\d{3} \(t \d+\.\d{3} s\) · Ctrl-C to stop", shown), shown
    err = stop_with_sigint(process, master)
    assert process.returncode == 0, err
    assert re.search(r"stopped after \d+ sample\(s\) in [\d.]+ s", err)
    assert "Traceback" not in err


def test_watch_table_columns_keep_their_width_between_frames():
    from rich.console import Console

    from dxlcli.cli.render import _rich_values

    widths: dict = {}
    console = Console(width=120, record=True, force_terminal=False)

    def frame(value):
        console.print(_rich_values([{"id": 1, "item": "Present Position", "value": value}], False, caption="c", widths=widths))
        return console.export_text().splitlines()[0]  # the top border: the table's width

    wide, narrow = frame(-1048575), frame(5)
    assert len(wide) == len(narrow) and len(wide) > 0


# ---------------------------------------------------------------- the chart helper (in process)
def test_render_static_draws_the_series_names_axis_and_size():
    from dxlcli.cli.chart import render_static

    series = {"ID 1 Present Position": [(i * 0.1, float(i)) for i in range(20)], "ID 2 Goal Position": [(i * 0.1, 5.0) for i in range(20)]}
    text = render_static(series, title="a title", y_label="value (deg)", width=70, height=16)
    lines = text.splitlines()
    assert len(lines) == 16 and max(len(line) for line in lines) == 70
    assert "a title" in lines[0] and "time (s)" in text and "value (deg)" in text
    assert "ID 1 Present Position" in text and "ID 2 Goal Position" in text
    assert "\x1b[" not in text


def test_a_lost_sample_leaves_a_gap_in_the_line():
    from dxlcli.cli.chart import render_static

    def drawn(points):
        text = render_static({"s": points}, title="t", y_label="v", width=60, height=12)
        return sum(1 for line in text.splitlines()[1:-3] for ch in line if "\u2800" < ch <= "\u28ff" or ch in "▖▗▘▙▚▛▜▝▞▟▀▄▌▐█")

    steady = [(float(t), float(t % 2) * 10) for t in range(11)]
    holed = [(t, math.nan) if t in (4.0, 5.0, 6.0) else (t, y) for t, y in steady]
    assert drawn(holed) < drawn(steady)  # the lines through the lost samples are not drawn


def test_thinning_keeps_a_lost_sample_as_a_gap():
    from dxlcli.cli.chart import _thinned

    points = [(i / 100, 1.0) for i in range(1000)]
    points[501] = (5.01, math.nan)
    thinned = _thinned(points, 100)
    assert len(thinned) <= 102 and thinned[-1] == points[-1]
    assert any(math.isnan(y) for _, y in thinned)
