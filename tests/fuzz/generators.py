"""Input generators for the fuzz targets, driven by one ``random.Random`` each.

Plain functions (no hypothesis), so ``bench/fuzz.py`` can make a million
inputs a minute and the hypothesis tests can reuse them through
``st.randoms()``. Each generator mixes pure noise with inputs close to valid
(real packets, real plans) and then mutated, because noise alone is rejected
at the first byte and never reaches the deep code.
"""

from __future__ import annotations

import datetime
import json
import random
import string
import struct
from typing import Any, Dict, List, Optional, Sequence, Tuple

from dxlcli.protocol import (
    BROADCAST_ID,
    Instruction,
    InstructionPacket,
    StatusPacket,
    encode_fast_reply,
    encode_instruction,
    encode_status,
)
from dxlcli.protocol.parser import DEFAULT_MAX_LENGTH

HEADER = b"\xff\xff\xfd\x00"
SPRINKLES = (HEADER, b"\xff\xff\xfd\xfd", b"\xff\xff\xfd", b"\xff\xff", b"\xff", b"\xfd", b"\x00", b"\x55", b"\xfe")
INSTRUCTIONS = [int(i) for i in Instruction if i != Instruction.STATUS]


def _length(rng: random.Random, mean: int, cap: int) -> int:
    """Mostly short, now and then long: geometric with ``mean``, at most ``cap``."""
    value = rng.expovariate(1.0 / mean)
    return int(value) if value < cap else cap  # hypothesis' Random may give inf


def _bytes(rng: random.Random, n: int) -> bytes:
    return rng.getrandbits(8 * n).to_bytes(n, "little") if n else b""


# ---------------------------------------------------------------- wire bytes
def packet_bytes(rng: random.Random) -> bytes:
    """One valid packet: instruction, status (often needing stuffing) or fast reply."""
    choice = rng.random()
    params = _bytes(rng, _length(rng, 8, 60))
    if rng.random() < 0.3:  # force stuffing: FF FF FD inside the parameters
        at = rng.randrange(len(params) + 1)
        params = params[:at] + b"\xff\xff\xfd" + params[at:]
    if choice < 0.4:
        servo_id = rng.choice([rng.randrange(253), BROADCAST_ID])
        return encode_instruction(InstructionPacket(servo_id, rng.choice(INSTRUCTIONS), params))
    if choice < 0.85:
        return encode_status(StatusPacket(rng.randrange(253), rng.randrange(256), params))
    slots = [(rng.randrange(253), rng.randrange(256), _bytes(rng, rng.randrange(5))) for _ in range(rng.randrange(1, 5))]
    return encode_fast_reply(slots)


def mutate_bytes(rng: random.Random, data: bytes, count: int) -> bytes:
    """``count`` edits: flip, insert, delete, truncate, duplicate, set a length field."""
    buf = bytearray(data)
    for _ in range(count):
        op = rng.randrange(7)
        if op == 0 and buf:
            buf[rng.randrange(len(buf))] ^= 1 << rng.randrange(8)
        elif op == 1:
            at = rng.randrange(len(buf) + 1)
            buf[at:at] = rng.choice([_bytes(rng, rng.randrange(1, 4)), rng.choice(SPRINKLES)])
        elif op == 2 and buf:
            at = rng.randrange(len(buf))
            del buf[at : at + rng.randrange(1, 8)]
        elif op == 3 and buf:
            del buf[rng.randrange(len(buf)) :]
        elif op == 4 and buf:
            at = rng.randrange(len(buf))
            piece = buf[at : at + rng.randrange(1, 20)]
            where = rng.randrange(len(buf) + 1)
            buf[where:where] = piece
        elif op == 5 and len(buf) >= 7:
            idx = bytes(buf).find(HEADER)
            if idx >= 0 and idx + 7 <= len(buf):
                buf[idx + 5 : idx + 7] = struct.pack("<H", rng.choice([0, 1, 2, 3, 4, rng.randrange(65536), len(buf) - idx - 7 + rng.randrange(-3, 4) & 0xFFFF]))
        elif op == 6 and buf:
            buf[rng.randrange(len(buf))] = rng.choice([0xFF, 0xFD, 0x00, 0x55, 0xFE])
    return bytes(buf)


