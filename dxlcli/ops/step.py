"""A step response for gain tuning: move to A, settle, step to B, record, put everything back.

`dxl step ID --item "Goal Position" --from A --to B` (or Goal Velocity, in
Velocity Control mode). The response is read as fast as the bus allows: one
Read of the contiguous span Present Current (or whatever of Present Current,
Present Velocity and Present Position the model has) .. Present Position per
sample, each sample timed by when its reply arrived (the bus's traffic hook),
from the moment the write of B went out. Afterwards the goal and torque are
put back as they were and read back.

Metrics, on the response item (Present Position, or Present Velocity for a
velocity step), as fractions of the commanded step B - A:

- rise time: from first reaching 10 % to first reaching 90 % (interpolated);
- overshoot: how far past B the response went, in % of the step (0 if never);
- settling time: from the step until the response stays within 2 % of the
  step around B (the band is ``SETTLING_BAND``), null if it never does;
- steady-state error: B minus the mean of the last 10 % of the samples;
- peak: the extreme value in the step's direction.

Imports ops, registry, errors only (no click, no rich).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple

from dxlcli.errors import InputError, VerifyError
from dxlcli.ops.changes import Note, no_note, read_value, refuse_unreadable
from dxlcli.ops.csvlog import CsvLog
from dxlcli.ops.interrupts import finishing_step, raise_if_stopped, stop_requested
from dxlcli.ops.sampling import Clock, ExchangeClock
from dxlcli.ops.session import Session
from dxlcli.registry import ControlTable, Item, from_bytes, parse_value, to_bytes, to_unit


STEP_ITEMS = {"Goal Position": "Present Position", "Goal Velocity": "Present Velocity"}
RECORDED = ("Present Current", "Present Velocity", "Present Position")  # read each sample, where the model has them
POSITION_MODES = (3, 4, 5)  # Position, Extended Position, Current-based Position Control
VELOCITY_MODE = 1
SINGLE_TURN_MODE = 3  # Goal Position bounded by Min/Max Position Limit
SETTLING_BAND = 0.02  # settling time: within 2 % of the step
RISE_LOW, RISE_HIGH = 0.1, 0.9
STEADY_SHARE = 0.1  # steady-state error: the mean of the last 10 % of the samples
DEFAULT_DURATION_S = 1.5
BASELINE_S = 0.1  # recorded at A before the step (negative times)
SETTLE_TIMEOUT_S = 5.0  # the most spent waiting to be at A (and back at the start afterwards)
SETTLE_HOLD_S = 0.1  # how long within the band counts as settled at A (a time: sampling rates differ a hundredfold)


@dataclass
class Trace:
    """The samples of one run: times (s after the step; negative in the baseline) and each recorded item's values."""

    items: List[Item]
    times: List[float] = field(default_factory=list)
    values: Dict[str, List[int]] = field(default_factory=dict)

    def add(self, time_s: float, sample: Dict[str, int]) -> None:
        self.times.append(time_s)
        for item in self.items:
            self.values.setdefault(item.name, []).append(sample[item.name])

    def series(self, name: str) -> List[Tuple[float, int]]:
        return list(zip(self.times, self.values.get(name, [])))


def step_metrics(times: Sequence[float], values: Sequence[float], start: float, target: float) -> Dict[str, Any]:
    """Rise time (10-90 %), overshoot (% of the step), settling time (2 % band), steady-state error and peak
    of a response ``values`` at ``times`` (s after the step; only times >= 0 count) to a step ``start`` -> ``target``.

    Raises:
        InputError: ``start`` equals ``target`` (no step to measure).
    """
    step = target - start
    if step == 0:
        raise InputError("--from and --to are the same value: there is no step to measure")
    after = [(t, v) for t, v in zip(times, values) if t >= 0]
    metrics: Dict[str, Any] = {
        "rise_time_s": None, "overshoot_pct": None, "settling_time_s": None, "settling_band_pct": SETTLING_BAND * 100,
        "steady_state_error": None, "peak": None,
    }
    if not after:
        return metrics
    fraction = [(t, (v - start) / step) for t, v in after]
    low = _crossing(fraction, RISE_LOW)
    high = _crossing(fraction, RISE_HIGH)
    if low is not None and high is not None:
        metrics["rise_time_s"] = round(high - low, 6)
    peak_t, peak_fraction = max(fraction, key=lambda point: point[1])
    metrics["peak"] = start + peak_fraction * step
    metrics["overshoot_pct"] = round(max(0.0, peak_fraction - 1.0) * 100, 3)
    outside = [t for t, f in fraction if abs(f - 1.0) > SETTLING_BAND]
    if not outside:
        metrics["settling_time_s"] = 0.0
    elif abs(fraction[-1][1] - 1.0) <= SETTLING_BAND:
        later = [t for t, _ in fraction if t > outside[-1]]
        metrics["settling_time_s"] = round(later[0], 6)
    tail = [v for _, v in after[-max(1, int(math.ceil(len(after) * STEADY_SHARE))):]]
    metrics["steady_state_error"] = round(target - sum(tail) / len(tail), 3)
    return metrics


