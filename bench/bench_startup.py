"""Figure 7: start-up of `dxl --version` and `dxl --help`, and TAB completion of an item name.

    python bench/bench_startup.py [--repeats 11] [--json]

Each command is a fresh process, ``python <bin>/dxl ARGS`` (the installed
console script run by this interpreter, not through a shell shim; ``python
-m dxlcli`` when no script is installed), timed from spawn to exit; the
commands alternate and each figure is the median of ``--repeats`` runs.
Baselines: ``python -c "import click"`` (the issue's) and ``python -c pass``
(what this interpreter costs before any import: on the reference machine
a sandbox ``.pth`` makes it slow). Completion is bash's protocol,
``_DXL_COMPLETE=bash_complete COMP_WORDS="dxl read 1 Goal" COMP_CWORD=3``.

Bytecode: the child processes get ``PYTHONPYCACHEPREFIX`` (a temporary
folder) and no ``PYTHONDONTWRITEBYTECODE``, so after the warm-up run every
module, dxlcli's and click's alike, loads from a cached .pyc, as after a
normal ``pip install``. The sandbox this was written in sets
PYTHONDONTWRITEBYTECODE=1, which makes every start compile dxlcli (an
editable install has no .pyc) but not click (compiled at install): the
``--as-is`` rows show that too.

Targets: --version and --help at most 1.5x ``import click``; completion
under 150 ms (reported both whole and minus ``python -c pass``).
"""

from __future__ import annotations

import os
import subprocess
import tempfile
import sys
import time
from pathlib import Path
from typing import Dict, List

from bench_harness import ROOT, arguments, emit, machine, median, note, row


def dxl_command() -> List[str]:
    script = Path(sys.executable).parent / "dxl"
    if script.is_file():
        return [sys.executable, str(script)]
    return [sys.executable, "-m", "dxlcli"]


def spawn_s(argv: List[str], env: Dict[str, str]) -> float:
    start = time.perf_counter()
    done = subprocess.run(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=str(ROOT))
    took = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{argv} exited {done.returncode}: {done.stderr.decode()[-500:]}")
    return took


def import_profile(argv: List[str], env: Dict[str, str]) -> List[str]:
    """The largest cumulative imports of one run (python -X importtime)."""
    done = subprocess.run([argv[0], "-X", "importtime", *argv[1:]], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=str(ROOT))
    lines = []
    for line in done.stderr.decode().splitlines():
        if line.startswith("import time:") and "|" in line:
            _, cumulative, name = line[len("import time:"):].split("|")
            if cumulative.strip().isdigit():
                lines.append((int(cumulative), name.rstrip()))
    lines.sort(reverse=True)
    return [f"    {us / 1000:7.1f} ms {name}" for us, name in lines[:8]]


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--repeats", type=int, default=11)
    args = parser.parse_args()
    dxl = dxl_command()
    rows, details = measure(dxl, cached_env(), args.repeats, "")
    if os.environ.get("PYTHONDONTWRITEBYTECODE"):
        more, _ = measure(dxl, dict(os.environ), args.repeats, " (as-is: PYTHONDONTWRITEBYTECODE=1)")
        rows += [r for r in more if r["what"].startswith(("dxl", "TAB completion of"))]
    emit(rows, args.json, details)


def cached_env() -> Dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="dxlbench-pycache-")
    return env


def measure(dxl: List[str], env: Dict[str, str], repeats: int, label: str):
    complete_env = dict(env, _DXL_COMPLETE="bash_complete", COMP_WORDS="dxl read 1 Goal", COMP_CWORD="3")
    out = subprocess.run(dxl, env=complete_env, stdout=subprocess.PIPE, cwd=str(ROOT)).stdout.decode()
    assert "Goal Position" in out, out
    cases = {
        "pass": ([sys.executable, "-c", "pass"], env),
        "click": ([sys.executable, "-c", "import click"], env),
        "version": (dxl + ["--version"], env),
        "help": (dxl + ["--help"], env),
        "complete": (dxl, complete_env),
    }
    for argv, case_env in cases.values():  # warm the page cache and .pyc files
        spawn_s(argv, case_env)
    runs: Dict[str, List[float]] = {name: [] for name in cases}
    for _ in range(repeats):
        for name, (argv, case_env) in cases.items():
            runs[name].append(spawn_s(argv, case_env))
    t = {name: median(v) * 1e3 for name, v in runs.items()}
    note(f"fig 7{label} runs (ms): " + ", ".join(f"{k} {[round(x * 1e3) for x in v]}" for k, v in runs.items()))
    rows = [
        row("7", "dxl --version" + label, t["version"], t["click"], "ms", 1.5, baseline_name='python -c "import click"'),
        row("7", "dxl --help" + label, t["help"], t["click"], "ms", 1.5, baseline_name='python -c "import click"'),
        row("7", "TAB completion of an item name" + label, t["complete"], 150.0, "ms", 1.0, baseline_name="150 ms budget"),
        row("7", "TAB completion minus python -c pass" + label, t["complete"] - t["pass"], 150.0, "ms", 1.0, baseline_name="150 ms budget"),
        row("7", "python -c pass (this interpreter's floor)" + label, t["pass"], None, "ms"),
    ]
    details = [f"machine: {machine()}", f"dxl runs as: {' '.join(dxl)}",
               f"dxl --version minus python -c pass: {t['version'] - t['pass']:.1f} ms; "
               f"import click minus pass: {t['click'] - t['pass']:.1f} ms",
               "largest imports of `dxl --version` (python -X importtime, cumulative):"] + import_profile(dxl + ["--version"], env)
    details += ["largest imports of the completion:"] + import_profile(dxl, complete_env)
    return rows, details


if __name__ == "__main__":
    main()
