"""Figures 2 and 3: ping over `dxl sim serve` (a pty), dxlcli vs the SDK driven the same way.

    python bench/bench_pty.py [--rounds 5] [--block 40] [--json]

The server is a subprocess, ``python -m dxlcli sim serve BUS --timing wire``
(and once ``--timing immediate``), exactly as tests/sim/test_sdk_interop.py
starts it; both clients open its device path like a U2D2:

- dxlcli: ``dxlcli.ops.connect.connect(device, baud)`` then ``bus.ping(id)``.
  The adapter latency rule gives a pty 0 ms (there is no USB adapter).
- SDK:    ``PortHandler(device)``, ``openPort()``, ``setBaudRate(baud)``,
  ``PacketHandler(2.0).ping(port, id)``; its LATENCY_TIMER stays 16 ms.

Each ping is timed alone (wall: perf_counter; CPU: process_time of this
process, so the server's work is not counted); the clients alternate in
blocks of ``--block`` pings for ``--rounds`` rounds, with a 50 ms pause
between blocks so that a late reply cannot spill into the other client's
block; figures are medians. A ping that returns sooner than the wire
allows (request + return delay + reply) was answered by an earlier
request's late reply (see the pty lateness below; after a retry dxlcli can
stay one reply behind until the line goes quiet): such pings are counted
and left out of the round-trip medians.

Figure 2: round trip to ID 1 (wire timing at 57600 and 1 Mbps, and
immediate timing at 57600). Targets: wall <= 1.0x, CPU <= 0.3x.
Figure 3: ping of absent ID 7 until "no reply": one attempt (what the SDK
does) and dxlcli's default (2 retries). Target <= 0.2x. Then the other side
of it, "never missing a servo that answers within its return delay": servos
whose Return Delay Time is the maximum (254 = 508 us) must answer every
single-attempt ping. That rule is checked on ``sim://?timing=wire`` in this
process (replies readable exactly when the timing model says, with and
without a 1 ms / 16 ms adapter latency), where the only lateness is the
client's own; on the pty the server and the kernel's pty worker add their
own delivery lateness, which is measured and reported (p50, p99, max) and
against which dxlcli's default retries are counted.

Real U2D2 (not measured): dxlcli's window adds the adapter's latency
timer (1 ms or 16 ms) to every attempt; the SDK's fixed 2 x 16 + 2 ms does
not change. Those computed figures are printed with the table.
"""

from __future__ import annotations

import time
from typing import Callable, List, Tuple

from bench_harness import Served, arguments, bus_file, emit, machine, median, note, row, sdk

BUS = [
    {"id": 1, "model": "XM430-W350", "baud": 57600},
    {"id": 2, "model": "XL430-W250", "baud": 57600},
    {"id": 3, "model": "XM430-W350", "baud": 1000000},
    {"id": 4, "model": "XM430-W350", "baud": 57600, "values": {"Return Delay Time": 254}},
    {"id": 5, "model": "XM430-W350", "baud": 1000000, "values": {"Return Delay Time": 254}},
    {"id": 6, "model": "XM430-W350", "baud": 9600, "values": {"Return Delay Time": 254}},
]
PRESENT = {57600: 1, 1000000: 3}
ABSENT = 7
PAUSE_S = 0.05
SLOW = {9600: 6, 57600: 4, 1000000: 5}  # Return Delay Time 254


def timed(call: Callable[[], object], n: int) -> Tuple[List[float], List[float]]:
    """Wall and CPU seconds of each of ``n`` calls; a call that returns False failed: its wall is nan."""
    walls, cpus = [], []
    for _ in range(n):
        w, c = time.perf_counter(), time.process_time()
        ok = call()
        cpus.append(time.process_time() - c)
        walls.append(time.perf_counter() - w if ok is not False else float("nan"))
    return walls, cpus


def dxl_block(device: str, baud: int, make: Callable, n: int) -> Tuple[List[float], List[float]]:
    from dxlcli.ops.connect import connect

    bus = connect(device, baud)
    try:
        call = make(bus)
        call()  # first use: a fresh port
        return timed(call, n)
    finally:
        bus.close()


def sdk_block(device: str, baud: int, make: Callable, n: int) -> Tuple[List[float], List[float]]:
    port = sdk().PortHandler(device)
    assert port.openPort() and port.setBaudRate(baud)
    try:
        call = make(sdk().PacketHandler(2.0), port)
        call()
        return timed(call, n)
    finally:
        port.closePort()


