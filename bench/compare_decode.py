"""Figure 8 before and after: bench_decode.py's stages on two checkouts, side by side in one run.

    git worktree add /tmp/before REV && pip install --no-deps -t /tmp/before-site /tmp/before
    python bench/compare_decode.py --before /tmp/before --before-site /tmp/before-site [--rounds 2] [--mb 1]
    python bench/compare_decode.py ... --instructions      # callgrind instruction counts too (slow: ~15 min)

Each stream (pairs, loop, mixed) is written once to a file; then, per
stream, a child process of each checkout (alternating, so that a change in
the machine's speed falls on both) times every stage with the C speed-ups
and in pure Python, best of 3 CPU-time runs; the best over ``--rounds``
rounds is kept. ``--before-site`` is where the older checkout's C speed-ups
were built (``pip install -t``): its build must match its own sources.
``--instructions`` also runs a few stages under ``valgrind --tool=callgrind``
on 50 kB and 250 kB of each stream and prints the instructions per byte of
the difference: repeatable whatever else the machine does. This script's
own checkout is "after"; both are timed by its bench_decode.py (the older
one's package loaded first), so the streams and stages are the same.
"""

from __future__ import annotations

import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Dict, List, Optional, Tuple

AFTER = Path(__file__).resolve().parents[1]
STREAMS = ("pairs", "loop", "mixed")
STAGES = [f"{stage}:{path}" for stage in ("parse", "summary", "full", "json", "text", "errors") for path in ("c", "python")]
INSTRUCTION_STAGES = [(s, st, p) for s in ("pairs", "loop")
                      for st, p in (("summary", "c"), ("summary", "python"), ("full", "c"), ("full", "python"), ("text", "c"))]
INSTRUCTION_STAGES += [("mixed", "summary", "c"), ("mixed", "full", "c")]
BUS_MB_S = 1.05

# one child: BENCH ROOT FILE STAGES [BYTES]: times BENCH/bench_decode.py's stages, on ROOT's dxlcli, on FILE
# (or runs one stage once on BYTES of it)
CHILD = r"""
import sys
bench, root, path, stages = sys.argv[1:5]
sys.path.insert(0, root)
import dxlcli.protocol.parser  # ROOT's package (and its speed-up) first: bench_decode's imports then find it loaded
sys.path.insert(0, bench)
import bench_decode as bd  # this checkout's stages and streams, whichever package they time
from dxlcli.ops.capture_io import relaxed_gc
data = open(path, "rb").read()
table = dict((name.split()[0].lower(), function) for name, function in bd.STAGES)
speedups = bd.SpeedUps()  # every C entry point ROOT's package has, switched together
for item in stages.split(","):
    stage, kind = item.split(":")
    speedups.use(kind == "c")
    table[stage](data[:30000])  # warm: imports, registry, caches
    if len(sys.argv) > 5:
        with relaxed_gc():
            table[stage](data[: int(sys.argv[5])])
        continue
    best = bd.timed(table[stage], data, 3)
    print(f"{item} {len(data) / best / 1e6:.3f} {bd.loop_ns():.1f}")
    speedups.use(True)
"""


def child(root: Path, site: Optional[str], path: str, stages: str, size: Optional[int] = None, wrap: List[str] = ()) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    if site:
        env["PYTHONPATH"] = site
    command = [*wrap, sys.executable, "-c", CHILD, str(AFTER / "bench"), str(root), path, stages] + ([str(size)] if size else [])
    # run from the root folder: `python -c` puts the working directory first on sys.path, and a checkout's
    # folder may hold its own in-place build of the speed-ups
    return subprocess.run(command, capture_output=True, text=True, env=env, timeout=3600, cwd="/")


def write_streams(folder: str, mb: float) -> Dict[str, str]:
    sys.path.insert(0, str(AFTER / "bench"))
    import bench_decode

    paths = {}
    for name in STREAMS:
        paths[name] = os.path.join(folder, f"{name}.bin")
        Path(paths[name]).write_bytes(bench_decode.STREAMS[name][1](int(mb * 1e6)))
    return paths


