"""What each fuzzed target promises, as checks that raise ``Violation`` when a promise breaks.

Shared by the short hypothesis runs in this folder and by ``bench/fuzz.py``
(the million-input runs). A target either returns normally or raises the one
error its contract allows (``InputError`` for readers and loaders; nothing at
all for the wire-byte parser); anything else is a crash, and an input that
runs past the time limit is a hang. ``run_one`` classifies one call; a crash
is named by its *signature* (exception type and the innermost dxlcli frame),
so a million inputs that hit one bug count as one bug, and ``KNOWN`` maps the
signatures of bugs already reported (each with a strict-xfail reproduction in
``test_known_bugs.py``) so the other fuzz tests stay green until they are fixed.
"""

from __future__ import annotations

import os
import signal
import threading
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Dict, Iterator, Optional, Sequence, Tuple

from dxlcli.errors import InputError
from dxlcli.protocol import BadFrame, Frame, crc16, split_fast_reply
from dxlcli.protocol.parser import DEFAULT_MAX_LENGTH, GARBAGE_FLUSH, StreamParser, parse_all

DXLCLI_DIR = str(Path(__file__).resolve().parents[2] / "dxlcli")


class Violation(AssertionError):
    """A target broke its contract without raising: bytes lost, a bad message, bad data accepted."""


class Hang(BaseException):
    """An input ran past the time limit (BaseException: the code under test must not swallow it)."""


