"""Simulator lateness: how late `dxl sim serve --timing wire` answers, against its own formula.

    python bench/bench_sim_lateness.py [--n 200] [--fresh 3] [--polling-client] [--no-load] [--json]

The server is ``python -m dxlcli sim serve BUS --timing wire`` in a
subprocess, the command a user runs, with one addition made from outside:
before the CLI starts, the child wraps ``PtyServer._flush_due`` to note, for
every write, how long after its reply was due it began (the server's own
lateness), and saves those figures when it exits. Nothing in dxlcli is
changed for this.

The client opens the pty like a U2D2 (raw mode, the rate set with
tcsetattr), writes one request with one ``os.write`` and waits in
``select()`` until the whole reply is in, as pyserial (so dxlcli and
dynamixel-python) does; ``--polling-client`` polls a non-blocking read
instead, as ROBOTIS' SDK does. The formula is the server's own
(docs/simulator.md, "Timing"): a reply is due

    T(len(request)) + start + T(len(reply))      T(n) = 10 n / baud

after the request is written, ``start`` being what ``SimBus.transact`` gives
for it; the offsets come from a SimBus loaded from the same bus file in this
process, so the model is never restated here. The client's lateness is the
time its last reply byte was read minus that: the server's lateness, plus
the kernel moving the bytes through the pty (a kworker), plus a sleeping
client's own wake-up (on a VM, an idle vCPU's: tens of us, sometimes ms).

Requests, at 57600 and 1 Mbps (two servos at each rate, Return Delay Time
250 = 500 us): ping, read of 4 bytes, Sync Read, Fast Sync Read and Bulk
Read of both servos, ``--n`` of each in turn, with a random 0-3 ms pause
between exchanges (so requests do not fall in step with the server's
timers).

- steady: median, p99 and max lateness on a server that has answered a few
  requests already, idle and then with one core kept busy by a spinning
  process this script starts and stops (``--no-load`` skips it); and the
  server's CPU time per exchange (from /proc), which its final busy-wait
  is part of;
- first reply: ``--fresh`` newly started servers for each request kind, the
  lateness of the very first reply each sends, the request written as soon
  as the server has printed its device (ROBOTIS' SDK gives up about 34 ms
  after its request).

Figures only, no asserts; the aim (docs/simulator.md) is a p99 under 0.5 ms
on an idle machine.
"""

from __future__ import annotations

import json
import os
import random
import select
import subprocess
import sys
import tempfile
import termios
import time
import tty
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

from bench_harness import ROOT, arguments, bus_file, emit, machine, median, note, row, stop_process

BUS = [
    {"id": 1, "model": "XM430-W350", "baud": 57600},
    {"id": 2, "model": "XL430-W250", "baud": 57600},
    {"id": 3, "model": "XM430-W350", "baud": 1000000},
    {"id": 4, "model": "XM430-W350", "baud": 1000000},
]
IDS = {57600: (1, 2), 1000000: (3, 4)}
SPEEDS = {57600: termios.B57600, 1000000: termios.B1000000}
REPLY_WAIT_S = 0.5  # a reply not in by then is counted missing
START_WAIT_S = 20.0
PAUSE_S = 0.003
AIM_MS = 0.5
KINDS = ("ping", "read", "sync read", "fast sync read", "bulk read")
POLLING = False  # --polling-client

# Run in the server's process before the CLI: note when each write starts against when it was due.
NOTING_SERVER = r"""
import atexit, json, sys, time
from dxlcli.sim import pty
log_path = sys.argv.pop(1)
late = []
flush = pty.PtyServer._flush_due
def noted(self):
    if self._pending:
        now = time.monotonic()
        if self._pending[0][0] <= now:
            late.append(now - self._pending[0][0])
    flush(self)
pty.PtyServer._flush_due = noted
def save():
    with open(log_path, "w") as handle:
        json.dump(late, handle)
atexit.register(save)
from dxlcli.cli import main
sys.argv[0] = "dxl"
main()
"""