def parser_input(rng: random.Random) -> Tuple[bytes, List[int], int]:
    """(stream, chunk cut points, max_length) for ``check_parser``."""
    mode = rng.random()
    if mode < 0.2:
        data = _bytes(rng, _length(rng, 60, 2000))
    elif mode < 0.45:
        parts = []
        for _ in range(rng.randrange(1, 12)):
            parts.append(rng.choice(SPRINKLES) if rng.random() < 0.5 else _bytes(rng, _length(rng, 6, 40)))
        data = b"".join(parts)
    else:
        parts = []
        for _ in range(rng.randrange(1, 7)):
            if rng.random() < 0.3:
                parts.append(_bytes(rng, _length(rng, 4, 30)))
            parts.append(packet_bytes(rng))
        data = mutate_bytes(rng, b"".join(parts), rng.choice([0, 0, 1, 1, 2, 3, 6]))
    if len(data) and rng.random() < 0.15 and len(data) < 200:
        cuts = list(range(1, len(data)))  # byte by byte
    else:
        cuts = [rng.randrange(len(data) + 1) for _ in range(rng.randrange(0, 6))]
    max_length = rng.choice([DEFAULT_MAX_LENGTH, DEFAULT_MAX_LENGTH, 4096, 4096, 3, 4, 10, 64])
    return data, cuts, max_length


def status_reply_input(rng: random.Random) -> Tuple[bytes, Optional[int], Optional[int], int]:
    """(bytes, servo_id or None, data length or None, max_length) for ``helpers.check_status_paths``:
    what a unicast read brings back. Mostly one status packet (clean, often stuffed; some from
    ID 0xFE sent unstuffed), then now and then mutated, cut, followed by stray bytes, or
    checked against another ID or data length than it carries."""
    servo_id = rng.choice([rng.randrange(253), rng.randrange(253), BROADCAST_ID, 0, 252])
    params = _bytes(rng, _length(rng, 4, 40))
    for _ in range(rng.choice([0, 0, 1, 2])):  # FF FF FD inside: stuffed on the wire
        at = rng.randrange(len(params) + 1)
        params = params[:at] + rng.choice([b"\xff\xff\xfd", b"\xff\xff\xfd\xfd", b"\xff\xff"]) + params[at:]
    error = rng.choice([0, 0, 0, 0x80, rng.randrange(1, 8), rng.randrange(256)])
    stuffing = servo_id != BROADCAST_ID or rng.random() < 0.5
    raw = encode_status(StatusPacket(servo_id, error, params), stuffing=stuffing)
    if rng.random() < 0.4:
        raw = mutate_bytes(rng, raw, rng.choice([1, 1, 2, 4]))
    if rng.random() < 0.2:
        raw += rng.choice([_bytes(rng, rng.randrange(1, 12)), rng.choice(SPRINKLES), encode_status(StatusPacket(servo_id, 0, b"\x00"))])
    asked_id = None if rng.random() < 0.85 else rng.randrange(256)
    data_length = None if rng.random() < 0.8 else rng.choice([0, len(params), len(params) + 1, max(0, len(params) - 1)])
    max_length = rng.choice([DEFAULT_MAX_LENGTH, 4096, 4096, 64, 10, 4])
    return raw, asked_id, data_length, max_length


def fast_split_input(rng: random.Random) -> Tuple[bytes, Optional[List[int]]]:
    """(bytes, lengths or None) for ``check_fast_split``."""
    slots = [(rng.randrange(253), rng.randrange(256), _bytes(rng, rng.randrange(6))) for _ in range(rng.randrange(1, 6))]
    raw = encode_fast_reply(slots)
    if rng.random() < 0.3:
        raw = _bytes(rng, _length(rng, 20, 200))
    raw = mutate_bytes(rng, raw, rng.choice([0, 1, 2, 4]))
    lengths = None if rng.random() < 0.4 else [len(d) if rng.random() < 0.9 else rng.randrange(8) for _, _, d in slots]
    return raw, lengths


