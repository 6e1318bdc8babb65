"""Registry lookups for `dxl frame`: item names for addresses, numbers for item names."""

from __future__ import annotations

from typing import Dict, Optional

from dxlcli.ops.frames import ResolvedItem
from dxlcli.registry import ControlTable, get_registry, parse_value, signed_value, to_bytes


def item_resolver(model: str):
    """A function: item name -> ResolvedItem on ``model`` (values as raw numbers or with units)."""
    table = get_registry().model(model)

    def resolve(name: str) -> ResolvedItem:
        item = table.item(name)
        return ResolvedItem(item.name, item.address, item.size, lambda text: to_bytes(item, parse_value(item, text)))

    return resolve


class StreamNamer:
    """Names addresses in a decoded stream: from ``--model``, or per ID from ping replies seen."""

    def __init__(self, default: Optional[ControlTable] = None) -> None:
        self.default = default
        self.by_id: Dict[int, ControlTable] = {}

    def learn(self, servo_id: int, model_number: int) -> None:
        table = get_registry().by_number(model_number)
        if table is not None:
            self.by_id[servo_id] = table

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


def stream_namer(model: Optional[str]) -> StreamNamer:
    return StreamNamer(get_registry().model(model) if model else None)