def compare(device: str, baud: int, dxl_make, sdk_make, rounds: int, block: int, floor_s: float = 0.0):
    """Medians of wall and CPU per call for both clients; ``floor_s``: the physical minimum
    of a round trip, below which a call must have taken an earlier request's late reply."""
    dxl_w, dxl_c, ref_w, ref_c = [], [], [], []
    for _ in range(rounds):
        w, c = dxl_block(device, baud, dxl_make, block)
        dxl_w += w
        dxl_c += c
        time.sleep(PAUSE_S)
        w, c = sdk_block(device, baud, sdk_make, block)
        ref_w += w
        ref_c += c
        time.sleep(PAUSE_S)
    early = (sum(w < floor_s for w in dxl_w), sum(w < floor_s for w in ref_w), len(dxl_w),
             sum(w != w for w in dxl_w), sum(w != w for w in ref_w))
    # a call answered by an earlier request's late reply measured no round trip, a failed one
    # none: both are counted (``early``) and left out
    dxl_w, dxl_c = _plausible(dxl_w, dxl_c, floor_s)
    ref_w, ref_c = _plausible(ref_w, ref_c, floor_s)
    return median(dxl_w), median(dxl_c), median(ref_w), median(ref_c), early


def _plausible(walls: List[float], cpus: List[float], floor_s: float) -> Tuple[List[float], List[float]]:
    kept = [(w, c) for w, c in zip(walls, cpus) if w >= floor_s]  # nan (failed) compares False
    return [w for w, _ in kept], [c for _, c in kept]


def ping_present(servo_id: int):
    from dxlcli.errors import CommunicationError

    def dxl(bus):
        def call():
            try:
                bus.ping(servo_id)
            except CommunicationError:  # 3 tries, each answered later than its window (pty lateness)
                return False
            return True
        return call

    def ref(ph, port):
        def call():
            _, result, _ = ph.ping(port, servo_id)
            return result == 0
        return call

    return dxl, ref


def ping_absent(retries):
    from dxlcli.errors import NoReplyError

    def dxl(bus):
        def call():
            try:
                bus.ping(ABSENT, retries=retries)
            except NoReplyError:
                return
            raise AssertionError("an absent ID answered")
        return call

    def ref(ph, port):
        def call():
            _, result, _ = ph.ping(port, ABSENT)
            assert result == sdk().COMM_RX_TIMEOUT
        return call

    return dxl, ref


