"""Session: a Bus plus what has been learnt about each servo during one run.

The model of each ID is found by a ping, once, and its control table taken
from the registry; every op asks the session rather than pinging again.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Optional

from dxlcli.bus import Bus, PingReply
from dxlcli.errors import DxlError
from dxlcli.registry import ControlTable, get_registry


@dataclass(frozen=True)
class ServoInfo:
    servo_id: int
    model_number: int
    firmware: int
    table: Optional[ControlTable]

    @property
    def model(self) -> str:
        return self.table.model if self.table else f"unknown model {self.model_number}"


class Session:
    """One bus and the servos identified on it."""

    def __init__(self, bus: Bus) -> None:
        self.bus = bus
        self._info: Dict[int, ServoInfo] = {}

    def remember(self, reply: PingReply) -> ServoInfo:
        info = ServoInfo(reply.servo_id, reply.model_number, reply.firmware, get_registry().by_number(reply.model_number))
        self._info[reply.servo_id] = info
        return info

    def forget(self, servo_id: int) -> None:
        self._info.pop(servo_id, None)

    def knows(self, servo_id: int) -> bool:
        return servo_id in self._info

    def info(self, servo_id: int) -> ServoInfo:
        """Model and firmware of ``servo_id`` (pinged once per session).

        Raises:
            NoReplyError and friends from the ping.
        """
        if servo_id not in self._info:
            self.remember(self.bus.ping(servo_id))
        return self._info[servo_id]

    def table(self, servo_id: int) -> ControlTable:
        """The control table of ``servo_id``'s model.

        Raises:
            DxlError: the model number is not in the registry.
        """
        info = self.info(servo_id)
        if info.table is None:
            raise DxlError(
                f"ID {servo_id} is model number {info.model_number}, which dxlcli does not know; "
                "use ADDRESS:SIZE instead of item names, or add the model (docs/registry.md)"
            )
        return info.table
