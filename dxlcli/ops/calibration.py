"""Zero a joint: set Homing Offset so that Present Position reads a chosen value.

The e-manual (X series, Homing Offset(20)): Present Position = actual position
+ Homing Offset, range -1,044,479..1,044,479 (about +-255 turns). What that
means per Operating Mode:

- Position Control Mode (single turn): Present Position stays within one turn
  (0..4095 on X), the offset applied modulo a turn, and the firmware ignores
  an offset outside -1,024..1,024. So VALUE must be within one turn, the
  offset is the shortest one that gets there, and when that is more than a
  quarter turn it is refused (exit 2): turn the horn nearer, or zero it in
  Extended Position Control Mode.
- Every other mode (Extended Position, Current-based Position, Velocity,
  Current, PWM: multi-turn Present Position): the offset is exactly
  old + (VALUE - present), refused outside the item's range.

The change is made with torque off (Homing Offset is EEPROM) and torque back
on if it was on; the firmware then holds where the horn is (Goal Position =
Present Position), so the joint does not jump.
"""

from __future__ import annotations

from typing import Any, Dict, Optional

from dxlcli.errors import DeviceError, InputError, VerifyError
from dxlcli.ops.changes import Note, no_note, read_value, refuse_unreadable, torque_back_on, torque_off_if_on, write_verified
from dxlcli.ops.interrupts import finishing_step
from dxlcli.ops.records import change_record
from dxlcli.ops.session import Session
from dxlcli.registry import ControlTable, Item, check_range, parse_value


SINGLE_TURN_MODES = (3,)  # Position Control Mode: Present Position within one turn
SINGLE_TURN_OFFSET = 1024  # the e-manual: in Position Control Mode an offset outside -1024..1024 is ignored
TOLERANCE = 4  # position units Present Position may differ from VALUE after the change (encoder noise, a settling horn)


def centre(table: ControlTable) -> int:
    """The middle of the model's position range: 2048 on X series (Min..Max Position Limit's full span)."""
    low, high = table.find("Min Position Limit"), table.find("Max Position Limit")
    if low is not None and high is not None and low.min is not None and high.max is not None:
        return (low.min + high.max + 1) // 2
    return 2048


def ticks_per_turn(table: ControlTable) -> int:
    """Position units in one turn (4096 on X series)."""
    high = table.find("Max Position Limit")
    if high is not None and high.max is not None:
        return high.max + 1
    return 4096


def zero_joint(session: Session, servo_id: int, at: Optional[str] = None, clear: bool = False, note: Note = no_note) -> Dict[str, Any]:
    """Set ``servo_id``'s Homing Offset so that Present Position reads ``at`` (default the model's centre),
    or with ``clear`` set it to 0.

    ``at`` is text as `dxl write` takes it for Present Position (``1000``, ``180deg``).

    Returns the record of `dxl zero --json`: ``{"id", "model", "item": "Homing Offset",
    "changes": [{"item", "old", "new", "verified"}], "present_position"}``.

    Raises:
        InputError (exit 2): a bad VALUE, or an offset it needs outside the item's range
            (or, in Position Control Mode, outside -1024..1024); nothing is written then.
        DeviceError: the model has no Homing Offset, or the servo answers pings only.
        VerifyError: Homing Offset did not read back, or Present Position does not read VALUE.
    """
    if clear and at is not None:
        raise InputError("give --at VALUE or --clear, not both")
    info = session.info(servo_id)
    table = session.table(servo_id)
    homing, present = table.role("homing_offset"), table.role("present_position")
    if homing is None or present is None:
        raise DeviceError(f"ID {servo_id} ({table.model}) has no Homing Offset to zero it with", servo_id)
    refuse_unreadable(session, servo_id, "it cannot be zeroed")
    mode_item = table.role("operating_mode")
    mode = read_value(session, servo_id, mode_item) if mode_item is not None else None
    single_turn = mode in SINGLE_TURN_MODES
    old = read_value(session, servo_id, homing)
    position = read_value(session, servo_id, present)
    target: Optional[int] = None
    if clear:
        new = 0
    else:
        target = parse_value(present, at) if at is not None else centre(table)
        new = _offset_for(servo_id, table, old, position, target, single_turn)
    try:
        check_range(homing, new)  # exit 2, before anything is written
    except InputError:
        raise InputError(
            f"ID {servo_id}: Present Position {target} needs Homing Offset {new}, outside its range "
            f"{homing.min}..{homing.max}; nothing written (run 'dxl clear {servo_id}' first if it has turned many times)"
        ) from None
    if new == old:
        return _record(servo_id, info.model, homing, old, new, True, position)
    with finishing_step():  # a Ctrl-C waits until torque is back as it was
        torque_was_on = torque_off_if_on(session, servo_id, table, note)
        try:
            verified = write_verified(session, servo_id, homing, new, verb="set")
            after = read_value(session, servo_id, present)
        finally:
            if torque_was_on:
                torque_back_on(session, servo_id, table, note)
    record = _record(servo_id, info.model, homing, old, new, verified, after)
    if target is not None and not _close(after, target, single_turn, ticks_per_turn(table)):
        raise VerifyError(
            f"ID {servo_id}: Homing Offset is {new} now but Present Position reads {after}, not {target}; "
            f"was the joint moving? run 'dxl zero {servo_id}' again at rest"
        )
    return record


def _offset_for(servo_id: int, table: ControlTable, old: int, position: int, target: int, single_turn: bool) -> int:
    """The Homing Offset that makes Present Position read ``target``."""
    if not single_turn:
        return old + (target - position)
    turn = ticks_per_turn(table)
    if not 0 <= target < turn:
        raise InputError(f"ID {servo_id}: {target} is not within one turn (0..{turn - 1}): in Position Control Mode Present Position stays there")
    actual = (position - old) % turn
    new = (target - actual) % turn
    if new > turn // 2:
        new -= turn
    if not -SINGLE_TURN_OFFSET <= new <= SINGLE_TURN_OFFSET:
        raise InputError(
            f"ID {servo_id}: Present Position {target} needs Homing Offset {new} here, and in Position Control Mode the firmware ignores "
            f"one outside -{SINGLE_TURN_OFFSET}..{SINGLE_TURN_OFFSET} (a quarter turn); turn the horn nearer to where "
            f"{target} should be, or use Extended Position Control Mode (Operating Mode 4)"
        )
    return new


def _close(value: int, target: int, single_turn: bool, turn: int) -> bool:
    distance = abs(value - target)
    if single_turn:
        distance = min(distance, turn - distance)
    return distance <= TOLERANCE


def _record(servo_id: int, model: Optional[str], homing: Item, old: int, new: int, verified: Optional[bool], position: int) -> Dict[str, Any]:
    return {
        "id": servo_id,
        "model": model,
        "item": homing.name,
        "changes": [change_record(homing.name, old, new, verified)],
        "present_position": position,
    }