# ---------------------------------------------------------------- time guard
@contextmanager
def time_limit(seconds: Optional[float]) -> Iterator[None]:
    """Raise ``Hang`` in the calling thread after ``seconds`` (POSIX main thread; elsewhere a no-op)."""
    usable = (
        seconds
        and hasattr(signal, "setitimer")
        and threading.current_thread() is threading.main_thread()
    )
    if not usable:
        yield
        return

    def expired(signum, frame):  # noqa: ARG001
        raise Hang(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


# ---------------------------------------------------------------- outcomes
@dataclass
class Outcome:
    kind: str  # ok | rejected | violation | crash | hang
    seconds: float
    signature: Optional[str] = None  # crashes and violations: what identifies the bug
    message: str = ""
    known: Optional[str] = None  # the KNOWN bug id when the signature is a reported one


def signature_of(error: BaseException) -> str:
    """``Type@module.py:function`` of the innermost dxlcli frame (the outermost frame if none)."""
    frames = traceback.extract_tb(error.__traceback__)
    ours = [f for f in frames if f.filename.startswith(DXLCLI_DIR)]
    frame = (ours or frames or [None])[-1]
    if frame is None:
        return type(error).__name__
    where = os.path.relpath(frame.filename, os.path.dirname(DXLCLI_DIR)) if frame.filename.startswith(DXLCLI_DIR) else os.path.basename(frame.filename)
    return f"{type(error).__name__}@{where}:{frame.name}"


def run_one(target: str, check: Callable[..., str], *args: Any, limit_s: Optional[float] = None) -> Outcome:
    """Run ``check(*args)`` under the time limit and classify what happened."""
    start = time.perf_counter()
    try:
        with time_limit(limit_s):
            kind = check(*args)
        return Outcome(kind, time.perf_counter() - start)
    except Hang as error:  # named by where it was running when the time ran out
        signature = signature_of(error)
        return Outcome("hang", time.perf_counter() - start, signature, str(error), KNOWN.get(f"{target}|{signature}"))
    except Violation as error:
        text = str(error)
        signature = "Violation:" + text.split(":", 1)[0]
        return Outcome("violation", time.perf_counter() - start, signature, text, KNOWN.get(f"{target}|{signature}"))
    except Exception as error:  # the point of fuzzing: anything else is a crash
        signature = signature_of(error)
        return Outcome("crash", time.perf_counter() - start, signature, f"{type(error).__name__}: {error}"[:300], KNOWN.get(f"{target}|{signature}"))


# ---------------------------------------------------------------- the wire-byte parser
def _accounted(data: bytes, events: Sequence[Any], how: str) -> None:
    """Every byte of ``data`` is in exactly one event, in order, and every Frame passed its CRC."""
    at = 0
    for event in events:
        if event.offset != at:
            raise Violation(f"parser bytes lost or repeated: {how}: event at offset {event.offset}, expected {at}")
        if not event.raw:
            raise Violation(f"parser empty event: {how}: {type(event).__name__} at {at}")
        if data[at : at + len(event.raw)] != event.raw:
            raise Violation(f"parser raw bytes differ from the stream: {how}: at offset {at}")
        if isinstance(event, Frame):
            raw = event.raw
            if crc16(raw[:-2]) != raw[-2] | (raw[-1] << 8):
                raise Violation(f"parser Frame failed its CRC: {how}: at offset {at}")
        elif not isinstance(event, BadFrame) or not event.reason:
            raise Violation(f"parser unexplained event: {how}: {event!r}"[:200])
        at += len(event.raw)
    if at != len(data):
        raise Violation(f"parser bytes lost at the end: {how}: events cover {at} of {len(data)} bytes")


def check_parser(data: bytes, cuts: Sequence[int] = (), max_length: int = DEFAULT_MAX_LENGTH) -> str:
    """Never raises; whole and chunked feeding both account for every byte once;
    the same events whatever the chunking (below ``GARBAGE_FLUSH``); ``wanted()`` >= 1."""
    whole = parse_all(data, max_length)
    _accounted(data, whole, "whole")
    parser = StreamParser(max_length)
    events = []
    last = 0
    for cut in sorted(set(c for c in cuts if 0 < c < len(data))) + [len(data)]:
        events += parser.feed(data[last:cut])
        last = cut
        if parser.wanted() < 1:
            raise Violation(f"parser wanted() < 1: after {cut} bytes")
    events += parser.close()
    _accounted(data, events, f"chunked at {sorted(set(cuts))[:8]}")
    if len(data) < GARBAGE_FLUSH and events != whole:
        raise Violation(f"parser chunking changed the events: cuts {sorted(set(cuts))[:8]}")
    return "ok"


def check_fast_split(data: bytes, lengths: Optional[Sequence[int]]) -> str:
    """``split_fast_reply`` never raises on bytes; every slot it calls good passed its CRC."""
    reply = split_fast_reply(data, lengths)
    for slot in reply.slots:
        if slot.crc_ok and slot.crc_expected != slot.crc_received:
            raise Violation(f"fast split slot marked good with a CRC mismatch: {data!r}"[:200])
    return "ok"


# ---------------------------------------------------------------- readers
def _one_line(error: InputError, what: str) -> None:
    text = str(error)
    if not text.strip():
        raise Violation(f"{what} empty error message")
    if len(text.splitlines()) != 1:
        raise Violation(f"{what} message is not one line: {text!r}"[:200])


def check_hex(text: str, expected: Optional[bytes] = None) -> str:
    """``parse_hex``: bytes, or InputError with a one-line message; ``expected`` when given."""
    from dxlcli.capture.hextext import parse_hex, parse_hex_token

    try:
        data = parse_hex(text)
    except InputError as error:
        _one_line(error, "hex")
        if expected is not None:
            raise Violation(f"hex refused valid text: {text!r}: {error}"[:200])
        data = None
    if data is not None and not isinstance(data, bytes):
        raise Violation(f"hex returned something else: {type(data).__name__}")
    if expected is not None and data != expected:
        raise Violation(f"hex read wrong bytes: {text!r}"[:200])
    try:
        token = parse_hex_token(text)
    except InputError as error:
        _one_line(error, "hex token")
        if data:
            raise Violation(f"hex token refused text that parse_hex read: {text!r}"[:200])
        return "rejected"
    if token != data:
        raise Violation(f"hex token and parse_hex disagree: {text!r}"[:200])
    return "ok"


def check_capture(data: bytes, fmt: str, expected: Optional[bytes] = None) -> str:
    """``open_capture`` + its chunks + ``iter_records``: the bytes (``expected`` when given) with sane
    time marks, or InputError with a one-line message; the records never raise on wire bytes."""
    import io
    import math

    from dxlcli.capture.detect import open_capture
    from dxlcli.capture.pairing import iter_records

    got = bytearray()

    def chunks():
        for chunk, marks in capture.chunks():
            if not isinstance(chunk, bytes):
                raise Violation(f"capture chunk is not bytes: {type(chunk).__name__}")
            for offset, when in marks or ():
                if not (isinstance(offset, int) and 0 <= offset <= len(chunk)) or not math.isfinite(when):
                    raise Violation(f"capture bad time mark: ({offset!r}, {when!r}) in a chunk of {len(chunk)} bytes")
            got.extend(chunk)
            yield chunk, marks

    try:
        capture = open_capture(io.BytesIO(data), fmt, "capture.txt")
        for _ in iter_records(chunks()):
            pass
    except InputError as error:
        _one_line(error, "capture")
        if expected is not None:
            raise Violation(f"capture refused a clean {fmt} capture: {error}"[:200])
        return "rejected"
    if expected is not None and bytes(got) != expected:
        raise Violation(f"capture read other bytes than a clean {fmt} capture holds: {len(got)} bytes, expected {len(expected)}")
    if fmt == "bin" and bytes(got) != data:
        raise Violation("capture binary bytes changed")
    return "ok"


# ---------------------------------------------------------------- loaders
def _names_file(error: InputError, name: str, what: str) -> None:
    text = str(error)
    if not text.strip():
        raise Violation(f"{what} empty error message")
    if name not in text.splitlines()[0]:
        raise Violation(f"{what} message does not name the file: {text!r}"[:200])
    if "Traceback" in text or " object at 0x" in text:
        raise Violation(f"{what} message leaks internals: {text!r}"[:200])


def _whole(value: Any, low: int, high: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and low <= value <= high


def check_plan_text(text: str, name: str = "plan.yaml") -> str:
    """``parse_plan``: a Plan whose fields are of the right kind, or InputError naming the file."""
    from dxlcli.ops.plan import parse_plan

    try:
        plan = parse_plan(text, name)
    except InputError as error:
        _names_file(error, name, "plan")
        return "rejected"
    _check_plan(plan)
    return "ok"


def _check_plan(plan: Any) -> None:
    """An accepted plan holds only values the bus can use: IDs 0..252, rates some DYNAMIXEL has."""
    from dxlcli.ops.plan import Plan
    from dxlcli.ops.targets import DYNAMIXEL_RATES

    if not isinstance(plan, Plan):
        raise Violation(f"plan loader returned something else: {type(plan).__name__}")
    if plan.baud not in DYNAMIXEL_RATES or not all(r in DYNAMIXEL_RATES for r in plan.search):
        raise Violation(f"plan accepted a bad rate: baud {plan.baud!r}, search {plan.search!r}"[:200])
    if plan.port is not None and not isinstance(plan.port, str):
        raise Violation(f"plan accepted a port that is not text: {plan.port!r}"[:200])
    for servo in plan.servos:
        if not _whole(servo.servo_id, 0, 252):
            raise Violation(f"plan accepted a bad servo id: {servo.servo_id!r}"[:200])
        for entry in servo.items:
            if not _whole(entry.value, -(1 << 63), 1 << 64):
                raise Violation(f"plan accepted a bad item value: {entry.value!r}"[:200])
    if not _whole(plan.new_from.get("id"), 0, 252) or plan.new_from.get("baud") not in DYNAMIXEL_RATES:
        raise Violation(f"plan accepted a bad new_servos.from: {plan.new_from!r}"[:200])
    if not all(_whole(i, 0, 252) for i in plan.new_assign):
        raise Violation(f"plan accepted a bad new_servos.assign: {plan.new_assign!r}"[:200])


def check_plan_file(path: Path) -> str:
    """``load_plan`` on a file of any bytes: a Plan, or InputError naming the file."""
    from dxlcli.ops.plan import load_plan

    try:
        plan = load_plan(path)
    except InputError as error:
        _names_file(error, str(path), "plan file")
        return "rejected"
    _check_plan(plan)
    return "ok"


def check_bus_file(path: Path) -> str:
    """``busfile.load_bus_file``: a SimBus of valid servos, or InputError naming the file."""
    from dxlcli.sim.busfile import load_bus_file
    from dxlcli.sim.world import SimBus

    try:
        bus = load_bus_file(path)
    except InputError as error:
        _names_file(error, str(path), "bus file")
        return "rejected"
    if not isinstance(bus, SimBus):
        raise Violation(f"bus file loader returned something else: {type(bus).__name__}")
    for servo in bus.servos:
        if not _whole(servo.servo_id, 0, 252) or servo.baud <= 0:
            raise Violation(f"bus file accepted a servo that can never answer: ID {servo.servo_id!r} at {servo.baud!r} bps")
    return "ok"


def check_dump_file(path: Path) -> str:
    """``restore.load_dump``: a dump document, or InputError naming the file."""
    from dxlcli.ops.restore import load_dump

    try:
        data = load_dump(path)
    except InputError as error:
        _names_file(error, str(path), "dump")
        return "rejected"
    if not isinstance(data, dict) or not isinstance(data.get("servos"), list):
        raise Violation(f"dump loader returned something else: {type(data).__name__}")
    for servo in data["servos"]:
        if not isinstance(servo, dict) or not isinstance(servo.get("id"), int) or not isinstance(servo.get("items"), dict):
            raise Violation(f"dump accepted a bad servo entry: {servo!r}"[:200])
    return "ok"


# ---------------------------------------------------------------- known bugs
@dataclass(frozen=True)
class Bug:
    """A reported bug outside tests/fuzz: where, what, the smallest input that shows it, and the
    ``target|signature`` keys under which the fuzzers meet it."""

    where: str
    summary: str
    reproductions: Tuple[Tuple[str, Any], ...]  # (target, input: file content or check arguments)
    signatures: Tuple[str, ...]


_SERVO = "servos:\n  - {id: 1, model: XM430-W350}\n"
_DEEP = "servos: " + "[" * 1200 + "]" * 1200 + "\n"

# Bugs the fuzzers met in their first runs and that were fixed in the tree before the final
# runs: their reproductions stay as regression tests (test_known_bugs.py), never tolerated.
FIXED: Dict[str, Bug] = {
    "B1": Bug("dxlcli/ops/plan.py parse_plan", "a list or mapping in new_servos.assign raises TypeError (unhashable) instead of InputError",
              (("plan", _SERVO + "new_servos: {assign: [[1]]}\n"),),
              ("plan|TypeError@dxlcli/ops/plan.py:parse_plan",)),
    "B2": Bug("dxlcli/yamlfile.py load_with_lines", "a node that contains itself (a: &a [*a]) recurses in walk() until RecursionError",
              (("plan", "a: &a [*a]\n"), ("dump", "dxlcli_dump: 1\nservos: &s [*s]\n")),
              ("plan|RecursionError@dxlcli/yamlfile.py:walk", "plan|RecursionError@dxlcli/yamlfile.py:<listcomp>",
               "dump|RecursionError@dxlcli/yamlfile.py:walk", "dump|RecursionError@dxlcli/yamlfile.py:<listcomp>")),
    "B3": Bug("dxlcli/yamlfile.py load_with_lines, dxlcli/sim/busfile.py load_bus_file",
              "deep nesting (1200 '[') makes PyYAML raise RecursionError (not a YAMLError) after ~1 s",
              (("plan", _DEEP), ("bus_file", _DEEP)),
              ("plan|RecursionError@dxlcli/yamlfile.py:load_with_lines", "plan|Hang@dxlcli/yamlfile.py:load_with_lines",
               "dump|RecursionError@dxlcli/yamlfile.py:load_with_lines", "dump|Hang@dxlcli/yamlfile.py:load_with_lines",
               "bus_file|RecursionError@dxlcli/sim/busfile.py:load_bus_file", "bus_file|Hang@dxlcli/sim/busfile.py:load_bus_file")),
    "B4": Bug("dxlcli/yamlfile.py load_with_lines", "a !!set key (? !!set {a}) raises TypeError (unhashable), the check only refuses list and dict keys",
              (("plan", "? !!set {a}\n: 1\n"), ("dump", "? !!set {a}\n: 1\n")),
              ("plan|TypeError@dxlcli/yamlfile.py:walk", "dump|TypeError@dxlcli/yamlfile.py:walk")),
    "B5": Bug("dxlcli/yamlfile.py walk, dxlcli/sim/busfile.py load_bus_file",
              "an integer of more than 4300 digits makes PyYAML's int() raise ValueError (Python >= 3.11, 3.10.7, 3.9.14)",
              (("plan", "servos: " + "9" * 4400 + "\n"), ("dump", "servos: " + "9" * 4400 + "\n"), ("bus_file", "servos: " + "9" * 4400 + "\n")),
              ("plan|ValueError@dxlcli/yamlfile.py:walk", "dump|ValueError@dxlcli/yamlfile.py:walk", "bus_file|ValueError@dxlcli/sim/busfile.py:load_bus_file")),
    "B6": Bug("dxlcli/sim/busfile.py load_bus_file", "a bus file that is not UTF-8 raises UnicodeDecodeError (only OSError is caught)",
              (("bus_file", b"servos: []\n\xff"),),
              ("bus_file|UnicodeDecodeError@dxlcli/sim/busfile.py:load_bus_file",)),
    "B7": Bug("dxlcli/yamlfile.py walk, dxlcli/sim/busfile.py load_bus_file",
              "PyYAML's timestamp constructor raises AttributeError on an explicit !!timestamp it cannot match",
              (("plan", "servos: !!timestamp '2020\n  -01-01'\n"), ("dump", "servos: !!timestamp '2020\n  -01-01'\n"), ("bus_file", "servos: !!timestamp '2020\n  -01-01'\n")),
              ("plan|AttributeError@dxlcli/yamlfile.py:walk", "dump|AttributeError@dxlcli/yamlfile.py:walk", "bus_file|AttributeError@dxlcli/sim/busfile.py:load_bus_file")),
    "B8": Bug("dxlcli/sim/world.py build_servos, dxlcli/sim/servo.py _store", "baud, firmware or a value of .inf raises OverflowError (int(inf)); only ValueError/TypeError are caught",
              (("bus_file", "servos:\n  - {id: 1, model: XM430-W350, baud: .inf}\n"), ("bus_file", "servos:\n  - {id: 1, model: XM430-W350, values: {Goal Position: .inf}}\n")),
              ("bus_file|OverflowError@dxlcli/sim/world.py:build_servos", "bus_file|OverflowError@dxlcli/sim/servo.py:_store")),
    "B9": Bug("dxlcli/sim/world.py build_servos (-> registry/table.py normalise)", "a values key that is not text (null, 5, 1.5) raises AttributeError in normalise()",
              (("bus_file", "servos:\n  - {id: 1, model: XM430-W350, values: {null: 1}}\n"),),
              ("bus_file|AttributeError@dxlcli/registry/table.py:normalise",)),
    "B10": Bug("dxlcli/sim/world.py build_servos", "unknown keys of mixed types (5 and 'x') make sorted() raise TypeError while building the message",
               (("bus_file", "servos:\n  - {id: 1, model: XM430-W350, 5: 1, x: 2}\n"),),
               ("bus_file|TypeError@dxlcli/sim/world.py:build_servos",)),
    "B11": Bug("dxlcli/sim/world.py build_servos", "values {ID: 255} or {Baud Rate: 99} are accepted: a servo at ID 255 or at 0 bps, which can never answer",
               (("bus_file", "servos:\n  - {id: 1, model: XM430-W350, values: {ID: 255}}\n"), ("bus_file", "servos:\n  - {id: 1, model: XM430-W350, values: {Baud Rate: 99}}\n")),
               ("bus_file|Violation:bus file accepted a servo that can never answer",)),
    "B12": Bug("dxlcli/ops/restore.py load_dump", "items mixing JSON records and plain values raise AttributeError (record.get on an int)",
               (("dump", "dxlcli_dump: 1\nservos:\n  - {id: 1, items: {LED: {value: 1}, Goal Position: 2}}\n"),),
               ("dump|AttributeError@dxlcli/ops/restore.py:<dictcomp>",)),
    "B13": Bug("dxlcli/ops/plan.py parse_plan", "bus.port that is not text (port: 7) is accepted and later used as a URL",
               (("plan", "bus: {port: 7}\n" + _SERVO),),
               ("plan|Violation:plan accepted a port that is not text",)),
    "B14": Bug("dxlcli/ops/plan.py parse_plan (search)", "bus.search takes any positive number (1e12 bps); only bus.baud is checked against the models",
               (("plan", "bus: {search: [1000000000000]}\n" + _SERVO),),
               ("plan|Violation:plan accepted a bad rate",)),
    "B15": Bug("dxlcli/ops/plan.py parse_plan (new_servos.from)", "new_servos.from.id is not checked: {id: x} is accepted and reaches the bus as an ID",
               (("plan", _SERVO + "new_servos: {from: {id: x}, assign: [1]}\n"),),
               ("plan|Violation:plan accepted a bad new_servos.from",)),
    "B16": Bug("dxlcli/ops/targets.py parse_baud", "an integer rate of 400 digits overflows float() -> int(inf) raises OverflowError",
               (("plan", "bus: {search: [1" + "0" * 400 + "]}\n" + _SERVO),),
               ("plan|OverflowError@dxlcli/ops/targets.py:parse_baud",)),
    "B17": Bug("dxlcli/registry/units.py _NUMBER_WITH_UNIT", "catastrophic regex backtracking: a value of n digits, a space and a digit takes O(n^2) (8000 digits: 3 s, 16000: 12 s; 1 MB: hours)",
               (("plan", "servos:\n  - {id: 1, model: XM430-W350, items: {Goal Position: '" + "9" * 12000 + " 9'}}\n"),),
               ("plan|Hang@dxlcli/registry/units.py:_parse_with_unit",)),
    "B18": Bug("dxlcli/protocol/parser.py _bad_crc/_header_at", "chunking changes the events: after a CRC failure, FF FF FD at the very end of a chunk is taken for a header before its 4th byte (FD: stuffing) arrives",
               (("parser", (b"\xff\xff\xfd\x00\xfe\x0b\x00\x02B\x97\xa1\x9f\x93v\x0f\xff\xff\xfd\xfdg\xc1", [18], DEFAULT_MAX_LENGTH)),),
               ("parser|Violation:parser chunking changed the events",)),
    "B19": Bug("dxlcli/capture/hexdump.py _line_bytes", "a dump line whose 16-bit word group has an odd number of digits raises ValueError in the byte swap",
               (("capture", (b"00000000: ffff fd00 fd                            -   .....\nfff fd00 fd                  :                -   .....\n", "xxd", None)),),
               ("capture|ValueError@dxlcli/capture/hexdump.py:_line_bytes",)),
    "B20": Bug("dxlcli/capture/logic_csv.py CsvChunks._time", "a time cell like 0.1e999 is taken as an infinite time (latencies become inf/nan)",
               (("capture", (b"time,data\n0.1,FF\n0.1e999,FD\n", "csv", None)),),
               ("capture|Violation:capture bad time mark",)),
    "B21": Bug("dxlcli/capture/hexdump.py", "an xxd line whose text column starts with two hex digits and '|' (bytes 34 43 7C: '4C|...') gives one byte too many: '4C' is read as data",
               (("capture", (b"00000000: 3443 7c00 0000 0000 0000 0000 0000 0000  4C|.............\n", "xxd", b"4C|" + bytes(13))),),
               ("capture|Violation:capture read other bytes than a clean xxd capture holds",)),
    "B22": Bug("dxlcli/ops/plan.py parse_plan (new_servos.from.baud)", "new_servos.from.baud takes any positive number (123 or 2**64 bps); "
               "bus.baud and bus.search are checked against the DYNAMIXEL rates, this one is not",
               (("plan", _SERVO + "new_servos: {from: {baud: 123}, assign: [1]}\n"), ("plan", _SERVO + "new_servos: {from: {baud: 18446744073709551616}, assign: [1]}\n")),
               ("plan|Violation:plan accepted a bad new_servos.from",)),
}

# Bugs open now: tolerated by the random fuzz tests (by signature), reproduced by strict xfails.
BUGS: Dict[str, Bug] = {}

# "target|signature" -> bug id. Each bug has strict-xfail reproductions in test_known_bugs.py;
# when its owner fixes one, that test XPASSes (fails), and its entry in BUGS goes too.
KNOWN: Dict[str, str] = {key: bug_id for bug_id, bug in BUGS.items() for key in bug.signatures}


def write_file(path: Path, content: "str | bytes") -> Path:
    """Write ``content`` (text as UTF-8) to ``path``; return it."""
    path.write_bytes(content.encode("utf-8", "surrogatepass") if isinstance(content, str) else content)
    return path


def check_content(target: str, content: Any, path: Path) -> str:
    """Run ``target``'s check on one reproduction: a file's content (written to ``path``) or check arguments."""
    files = {"plan": check_plan_file, "bus_file": check_bus_file, "dump": check_dump_file}
    if target in files:
        return files[target](write_file(path, content))
    return {"parser": check_parser, "fast_split": check_fast_split, "hex": check_hex, "capture": check_capture}[target](*content)


TARGETS: Dict[str, Tuple[str, Callable[..., str]]] = {
    "parser": ("StreamParser (dxlcli/protocol/parser.py)", check_parser),
    "fast_split": ("split_fast_reply (dxlcli/protocol/fast.py)", check_fast_split),
    "hex": ("parse_hex / parse_hex_token (dxlcli/capture/hextext.py)", check_hex),
    "capture": ("open_capture + chunks + iter_records (dxlcli/capture/)", check_capture),
    "plan": ("parse_plan / load_plan (dxlcli/ops/plan.py, yamlfile.py)", check_plan_text),
    "bus_file": ("load_bus_file (dxlcli/sim/world.py)", check_bus_file),
    "dump": ("load_dump (dxlcli/ops/restore.py, yamlfile.py)", check_dump_file),
}
