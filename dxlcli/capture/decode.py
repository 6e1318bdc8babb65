"""Captured bytes to JSON-ready entries, one per packet or skipped run.

Each status packet is paired with the instruction it answers
(capture.pairing), items are named by a namer (capture.naming.StreamNamer,
from the registry), times are kept. A packet that failed its CRC keeps its
header fields but no values. Imports protocol and capture; the registry only
through the namer it is given.

Protocol 1.0 packets (capture.protocols: ``--protocol 1`` or a mixed
capture) get entries of the same shape, their fields from
``protocol.fields1``, their names from the namer's ``protocol1()``; every
packet's entry ends with ``protocol`` (1 or 2). A 1.0 status has no
instruction byte (``instruction_code`` null), no packet of 1.0 is stuffed,
and a failed checksum reads ``checksum bad`` and, as a failed CRC, shows no
values (``crc_expected``/``crc_received`` then hold the one-byte checksum).
"""

from __future__ import annotations

from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Tuple

from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH, Record, RecordStream, iter_records
from dxlcli.protocol import (
    BROADCAST_ID,
    BadFrame,
    Event,
    Frame,
    Instruction,
    InstructionPacket,
    Packet,
    StatusPacket,
    StreamParser,
    decode_fields,
    describe_error,
    hex_bytes,
    instruction_key,
    instruction_title,
    request_lengths,
)
from dxlcli.protocol import protocol1 as p1
from dxlcli.protocol.fields1 import decode_fields1, read_spans
from dxlcli.protocol.instructions import BACKUP_KEY, BACKUP_RESTORE, BACKUP_STORE, CLEAR_ERRORS, CLEAR_MULTI_TURN, CLEAR_OPTIONS
from dxlcli.protocol.parser import BAD_CRC
from dxlcli.protocol.parser1 import BAD_CHECKSUM, StreamParser1, parse_all1
from dxlcli.protocol.protocol1 import InstructionPacket1, StatusPacket1

Entry = Dict[str, Any]
# (servo_id, address, length) -> item name, or None. A namer may also have
# learn(servo_id, model_number) and describe(servo_id, address, length, raw, units).
ItemNamer = Callable[[int, int, int], Optional[str]]

# enum members bound once: _summary asks for them per packet
_WRITE, _REG_WRITE, _READ = int(Instruction.WRITE), int(Instruction.REG_WRITE), int(Instruction.READ)
_FACTORY_RESET, _CLEAR, _SYNC_READ = int(Instruction.FACTORY_RESET), int(Instruction.CLEAR), int(Instruction.SYNC_READ)
_SYNC_WRITE, _BACKUP = int(Instruction.SYNC_WRITE), int(Instruction.CONTROL_TABLE_BACKUP)

# ---------------------------------------------------------------- decode
# A namer (capture.naming.StreamNamer) answers, per ID: the item name of a span
# (__call__), the item's signed value (value), everything at once for the JSON
# fields (describe), and learns models from ping replies (learn).


def _label(address: int, length: int, servo_id: int, namer: Optional[ItemNamer], part: Optional[Dict[str, Any]] = None) -> str:
    """"Goal Position (116)", or "address 116"; ``part`` holds the name when _decorate found it."""
    if part is not None and hasattr(namer, "describe"):
        name = part.get("item")  # _decorate asked the namer already
    else:
        name = namer(servo_id, address, length) if namer else None
    return f"{name} ({address})" if name else f"address {address}"


def _shown(part: Dict[str, Any]) -> str:
    """A value as the summary line shows it: signed when an item says so, with its unit when asked."""
    value = part.get("item_value", part.get("value"))
    if part.get("value_in_unit") is not None:
        return f"{value} ({part['value_in_unit']:g} {part['unit']})"
    return str(value)


