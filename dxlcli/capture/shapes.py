"""Output of repeated packet shapes from cached templates: `frame decode` text and JSON at many times bus speed.

A control loop sends the same request every cycle and gets the same kinds
of reply: only offsets, indices and values change. So the output of such a
packet is a template, built once per shape, with slots for what changes:

- a request (any good 2.0 instruction but Sync Write) is its bytes: its
  entry changes only in offset, time, index and the replies it got;
- a reply to a read (Read, Sync Read, Bulk Read) of 1-8 bytes is its ID,
  error byte, size, the span asked, stuffing: its values change;
- a Sync Write is its address, length and IDs: each write's value changes;
- a status read from its own bytes (a Write's acknowledgement) is its bytes.

A request, Sync Write or acknowledgement shape gets its template the second
time it is met (a Write's bytes change with its value: most are met once).

A shape's key also holds the namer's version (a model learnt from a ping
reply renames items), whether the record has a time and a latency, and
anything else that changes the output's form (a signed value shown beside
its raw value). A template is made from the general path's own output: the
record's entry (capture.decode.record_entry) is rendered once with markers in
place of the values that change, by the very function that renders every
other entry (``render``, given by the writer), and the markers become slots.
Before a template is kept it must give, for the record it was made from,
the text the general path gives; else the shape is left to the general path.
Every other record (skipped bytes, bad CRC, a retry, missing replies, a 1.0
packet, a ping reply, which teaches the namer) takes the general path.
tests/capture/test_shapes.py holds the outputs equal, byte for byte.
Imports protocol and capture.
"""

from __future__ import annotations

import re
from json.encoder import encode_basestring_ascii
from operator import itemgetter
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from dxlcli.capture.decode import Entry, _read_layout, _shown, entry_is_clean, record_entry
from dxlcli.capture.pairing import Record
from dxlcli.protocol import INSTRUCTIONS, Frame, Instruction, InstructionPacket, StatusPacket, accel

SHAPE_LIMIT = 4096  # shapes kept; past it the cache starts over (a stream of ever new shapes gains nothing from it)
_SYNC_WRITE = int(Instruction.SYNC_WRITE)
_READ_CODES = frozenset(int(code) for code in (Instruction.READ, Instruction.SYNC_READ, Instruction.BULK_READ))
_DECODED_BY_REQUEST = _READ_CODES | {int(Instruction.PING)}  # a status answering these is read in the light of the request
# the instructions a status acknowledges, read from its own bytes (ack_text): neither a read nor a Ping
_ACKED = frozenset(code for code, info in INSTRUCTIONS.items() if not info.is_read and code not in _DECODED_BY_REQUEST)
_JSON_WHOLE = re.compile(r'"\\u0000([^\\]+)\\u0000"')  # a marker that is a whole JSON value (quotes included)
_JSON_INNER = re.compile(r"\\u0000([^\\]+)\\u0000")  # a marker inside a JSON string
_MARK = re.compile("\x00([^\x00]+)\x00")  # a marker in text
_SPEC = re.compile(r"^(?P<name>[a-z_0-9]+)(?:\*(?P<times>\d+))?(?:\[(?P<start>-?\d*):(?P<stop>-?\d*)\])?(?::(?P<format>.*))?$")


class _Marker(str):
    """A value's stand-in while a template is rendered: what the renderer does to it is written into it.

    ``f"{m:.3f}"``, ``m * 1000`` and ``m[-5:]`` give markers that say so, so a
    slot knows how the renderer shows its value ("latency*1000:.3f").
    """

    def __new__(cls, spec: str) -> "_Marker":
        marker = super().__new__(cls, f"\x00{spec}\x00")
        marker.spec = spec
        return marker

    def __format__(self, format_spec: str) -> str:
        return f"\x00{self.spec}:{format_spec}\x00" if format_spec else str.__str__(self)

    def __mul__(self, times: Any) -> "_Marker":
        return _Marker(f"{self.spec}*{int(times)}")

    def __getitem__(self, index: Any) -> "_Marker":
        if isinstance(index, slice) and index.step is None:
            start = "" if index.start is None else index.start
            stop = "" if index.stop is None else index.stop
            return _Marker(f"{self.spec}[{start}:{stop}]")
        return NotImplemented  # nothing else is done to a value: such a template fails its check

    def __eq__(self, other: Any) -> bool:  # a marker equals only itself (the renderer compares item_value with value)
        return isinstance(other, _Marker) and other.spec == self.spec

    __hash__ = str.__hash__