# ---------------------------------------------------------------- hex text
HEX_ALPHABET = "0123456789abcdefABCDEF" * 3 + " ,;:[]{}\t\r\n" + "xX0x" + "gGzZ-_.#'\"\\/"
ODD_CHARS = "\u2028\u2029\x85\x0b\x0c\x1c\x1d\x1e\x00\ufeff\u00a0\u3000é中🙂"


def hex_input(rng: random.Random) -> Tuple[str, Optional[bytes]]:
    """(text, the bytes it must read as, or None when it may be refused)."""
    mode = rng.random()
    if mode < 0.35:
        chars = []
        for _ in range(_length(rng, 20, 400)):
            roll = rng.random()
            chars.append(rng.choice(ODD_CHARS) if roll < 0.03 else chr(rng.randrange(0x20, 0x2FFF)) if roll < 0.06 else rng.choice(HEX_ALPHABET))
        return "".join(chars), None
    data = _bytes(rng, _length(rng, 12, 300))
    style = rng.randrange(5)
    if style == 0:
        text = " ".join(f"{b:02X}" for b in data)
    elif style == 1:
        text = data.hex()
    elif style == 2:
        text = ", ".join(f"0x{b:02x}" if rng.random() < 0.8 else f"0x{b:x}" for b in data)
        if rng.random() < 0.5:
            text = "[" + text + "]"
    elif style == 3:
        tokens = [f"{b:02x}" for b in data]
        lines, line = [], []
        for token in tokens:
            line.append(token)
            if rng.random() < 0.1:
                lines.append(rng.choice([" ", ":", ";", "\t"]).join(line))
                line = []
        lines.append(" ".join(line))
        text = rng.choice(["\n", "\r\n", "\r"]).join(lines)
    else:
        text = "{" + ";".join(f"{b:02X}" for b in data) + "}"
    if mode < 0.7:
        return text, data
    chars = list(text)
    for _ in range(rng.randrange(1, 4)):
        op = rng.randrange(3)
        if op == 0 and chars:
            chars[rng.randrange(len(chars))] = rng.choice(HEX_ALPHABET + ODD_CHARS)
        elif op == 1:
            chars.insert(rng.randrange(len(chars) + 1), rng.choice(HEX_ALPHABET + ODD_CHARS))
        elif chars:
            del chars[rng.randrange(len(chars))]
    return "".join(chars), None


# ---------------------------------------------------------------- YAML documents
_MODELS: List[str] = []
_ITEMS: List[str] = []


def _names() -> Tuple[List[str], List[str]]:
    if not _MODELS:
        from dxlcli.registry import get_registry

        registry = get_registry()
        _MODELS.extend(registry.names())
        _ITEMS.extend(item.name for item in registry.model("XM430-W350").items)
    return _MODELS, _ITEMS


RATES: List[Any] = [57600, 1000000, 115200, 9600, 2000000, 4500000, "1M", "57.6k", "4.5M", "57600bps", "1 M", 0, -1, 1.5, "fast", None, 10**12, "1e3", 1e400]


def scalar(rng: random.Random, depth: int = 0) -> Any:
    """A YAML value of any kind, plausible ones weighted up."""
    roll = rng.random()
    models, items = _names()
    if roll < 0.25:
        return rng.choice([0, 1, 2, 3, 7, 100, 252, 253, 254, 255, 2048, 4095, -1, -2048, 2**31, 2**32, 2**63, 2**64])
    if roll < 0.35:
        return rng.randrange(-(2**40), 2**40)
    if roll < 0.42:
        return rng.choice(RATES)
    if roll < 0.5:
        return rng.choice(["30rpm", "30 rpm", "1.5rpm", "90deg", "-45 deg", "12V", "3.3mA", "50%", "0x10", "0b101", "1_000", "0o17", "+5", "rpm", "", " ", "~"])
    if roll < 0.56:
        return rng.choice(models + ["XM430", "xm430-w350", "XM430W350", "1020", "nope"])
    if roll < 0.6:
        return rng.choice(items)
    if roll < 0.66:
        return rng.choice([True, False, None, 0.5, -0.0, float("inf"), float("nan"), 1e-300, 3.0])
    if roll < 0.7:
        return "".join(rng.choice(string.printable + "é中\u2028") for _ in range(rng.randrange(12)))
    if roll < 0.72:
        return rng.choice([datetime.date(2001, 12, 14), datetime.datetime(2020, 1, 1, 12, 0), b"\x00\xff", {"a", "b"}, frozenset()])
    if roll < 0.721:
        return 10 ** rng.randrange(20, 4000)  # huge (the text form past the 4300-digit limit is a YAML_TOKENS entry)
    if depth < 3 and roll < 0.85:
        return [scalar(rng, depth + 1) for _ in range(rng.randrange(4))]
    if depth < 3:
        return {key(rng): scalar(rng, depth + 1) for _ in range(rng.randrange(4))}
    return rng.randrange(300)


