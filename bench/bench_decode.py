"""How fast `dxl frame decode` reads a capture, against what a bus can carry.

    python bench/bench_decode.py [--mb 20] [--memory-mb 200] [--skip-memory]

Builds streams from the protocol builders (``--streams``): ``pairs``, small
read/status pairs (Read of Present Position, one ID after another);
``loop``, a control loop (Sync Read of 6 IDs + 6 replies, then a Sync Write
of Goal Position); ``mixed``, a realistic half-duplex mix (that loop with
reads, writes, pings, bulk and fast reads, error statuses, retries after a
lost reply, CRC damage, truncation, collisions and baud-rate garbage). Each
opens with a ping of every ID, so items are named. On each it times:

- parse only:   StreamParser events (what every mode pays)
- summary:      --summary, as `frame decode` runs it (counters only, no entry dicts)
- entries:      parse + pairing + a JSON-ready dict per packet (the general path,
                which filters and the compact view take), items named as `frame decode`
                names them (models learnt from the stream's ping replies)
- full JSON:    --format jsonl, as `frame decode` writes it (its decode_source and writer)
- json list:    --json (a list, one object a line), the same way
- text:         the default text blocks, the same way
- errors only:  --errors-only --format jsonl: a filter that drops most packets

and prints MB/s (CPU time, best of --repeat) and the ratios against 1.05 MB/s,
what the fastest DYNAMIXEL rate (10.5 Mbps, 10 bits a byte) carries, and
against the 10 MB/s the capture issue asks for; each stage with the C
speed-ups (parser and JSON writer, when built) and in pure Python. ``--cli``
also times the `dxl` command itself on a file. Then it writes captures of
2 MB and --memory-mb MB (a fifth of it for the slower JSON mode) to a
temporary folder and decodes each in a child process, printing the peak
RSS: the same figure for both sizes means memory stays flat.
Imports dxlcli only; no third-party packages.
"""

from __future__ import annotations

import argparse
import os
import random
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, List

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dxlcli.protocol import builders as b  # noqa: E402
from dxlcli.protocol import encode, encode_status  # noqa: E402
from dxlcli.protocol.fast import encode_fast_reply  # noqa: E402
from dxlcli.protocol.packets import StatusPacket  # noqa: E402

BUS_MB_S = 10.5e6 / 10 / 1e6  # 10.5 Mbps at 10 bits a byte = 1.05 MB/s
TARGET_MB_S = 10.0  # the capture issue's bar
IDS = [1, 2, 3, 4, 5, 6]


def realistic_stream(size: int, seed: int = 1) -> bytes:
    """About ``size`` bytes of mixed traffic with values that change (so nothing repeats exactly)."""
    rng = random.Random(seed)
    out = bytearray()
    position = {i: rng.randrange(0, 4096) for i in IDS}
    cycle = 0

    def reply(servo_id: int, params: bytes, error: int = 0) -> bytes:
        return encode_status(StatusPacket(servo_id, error, params))

    def damage(packet: bytes) -> bytes:
        roll = rng.random()
        if roll < 0.004:  # one byte flipped: CRC bad
            i = rng.randrange(7, len(packet))
            return packet[:i] + bytes((packet[i] ^ (1 << rng.randrange(8)),)) + packet[i + 1 :]
        if roll < 0.006:  # cut short by a collision
            return packet[: rng.randrange(5, len(packet))]
        if roll < 0.009:  # baud-rate garbage in front
            return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 12))) + packet
        return packet

    sync_read = encode(b.sync_read(132, 4, IDS))
    while len(out) < size:
        cycle += 1
        out += damage(sync_read)
        for servo_id in IDS:
            position[servo_id] = (position[servo_id] + rng.randrange(-40, 41)) % 4096
            if rng.random() < 0.003:
                continue  # a reply lost
            out += damage(reply(servo_id, struct.pack("<i", position[servo_id])))
        goals = {i: struct.pack("<i", (position[i] + rng.randrange(-200, 200)) % 4096) for i in IDS}
        out += damage(encode(b.sync_write(116, 4, goals)))
        if cycle % 5 == 0:
            servo_id = rng.choice(IDS)
            request = encode(b.read(servo_id, 146, 1))
            out += damage(request)
            if rng.random() < 0.05:  # no reply: the host retries the same read
                out += damage(request)
            out += damage(reply(servo_id, bytes((rng.randrange(30, 45),))))
        if cycle % 7 == 0:
            servo_id = rng.choice(IDS)
            out += damage(encode(b.write(servo_id, 102, struct.pack("<h", rng.randrange(-300, 300)))))
            out += damage(reply(servo_id, b"", 0x07 if rng.random() < 0.02 else 0))
        if cycle % 11 == 0:
            out += damage(encode(b.bulk_read([(1, 132, 4), (2, 146, 1), (3, 128, 4)])))
            out += damage(reply(1, struct.pack("<i", position[1])))
            out += damage(reply(2, bytes((rng.randrange(30, 45),))))
            out += damage(reply(3, struct.pack("<i", rng.randrange(-50, 50))))
        if cycle % 13 == 0:
            out += damage(encode(b.sync_read(132, 4, IDS, fast=True)))
            out += damage(encode_fast_reply([(i, 0, struct.pack("<i", position[i])) for i in IDS]))
        if cycle % 97 == 0:
            servo_id = rng.choice(IDS)
            out += encode(b.ping(servo_id)) + reply(servo_id, struct.pack("<HB", 1020, 52))
    return bytes(out[:size])


