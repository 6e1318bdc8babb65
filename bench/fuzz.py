"""Fuzz the wire-byte parser, the hex reader and the YAML loaders with a million inputs each.

    python bench/fuzz.py                          # every target, 1,000,000 inputs each
    python bench/fuzz.py --target parser --count 200000 --jobs 2
    python bench/fuzz.py --target plan --replay 4711   # show input 4711 and what it does

Targets and their contracts are in ``tests/fuzz/contracts.py``, the inputs
in ``tests/fuzz/generators.py`` (the short hypothesis runs in ``tests/fuzz``
use the same ones). Input ``i`` of a run with ``--seed S`` is generated from
``Random((S << 32) ^ i)`` alone, so any input can be replayed by its number.
Each input runs under a time limit (``--limit-s``, a SIGALRM timer): one that
runs past it is a hang. Prints, per target: inputs, accepted, rejected with
the allowed error, crashes and contract violations (grouped by signature, with
the first input number and whether the bug is already reported), hangs, and
the slowest input. Exits 1 when a crash, violation or hang is not a known bug.
Atheris is not needed; ``--atheris TARGET`` runs a coverage-guided pass
instead when it is installed (``pip install atheris``).
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import platform
import random
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.fuzz import contracts, generators  # noqa: E402
from tests.fuzz.helpers import code_state  # noqa: E402

FILE_TARGETS = ("plan", "bus_file", "dump")
CHECKS = {
    "parser": contracts.check_parser,
    "fast_split": contracts.check_fast_split,
    "hex": contracts.check_hex,
    "capture": contracts.check_capture,
    "plan": contracts.check_plan_file,
    "bus_file": contracts.check_bus_file,
    "dump": contracts.check_dump_file,
}


def _arguments(target: str, rng: random.Random, path: Path) -> Tuple[Any, ...]:
    args = generators.inputs(target, rng)
    if target in FILE_TARGETS:
        contracts.write_file(path, args[0])
        return (path,)
    return args


def _worker(job: Tuple[str, int, int, int, float]) -> Dict[str, Any]:
    """Run inputs ``start..stop`` of ``target``; return the tallies."""
    target, seed, start, stop, limit_s = job
    check = CHECKS[target]
    rng = random.Random()
    folder = Path(tempfile.mkdtemp(prefix="dxl-fuzz-"))
    path = folder / {"plan": "plan.yaml", "bus_file": "bus.yaml", "dump": "dump.yaml"}.get(target, "input")
    tally: Dict[str, Any] = {"inputs": 0, "ok": 0, "rejected": 0, "bugs": {}, "slowest": (0.0, None), "seconds": 0.0}
    began = time.perf_counter()
    try:
        for index in range(start, stop):
            rng.seed((seed << 32) ^ index)
            args = _arguments(target, rng, path)
            outcome = contracts.run_one(target, check, *args, limit_s=limit_s)
            tally["inputs"] += 1
            if outcome.seconds > tally["slowest"][0]:
                tally["slowest"] = (outcome.seconds, index)
            if outcome.kind in ("ok", "rejected"):
                tally[outcome.kind] += 1
                continue
            key = (outcome.kind, outcome.signature)
            entry = tally["bugs"].setdefault(key, {"count": 0, "first": index, "message": outcome.message, "known": outcome.known})
            entry["count"] += 1
            if index < entry["first"]:
                entry["first"], entry["message"] = index, outcome.message
    finally:
        for child in folder.iterdir():
            child.unlink()
        folder.rmdir()
    tally["seconds"] = time.perf_counter() - began
    return tally


def _merge(parts: List[Dict[str, Any]]) -> Dict[str, Any]:
    total: Dict[str, Any] = {"inputs": 0, "ok": 0, "rejected": 0, "bugs": {}, "slowest": (0.0, None), "cpu_seconds": 0.0}
    for part in parts:
        for name in ("inputs", "ok", "rejected"):
            total[name] += part[name]
        total["cpu_seconds"] += part["seconds"]
        if part["slowest"][0] > total["slowest"][0]:
            total["slowest"] = part["slowest"]
        for key, entry in part["bugs"].items():
            mine = total["bugs"].setdefault(key, dict(entry, count=0))
            mine["count"] += entry["count"]
            if entry["first"] < mine["first"]:
                mine["first"], mine["message"] = entry["first"], entry["message"]
    return total


def fuzz(target: str, count: int, seed: int, jobs: int, limit_s: float) -> Dict[str, Any]:
    """``count`` inputs of ``target`` over ``jobs`` processes; merged tallies plus wall time."""
    step = max(1, min(20000, count // (jobs * 4) or 1))
    work = [(target, seed, start, min(count, start + step), limit_s) for start in range(0, count, step)]
    began = time.perf_counter()
    if jobs > 1:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            parts = pool.map(_worker, work, chunksize=1)
    else:
        parts = [_worker(job) for job in work]
    total = _merge(parts)
    total["wall_seconds"] = time.perf_counter() - began
    return total


def report(target: str, total: Dict[str, Any], seed: int) -> Tuple[str, bool]:
    """Lines for one target, and whether it found anything not already reported."""
    lines = []
    crashes = sum(e["count"] for (kind, _), e in total["bugs"].items() if kind == "crash")
    violations = sum(e["count"] for (kind, _), e in total["bugs"].items() if kind == "violation")
    hangs = sum(e["count"] for (kind, _), e in total["bugs"].items() if kind == "hang")
    slow_s, slow_i = total["slowest"]
    lines.append(
        f"{target}: {total['inputs']:,} inputs in {total['wall_seconds']:.0f} s "
        f"({total['inputs'] / max(total['wall_seconds'], 1e-9):,.0f}/s): accepted {total['ok']:,}, "
        f"rejected with the allowed error {total['rejected']:,}, crashes {crashes:,}, "
        f"contract violations {violations:,}, hangs {hangs:,}; slowest input {slow_s * 1000:.1f} ms (#{slow_i})"
    )
    new = False
    for (kind, signature), entry in sorted(total["bugs"].items(), key=lambda kv: -kv[1]["count"]):
        known = f"known bug {entry['known']}" if entry["known"] else "NEW"
        new = new or not entry["known"]
        lines.append(f"    {kind} x{entry['count']:,} [{known}] {signature}: first #{entry['first']} (replay: --target {target} --seed {seed} --replay {entry['first']}): {entry['message'][:160]}")
    return "\n".join(lines), new


def replay(target: str, seed: int, index: int, limit_s: float) -> None:
    """Show input ``index`` and run it with the full traceback."""
    import traceback

    rng = random.Random()
    rng.seed((seed << 32) ^ index)
    folder = Path(tempfile.mkdtemp(prefix="dxl-fuzz-"))
    path = folder / {"plan": "plan.yaml", "bus_file": "bus.yaml", "dump": "dump.yaml"}.get(target, "input")
    args = _arguments(target, rng, path)
    shown = path.read_bytes() if target in FILE_TARGETS else args
    print(f"input #{index} of {target} (seed {seed}): {shown!r}"[:4000])
    started = time.perf_counter()
    try:
        with contracts.time_limit(limit_s):
            print("result:", CHECKS[target](*args))
    except BaseException:
        traceback.print_exc()
    print(f"{(time.perf_counter() - started) * 1000:.1f} ms")


def run_atheris(target: str, runs: int) -> None:
    """Coverage-guided fuzzing of one target with atheris (libFuzzer), same contracts."""
    import atheris

    folder = Path(tempfile.mkdtemp(prefix="dxl-atheris-"))
    path = folder / "input.yaml"

    def one(data: bytes) -> None:
        fdp = atheris.FuzzedDataProvider(data)
        if target == "parser":
            stream = fdp.ConsumeBytes(fdp.ConsumeIntInRange(0, 4096))
            cuts = [fdp.ConsumeIntInRange(0, len(stream)) for _ in range(fdp.ConsumeIntInRange(0, 4))]
            outcome = contracts.run_one(target, contracts.check_parser, stream, cuts, fdp.PickValueInList([65535, 4096, 10]), limit_s=None)
        elif target == "fast_split":
            outcome = contracts.run_one(target, contracts.check_fast_split, fdp.ConsumeBytes(512), None, limit_s=None)
        elif target == "hex":
            outcome = contracts.run_one(target, contracts.check_hex, fdp.ConsumeUnicodeNoSurrogates(1024), limit_s=None)
        elif target == "capture":
            fmt = fdp.PickValueInList(["auto", "bin", "hex", "xxd", "hexdump", "csv"])
            outcome = contracts.run_one(target, contracts.check_capture, fdp.ConsumeBytes(1 << 14), fmt, limit_s=None)
        else:
            contracts.write_file(path, fdp.ConsumeBytes(1 << 14))
            outcome = contracts.run_one(target, CHECKS[target], path, limit_s=None)
        if outcome.kind not in ("ok", "rejected") and not outcome.known:
            raise RuntimeError(f"{outcome.kind} {outcome.signature}: {outcome.message}")

    import dxlcli.capture.detect, dxlcli.capture.pairing, dxlcli.ops.plan, dxlcli.ops.restore, dxlcli.sim.busfile, dxlcli.sim.world  # noqa: F401,E401

    atheris.instrument_all()  # coverage feedback from every loaded module, dxlcli included
    # libFuzzer's own -timeout guards hangs here (it owns SIGALRM, so run_one gets no limit)
    atheris.Setup([sys.argv[0], f"-runs={runs}", "-timeout=2", "-rss_limit_mb=4096"], one)
    atheris.Fuzz()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--target", action="append", choices=sorted(CHECKS), help="target to fuzz (repeat; default: all)")
    parser.add_argument("--count", type=int, default=1_000_000, help="inputs per target (default 1,000,000)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (default: every CPU)")
    parser.add_argument("--limit-s", type=float, default=2.0, help="per-input time limit; past it the input counts as a hang")
    parser.add_argument("--replay", type=int, metavar="N", help="show input N of the (single) --target and run it")
    parser.add_argument("--atheris", metavar="TARGET", choices=sorted(CHECKS), help="coverage-guided run of one target instead (needs atheris)")
    parser.add_argument("--runs", type=int, default=100_000, help="--atheris: inputs to run")
    args = parser.parse_args()
    if args.atheris:
        run_atheris(args.atheris, args.runs)
        return 0
    targets = args.target or list(CHECKS)
    if args.replay is not None:
        replay(targets[0], args.seed, args.replay, args.limit_s)
        return 0
    print(f"# bench/fuzz.py --count {args.count} --seed {args.seed} --jobs {args.jobs} --limit-s {args.limit_s}")
    print(f"# {platform.python_implementation()} {platform.python_version()} on {platform.machine()}, {os.cpu_count()} CPUs (nproc), {platform.platform()}")
    print(f"# code: {code_state()}")
    any_new = False
    for target in targets:
        total = fuzz(target, args.count, args.seed, args.jobs, args.limit_s)
        text, new = report(target, total, args.seed)
        any_new = any_new or new
        print(text, flush=True)
    return 1 if any_new else 0


if __name__ == "__main__":
    sys.exit(main())