_KEYED_GOOD = {
    (_CLEAR, CLEAR_MULTI_TURN): "Clear multi-turn of {who}",
    (_CLEAR, CLEAR_ERRORS): "Clear errors of {who} (Error Clear)",
    (_BACKUP, BACKUP_STORE): "Control Table Backup: store to {who}",
    (_BACKUP, BACKUP_RESTORE): "Control Table Backup: restore to {who}",
}


def _keyed_summary(code: int, who: str, fields: Dict[str, Any]) -> str:
    """Clear / Control Table Backup: named only when option and key are right, else by number with the key sent."""
    title = "Clear" if code == _CLEAR else "Control Table Backup"
    if "option" not in fields:
        return f"{title} to {who}, no option"
    option, name = fields["option"], fields.get("option_name")
    if name is not None:
        key = CLEAR_OPTIONS[option][0] if code == _CLEAR else BACKUP_KEY
        if fields["key"] == hex_bytes(key):
            return _KEYED_GOOD[(code, option)].format(who=who)
    label = f"option 0x{option:02X}" + (f" ({name})" if name else "")
    sent = f"key {fields['key']}" if fields["key"] else "no key"
    return f"{title} {label} to {who}, {sent}"


def _no_data(packet: StatusPacket, request: Optional[InstructionPacket], label: str) -> str:
    """A read reply without data (an error status carries none): say what came instead of "= None"."""
    asked = request.title if request is not None else "Read"
    error = f"{describe_error(packet.error)}, " if packet.error else ""
    return f"{asked} reply from ID {packet.servo_id}: {error}no data for {label}"


def _summary(packet: Packet, fields: Dict[str, Any], namer: Optional[ItemNamer], request: Optional[InstructionPacket] = None) -> str:
    who = "broadcast" if packet.servo_id == BROADCAST_ID else f"ID {packet.servo_id}"
    if isinstance(packet, StatusPacket):
        head = f"Status from {who}"
        if packet.error:
            head += f": {describe_error(packet.error)}"
        if "model_number" in fields:
            return f"{head}: model {fields['model_number']}, firmware {fields['firmware']}"
        if "slots" in fields:
            parts = [
                f"ID {s['id']} = {_shown(s) if s['crc_ok'] else 'CRC bad'}"
                + (f" ({s['status_error_text']})" if s["status_error"] else "")
                for s in fields["slots"]
            ]
            return f"{head} (fast reply): " + ", ".join(parts)
        if fields.get("address") is not None and fields.get("data") is not None:
            address = fields["address"]
            if not fields["length"]:  # name what was asked: the reply spans nothing (as _read_reply does)
                asked = request_lengths(request, packet.servo_id) if request is not None else None
                name = namer(packet.servo_id, address, asked[0]) if namer is not None and asked else None
                return _no_data(packet, request, f"{name} ({address})" if name else f"address {address}")
            label = _label(address, fields["length"], packet.servo_id, namer, fields)
            return f"{head}: {label} = {_shown(fields)}"
        if fields.get("data") is not None:
            return f"{head}: data {fields['data']}"
        return head if packet.error else f"{head}: ok"
    title = packet.title
    code = packet.instruction
    if (code == _WRITE or code == _REG_WRITE) and "address" in fields:
        target = fields.get("item") or f"address {fields['address']}"
        tail = " (held until Action)" if code == _REG_WRITE else ""
        return f"{title} {target} = {_shown(fields)} to {who}{tail}"
    if code == _READ and "address" in fields:
        label = _label(fields["address"], fields["length"], packet.servo_id, namer, fields)
        return f"Read {label}, {fields['length']} bytes, from {who}"
    if code == _FACTORY_RESET and "option" in fields:
        return f"Factory Reset {who}: {fields['option_name'] or 'unknown option'}"
    if code == _CLEAR or code == _BACKUP:
        return _keyed_summary(code, who, fields)
    if "ids" in fields:
        ids = ", ".join(str(i) for i in fields["ids"])
        label = _label(fields["address"], fields["length"], fields["ids"][0], namer, fields)
        return f"{title} {label}, {fields['length']} bytes, from IDs {ids}"
    if "reads" in fields:
        parts = [
            f"ID {r['id']}: {_label(r['address'], r['length'], r['id'], namer, r)}, {r['length']} bytes"
            for r in fields["reads"]
        ]
        return f"{title} " + "; ".join(parts)
    if "writes" in fields and fields["writes"]:
        address = fields.get("address")
        parts = []
        for w in fields["writes"]:
            at, length = w.get("address", address), w.get("length", fields.get("length", 0))
            parts.append(f"ID {w['id']}: {_label(at, length, w['id'], namer, w)} = {_shown(w)}")
        return f"{title} " + "; ".join(parts)
    return f"{title} {who}"


