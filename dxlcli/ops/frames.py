"""`dxl frame` and `dxl sniff`: build packets from words; decode captures and live buses.

``decode_chunks`` turns a capture, streamed as ``(bytes, marks)`` chunks, into
JSON-ready dicts (one per packet or skipped run) as it goes: each status
packet paired with the instruction it answers (capture.pairing), items named
from the registry, times kept. A packet that failed its CRC keeps its header
fields but no values. ``Sniffer`` does the same for a port it only reads.
Imports protocol, capture, bus (to open a port) and errors; never click or rich.
"""

from __future__ import annotations

import contextlib
import gc
import time
from collections import deque
from typing import Any, Callable, Deque, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple

from dxlcli.capture import (
    Capture,
    CaptureWriter,
    ListenOnly,
    Record,
    RecordStream,
    hex_argument_chunks,
    iter_records,
    open_capture,
    port_chunks,
)
from dxlcli.capture.hextext import parse_hex_token
from dxlcli.errors import InputError
from dxlcli.protocol import (
    BROADCAST_ID,
    BadFrame,
    Event,
    Frame,
    Instruction,
    InstructionPacket,
    Packet,
    StatusPacket,
    builders,
    decode_fields,
    describe_error,
    encode,
    hex_bytes,
    instruction_key,
    instruction_title,
)
from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH
from dxlcli.protocol.parser import BAD_CRC

Entry = Dict[str, Any]
# (servo_id, address, length) -> item name, or None. A namer may also have
# learn(servo_id, model_number) and describe(servo_id, address, length, raw, units).
ItemNamer = Callable[[int, int, int], Optional[str]]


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
# A namer (ops.naming.StreamNamer) answers, per ID: the item name of a span
# (__call__), the item's signed value (value), everything at once for the JSON
# fields (describe), and learns models from ping replies (learn).


def _key(code: int) -> str:
    key = _KEYS.get(code)
    if key is None:
        key = _KEYS[code] = instruction_key(code)
    return key


_KEYS: Dict[int, str] = {}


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
    if part.get("unit_value") is not None:
        return f"{value} ({part['unit_value']:g} {part['unit']})"
    return str(value)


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
                f"ID {s['id']} = {_shown(s) if s['crc_ok'] else 'CRC bad'}"
                + (f" ({s['error_text']})" if s["error"] else "")
                for s in fields["slots"]
            ]
            return f"{head} (fast reply): " + ", ".join(parts)
        if fields.get("address") is not None and fields.get("data") is not None:
            label = _label(fields["address"], fields["length"], packet.servo_id, namer, fields)
            return f"{head}: {label} = {_shown(fields)}"
        if fields.get("data") is not None:
            return f"{head}: data {fields['data']}"
        return head if packet.error else f"{head}: ok"
    title = packet.title
    code = packet.instruction
    if code in (Instruction.WRITE, Instruction.REG_WRITE) and "address" in fields:
        target = fields.get("item") or f"address {fields['address']}"
        tail = " (held until Action)" if code == Instruction.REG_WRITE else ""
        return f"{title} {target} = {_shown(fields)} to {who}{tail}"
    if code == Instruction.READ and "address" in fields:
        label = _label(fields["address"], fields["length"], packet.servo_id, namer, fields)
        return f"Read {label}, {fields['length']} bytes, from {who}"
    if code == Instruction.FACTORY_RESET and "option" in fields:
        return f"Factory Reset {who}: {fields['option_name'] or 'unknown option'}"
    if code == Instruction.CLEAR:
        return f"Clear multi-turn of {who}"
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
_ERROR_TEXTS: Dict[int, str] = {}


def _error_text(error: int) -> str:
    text = _ERROR_TEXTS.get(error)
    if text is None:
        text = _ERROR_TEXTS[error] = describe_error(error)
    return text


def _read_layout(request: InstructionPacket) -> Optional[Dict[int, Tuple[int, int]]]:
    """Where each ID's data comes from in a (good) read request; decoded once per exchange."""
    if _layout[0] is request:
        return _layout[1]
    fields, problem = decode_fields(request)
    layout = None
    if problem is None:
        if request.instruction == Instruction.READ:
            layout = {request.servo_id: (fields["address"], fields["length"])}
        elif request.instruction == Instruction.SYNC_READ:
            layout = {i: (fields["address"], fields["length"]) for i in fields["ids"]}
        else:
            layout = {r["id"]: (r["address"], r["length"]) for r in fields["reads"]}
    _layout[0], _layout[1] = request, layout
    return layout


