"""The control-table registry: every Protocol 2.0 model, by name or number, from YAML data.

    from dxlcli.registry import get_registry
    table = get_registry().model("XM430-W350")
    table.item("goal_position").address   # 116
"""

from __future__ import annotations

import difflib
import functools
from typing import TYPE_CHECKING, Dict, List, Optional, Union

from dxlcli.errors import InputError

if TYPE_CHECKING:
    from dxlcli.registry.loader import ModelEntry
from dxlcli.registry.table import EEPROM, RAM, ControlTable, Item, normalise
from dxlcli.registry.units import (
    check_range,
    check_writable,
    from_bytes,
    parse_value,
    raw_limits,
    signed_value,
    to_bytes,
    to_unit,
)


class Registry:
    """All known models, looked up by name (any spelling) or model number.

    ``entries`` lists every model cheaply; a model's ControlTable is built on first use.
    """

    def __init__(self, entries: "List[ModelEntry]") -> None:
        self.entries = sorted(entries, key=lambda e: (e.family, e.name))
        self._by_number: Dict[int, ModelEntry] = {e.number: e for e in entries}
        self._by_name: Dict[str, ModelEntry] = {normalise(e.name): e for e in entries}

    @property
    def tables(self) -> List[ControlTable]:
        """Every model's table (builds them all: for checks and listings, not hot paths)."""
        return [e.table for e in self.entries]

    def by_number(self, number: int) -> Optional[ControlTable]:
        entry = self._by_number.get(number)
        return entry.table if entry else None

    def model(self, key: Union[str, int]) -> ControlTable:
        """A model by name (``xm430-w350``, ``XM430W350``) or number (``1020``).

        Raises:
            InputError: unknown model, with the nearest names.
        """
        if isinstance(key, int) or (isinstance(key, str) and key.isdigit()):
            entry = self._by_number.get(int(key))
            if entry is None:
                raise InputError(f"no model with number {key}; run 'dxl models' to list them")
            return entry.table
        entry = self._by_name.get(normalise(key))
        if entry is not None:
            return entry.table
        close = difflib.get_close_matches(normalise(key), list(self._by_name), n=3, cutoff=0.6)
        hint = (
            "; did you mean " + " or ".join(repr(self._by_name[c].name) for c in close) + "?"
            if close
            else "; run 'dxl models' to list them"
        )
        raise InputError(f"unknown model {key!r}{hint}")

    def names(self) -> List[str]:
        return [e.name for e in self.entries]


@functools.lru_cache(maxsize=1)
def get_registry() -> Registry:
    """The registry of the packaged data (and DXL_MODELS_PATH), loaded once."""
    from dxlcli.registry.loader import load_all

    return Registry(load_all())


__all__ = [
    "EEPROM",
    "RAM",
    "ControlTable",
    "Item",
    "Registry",
    "check_range",
    "check_writable",
    "from_bytes",
    "get_registry",
    "normalise",
    "parse_value",
    "raw_limits",
    "signed_value",
    "to_bytes",
    "to_unit",
]
