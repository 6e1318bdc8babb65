"""Instruction names as people type them: ``write``, ``sync-write``, ``"Sync Write"``, ``0x83``.

What ``--instruction`` takes (dxl frame decode, dxl sniff). Needs no control
table: only the instruction set. Imports protocol and errors.
"""

from __future__ import annotations

import re
from typing import Dict, List, Sequence

from dxlcli.errors import InputError
from dxlcli.protocol.instructions import INSTRUCTIONS, Instruction, instruction_key


def _norm(text: str) -> str:
    return re.sub(r"[^0-9a-z]", "", text.lower())


_BY_NAME: Dict[str, str] = {}
for _code in INSTRUCTIONS:
    _key = instruction_key(_code)
    _BY_NAME[_norm(_key)] = _key
    _BY_NAME[_norm(INSTRUCTIONS[_code].title)] = _key
_BY_NAME["backup"] = instruction_key(Instruction.CONTROL_TABLE_BACKUP)  # the word `frame encode backup` takes


def instruction_names(words: Sequence[str]) -> List[str]:
    """Instruction keys (``sync_write``) for words like ``write``, ``sync-write``, ``"Sync Write"``, ``0x83``.

    Raises:
        InputError: an unknown name, listing the known ones.
    """
    keys = []
    for word in words:
        text = word.strip()
        key = None
        if re.fullmatch(r"0[xX][0-9A-Fa-f]{1,2}|[0-9]{1,3}", text):
            code = int(text, 0) if text.lower().startswith("0x") else int(text)
            key = instruction_key(code) if code <= 0xFF else None
        else:
            key = _BY_NAME.get(_norm(text))
        if key is None:
            known = ", ".join(sorted({k.replace("_", "-") for k in _BY_NAME.values()}))
            raise InputError(f"unknown instruction {word!r}; use one of: {known} (or a code such as 0x83)")
        keys.append(key)
    return keys