def key(rng: random.Random) -> Any:
    roll = rng.random()
    if roll < 0.6:
        return rng.choice(_names()[1])
    if roll < 0.8:
        return rng.choice(["id", "model", "items", "baud", "port", "search", "values", "firmware", "ignore_writes", "value", "from", "assign", "bus", "servos", "defaults", "new_servos", "dxlcli_dump", "model_number"])
    return rng.choice([1, 0, -1, True, None, 2.5, "x", "", "ID ", "goal_position", "GOAL POSITION", datetime.date(2000, 1, 1)])


def name_key(rng: random.Random, good: Any, p_bad: float = 0.1) -> Any:
    """A mapping key: usually ``good``, sometimes any hashable key."""
    return key(rng) if rng.random() < p_bad else good


def maybe(rng: random.Random, good: Any, p_bad: float = 0.15) -> Any:
    return scalar(rng) if rng.random() < p_bad else good


def plan_doc(rng: random.Random) -> Dict[Any, Any]:
    models, items = _names()
    doc: Dict[Any, Any] = {}
    if rng.random() < 0.7:
        bus: Dict[Any, Any] = {}
        if rng.random() < 0.5:
            bus["port"] = maybe(rng, rng.choice(["sim://", "sim://arm.yaml", "/dev/ttyUSB0", "COM3"]))
        if rng.random() < 0.7:
            bus["baud"] = rng.choice(RATES) if rng.random() < 0.3 else rng.choice([57600, 1000000, "1M"])
        if rng.random() < 0.5:
            bus["search"] = maybe(rng, [rng.choice(RATES) for _ in range(rng.randrange(4))])
        if rng.random() < 0.1:
            bus[key(rng)] = scalar(rng)
        doc["bus"] = maybe(rng, bus, 0.05)
    if rng.random() < 0.5:
        doc["defaults"] = maybe(rng, {rng.choice(items): maybe(rng, rng.randrange(300)) for _ in range(rng.randrange(4))}, 0.1)
    servos = []
    for _ in range(rng.randrange(0, 6)):
        servo: Dict[Any, Any] = {}
        if rng.random() < 0.95:
            servo["id"] = maybe(rng, rng.randrange(10))
        if rng.random() < 0.95:
            servo["model"] = maybe(rng, rng.choice(models[:8] + ["XM430-W350", "XL430-W250", "XM540-W270"]), 0.1)
        if rng.random() < 0.8:
            servo["items"] = maybe(rng, {name_key(rng, rng.choice(items)): maybe(rng, rng.randrange(4096), 0.3) for _ in range(rng.randrange(5))}, 0.1)
        if rng.random() < 0.05:
            servo[key(rng)] = scalar(rng)
        servos.append(maybe(rng, servo, 0.05))
    doc["servos"] = maybe(rng, servos, 0.05) if rng.random() < 0.95 else None
    if rng.random() < 0.25:
        new: Dict[Any, Any] = {"assign": maybe(rng, [maybe(rng, rng.randrange(10)) for _ in range(rng.randrange(4))])}
        if rng.random() < 0.6:
            new["from"] = maybe(rng, {"id": maybe(rng, 1), "baud": maybe(rng, 57600)})
        doc["new_servos"] = maybe(rng, new, 0.1)
    if rng.random() < 0.05:
        doc[key(rng)] = scalar(rng)
    return doc