def _crossing(fraction: List[Tuple[float, float]], level: float) -> Optional[float]:
    """When ``fraction`` first reaches ``level`` (linear between the samples either side)."""
    previous: Optional[Tuple[float, float]] = None
    for t, f in fraction:
        if f >= level:
            if previous is None or f == previous[1]:
                return t
            t0, f0 = previous
            return t0 + (level - f0) * (t - t0) / (f - f0)
        previous = (t, f)
    return None


class _Reader:
    """One Read of the span of the recorded items per sample, timed from the bus exchange."""

    def __init__(self, session: Session, servo_id: int, items: List[Item], clock: Clock) -> None:
        self.session = session
        self.servo_id = servo_id
        self.items = items
        self.start = min(item.address for item in items)
        self.length = max(item.end for item in items) - self.start
        self.exchange = ExchangeClock(session.bus, clock)
        self.clock = clock

    def sample(self) -> Tuple[float, Dict[str, int]]:
        """(when the reply arrived, each item's value)."""
        self.exchange.forget()
        data = self.session.bus.read(self.servo_id, self.start, self.length)
        arrived = self.exchange.last_rx if self.exchange.last_rx is not None else self.clock()
        return arrived, {
            item.name: from_bytes(item, data[item.address - self.start : item.end - self.start]) for item in self.items
        }

    def write(self, item: Item, value: int) -> float:
        """Write ``item``; returns when the request went out."""
        self.exchange.forget()
        asked = self.clock()
        self.session.bus.write(self.servo_id, item.address, to_bytes(item, value))
        return self.exchange.first_tx if self.exchange.first_tx is not None else asked

    def close(self) -> None:
        self.exchange.close()


def step_items(table: ControlTable, name: str) -> Tuple[Item, Item]:
    """The goal item stepped and the item that responds (Present Position, or Present Velocity).

    Raises:
        InputError: not Goal Position or Goal Velocity, or the model lacks it or its response.
    """
    item = table.item(name)  # an unknown name: InputError with the nearest names
    if item.name not in STEP_ITEMS:
        raise InputError(f"--item must be 'Goal Position' or 'Goal Velocity', not {item.name!r}")
    response = table.find(STEP_ITEMS[item.name])
    if response is None:
        raise InputError(f"{table.model} has no {STEP_ITEMS[item.name]} to record a step of {item.name} with")
    return item, response


def _check_mode(table: ControlTable, servo_id: int, item: Item, mode: Optional[int]) -> None:
    if mode is None:
        return
    wanted = POSITION_MODES if item.name == "Goal Position" else (VELOCITY_MODE,)
    if mode not in wanted:
        named = table.operating_modes.get(mode, f"mode {mode}")
        needs = "Position (3), Extended Position (4) or Current-based Position (5)" if item.name == "Goal Position" else "Velocity (1)"
        raise InputError(
            f"ID {servo_id} is in {named} (Operating Mode {mode}); a step of {item.name} needs {needs} Control: "
            f"set Operating Mode first (torque off), e.g. dxl write {servo_id} 'Operating Mode' {wanted[0]}"
        )


def _check_limits(session: Session, servo_id: int, table: ControlTable, item: Item, mode: Optional[int], values: Sequence[int]) -> None:
    """The limits the firmware would refuse a goal beyond (Data Limit Error): refused here first, with their names."""
    if item.name == "Goal Position" and mode == SINGLE_TURN_MODE:
        low_item, high_item = table.find("Min Position Limit"), table.find("Max Position Limit")
        low = read_value(session, servo_id, low_item) if low_item is not None else None
        high = read_value(session, servo_id, high_item) if high_item is not None else None
        for value in values:
            if (low is not None and value < low) or (high is not None and value > high):
                raise InputError(
                    f"{item.name} {value} is outside ID {servo_id}'s Min/Max Position Limit {low}..{high}; nothing was moved"
                )
    elif item.name == "Goal Velocity":
        limit_item = table.find("Velocity Limit")
        if limit_item is not None:
            limit = read_value(session, servo_id, limit_item)
            for value in values:
                if abs(value) > limit:
                    raise InputError(f"{item.name} {value} is beyond ID {servo_id}'s Velocity Limit {limit}; nothing was moved")


