"""`dxl step ID --item "Goal Position" --from A --to B`: a step response for gain tuning."""

from __future__ import annotations

from typing import Any, Dict, Optional

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options


@click.command()
@click.argument("servo_id", metavar="ID")
@click.option("--item", "item_name", default="Goal Position", show_default=True, metavar="ITEM",
              help="The goal to step: Goal Position (response: Present Position) or Goal Velocity (Present Velocity).")
@click.option("--from", "start", required=True, metavar="A", help="Where to start: raw (1024) or with its unit (90deg, 0rpm).")
@click.option("--to", "end", required=True, metavar="B", help="Where to step to: raw or with its unit.")
@click.option("--duration", "duration_s", type=click.FloatRange(min=0, min_open=True), default=1.5, show_default=True,
              metavar="SECONDS", help="How long to record after the step.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, metavar="FILE",
              help="Also write every sample to FILE: time_s,id,item,value,value_in_unit.")
@common_options
def step(servo_id: str, item_name: str, start: str, end: str, duration_s: float, csv_path: Optional[str]) -> None:
    """Record a step response: rise time, overshoot, settling time, steady-state error.

    Moves ID to A and waits until it settles there, records a short
    baseline, writes B and records the response (Present Position, and
    Present Current and Velocity where the model has them) as fast as the
    bus allows, one read a sample, each timed by its reply. Then the goal
    and torque are put back as they were (torque is turned on for the step
    if it was off) and read back. Ctrl-C puts them back too, then exits 130.

    Rise time is 10 % to 90 % of the step; overshoot is in % of the step;
    settling time is until the response stays within 2 % of the step
    around B; steady-state error is B minus the mean of the last 10 % of
    the samples. Goal Velocity needs Velocity Control mode; Goal Position a
    position mode. See docs/tuning.md.

    \b
      dxl step 1 --from 1024 --to 2048
      dxl step 1 --from 90deg --to 180deg --duration 1 --csv step.csv
      dxl step 1 --item "Goal Velocity" --from 0 --to 30rpm --json
    """
    from dxlcli.cli import render
    from dxlcli.errors import DxlError, InputError, Interrupted
    from dxlcli.ops.csvlog import CsvLog
    from dxlcli.ops.step import step_response, write_csv
    from dxlcli.ops.targets import parse_id

    settings = app()
    target = parse_id(servo_id)
    session = settings.session()
    log = CsvLog(csv_path, units=True) if csv_path is not None else None  # a path that cannot be written fails before anything moves
    try:
        try:
            result = step_response(session, target, start, end, item_name=item_name, duration_s=duration_s, note=settings.note)
        except InputError:
            raise  # before anything moved: no document (docs/json.md, Failures)
        except Interrupted:
            raise
        except DxlError as error:
            if settings.json:
                emit_failed_object(target, item_name, error)
            raise
        if log is not None:
            rows = write_csv(log, result, session.table(target))
            settings.note(f"{rows} row(s) in {csv_path}")
    finally:
        if log is not None:
            log.close()
    if settings.json:
        render.emit_json(result)
        return
    _show(result)


def emit_failed_object(servo_id: int, item_name: str, error: Any) -> None:
    """--json after the servo was reached: the object with its ``error`` (docs/json.md, Failures)."""
    from dxlcli.cli import render
    from dxlcli.ops.records import error_record

    render.emit_json({"id": servo_id, "item": item_name, "error": error_record(error)})


def _number(value: Any, digits: int = 3, suffix: str = "") -> str:
    if value is None:
        return "-"
    return f"{value:.{digits}f}{suffix}" if isinstance(value, float) else f"{value}{suffix}"


def _with_unit(raw: Any, in_unit: Any, digits: int, unit: Optional[str]) -> str:
    """'12.0 (1.06 deg)': the raw value, and in the unit where there is one."""
    text = _number(raw, digits)
    if in_unit is not None:
        text += f" ({_number(in_unit, 2)}{' ' + unit if unit else ''})"
    return text


def _show(result: Dict[str, Any]) -> None:
    from dxlcli.cli import render

    metrics = result["metrics"]
    unit = result.get("unit")
    rows = [
        ("rise time (10-90 %)", _number(metrics["rise_time_s"], 3, " s")),
        ("overshoot", _number(metrics["overshoot_pct"], 1, " %")),
        (f"settling time ({metrics['settling_band_pct']:g} % band)", _number(metrics["settling_time_s"], 3, " s")),
        ("steady-state error", _with_unit(metrics["steady_state_error"], metrics["steady_state_error_in_unit"], 1, unit)),
        ("peak", _with_unit(metrics["peak"], metrics["peak_in_unit"], 0, unit)),
        ("samples", f"{result['samples']} in {result['duration_s']:.2f} s ({_number(result['rate_hz'], 0, '/s')})"),
    ]
    title = f"ID {result['id']} {result['item']} {result['from']} -> {result['to']}: {result['response_item']}"
    render.table(title, ["metric", "value"], rows)
    chart_text = _chart(result)
    if chart_text:
        render.emit_text(chart_text)
    restored = result["restored"]
    render.note(f"ID {result['id']}: {result['item']} back to {restored['goal']}, torque {'on' if restored['torque'] else 'off'}, verified")


def _chart(result: Dict[str, Any]) -> Optional[str]:
    """The response and the commanded step as a chart (cli/chart.py), or None with a note when plotext is missing."""
    from dxlcli.cli import chart, render

    if not chart.available():
        render.note("no chart: it needs plotext: pip install 'dxlcli[plot]' (the metrics above are complete)")
        return None
    name = result["response_item"]
    points = [(sample["time_s"], float(sample["values"][name])) for sample in result["trace"] if name in sample["values"]]
    goal = [(points[0][0], float(result["from"])), (0.0, float(result["from"])), (0.0, float(result["to"])),
            (points[-1][0], float(result["to"]))] if points else []
    return chart.render_static({name: points, result["item"]: goal}, title=f"ID {result['id']} step response",
                               y_label=f"{name} (raw)")
