"""The steps every change of a servo's settings shares: torque off for EEPROM, write, read back."""

from __future__ import annotations

from typing import Callable

from dxlcli.errors import VerifyError
from dxlcli.ops.session import Session
from dxlcli.registry import ControlTable, Item, from_bytes, to_bytes

Note = Callable[[str], None]


def torque_off_if_on(session: Session, servo_id: int, table: ControlTable, note: Note) -> bool:
    """Turn torque off when it is on (EEPROM is locked while it is); True when it was on."""
    torque = table.role("torque")
    if torque is None or not from_bytes(torque, session.bus.read(servo_id, torque.address, torque.size)):
        return False
    session.bus.write(servo_id, torque.address, b"\x00")
    note(f"ID {servo_id}: torque was on; turned it off to change EEPROM")
    return True


def torque_back_on(session: Session, servo_id: int, table: ControlTable, note: Note) -> None:
    torque = table.role("torque")
    if torque is not None:
        session.bus.write(servo_id, torque.address, b"\x01")
        note(f"ID {servo_id}: torque back on")


def write_verified(session: Session, servo_id: int, item: Item, value: int, verb: str = "wrote") -> None:
    """Write ``value`` and read it back.

    Raises:
        VerifyError: the servo kept something else.
    """
    session.bus.write(servo_id, item.address, to_bytes(item, value))
    if not item.readable:
        return
    back = from_bytes(item, session.bus.read(servo_id, item.address, item.size))
    if back != value:
        raise VerifyError(f"ID {servo_id}: {verb} {item.name} = {value} but it reads back {back}")