def step_response(
    session: Session,
    servo_id: int,
    start_text: str,
    end_text: str,
    *,
    item_name: str = "Goal Position",
    duration_s: float = DEFAULT_DURATION_S,
    baseline_s: float = BASELINE_S,
    settle_timeout_s: float = SETTLE_TIMEOUT_S,
    note: Note = no_note,
    clock: Clock = time.monotonic,
) -> Dict[str, Any]:
    """Step ``servo_id``'s ``item_name`` from ``start_text`` to ``end_text`` (raw, or with the unit: ``90deg``,
    ``30rpm``) and measure the response; the starting goal and torque are put back afterwards and read back.

    Returns the record of `dxl step --json` (see dxlcli/schemas/step.json): ``id``, ``model``, ``item``,
    ``response_item``, ``unit``, ``from``/``to`` (raw) and in the unit, ``duration_s``, ``samples``,
    ``rate_hz``, ``metrics``, ``restored`` and ``trace`` (every sample: ``time_s`` and each recorded item's raw value).

    Raises:
        InputError (exit 2): a bad item or value, a value beyond the servo's limits, the wrong Operating Mode.
        DeviceError, CommunicationError: the servo refused or stopped answering (the start is put back if it can be).
        VerifyError: the goal or torque did not read back as it was.
        Interrupted (exit 130): Ctrl-C or SIGTERM; the start was put back first.
    """
    if duration_s <= 0:
        raise InputError("--duration must be more than 0 seconds")
    info = session.info(servo_id)
    table = session.table(servo_id)
    goal_item, response_item = step_items(table, item_name)
    start, end = parse_value(goal_item, start_text), parse_value(goal_item, end_text)
    if start == end:
        raise InputError("--from and --to are the same value: there is no step to measure")
    torque_item = table.role("torque")
    mode_item = table.role("operating_mode")
    if torque_item is None:
        raise InputError(f"{table.model} has no Torque Enable: it cannot be stepped")
    refuse_unreadable(session, servo_id, "its response cannot be recorded")
    mode = read_value(session, servo_id, mode_item) if mode_item is not None else None
    _check_mode(table, servo_id, goal_item, mode)
    _check_limits(session, servo_id, table, goal_item, mode, (start, end))
    recorded = [table.find(name) for name in RECORDED]
    items = [found for found in recorded if found is not None]
    position_item = table.role("present_position")

    torque_was = read_value(session, servo_id, torque_item)
    goal_was = read_value(session, servo_id, goal_item)
    position_was = read_value(session, servo_id, position_item) if position_item is not None else None
    reader = _Reader(session, servo_id, items, clock)
    trace = Trace(items)
    record: Dict[str, Any] = {
        "id": servo_id, "model": info.model, "item": goal_item.name, "response_item": response_item.name,
        "unit": response_item.unit, "from": start, "to": end,
        "from_in_unit": to_unit(goal_item, start), "to_in_unit": to_unit(goal_item, end),
    }
    restored: Optional[Dict[str, Any]] = None
    try:
        with finishing_step():  # from here a first Ctrl-C waits for the step in flight, then the start is put back
            if not torque_was:
                reader.write(torque_item, 1)
                note(f"ID {servo_id}: torque on for the step (it was off; it goes back off afterwards)")
            reader.write(goal_item, start)
        if not _settle(reader, response_item, start, end - start, settle_timeout_s, clock):
            if stop_requested() is None:
                note(f"ID {servo_id}: {response_item.name} did not settle at {start} within {settle_timeout_s:g} s; stepping anyway")
        baseline_end = clock() + baseline_s
        baseline: List[Tuple[float, Dict[str, int]]] = []
        while clock() < baseline_end and stop_requested() is None:
            baseline.append(reader.sample())
        if stop_requested() is None:
            with finishing_step():
                stepped_at = reader.write(goal_item, end)
            for arrived, values in baseline:
                trace.add(arrived - stepped_at, values)
            while stop_requested() is None:
                arrived, values = reader.sample()
                trace.add(arrived - stepped_at, values)
                if arrived - stepped_at >= duration_s:
                    break
    finally:
        try:
            restored = _restore(session, servo_id, reader, torque_item, goal_item, torque_was, goal_was, position_item, position_was,
                                end - start, settle_timeout_s, clock)
        finally:
            reader.close()
    record.update(_summary(trace, response_item, start, end))
    record["restored"] = restored
    if stop_requested() is not None:
        record["trace"] = _trace_records(trace)
        raise_if_stopped(f"ID {servo_id}: the step was stopped; {_restored_text(goal_item, restored)}", **record)
    if not restored["verified"]:
        raise VerifyError(f"ID {servo_id}: put {goal_item.name} back to {goal_was} and torque {'on' if torque_was else 'off'}, "
                          f"but they read back {restored['goal_read']} and {'on' if restored['torque_read'] else 'off'}")
    record["trace"] = _trace_records(trace)
    return record


