"""`dxl frame`: build packets from words, and decode captured bytes into named, checked frames.

``decode_stream`` turns bytes into JSON-ready dicts (one per packet or skipped
run), pairing each status packet with the instruction it answers. A packet
that failed its CRC keeps its header fields but no values.
Imports protocol, capture and errors; never click or rich.
"""

from __future__ import annotations

from typing import Any, Callable, Dict, List, Optional, Sequence

from dxlcli.capture.hextext import parse_hex_token
from dxlcli.errors import InputError
from dxlcli.protocol import (
    BROADCAST_ID,
    INSTRUCTIONS,
    BadFrame,
    Frame,
    Instruction,
    InstructionPacket,
    Packet,
    Reply,
    StatusPacket,
    StreamParser,
    builders,
    decode_fields,
    describe_error,
    encode,
    hex_bytes,
    instruction_key,
    instruction_title,
)
from dxlcli.protocol.parser import BAD_CRC, DEFAULT_MAX_LENGTH

Entry = Dict[str, Any]
# (servo_id, address, length) -> item name, or None. A namer may also have
# learn(servo_id, model_number) and value(servo_id, address, length, raw).
ItemNamer = Callable[[int, int, int], Optional[str]]


def _value(namer: Optional[ItemNamer], servo_id: int, address: int, length: int, raw: Optional[int]) -> Optional[int]:
    signed = getattr(namer, "value", None)
    return signed(servo_id, address, length, raw) if signed else raw


# ---------------------------------------------------------------- encode
def parse_int(text: str, what: str) -> int:
    """A decimal or 0x-prefixed whole number."""
    try:
        return int(text, 0) if text.lower().startswith("0x") else int(text, 10)
    except ValueError:
        raise InputError(f"{what} must be a whole number (decimal or 0x hex), not {text!r}") from None


def parse_servo_id(text: str, what: str = "ID") -> int:
    if text.lower() in ("broadcast", "bc"):
        return BROADCAST_ID
    return parse_int(text, what)


_RESET_WORDS = {"all": 0xFF, "keep-id": 0x01, "keep-id-baud": 0x02}


def _split(token: str, parts: int, form: str) -> List[str]:
    pieces = token.split(":")
    if len(pieces) != parts:
        raise InputError(f"{token!r} is not of the form {form}")
    return pieces


# name -> usage
ENCODE_FORMS: Dict[str, str] = {
    "ping": "ping ID",
    "read": "read ID ADDRESS LENGTH",
    "write": "write ID ADDRESS DATA",
    "reg-write": "reg-write ID ADDRESS DATA",
    "action": "action ID",
    "factory-reset": "factory-reset ID OPTION",
    "reboot": "reboot ID",
    "clear": "clear ID",
    "sync-read": "sync-read ADDRESS LENGTH ID...",
    "fast-sync-read": "fast-sync-read ADDRESS LENGTH ID...",
    "sync-write": "sync-write ADDRESS LENGTH ID:DATA...",
    "bulk-read": "bulk-read ID:ADDRESS:LENGTH...",
    "fast-bulk-read": "fast-bulk-read ID:ADDRESS:LENGTH...",
    "bulk-write": "bulk-write ID:ADDRESS:DATA...",
    "status": "status ID ERROR [PARAMS]",
}

# (address or item name) -> (address, size, value encoder) when a registry is in play
AddressResolver = Callable[[str], Optional["ResolvedItem"]]


class ResolvedItem:
    """An item name resolved by the registry: where it is and how to encode a number for it."""

    def __init__(self, name: str, address: int, size: int, encode_value: Callable[[str], bytes]) -> None:
        self.name, self.address, self.size, self.encode_value = name, address, size, encode_value


def _address(text: str, resolve: Optional[AddressResolver]) -> "tuple[int, Optional[ResolvedItem]]":
    try:
        return parse_int(text, "ADDRESS"), None
    except InputError:
        if resolve is None:
            raise InputError(
                f"ADDRESS {text!r} is not a number; to use an item name, say which model with --model"
            ) from None
        item = resolve(text)
        return item.address, item


