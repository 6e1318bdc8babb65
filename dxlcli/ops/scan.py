"""scan_bus: find every servo, across baud rates and IDs, with as few packets as possible.

Per rate: one broadcast ping (every servo answers, in turn) and a window long
enough for the slowest reply spacing firmware is known to use; the window
ends early once every ID asked for has answered. ``fast`` assumes replies
come back to back and stops when the line goes quiet. ``thorough`` also pings
every remaining ID one by one, which finds servos a collision hid.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence

from dxlcli.bus import Bus, BroadcastResult, wire_time
from dxlcli.errors import CommunicationError
from dxlcli.ops.session import Session
from dxlcli.registry import get_registry

PING_REPLY_BYTES = 14
MAX_RETURN_DELAY_S = 254 * 2e-6  # Return Delay Time at its maximum (X series: 2 us a unit)
ROBOTIS_SLOT_S = 0.003  # the per-ID budget ROBOTIS' SDK allows a broadcast-ping reply
MARGIN_S = 0.003


@dataclass
class Found:
    servo_id: int
    model: Optional[str]
    model_number: int
    firmware: int
    baud: int
    port: str
    alert: bool = False

    def to_json(self) -> dict:
        return {
            "id": self.servo_id,
            "model": self.model,
            "model_number": self.model_number,
            "firmware": self.firmware,
            "baud": self.baud,
            "port": self.port,
            "alert": self.alert,
        }


@dataclass
class RateReport:
    baud: int
    found: List[int] = field(default_factory=list)
    garbage_bytes: int = 0  # bytes that formed no packet: collisions, or devices at another rate
    duplicates: List[int] = field(default_factory=list)
    unsure: bool = False


@dataclass
class ScanResult:
    port: str
    found: List[Found] = field(default_factory=list)
    rates: List[RateReport] = field(default_factory=list)

    @property
    def unsure(self) -> bool:
        return any(r.unsure for r in self.rates)


def broadcast_window(max_id: int, baud: int, latency_s: float) -> float:
    """Time after the request to wait for every reply up to ``max_id``.

    Covers each spacing a firmware may use: slot k of one reply time plus the
    longest return delay, or k x 3 ms (ROBOTIS' budget); whichever is longer.
    """
    reply = wire_time(PING_REPLY_BYTES, baud)
    slot = (max_id + 1) * (reply + MAX_RETURN_DELAY_S)
    budget = max_id * ROBOTIS_SLOT_S + reply
    return max(slot, budget) + latency_s + MARGIN_S


def quiet_gap(baud: int, latency_s: float) -> float:
    """--fast: how long the line must stay quiet before no more replies are expected."""
    return wire_time(PING_REPLY_BYTES, baud) + MAX_RETURN_DELAY_S + latency_s + MARGIN_S


def _broadcast(bus: Bus, ids: Sequence[int], fast: bool) -> BroadcastResult:
    wanted = set(ids)
    if fast:
        return bus.broadcast_ping(window_s=broadcast_window(max(ids), bus.baud, bus.latency_s), quiet_s=quiet_gap(bus.baud, bus.latency_s), wanted=wanted)
    return bus.broadcast_ping(window_s=broadcast_window(max(ids), bus.baud, bus.latency_s), wanted=wanted)


def scan_bus(
    bus: Bus,
    rates: Sequence[int],
    ids: Sequence[int],
    *,
    mode: str = "default",
    rounds: int = 1,
    on_found: Optional[Callable[[Found], None]] = None,
    on_rate: Optional[Callable[[int], None]] = None,
) -> ScanResult:
    """Every servo answering at ``rates`` with an ID in ``ids``.

    ``mode``: "default" (broadcast, window for the slowest spacing), "fast"
    (broadcast, stop when quiet) or "thorough" (then unicast every other ID).
    ``rounds``: extra broadcasts at a rate where garbage suggests a hidden reply.
    """
    session = Session(bus)
    registry = get_registry()
    result = ScanResult(port=str(bus.url))
    wanted = set(ids)
    for rate in rates:
        if on_rate:
            on_rate(rate)
        bus.set_baud(rate)
        report = RateReport(rate)
        seen: dict = {}
        for attempt in range(max(1, rounds)):
            answer = _broadcast(bus, ids, fast=(mode == "fast"))
            report.garbage_bytes += sum(len(b.raw) for b in answer.bad)
            report.duplicates += [i for i in answer.duplicates if i not in report.duplicates]
            new = {i: r for i, r in answer.replies.items() if i in wanted and i not in seen}
            if attempt and new:
                report.unsure = True  # a reply went missing in an earlier round: the line loses replies
            seen.update(new)
            if set(seen) >= wanted:
                break
            # Another round when garbage hid a reply, and once at any rate where servos answer:
            # a reply lost without a trace (no garbage) would otherwise leave a servo unseen.
            confirm = attempt == 0 and bool(seen) and mode != "fast"
            if not answer.bad and not confirm:
                break
        if mode == "thorough":
            for servo_id in ids:
                if servo_id in seen:
                    continue
                try:
                    reply = bus.probe(servo_id, retries=0)
                except CommunicationError:
                    report.unsure = True  # bytes came back, but no clean reply: likely two servos on one ID
                    report.duplicates.append(servo_id)
                    continue
                if reply is not None:
                    seen[servo_id] = reply
                    if servo_id not in answer.replies:
                        report.unsure = True  # answered alone but hidden in the broadcast: a collision
        if report.garbage_bytes or report.duplicates:
            report.unsure = True
        for servo_id in sorted(seen):
            reply = seen[servo_id]
            table = registry.by_number(reply.model_number)
            found = Found(servo_id, table.model if table else None, reply.model_number, reply.firmware, rate, str(bus.url), bool(reply.error & 0x80))
            session.remember(reply)
            result.found.append(found)
            report.found.append(servo_id)
            if on_found:
                on_found(found)
        result.rates.append(report)
    return result
