"""Just enough Protocol 1.0 to notice a 1.0 device on the bus (for `dxl doctor`).

    FF FF | ID | LEN | INST/ERR | PARAM... | CHECKSUM    (checksum = ~(ID + LEN + ...) & 0xFF)

dxlcli speaks 2.0; this only builds a 1.0 ping and finds 1.0 status packets
in received bytes. Imports only the stdlib.
"""

from __future__ import annotations

from typing import List, Tuple

BROADCAST_ID_1 = 0xFE
PING = 0x01


def checksum(body: bytes) -> int:
    return (~sum(body)) & 0xFF


def ping(servo_id: int = BROADCAST_ID_1) -> bytes:
    body = bytes((servo_id, 2, PING))
    return b"\xff\xff" + body + bytes((checksum(body),))


def status(servo_id: int, error: int = 0, params: bytes = b"") -> bytes:
    body = bytes((servo_id, len(params) + 2, error)) + bytes(params)
    return b"\xff\xff" + body + bytes((checksum(body),))


def find_status_packets(data: bytes) -> List[Tuple[int, int]]:
    """(ID, error) of every well-formed 1.0 packet in ``data`` (2.0 packets are not mistaken for them).

    The byte after the length is the error of a status packet, or the
    instruction of an instruction packet: the caller knows which it expects.
    """
    found = []
    at = data.find(b"\xff\xff")
    while 0 <= at and at + 6 <= len(data):
        servo_id, length = data[at + 2], data[at + 3]
        end = at + 4 + length
        if servo_id not in (0xFD, 0xFF) and 2 <= length <= 250 and end <= len(data):
            body = data[at + 2 : end - 1]
            if checksum(body) == data[end - 1] and data[at + 2] != 0xFF:
                found.append((servo_id, data[at + 4]))
                at = data.find(b"\xff\xff", end)
                continue
        at = data.find(b"\xff\xff", at + 1)
    return found