def _data(words: Sequence[str], item: Optional[ResolvedItem], form: str) -> bytes:
    if not words:
        raise InputError(f"missing DATA; usage: {form}")
    if item is not None:
        if len(words) != 1:
            raise InputError(f"give one number for {item.name}, not {len(words)} words")
        return item.encode_value(words[0])
    return parse_hex_token(" ".join(words), "DATA")


def build_packet(name: str, args: Sequence[str], resolve: Optional[AddressResolver] = None) -> Packet:
    """The packet that ``dxl frame encode NAME ARGS...`` describes.

    Raises:
        InputError: unknown form, wrong argument count, bad number, hex or ID.
    """
    form = ENCODE_FORMS.get(name)
    if form is None:
        raise InputError(f"unknown instruction {name!r}; use one of: {', '.join(ENCODE_FORMS)}")
    args = list(args)

    def need(count: int, exact: bool = True) -> None:
        if len(args) < count or (exact and len(args) != count):
            raise InputError(f"{name} takes {form.split(' ', 1)[1]}; got {len(args)} argument(s)")

    if name in ("ping", "action", "reboot", "clear"):
        need(1)
        servo_id = parse_servo_id(args[0])
        return {
            "ping": builders.ping,
            "action": builders.action,
            "reboot": builders.reboot,
            "clear": builders.clear_multi_turn,
        }[name](servo_id)
    if name == "read":
        need(3)
        address, item = _address(args[1], resolve)
        return builders.read(parse_servo_id(args[0]), address, parse_int(args[2], "LENGTH"))
    if name in ("write", "reg-write"):
        need(3, exact=False)
        address, item = _address(args[1], resolve)
        data = _data(args[2:], item, form)
        build = builders.write if name == "write" else builders.reg_write
        return build(parse_servo_id(args[0]), address, data)
    if name == "factory-reset":
        need(2)
        word = args[1].lower()
        option = _RESET_WORDS[word] if word in _RESET_WORDS else parse_int(args[1], "OPTION")
        return builders.factory_reset(parse_servo_id(args[0]), option)
    if name in ("sync-read", "fast-sync-read"):
        need(3, exact=False)
        address, _ = _address(args[0], resolve)
        ids = [parse_servo_id(a) for a in args[2:]]
        return builders.sync_read(address, parse_int(args[1], "LENGTH"), ids, fast=name.startswith("fast"))
    if name == "sync-write":
        need(3, exact=False)
        address, _ = _address(args[0], resolve)
        writes = {}
        for token in args[2:]:
            id_text, data_text = _split(token, 2, "ID:DATA")
            servo_id = parse_servo_id(id_text)
            if servo_id in writes:
                raise InputError(f"ID {servo_id} appears twice in the sync write; each ID may appear once")
            writes[servo_id] = parse_hex_token(data_text, f"DATA for ID {servo_id}")
        return builders.sync_write(address, parse_int(args[1], "LENGTH"), writes)
    if name in ("bulk-read", "fast-bulk-read"):
        need(1, exact=False)
        entries = []
        for token in args:
            id_text, address_text, length_text = _split(token, 3, "ID:ADDRESS:LENGTH")
            address, _ = _address(address_text, resolve)
            entries.append((parse_servo_id(id_text), address, parse_int(length_text, "LENGTH")))
        return builders.bulk_read(entries, fast=name.startswith("fast"))
    if name == "bulk-write":
        need(1, exact=False)
        entries = []
        for token in args:
            id_text, address_text, data_text = _split(token, 3, "ID:ADDRESS:DATA")
            address, _ = _address(address_text, resolve)
            entries.append((parse_servo_id(id_text), address, parse_hex_token(data_text, "DATA")))
        return builders.bulk_write(entries)
    # status
    need(2, exact=False)
    params = parse_hex_token(" ".join(args[2:]), "PARAMS") if len(args) > 2 else b""
    return builders.status(parse_servo_id(args[0]), parse_int(args[1], "ERROR"), params)


