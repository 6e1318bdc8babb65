"""`dxl plot ID[,ID...] ITEM...`: a live chart of items over time (plotext, an optional extra)."""

from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import port_options, quiet_option, verbose_option
from dxlcli.cli.types import IdList, complete_item

REDRAW_EVERY_S = 0.1  # at most ~10 frames a second, whatever the sampling rate
FRAME_SHARE = 0.5  # and no more than half the time spent drawing (a frame of 12 series costs plotext 100-300 ms)
FOOTER = "Ctrl-C to stop"


@click.command()
@click.argument("ids", type=IdList())
@click.argument("items", nargs=-1, required=True, shell_complete=complete_item)
@click.option("--every", "every_s", type=click.FloatRange(min=0.001), default=0.1, show_default=True, metavar="SECONDS",
              help="Read every SECONDS (as fast as the bus allows when it cannot keep up).")
@click.option("--units", is_flag=True, help="Plot each value in its unit (deg, rpm, mA, V, degC, %).")
@click.option("--count", type=click.IntRange(min=1), default=None, help="Stop after this many samples.")
@click.option("--window", "window_s", type=click.FloatRange(min=0, min_open=True), default=None, metavar="SECONDS",
              help="Show only the last SECONDS (default: everything since the start).")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, metavar="FILE",
              help="Also log every sample to FILE (time_s,id,item,value[,value_in_unit]).")
@click.option("--fast", is_flag=True, help="Several IDs: use Fast Sync/Bulk Read (firmware that has it).")
@port_options
@quiet_option
@verbose_option
def plot(ids: List[int], items: Tuple[str, ...], every_s: float, units: bool, count: Optional[int], window_s: Optional[float],
         csv_path: Optional[str], fast: bool) -> None:
    """Chart ITEMs of IDs over time, live, until Ctrl-C (or --count samples).

    Each sample reads every ID and item at once (one Sync Read where the
    servos allow) and is timed by when its reply arrived. On a terminal the
    chart is redrawn in place (it works over SSH: plain text, braille
    dots); otherwise one chart is printed at the end. A lost reply is a gap
    in the lines; after the first sample the plot goes on (exit 3 at the
    end, as read --watch). Needs plotext: pip install 'dxlcli[plot]'.

    \b
      dxl plot 1,2 "Present Position" "Goal Position" --every 0.02
      dxl plot 1 "Present Current" --units --window 10 --csv current.csv
      dxl plot 1-6 "Present Position" --count 200 > chart.txt
    """
    import sys

    from dxlcli.cli import chart, render
    from dxlcli.ops.csvlog import CsvLog
    from dxlcli.ops.sampling import InBackground, Sampler, rate_per_s, samples

    if not chart.available():  # before the bus is opened: nothing is read that could not be shown
        raise chart.PlotextMissing(chart.INSTALL_HINT)
    settings = app()
    log = CsvLog(csv_path, units=units) if csv_path is not None else None
    series: Dict[str, List[Tuple[float, float]]] = {}
    unit_names: Dict[str, Optional[str]] = {}
    failed: List[str] = []
    taken, elapsed_s = 0, 0.0
    live = _LiveChart(window_s) if sys.stdout.isatty() else None
    interrupted = False

    def add(sample: Any) -> None:
        nonlocal taken, elapsed_s
        taken, elapsed_s = sample.number, sample.time_s
        if log is not None:
            log.write(sample)
        if sample.lost:
            failed.append(sample.problem or "")
        _add(series, unit_names, sample, units)

    try:
        with Sampler(settings.session(), ids, items, fast=fast, units=units) as sampler:
            if live is None:  # nothing to draw until the end: sample in this thread
                try:
                    for sample in samples(sampler, every_s, count):
                        add(sample)
                except KeyboardInterrupt:
                    interrupted = True
            else:  # drawing takes long (plotext): sample in a thread of its own, draw what has come
                # a reply that arrives while a frame is drawn waits for the interpreter lock: 1 ms at most, not 5
                sys.setswitchinterval(0.001)
                background = InBackground(lambda sleep: samples(sampler, every_s, count, sleep=sleep))
                try:
                    while not background.done:
                        for sample in background.drain(min(every_s, REDRAW_EVERY_S)):
                            add(sample)
                        if series:
                            live.show(series, _title(taken, elapsed_s, len(ids)), _y_label(unit_names, units))
                except KeyboardInterrupt:
                    interrupted = True
                finally:
                    background.stop()
                if interrupted:  # what was read while Ctrl-C was handled still goes to the chart and the CSV
                    for sample in background.drain(0):
                        add(sample)
    finally:
        if live is not None:
            if series:
                live.show(series, _title(taken, elapsed_s, len(ids)), _y_label(unit_names, units), last=True)  # the frame of the last sample
            live.stop()
        if log is not None:
            log.close()
    if live is None and series:  # off a terminal: the whole run, once
        render.emit_text(chart.render_static(chart.windowed(series, window_s), title=_title(taken, elapsed_s, len(ids)),
                                             y_label=_y_label(unit_names, units)))
    summary = f"{taken} sample(s) of {len(series)} series in {elapsed_s:.2f} s ({rate_per_s(taken, elapsed_s):.1f}/s)"
    if log is not None:
        summary += f"; {log.rows} row(s) in {log.path}"
    if failed:
        summary += f"; {len(failed)} lost"
    render.note(("stopped: " if interrupted else "") + summary)
    if failed:
        from dxlcli.errors import CommunicationError

        raise CommunicationError(f"{len(failed)} sample(s) got no usable reply; the last: {failed[-1]}")