def _status_fields(packet: StatusPacket, request: Optional[InstructionPacket]) -> Tuple[Dict[str, Any], Optional[str]]:
    """``decode_fields(packet, request)``, faster for the common case: the reply to a read.

    A Sync Read's six replies would each decode the request twice; here it is
    decoded once. The result is the same dict (tests/capture compares them).
    """
    if request is not None and packet.servo_id != BROADCAST_ID and request.instruction in _READ_CODES:
        layout = _read_layout(request)
        span = layout.get(packet.servo_id) if layout is not None else None
        if span is not None:
            params = packet.params
            size = len(params)
            fields = {
                "error_text": _error_text(packet.error),
                "address": span[0],
                "length": size,
                "data": params.hex(" ").upper(),
                "value": int.from_bytes(params, "little") if 1 <= size <= 8 else None,
            }
            if packet.error == 0 and size != span[1]:
                return fields, f"{size} data bytes, the request asked for {span[1]}"
            return fields, None
    return decode_fields(packet, request)


def _frame_entry(frame: Frame, request: Optional[InstructionPacket], namer: Optional[ItemNamer], time: Optional[float], units: bool = False) -> Entry:
    packet = frame.packet
    is_status = packet.__class__ is StatusPacket
    fields, problem = _status_fields(packet, request) if is_status else decode_fields(packet)
    if namer is not None:
        _decorate(packet, fields, request, namer, units)
    entry: Entry = {
        "kind": "status" if is_status else "instruction",
        "offset": frame.offset,
        "time": time,
        "id": packet.servo_id,
        "instruction": _key(packet.instruction),
        "instruction_code": int(packet.instruction),
        "params": packet.params.hex(" ").upper(),
        "crc_ok": True,
        "stuffed": frame.stuffed,
        "raw": frame.raw.hex(" ").upper(),
    }
    if is_status:
        entry["error"] = packet.error
        entry["error_text"] = _error_text(packet.error)
    entry["fields"] = fields
    entry["problem"] = problem
    entry["summary"] = _summary(packet, fields, namer)
    return entry


