"""Item names in a decoded stream, from the control tables: what the entries of a capture call each span.

A ``StreamNamer`` knows the model of each ID from ``--model`` (every ID), a
``--bus`` file (ops.naming reads it), or a ping reply seen earlier in the
stream (which wins: it is what the servo said about itself). Imports the
registry; never reads a file itself.

Each protocol has its own IDs (a line that mixes them may carry an ID 1 of
each): a model names the packets of the protocol its firmware speaks
(``ControlTable.protocol``). ``protocol1()`` is the namer of the 1.0 packets,
sharing this one's caches; it learns a model from the reply to a Read of
Model Number (address 0, 2 bytes or more), since a 1.0 ping reply carries
none.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional

from dxlcli.registry import ControlTable, Item, get_registry, signed_value, to_unit


def _protocol(table: Optional[ControlTable]) -> Optional[int]:
    return None if table is None else getattr(table, "protocol", 2)


class StreamNamer:
    """Names addresses in a decoded stream: from ``--model``, a bus file, or per ID from ping replies seen."""

    def __init__(self, default: Optional[ControlTable] = None, by_id: Optional[Dict[int, ControlTable]] = None) -> None:
        given = dict(by_id or {})
        # the 2.0 packets' tables here; a 1.0 model's (an AX-12A's) go to the 1.0 namer
        self.default = default if _protocol(default) != 1 else None
        self.by_id: Dict[int, ControlTable] = {i: t for i, t in given.items() if _protocol(t) != 1}
        self._default1 = default if _protocol(default) == 1 else None
        self._by_id1: Dict[int, ControlTable] = {i: t for i, t in given.items() if _protocol(t) == 1}
        # (table, address, length) -> (span name, the one item spanning it exactly): asked per packet
        self._spans: Dict[Any, Any] = {}
        self._found: Dict[Any, Optional[Item]] = {}  # (table, item name) -> the item, or None
        self._namer1: Optional["StreamNamer"] = None
        self._parent: Optional["StreamNamer"] = None
        self.version = 0  # bumped when a model is learnt: what names a span may change (capture.shapes keys on it)

    def protocol1(self) -> "StreamNamer":
        """The namer of the 1.0 packets: 1.0 models only, its own IDs, the same caches."""
        if self._parent is not None:
            return self
        if self._namer1 is None:
            namer = StreamNamer.__new__(StreamNamer)
            namer.default, namer.by_id = self._default1, self._by_id1
            namer._default1, namer._by_id1 = None, {}
            namer._spans, namer._found = self._spans, self._found
            namer._namer1, namer._parent = None, self
            namer.version = 0
            self._namer1 = namer
        return self._namer1

    def _span(self, table: ControlTable, address: int, length: int) -> Any:
        key = (id(table), address, length)
        found = self._spans.get(key)
        if found is None:
            item = table.at(address)
            found = (table.name_of(address, length), item if item is not None and item.size == length else None)
            if len(self._spans) < 1 << 16:
                self._spans[key] = found
        return found

    @property
    def knows_any(self) -> bool:
        if self._parent is not None:
            return self._parent.knows_any
        return self.default is not None or bool(self.by_id) or self._default1 is not None or bool(self._by_id1)

    def learn(self, servo_id: int, model_number: int) -> None:
        table = get_registry().by_number(model_number)
        if table is not None and self.by_id.get(servo_id) is not table:
            self.by_id[servo_id] = table
            self.version += 1

    def table_for(self, servo_id: int) -> Optional[ControlTable]:
        return self.by_id.get(servo_id, self.default)

    def __call__(self, servo_id: int, address: int, length: int) -> Optional[str]:
        table = self.table_for(servo_id)
        return table.name_of(address, length) if table else None

    def value(self, servo_id: int, address: int, length: int, raw: Optional[int]) -> Optional[int]:
        """``raw`` as the item's signed value when one item spans exactly these bytes."""
        table = self.table_for(servo_id)
        item = table.at(address) if table else None
        if raw is None or item is None or item.size != length:
            return raw
        return signed_value(item, raw)

    def describe(self, servo_id: int, address: Optional[int], length: Optional[int], raw: Optional[int], units: bool = False) -> Dict[str, Any]:
        """JSON fields for a span: ``item`` (its name), ``item_value`` (signed), ``value_in_unit`` and ``unit``.

        Empty when no model is known for the ID or no item starts at ``address``.
        """
        table = self.by_id.get(servo_id, self.default)
        if table is None or address is None or length is None:
            return {}
        name, item = self._span(table, address, length)
        if name is None:
            return {}
        out: Dict[str, Any] = {"item": name}
        if raw is not None and item is not None:
            value = signed_value(item, raw)
            out["item_value"] = value
            if units and item.unit is not None and item.scale is not None:
                out["value_in_unit"] = to_unit(item, value)
                out["unit"] = item.unit
        return out

    def find_item(self, servo_id: int, name: str) -> Optional[Item]:
        """The item called ``name`` on the model of ``servo_id``, if the model is known and has it."""
        table = self.table_for(servo_id)
        if table is None:
            return None
        key = (id(table), name)  # --item asks per packet; the name is normalised once per model
        if key not in self._found:
            self._found[key] = table.find(name)
        return self._found[key]

    def check_item(self, name: str) -> None:
        """Refuse an item name that no known model (--model, --bus) has.

        Raises:
            InputError: with the nearest names.
        """
        if self._parent is not None:
            return self._parent.check_item(name)
        tables: List[ControlTable] = [t for t in (self.default, self._default1) if t is not None]
        tables += list(self.by_id.values()) + list(self._by_id1.values())
        if tables and not any(t.find(name) for t in tables):
            tables[0].item(name)  # raises, suggesting the nearest names
