"""Figure 1: CPU per transaction (build a read, parse its reply) on an in-memory port.

    python bench/bench_cpu.py [--n 20000] [--repeats 7] [--json] [--profile]

Both clients talk to the same ``MemoryPort``: whatever is written to it, the
reply of servo 1 to "Read 132, 4 bytes" (Present Position = 166, the
spec's example) is readable at once, so the time is the client's own work:
build and send the request, wait for nothing, read and check the reply.

- dxlcli: ``Bus(port).read(1, 132, 4)`` (what ``dxl read`` and every op call).
- SDK:    ``PacketHandler(2.0).read4ByteTxRx(PortHandler, 1, 132)``, its
          PortHandler given the same port object (``ser``, ``is_open``,
          ``baudrate``, ``tx_time_per_byte`` set as its setBaudRate would).

CPU time (``time.process_time``) per transaction, median of ``--repeats``
runs of ``--n`` transactions, the two alternating. Target: at most 0.3x.

A second row, without a target, does the same for a Sync Read of Present
Position from IDs 1..10 (``Bus.sync_read`` vs ``GroupSyncRead.txRxPacket``
plus ``getData`` per ID): the client's share of figure 6.
"""

from __future__ import annotations

import time

from bench_harness import arguments, attach_sdk, emit, machine, median, note, row, sdk

REQUEST = bytes.fromhex("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15")  # read ID 1, 132, 4 bytes
REPLY = bytes.fromhex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0")  # status: 166


class MemoryPort:
    """The least a pyserial port offers: a far end that answers every write with ``reply``."""

    def __init__(self, baud: int = 1000000, reply: bytes = REPLY) -> None:
        self.reply = reply
        self.baudrate = baud
        self.timeout = 0
        self.is_open = True
        self.portstr = "memory"
        self.last = b""
        self._rx = b""

    def reset_input_buffer(self) -> None:
        self._rx = b""

    def write(self, data: bytes) -> int:
        self.last = data
        self._rx = self.reply
        return len(data)

    @property
    def in_waiting(self) -> int:
        return len(self._rx)

    def read(self, size: int = 1) -> bytes:
        data, self._rx = self._rx[:size], self._rx[size:]
        return data

    def close(self) -> None:
        self.is_open = False


def clients():
    """The two transactions, checked to send the same bytes and read the same value."""
    from dxlcli.bus import Bus

    dxl_port = MemoryPort()
    bus = Bus(dxl_port, "memory", latency_s=0.0)
    assert bus.read(1, 132, 4) == b"\xa6\x00\x00\x00" and bytes(dxl_port.last) == REQUEST

    sdk_port = MemoryPort()
    handler = attach_sdk(sdk_port, 1000000)
    packets = sdk().PacketHandler(2.0)
    assert packets.read4ByteTxRx(handler, 1, 132) == (166, 0, 0) and bytes(sdk_port.last) == REQUEST
    return (lambda: bus.read(1, 132, 4)), (lambda: packets.read4ByteTxRx(handler, 1, 132))


def sync_clients():
    """Sync Read of 132/4 from IDs 1..10, every reply at once."""
    from dxlcli.bus import Bus
    from dxlcli.protocol import StatusPacket, encode_status

    ids = list(range(1, 11))
    replies = b"".join(encode_status(StatusPacket(i, 0, (2048 + i).to_bytes(4, "little"))) for i in ids)
    bus = Bus(MemoryPort(reply=replies), "memory", latency_s=0.0)
    assert bus.sync_read(132, 4, ids) == {i: (2048 + i).to_bytes(4, "little") for i in ids}
    port = attach_sdk(MemoryPort(reply=replies), 1000000)
    packets = sdk().PacketHandler(2.0)
    group = sdk().GroupSyncRead(port, packets, 132, 4)
    for servo_id in ids:
        group.addParam(servo_id)

    def sdk_sync():
        assert group.txRxPacket() == 0
        return [group.getData(servo_id, 132, 4) for servo_id in ids]

    assert sdk_sync() == [2048 + i for i in ids]
    return (lambda: bus.sync_read(132, 4, ids)), sdk_sync


def cpu_per_call(call, n: int) -> float:
    start = time.process_time()
    for _ in range(n):
        call()
    return (time.process_time() - start) / n


def main() -> None:
    parser = arguments(__doc__)
    parser.add_argument("--n", type=int, default=20000, help="transactions per run")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--profile", action="store_true", help="print cProfile's top entries for dxlcli's read")
    args = parser.parse_args()
    dxl_read, sdk_read = clients()
    for call in (dxl_read, sdk_read):  # warm up (first-use tables, caches)
        cpu_per_call(call, 2000)
    dxl, ref = [], []
    for _ in range(args.repeats):
        dxl.append(cpu_per_call(dxl_read, args.n))
        ref.append(cpu_per_call(sdk_read, args.n))
    note(f"fig 1 runs (us): dxlcli {[round(x * 1e6, 2) for x in dxl]}, SDK {[round(x * 1e6, 2) for x in ref]}")
    rows = [row("1", "CPU per read transaction (in-memory port)", median(dxl) * 1e6, median(ref) * 1e6, "us", 0.3,
                note=f"median of {args.repeats} x {args.n} reads; process_time")]
    dxl_sync, sdk_sync = sync_clients()
    n_sync = max(500, args.n // 10)
    sync_dxl = [cpu_per_call(dxl_sync, n_sync) for _ in range(args.repeats)]
    sync_ref = [cpu_per_call(sdk_sync, n_sync) for _ in range(args.repeats)]
    rows.append(row("1", "CPU per Sync Read of 10 (in-memory port)", median(sync_dxl) * 1e6, median(sync_ref) * 1e6, "us", None,
                    note="no target: the client's share of figure 6"))
    details = [f"machine: {machine()}"]
    if args.profile:
        import cProfile
        import io
        import pstats

        profile = cProfile.Profile()
        profile.enable()
        for _ in range(args.n):
            dxl_read()
        profile.disable()
        text = io.StringIO()
        pstats.Stats(profile, stream=text).sort_stats("tottime").print_stats(12)
        details.append(text.getvalue())
    emit(rows, args.json, details)


if __name__ == "__main__":
    main()