def _bad_entry(bad: BadFrame, time: Optional[float]) -> Entry:
    if bad.kind == BAD_CRC:
        is_status = bad.instruction == Instruction.STATUS
        title = "Status" if is_status else instruction_title(bad.instruction)
        return {
            "kind": "status" if is_status else "instruction",
            "offset": bad.offset,
            "time": time,
            "id": bad.servo_id,
            "instruction": _key(bad.instruction),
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
    if event.__class__ is Frame:
        entry = _frame_entry(event, record.request, namer, record.time, units)
        if entry["kind"] == "status":
            learn = getattr(namer, "learn", None)
            if learn is not None and "model_number" in entry["fields"]:
                learn(event.packet.servo_id, entry["fields"]["model_number"])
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
    return entry


Chunks = Iterable[Tuple[bytes, Optional[List[Tuple[int, float]]]]]


def decode_records(chunks: Chunks, namer: Optional[ItemNamer] = None, units: bool = False, max_length: int = CAPTURE_MAX_LENGTH) -> Iterator[Tuple[Record, Entry]]:
    """``(record, entry)`` for every packet and skipped run of a capture, streaming."""
    for record in iter_records(chunks, max_length):
        yield record, record_entry(record, namer, units)


def decode_chunks(chunks: Chunks, namer: Optional[ItemNamer] = None, units: bool = False, max_length: int = CAPTURE_MAX_LENGTH) -> Iterator[Entry]:
    """An entry for every packet and skipped run of a capture given as ``(bytes, marks)`` chunks."""
    for record in iter_records(chunks, max_length):
        yield record_entry(record, namer, units)


def decode_stream(data: bytes, namer: Optional[ItemNamer] = None, max_length: int = CAPTURE_MAX_LENGTH) -> List[Entry]:
    """Decode a whole capture. Each status entry carries ``reply_to``: the index
    of the instruction it answers, or None."""
    return list(decode_chunks([(data, None)], namer, max_length=max_length))


def iter_entries(events: Iterable[Event], namer: Optional[ItemNamer] = None) -> Iterator[Entry]:
    """Entries for parser events already in hand, pairing replies with requests."""
    stream = RecordStream()
    for record in stream.add_events(list(events)) + stream.expire():
        yield record_entry(record, namer)


def entry_is_clean(entry: Entry) -> bool:
    """True for a packet that passed its CRC and decoded without a problem."""
    return entry["kind"] != "skipped" and entry["crc_ok"] and not entry.get("problem")


# ---------------------------------------------------------------- captures and live buses
def open_capture_file(path: Optional[str], fmt: str, sample_rate: Optional[float] = None, stdin: Any = None) -> Tuple[Capture, Any]:
    """Open a capture file (or stdin) for streaming: ``(capture, handle)``; close the handle after.

    Raises:
        InputError: the file cannot be read, or is not in the forced format.
    """
    if path is not None:
        try:
            handle = open(path, "rb")
        except OSError as error:
            raise InputError(f"cannot read {path}: {error.strerror}") from None
        what = path
    else:
        handle, what = stdin, "stdin"
    try:
        return open_capture(handle, fmt, what, sample_rate), handle
    except BaseException:
        if path is not None:
            handle.close()
        raise


def argument_chunks(words: Sequence[str]) -> Chunks:
    """Chunks from hex given as command-line words."""
    return list(hex_argument_chunks(list(words)))


def save_capture(path: str, comment: str) -> CaptureWriter:
    """A new ``time,data`` capture file for ``Sniffer(save=...)``.

    Raises:
        InputError: the file exists (never overwritten) or cannot be created.
    """
    return CaptureWriter(path, comment)


def open_listen_port(url: str, baud: int) -> Any:
    """A port on ``url`` at ``baud``, wrapped so it can only be read.

    Raises:
        PortError: the port cannot be opened.
    """
    from dxlcli.bus import open_port

    return ListenOnly(open_port(url, baud))


class Sniffer:
    """Records from a live bus as they arrive; ``finish()`` after a stop or Ctrl-C gives the rest.

    The port is only ever read. ``save`` (a CaptureWriter) gets every chunk with
    its time in seconds since the start. After ``idle_s`` of silence the open
    exchange is closed, so an unanswered instruction is reported without
    waiting for the next one.
    """

    def __init__(self, port: Any, save: Any = None, idle_s: float = 0.25, clock: Callable[[], float] = time.monotonic, max_length: int = CAPTURE_MAX_LENGTH) -> None:
        self.port = port if isinstance(port, ListenOnly) else ListenOnly(port)
        self.save = save
        self.idle_s = idle_s
        self.clock = clock
        self.stream = RecordStream(max_length)
        self.started = clock()
        self.bytes_in = 0
        self._ready: Deque[Record] = deque()  # decoded, not yet handed out (survives a Ctrl-C)

    def elapsed(self) -> float:
        return self.clock() - self.started

    def records(self, stop: Optional[Callable[[], bool]] = None) -> Iterator[Record]:
        """Records as they complete, until ``stop()`` is true (or the caller stops iterating)."""
        ready = self._ready
        last_data = last_flush = self.started
        for data, now in port_chunks(self.port, self.clock, stop=stop):
            if data:
                self.bytes_in += len(data)
                at = round(now - self.started, 6)
                if self.save is not None:
                    self.save.write(at, data)
                    if now - last_flush > 0.5:
                        self.save.flush()
                        last_flush = now
                last_data = now
                ready.extend(self.stream.feed(data, [(0, at)]))
            elif now - last_data >= self.idle_s:
                ready.extend(self.stream.expire())
                last_data = now
            while ready:
                yield ready.popleft()

    def finish(self) -> List[Record]:
        """What was held back, once the listening has stopped."""
        if self.save is not None:
            self.save.flush()
        rest = list(self._ready) + self.stream.close()
        self._ready.clear()
        return rest


@contextlib.contextmanager
def relaxed_gc() -> Iterator[None]:
    """Collect garbage less often while decoding a large capture.

    Decoding makes millions of short-lived, cycle-free objects; the default
    thresholds run a collection every 700 of them (about 15% of the time).
    """
    old = gc.get_threshold()
    gc.set_threshold(50000, 20, 100)
    try:
        yield
    finally:
        gc.set_threshold(*old)