def _settle(reader: _Reader, response: Item, value: int, step: int, timeout_s: float, clock: Clock) -> bool:
    """Wait (reading) until ``response`` has stayed within the settling band of the step around ``value``
    for SETTLE_HOLD_S; False at the timeout."""
    band = max(abs(step) * SETTLING_BAND, 1.0)
    inside_since: Optional[float] = None
    deadline = clock() + timeout_s
    while clock() < deadline and stop_requested() is None:
        arrived, values = reader.sample()
        if abs(values[response.name] - value) > band:
            inside_since = None
        elif inside_since is None:
            inside_since = arrived
        elif arrived - inside_since >= SETTLE_HOLD_S:
            return True
    return False


def _restore(session: Session, servo_id: int, reader: _Reader, torque_item: Item, goal_item: Item, torque_was: int, goal_was: int,
             position_item: Optional[Item], position_was: Optional[int], step: int, timeout_s: float, clock: Clock) -> Dict[str, Any]:
    """The goal and torque as they were, read back. Torque was off: the horn goes back to where it was first,
    then torque off and the old goal written (which, with torque off, moves nothing)."""
    with finishing_step():
        if not torque_was and goal_item.name == "Goal Position" and position_item is not None and position_was is not None:
            reader.write(goal_item, position_was)
            _settle(reader, position_item, position_was, step, timeout_s, clock)
        if not torque_was:
            reader.write(torque_item, 0)  # torque off first: the old goal is then written without moving anything
            reader.write(goal_item, goal_was)
        else:
            reader.write(goal_item, goal_was)
        goal_read = read_value(session, servo_id, goal_item)
        torque_read = read_value(session, servo_id, torque_item)
    return {
        "goal": goal_was, "torque": bool(torque_was), "goal_read": goal_read, "torque_read": bool(torque_read),
        "verified": goal_read == goal_was and bool(torque_read) == bool(torque_was),
    }


def _restored_text(goal_item: Item, restored: Optional[Dict[str, Any]]) -> str:
    if restored is None:
        return "the start may not have been put back"
    state = "verified" if restored["verified"] else "NOT verified"
    return f"{goal_item.name} back to {restored['goal']} and torque {'on' if restored['torque'] else 'off'}, {state}"


def _summary(trace: Trace, response: Item, start: int, end: int) -> Dict[str, Any]:
    values = trace.values.get(response.name, [])
    after = [t for t in trace.times if t >= 0]
    metrics = step_metrics(trace.times, values, start, end)
    for key in ("steady_state_error", "peak"):
        metrics[f"{key}_in_unit"] = None if metrics[key] is None or response.scale is None else round(metrics[key] * response.scale, 6)
    span = after[-1] - after[0] if len(after) > 1 else 0.0
    return {
        "duration_s": round(after[-1], 6) if after else 0.0,
        "samples": len(after),
        "baseline_samples": len(trace.times) - len(after),
        "rate_hz": round((len(after) - 1) / span, 3) if span > 0 else None,
        "metrics": metrics,
    }


def _trace_records(trace: Trace) -> List[Dict[str, Any]]:
    return [
        {"time_s": round(t, 6), "values": {name: trace.values[name][index] for name in trace.values}}
        for index, t in enumerate(trace.times)
    ]


def write_csv(log: CsvLog, record: Dict[str, Any], table: Optional[ControlTable] = None) -> int:
    """Every sample of ``record["trace"]`` to ``log`` (``time_s,id,item,value,value_in_unit``); returns the rows written.

    The log is opened by the caller before the step, so a path that cannot be written fails before anything moves.

    Raises:
        OutputError: the file cannot be written.
    """
    items: Dict[str, Optional[Item]] = {}
    rows = 0
    for sample in record["trace"]:
        records = []
        for name, value in sample["values"].items():
            if name not in items:
                items[name] = table.find(name) if table is not None else None
            in_unit = to_unit(items[name], value) if items[name] is not None else None
            records.append({"id": record["id"], "item": name, "value": value, "value_in_unit": in_unit})
        rows += log.write_records(sample["time_s"], records)
    return rows

