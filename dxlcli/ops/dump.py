"""dump: a servo's whole control table in as few reads as possible, named and decoded.

The readable items are grouped into spans (split at write-only items and at
gaps too wide to be worth reading across), one Read per span: an X-series
servo takes two. The YAML form of a dump is what ``restore`` reads.
"""

from __future__ import annotations

import datetime
from typing import Any, Dict, List, Optional, Sequence, Tuple

from dxlcli.ops.session import Session
from dxlcli.ops.values import meaning
from dxlcli.registry import Item, from_bytes, to_unit

MAX_GAP = 32  # bytes of reserved space worth reading through rather than starting a new read
MAX_SPAN = 1024  # bytes per read; keeps every status packet well inside adapters' buffers
DUMP_FORMAT_VERSION = 1


def read_spans(items: Sequence[Item]) -> List[Tuple[int, int, List[Item]]]:
    """Group readable items into (start, length, items) spans."""
    spans: List[Tuple[int, int, List[Item]]] = []
    for item in sorted(items, key=lambda i: i.address):
        if not item.readable:
            continue
        if spans:
            start, length, members = spans[-1]
            gap = item.address - (start + length)
            blocked = any(not i.readable and start + length <= i.address < item.address for i in items)
            if gap <= MAX_GAP and not blocked and item.end - start <= MAX_SPAN:
                spans[-1] = (start, item.end - start, members + [item])
                continue
        spans.append((item.address, item.size, [item]))
    return spans


def dump_servo(session: Session, servo_id: int, area: Optional[str] = None) -> Dict[str, Any]:
    """Every item of ``servo_id`` (or one area), with value, meaning, unit value and whether it differs from its initial value."""
    info = session.info(servo_id)
    table = session.table(servo_id)
    items = table.area(area)
    values: Dict[str, int] = {}
    reads = 0
    for start, length, members in read_spans(items):
        block = session.bus.read(servo_id, start, length)
        reads += 1
        for item in members:
            values[item.name] = from_bytes(item, block[item.address - start : item.end - start])
    records = []
    for item in items:
        if item.name not in values:
            continue
        value = values[item.name]
        record: Dict[str, Any] = {
            "name": item.name,
            "address": item.address,
            "size": item.size,
            "access": item.access,
            "area": item.area,
            "value": value,
            "initial": item.initial,
            "differs": item.initial is not None and value != item.initial,
            "unit_value": to_unit(item, value),
            "unit": item.unit,
        }
        text = meaning(table, item, value)
        if text is not None:
            record["meaning"] = text
        records.append(record)
    return {
        "id": servo_id,
        "model": table.model,
        "model_number": info.model_number,
        "firmware": info.firmware,
        "reads": reads,
        "items": records,
    }


def dump_document(dumps: List[Dict[str, Any]], port: str, baud: int) -> Dict[str, Any]:
    """The YAML/JSON document of one or more dumps: what ``restore`` and ``diff`` read."""
    return {
        "dxlcli_dump": DUMP_FORMAT_VERSION,
        "taken": datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat(),
        "port": port,
        "baud": baud,
        "servos": [
            {
                "id": d["id"],
                "model": d["model"],
                "model_number": d["model_number"],
                "firmware": d["firmware"],
                "items": {r["name"]: r["value"] for r in d["items"]},
            }
            for d in dumps
        ],
    }


def dump_yaml(document: Dict[str, Any]) -> str:
    import yaml

    head = "# dxl dump: values are raw (signed where the item is); restore writes back the writable ones\n"
    return head + yaml.safe_dump(document, sort_keys=False, allow_unicode=True)