class _Template:
    """An entry's text with slots, and where each slot's text comes from: a record's values (a tuple, in the
    order of its kind's names) as they are, or shaped by a function (its result appended to the values).

    Two forms of the same text. ``fill`` takes the values with hex fields as
    text ("FF FD 00"). ``fill_bytes`` takes them as bytes, for the C speed-up's
    ``fill_template`` (protocol/_speedups.c), which writes bytes as hex itself
    (a hex field cut at byte bounds, such as a CRC's ``raw[-5:]``, is a slot
    of its own there, not a function) and copies the literal parts and each
    value's text into one string. Without the speed-up, ``fill``'s text is a
    %-format made of the literal parts (``%`` doubled), filled with one
    ``itemgetter`` call: no Python loop per record. (An f-string made for each
    template fills twice as fast as the %-format, but would take ``eval``.)
    """

    __slots__ = ("format", "getter", "derived", "clean", "literals", "indices", "bytes_indices", "bytes_derived")

    def __init__(self, literals: Sequence[str], sources: Sequence[Any], names: Sequence[str], clean: bool) -> None:
        self.clean = clean
        self.literals = tuple(literals)
        self.format = "%s".join(literal.replace("%", "%%") for literal in literals)
        indices: List[int] = []
        derived: List[Any] = []
        bytes_indices: List[Any] = []
        bytes_derived: List[Any] = []
        for source in sources:
            if source.__class__ is int:
                indices.append(source)
                bytes_indices.append(source)
                continue
            indices.append(len(names) + len(derived))
            derived.append(source)
            if source.__class__ is _HexCut:
                bytes_indices.append((source.at, source.start, source.stop))
            else:
                bytes_indices.append(len(names) + len(bytes_derived))
                bytes_derived.append(source)
        self.indices, self.derived = tuple(indices), tuple(derived)
        self.bytes_indices, self.bytes_derived = tuple(bytes_indices), tuple(bytes_derived)
        if len(indices) > 1:
            self.getter = itemgetter(*indices)
        else:  # itemgetter of one index gives the item, not a 1-tuple
            self.getter = (lambda values: (values[indices[0]],)) if indices else (lambda values: ())

    def fill(self, values: tuple) -> str:
        """The text for ``values``, hex fields as text."""
        derived = self.derived
        if derived:
            values = values + ((derived[0](values),) if len(derived) == 1 else tuple([shape(values) for shape in derived]))
        fill = accel.fill_template
        if fill is not None:  # the C speed-up's: the literals copied in, no format scanned
            return fill(self.literals, self.indices, values)
        return self.format % self.getter(values)

    def fill_bytes(self, values: tuple) -> str:
        """The text for ``values``, hex fields as bytes (only with the C speed-up's fill_template)."""
        derived = self.bytes_derived
        if derived:
            values = values + tuple([shape(values) for shape in derived])
        return accel.fill_template(self.literals, self.bytes_indices, values)


class _HexCut:
    """A slot showing part of a hex field, cut at byte bounds (``raw[-5:]``: the last two bytes): as text, a
    function of the values; as bytes, the C filler's own (index, start, stop)."""

    __slots__ = ("at", "cut", "start", "stop")

    def __init__(self, at: int, cut: slice, start: Optional[int], stop: Optional[int]) -> None:
        self.at, self.cut, self.start, self.stop = at, cut, start, stop

    def __call__(self, values: tuple) -> str:
        return _hex_text(values[self.at])[self.cut]