def _decorate(packet: Packet, fields: Dict[str, Any], request: Optional[InstructionPacket], namer: Any, units: bool) -> None:
    """Add item names, signed values and (with ``units``) unit values from the registry to ``fields``."""
    describe = getattr(namer, "describe", None)
    if describe is None:
        return
    servo_id = packet.servo_id
    address, length = fields.get("address"), fields.get("length")
    if address is not None and length is not None:
        # a group instruction goes to 254: name its span on the model of the first ID it lists
        first = fields["ids"][0] if fields.get("ids") else fields["writes"][0]["id"] if fields.get("writes") else servo_id
        fields.update(describe(first, address, length, fields.get("value"), units))
    for write in fields.get("writes") or ():
        write.update(describe(write["id"], write.get("address", address), write.get("length", length), write.get("value"), units))
    for read in fields.get("reads") or ():
        read.update(describe(read["id"], read["address"], read["length"], None, units))
    if fields.get("slots") and request is not None:
        asked, _ = decode_fields(request)
        spans = {r["id"]: (r["address"], r["length"]) for r in asked.get("reads", ())}
        for slot in fields["slots"]:
            at, size = spans.get(slot["id"], (asked.get("address"), asked.get("length")))
            if at is not None and size is not None:
                slot.update(describe(slot["id"], at, size, slot.get("value"), units))


_READ_CODES = (Instruction.READ, Instruction.SYNC_READ, Instruction.BULK_READ)
_layout: List[Any] = [None, None]  # [request, {servo_id: (address, length)} or None]: the last request read
_LAYOUTS: Dict[Tuple[int, int, bytes], Optional[Dict[int, Tuple[int, int]]]] = {}  # by the request's shape: a loop repeats it
_LAYOUTS_LIMIT = 4096
_ERROR_TEXTS: Dict[int, str] = {}


def _error_text(error: int) -> str:
    text = _ERROR_TEXTS.get(error)
    if text is None:
        text = _ERROR_TEXTS[error] = describe_error(error)
    return text


def _read_layout(request: InstructionPacket) -> Optional[Dict[int, Tuple[int, int]]]:
    """Where each ID's data comes from in a (good) read request; decoded once per request shape."""
    if _layout[0] is request:
        return _layout[1]
    key = (request.instruction, request.servo_id, request.params)
    layout = _LAYOUTS.get(key, False)
    if layout is False:
        fields, problem = decode_fields(request)
        layout = None
        if problem is None:
            if request.instruction == _READ:
                layout = {request.servo_id: (fields["address"], fields["length"])}
            elif request.instruction == _SYNC_READ:
                layout = {i: (fields["address"], fields["length"]) for i in fields["ids"]}
            else:
                layout = {r["id"]: (r["address"], r["length"]) for r in fields["reads"]}
        if len(_LAYOUTS) >= _LAYOUTS_LIMIT:
            _LAYOUTS.clear()
        _LAYOUTS[key] = layout
    _layout[0], _layout[1] = request, layout
    return layout


