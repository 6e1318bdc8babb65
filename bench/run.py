"""Run every benchmark and print one table: figure, dxlcli, baseline, ratio, target, met?

    python bench/run.py [--only 1,4] [--quick] [--out bench/RESULTS.md]

Each figure script runs in its own process with ``--json`` (see
bench_harness.py for the row format); their details and progress go to
stderr as they run. Figure 8 comes from bench/bench_decode.py (the capture
decoder's own benchmark), whose text output is read here. ``--quick`` runs
fewer repeats (a smoke test, not figures to quote). ``--out`` also writes
the whole output, details included, to a Markdown file.
"""

from __future__ import annotations

import argparse
import datetime
import json
import re
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Tuple

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from bench_harness import machine, row, table  # noqa: E402

# figure -> (script, default arguments, --quick arguments)
SCRIPTS: List[Tuple[str, str, List[str], List[str]]] = [
    ("1", "bench_cpu.py", [], ["--repeats", "3", "--n", "5000"]),
    ("2,3", "bench_pty.py", [], ["--rounds", "2", "--block", "10"]),
    ("4", "bench_scan.py", [], ["--repeats", "1", "--quick-repeats", "2"]),
    ("5", "bench_dump.py", [], ["--repeats", "2"]),
    ("6", "bench_sync_read.py", [], ["--repeats", "2", "--seconds", "0.5"]),
    ("7", "bench_startup.py", [], ["--repeats", "5"]),
    ("9", "bench_watch.py", [], ["--repeats", "2", "--seconds", "0.5"]),
    ("10", "bench_scan1.py", ["--repeats", "2"], ["--repeats", "1"]),
]
DECODE = HERE / "bench_decode.py"
DECODE_ARGS = ["--mb", "2", "--skip-memory"]  # three streams now: 2 MB each keeps figure 8 near a minute
DECODE_LINE = re.compile(r"^\s+(?P<stage>\S.*?)\s+(?P<seconds>[\d.]+) s\s+(?P<rate>[\d.]+) MB/s")
BUS_MB_S = 1.05  # 10.5 Mbps at 10 bits a byte


def run_script(script: str, extra: List[str]) -> Tuple[List[Dict[str, Any]], str, float]:
    start = time.perf_counter()
    done = subprocess.run([sys.executable, str(HERE / script), "--json", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    took = time.perf_counter() - start
    rows = []
    for line in done.stdout.splitlines():
        line = line.strip()
        if line.startswith("{"):
            rows.append(json.loads(line))
    if done.returncode != 0:
        rows.append(row("?", f"{script} failed (exit {done.returncode})", float("nan"), None, ""))
    return rows, done.stderr, took


def run_decode(extra: List[str]) -> Tuple[List[Dict[str, Any]], str, float]:
    if not DECODE.exists():
        placeholder = row("8", "capture decoding: comes from bench/bench_decode.py (not present)", float("nan"), BUS_MB_S, "MB/s")
        return [placeholder], "", 0.0
    start = time.perf_counter()
    done = subprocess.run([sys.executable, str(DECODE), *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    took = time.perf_counter() - start
    rows = []
    for line in done.stdout.splitlines():
        match = DECODE_LINE.match(line)
        if match:
            rows.append(row("8", f"capture decoding: {match['stage']}", float(match["rate"]), BUS_MB_S, "MB/s", 1.0,
                            higher_is_better=True, baseline_name="10.5 Mbps bus"))
    if not rows:
        rows.append(row("8", f"capture decoding: bench/bench_decode.py printed no figure (exit {done.returncode})", float("nan"), BUS_MB_S, "MB/s"))
    return rows, done.stdout + done.stderr, took


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("--only", default="", help="figures to run, e.g. 1,4 (default: all eight)")
    parser.add_argument("--quick", action="store_true", help="fewer repeats: a smoke test")
    parser.add_argument("--out", type=Path, help="also write everything to this Markdown file")
    args = parser.parse_args()
    wanted = {f.strip() for f in args.only.split(",") if f.strip()}
    started = datetime.datetime.now().replace(microsecond=0)
    head = [f"# dxlcli benchmarks, {started.isoformat(sep=' ')}", "", f"machine: {machine()}",
            f"command: python bench/run.py {' '.join(sys.argv[1:])}".rstrip(), ""]
    print("\n".join(head), flush=True)
    rows: List[Dict[str, Any]] = []
    log: List[str] = []
    for figures, script, default, quick in SCRIPTS:
        if wanted and not wanted & set(figures.split(",")):
            continue
        print(f"running {script} (figure {figures}) ...", file=sys.stderr, flush=True)
        got, details, took = run_script(script, quick if args.quick else default)
        rows += got
        log.append(f"## {script} (figure {figures}, {took:.0f} s)\n\n{details.rstrip()}\n")
        print(details.rstrip(), file=sys.stderr, flush=True)
    if not wanted or "8" in wanted:
        print("running bench_decode.py (figure 8) ...", file=sys.stderr, flush=True)
        got, details, took = run_decode(DECODE_ARGS if not args.quick else ["--mb", "1", "--skip-memory"])
        rows += got
        log.append(f"## bench_decode.py {' '.join(DECODE_ARGS)} (figure 8, {took:.0f} s)\n\n{details.rstrip()}\n")
    text = table(rows)
    notes = [f"  [{r['figure']}] {r['what']}: {r['note']}" for r in rows if r.get("note")]
    if notes:
        text += "\n\nnotes:\n" + "\n".join(notes)
    print(text)
    missed = [r for r in rows if r.get("met") is False]
    summary = f"\n{sum(r.get('met') is True for r in rows)} met, {len(missed)} missed, {sum(r.get('met') is None for r in rows)} without a target"
    print(summary)
    if args.out:
        body = head + ["```", text, summary.strip(), "```", "", "# Details (each script's stderr)", ""]
        body += [part.replace("\n", "\n    ") for part in log]
        args.out.write_text("\n".join(body) + "\n")


if __name__ == "__main__":
    main()
