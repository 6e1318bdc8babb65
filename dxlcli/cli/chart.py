"""Charts of values over time, drawn as text by plotext (an optional extra: ``pip install 'dxlcli[plot]'``).

plotext is pure Python with no dependencies and draws with braille and block
characters, so a chart shows on any terminal, over SSH on a headless board
included. It takes 0.15-0.4 s to import, so it is imported here only, when a
chart is drawn, never at start-up. Both of its APIs are served: 5.x
(module functions: ``plot``, ``build``) and 6.x (``plotext.figure``).

A series is a list of ``(time_s, value)``; a value that is NaN is a lost
sample, drawn as a gap in its line.
"""

from __future__ import annotations

import math
import shutil
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

from dxlcli.errors import InputError

INSTALL_HINT = "dxl plot needs plotext: pip install 'dxlcli[plot]'"
TIME_LABEL = "time (s)"
# more points than this many per column of the chart cannot be told apart: drawing them only costs time
POINTS_PER_COLUMN = 2
_COLORS_5X = ["blue+", "red+", "green+", "orange+", "magenta+", "cyan+", "blue", "red", "green", "orange"]

Series = Mapping[str, Sequence[Tuple[float, float]]]


class PlotextMissing(InputError):
    """plotext is not installed: a missing optional dependency, a usage matter (exit 2), with how to install it."""


def _plotext() -> Any:
    try:
        import plotext
    except ImportError:
        raise PlotextMissing(INSTALL_HINT) from None
    return plotext


def available() -> bool:
    """Whether charts can be drawn (plotext imports); commands call this before opening the bus."""
    try:
        _plotext()
    except PlotextMissing:
        return False
    return True


def _size(width: Optional[int], height: Optional[int]) -> Tuple[int, int]:
    columns, lines = shutil.get_terminal_size((100, 24))
    return (width or max(40, columns), height or max(10, min(lines - 2, 30)))


def _thinned(points: Sequence[Tuple[float, float]], most: int) -> List[Tuple[float, float]]:
    """At most about ``most`` points: every k-th, the last kept, and a lost sample in a skipped run kept as a gap."""
    if len(points) <= most or most < 2:
        return list(points)
    step = math.ceil(len(points) / most)
    out: List[Tuple[float, float]] = []
    for start in range(0, len(points), step):
        chunk = points[start : start + step]
        out.append(chunk[0])
        gap = next((p for p in chunk[1:] if math.isnan(p[1])), None)
        if gap is not None:
            out.append(gap)
    if out[-1] != points[-1]:
        out.append(points[-1])
    return out


def _segments(points: Sequence[Tuple[float, float]]) -> List[Tuple[List[float], List[float]]]:
    """The runs of points between lost samples, as (times, values)."""
    runs: List[Tuple[List[float], List[float]]] = []
    current: Optional[Tuple[List[float], List[float]]] = None
    for t, y in points:
        if y is None or math.isnan(y):
            current = None
            continue
        if current is None:
            current = ([], [])
            runs.append(current)
        current[0].append(t)
        current[1].append(y)
    return runs


def _draw_6x(plotext: Any, series: Dict[str, List[Tuple[float, float]]], title: str, y_label: str, size: Tuple[int, int], color: bool) -> str:
    fig = plotext.figure
    fig.clear()
    plotext.terminal.limit(False, False)  # the size asked for, even off a terminal
    fig.plot_size(*size)
    fig.title(title)
    fig.label(TIME_LABEL, "x")
    fig.label(y_label, "y")
    for name, points in series.items():
        runs = _segments(points)
        times = [t for run in runs for t in run[0]]
        values = [y for run in runs for y in run[1]]
        if not times:
            continue
        line = fig.signal(times, values).label(name).lines()
        index = 0
        for run in runs[:-1]:  # unlink the first point after each gap from the one before it
            index += len(run[0])
            line.line(index, False)
        fig.draw(line)
    return fig.build().string(colorless=not color).rstrip("\n")


def _draw_5x(plotext: Any, series: Dict[str, List[Tuple[float, float]]], title: str, y_label: str, size: Tuple[int, int], color: bool) -> str:
    plotext.clf()
    plotext.limitsize(False, False)
    plotext.plotsize(*size)
    plotext.title(title)
    plotext.xlabel(TIME_LABEL)
    plotext.ylabel(y_label)
    for number, (name, points) in enumerate(series.items()):
        shade = _COLORS_5X[number % len(_COLORS_5X)]
        for first, (times, values) in enumerate(_segments(points)):  # a gap: the next run is a new line of the same colour
            plotext.plot(times, values, label=name if first == 0 else None, color=shade, marker="braille")
    text = plotext.build()
    return (text if color else plotext.uncolorize(text)).rstrip("\n")


def render_static(series: Series, *, title: str, y_label: str, width: Optional[int] = None, height: Optional[int] = None,
                  color: bool = False) -> str:
    """The chart of ``series`` (name -> [(time_s, value)]) as text, x axis time in s.

    ``width``/``height`` default to the terminal's (100 x 22 off one).
    ``color`` keeps plotext's ANSI colours (for a terminal).

    Raises:
        PlotextMissing (an InputError, exit 2): plotext is not installed; the message says how to install it.
    """
    plotext = _plotext()
    size = _size(width, height)
    most = max(2, size[0] * POINTS_PER_COLUMN)
    thinned = {name: _thinned(points, most) for name, points in series.items()}
    draw = _draw_6x if hasattr(plotext, "figure") and not hasattr(plotext, "plot") else _draw_5x
    return draw(plotext, thinned, title, y_label, size, color)


def windowed(series: Series, window_s: Optional[float]) -> Dict[str, List[Tuple[float, float]]]:
    """The points of the last ``window_s`` seconds (of the latest time in any series); all without a window."""
    if window_s is None:
        return {name: list(points) for name, points in series.items()}
    latest = max((points[-1][0] for points in series.values() if points), default=0.0)
    return {name: [p for p in points if p[0] >= latest - window_s] for name, points in series.items()}


def live_frame(series: Series, *, title: str, y_label: str, footer: str, width: int, height: int,
               window_s: Optional[float] = None, color: bool = False) -> str:
    """One frame of a live chart: the chart (of the last ``window_s`` s) sized to leave room for ``footer`` below it."""
    chart = render_static(windowed(series, window_s), title=title, y_label=y_label, width=width, height=max(8, height - 1 - footer.count("\n")), color=color)
    return f"{chart}\n{footer}"