def _reply_span(packet: StatusPacket, request: InstructionPacket) -> Optional[Tuple[int, int]]:
    """(address, length) that a good read request asked of this reply's ID; None when it is not such a reply."""
    if packet.servo_id == BROADCAST_ID or request.instruction not in _READ_CODES:
        return None
    layout = _read_layout(request)
    return layout.get(packet.servo_id) if layout is not None else None


def _size_problem(error: int, size: int, span: Tuple[int, int]) -> Optional[str]:
    return f"{size} data bytes, the request asked for {span[1]}" if error == 0 and size != span[1] else None


def record_problem(record: Record) -> Optional[str]:
    """The ``problem`` the entry of a record of a good packet carries, found without building the entry (filters)."""
    packet, request = record.event.packet, record.request
    if packet.__class__ is StatusPacket:
        span = _reply_span(packet, request) if request is not None else None
        if span is not None:
            return _size_problem(packet.error, len(packet.params), span)
        return decode_fields(packet, request)[1]
    if packet.__class__ is StatusPacket1 or packet.__class__ is InstructionPacket1:
        return decode_fields1(packet, request)[1]
    return decode_fields(packet)[1]


def record_view(record: Record) -> Optional[Entry]:
    """What filters read of a record's entry (kind, IDs, spans, trouble, pairing), without names, hex or summary.

    None for a skipped run, a bad CRC, a ping reply and a 1.0 packet: their
    entries are built (a ping reply, or a 1.0 read of Model Number, teaches
    the namer its model). Equal, in every key a filter reads, to the entry
    ``record_entry`` builds.
    """
    event = record.event
    if event.__class__ is not Frame:
        return None
    packet, request = event.packet, record.request
    if packet.__class__ is StatusPacket1 or packet.__class__ is InstructionPacket1:
        return None
    if packet.__class__ is StatusPacket:
        if request is not None and request.instruction == Instruction.PING:
            return None
        span = _reply_span(packet, request) if request is not None else None
        if span is not None:
            size = len(packet.params)
            fields, problem = {"address": span[0], "length": size}, _size_problem(packet.error, size, span)
        else:
            fields, problem = decode_fields(packet, request)
        return {"kind": "status", "id": packet.servo_id, "instruction": "status", "crc_ok": True, "status_error": packet.error,
                "fields": fields, "problem": problem, "reply_to": record.reply_to, "unsolicited": record.unsolicited,
                "index": record.index}
    fields, problem = decode_fields(packet)
    return {"kind": "instruction", "id": packet.servo_id, "instruction": instruction_key(packet.instruction), "crc_ok": True,
            "fields": fields, "problem": problem, "reply_to": None, "missing_replies": record.missing or [],
            "retry_of": record.retry_of, "index": record.index}


def _label_and_shown(described: Dict[str, Any], address: int, value: Any) -> Tuple[str, Any]:
    """How a summary names a span and shows its value, from what the namer's ``describe`` said of it."""
    if not described:
        return f"address {address}", value
    shown = described.get("item_value", value)
    if described.get("value_in_unit") is not None:
        shown = f"{shown} ({described['value_in_unit']:g} {described['unit']})"
    return f"{described['item']} ({address})", shown