def slow_servos_in_process(n: int) -> Tuple[int, int, List[str]]:
    """Single-attempt pings of Return Delay 254 servos on sim://BUS?timing=wire[&latency=L], in process."""
    from dxlcli.ops.connect import connect

    answered = sent = 0
    lines = []
    for latency_ms in (0, 1, 16):
        for baud, servo_id in SLOW.items():
            bus = connect(f"sim://{PATH}?timing=wire&latency={latency_ms}", baud)
            try:
                count = n if baud > 9600 else max(10, n // 4)
                ok = sum(bus.probe(servo_id, retries=0) is not None for _ in range(count))
                window = bus.window(10, 14) * 1000
            finally:
                bus.close()
            answered += ok
            sent += count
            lines.append(f"  in process, latency {latency_ms:>2} ms, {baud:>7} bps, ID {servo_id}: {ok}/{count} answered, window {window:.2f} ms")
    from dxlcli.sim import buses
    buses.forget_buses()  # let the bus file go: the `dxl sim serve` started next would be refused it as busy
    return answered, sent, lines


def slow_servos_on_pty(device: str, n: int) -> Tuple[int, int, int, List[str]]:
    """On the pty: how late replies come (a long timeout), single-attempt misses, default-retry misses."""
    from dxlcli.ops.connect import connect

    single_ok = default_ok = sent = 0
    lines = []
    for baud, servo_id in SLOW.items():
        count = n if baud > 9600 else max(10, n // 4)
        bus = connect(device, baud)
        try:
            window = bus.window(10, 14)
            nominal = (10 + 14) * 10 / baud + 254 * 2e-6
            bus.timeout_s = 0.25
            arrivals = sorted(timed(lambda: bus.probe(servo_id, retries=0), count)[0])
            bus.timeout_s = None
            time.sleep(PAUSE_S)
            ok = sum(bus.probe(servo_id, retries=0) is not None for _ in range(count))
            time.sleep(PAUSE_S)
            ok_default = 0
            for _ in range(count):
                try:
                    bus.ping(servo_id)
                    ok_default += 1
                except Exception:  # a NoReplyError after 3 tries
                    pass
        finally:
            bus.close()
        time.sleep(PAUSE_S)
        single_ok += ok
        default_ok += ok_default
        sent += count
        p50, p99 = arrivals[len(arrivals) // 2], arrivals[min(len(arrivals) - 1, int(len(arrivals) * 0.99))]
        lines.append(f"  pty, {baud:>7} bps, ID {servo_id}: reply due {nominal * 1e3:.2f} ms, came p50 {p50 * 1e3:.2f} / p99 {p99 * 1e3:.2f} / "
                     f"max {arrivals[-1] * 1e3:.2f} ms; window {window * 1e3:.2f} ms; 1 attempt {ok}/{count}, default {ok_default}/{count}")
    return single_ok, default_ok, sent, lines


def u2d2_lines() -> List[str]:
    """What a real U2D2 would add (computed from the same window rule, not measured)."""
    from dxlcli.bus import Bus

    out = ["computed for a real U2D2 (not measured): dxlcli waits wire + return delay + latency timer + 3 ms per attempt; "
           "the SDK gives up after 11 bytes' time + 2 x 16 + 2 ms whatever the timer is"]
    for baud in (57600, 1000000):
        sdk_s = 11 * 10 / baud + 0.034
        for latency_ms in (0, 1, 16):
            class _Port:
                baudrate = baud
            window = Bus(_Port(), "u2d2", latency_s=latency_ms / 1000).window(10, 14)
            out.append(f"  {baud:>7} bps, latency {latency_ms:>2} ms: absent ID after {window * 1e3:5.2f} ms (1 attempt, "
                       f"{window / sdk_s:.2f}x the SDK's {sdk_s * 1e3:.1f} ms), {3 * window * 1e3:5.1f} ms with 2 retries "
                       f"({3 * window / sdk_s:.2f}x); a present servo answers in wire + delay + up to {latency_ms} ms, for both")
    return out


def main() -> None:
    global PATH
    parser = arguments(__doc__)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--block", type=int, default=40, help="pings per client per round")
    args = parser.parse_args()
    PATH = bus_file(BUS)
    rows, details = [], [f"machine: {machine()}"]
    with Served(PATH, "--timing", "wire") as served:
        note(f"fig 2/3: serving {PATH} on {served.device} (wire timing)")
        for baud in (57600, 1000000):
            rate = "57600" if baud == 57600 else "1M"
            dxl_make, ref_make = ping_present(PRESENT[baud])
            floor = (10 + 14) * 10 / baud + 250 * 2e-6
            dw, dc, sw, sc, early = compare(served.device, baud, dxl_make, ref_make, args.rounds, args.block, floor)
            spill = (f"{early[0]} dxlcli / {early[1]} SDK of {early[2]} pings came back faster than the wire allows "
                     f"(answered by an earlier request's late reply), {early[3]} / {early[4]} failed: left out of the medians")
            rows.append(row("2", f"ping round trip, wire timing, {rate}: wall", dw * 1e3, sw * 1e3, "ms", 1.0, note=spill))
            rows.append(row("2", f"ping round trip, wire timing, {rate}: CPU", dc * 1e6, sc * 1e6, "us", 0.3))
            details.append(f"{rate}: {spill}")
        for baud in (57600, 1000000):
            rate = "57600" if baud == 57600 else "1M"
            for retries, label in ((0, "1 attempt"), (None, "default: 2 retries")):
                dxl_make, ref_make = ping_absent(retries)
                dw, dc, sw, sc, _ = compare(served.device, baud, dxl_make, ref_make, max(2, args.rounds // 2), max(5, args.block // 4))
                rows.append(row("3", f"absent ID, {rate}, {label}: until no reply", dw * 1e3, sw * 1e3, "ms", 0.2,
                                note=f"CPU dxlcli {dc * 1e3:.2f} ms, SDK {sc * 1e3:.2f} ms"))
        single, default, sent, lines = slow_servos_on_pty(served.device, max(40, args.block * 2))
        details += ["servos at the largest Return Delay Time (254 = 508 us) on the pty:"] + lines
        rows.append(row("3", "pty: RDT-254 servos answered, 1 attempt (pty lateness)", single, sent, "pings", None, baseline_name="sent"))
        rows.append(row("3", "pty: RDT-254 servos answered, default retries", default, sent, "pings", 1.0,
                        higher_is_better=True, baseline_name="sent"))
    answered, sent, lines = slow_servos_in_process(max(40, args.block * 2))
    details += ["the same, in process on sim://?timing=wire (deterministic delivery):"] + lines
    rows.append(row("3", "in process: RDT-254 servos answered, 1 attempt, latency 0/1/16 ms", answered, sent, "pings", 1.0,
                    higher_is_better=True, baseline_name="sent"))
    with Served(PATH, "--timing", "immediate") as served:
        dxl_make, ref_make = ping_present(1)
        dw, dc, sw, sc, _ = compare(served.device, 57600, dxl_make, ref_make, args.rounds, args.block * 2)
        rows.append(row("2", "ping round trip, immediate timing, 57600: wall", dw * 1e6, sw * 1e6, "us", 1.0))
        rows.append(row("2", "ping round trip, immediate timing, 57600: CPU", dc * 1e6, sc * 1e6, "us", 0.3))
    details += u2d2_lines()
    emit(rows, args.json, details)


PATH = None

if __name__ == "__main__":
    main()
