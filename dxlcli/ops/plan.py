"""Plan files: what a bus should look like, checked whole before anything touches the bus.

    bus:
      port: sim://arm.yaml        # optional; --port wins
      baud: 1000000               # the rate every servo ends at (default 57600)
      search: [57600]             # other rates where servos may be now (default: 57600)
    defaults:                     # items every servo gets
      Return Delay Time: 0
    servos:
      - id: 1
        model: XM430-W350
        items:
          Operating Mode: 3
          Profile Velocity: 30rpm # raw numbers or values with their unit
    new_servos:                   # factory-fresh servos, in the order they are connected
      from: {id: 1, baud: 57600}
      assign: [1, 2]              # the plan IDs they become

Every problem in the file is reported at once, each with its line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

from dxlcli.errors import InputError
from dxlcli.ops.targets import DYNAMIXEL_RATES, MAX_ID
from dxlcli.protocol.rates import parse_baud
from dxlcli.yamlfile import Lines, line_of, load_with_lines, read_text
from dxlcli.registry import ControlTable, Item, get_registry, parse_value

TOP_KEYS = {"bus", "defaults", "servos", "new_servos"}
BUS_KEYS = {"port", "baud", "search"}
SERVO_KEYS = {"id", "model", "items"}
FACTORY = {"id": 1, "baud": 57600}


@dataclass
class PlannedItem:
    item: Item
    value: int
    text: str
    line: int


@dataclass
class PlannedServo:
    servo_id: int
    table: ControlTable
    items: List[PlannedItem]
    line: int


@dataclass
class Plan:
    path: str
    port: Optional[str]
    baud: int
    search: List[int]
    servos: List[PlannedServo]
    new_from: Dict[str, int] = field(default_factory=lambda: dict(FACTORY))
    new_assign: List[int] = field(default_factory=list)

    def servo(self, servo_id: int) -> PlannedServo:
        for servo in self.servos:
            if servo.servo_id == servo_id:
                return servo
        raise KeyError(servo_id)


class _Problems:
    def __init__(self, name: str, lines: Lines) -> None:
        self.name, self.lines, self.items = name, lines, []

    def add(self, path: Tuple[Any, ...], message: str) -> None:
        self.items.append((line_of(self.lines, path), message))

    def raise_if_any(self) -> None:
        if self.items:
            ordered = sorted(self.items)
            if len(ordered) == 1:
                line, message = ordered[0]
                raise InputError(f"{self.name}:{line}: {message}")
            details = "\n".join(f"  {self.name}:{line}: {message}" for line, message in ordered)
            raise InputError(f"{self.name}: {len(ordered)} problems, nothing was sent:\n{details}")


def _rate(value: Any, problems: _Problems, path: Tuple[Any, ...]) -> Optional[int]:
    """A rate some DYNAMIXEL has, or None with the problem recorded."""
    try:
        rate = parse_baud(str(value))
    except InputError as error:
        problems.add(path, str(error))
        return None
    if rate not in DYNAMIXEL_RATES:
        problems.add(path, f"{rate} bps is not a rate any DYNAMIXEL has; use e.g. 57600 or 1M")
        return None
    return rate


def _items(raw: Any, table: ControlTable, problems: _Problems, path: Tuple[Any, ...], lines: Lines) -> List[PlannedItem]:
    planned: List[PlannedItem] = []
    if raw is None:
        return planned
    if not isinstance(raw, dict):
        problems.add(path, "items must be a mapping of item name to value")
        return planned
    for name, value in raw.items():
        where = path + (name,)
        item = table.find(str(name))
        if item is None:
            problems.add(where, f"no item {name!r} on {table.model}{table.suggest(str(name))}")
            continue
        if not item.writable:
            problems.add(where, f"{item.name} is read-only on {table.model}")
            continue
        if item in (table.role("id"), table.role("baud")):
            problems.add(where, f"{item.name} is set by the servo's 'id' and the bus 'baud', not as an item")
            continue
        try:
            planned.append(PlannedItem(item, parse_value(item, str(value)), str(value), line_of(lines, where)))
        except InputError as error:
            problems.add(where, str(error))
    return planned


def parse_plan(text: str, name: str) -> Plan:
    """A checked Plan from YAML text.

    Raises:
        InputError: every problem in the file, each with its line.
    """
    data, lines = load_with_lines(text, name)
    problems = _Problems(name, lines)
    if not isinstance(data, dict):
        raise InputError(f"{name}: a plan is a mapping with 'servos' (and optional 'bus', 'defaults', 'new_servos')")
    for key in sorted(set(data) - TOP_KEYS, key=str):
        problems.add((key,), f"unknown key {key!r}; a plan has {', '.join(sorted(TOP_KEYS))}")
    bus = data.get("bus") or {}
    if not isinstance(bus, dict):
        problems.add(("bus",), "bus must be a mapping (port, baud, search)")
        bus = {}
    for key in sorted(set(bus) - BUS_KEYS, key=str):
        problems.add(("bus", key), f"unknown key {key!r} in bus; use port, baud, search")
    if bus.get("port") is not None and not isinstance(bus.get("port"), str):
        problems.add(("bus", "port"), f"port {bus.get('port')!r} must be text: a device path or URL")
    baud = _rate(bus.get("baud", 57600), problems, ("bus", "baud")) or 57600
    search_raw = bus.get("search", [57600])
    search: List[int] = []
    if not isinstance(search_raw, list):
        problems.add(("bus", "search"), "search must be a list of rates, e.g. [57600, 1M]")
    else:
        for i, value in enumerate(search_raw):
            rate = _rate(value, problems, ("bus", "search", i))
            if rate and rate not in search:
                search.append(rate)
    defaults = data.get("defaults") or {}
    servos_raw = data.get("servos")
    servos: List[PlannedServo] = []
    seen: Dict[int, int] = {}
    if not isinstance(servos_raw, list) or not servos_raw:
        problems.add(("servos",), "servos must be a non-empty list of {id, model, items}")
        servos_raw = []
    registry = get_registry()
    for index, raw in enumerate(servos_raw):
        path = ("servos", index)
        if not isinstance(raw, dict):
            problems.add(path, "each servo is a mapping with id, model and items")
            continue
        for key in sorted(set(raw) - SERVO_KEYS, key=str):
            problems.add(path + (key,), f"unknown key {key!r}; a servo has id, model, items")
        servo_id = raw.get("id")
        if not isinstance(servo_id, int) or isinstance(servo_id, bool) or not 0 <= servo_id <= MAX_ID:
            problems.add(path + ("id",), f"id {servo_id!r} must be a whole number 0..252")
            continue
        if servo_id in seen:
            problems.add(path + ("id",), f"ID {servo_id} is planned twice (also on line {seen[servo_id]})")
            continue
        seen[servo_id] = line_of(lines, path + ("id",))
        try:
            table = registry.model(str(raw.get("model")))
        except InputError as error:
            problems.add(path + ("model",), str(error) if raw.get("model") is not None else "missing 'model'")
            continue
        if baud not in table.baud_rates.values():
            problems.add(path + ("model",), f"{table.model} cannot run at {baud} bps (the bus baud)")
        merged = dict(defaults) if isinstance(defaults, dict) else {}
        own = raw.get("items") or {}
        planned = _items(merged, table, problems, ("defaults",), lines) if merged else []
        own_items = _items(own, table, problems, path + ("items",), lines)
        names = {p.item.name for p in own_items}
        servos.append(PlannedServo(servo_id, table, [p for p in planned if p.item.name not in names] + own_items, line_of(lines, path)))
    if defaults and not isinstance(defaults, dict):
        problems.add(("defaults",), "defaults must be a mapping of item name to value")
    new_from, new_assign = dict(FACTORY), []
    new = data.get("new_servos")
    if new is not None:
        if not isinstance(new, dict) or not isinstance(new.get("assign"), list):
            problems.add(("new_servos",), "new_servos needs 'assign': a list of plan IDs, in the order the servos are connected")
        else:
            start = new.get("from") or {}
            if not isinstance(start, dict):
                problems.add(("new_servos", "from"), "from must be a mapping {id, baud}")
                start = {}
            if isinstance(start, dict):
                fresh_id = start.get("id", 1)
                if not isinstance(fresh_id, int) or isinstance(fresh_id, bool) or not 0 <= fresh_id <= MAX_ID:
                    problems.add(("new_servos", "from", "id"), f"id {fresh_id!r} must be a whole number 0..252")
                    fresh_id = 1
                new_from["id"] = fresh_id
                new_from["baud"] = _rate(start.get("baud", 57600), problems, ("new_servos", "from", "baud")) or 57600
            taken: Dict[int, int] = {}
            for i, servo_id in enumerate(new["assign"]):
                where = ("new_servos", "assign", i)
                if not isinstance(servo_id, int) or isinstance(servo_id, bool):
                    problems.add(where, f"{servo_id!r} is not an ID; list the plan IDs, e.g. [1, 2, 3]")
                elif servo_id not in seen:
                    problems.add(where, f"ID {servo_id} is not one of the plan's servos")
                elif servo_id in taken:
                    problems.add(where, f"two new servos want ID {servo_id}")
                else:
                    taken[servo_id] = i
                    new_assign.append(servo_id)
    problems.raise_if_any()
    return Plan(name, bus.get("port"), baud, search, servos, new_from, new_assign)


def load_plan(path: Path) -> Plan:
    """Read and check a plan file.

    Raises:
        InputError: the file is missing or has problems (all listed, with lines).
    """
    return parse_plan(read_text(path, "plan"), str(path))