def _read_reply(packet: StatusPacket, request: InstructionPacket, namer: Any, units: bool) -> Optional[Tuple[Dict[str, Any], Optional[str], str]]:
    """``(fields, problem, summary)`` of the common case, the reply to a read, in one pass; None for any other.

    The same dict and sentence as decode_fields + _decorate + _summary give
    (tests/capture/test_summary.py compares them): a Sync Read's six replies
    would each decode the request twice, and name and phrase their value in a
    dozen calls.
    """
    span = _reply_span(packet, request)
    if span is None:
        return None
    servo_id, error, params = packet.servo_id, packet.error, packet.params
    size = len(params)
    address = span[0]
    value = int.from_bytes(params, "little") if 1 <= size <= 8 else None
    fields = {
        "status_error_text": _error_text(error),
        "address": address,
        "length": size,
        "data": params.hex(" ").upper(),
        "value": value,
    }
    problem = _size_problem(error, size, span)
    shown: Any = value
    describe = getattr(namer, "describe", None)
    if describe is not None:
        described = describe(servo_id, address, size, value, units)
        fields.update(described)
        label, shown = _label_and_shown(described, address, value)
    else:
        name = namer(servo_id, address, size) if namer else None
        label = f"{name} ({address})" if name else f"address {address}"
    if not size:  # nothing to show: name the span that was asked, as _summary does
        name = namer(servo_id, address, span[1]) if namer is not None else None
        return fields, problem, _no_data(packet, request, f"{name} ({address})" if name else f"address {address}")
    head = f"Status from ID {servo_id}: {_error_text(error)}" if error else f"Status from ID {servo_id}"
    return fields, problem, f"{head}: {label} = {shown}"


def _sync_write(packet: InstructionPacket, namer: Any, units: bool) -> Optional[Tuple[Dict[str, Any], Optional[str], str]]:
    """``(fields, problem, summary)`` of a good Sync Write (a control loop's other half) in one pass; None otherwise.

    The same as decode_fields + _decorate + _summary give (tests/capture/test_summary.py compares them).
    """
    describe = getattr(namer, "describe", None)
    if describe is None and namer is not None:
        return None  # a plain name function: the general path
    fields, problem = decode_fields(packet)
    writes = fields.get("writes")
    if problem is not None or not writes:
        return None
    address, length = fields["address"], fields["length"]
    parts = []
    if describe is None:
        label = f"address {address}"
        for write in writes:
            parts.append(f"ID {write['id']}: {label} = {write['value']}")
    else:
        fields.update(describe(writes[0]["id"], address, length, None, units))
        for write in writes:
            described = describe(write["id"], address, length, write["value"], units)
            write.update(described)
            label, shown = _label_and_shown(described, address, write["value"])
            parts.append(f"ID {write['id']}: {label} = {shown}")
    return fields, None, f"{packet.title} " + "; ".join(parts)


def _frame_entry(frame: Frame, request: Optional[InstructionPacket], namer: Optional[ItemNamer], time: Optional[float], units: bool = False) -> Entry:
    packet = frame.packet
    cls = packet.__class__
    is_status = cls is StatusPacket
    if not is_status and cls is not InstructionPacket and getattr(packet, "protocol", 2) == 1:
        return _frame_entry1(frame, request, namer, time, units)
    if is_status:
        reply = _read_reply(packet, request, namer, units) if request is not None else None
    else:
        reply = _sync_write(packet, namer, units) if packet.instruction == _SYNC_WRITE else None
    if reply is not None:
        fields, problem, summary = reply
    else:
        fields, problem = decode_fields(packet, request) if is_status else decode_fields(packet)
        if namer is not None:
            _decorate(packet, fields, request, namer, units)
        summary = _summary(packet, fields, namer, request)
    entry: Entry = {
        "kind": "status" if is_status else "instruction",
        "offset": frame.offset,
        "time": time,
        "id": packet.servo_id,
        "instruction": instruction_key(packet.instruction),
        "instruction_code": int(packet.instruction),
        "params": packet.params.hex(" ").upper(),
        "crc_ok": True,
        "stuffed": frame.stuffed,
        "raw": frame.raw.hex(" ").upper(),
    }
    if is_status:
        # "status_error", not "error": in the JSON contract "error" is a failed record's {message, exit_code}
        entry["status_error"] = packet.error
        entry["status_error_text"] = _error_text(packet.error)
    entry["fields"] = fields
    entry["problem"] = problem
    entry["summary"] = summary
    return entry


