"""What every fuzz test asserts: the contract held, or the failure is a bug already reported."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any, Callable, List, Optional

from dxlcli.protocol import Event, Frame, StatusPacket, accel, encode_status
from dxlcli.protocol.parser import DEFAULT_MAX_LENGTH, clean_status, parse_all
from tests.fuzz import contracts
from tests.fuzz.contracts import Violation

LIMIT_S = 10.0  # an example that runs longer is a hang (the slowest honest one takes well under 1 s; a loaded machine stretches that)


def assert_holds(target: str, check: Callable[..., str], *args: Any) -> str:
    """Run one example; fail on a crash, violation or hang that ``contracts.KNOWN`` does not list."""
    outcome = contracts.run_one(target, check, *args, limit_s=LIMIT_S)
    if outcome.kind in ("ok", "rejected") or outcome.known:
        return outcome.kind
    raise AssertionError(f"{target}: {outcome.kind} {outcome.signature}: {outcome.message} (input: {args!r})"[:2000])


def _pure_python_events(stream: bytes, max_length: int) -> List[Event]:
    saved = accel.take_frames
    accel.take_frames = None
    try:
        return parse_all(stream, max_length)
    finally:
        accel.take_frames = saved


def _same_events(left: List[Event], right: List[Event]) -> bool:
    """Equal, and of the same classes with the same attributes (not only equal fields)."""
    if left != right:
        return False
    for a, b in zip(left, right):
        if type(a) is not type(b) or vars(a) != vars(b):
            return False
        if isinstance(a, Frame) and (type(a.packet) is not type(b.packet) or vars(a.packet) != vars(b.packet)):
            return False
    return True


def check_status_paths(
    stream: bytes, servo_id: Optional[int] = None, data_length: Optional[int] = None, max_length: int = DEFAULT_MAX_LENGTH
) -> str:
    """The three decoders of a reply agree: the parser (C speed-up, when the ``both_parsers``
    run has it on), the parser in pure Python, and the Bus's fast path ``clean_status``.

    The fast path may decline (None) but never differ: when it returns a packet, the
    parser's first event is a Frame at offset 0 holding an equal packet (same class,
    same fields) of the size asked. When that Frame holds a clean packet (its bytes are
    exactly what ``encode_status`` makes of it) from ``servo_id`` of the size asked,
    the fast path must take it. ``servo_id`` and ``data_length`` default to the
    stream's ID byte and the parser's packet's data length.
    """
    events = parse_all(stream, max_length)
    if accel.take_frames is not None and not _same_events(events, _pure_python_events(stream, max_length)):
        raise Violation("status paths: the C speed-up and pure Python give different events")
    first = events[0] if events else None
    expected = first.packet if isinstance(first, Frame) and isinstance(first.packet, StatusPacket) else None
    if servo_id is None:
        servo_id = stream[4] if len(stream) > 4 else 1
    if data_length is None:
        data_length = len(expected.params) if expected is not None else 0
    right_size = expected is not None and (expected.error & 0x7F != 0 or len(expected.params) == data_length)
    got = clean_status(stream, servo_id, data_length, max_length)
    if got is not None:
        if expected is None or expected.servo_id != servo_id:
            raise Violation(f"status paths: the fast path took {got!r} where the parser gives {first!r}"[:300])
        if type(got) is not StatusPacket or vars(got) != vars(expected):
            raise Violation(f"status paths: the fast path gives {got!r}, the parser {expected!r}"[:300])
        if not right_size:
            raise Violation(f"status paths: the fast path took {len(got.params)} data bytes, {data_length} asked")
    elif expected is not None and expected.servo_id == servo_id and right_size and first.raw == encode_status(expected):
        raise Violation(f"status paths: the fast path declined a clean status packet: {first.raw.hex(' ')}"[:300])
    return "ok"


def code_state() -> str:
    """The commit under test and how many tracked files differ from it (read-only git), for bench headers."""
    root = str(Path(__file__).resolve().parents[2])
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=10).stdout.splitlines()
    except (OSError, subprocess.SubprocessError):
        return "unknown (no git)"
    return f"commit {head or '?'}" + (f" + {len(dirty)} modified files" if dirty else "")