def bus_doc(rng: random.Random) -> Dict[Any, Any]:
    models, items = _names()
    servos = []
    for _ in range(rng.randrange(0, 5)):
        servo: Dict[Any, Any] = {}
        if rng.random() < 0.95:
            servo["id"] = maybe(rng, rng.randrange(10))
        if rng.random() < 0.95:
            servo["model"] = maybe(rng, rng.choice(models[:8] + ["XM430-W350", "XL430-W250", "XM540-W270"]), 0.1)
        if rng.random() < 0.6:
            servo["baud"] = rng.choice(RATES) if rng.random() < 0.4 else rng.choice([57600, 1000000])
        if rng.random() < 0.2:
            servo["firmware"] = maybe(rng, rng.randrange(60), 0.3)
        if rng.random() < 0.4:
            servo["values"] = maybe(rng, {name_key(rng, rng.choice(items)): maybe(rng, rng.randrange(4096), 0.3) for _ in range(rng.randrange(5))}, 0.1)
        if rng.random() < 0.1:
            servo["ignore_writes"] = maybe(rng, True)
        if rng.random() < 0.05:
            servo[key(rng)] = scalar(rng)
        servos.append(maybe(rng, servo, 0.05))
    doc: Dict[Any, Any] = {"servos": maybe(rng, servos, 0.05)}
    if rng.random() < 0.05:
        doc[key(rng)] = scalar(rng)
    return doc


def dump_doc(rng: random.Random) -> Dict[Any, Any]:
    models, items = _names()
    servos = []
    for _ in range(rng.randrange(0, 4)):
        names = [name_key(rng, rng.choice(items)) for _ in range(rng.randrange(6))]
        if rng.random() < 0.4:  # a JSON dump: full records per item
            values: Any = {n: maybe(rng, {"value": maybe(rng, rng.randrange(4096), 0.2), "address": rng.randrange(200)}, 0.1) for n in names}
        else:
            values = {n: maybe(rng, rng.randrange(4096), 0.2) for n in names}
        servo = {"id": maybe(rng, rng.randrange(10)), "model": maybe(rng, rng.choice(models)), "model_number": maybe(rng, 1020), "items": maybe(rng, values, 0.05)}
        for name in list(servo):
            if rng.random() < 0.05:
                del servo[name]
        servos.append(maybe(rng, servo, 0.05))
    doc: Dict[Any, Any] = {"dxlcli_dump": maybe(rng, 1, 0.1), "servos": maybe(rng, servos, 0.05)}
    if rng.random() < 0.1:
        doc[key(rng)] = scalar(rng)
    return doc


YAML_TOKENS = [":", ": ", "-", "- ", "[", "]", "{", "}", ",", "#", "&a ", "*a", "!!set ", "!!binary ", "!!python/object:os.system ", "? ", "|", ">", "'", '"', "\t", "\n", "\n  ", "%YAML 1.1\n", "---\n", "...\n", "<<: *a\n", "\x00", "\ufeff", "\\", "@", "`", " " + "9" * 4400]


def hostile_yaml(rng: random.Random) -> str:
    """Shapes that attack a YAML loader: alias fan-out, self reference, deep nesting, long keys."""
    roll = rng.randrange(5)
    if roll == 0:  # alias fan-out ("billion laughs"), kept small enough to finish
        levels, width = rng.randrange(1, 5), rng.randrange(2, 8)
        lines = ["a0: &a0 [" + ",".join(["1"] * width) + "]"]
        for i in range(1, levels):
            lines.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * width) + "]")
        lines.append(f"servos: [*a{levels - 1}]")
        return "\n".join(lines) + "\n"
    if roll == 1:  # a node that contains itself
        return rng.choice(["a: &a [*a]\n", "servos: &s [*s]\n", "&m {servos: *m}\n", "dxlcli_dump: 1\nservos: &s [{id: 1, items: {x: *s}}]\n"])
    if roll == 2:  # deep nesting
        depth = rng.randrange(10, 1500)
        return "servos: " + "[" * depth + "]" * depth + "\n"
    if roll == 3:  # non-hashable keys
        return rng.choice(["? !!set {a}\n: 1\n", "servos:\n  - ? [1]\n    : 2\n", "servos:\n  - {? {a: 1} : 2}\n", "? !!binary AAAA\n: 1\n"])
    return "servos:\n" + "".join(f"  - {{id: {i}, model: XM430-W350}}\n" for i in range(rng.randrange(1, 300)))