# ---------------------------------------------------------------- Protocol 1.0
_WRITE_1, _REG_WRITE_1, _READ_1 = int(p1.Instruction1.WRITE), int(p1.Instruction1.REG_WRITE), int(p1.Instruction1.READ)
_FACTORY_RESET_1 = int(p1.Instruction1.FACTORY_RESET)
_CLASSES_1 = (InstructionPacket1, StatusPacket1)


def namer1(namer: Any) -> Any:
    """The namer of 1.0 packets: ``namer.protocol1()`` (a StreamNamer's), or ``namer`` itself (a plain function)."""
    view = getattr(namer, "protocol1", None)
    return view() if view is not None else namer


def _learn1(packet: StatusPacket, request: Optional[InstructionPacket], namer: Any) -> None:
    """A reply to a 1.0 read of Model Number (address 0, two bytes or more): the namer learns the ID's model."""
    learn = getattr(namer, "learn", None)
    if learn is None or request is None:
        return
    spans = read_spans(request)
    span = spans.get(packet.servo_id) if spans else None
    params = packet.params
    if span is not None and span[0] == 0 and span[1] >= 2 and len(params) == span[1]:
        learn(packet.servo_id, params[0] | (params[1] << 8))


def _summary1(packet: Packet, fields: Dict[str, Any], namer: Any, request: Optional[InstructionPacket]) -> str:
    """The summary line of a 1.0 packet: the 2.0 one's words, 1.0's error bits and instructions."""
    who = "broadcast" if packet.servo_id == BROADCAST_ID else f"ID {packet.servo_id}"
    if isinstance(packet, StatusPacket):
        head = f"Status from {who}"
        if packet.error:
            head += f": {packet.error_text}"
        if fields.get("address") is not None and fields.get("data") is not None:
            address = fields["address"]
            if not fields["length"]:  # an error status without the data: name the span that was asked
                spans = read_spans(request) if request is not None else None
                asked = spans.get(packet.servo_id) if spans else None
                name = namer(packet.servo_id, address, asked[1]) if namer is not None and asked else None
                label = f"{name} ({address})" if name else f"address {address}"
                error = f"{packet.error_text}, " if packet.error else ""
                title = request.title if request is not None else "Read"
                return f"{title} reply from {who}: {error}no data for {label}"
            label = _label(address, fields["length"], packet.servo_id, namer, fields)
            return f"{head}: {label} = {_shown(fields)}"
        if fields.get("data") is not None:
            return f"{head}: data {fields['data']}"
        return head if packet.error else f"{head}: ok"
    title, code = packet.title, packet.instruction
    if (code == _WRITE_1 or code == _REG_WRITE_1) and "address" in fields:
        target = fields.get("item") or f"address {fields['address']}"
        tail = " (held until Action)" if code == _REG_WRITE_1 else ""
        return f"{title} {target} = {_shown(fields)} to {who}{tail}"
    if code == _READ_1 and "address" in fields:
        label = _label(fields["address"], fields["length"], packet.servo_id, namer, fields)
        return f"Read {label}, {fields['length']} bytes, from {who}"
    if code == _FACTORY_RESET_1:
        return f"Factory Reset {who}: reset all, ID and baud rate included"
    if "reads" in fields:
        parts = [f"ID {r['id']}: {_label(r['address'], r['length'], r['id'], namer, r)}, {r['length']} bytes" for r in fields["reads"]]
        return f"{title} " + "; ".join(parts)
    if fields.get("writes"):
        parts = [f"ID {w['id']}: {_label(fields['address'], fields['length'], w['id'], namer, w)} = {_shown(w)}" for w in fields["writes"]]
        return f"{title} " + "; ".join(parts)
    return f"{title} {who}"