def _add(series: Dict[str, List[Tuple[float, float]]], unit_names: Dict[str, Optional[str]], sample: Any, units: bool) -> None:
    """The sample's values onto their series; a lost sample (or servo) is a NaN: a gap in the line."""
    if sample.lost:
        for points in series.values():
            points.append((sample.time_s, math.nan))
        return
    for record in sample.records:
        name = f"ID {record['id']} {record['item']}"
        points = series.setdefault(name, [])
        value = record.get("value_in_unit") if units else record.get("value")
        if record.get("error") or value is None:
            points.append((sample.time_s, math.nan))
            continue
        if units:
            unit_names.setdefault(name, record.get("unit"))
        points.append((sample.time_s, float(value)))


def _title(taken: int, elapsed_s: float, servos: int) -> str:
    return f"{taken} sample(s), {elapsed_s:.1f} s, {servos} servo(s)"


def _y_label(unit_names: Dict[str, Optional[str]], units: bool) -> str:
    found = {unit for unit in unit_names.values() if unit}
    if units and len(found) == 1:
        return f"value ({found.pop()})"
    return "value in units" if units else "value"


class _LiveChart:
    """The chart redrawn in place on the terminal (rich Live: cursor moves only, fine on TERM=xterm over SSH)."""

    def __init__(self, window_s: Optional[float]) -> None:
        import os

        from rich.console import Console
        from rich.live import Live

        self.window_s = window_s
        self.console = Console()
        self.color = "NO_COLOR" not in os.environ
        self.live = Live(console=self.console, auto_refresh=False, vertical_overflow="crop")
        self.live.start()
        self.drawn_at: Optional[float] = None
        self.frame_s = 0.0  # what the last frame took to draw

    def show(self, series: Dict[str, List[Tuple[float, float]]], title: str, y_label: str, *, last: bool = False) -> None:
        import time

        from rich.text import Text

        from dxlcli.cli.chart import live_frame

        now = time.monotonic()
        if not last and self.drawn_at is not None and now - self.drawn_at < max(REDRAW_EVERY_S, self.frame_s / FRAME_SHARE):
            return
        self.drawn_at = now
        width, height = self.console.size
        frame = live_frame(series, title=title, y_label=y_label, footer=FOOTER, width=max(40, width - 1), height=max(10, height - 1),
                           window_s=self.window_s, color=self.color)
        self.live.update(Text.from_ansi(frame), refresh=True)
        self.frame_s = time.monotonic() - now

    def stop(self) -> None:
        self.live.stop()