def _dumper() -> Any:
    import yaml

    return getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml when present: 10x faster


_DUMPER = _dumper()


def yaml_text(rng: random.Random, doc: Any) -> str:
    """``doc`` as YAML (block or flow style) or JSON, then 0-4 edits with YAML syntax."""
    import yaml

    try:
        if rng.random() < 0.15:
            text = json.dumps(doc, default=str)
        else:
            text = yaml.dump(doc, Dumper=_DUMPER, sort_keys=False, default_flow_style=rng.choice([False, None, True]), allow_unicode=rng.random() < 0.5, width=rng.choice([80, 10**6]))
    except (ValueError, TypeError, yaml.YAMLError):
        text = repr(doc)
    chars = list(text)
    for _ in range(rng.choice([0, 0, 0, 1, 1, 2, 4])):
        op = rng.randrange(4)
        at = rng.randrange(len(chars) + 1)
        if op == 0:
            chars[at:at] = list(rng.choice(YAML_TOKENS))
        elif op == 1 and chars:
            del chars[at : at + rng.randrange(1, 6)]
        elif op == 2 and chars:
            chars[min(at, len(chars) - 1)] = rng.choice(string.printable)
        else:
            start = rng.randrange(len(chars) + 1)
            chars[at:at] = chars[start : start + rng.randrange(1, 30)]
    return "".join(chars)


def document_text(rng: random.Random, kind: str) -> "str | bytes":
    """Text (sometimes raw bytes) for a plan, bus file or dump loader."""
    roll = rng.random()
    if roll < 0.01:
        return hostile_yaml(rng)
    if roll < 0.04:
        return "".join(rng.choice(YAML_TOKENS + list(string.printable)) for _ in range(_length(rng, 40, 400)))
    if roll < 0.05:
        return _bytes(rng, _length(rng, 40, 300))  # not text at all
    doc = {"plan": plan_doc, "bus_file": bus_doc, "dump": dump_doc}[kind](rng)
    text = yaml_text(rng, doc)
    if roll < 0.06:
        return text.encode("utf-8") + b"\xff\xfe"  # ends in bytes that are not UTF-8
    return text


def inputs(target: str, rng: random.Random) -> Tuple[Any, ...]:
    """One input (the argument tuple after the path for file targets) for ``target``."""
    if target == "parser":
        return parser_input(rng)
    if target == "fast_split":
        return fast_split_input(rng)
    if target == "hex":
        return hex_input(rng)
    if target == "capture":
        return capture_input(rng)
    return (document_text(rng, target),)


def sample(target: str, seed: int, count: int) -> Sequence[Tuple[Any, ...]]:
    """``count`` inputs for ``target`` from ``seed`` (for quick looks and reproductions)."""
    rng = random.Random(seed)
    return [inputs(target, rng) for _ in range(count)]


# ---------------------------------------------------------------- captures
def _printable(part: bytes) -> str:
    return "".join(chr(b) if 32 <= b < 127 else "." for b in part)