def _frame_entry1(frame: Frame, request: Optional[InstructionPacket], namer: Any, time: Optional[float], units: bool = False) -> Entry:
    """The entry of a good 1.0 packet: the keys of a 2.0 one, in the same order."""
    packet = frame.packet
    is_status = isinstance(packet, StatusPacket)
    names = namer1(namer) if namer is not None else None
    if is_status:
        _learn1(packet, request, names)
    fields, problem = decode_fields1(packet, request)
    if names is not None:
        _decorate(packet, fields, request, names, units)
    entry: Entry = {
        "kind": "status" if is_status else "instruction",
        "offset": frame.offset,
        "time": time,
        "id": packet.servo_id,
        "instruction": packet.key,
        "instruction_code": None if is_status else int(packet.instruction),  # a 1.0 status has no instruction byte
        "params": packet.params.hex(" ").upper(),
        "crc_ok": True,
        "stuffed": False,  # 1.0 has no byte stuffing
        "raw": frame.raw.hex(" ").upper(),
    }
    if is_status:
        entry["status_error"] = packet.error
        entry["status_error_text"] = packet.error_text
    entry["fields"] = fields
    entry["problem"] = problem
    entry["summary"] = _summary1(packet, fields, names, request)
    return entry


def _bad_entry1(bad: BadFrame, time: Optional[float], is_status: bool) -> Entry:
    """A 1.0 packet that failed its checksum: its ID and (for an instruction) its code, no values."""
    code = bad.instruction
    title = "Status" if is_status else p1.instruction_title(code)
    return {
        "kind": "status" if is_status else "instruction",
        "offset": bad.offset,
        "time": time,
        "id": bad.servo_id,
        "instruction": "status" if is_status else p1.instruction_key(code),
        "instruction_code": None if is_status else code,
        "params": None,
        "crc_ok": False,
        "crc_expected": f"0x{bad.crc_expected:02X}",
        "crc_received": f"0x{bad.crc_received:02X}",
        "stuffed": None,
        "raw": hex_bytes(bad.raw),
        "fields": None,
        "problem": bad.reason,
        "summary": f"{bad.reason}: {title} of ID {bad.servo_id}, values not shown",
    }


def _bad_entry(bad: BadFrame, time: Optional[float]) -> Entry:
    if bad.kind == BAD_CRC:
        is_status = bad.instruction == Instruction.STATUS
        title = "Status" if is_status else instruction_title(bad.instruction)
        return {
            "kind": "status" if is_status else "instruction",
            "offset": bad.offset,
            "time": time,
            "id": bad.servo_id,
            "instruction": instruction_key(bad.instruction),
            "instruction_code": bad.instruction,
            "params": None,
            "crc_ok": False,
            "crc_expected": f"0x{bad.crc_expected:04X}",
            "crc_received": f"0x{bad.crc_received:04X}",
            "stuffed": None,
            "raw": hex_bytes(bad.raw),
            "fields": None,
            "problem": bad.reason,
            "summary": f"{bad.reason}: {title} of ID {bad.servo_id}, values not shown",
        }
    return {
        "kind": "skipped",
        "offset": bad.offset,
        "time": time,
        "raw": hex_bytes(bad.raw),
        "length": len(bad.raw),
        "reason": bad.reason,
        "reason_code": bad.kind,
    }


def record_entry(record: Record, namer: Optional[ItemNamer] = None, units: bool = False) -> Entry:
    """The JSON-ready dict of one record: the frame mode's fields, ``time``, and the pairing.

    Packets carry ``reply_to`` (the index of the instruction a status answers);
    instructions ``replies``, ``missing_replies`` (IDs) and ``retry_of``;
    statuses ``latency_s`` and ``unsolicited``. Skipped runs carry neither.
    """
    event = record.event
    protocol = 2
    if event.__class__ is Frame:
        entry = _frame_entry(event, record.request, namer, record.time, units)
        if entry["kind"] == "status":
            learn = getattr(namer, "learn", None)
            if learn is not None and "model_number" in entry["fields"]:
                learn(event.packet.servo_id, entry["fields"]["model_number"])
        if event.packet.__class__ in _CLASSES_1:
            protocol = 1
    elif event.kind == BAD_CHECKSUM:
        status1 = record.status1
        entry = _bad_entry1(event, record.time, status1 if status1 is not None else event.instruction not in p1.TITLES)
        protocol = 1
    else:
        entry = _bad_entry(event, record.time)
    kind = entry["kind"]
    if kind == "instruction":
        entry["reply_to"] = None
        entry["replies"] = record.replies if record.replies is not None else []
        entry["missing_replies"] = record.missing if record.missing is not None else []
        entry["retry_of"] = record.retry_of
    elif kind == "status":
        entry["reply_to"] = record.reply_to
        entry["latency_s"] = record.latency_s
        entry["unsolicited"] = record.unsolicited
    entry["index"] = record.index
    if kind != "skipped":
        entry["protocol"] = protocol
    return entry


