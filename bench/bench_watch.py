"""Figure 9: a watch of 6 servos x 2 items at 1 Mbps, wire-timed: samples per second, next to the wire limit.

    python bench/bench_watch.py [--seconds 1.0] [--repeats 5] [--json]

Six XM430-W350 (IDs 1..6) at 1 Mbps in a bus file, behind
``sim://BUS?timing=wire`` in this process, once with the default Return
Delay Time (250 = 500 us) and once with 0. Each sample reads
"Present Velocity" (128, 4 bytes) and "Present Position" (132, 4): what
``dxl read 1-6 "Present Position" "Present Velocity" --watch 0 --csv FILE``
and ``dxl plot`` run, one Sync Read of the 8 bytes covering both.

- watch:  ``ops.sampling.samples(Sampler(...), 0.0)`` (no pause between
  samples: as fast as the bus allows) with every sample written by
  ``ops.csvlog.CsvLog`` to a file. Samples per second are counted from the
  samples' own times, taken from the bus exchange (the first to the last:
  intervals / time).
- read_items: the bare ``read_items`` of the same IDs and items, per second
  of wall time (what figure 6 measures for 10 servos x 1 item).
- limit:  what the wire allows, from the simulator's timing model: the
  Sync Read request (20 bytes), then for each servo its Return Delay Time
  and its 19-byte reply, at 10 bits a byte.
- target: 100 samples/s (issue 23).

With plotext installed, the time of one live chart frame of the 12 series
(a 10 s window at 100 samples/s) is also printed: ``dxl plot`` draws at
most 10 frames a second, whatever its sampling rate.

Median of ``--repeats`` runs of ``--seconds`` each.
"""

from __future__ import annotations

import os
import tempfile
import time
from typing import Any, Dict, List

from bench_harness import arguments, bus_file, emit, machine, median, note, row

IDS = list(range(1, 7))
ITEMS = ["Present Position", "Present Velocity"]
BAUD = 1000000
SPAN = 8  # Present Velocity (128, 4) and Present Position (132, 4): one Sync Read of 8 bytes
TARGET_PER_S = 100.0


def limit_s(rdt_raw: int) -> float:
    request = 14 + len(IDS)  # header(4) ID LEN(2) INST addr(2) len(2) IDs CRC(2)
    reply = 11 + SPAN
    return (request * 10 / BAUD) + len(IDS) * (rdt_raw * 2e-6 + reply * 10 / BAUD)


def watch_rate(session: Any, seconds: float, folder: str) -> float:
    """Samples per second of a paceless watch with its CSV, from the samples' exchange times."""
    from dxlcli.ops.csvlog import CsvLog
    from dxlcli.ops.sampling import Sampler, rate_per_s, samples

    with CsvLog(os.path.join(folder, "watch.csv")) as log, Sampler(session, IDS, ITEMS) as sampler:
        end = time.perf_counter() + seconds
        first = last = None
        for sample in samples(sampler, 0.0):
            assert not sample.lost, sample.problem
            log.write(sample)
            first = sample if first is None else first
            last = sample
            if time.perf_counter() >= end:
                break
    return rate_per_s(last.number - first.number + 1, last.time_s - first.time_s)


def read_rate(session: Any, seconds: float) -> float:
    from dxlcli.ops.items import read_items

    read_items(session, IDS, ITEMS)
    count, start = 0, time.perf_counter()
    while True:
        read_items(session, IDS, ITEMS)
        count += 1
        now = time.perf_counter()
        if now - start >= seconds:
            return count / (now - start)


def frame_ms(repeats: int) -> float:
    """One live chart frame of 12 series x 1000 points (10 s at 100/s), 100 x 30, in ms; nan without plotext."""
    try:
        from dxlcli.cli.chart import live_frame
        import plotext  # noqa: F401
    except ImportError:
        return float("nan")
    series = {f"ID {i} {item}": [(n / 100, float((n * i) % 4096)) for n in range(1000)] for i in IDS for item in ITEMS}
    times = []
    for _ in range(max(3, repeats)):
        start = time.perf_counter()
        live_frame(series, title="t", y_label="value", footer="Ctrl-C to stop", width=100, height=30, window_s=10.0)
        times.append(time.perf_counter() - start)
    return median(times) * 1e3


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    from dxlcli.ops.connect import connect
    from dxlcli.ops.session import Session

    rows: List[Dict[str, Any]] = []
    details = [f"machine: {machine()}"]
    folder = tempfile.mkdtemp(prefix="dxlbench-watch-")
    for rdt in (250, 0):
        path = bus_file([{"id": i, "model": "XM430-W350", "baud": BAUD, "values": {"Return Delay Time": rdt}} for i in IDS])
        bus = connect(f"sim://{path}?timing=wire", BAUD)
        session = Session(bus)
        runs: Dict[str, List[float]] = {"watch": [], "read_items": []}
        for _ in range(args.repeats):
            runs["watch"].append(watch_rate(session, args.seconds, folder))
            runs["read_items"].append(read_rate(session, args.seconds))
        bus.close()
        best = 1 / limit_s(rdt)
        note(f"fig 9 RDT {rdt}: " + ", ".join(f"{k} {[round(x) for x in v]}" for k, v in runs.items()) + f"; limit {best:.1f}/s")
        label = f"RDT {rdt} ({rdt * 2} us)"
        watched, bare = median(runs["watch"]), median(runs["read_items"])
        rows.append(row("9", f"watch 6 x 2 items @ 1M + CSV, {label}: vs the 100/s target", watched, TARGET_PER_S, "samples/s", 1.0,
                        higher_is_better=True, baseline_name="target", target_text=">= 100/s"))
        rows.append(row("9", f"watch 6 x 2 items @ 1M + CSV, {label}: vs wire limit", watched, best, "samples/s", None,
                        higher_is_better=True, baseline_name="limit"))
        rows.append(row("9", f"watch 6 x 2 items @ 1M + CSV, {label}: vs bare read_items", watched, bare, "samples/s", None,
                        higher_is_better=True, baseline_name="read_items"))
        details.append(f"RDT {rdt}: limit {limit_s(rdt) * 1e3:.3f} ms per sample = {best:.1f} samples/s")
    frame = frame_ms(args.repeats)
    if frame == frame:  # not nan: plotext is installed
        rows.append(row("9", "dxl plot: one live frame, 12 series x 1000 points, 100 x 30", frame, None, "ms", None,
                        note="drawn at most 10 times a second"))
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
