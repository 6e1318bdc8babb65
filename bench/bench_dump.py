"""Figure 5: dump one servo's whole control table: transactions and wall time, vs item by item with the SDK.

    python bench/bench_dump.py [--repeats 5] [--json]

Both clients read ID 1 of the built-in bench (an XM430-W350, 165 readable
items) at 57600, and ID 3 at 1 Mbps, through ``sim://?timing=wire`` in this
process:

- dxlcli: ``dump_servo(Session(connect(url, baud)), id)`` (what ``dxl dump``
  runs): one Read per span of items; with the model not yet known, the
  first span is read from address 0, which also tells the model (no ping).
  A second dump in the same session knows the model from the start.
- SDK:    ``PacketHandler.readTxRx(port, id, address, size)`` for each item
  the dump returned (the SDK has no dump; this is what a script does), its
  PortHandler attached to a sim:// serial object (bench_harness.attach_sdk).

Target: 1 or 2 transactions. Wall time is reported without a target.
"""

from __future__ import annotations

import time
from typing import Any, Dict, List

from bench_harness import arguments, attach_sdk, emit, machine, median, note, row, sdk, sim_serial

URL = "sim://?timing=wire"
CASES = [(57600, 1), (1000000, 3)]


def dxl_dump(baud: int, servo_id: int):
    """(wall s, reads, transactions) of a fresh dump, then of a second one in the same session."""
    from dxlcli.ops.connect import connect
    from dxlcli.ops.dump import dump_servo
    from dxlcli.ops.session import Session

    bus = connect(URL, baud)
    try:
        session = Session(bus)
        start = time.perf_counter()
        first = dump_servo(session, servo_id)
        fresh = (time.perf_counter() - start, first["reads"], bus.transactions, len(first["items"]),
                 [(r["name"], r["address"], r["size"]) for r in first["items"]])
        before = bus.transactions
        start = time.perf_counter()
        again = dump_servo(session, servo_id)
        known = (time.perf_counter() - start, again["reads"], bus.transactions - before, len(again["items"]))
        return fresh, known
    finally:
        bus.close()


def sdk_dump(baud: int, servo_id: int, items: List[Any]):
    ser = sim_serial(URL, baud)
    port = attach_sdk(ser, baud)
    packets = sdk().PacketHandler(2.0)
    values: Dict[str, bytes] = {}
    start = time.perf_counter()
    for name, address, size in items:
        data, result, error = packets.readTxRx(port, servo_id, address, size)
        assert result == 0 and error == 0, (name, packets.getTxRxResult(result), error)
        values[name] = bytes(data)
    took = time.perf_counter() - start
    ser.close()
    return took, len(items)


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    rows: List[Dict[str, Any]] = []
    details = [f"machine: {machine()}"]
    for baud, servo_id in CASES:
        rate = "57600" if baud == 57600 else "1M"
        runs = [dxl_dump(baud, servo_id) for _ in range(args.repeats)]
        fresh, known = runs[0]
        items = fresh[4]
        ref_runs = [sdk_dump(baud, servo_id, items) for _ in range(max(3, args.repeats // 2))]
        ref = median([r[0] for r in ref_runs])
        note(f"fig 5 {rate}: dxlcli {[round(r[0][0], 4) for r in runs]} s, SDK {[round(r[0], 3) for r in ref_runs]} s")
        rows.append(row("5", f"dump ID {servo_id} @ {rate}: reads", fresh[1], len(items), "transactions", None,
                        baseline_name="SDK, item by item", note=f"{fresh[3]} items", target_text="1 or 2", met=fresh[1] <= 2))
        rows.append(row("5", f"dump ID {servo_id} @ {rate}: transactions, model unknown (no ping: the first read tells it)", fresh[2], len(items),
                        "transactions", None, baseline_name="SDK, item by item", target_text="1 or 2", met=fresh[2] <= 2))
        rows.append(row("5", f"dump ID {servo_id} @ {rate}: transactions, model known", known[2], len(items),
                        "transactions", None, baseline_name="SDK, item by item", target_text="1 or 2", met=known[2] <= 2))
        rows.append(row("5", f"dump ID {servo_id} @ {rate}: wall, model unknown", median([r[0][0] for r in runs]) * 1e3, ref * 1e3, "ms", None,
                        baseline_name="SDK, item by item"))
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