def _ping_all(out: bytearray) -> None:
    """A host's opening scan: a ping and its reply per ID (XM430-W350, model 1020), so items are named."""
    for servo_id in IDS:
        out += encode(b.ping(servo_id)) + encode_status(StatusPacket(servo_id, 0, struct.pack("<HB", 1020, 52)))


def small_pairs_stream(size: int, seed: int = 2) -> bytes:
    """The issue's first stream: small read/status pairs (Present Position, 4 bytes, one ID after another)."""
    rng = random.Random(seed)
    out = bytearray()
    _ping_all(out)
    position = {i: rng.randrange(0, 4096) for i in IDS}
    while len(out) < size:
        for servo_id in IDS:
            position[servo_id] = (position[servo_id] + rng.randrange(-40, 41)) % 4096
            out += encode(b.read(servo_id, 132, 4))
            out += encode_status(StatusPacket(servo_id, 0, struct.pack("<i", position[servo_id])))
    return bytes(out[:size])


def control_loop_stream(size: int, seed: int = 3) -> bytes:
    """The issue's second stream: a 1 Mbps control loop, Sync Read of Present Position from 6 IDs and Sync Write of Goal Position."""
    rng = random.Random(seed)
    out = bytearray()
    _ping_all(out)
    position = {i: rng.randrange(0, 4096) for i in IDS}
    sync_read = encode(b.sync_read(132, 4, IDS))
    while len(out) < size:
        out += sync_read
        for servo_id in IDS:
            position[servo_id] = (position[servo_id] + rng.randrange(-40, 41)) % 4096
            out += encode_status(StatusPacket(servo_id, 0, struct.pack("<i", position[servo_id])))
        goals = {i: struct.pack("<i", (position[i] + rng.randrange(-200, 200)) % 4096) for i in IDS}
        out += encode(b.sync_write(116, 4, goals))
    return bytes(out[:size])


STREAMS = {
    "pairs": ("small read/status pairs", small_pairs_stream),
    "loop": ("control loop (Sync Read of 6 + Sync Write)", control_loop_stream),
    "mixed": ("realistic mixed stream", realistic_stream),
}


# ---------------------------------------------------------------- stages
CHUNK = 1 << 16


def chunks(data: bytes):
    view = memoryview(data)
    for pos in range(0, len(data), CHUNK):
        yield bytes(view[pos : pos + CHUNK])


def parse_only(data: bytes) -> int:
    from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH
    from dxlcli.protocol import StreamParser

    parser = StreamParser(CAPTURE_MAX_LENGTH)  # as `dxl frame decode` parses
    count = 0
    for chunk in chunks(data):
        count += len(parser.feed(chunk))
    return count + len(parser.close())


def _decoded(data: bytes, mode: str, summary: bool = False, errors: bool = False) -> int:
    """What `dxl frame decode` does with a capture, output into a counting sink: its own decode_source and writer."""
    import inspect

    from dxlcli.capture.filters import EntryFilter
    from dxlcli.cli.cmd_frame import entry_writer
    from dxlcli.ops.frame_decode import CaptureSource, decode_source
    from dxlcli.ops.naming import stream_namer

    namer = stream_namer()
    writer = entry_writer(mode)
    writer.out = sink = _Sink()
    source = CaptureSource(((c, None) for c in chunks(data)), "bench")
    extra = {"texts": writer} if "texts" in inspect.signature(decode_source).parameters else {}  # older code: per entry
    extra["protocol"] = "auto"  # the command's default
    selected = EntryFilter(errors_only=True, namer=namer) if errors else None
    run = decode_source(source, writer.write, namer, selected, summary=summary, **extra)
    if summary:
        return run.summary()["packets"]
    writer.close()
    return sink.size


