"""Figure 4: a full scan (IDs 0..252, the SDK's 7 rates, 3 servos) on the wire-timed simulator.

    python bench/bench_scan.py [--repeats 3] [--quick-repeats 5] [--json]

The bus is the built-in bench (ID 1 and 2 at 57600, ID 3 at 1 Mbps) behind
``sim://?timing=wire&stagger=MODEL``, in this process for both clients:

- dxlcli: the real command, ``dxl --port URL scan --baud 9600,...,4M --json``
  through click's CliRunner (parsing, connect, scan_bus, rendering).
- SDK:    the best scan it offers (as lerobot does): per rate,
  ``setBaudRate`` (done on the attached sim:// serial object, see
  bench_harness.attach_sdk) then ``broadcastPing``. Its wait per rate is
  fixed (14 x 252 bytes + 3 ms x 252 + 16 ms), so any stagger gives the same time.

Rows: the default scan under the slowest stagger (``3ms``, ROBOTIS' own
budget) vs the SDK (target <= 0.9x); ``--ids 1-20`` (<= 0.15x); ``--fast``
under ``back-to-back`` (<= 0.3x); that the default scan finds all 3 servos
under every stagger model; and dxlcli's overhead above the waiting it
declares necessary, sum over rates of broadcast_window(max ID, rate,
latency) + the ping's wire time, plus the line test's plan (see
declared_s), vs the wall time measured (<= 10%).
"""

from __future__ import annotations

import json
import time
from typing import Any, Dict, List, Set, Tuple

from bench_harness import SDK_RATES, arguments, attach_sdk, emit, machine, median, note, row, sdk, set_sdk_baud, sim_serial

EXPECTED = {(1, 57600), (2, 57600), (3, 1000000)}
STAGGERS = ["back-to-back", "slot", "3ms"]
BAUDS = "9600,57600,115200,1M,2M,3M,4M"


def runner():
    from click.testing import CliRunner

    try:
        return CliRunner(mix_stderr=False)  # click 8.1
    except TypeError:
        return CliRunner()


def dxl_scan(stagger: str, *extra: str) -> Tuple[float, Set[Tuple[int, int]]]:
    """Wall seconds of one `dxl scan` and the (ID, baud) pairs it found."""
    from dxlcli.cli import cli

    url = f"sim://?timing=wire&stagger={stagger}"
    start = time.perf_counter()
    result = runner().invoke(cli, ["--port", url, "--quiet", "scan", "--baud", BAUDS, "--json", *extra], catch_exceptions=False)
    took = time.perf_counter() - start
    if result.exit_code not in (0, 3):
        raise RuntimeError(f"dxl scan exited {result.exit_code}: {result.output}")
    found = {(f["id"], f["baud"]) for f in json.loads(result.stdout or "[]")}
    return took, found


def sdk_scan(stagger: str) -> Tuple[float, Set[Tuple[int, int]]]:
    ser = sim_serial(f"sim://?timing=wire&stagger={stagger}", SDK_RATES[0])
    port = attach_sdk(ser, SDK_RATES[0])
    packets = sdk().PacketHandler(2.0)
    found: Set[Tuple[int, int]] = set()
    start = time.perf_counter()
    for baud in SDK_RATES:
        set_sdk_baud(port, baud)
        replies, _ = packets.broadcastPing(port)
        found |= {(servo_id, baud) for servo_id in replies}
    took = time.perf_counter() - start
    ser.close()
    return took, found


def declared_s(max_id: int) -> float:
    """What dxlcli says a scan must wait: each rate's broadcast window and the ping's own wire time, plus
    what its line test plan costs for servos at these rates (test pings, or a second round and fewer pings)."""
    from dxlcli.protocol.rates import wire_time
    from dxlcli.ops.scan import broadcast_window, line_test_plan

    latency = 0.0  # sim:// without latency= declares none
    windows = sum(broadcast_window(max_id, baud, latency) + wire_time(10, baud) for baud in SDK_RATES)
    plan = line_test_plan(sorted({b for _, b in EXPECTED}), SDK_RATES, max_id, latency, rounds_done=1, rounds_allowed=3,
                          servos=len(EXPECTED) + 1)  # as scan_bus counts them: the servos found, and one more
    return windows + plan.cost_s


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--repeats", type=int, default=3, help="full scans per client (about 9-10 s each)")
    parser.add_argument("--quick-repeats", type=int, default=5, help="runs of --ids 1-20 and --fast")
    args = parser.parse_args()
    rows: List[Dict[str, Any]] = []
    details = [f"machine: {machine()}"]

    sdk_runs = []
    for _ in range(args.repeats):
        took, found = sdk_scan("3ms")
        sdk_runs.append(took)
        assert found == EXPECTED, f"the SDK found {sorted(found)}"
    ref = median(sdk_runs)
    note(f"fig 4: SDK scans {[round(x, 3) for x in sdk_runs]} s")

    found_all = {}
    default_runs: Dict[str, List[float]] = {s: [] for s in STAGGERS}
    for stagger in STAGGERS:
        for _ in range(args.repeats if stagger == "3ms" else 1):
            took, found = dxl_scan(stagger)
            default_runs[stagger].append(took)
            found_all[stagger] = found_all.get(stagger, True) and found == EXPECTED
            if found != EXPECTED:
                details.append(f"default scan under {stagger} found {sorted(found)}")
    note(f"fig 4: dxl scan (default) {default_runs}")
    wall = median(default_runs["3ms"])
    rows.append(row("4", "full scan, default, stagger 3ms (s)", wall, ref, "s", 0.9))

    few = [dxl_scan("3ms", "--ids", "1-20")[0] for _ in range(args.quick_repeats)]
    rows.append(row("4", "scan --ids 1-20, stagger 3ms (s)", median(few), ref, "s", 0.15))

    fast, fast_found = [], set()
    for _ in range(args.quick_repeats):
        took, fast_found = dxl_scan("back-to-back", "--fast")
        fast.append(took)
    rows.append(row("4", "scan --fast, stagger back-to-back (s)", median(fast), ref, "s", 0.3,
                    note=f"found {len(fast_found)}/3 under back-to-back"))
    for stagger in STAGGERS:
        _, found = dxl_scan(stagger, "--fast")
        details.append(f"--fast under {stagger}: found {sorted(found)} (it assumes replies back to back)")

    ok = sum(found_all.values())
    rows.append(row("4", "default scan found all 3 under each stagger model", ok, len(STAGGERS), "models", 1.0,
                    higher_is_better=True, baseline_name="models"))

    for label, runs, max_id in (("default", default_runs["3ms"], 252), ("--ids 1-20", few, 20)):
        declared = declared_s(max_id)
        overhead = median(runs) / declared - 1
        rows.append(row("4", f"overhead above declared waiting, {label}", overhead * 100, None, "%", None,
                        note=f"declared {declared:.3f} s, measured {median(runs):.3f} s",
                        target_text="<= 10%", met=overhead <= 0.10))
    details.append(f"SDK per run: {[round(x, 3) for x in sdk_runs]} s; dxlcli default per stagger: "
                   f"{ {k: [round(x, 3) for x in v] for k, v in default_runs.items()} }")
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
