"""Captures built from known packets, with the faults a real bus adds, and the events they must give.

``Bus`` appends traffic byte by byte with times (10 bits a byte at the baud
rate, plus the gaps asked for) and records what the parser must report for
each run: a packet, or a bad run with its kind. ``formats`` writes the same
bytes in every input shape dxl reads.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Tuple

from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from dxlcli.protocol.fast import encode_fast_reply
from dxlcli.protocol.packets import StatusPacket


def le(value: int, size: int = 4) -> bytes:
    return value.to_bytes(size, "little", signed=value < 0)


def status(servo_id: int, params: bytes = b"", error: int = 0) -> bytes:
    return encode_status(StatusPacket(servo_id, error, params))


@dataclass
class Expect:
    kind: str  # "frame" or a BadFrame kind
    offset: int
    raw: bytes


@dataclass
class Bus:
    """Traffic on one half-duplex line, with per-byte times."""

    baud: int = 1_000_000
    data: bytearray = field(default_factory=bytearray)
    times: List[float] = field(default_factory=list)
    expect: List[Expect] = field(default_factory=list)
    clock: float = 0.001

    @property
    def byte_s(self) -> float:
        return 10 / self.baud

    def _put(self, data: bytes, gap_s: float = 0.0) -> int:
        self.clock += gap_s
        start = len(self.data)
        for byte in data:
            self.data.append(byte)
            self.times.append(round(self.clock, 9))
            self.clock += self.byte_s
        return start

    def packet(self, wire: bytes, gap_s: float = 20e-6) -> int:
        """A good packet; returns its offset."""
        at = self._put(wire, gap_s)
        self.expect.append(Expect("frame", at, bytes(wire)))
        return at

    def noise(self, data: bytes, gap_s: float = 0.0) -> int:
        """Baud-rate garbage (no FF in it, so no header can start inside)."""
        assert 0xFF not in data
        at = self._put(data, gap_s)
        self.expect.append(Expect("garbage", at, bytes(data)))
        return at

    def damaged(self, wire: bytes, index: int, gap_s: float = 20e-6) -> int:
        """A packet with one byte flipped after the header: it fails its CRC."""
        assert index >= 7
        bad = bytearray(wire)
        bad[index] ^= 0x10
        at = self._put(bytes(bad), gap_s)
        self.expect.append(Expect("bad_crc", at, bytes(bad)))
        return at

    def cut(self, wire: bytes, keep: int, gap_s: float = 20e-6) -> int:
        """A packet cut short by a collision: the next packet must still be found (add it next)."""
        assert 8 <= keep < len(wire)
        at = self._put(wire[:keep], gap_s)
        self.expect.append(Expect("bad_crc", at, bytes(wire[:keep])))
        return at

    def tail(self, wire: bytes, keep: int) -> int:
        """The capture ends in the middle of a packet."""
        at = self._put(wire[:keep], 20e-6)
        self.expect.append(Expect("truncated", at, bytes(wire[:keep])))
        return at


def control_loop(cycles: int = 3) -> Tuple[Bus, dict]:
    """A small realistic session with every fault; returns the bus and the indices worth checking."""
    bus = Bus()
    marks = {}
    marks["ping"] = len(bus.expect)
    bus.packet(encode(b.ping(1)))
    bus.packet(encode_status(b.ping_reply(1, 1020, 52)), 250e-6)
    for cycle in range(cycles):
        bus.packet(encode(b.sync_read(132, 4, [1, 2, 3])), 1e-3)
        bus.packet(status(1, le(1000 + cycle)), 250e-6)
        bus.packet(status(2, le(2000 + cycle)), 20e-6)
        if cycle == 1:
            marks["missing_3"] = len(bus.expect) - 3
        else:
            bus.packet(status(3, le(3000 + cycle)), 20e-6)
        bus.packet(encode(b.sync_write(116, 4, {1: le(512), 2: le(-512), 3: le(7)})), 100e-6)
    bus.noise(b"\x00\x13\x80\x7f\x3c", 50e-6)
    marks["write"] = len(bus.expect)
    bus.packet(encode(b.write(1, 116, le(1024))), 1e-3)
    bus.packet(status(1), 300e-6)
    marks["read_lost"] = len(bus.expect)
    bus.packet(encode(b.read(2, 146, 1)), 1e-3)
    marks["retry"] = len(bus.expect)
    bus.packet(encode(b.read(2, 146, 1)), 5e-3)
    bus.packet(status(2, bytes((38,))), 200e-6)
    marks["damaged_reply"] = len(bus.expect)
    bus.packet(encode(b.read(1, 132, 4)), 1e-3)
    bus.damaged(status(1, le(1234)), 9, 200e-6)
    bus.packet(encode(b.read(1, 132, 4)), 5e-3)
    marks["collision"] = len(bus.expect)
    bus.cut(status(1, le(1234)), 9, 200e-6)
    bus.packet(status(2, le(99)), 0.0)
    marks["fast"] = len(bus.expect)
    bus.packet(encode(b.sync_read(132, 4, [1, 2], fast=True)), 1e-3)
    bus.packet(encode_fast_reply([(1, 0, le(11)), (2, 0, le(22))]), 200e-6)
    marks["unsolicited"] = len(bus.expect)
    bus.packet(status(5, b""), 1e-3)
    marks["error_status"] = len(bus.expect)
    bus.packet(encode(b.write(1, 64, b"\x01")), 1e-3)
    bus.packet(status(1, b"", 0x07), 200e-6)
    marks["tail"] = len(bus.expect)
    bus.tail(encode(b.read(3, 132, 4)), 11)
    return bus, marks


# ---------------------------------------------------------------- formats
def spaced(data: bytes) -> str:
    return data.hex(" ").upper()


def hex_lines(data: bytes, per_line: int = 16, style: str = "spaced") -> str:
    lines = []
    for i in range(0, len(data), per_line):
        part = data[i : i + per_line]
        if style == "spaced":
            lines.append(part.hex(" ").upper())
        elif style == "unspaced":
            lines.append(part.hex())
        elif style == "0x":
            lines.append(", ".join(f"0x{x:02X}" for x in part) + ",")
    return "\n".join(lines) + "\n"


def _ascii(part: bytes) -> str:
    return "".join(chr(x) if 32 <= x < 127 else "." for x in part)


def xxd(data: bytes, group: int = 2, cols: int = 16) -> str:
    """What ``xxd -g GROUP -c COLS`` prints."""
    width = cols * 2 + (cols + group - 1) // group - 1
    lines = []
    for i in range(0, len(data), cols):
        part = data[i : i + cols]
        groups = [part[j : j + group].hex() for j in range(0, len(part), group)]
        lines.append(f"{i:08x}: {' '.join(groups).ljust(width)}  {_ascii(part)}")
    return "\n".join(lines) + "\n"


def hexdump_c(data: bytes, squeeze: bool = True) -> str:
    """What ``hexdump -C`` prints, ``*`` for repeated lines included."""
    lines = []
    previous = None
    starred = False
    for i in range(0, len(data), 16):
        part = data[i : i + 16]
        if squeeze and part == previous and len(part) == 16:
            if not starred:
                lines.append("*")
                starred = True
            continue
        starred = False
        previous = part
        left = " ".join(f"{x:02x}" for x in part[:8])
        right = " ".join(f"{x:02x}" for x in part[8:])
        hexpart = f"{left:<23}  {right:<23}"
        lines.append(f"{i:08x}  {hexpart}  |{_ascii(part)}|")
    lines.append(f"{len(data):08x}")
    return "\n".join(lines) + "\n"


def hexdump_words(data: bytes) -> str:
    """What plain ``hexdump`` prints on a little-endian host: 16-bit words, byte-swapped."""
    padded = data + (b"\x00" if len(data) % 2 else b"")
    lines = []
    for i in range(0, len(padded), 16):
        part = padded[i : i + 16]
        words = [f"{part[j + 1]:02x}{part[j]:02x}" for j in range(0, len(part), 2)]
        lines.append(f"{i:07x} " + " ".join(words))
    lines.append(f"{len(data):07x}")
    return "\n".join(lines) + "\n"


def od_x1z(data: bytes) -> str:
    """What ``od -A x -t x1z`` prints."""
    lines = []
    for i in range(0, len(data), 16):
        part = data[i : i + 16]
        hexpart = " ".join(f"{x:02x}" for x in part)
        lines.append(f"{i:06x} {hexpart:<47}  >{_ascii(part)}<")
    lines.append(f"{len(data):06x}")
    return "\n".join(lines) + "\n"


def logic2_csv(data: bytes, times: List[float]) -> str:
    rows = ["name,type,start_time,duration,data"]
    rows += [f'"Async Serial","data",{t:.9f},1e-05,0x{x:02X}' for x, t in zip(data, times)]
    return "\n".join(rows) + "\n"


def logic1_csv(data: bytes, times: List[float]) -> str:
    rows = ["Time [s],Value,Parity Error,Framing Error"]
    rows += [f"{t:.9f},0x{x:02X},," for x, t in zip(data, times)]
    return "\n".join(rows) + "\n"


def pulseview_csv(data: bytes, times: List[float]) -> str:
    """A table export: semicolons, a unit in the time cells, bare hex bytes."""
    rows = ["Sample;Time;Decoder;Ann Row;Ann Class;Value"]
    rows += [f"{int(t * 1e8)};{t * 1000:.6f} ms;UART;RX data;RX data;{x:02X}" for x, t in zip(data, times)]
    return "\n".join(rows) + "\n"


def sigrok_lines(data: bytes, times: List[float], rate: float = 1e8) -> str:
    return "\n".join(f"{int(round(t * rate))}-{int(round(t * rate)) + 99} uart-1: {x:02X}" for x, t in zip(data, times)) + "\n"


def headerless_csv(data: bytes, times: List[float]) -> str:
    return "\n".join(f"{t:.9f},{x}" for x, t in zip(data, times)) + "\n"


def sniff_save(data: bytes, times: List[float], per_row: int = 7) -> str:
    rows = ["# dxl sniff test", "time,data"]
    for i in range(0, len(data), per_row):
        rows.append(f"{times[i]:.9f},{data[i:i + per_row].hex(' ').upper()}")
    return "\n".join(rows) + "\n"


def iso_csv(data: bytes, times: List[float]) -> str:
    import datetime

    base = datetime.datetime(2026, 1, 2, 3, 4, 5, tzinfo=datetime.timezone.utc)
    rows = ["name,type,start_time,duration,data"]
    for x, t in zip(data, times):
        stamp = (base + datetime.timedelta(seconds=t)).isoformat().replace("+00:00", "Z")
        rows.append(f'"Async Serial","data",{stamp},1e-05,0x{x:02X}')
    return "\n".join(rows) + "\n"


ISO_BASE = 1767323045.0  # 2026-01-02T03:04:05Z in seconds since the epoch