def summary(data: bytes) -> int:
    """As `dxl frame decode --summary` runs: counting only, no entry built."""
    return _decoded(data, "jsonl", summary=True)


def _entries(data: bytes):
    from dxlcli.capture.decode import decode_chunks
    from dxlcli.ops.naming import stream_namer

    return decode_chunks(((c, None) for c in chunks(data)), stream_namer())  # as `frame decode` names items


def entries(data: bytes) -> int:
    """An entry dict per packet (the general path, as filters and the compact view take them)."""
    count = 0
    for _ in _entries(data):
        count += 1
    return count


class _Sink:
    """A stream that only counts what is written to it."""

    def __init__(self) -> None:
        self.size = 0

    def write(self, text: str) -> None:
        self.size += len(text)

    def flush(self) -> None:
        pass


def full_json(data: bytes) -> int:
    """--format jsonl, as `frame decode` writes it."""
    return _decoded(data, "jsonl")


def json_list(data: bytes) -> int:
    """What --json writes: one compact object a line in a list."""
    return _decoded(data, "json")


def text(data: bytes) -> int:
    """What `frame decode` prints by default: a block of lines per packet."""
    return _decoded(data, "text")


def errors_only(data: bytes) -> int:
    """--errors-only --format jsonl: records a filter drops cost less than the entries it keeps."""
    return _decoded(data, "jsonl", errors=True)


STAGES: List[tuple] = [
    ("parse only", parse_only),
    ("summary", summary),
    ("entries", entries),
    ("full JSON", full_json),
    ("json list", json_list),
    ("text", text),
    ("errors only", errors_only),
]


class SpeedUps:
    """The C speed-ups' entry points, switched off together for a pure-Python run (those the package has:
    an older checkout timed by compare_decode.py may lack the newer ones)."""

    def __init__(self) -> None:
        from dxlcli.ops import entry_json
        from dxlcli.protocol import accel

        points = getattr(accel, "ENTRY_POINTS", ("take_frames", "count_frames", "configure_counting", "fill_template"))
        named = tuple((accel, name) for name in points) + ((entry_json, "compact_json"),)
        self.switches = [(module, name) for module, name in named if hasattr(module, name)]
        self.built = [getattr(module, name) for module, name in self.switches]

    @property
    def available(self) -> bool:
        return self.built[0] is not None

    def use(self, on: bool) -> None:
        for (module, name), function in zip(self.switches, self.built):
            setattr(module, name, function if on else None)


def timed(function: Callable[[bytes], int], data: bytes, repeat: int) -> float:
    """Best CPU time of ``repeat`` runs: CPU, not wall, time, so other work on the machine counts less."""
    from dxlcli.ops.capture_io import relaxed_gc

    best = float("inf")
    for _ in range(repeat):
        with relaxed_gc():  # as `dxl frame decode` runs
            started = time.process_time()
            function(data)
            best = min(best, time.process_time() - started)
    return best


def loop_ns() -> float:
    """This machine's speed: ns per iteration of an empty Python loop (a fast desktop: about 10)."""
    started = time.process_time()
    for _ in range(5_000_000):
        pass
    return (time.process_time() - started) / 5_000_000 * 1e9


# ---------------------------------------------------------------- memory
MEMORY_CHILD = """
import resource, sys
sys.path.insert(0, sys.argv[1])
from dxlcli.cli.cmd_frame import entry_writer
from dxlcli.ops.frame_decode import decode_source, open_source
from dxlcli.ops.naming import stream_namer
summary = sys.argv[3] == "summary"
writer = entry_writer("jsonl")
writer.out = open("/dev/null", "w")
source = open_source((), sys.argv[2], "auto")
run = decode_source(source, writer.write, stream_namer(), None, summary=summary, texts=writer)
n = run.seen
writer.close()
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
try:  # ru_maxrss survives exec on Linux (it counts the forking parent): prefer this process's own high-water mark
    with open("/proc/self/status") as status:
        peak = next(int(line.split()[1]) for line in status if line.startswith("VmHWM:"))
except (OSError, StopIteration):
    pass
print(n, peak)
"""


def peak_rss_kb(path: str, mode: str) -> tuple:
    done = subprocess.run([sys.executable, "-c", MEMORY_CHILD, str(ROOT), path, mode], capture_output=True, text=True, check=True)
    entries_seen, rss = done.stdout.split()
    return int(entries_seen), int(rss)