def timings(trees: Dict[str, Tuple[Path, Optional[str]]], paths: Dict[str, str], rounds: int) -> None:
    best: Dict[tuple, float] = collections.defaultdict(float)
    loops: Dict[str, List[float]] = collections.defaultdict(list)
    for round_number in range(rounds):
        for stream in STREAMS:
            order = list(trees.items()) if round_number % 2 == 0 else list(trees.items())[::-1]
            for tree, (root, site) in order:
                done = child(root, site, paths[stream], ",".join(STAGES))
                if done.returncode:
                    raise SystemExit(f"{tree} failed on {stream}: {done.stderr[-2000:]}")
                for line in done.stdout.splitlines():
                    item, rate, loop = line.split()
                    best[(stream, item, tree)] = max(best[(stream, item, tree)], float(rate))
                    loops[tree].append(float(loop))
    medians = {tree: sorted(values)[len(values) // 2] for tree, values in loops.items()}
    print(f"ns per empty loop iteration (median): {medians}; MB/s of CPU time, best of 3 x {rounds} rounds; x bus = over {BUS_MB_S} MB/s")
    print(f"{'stream':6} {'stage':15} {'before':>8} {'after':>8} {'x bus':>6} {'ratio':>6}")
    for stream in STREAMS:
        for item in STAGES:
            before, after = best[(stream, item, "before")], best[(stream, item, "after")]
            print(f"{stream:6} {item:15} {before:8.2f} {after:8.2f} {after / BUS_MB_S:6.1f} {after / before:6.2f}")


def instructions(trees: Dict[str, Tuple[Path, Optional[str]]], folder: str) -> None:
    os.makedirs(os.path.join(folder, "small"))
    small = write_streams(os.path.join(folder, "small"), 0.3)

    def run(job: tuple) -> Optional[int]:
        tree, stream, stage, kind, size = job
        root, site = trees[tree]
        out = os.path.join(folder, f"cg.{'.'.join(map(str, job))}")
        done = child(root, site, small[stream], f"{stage}:{kind}", size, ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"])
        found = re.search(r"Collected : (\d+)", done.stderr)
        return int(found.group(1)) if found else None

    jobs = [(tree, s, st, p, size) for tree in trees for s, st, p in INSTRUCTION_STAGES for size in (50_000, 250_000)]
    with ThreadPoolExecutor(2) as pool:
        counted = dict(zip(jobs, pool.map(run, jobs)))
    print("instructions per byte (callgrind; 250 kB minus 50 kB of each stream, so start-up cancels)")
    print(f"{'stream':6} {'stage':8} {'path':6} {'before':>8} {'after':>8} {'ratio':>6}")
    for s, st, p in INSTRUCTION_STAGES:
        per_byte = []
        for tree in ("before", "after"):
            low, high = counted[(tree, s, st, p, 50_000)], counted[(tree, s, st, p, 250_000)]
            per_byte.append((high - low) / 200_000 if low and high else float("nan"))
        print(f"{s:6} {st:8} {p:6} {per_byte[0]:8.0f} {per_byte[1]:8.0f} {per_byte[0] / per_byte[1]:6.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--before", required=True, type=Path, help="the older checkout")
    parser.add_argument("--before-site", help="where its C speed-ups were built (pip install --no-deps -t DIR CHECKOUT)")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--mb", type=float, default=1.0, help="size of each stream's file")
    parser.add_argument("--instructions", action="store_true", help="also count instructions with callgrind")
    args = parser.parse_args()
    trees = {"before": (args.before.resolve(), args.before_site), "after": (AFTER, None)}
    with tempfile.TemporaryDirectory() as folder:
        timings(trees, write_streams(folder, args.mb), args.rounds)
        if args.instructions:
            instructions(trees, folder)


if __name__ == "__main__":
    main()
