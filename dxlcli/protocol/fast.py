"""Fast Sync Read / Fast Bulk Read replies: one packet, one slot per device.

    FF FF FD 00 FE LEN LEN 55 | ERR ID DATA CRC | ERR ID DATA CRC | ... | ERR ID DATA CRC

Each slot's CRC is the running CRC of the packet from its first FF to the end
of that slot's DATA, so the last slot's CRC is the packet's CRC. The reply is
not byte-stuffed (ROBOTIS SDK 4.1 ``rxPacket(fast_option=True)`` skips
unstuffing too). A device that does not answer cuts the chain short; the
slots before it stay valid. Imports only the stdlib.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

from dxlcli.errors import InputError
from dxlcli.protocol.crc import crc16
from dxlcli.protocol.instructions import BROADCAST_ID, Instruction
from dxlcli.protocol.packets import HEADER, MAX_LENGTH_FIELD, check_id

FIRST_SLOT_OFFSET = 8  # header(4) + ID + LEN(2) + INST


@dataclass(frozen=True)
class FastSlot:
    """One device's part of a combined reply."""

    servo_id: int
    error: int
    data: bytes
    crc_ok: bool
    crc_expected: int
    crc_received: int


@dataclass(frozen=True)
class FastReply:
    """The slots found, and why the chain stopped early (None when complete)."""

    slots: Tuple[FastSlot, ...]
    problem: Optional[str] = None

    @property
    def good_slots(self) -> Tuple[FastSlot, ...]:
        """The slots up to (not including) the first whose CRC failed."""
        good = []
        for slot in self.slots:
            if not slot.crc_ok:
                break
            good.append(slot)
        return tuple(good)


def encode_fast_reply(slots: Sequence[Tuple[int, int, bytes]], declared_length: Optional[int] = None) -> bytes:
    """Wire bytes of a combined reply from ``[(servo_id, error, data), ...]``.

    ``declared_length`` sets the length field to more than these slots fill:
    what the wire carries when a later device never answered (the chain is cut).
    """
    if not slots:
        raise InputError("a fast reply needs at least one slot")
    body_len = 1 + sum(len(data) + 4 for _, _, data in slots) - 2
    if declared_length is not None:
        body_len = declared_length - 2
    if body_len + 2 > MAX_LENGTH_FIELD:
        raise InputError("fast reply too long for the length field")
    out = bytearray(HEADER + bytes((BROADCAST_ID,)) + struct.pack("<H", body_len + 2) + bytes((Instruction.STATUS,)))
    for servo_id, error, data in slots:
        check_id(servo_id, broadcast=False)
        out += bytes((error & 0xFF, servo_id)) + bytes(data)
        out += struct.pack("<H", crc16(out))
    return bytes(out)


def split_fast_reply(raw: bytes, lengths: Optional[Sequence[int]] = None) -> FastReply:
    """Split a combined reply (whole or cut short) into slots, checking each CRC.

    ``lengths`` are the data lengths requested per device, in order. Without
    them the slot boundaries are found from the running CRCs (each boundary is
    where the CRC so far matches the next two bytes). Never raises on bad bytes.
    """
    raw = bytes(raw)
    slots: List[FastSlot] = []
    pos = FIRST_SLOT_OFFSET
    crc = crc16(raw[:pos]) if len(raw) >= pos else 0
    index = 0
    while pos < len(raw):
        if lengths is not None and index >= len(lengths):
            return FastReply(tuple(slots), f"{len(raw) - pos} bytes after the last requested slot")
        if pos + 2 > len(raw):
            return FastReply(tuple(slots), f"slot {index + 1} cut short before its ID")
        error, servo_id = raw[pos], raw[pos + 1]
        data_start = pos + 2
        if lengths is not None:
            data_end = data_start + lengths[index]
            if data_end + 2 > len(raw):
                return FastReply(tuple(slots), f"slot {index + 1} (ID {servo_id}) cut short")
            crc = crc16(raw[pos:data_end], crc)
        else:
            crc = crc16(raw[pos:data_start], crc)
            data_end = data_start
            while data_end + 2 <= len(raw):
                if crc == raw[data_end] | (raw[data_end + 1] << 8) and data_end > data_start:
                    break
                crc = crc16(raw[data_end : data_end + 1], crc)
                data_end += 1
            else:
                return FastReply(tuple(slots), f"slot {index + 1} (ID {servo_id}): no CRC boundary found")
        received = raw[data_end] | (raw[data_end + 1] << 8)
        slots.append(FastSlot(servo_id, error, raw[data_start:data_end], crc == received, crc, received))
        if crc != received:
            return FastReply(tuple(slots), f"slot {index + 1} (ID {servo_id}) failed its CRC")
        crc = crc16(raw[data_end : data_end + 2], crc)
        pos = data_end + 2
        index += 1
    if lengths is not None and index < len(lengths):
        return FastReply(tuple(slots), f"{len(lengths) - index} of {len(lengths)} slots missing")
    return FastReply(tuple(slots))