def encode_result(packet: Packet) -> Entry:
    """What `frame encode` reports: the wire hex and the packet's parts."""
    wire = encode(packet)
    # header(4) ID LEN(2) INST [ERR] PARAMS CRC(2): anything beyond is stuffing
    unstuffed_length = 10 + (1 if isinstance(packet, StatusPacket) else 0) + len(packet.params)
    return {
        "hex": hex_bytes(wire),
        "length": len(wire),
        "id": packet.servo_id,
        "instruction": packet.key,
        "instruction_code": int(packet.instruction),
        "params": hex_bytes(packet.params),
        "crc": hex_bytes(wire[-2:]),
        "stuffed": len(wire) > unstuffed_length,
    }


# ---------------------------------------------------------------- decode
def _expects_reply_from(request: InstructionPacket, servo_id: int) -> bool:
    info = INSTRUCTIONS.get(request.instruction)
    if info is None:
        return False
    if info.reply == Reply.COMBINED:
        return servo_id == BROADCAST_ID
    if info.reply == Reply.PER_ID:
        fields, _ = decode_fields(request)
        ids = fields.get("ids") or [r["id"] for r in fields.get("reads", [])]
        return servo_id in ids
    if request.servo_id == BROADCAST_ID:
        return request.instruction == Instruction.PING
    return info.reply == Reply.ONE and request.servo_id == servo_id


def _label(address: int, length: int, servo_id: int, namer: Optional[ItemNamer]) -> str:
    name = namer(servo_id, address, length) if namer else None
    return f"{name} ({address})" if name else f"address {address}"


def _summary(packet: Packet, fields: Dict[str, Any], namer: Optional[ItemNamer]) -> str:
    who = "broadcast" if packet.servo_id == BROADCAST_ID else f"ID {packet.servo_id}"
    if isinstance(packet, StatusPacket):
        head = f"Status from {who}"
        if packet.error:
            head += f": {describe_error(packet.error)}"
        if "model_number" in fields:
            return f"{head}: model {fields['model_number']}, firmware {fields['firmware']}"
        if "slots" in fields:
            parts = [
                f"ID {s['id']} = {s['value'] if s['crc_ok'] else 'CRC bad'}"
                + (f" ({s['error_text']})" if s["error"] else "")
                for s in fields["slots"]
            ]
            return f"{head} (fast reply): " + ", ".join(parts)
        if fields.get("address") is not None and fields.get("data") is not None:
            label = _label(fields["address"], fields["length"], packet.servo_id, namer)
            value = _value(namer, packet.servo_id, fields["address"], fields["length"], fields["value"])
            return f"{head}: {label} = {value}"
        if fields.get("data") is not None:
            return f"{head}: data {fields['data']}"
        return head if packet.error else f"{head}: ok"
    title = packet.title
    code = packet.instruction
    if code in (Instruction.WRITE, Instruction.REG_WRITE) and "address" in fields:
        name = namer(packet.servo_id, fields["address"], fields["length"]) if namer else None
        target = name if name else f"address {fields['address']}"
        tail = " (held until Action)" if code == Instruction.REG_WRITE else ""
        value = _value(namer, packet.servo_id, fields["address"], fields["length"], fields["value"])
        return f"{title} {target} = {value} to {who}{tail}"
    if code == Instruction.READ and "address" in fields:
        label = _label(fields["address"], fields["length"], packet.servo_id, namer)
        return f"Read {label}, {fields['length']} bytes, from {who}"
    if code == Instruction.FACTORY_RESET and "option" in fields:
        return f"Factory Reset {who}: {fields['option_name'] or 'unknown option'}"
    if code == Instruction.CLEAR:
        return f"Clear multi-turn of {who}"
    if "ids" in fields:
        ids = ", ".join(str(i) for i in fields["ids"])
        label = _label(fields["address"], fields["length"], fields["ids"][0], namer)
        return f"{title} {label}, {fields['length']} bytes, from IDs {ids}"
    if "reads" in fields:
        parts = [
            f"ID {r['id']}: {_label(r['address'], r['length'], r['id'], namer)}, {r['length']} bytes"
            for r in fields["reads"]
        ]
        return f"{title} " + "; ".join(parts)
    if "writes" in fields and fields["writes"]:
        address = fields.get("address")
        parts = []
        for w in fields["writes"]:
            at, length = w.get("address", address), w.get("length", fields.get("length", 0))
            value = _value(namer, w["id"], at, length, w["value"])
            parts.append(f"ID {w['id']}: {_label(at, length, w['id'], namer)} = {value}")
        return f"{title} " + "; ".join(parts)
    return f"{title} {who}"


