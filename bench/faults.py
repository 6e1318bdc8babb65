"""Fault injection figures: reads, scan, set-id, set-baud and apply on a faulty simulated bus.

    python bench/faults.py                    # the full figures (about 15 minutes on 2 CPUs)
    python bench/faults.py --reads 1000 --trials 20 --runs 20     # a quick look
    python bench/faults.py --only reads --jobs 2

Every figure goes through the real stack (``connect`` -> ``Bus`` -> pyserial
``sim://BUSFILE?drop=P&corrupt=P&noise=P&silent=ID&seed=S``) with the default
retries, and is checked against the simulator's own memory; the checks and
their verdicts are in ``tests/fuzz/faultlab.py`` (``tests/fuzz/test_faults.py``
runs a few seconds of the same). Faults hit replies only (the simulator's
knobs): *drop* loses a reply, *corrupt* flips one byte after its length field,
*noise* puts 1-8 random bytes in front of it; "all" applies the three at once.
*silent* is a servo that never answers; *collision* is two servos sharing ID 1.
Replies are readable at once (``timing=immediate``) except in the rows marked
``timing=wire``, where they arrive when a real bus would deliver them.

Prints markdown tables and exits 1 when a wrong value, a crash, a servo
unaccounted for, or a scan that missed a servo without saying it was unsure
was seen.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import platform
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.fuzz import faultlab as lab  # noqa: E402
from tests.fuzz.helpers import code_state  # noqa: E402

RATES = (0.01, 0.05, 0.20)


def _knobs(kind: str, p: float) -> Dict[str, Any]:
    return {"drop": p, "corrupt": p, "noise": p} if kind == "all" else {kind: p}


def _label(knobs: Dict[str, Any]) -> str:
    return ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in knobs.items()) or "none"


def read_conditions() -> List[Tuple[str, str, Dict[str, Any], Tuple[int, ...]]]:
    out = []
    for p in RATES:
        for kind in ("drop", "corrupt", "noise", "all"):
            out.append((f"{kind} {p:.0%}", lab.THREE, _knobs(kind, p), (1, 2, 3)))
    for p in (0.05, 0.20):  # replies arrive when a real bus would deliver them: late ones are possible
        out.append((f"all {p:.0%}, timing=wire", lab.THREE, dict(_knobs("all", p), timing="wire"), (1, 2, 3)))
    out.append(("silent ID 2", lab.THREE, {"silent": 2}, (1, 2, 3)))
    out.append(("silent ID 2 + all 5%", lab.THREE, dict(_knobs("all", 0.05), silent=2), (1, 2, 3)))
    out.append(("collision on ID 1", lab.COLLISION, {}, (1, 2)))
    out.append(("collision on ID 1 + all 5%", lab.COLLISION, _knobs("all", 0.05), (1, 2)))
    return out


def _read_job(job: Tuple[str, str, Dict[str, Any], Tuple[int, ...], int, int]) -> Tuple[str, Dict[str, Any], lab.ReadTally, float]:
    name, text, knobs, ids, reads, seed = job
    tally, seconds = lab.timed(lab.read_trial, text, reads, seed, target_ids=ids, **knobs)
    return name, knobs, tally, seconds


def _scan_job(job: Tuple[str, str, Dict[str, Any], List[int], int, int]) -> Tuple[str, Dict[str, Any], lab.ScanTally, float, int]:
    name, text, knobs, ids, trials, seed = job
    tally, seconds = lab.timed(lab.scan_trials, text, trials, seed, ids, **knobs)
    return name, knobs, tally, seconds, len(ids)


def _change_job(job: Tuple[str, str, Dict[str, Any], int, int]) -> Tuple[str, str, Dict[str, Any], lab.ChangeTally, float]:
    op, name, knobs, runs, seed = job
    tally, seconds = lab.timed(lab.change_trials, op, runs, seed, **knobs)
    return op, name, knobs, tally, seconds


def _map(fn, jobs: List[Any], workers: int) -> List[Any]:
    if workers > 1:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            return pool.map(fn, jobs, chunksize=1)
    return [fn(job) for job in jobs]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reads", type=int, default=10_000, help="values read per fault condition (default 10,000)")
    parser.add_argument("--trials", type=int, default=200, help="scans per condition (default 200)")
    parser.add_argument("--scan-ids", default="0-20", help="IDs each scan looks for, as dxl scan --ids (default 0-20; 0-252 works, ~1.5 s a scan)")
    parser.add_argument("--runs", type=int, default=200, help="set-id / set-baud / apply runs per condition (default 200)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--only", choices=("reads", "scan", "changes"), action="append")
    args = parser.parse_args()
    sections = args.only or ["reads", "scan", "changes"]
    from dxlcli.ops.targets import parse_ids

    scan_ids = parse_ids(args.scan_ids)
    print(f"# bench/faults.py --reads {args.reads} --trials {args.trials} --scan-ids {args.scan_ids} --runs {args.runs} --seed {args.seed} --jobs {args.jobs}")
    print(f"# {platform.python_implementation()} {platform.python_version()} on {platform.machine()}, {os.cpu_count()} CPUs (nproc), {platform.platform()}")
    print(f"# code: {code_state()}")
    bad = 0
    totals = {"faults": 0, "reads": 0, "wrong": 0, "unaccounted": 0, "missed_silently": 0, "crashes": 0}
    began = time.perf_counter()
    if "reads" in sections:
        print("\n## Reads checked against the simulator (Bus.read 70%, Sync Read 20%, Fast Sync Read 10%)\n")
        print("| faults | values read | correct | errors (no value) | WRONG | crashes | faults injected / replies | error kinds | s |")
        print("|---|---:|---:|---:|---:|---:|---:|---|---:|")
        jobs = [(name, text, knobs, ids, args.reads, args.seed + i) for i, (name, text, knobs, ids) in enumerate(read_conditions())]
        for name, knobs, tally, seconds in _map(_read_job, jobs, args.jobs):
            kinds = ", ".join(f"{k} {v}" for k, v in sorted(tally.error_kinds.items())) or "-"
            print(f"| {name} | {tally.reads:,} | {tally.correct:,} | {tally.errors:,} | {tally.wrong} | {tally.crashes} | {tally.faults:,} / {tally.replies:,} | {kinds} | {seconds:.0f} |")
            totals["faults"] += tally.faults
            totals["reads"] += tally.reads
            totals["wrong"] += tally.wrong
            totals["crashes"] += tally.crashes
            for example in tally.wrong_examples:
                print(f"|   {example} |")
            bad += tally.wrong + tally.crashes
    if "scan" in sections:
        print(f"\n## Scan (dxl scan's rounds, 57600 and 1 Mbps, IDs {args.scan_ids}; servos 1-3 at 57600, 4 at 1 Mbps)\n")
        print("| faults | scans | found all | found all, said unsure | missed, said unsure | none found (exit 3) | MISSED SILENTLY | phantoms | crashes | faults injected | s |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        conditions = [(f"{kind} {p:.0%}", lab.SCAN_BENCH, _knobs(kind, p), scan_ids) for p in RATES for kind in ("drop", "corrupt", "noise", "all")]
        conditions += [(f"{kind} {p:.0%}, --rounds 2", lab.SCAN_BENCH, dict(_knobs(kind, p), min_rounds=2), scan_ids)
                       for p in (0.01, 0.05) for kind in ("drop", "all")]
        conditions.append(("silent ID 2 (not to be found)", lab.SCAN_BENCH, {"silent": 2}, scan_ids))
        conditions.append(("collision on ID 1 (must say unsure)", lab.COLLISION, {}, scan_ids))
        if args.scan_ids == "0-20":
            # IDs 0-20: a second round is the cheaper line test plan; IDs 0-100: one round and 459 test pings
            conditions += [(f"{kind} {p:.0%}, IDs 0-100", lab.SCAN_BENCH, _knobs(kind, p), list(range(101)))
                           for p in (0.01, 0.05) for kind in ("drop", "all")]
            conditions.append(("all 5%, IDs 0-252", lab.SCAN_BENCH, _knobs("all", 0.05), list(range(253))))
        jobs = [(name, text, knobs, ids, args.trials if len(ids) < 200 else max(1, args.trials // 10), args.seed + i) for i, (name, text, knobs, ids) in enumerate(conditions)]
        examples = []
        for name, knobs, tally, seconds, _ in _map(_scan_job, jobs, args.jobs):
            print(f"| {name} | {tally.trials} | {tally.found_all} | {tally.found_all_unsure} | {tally.missed_unsure} | {tally.found_none} | {tally.missed_silently} | {tally.phantoms} | {tally.crashes} | {tally.faults:,} | {seconds:.0f} |")
            totals["faults"] += tally.faults
            totals["missed_silently"] += tally.missed_silently
            totals["crashes"] += tally.crashes
            bad += tally.missed_silently + tally.phantoms + tally.crashes
            examples += tally.examples[:2]
        for example in examples:
            print(f"\n    {example}")
    if "changes" in sections:
        print("\n## set-id 1->7, set-baud 57600->1 Mbps, apply (3 servos to 1 Mbps + items) under faults\n")
        print("| operation | faults | outcomes | verified | untouched | reported where | UNACCOUNTED | wrong values | crashes | faults injected | s |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        conditions = [(f"all {p:.0%}", _knobs("all", p)) for p in RATES] + [(f"{k} 20%", _knobs(k, 0.2)) for k in ("drop", "corrupt", "noise")]
        jobs = [(op, name, knobs, args.runs, args.seed + i) for op in ("set_id", "set_baud", "apply") for i, (name, knobs) in enumerate(conditions)]
        examples = []
        for op, name, knobs, tally, seconds in _map(_change_job, jobs, args.jobs):
            unit = "servos" if op == "apply" else "runs"
            print(f"| {op.replace('_', '-')} | {name} | {tally.runs} {unit} | {tally.verified} | {tally.untouched} | {tally.reported} | {tally.unaccounted} | {tally.wrong_values} | {tally.crashes} | {tally.faults:,} | {seconds:.0f} |")
            totals["faults"] += tally.faults
            totals["unaccounted"] += tally.unaccounted
            totals["wrong"] += tally.wrong_values
            totals["crashes"] += tally.crashes
            bad += tally.unaccounted + tally.wrong_values + tally.crashes
            examples += [f"{op} {name}: {e}" for e in tally.examples[:2]]
        for example in examples:
            print(f"\n    {example}")
    print(
        f"\nTOTAL: faults injected {totals['faults']:,}; values read and checked {totals['reads']:,}; "
        f"wrong values {totals['wrong']}; crashes {totals['crashes']}; servos unaccounted for {totals['unaccounted']}; "
        f"scans that missed a servo silently {totals['missed_silently']}; {time.perf_counter() - began:.0f} s"
    )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