def _hex_text(value: Any) -> Any:
    """A hex field's text, from bytes or already text."""
    return value.hex(" ").upper() if value.__class__ is bytes else value


def _byte_bounds(cut: slice) -> Optional[Tuple[Optional[int], Optional[int]]]:
    """The byte slice that a cut of a hex text ("AA BB CC") takes, when it cuts at byte bounds; else None."""
    start, stop = cut.start, cut.stop
    if start is None or start == 0:
        byte_start = None
    elif start > 0 and start % 3 == 0:
        byte_start = start // 3
    elif start < 0 and -start % 3 == 2:
        byte_start = -((-start + 1) // 3)
    else:
        return None
    if stop is None:
        byte_stop = None
    elif stop > 0 and (stop + 1) % 3 == 0:
        byte_stop = (stop + 1) // 3
    elif stop < 0 and -stop % 3 == 0:
        byte_stop = stop // 3
    else:
        return None
    return byte_start, byte_stop


# names of the values a record of each kind gives, in the order ShapeRenderer.texts passes them to fill()
_REPLY = ("offset", "time", "params", "raw", "value", "item_value", "unit_value", "shown", "reply_to", "latency", "index")
_REQUEST = ("offset", "time", "index", "replies")
_STATUS = ("offset", "time", "reply_to", "latency", "index")
_WRITE_BASE = ("offset", "time", "params", "raw", "index")
_WRITE_EACH = ("data", "value", "item_value", "unit_value", "shown")  # per write of a Sync Write: data0, value0, ...
_LISTS = {"replies"}
_HEX = {"params", "raw", "data"}  # hex text: never needs escaping in JSON
_NUMBERS = {"offset", "time", "value", "item_value", "unit_value", "reply_to", "latency", "index"}
_WRITE_NAMES: Dict[int, Tuple[str, ...]] = {}


def _write_names(count: int) -> Tuple[str, ...]:
    names = _WRITE_NAMES.get(count)
    if names is None:
        names = _WRITE_NAMES[count] = _WRITE_BASE + tuple(f"{name}{i}" for i in range(count) for name in _WRITE_EACH)
    return names


def _base(name: str) -> str:
    """"value3" -> "value": what kind of value a name holds."""
    return name.rstrip("0123456789")


def _source(spec: str, names: Sequence[str], where: str, plain: Sequence[str]) -> Any:
    """Where a slot's text comes from: an index into the values (used as they are: ``%s`` writes numbers as
    json and str do), or a function of the values; ``where``: text, json (a whole value) or in_string."""
    match = _SPEC.match(spec)
    if match is None or match["name"] not in names:
        raise ValueError(f"unknown marker {spec!r}")
    name = match["name"]
    at = names.index(name)
    kind = _base(name)
    times = int(match["times"]) if match["times"] else None
    cut = None
    if match["start"] is not None:
        cut = slice(int(match["start"]) if match["start"] else None, int(match["stop"]) if match["stop"] else None)
    spec_format = match["format"]
    if where != "text" and (times or cut or spec_format):
        raise ValueError(f"JSON writes a value as it is, not {spec!r}")
    if where == "json":
        if kind in _LISTS or kind in _NUMBERS:  # a list's value is its JSON text already (see _replies_json)
            return at
        return lambda values: encode_basestring_ascii(_hex_text(values[at]))
    if where == "in_string":
        if kind in plain or kind in _NUMBERS:
            return at
        return lambda values: encode_basestring_ascii(str(_hex_text(values[at])))[1:-1]
    if times is None and cut is None and not spec_format:
        return at  # f"{value}" is str(value), as the renderer wrote it
    if kind in _HEX and times is None and not spec_format:
        bounds = _byte_bounds(cut)
        if bounds is not None:
            return _HexCut(at, cut, *bounds)

    def shaped(values: tuple) -> str:
        value = _hex_text(values[at])
        if times is not None:
            value = value * times
        if cut is not None:
            value = value[cut]
        return format(value, spec_format or "")

    return shaped


def _split(text: str, pattern: Any, where: str, names: Sequence[str], plain: Sequence[str], literals: List[str],
           sources: List[Any]) -> None:
    """Add ``text``'s literal parts to ``literals`` and the source of each marker ``pattern`` finds to ``sources``."""
    for at, piece in enumerate(pattern.split(text)):
        if at % 2:
            sources.append(_source(piece, names, where, plain))
            literals.append("")
        else:
            literals[-1] += piece


def _compile(rendered: str, names: Sequence[str], json: bool, plain: Sequence[str] = ()) -> Tuple[List[str], List[Any]]:
    """``rendered`` (text with markers) as its literal parts and the source of each slot between them."""
    sources: List[Any] = []
    literals: List[str] = [""]
    if not json:
        _split(rendered, _MARK, "text", names, plain, literals, sources)
        return literals, sources
    # whole values ("\u0000offset\u0000" with its quotes), and between them markers inside strings
    for at, piece in enumerate(_JSON_WHOLE.split(rendered)):
        if not at % 2:
            _split(piece, _JSON_INNER, "in_string", names, plain, literals, sources)
        elif _base(piece) in _HEX and piece in names:  # hex needs no escaping: the quotes stay literal
            sources.append(names.index(piece))
            literals[-1] += '"'
            literals.append('"')
        else:
            sources.append(_source(piece, names, "json", plain))
            literals.append("")
    return literals, sources


def _replies_json(replies: Sequence[int]) -> str:
    """A request's reply indices as JSON writes the list."""
    if len(replies) == 1:
        return f"[{replies[0]}]"
    return "[" + ",".join(map(str, replies)) + "]"


class _ReplyShape:
    """What every reply of one shape shares: how to sign and scale its value, and a template per form."""

    __slots__ = ("signed_bit", "wrap", "scale", "unit", "templates")

    def __init__(self, size: int, item: Any, units: bool) -> None:
        self.signed_bit = 1 << (8 * size - 1) if item is not None and item.signed else 0
        self.wrap = 1 << (8 * size)
        self.scale = item.scale if item is not None and units and item.unit is not None and item.scale is not None else None
        self.unit = item.unit if self.scale is not None else None
        # form (the signed value equals the raw one: the text block then shows one of them) -> template, or None
        self.templates: Dict[bool, Optional[_Template]] = {}


class _WriteShape:
    """A Sync Write's shape: its template, and per write how to sign and scale the value."""

    __slots__ = ("template", "writes")

    def __init__(self, template: _Template, writes: List[Tuple[int, int, Optional[float], Optional[str]]]) -> None:
        self.template = template
        self.writes = tuple(writes)


_MISSING = object()
_SEEN = object()  # a request or Sync Write shape met once: its template is made the second time


class ShapeRenderer:
    """Records in, their output texts out (as ``render`` gives each entry's), the common shapes from templates.

    ``render(entry)`` is the writer's text of one entry (a JSON object, or a
    text block); ``json`` says which, for the markers. ``namer`` and ``units``
    are those of the run: a StreamNamer (its ``version`` tells when it learnt
    a model) or None; any other namer leaves every record to the general path.
    """

    def __init__(self, render: Callable[[Entry], str], json: bool, namer: Any = None, units: bool = False) -> None:
        self.render = render
        self.json = json
        self.namer = namer
        self.units = units
        self.enabled = namer is None or hasattr(namer, "version")
        self._replies: Dict[tuple, Optional[_ReplyShape]] = {}
        self._requests: Dict[tuple, Optional[_Template]] = {}
        self._writes: Dict[tuple, Optional[_WriteShape]] = {}
        self.hits = 0  # records written from a template (for tests and the benchmark)
        self.clean = True  # every record written so far was clean (entry_is_clean)

    def texts(self, records: Sequence[Record]) -> List[str]:
        """The output text of each record (``clean`` then says whether every record so far was clean: entry_is_clean)."""
        out: List[str] = []
        append = out.append
        namer, enabled = self.namer, self.enabled
        version = getattr(namer, "version", 0)
        requests, writes = self._requests, self._writes
        last_request = layout = None
        for record in records:
            event = record.event
            new_reply = new_request = new_write = new_status = None
            if enabled and event.__class__ is Frame:
                packet = event.packet
                cls = packet.__class__
                if cls is StatusPacket:
                    request = record.request
                    if (request is not None and request.__class__ is InstructionPacket and record.reply_to is not None
                            and request.instruction in _READ_CODES):
                        if request is not last_request:
                            last_request = request
                            layout = _read_layout(request)
                        span = layout.get(packet.servo_id) if layout is not None else None
                        if span is not None:
                            text = self.reply_text(event, span, record.time, record.latency_s, record.reply_to, record.index, version)
                            if text.__class__ is str:
                                append(text)
                                continue
                            new_reply = text
                    elif packet.servo_id != 0xFE and (request is None or request.instruction not in _DECODED_BY_REQUEST):
                        # a status whose fields are its own bytes' (a Write's acknowledgement): its bytes are its shape
                        text = self.ack_text(event, request.instruction if request is not None else None, record.reply_to,
                                             record.unsolicited, record.time, record.latency_s, record.index)
                        if text.__class__ is str:
                            append(text)
                            continue
                        template = requests.get(text, _MISSING)
                        if template is _MISSING:
                            self._keep(requests, text, _SEEN)
                        elif template is _SEEN:
                            new_status = text
                elif cls is InstructionPacket and packet.instruction == _SYNC_WRITE:
                    if record.retry_of is None:
                        text = self.write_text(event, record.time, record.index, version)
                        if text.__class__ is str:
                            append(text)
                            continue
                        if text is not None:
                            shape = writes.get(text, _MISSING)
                            if shape is _MISSING:  # a template pays from the second time a shape is met
                                self._keep(writes, text, _SEEN)
                            elif shape is _SEEN:
                                new_write = text
                elif cls is InstructionPacket and record.retry_of is None and not record.missing:
                    key = (event.raw, record.time is None, version)
                    template = requests.get(key, _MISSING)
                    if template is _MISSING:  # a Write's bytes change with its value: most are met once
                        self._keep(requests, key, _SEEN)
                    elif template is _SEEN:
                        new_request = key
                    elif template is not None:
                        append(self.request_text(template, event, record.time, record.index, _replies_json(record.replies)))
                        continue
            entry = record_entry(record, namer, self.units)
            text = self.render(entry)
            append(text)
            is_clean = entry_is_clean(entry)
            if not is_clean:
                self.clean = False
            if new_reply is not None:
                self._reply_form(new_reply, record, entry, text, is_clean)
            elif new_request is not None:
                self._request_template(new_request, entry, text, is_clean)
            elif new_write is not None:
                self._write_template(new_write, record, entry, text, is_clean)
            elif new_status is not None:
                self._status_template(new_status, entry, text, is_clean)
            if namer is not None and getattr(namer, "version", 0) != version:
                version = namer.version  # a ping reply taught the namer a model: the names of what follows may change
        return out

    # ------------------------------------------------------------ one record from its template
    # Each gives the record's text when its shape has a template; else the key its template is kept under
    # (texts makes it), or None when no template will do.
    def request_template(self, raw: bytes, version: int) -> Optional[_Template]:
        """The template of a request with no time, by its bytes, when there is one (capture.templated)."""
        template = self._requests.get((raw, True, version))
        return template if template.__class__ is _Template else None

    def request_text(self, template: _Template, event: Frame, time: Optional[float], index: int, replies: str) -> str:
        """A request's text from its template (``replies``: the JSON list of its reply indices)."""
        if not template.clean:
            self.clean = False
        self.hits += 1
        return template.fill((event.offset, time, index, replies))

    def reply_text(self, event: Frame, span: Tuple[int, int], time: Optional[float], latency: Optional[float], reply_to: int,
                   index: int, version: int) -> Any:
        """A good status answering a read, ``span`` the (address, length) the read asked of its ID."""
        shape = self.reply_shape(event, span, time, latency, version)
        if shape.__class__ is not _ReplyShape:
            return shape
        text = self.fill_reply(shape, event, time, latency, reply_to, index)
        if text.__class__ is str:
            return text
        return None if text is None else self.reply_key(event, span, time, latency, version)

    @staticmethod
    def reply_key(event: Frame, span: Tuple[int, int], time: Optional[float], latency: Optional[float], version: int) -> tuple:
        packet = event.packet
        return (packet.servo_id, packet.error, len(packet.params), span, event.stuffed, time is None, latency is None, version)

    def reply_shape(self, event: Frame, span: Tuple[int, int], time: Optional[float], latency: Optional[float], version: int) -> Any:
        """The _ReplyShape of a good read reply; else the key to make it under, or None (no template will do)."""
        packet = event.packet
        if not 0 < len(packet.params) <= 8 or packet.servo_id == 0xFE:  # (from 0xFE: a Fast read's combined reply)
            return None
        key = self.reply_key(event, span, time, latency, version)
        shape = self._replies.get(key, _MISSING)
        return key if shape is _MISSING else shape

    def fill_reply(self, shape: _ReplyShape, event: Frame, time: Optional[float], latency: Optional[float], reply_to: int,
                   index: int) -> Any:
        """A read reply's text from its shape's template for its value's form; else that template: None or _MISSING."""
        params = event.packet.params
        value = int.from_bytes(params, "little")
        item_value = value - shape.wrap if value & shape.signed_bit else value
        template = shape.templates.get(item_value == value, _MISSING)
        if template.__class__ is not _Template:
            return template
        unit_value = round(item_value * shape.scale, 6) if shape.scale is not None else None
        shown = item_value if unit_value is None else f"{item_value} ({unit_value:g} {shape.unit})"
        if not template.clean:
            self.clean = False
        self.hits += 1
        fill = accel.fill_template
        if fill is not None:  # the C filler shows bytes as hex itself
            values = (event.offset, time, params, event.raw, value, item_value, unit_value, shown, reply_to, latency, index)
            return template.fill_bytes(values) if template.bytes_derived else fill(template.literals, template.bytes_indices, values)
        raw = event.raw.hex(" ").upper()
        return template.fill((event.offset, time, raw[27:-6] if not event.stuffed else params.hex(" ").upper(), raw, value,
                              item_value, unit_value, shown, reply_to, latency, index))

    def ack_text(self, event: Frame, asked: Optional[int], reply_to: Optional[int], unsolicited: bool, time: Optional[float],
                 latency: Optional[float], index: int) -> Any:
        """A status read from its own bytes (a Write's acknowledgement; ``asked``: the instruction of the good request
        it answers, if any)."""
        key = (event.raw, asked, reply_to is None, unsolicited, time is None, latency is None)
        template = self._requests.get(key)
        if template.__class__ is not _Template:
            return key
        if not template.clean:
            self.clean = False
        self.hits += 1
        return template.fill((event.offset, time, reply_to, latency, index))

    def write_text(self, event: Frame, time: Optional[float], index: int, version: int) -> Any:
        """A Sync Write that retries nothing: its writes of 1-8 bytes are its values."""
        params = event.packet.params
        size = len(params)
        length = params[2] | params[3] << 8 if size > 4 else 0
        if not 0 < length <= 8 or (size - 4) % (length + 1):
            return None
        key = (params[:4], params[4 :: length + 1], event.stuffed, time is None, version)
        shape = self._writes.get(key)
        if shape.__class__ is not _WriteShape:
            return key
        template = shape.template
        fill = accel.fill_template
        as_bytes = fill is not None  # the C filler shows bytes as hex itself
        if as_bytes:
            values = [event.offset, time, params, event.raw, index]
        else:
            raw = event.raw.hex(" ").upper()
            params_hex = raw[24:-6] if not event.stuffed else params.hex(" ").upper()
            values = [event.offset, time, params_hex, raw, index]
        at = 5
        for signed_bit, wrap, scale, unit in shape.writes:
            data = params[at : at + length]
            value = int.from_bytes(data, "little")
            item_value = value - wrap if value & signed_bit else value
            unit_value = round(item_value * scale, 6) if scale is not None else None
            values += (data if as_bytes else params_hex[3 * at : 3 * (at + length) - 1], value, item_value, unit_value,
                       item_value if unit_value is None else f"{item_value} ({unit_value:g} {unit})")
            at += length + 1
        if not template.clean:
            self.clean = False
        self.hits += 1
        if not as_bytes:
            return template.fill(tuple(values))
        if template.bytes_derived:
            return template.fill_bytes(tuple(values))
        return fill(template.literals, template.bytes_indices, tuple(values))

    # ------------------------------------------------------------ making templates
    @staticmethod
    def _keep(cache: Dict[Any, Any], key: Any, value: Any) -> None:
        if len(cache) >= SHAPE_LIMIT:
            cache.clear()
        cache[key] = value

    def _request_template(self, key: tuple, entry: Entry, general: str, clean: bool) -> None:
        marked = dict(entry)
        marked["offset"] = _Marker("offset")
        if entry["time"] is not None:
            marked["time"] = _Marker("time")
        marked["index"] = _Marker("index")
        marked["replies"] = _Marker("replies")
        values = (entry["offset"], entry["time"], entry["index"], _replies_json(entry["replies"]))
        self._keep(self._requests, key, self._checked(marked, _REQUEST, general, values, clean))

    def _status_template(self, key: tuple, entry: Entry, general: str, clean: bool) -> None:
        marked = dict(entry)
        for name, field in (("offset", "offset"), ("time", "time"), ("reply_to", "reply_to"), ("latency", "latency_s"), ("index", "index")):
            if entry.get(field) is not None:
                marked[field] = _Marker(name)
        values = (entry["offset"], entry["time"], entry["reply_to"], entry.get("latency_s"), entry["index"])
        self._keep(self._requests, key, self._checked(marked, _STATUS, general, values, clean))

    def _reply_form(self, key: tuple, record: Record, entry: Entry, general: str, clean: bool) -> None:
        """A template for the form of this reply's shape, made from its entry (the shape too, the first time)."""
        fields = entry["fields"] or {}
        shape = self._replies.get(key, _MISSING)
        if shape is _MISSING:
            item = None
            if "item_value" in fields:  # the namer's item for the span (describe found it so)
                table = self.namer.table_for(record.event.packet.servo_id)
                found = table.at(key[3][0]) if table is not None else None
                item = found if found is not None and found.size == key[2] else None
            shape = None if "item_value" in fields and item is None else _ReplyShape(key[2], item, self.units)
            self._keep(self._replies, key, shape)
        if shape is None:
            return
        value = fields.get("value")
        item_value = fields.get("item_value", value)
        unit_value = fields.get("value_in_unit")
        same = item_value == value
        shown = _shown(fields)
        if not isinstance(value, int) or not entry["summary"].endswith(" = " + shown):
            shape.templates[same] = None
            return
        marked = dict(entry)
        marked_fields = dict(fields)
        marked["offset"] = _Marker("offset")
        if entry["time"] is not None:
            marked["time"] = _Marker("time")
        marked["params"] = marked_fields["data"] = _Marker("params")
        marked["raw"] = _Marker("raw")
        marked_fields["value"] = _Marker("value")
        if "item_value" in fields:
            marked_fields["item_value"] = _Marker("value" if same else "item_value")
        if unit_value is not None:
            marked_fields["value_in_unit"] = _Marker("unit_value")
        marked["fields"] = marked_fields
        marked["summary"] = entry["summary"][: -len(shown)] + _Marker("shown")
        marked["reply_to"] = _Marker("reply_to")
        if entry.get("latency_s") is not None:
            marked["latency_s"] = _Marker("latency")
        marked["index"] = _Marker("index")
        values = (entry["offset"], entry["time"], entry["params"], entry["raw"], value, item_value, unit_value, shown,
                  entry["reply_to"], entry.get("latency_s"), entry["index"])
        plain = ("shown",) if shape.unit is None or encode_basestring_ascii(shape.unit)[1:-1] == shape.unit else ()
        shape.templates[same] = self._checked(marked, _REPLY, general, values, clean, plain)

    def _write_template(self, key: tuple, record: Record, entry: Entry, general: str, clean: bool) -> None:
        """The template of a Sync Write's shape (address, length, IDs), made from its entry."""
        fields = entry["fields"] or {}
        writes = fields.get("writes") or []
        self._keep(self._writes, key, None)
        if entry["problem"] is not None or not writes or "address" not in fields:
            return
        length = fields["length"]
        each: List[Tuple[int, int, Optional[float], Optional[str]]] = []
        marked_writes = []
        values: List[Any] = [entry["offset"], entry["time"], entry["params"], entry["raw"], entry["index"]]
        segments = entry["summary"].split("; ")
        if len(segments) != len(writes):
            return
        for i, write in enumerate(writes):
            item = None
            if "item_value" in write:
                table = self.namer.table_for(write["id"])
                found = table.at(fields["address"]) if table is not None else None
                item = found if found is not None and found.size == length else None
                if item is None:
                    return
            shape = _ReplyShape(length, item, self.units)
            each.append((shape.signed_bit, shape.wrap, shape.scale, shape.unit))
            value = write.get("value")
            item_value = write.get("item_value", value)
            unit_value = write.get("value_in_unit")
            shown = _shown(write)
            if not isinstance(value, int) or not segments[i].endswith(" = " + shown):
                return
            if shape.unit is not None and encode_basestring_ascii(shape.unit)[1:-1] != shape.unit:
                return  # a unit JSON escapes: left to the general path
            marked = dict(write)
            marked["data"], marked["value"] = _Marker(f"data{i}"), _Marker(f"value{i}")
            if "item_value" in write:
                marked["item_value"] = _Marker(f"item_value{i}")
            if unit_value is not None:
                marked["value_in_unit"] = _Marker(f"unit_value{i}")
            marked_writes.append(marked)
            segments[i] = segments[i][: -len(shown)] + _Marker(f"shown{i}")
            values += [write["data"], value, item_value, unit_value, shown]
        marked_entry = dict(entry)
        marked_entry["offset"] = _Marker("offset")
        if entry["time"] is not None:
            marked_entry["time"] = _Marker("time")
        marked_entry["params"], marked_entry["raw"], marked_entry["index"] = _Marker("params"), _Marker("raw"), _Marker("index")
        marked_entry["fields"] = dict(fields, writes=marked_writes)
        marked_entry["summary"] = "; ".join(segments)
        names = _write_names(len(writes))
        template = self._checked(marked_entry, names, general, tuple(values), clean, ("shown",))
        if template is not None:
            self._writes[key] = _WriteShape(template, each)

    def _checked(self, marked: Entry, names: Sequence[str], general: str, values: tuple, clean: bool,
                 plain: Sequence[str] = ()) -> Optional[_Template]:
        """The template rendered from ``marked``, when it gives ``general`` for these ``values``; else None.
        ``plain``: names whose text never needs escaping in a JSON string."""
        try:
            literals, sources = _compile(self.render(marked), names, self.json, plain)
            template = _Template(literals, sources, names, clean)
            if template.fill(values) != general:
                return None
            if accel.fill_template is not None:  # the form the C filler fills, with hex fields as bytes
                as_bytes = tuple(bytes.fromhex(value) if _base(name) in _HEX and value.__class__ is str else value
                                 for name, value in zip(names, values))
                if template.fill_bytes(as_bytes) != general:
                    return None
            return template
        except (TypeError, ValueError, KeyError, IndexError, AttributeError):
            return None  # the renderer did something to a value that a slot cannot say: the general path