def _frame_entry(frame: Frame, request: Optional[InstructionPacket], namer: Optional[ItemNamer]) -> Entry:
    packet = frame.packet
    is_status = isinstance(packet, StatusPacket)
    fields, problem = decode_fields(packet, request if is_status else None)
    entry: Entry = {
        "kind": "status" if is_status else "instruction",
        "offset": frame.offset,
        "id": packet.servo_id,
        "instruction": instruction_key(packet.instruction),
        "instruction_code": int(packet.instruction),
        "params": hex_bytes(packet.params),
        "crc_ok": True,
        "stuffed": frame.stuffed,
        "raw": hex_bytes(frame.raw),
    }
    if is_status:
        entry["error"] = packet.error
        entry["error_text"] = describe_error(packet.error)
    entry["fields"] = fields
    entry["problem"] = problem
    entry["summary"] = _summary(packet, fields, namer)
    return entry


def _bad_entry(bad: BadFrame) -> Entry:
    if bad.kind == BAD_CRC:
        is_status = bad.instruction == Instruction.STATUS
        title = "Status" if is_status else instruction_title(bad.instruction)
        return {
            "kind": "status" if is_status else "instruction",
            "offset": bad.offset,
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
        "raw": hex_bytes(bad.raw),
        "length": len(bad.raw),
        "reason": bad.reason,
        "reason_code": bad.kind,
    }


def decode_stream(
    data: bytes, namer: Optional[ItemNamer] = None, max_length: int = DEFAULT_MAX_LENGTH
) -> List[Entry]:
    """Decode a whole capture. Each status entry carries ``reply_to``: the index
    of the instruction it answers, or None."""
    parser = StreamParser(max_length)
    events = parser.feed(data) + parser.close()
    return list(iter_entries(events, namer))


def iter_entries(events, namer: Optional[ItemNamer] = None):
    """Entries for parser events, pairing replies with requests as they come."""
    request: Optional[InstructionPacket] = None
    request_index: Optional[int] = None
    for index, event in enumerate(events):
        if isinstance(event, Frame):
            packet = event.packet
            if isinstance(packet, StatusPacket):
                answers = request is not None and _expects_reply_from(request, packet.servo_id)
                entry = _frame_entry(event, request if answers else None, namer)
                entry["reply_to"] = request_index if answers else None
                learn = getattr(namer, "learn", None)
                if learn and "model_number" in (entry["fields"] or {}):
                    learn(packet.servo_id, entry["fields"]["model_number"])
            else:
                request, request_index = packet, index
                entry = _frame_entry(event, None, namer)
            entry["index"] = index
            yield entry
        else:
            entry = _bad_entry(event)
            entry["index"] = index
            yield entry


def entry_is_clean(entry: Entry) -> bool:
    """True for a packet that passed its CRC and decoded without a problem."""
    return entry["kind"] != "skipped" and entry["crc_ok"] and not entry.get("problem")
