"""Registry lookups for `dxl frame` and `dxl sniff`: numbers for item names, and the namer of a stream.

``stream_namer`` builds a capture.naming.StreamNamer from ``--model`` and a
``--bus`` file (a ``dxl dump`` document or a simulator bus file: its
``servos`` list), read here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, Optional

from dxlcli.capture.naming import StreamNamer
from dxlcli.errors import InputError
from dxlcli.ops.frame_build import ResolvedItem
from dxlcli.registry import ControlTable, get_registry, parse_value, to_bytes


def item_resolver(model: str):
    """A function: item name -> ResolvedItem on ``model`` (values as raw numbers or with units)."""
    table = get_registry().model(model)

    def resolve(name: str) -> ResolvedItem:
        item = table.item(name)
        return ResolvedItem(item.name, item.address, item.size, lambda text: to_bytes(item, parse_value(item, text)))

    return resolve


def bus_tables(path: str) -> Dict[int, ControlTable]:
    """ID -> control table from a ``dxl dump`` file or a simulator bus file (YAML or JSON).

    Raises:
        InputError: unreadable file, no ``servos`` list, or an unknown model; naming the file.
    """
    from dxlcli.yamlfile import load_with_lines, read_text

    # the same bounded, tag-refusing reader as plans and dumps (JSON is YAML too)
    document, _ = load_with_lines(read_text(Path(path), "bus file"), path)
    servos = document.get("servos") if isinstance(document, dict) else None
    if not isinstance(servos, list) or not servos:
        raise InputError(f"{path}: no 'servos' list; give a 'dxl dump' file or a bus file (dxl sim init)")
    registry = get_registry()
    tables: Dict[int, ControlTable] = {}
    for number, servo in enumerate(servos, 1):
        if not isinstance(servo, dict) or not isinstance(servo.get("id"), int):
            raise InputError(f"{path}: servo {number} has no whole-number 'id'")
        model = servo.get("model", servo.get("model_number"))
        if model is None:
            raise InputError(f"{path}: servo {number} (ID {servo['id']}) has no 'model' or 'model_number'")
        try:
            tables[servo["id"]] = registry.model(model)
        except InputError as error:
            raise InputError(f"{path}: servo {number} (ID {servo['id']}): {error}") from None
    return tables


def stream_namer(model: Optional[str] = None, bus_file: Optional[str] = None) -> StreamNamer:
    """A namer from ``--model`` and/or ``--bus`` (the bus file's IDs win over the model)."""
    return StreamNamer(get_registry().model(model) if model else None, bus_tables(bus_file) if bus_file else None)