Chunks = Iterable[Tuple[bytes, Optional[List[Tuple[int, float]]]]]


def decode_records(chunks: Chunks, namer: Optional[ItemNamer] = None, units: bool = False, max_length: int = CAPTURE_MAX_LENGTH,
                   protocol: Any = 2) -> Iterator[Tuple[Record, Entry]]:
    """``(record, entry)`` for every packet and skipped run of a capture, streaming (``protocol``: 1, 2 or "auto")."""
    for record in iter_records(chunks, max_length, protocol):
        yield record, record_entry(record, namer, units)


def decode_chunks(chunks: Chunks, namer: Optional[ItemNamer] = None, units: bool = False, max_length: int = CAPTURE_MAX_LENGTH,
                  protocol: Any = 2) -> Iterator[Entry]:
    """An entry for every packet and skipped run of a capture given as ``(bytes, marks)`` chunks."""
    for record in iter_records(chunks, max_length, protocol):
        yield record_entry(record, namer, units)


def decode_stream(data: bytes, namer: Optional[ItemNamer] = None, max_length: int = CAPTURE_MAX_LENGTH, protocol: Any = 2) -> List[Entry]:
    """Decode a whole capture. Each status entry carries ``reply_to``: the index
    of the instruction it answers, or None."""
    return list(decode_chunks([(data, None)], namer, max_length=max_length, protocol=protocol))


def iter_entries(events: Iterable[Event], namer: Optional[ItemNamer] = None) -> Iterator[Entry]:
    """Entries for parser events already in hand, pairing replies with requests."""
    stream = RecordStream()
    for record in stream.add_events(list(events)) + stream.expire():
        yield record_entry(record, namer)


def entry_is_clean(entry: Entry) -> bool:
    """True for a packet that passed its CRC and decoded without a problem."""
    return entry["kind"] != "skipped" and entry["crc_ok"] and not entry.get("problem")


class TrafficDecoder:
    """``--verbose``: entries for the frames a Bus sends and receives, as they pass.

    Received bytes come in pieces (a header, then the rest), so they go through
    one parser and each packet is given once it is whole; whatever is left when
    the next request goes out (a reply cut short) is given then.

    ``protocol=1``: a bus that speaks 1.0 (and may ask in 2.0 first): what is
    sent is read as instructions, what is received as statuses, of either protocol.
    """

    def __init__(self, protocol: int = 2) -> None:
        self.protocol = protocol
        self._received: Any = None

    def sent(self, data: bytes) -> List[Entry]:
        """The entries of a request (call ``flush`` first: what it gives was received before)."""
        if self.protocol == 1:
            return list(iter_entries(parse_all1(data, "instruction", both=True)))
        return decode_stream(data)

    def received(self, data: bytes) -> List[Entry]:
        if self._received is None:
            self._received = StreamParser1("status", both=True, max_length_2=4096) if self.protocol == 1 else StreamParser(max_length=4096)
        return list(iter_entries(self._received.feed(data)))

    def flush(self) -> List[Entry]:
        if self._received is None:
            return []
        entries = list(iter_entries(self._received.close()))
        self._received = None
        return entries
