"""The sans-I/O Protocol 2.0 core: packets, CRC, stuffing, builders, stream parser.

Imports only the stdlib and ``dxlcli.errors``: no serial, click, rich or yaml.

The names below are loaded on first use (PEP 562): importing one small
module of the package (``protocol.numbers`` to parse an ID, say, for TAB
completion) does not load the parser and its C speed-up too.
"""

from __future__ import annotations

import importlib
from typing import Any, List

_HOMES = {  # name -> the module that defines it, imported on first use
    "ALERT_BIT": "instructions",
    "BACKUP_OPTIONS": "instructions",
    "BadFrame": "parser",
    "BROADCAST_ID": "instructions",
    "check_id": "packets",
    "CLEAR_OPTIONS": "instructions",
    "crc16": "crc",
    "decode_fields": "fields",
    "describe_error": "instructions",
    "encode": "packets",
    "encode_fast_reply": "fast",
    "encode_instruction": "packets",
    "encode_status": "packets",
    "ERROR_MEANINGS": "instructions",
    "error_name": "instructions",
    "ERROR_NAMES": "instructions",
    "Event": "parser",
    "FACTORY_RESET_OPTIONS": "instructions",
    "FastReply": "fast",
    "FastSlot": "fast",
    "Frame": "parser",
    "hex_bytes": "fields",
    "Instruction": "instructions",
    "instruction_key": "instructions",
    "instruction_title": "instructions",
    "InstructionPacket": "packets",
    "INSTRUCTIONS": "instructions",
    "le_value": "fields",
    "MAX_ID": "instructions",
    "Packet": "packets",
    "parse_all": "parser",
    "Reply": "instructions",
    "request_lengths": "fields",
    "split_fast_reply": "fast",
    "StatusPacket": "packets",
    "StreamParser": "parser",
    "stuff": "stuffing",
    "unstuff": "stuffing",
}


def __getattr__(name: str) -> Any:
    if name == "builders":
        return importlib.import_module("dxlcli.protocol.builders")
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"dxlcli.protocol.{home}"), name)
    globals()[name] = value  # later look-ups skip __getattr__
    return value


def __dir__() -> List[str]:
    return sorted(set(globals()) | set(__all__))


__all__ = [
    "ALERT_BIT",
    "BACKUP_OPTIONS",
    "BROADCAST_ID",
    "BadFrame",
    "CLEAR_OPTIONS",
    "ERROR_MEANINGS",
    "ERROR_NAMES",
    "Event",
    "FACTORY_RESET_OPTIONS",
    "FastReply",
    "FastSlot",
    "Frame",
    "INSTRUCTIONS",
    "Instruction",
    "InstructionPacket",
    "MAX_ID",
    "Packet",
    "Reply",
    "StatusPacket",
    "StreamParser",
    "builders",
    "check_id",
    "crc16",
    "decode_fields",
    "describe_error",
    "encode",
    "encode_fast_reply",
    "encode_instruction",
    "encode_status",
    "error_name",
    "hex_bytes",
    "instruction_key",
    "instruction_title",
    "le_value",
    "parse_all",
    "request_lengths",
    "split_fast_reply",
    "stuff",
    "unstuff",
]