def render_capture(rng: random.Random, data: bytes) -> Tuple[str, "str | bytes"]:
    """``data`` in one of the shapes ``open_capture`` reads: (the --format that names it, the capture)."""
    times = []
    clock = rng.random()
    for _ in data:
        clock += 1e-5 + (rng.random() * 1e-3 if rng.random() < 0.05 else 0.0)
        times.append(clock)
    shape = rng.randrange(9)
    if shape == 0:
        return "bin", data
    if shape == 1:
        return "hex", " ".join(f"{b:02X}" for b in data) + "\n"
    if shape == 2:  # xxd
        lines = [f"{i:08x}: " + " ".join(data[i : i + 16][j : j + 2].hex() for j in range(0, len(data[i : i + 16]), 2)).ljust(39) + "  " + _printable(data[i : i + 16]) for i in range(0, len(data), 16)]
        return "xxd", "\n".join(lines) + "\n"
    if shape == 3:  # hexdump -C
        lines = []
        for i in range(0, len(data), 16):
            part = data[i : i + 16]
            left, right = " ".join(f"{x:02x}" for x in part[:8]), " ".join(f"{x:02x}" for x in part[8:])
            lines.append(f"{i:08x}  {left:<23}  {right:<23}  |{_printable(part)}|")
        return "hexdump", "\n".join(lines + [f"{len(data):08x}"]) + "\n"
    if shape == 4:  # od -A x -t x1z
        lines = [f"{i:06x} " + " ".join(f"{x:02x}" for x in data[i : i + 16]).ljust(47) + "  >" + _printable(data[i : i + 16]) + "<" for i in range(0, len(data), 16)]
        return "auto", "\n".join(lines + [f"{len(data):06x}"]) + "\n"
    if shape == 5:  # Saleae Logic 2
        rows = ["name,type,start_time,duration,data"] + [f'"Async Serial","data",{t:.9f},1e-05,0x{x:02X}' for x, t in zip(data, times)]
        return "csv", "\n".join(rows) + "\n"
    if shape == 6:  # dxl sniff --save: several bytes a row
        rows = ["time,data"]
        for i in range(0, len(data), 7):
            rows.append(f"{times[i]:.6f}," + " ".join(f"{x:02X}" for x in data[i : i + 7]))
        return "csv", "\n".join(rows) + "\n"
    if shape == 7:  # sigrok-cli annotations
        return "auto", "\n".join(f"{int(t * 1e8)}-{int(t * 1e8) + 99} uart-1: {x:02X}" for x, t in zip(data, times)) + "\n"
    rows = ["Sample;Time;Decoder;Ann Row;Ann Class;Value"] + [f"{int(t * 1e8)};{t * 1000:.6f} ms;UART;RX data;RX data;{x:02X}" for x, t in zip(data, times)]
    return "auto", "\n".join(rows) + "\n"  # PulseView table


def capture_input(rng: random.Random) -> Tuple[bytes, str, Optional[bytes]]:
    """(capture bytes, --format, the bytes it must read as or None) for ``check_capture``."""
    data = parser_input(rng)[0][:600]
    fmt, content = render_capture(rng, data)
    raw = content if isinstance(content, bytes) else content.encode("utf-8")
    roll = rng.random()
    if roll < 0.45:  # clean, with its format named: must give the bytes back
        return raw, fmt, (data if fmt != "auto" and data else None)
    if roll < 0.6:
        return raw, "auto", None
    if roll < 0.7:
        return raw, rng.choice(["auto", "bin", "hex", "xxd", "hexdump", "csv", "nope"]), None
    if roll < 0.8:
        return _bytes(rng, _length(rng, 60, 1500)), rng.choice(["auto", "hex", "csv", "xxd"]), None
    if isinstance(content, str):
        text = list(content)
        for _ in range(rng.randrange(1, 6)):
            at = rng.randrange(len(text) + 1)
            op = rng.randrange(4)
            if op == 0:
                text[at:at] = list(rng.choice([",", ";", "\t", ":", " ", "\n", "*\n", "0x", "-", "e", ".", "ms", "\r", "|", '"', "nan", "inf", "1e999", "2020-01-01T00:00:00", "\ufeff", "\x00"]))
            elif op == 1 and text:
                del text[at : at + rng.randrange(1, 8)]
            elif op == 2 and text:
                text[min(at, len(text) - 1)] = rng.choice(HEX_ALPHABET + ODD_CHARS)
            else:
                start = rng.randrange(len(text) + 1)
                text[at:at] = text[start : start + rng.randrange(1, 60)]
        raw = "".join(text).encode("utf-8", "surrogatepass")
    else:
        raw = mutate_bytes(rng, raw, 3)
    return raw, rng.choice([fmt, "auto", "auto"]), None