class Server:
    """``dxl sim serve PATH ARGS`` (with NOTING_SERVER), used once it has printed its device."""

    def __init__(self, path: Path, *args: str, settle_s: float = 0.2) -> None:
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
        handle, self.log = tempfile.mkstemp(prefix="dxlbench-late-", suffix=".json")
        os.close(handle)
        self.process = subprocess.Popen([sys.executable, "-c", NOTING_SERVER, self.log, "sim", "serve", str(path), *args],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=str(path.parent))
        fd = self.process.stdout.fileno()
        line = self.process.stdout.readline().decode().strip() if select.select([fd], [], [], START_WAIT_S)[0] else ""
        if not line.startswith("/dev/"):
            self.close()
            raise RuntimeError(f"dxl sim serve did not start: {line!r}")
        self.device = line
        time.sleep(settle_s)

    def close(self) -> List[float]:
        """Stop the server; the lateness (s) of each of its writes."""
        stop_process(self.process)
        for stream in (self.process.stdout, self.process.stderr):
            stream.close()
        try:
            with open(self.log, encoding="ascii") as handle:
                return json.load(handle)
        except (OSError, ValueError):
            return []
        finally:
            os.unlink(self.log)


class Spinner:
    """One process spinning on a core for as long as the block runs (started and stopped here)."""

    def __enter__(self) -> "Spinner":
        self.process = subprocess.Popen([sys.executable, "-c", "while True: pass"])
        time.sleep(0.2)
        return self

    def __exit__(self, *exc: object) -> None:
        stop_process(self.process)


def request(kind: str, baud: int) -> bytes:
    from dxlcli.protocol import builders as b, encode

    a, c = IDS[baud]
    packet = {
        "ping": lambda: b.ping(a),
        "read": lambda: b.read(a, 132, 4),
        "sync read": lambda: b.sync_read(132, 4, [a, c]),
        "fast sync read": lambda: b.fast_sync_read(132, 4, [a, c]),
        "bulk read": lambda: b.bulk_read([(a, 132, 4), (c, 144, 2)]),
    }[kind]()
    return encode(packet)


def expected(path: Path, kind: str, baud: int) -> Tuple[bytes, int, float]:
    """The request, the reply bytes it gets and when its last byte is due (s after the write),
    from the simulator's own model (a SimBus of the same bus file, in this process)."""
    from dxlcli.sim.busfile import load_bus_file
    from dxlcli.protocol.rates import wire_time

    bus = load_bus_file(path)
    data = request(kind, baud)
    replies = bus.transact(data, baud)
    due = wire_time(len(data), baud) + max(start + wire_time(len(reply), baud) for start, reply in replies)
    return data, sum(len(reply) for _, reply in replies), due