def memory(sizes_mb: List[int], sample: bytes) -> None:
    """Peak RSS of a child decoding files of growing size: flat means streaming."""
    with tempfile.TemporaryDirectory() as folder:
        for mode, size_mb in sizes_mb:
            path = os.path.join(folder, f"{size_mb}.bin")
            with open(path, "wb") as handle:
                written = 0
                while written < size_mb << 20:
                    piece = sample[: (size_mb << 20) - written]
                    handle.write(piece)
                    written += len(piece)
            started = time.perf_counter()
            seen, rss = peak_rss_kb(path, mode)
            took = time.perf_counter() - started
            print(f"  {mode:<8} {size_mb:>5} MB file: {seen:>9} entries, peak RSS {rss / 1024:6.1f} MB, {took:6.1f} s")
            os.remove(path)


def cli(data: bytes, stream: str = "") -> None:
    """Wall time of `dxl frame decode` on a file of the stream, start-up included, output to a pipe."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "capture.bin")
        with open(path, "wb") as handle:
            handle.write(data)
        modes = (("--summary", ["--summary"]), ("--format jsonl", ["--format", "jsonl"]), ("text", []),
                 ("--errors-only", ["--errors-only", "--format", "jsonl"]))
        for label, extra in modes:
            command = [sys.executable, "-m", "dxlcli", "frame", "decode", "--file", path, *extra]
            started = time.perf_counter()
            done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=600)
            took = time.perf_counter() - started
            if done.returncode not in (0, 1):  # 1: the capture has damaged packets, as it should
                raise SystemExit(f"dxl failed: {done.stderr.decode(errors='replace')}")
            rate = len(data) / took / 1e6
            print(f"  {stream}: dxl frame decode {label:<15} {took:6.2f} s wall  {rate:6.2f} MB/s  x{rate / TARGET_MB_S:5.2f} target")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mb", type=float, default=20.0, help="size of the generated stream (MB)")
    parser.add_argument("--repeat", type=int, default=1, help="best of N runs per stage")
    parser.add_argument("--memory-mb", type=int, default=200, help="size of the largest streamed capture for the memory check")
    parser.add_argument("--skip-memory", action="store_true")
    parser.add_argument("--pure-only", action="store_true", help="time only the pure-Python parser path")
    parser.add_argument("--cli", action="store_true", help="also time `dxl frame decode` itself on a file (wall, with start-up)")
    parser.add_argument("--streams", default="pairs,loop,mixed", help=f"comma separated streams to time: {', '.join(STREAMS)}")
    parser.add_argument("--stages", default="", help="comma separated subset: parse,summary,entries,full,json,text,errors (none: memory only)")
    args = parser.parse_args()

    wanted = {s.strip() for s in args.stages.split(",") if s.strip()}
    from dxlcli.protocol import accel

    print(f"Python {sys.version.split()[0]}, one core, {loop_ns():.1f} ns per empty loop iteration, load {os.getloadavg()[0]:.1f}; "
          f"CPU time; ratios = MB/s over the {BUS_MB_S:.2f} MB/s of a 10.5 Mbps bus, and over the {TARGET_MB_S:.0f} MB/s target")
    print(f"speed-ups: {accel.status()}")
    speedups = SpeedUps()
    paths = [("C", True), ("Python", False)] if speedups.available and not args.pure_only else [("Python", False)]
    streams = [s.strip() for s in args.streams.split(",") if s.strip()]
    unknown = [s for s in streams if s not in STREAMS]
    if unknown:
        raise SystemExit(f"unknown stream {unknown[0]!r}: choose from {', '.join(STREAMS)}")
    data = b""
    for stream in streams:
        title, build = STREAMS[stream]
        started = time.perf_counter()
        data = build(int(args.mb * 1e6))
        print(f"stream {stream}: {title}, {len(data) / 1e6:.1f} MB built in {time.perf_counter() - started:.1f} s; "
              f"{parse_only(data[:1_000_000])} events in its first MB")
        for name, function in STAGES:
            if wanted and name.split()[0].lower() not in wanted:
                continue
            for path, on in paths:
                speedups.use(on)
                seconds = timed(function, data, args.repeat)
                rate = len(data) / seconds / 1e6
                label = f"{stream}: {name} ({path})"
                print(f"  {label:<28} {seconds:6.2f} s  {rate:6.2f} MB/s  x{rate / BUS_MB_S:5.1f} bus  x{rate / TARGET_MB_S:5.2f} target")
            speedups.use(True)
        if args.cli:
            cli(data, stream)
    if not args.skip_memory:
        if streams[-1] != "mixed":
            data = realistic_stream(int(args.mb * 1e6))
        print("memory (peak RSS of a child process running `frame decode --summary` or `--format jsonl` on a file):")
        big = args.memory_mb
        memory([("summary", 2), ("summary", big), ("json", 2), ("json", max(2, big // 5))], data)


if __name__ == "__main__":
    main()
