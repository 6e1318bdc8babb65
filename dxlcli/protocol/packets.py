"""Typed packets and their encoding to wire bytes.

    FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM... | CRC_L CRC_H

``params`` always holds the *unstuffed* parameter bytes; stuffing is applied
on encode and removed by the parser. Imports only the stdlib.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Union

from dxlcli.errors import InputError
from dxlcli.protocol.crc import crc16
from dxlcli.protocol.instructions import (
    ALERT_BIT,
    BROADCAST_ID,
    MAX_ID,
    Instruction,
    describe_error,
    error_name,
    instruction_key,
    instruction_title,
)
from dxlcli.protocol.stuffing import stuff

HEADER = b"\xff\xff\xfd\x00"
MAX_LENGTH_FIELD = 0xFFFF


@dataclass(frozen=True)
class InstructionPacket:
    """A host -> device packet."""

    servo_id: int
    instruction: int
    params: bytes = b""

    @property
    def title(self) -> str:
        return instruction_title(self.instruction)

    @property
    def key(self) -> str:
        return instruction_key(self.instruction)


@dataclass(frozen=True)
class StatusPacket:
    """A device -> host packet (instruction 0x55)."""

    servo_id: int
    error: int = 0
    params: bytes = b""

    instruction = Instruction.STATUS

    @property
    def alert(self) -> bool:
        return bool(self.error & ALERT_BIT)

    @property
    def error_number(self) -> int:
        return self.error & 0x7F

    @property
    def error_name(self) -> "str | None":
        return error_name(self.error)

    @property
    def error_text(self) -> str:
        return describe_error(self.error)

    @property
    def title(self) -> str:
        return "Status"

    @property
    def key(self) -> str:
        return "status"


Packet = Union[InstructionPacket, StatusPacket]


def check_id(servo_id: int, *, broadcast: bool = True, what: str = "ID") -> int:
    """Return ``servo_id`` if it is 0..252 (or 254 when ``broadcast``).

    Raises:
        InputError: for any other value.
    """
    if not isinstance(servo_id, int) or isinstance(servo_id, bool):
        raise InputError(f"{what} must be a whole number, not {servo_id!r}")
    if 0 <= servo_id <= MAX_ID or (broadcast and servo_id == BROADCAST_ID):
        return servo_id
    allowed = "0..252 or 254 (broadcast)" if broadcast else "0..252"
    raise InputError(f"{what} {servo_id} is out of range; use {allowed}")


def _frame(servo_id: int, body: bytes) -> bytes:
    """Header, ID, LEN and CRC around an (already stuffed) INST..PARAMS body."""
    length = len(body) + 2  # + CRC
    if length > MAX_LENGTH_FIELD:
        raise InputError(
            f"packet too long: {len(body) - 1} parameter bytes; the length field holds at most "
            f"{MAX_LENGTH_FIELD - 3}"
        )
    head = HEADER + bytes((servo_id,)) + struct.pack("<H", length) + body
    return head + struct.pack("<H", crc16(head))


def encode_instruction(packet: InstructionPacket) -> bytes:
    """Wire bytes of an instruction packet, stuffed as the spec says.

    Raises:
        InputError: bad ID, instruction code or oversized params.
    """
    check_id(packet.servo_id)
    if not 0 <= packet.instruction <= 0xFF:
        raise InputError(f"instruction code {packet.instruction} does not fit in one byte")
    return _frame(packet.servo_id, stuff(bytes((packet.instruction,)) + bytes(packet.params)))


def encode_status(packet: StatusPacket, *, stuffing: bool = True) -> bytes:
    """Wire bytes of a status packet. Fast Sync/Bulk Read replies pass ``stuffing=False``.

    Raises:
        InputError: bad ID, error byte or oversized params.
    """
    check_id(packet.servo_id)
    if not 0 <= packet.error <= 0xFF:
        raise InputError(f"error byte {packet.error} does not fit in one byte")
    body = bytes((Instruction.STATUS, packet.error)) + bytes(packet.params)
    return _frame(packet.servo_id, stuff(body) if stuffing else body)


def encode(packet: Packet) -> bytes:
    """Wire bytes of any packet."""
    if isinstance(packet, StatusPacket):
        return encode_status(packet)
    return encode_instruction(packet)