def open_client(device: str, baud: int) -> int:
    fd = os.open(device, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    tty.setraw(fd)
    attrs = termios.tcgetattr(fd)
    attrs[4] = attrs[5] = SPEEDS[baud]
    termios.tcsetattr(fd, termios.TCSANOW, attrs)
    return fd


def exchange(fd: int, data: bytes, size: int) -> Optional[float]:
    """Seconds from the write to the last reply byte read; None when it did not come."""
    termios.tcflush(fd, termios.TCIFLUSH)
    got = 0
    start = time.perf_counter()
    os.write(fd, data)
    deadline = start + REPLY_WAIT_S
    while got < size:
        if not POLLING:
            left = deadline - time.perf_counter()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                return None
        elif time.perf_counter() > deadline:
            return None
        try:
            got += len(os.read(fd, 4096))
        except BlockingIOError:  # polling: nothing yet
            pass
    return time.perf_counter() - start


def cpu_s(pid: int) -> float:
    """User + system CPU seconds of process ``pid`` so far (Linux /proc)."""
    with open(f"/proc/{pid}/stat", encoding="ascii") as handle:
        fields = handle.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def percentile(values: Sequence[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(len(ordered) * q))]


def steady(server: Server, plans: Dict[Tuple[str, int], Tuple[bytes, int, float]], n: int,
           rng: random.Random) -> Tuple[List[float], int, float, float, int]:
    """Client lateness of every exchange (s), missing replies, server CPU s per exchange and
    per second of the run, warm-up writes."""
    late: List[float] = []
    missing = count = warm = 0
    cpu0, wall0 = cpu_s(server.process.pid), time.perf_counter()
    for baud in IDS:
        fd = open_client(server.device, baud)
        try:
            for kind in KINDS:  # not counted: the first replies are the other figure
                data, size, _ = plans[kind, baud]
                exchange(fd, data, size)
                warm += 1 + (kind in ("sync read", "bulk read"))
            for _ in range(n):
                for kind in KINDS:
                    data, size, due = plans[kind, baud]
                    took = exchange(fd, data, size)
                    count += 1
                    if took is None:
                        missing += 1
                    else:
                        late.append(took - due)
                    time.sleep(rng.uniform(0, PAUSE_S))
        finally:
            os.close(fd)
    cpu = cpu_s(server.process.pid) - cpu0
    return late, missing, cpu / max(1, count), cpu / (time.perf_counter() - wall0), warm


def first_replies(path: Path, plans, fresh: int) -> Tuple[List[float], int, List[str]]:
    """The client lateness of the first reply of ``fresh`` new servers per request kind, at 57600."""
    late: List[float] = []
    missing = 0
    lines = []
    for kind in KINDS:
        data, size, due = plans[kind, 57600]
        mine = []
        for _ in range(fresh):
            server = Server(path, "--timing", "wire", settle_s=0.0)
            try:
                fd = open_client(server.device, 57600)
                try:
                    took = exchange(fd, data, size)
                finally:
                    os.close(fd)
            finally:
                server.close()
            if took is None:
                missing += 1
            else:
                mine.append(took - due)
        late += mine
        shown = ", ".join(f"{x * 1e3:.2f}" for x in mine)
        lines.append(f"  first {kind} (due {due * 1e3:.2f} ms): late by {shown} ms; {fresh - len(mine)} of {fresh} missing")
    return late, missing, lines


def figures(label: str, late: List[float], aim: bool) -> Tuple[List[dict], str]:
    """Rows for median, p99 and max of ``late`` (s), each against the 0.5 ms aim; one summary line."""
    if not late:
        return [row("lateness", f"{label}: no reply came", float("nan"), None, "ms")], f"{label}: no reply"
    p50, p99, top = median(late) * 1e3, percentile(late, 0.99) * 1e3, max(late) * 1e3
    rows = [
        row("lateness", f"{label}: median", p50, AIM_MS, "ms", baseline_name="aim"),
        row("lateness", f"{label}: p99", p99, AIM_MS, "ms", 1.0 if aim else None, baseline_name="aim"),
        row("lateness", f"{label}: max", top, AIM_MS, "ms", baseline_name="aim"),
    ]
    return rows, f"{label}: {len(late)} replies, late by median {p50:.3f} / p99 {p99:.3f} / max {top:.3f} ms (min {min(late) * 1e3:.3f})"


def main() -> None:
    global POLLING
    parser = arguments(__doc__)
    parser.add_argument("--n", type=int, default=200, help="exchanges of each request kind at each rate")
    parser.add_argument("--fresh", type=int, default=3, help="new servers per request kind for the first-reply figure")
    parser.add_argument("--no-load", action="store_true", help="skip the run with a core kept busy")
    parser.add_argument("--polling-client", action="store_true", help="poll for replies (as the SDK) instead of select()")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    POLLING = args.polling_client
    rng = random.Random(args.seed)
    path = bus_file(BUS)
    plans = {(kind, baud): expected(path, kind, baud) for kind in KINDS for baud in IDS}
    rows: List[dict] = []
    details = [f"machine: {machine()}", "client: " + ("polling, as ROBOTIS' SDK" if POLLING else "sleeping in select(), as pyserial")]
    details += [f"  {kind} @ {baud}: {len(plans[kind, baud][0])}-byte request, {plans[kind, baud][1]} reply bytes, "
                f"due {plans[kind, baud][2] * 1e3:.3f} ms" for baud in IDS for kind in KINDS]
    total = args.n * len(KINDS) * len(IDS)
    for label, load in [("idle", None)] + ([] if args.no_load else [("one core busy", Spinner)]):
        note(f"steady, {label}: {total} exchanges")
        server = Server(path, "--timing", "wire")
        try:
            if load is None:
                late, missing, cpu, share, warm = steady(server, plans, args.n, rng)
            else:
                with load():
                    late, missing, cpu, share, warm = steady(server, plans, args.n, rng)
        finally:
            writes = server.close()[warm:]
        idle = load is None
        more, line = figures(f"{label}, server (write vs due)", writes, idle)
        rows += more
        details.append(line)
        more, line = figures(f"{label}, client (last byte read vs due)", late, False)
        rows += more
        rows.append(row("lateness", f"{label}: server CPU per exchange", cpu * 1e6, None, "us",
                        note=f"{share * 100:.0f} % of a core over the run"))
        details.append(line + f"; {missing} of {total} missing; server CPU {cpu * 1e6:.0f} us per exchange, "
                              f"{share * 100:.0f} % of a core")
    if args.fresh:
        note(f"first replies: {args.fresh} fresh servers x {len(KINDS)} request kinds")
        late, missing, lines = first_replies(path, plans, args.fresh)
        more, line = figures("fresh server, first reply (client)", late, False)
        rows += more
        details += [line + f"; {missing} of {args.fresh * len(KINDS)} missing"] + lines
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
