"""Figure 6: Sync Read of Present Position from 10 servos at 1 Mbps, wire-timed: reads per second.

    python bench/bench_sync_read.py [--seconds 1.0] [--repeats 5] [--json]

Ten XM430-W350 (IDs 1..10) at 1 Mbps in a bus file, behind
``sim://BUS?timing=wire`` in this process, once with the default Return
Delay Time (250 = 500 us) and once with 0. Both clients share the simulator
(its own CPU is spent in ``write()`` and overlaps the simulated wire time).

- dxlcli: ``read_items(session, ids, ["Present Position"])`` (what
  ``dxl read 1-10 "Present Position"`` runs: one Sync Read, values decoded),
  and the bare ``Bus.sync_read(132, 4, ids)``.
- SDK:    ``GroupSyncRead(port, ph, 132, 4)`` with the 10 IDs added once,
  then ``txRxPacket()`` and ``getData(id, 132, 4)`` for each ID.
- limit:  what the wire allows, from the simulator's timing model: the
  request (24 bytes), then for each servo its Return Delay Time and its
  15-byte reply, at 10 bits a byte.

Reads per second = reads / wall time of a ``--seconds`` run; median of
``--repeats`` runs. Target: within 1.2x of the limit (>= 0.833 of its rate).
"""

from __future__ import annotations

import time
from typing import Any, Callable, Dict, List

from bench_harness import arguments, attach_sdk, bus_file, emit, machine, median, note, row, sdk, sim_serial

IDS = list(range(1, 11))
BAUD = 1000000
ADDRESS, SIZE = 132, 4


def limit_s(rdt_raw: int) -> float:
    request = 14 + len(IDS)  # header(4) ID LEN(2) INST addr(2) len(2) IDs CRC(2)
    reply = 11 + SIZE
    return (request * 10 / BAUD) + len(IDS) * (rdt_raw * 2e-6 + reply * 10 / BAUD)


def rate(call: Callable[[], Any], seconds: float) -> float:
    call()
    count = 0
    start = time.perf_counter()
    end = start + seconds
    while True:
        call()
        count += 1
        now = time.perf_counter()
        if now >= end:
            return count / (now - start)


def clients(url: str):
    from dxlcli.ops.connect import connect
    from dxlcli.ops.items import read_items
    from dxlcli.ops.session import Session

    bus = connect(url, BAUD)
    session = Session(bus)
    records = read_items(session, IDS, ["Present Position"])
    assert [r["value"] for r in records] == [2048] * len(IDS), records

    ser = sim_serial(url, BAUD)
    port = attach_sdk(ser, BAUD)
    packets = sdk().PacketHandler(2.0)
    group = sdk().GroupSyncRead(port, packets, ADDRESS, SIZE)
    for servo_id in IDS:
        assert group.addParam(servo_id)

    def sdk_read() -> List[int]:
        assert group.txRxPacket() == 0
        return [group.getData(servo_id, ADDRESS, SIZE) for servo_id in IDS]

    assert sdk_read() == [2048] * len(IDS)
    return {
        "read_items": lambda: read_items(session, IDS, ["Present Position"]),
        "Bus.sync_read": lambda: bus.sync_read(ADDRESS, SIZE, IDS),
        "SDK": sdk_read,
    }, (bus, ser)


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    rows: List[Dict[str, Any]] = []
    details = [f"machine: {machine()}"]
    for rdt in (250, 0):
        path = bus_file([{"id": i, "model": "XM430-W350", "baud": BAUD, "values": {"Return Delay Time": rdt}} for i in IDS])
        calls, ports = clients(f"sim://{path}?timing=wire")
        runs: Dict[str, List[float]] = {name: [] for name in calls}
        for _ in range(args.repeats):
            for name, call in calls.items():
                runs[name].append(rate(call, args.seconds))
        for opened in ports:
            opened.close()
        best = 1 / limit_s(rdt)
        note(f"fig 6 RDT {rdt}: " + ", ".join(f"{k} {[round(x) for x in v]}" for k, v in runs.items()) + f"; limit {best:.1f}/s")
        label = f"RDT {rdt} ({rdt * 2} us)"
        items, bare, ref = median(runs["read_items"]), median(runs["Bus.sync_read"]), median(runs["SDK"])
        rows.append(row("6", f"sync read x10 @ 1M, {label}: read_items vs SDK", items, ref, "reads/s", None))
        rows.append(row("6", f"sync read x10 @ 1M, {label}: read_items vs wire limit", items, best, "reads/s", 1 / 1.2,
                        higher_is_better=True, baseline_name="limit", target_text="within 1.2x"))
        rows.append(row("6", f"sync read x10 @ 1M, {label}: Bus.sync_read vs wire limit", bare, best, "reads/s", 1 / 1.2,
                        higher_is_better=True, baseline_name="limit", target_text="within 1.2x"))
        rows.append(row("6", f"sync read x10 @ 1M, {label}: SDK vs wire limit", ref, best, "reads/s", None, baseline_name="limit"))
        details.append(f"RDT {rdt}: limit {limit_s(rdt) * 1e3:.3f} ms per read = {best:.1f} reads/s")
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
