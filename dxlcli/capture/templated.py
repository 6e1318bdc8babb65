"""Output without records: the common exchanges written straight from parser events through their templates.

`dxl frame decode` writing every packet (text, --json, --format jsonl) needs
texts, not records. A ``TemplatedStream`` is a ``RecordStream``
(capture.pairing) whose ``_push`` writes the common exchanges itself, from
the templates a ``ShapeRenderer`` (capture.shapes) keeps, making no Record
and no _Exchange for them:

- a good 2.0 request whose template is known (a control loop sends the same
  bytes every cycle), with the replies it implies and, for a read, the span
  it asks of each ID, cached by its bytes; it is held as a few plain values
  until its replies are in, then written with them;
- each good status that is the reply next in order of that request;
- a Sync Write whose shape has its template (it waits for no reply).

Anything else goes to the general path, RecordStream's own methods, after
the open exchange has been handed to it as the Records and _Exchange it
would have built: a damaged packet, skipped bytes, a reply out of order or
answering nothing, a CRC Error status, a retry, a Ping (its reply teaches
the namer a model), a shape with no template yet, a 1.0 packet, or a capture
with times. The general path's records are written by
``ShapeRenderer.texts``, which makes the templates. So the output is the
general path's, byte for byte (tests/capture/test_templated.py compares them
on the hostile-stream fuzzers and the reference captures). Imports protocol
and capture.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple, Union

from dxlcli.capture.decode import _read_layout
from dxlcli.capture.pairing import _ANY, CAPTURE_MAX_LENGTH, CRC_ERROR, HOLD_LIMIT, SHAPE_LIMIT, _Exchange, Record, RecordStream
from dxlcli.capture.protocols import Protocol, may_mix
from dxlcli.capture.shapes import _ACKED, _READ_CODES, _SYNC_WRITE, ShapeRenderer, _replies_json, _ReplyShape
from dxlcli.protocol import Frame, InstructionPacket, StatusPacket

_new = object.__new__
# a request written here: (the IDs it expects in order, the span read of each (None for an acknowledgement), is it a
# read, per reply the _ReplyShape of each form met: error | size << 8 | stuffed << 24 | namer version << 25)
_Plan = Tuple[Tuple[int, ...], Optional[Tuple[Tuple[int, int], ...]], bool, Tuple[Dict[int, Any], ...]]
_FORMS_LIMIT = 64


class TemplatedStream(RecordStream):
    """Bytes in, output texts out, in stream order: ``feed``/``expire``/``close`` return lists of texts.

    ``shapes`` renders (and makes the templates of) whatever the general path
    takes; ``count`` is how many records were written.
    """

    def __init__(self, shapes: ShapeRenderer, max_length: int = CAPTURE_MAX_LENGTH, protocol: Protocol = 2,
                 byte_s: Optional[float] = None, hold_limit: int = HOLD_LIMIT) -> None:
        super().__init__(max_length, hold_limit, protocol, byte_s)
        self.shapes = shapes
        self.count = 0
        # the open exchange while it is written here: (request frame, its index, its template, its plan, its replies so far)
        self._fast: Optional[Tuple[Frame, int, Any, _Plan, List[Frame]]] = None
        self._plans: Dict[bytes, Union[_Plan, bool]] = {}  # request bytes -> its plan, or False: the general path's

    def expire(self) -> List[str]:  # type: ignore[override]
        self._hand_over()
        return self._texts(RecordStream.expire(self))

    def close(self) -> List[str]:  # type: ignore[override]
        out = self._push(self.parser.close())
        return out + self.expire()

    def _texts(self, records: List[Any]) -> List[str]:
        self.count += len(records)
        return self.shapes.texts(records) if records else []

    # ------------------------------------------------------------ writing
    def _push(self, events: List[Any]) -> List[str]:  # type: ignore[override]
        shapes = self.shapes
        if self.timeline is not None or may_mix(self.parser) or not shapes.enabled:
            self._hand_over()
            return self._texts(RecordStream._push(self, events))
        out: List[str] = []
        general: List[Record] = []  # records the general path completed, written before what follows them
        namer = shapes.namer
        version = namer.version if namer is not None else 0
        plans = self._plans
        fast = self._fast
        if fast is not None:
            request, request_index, template, plan, replies = fast
            expected = plan[0]
        else:
            request = template = plan = replies = None
            request_index, expected = 0, ()
        index, last = self._index, self._last
        for event in events:
            if event.__class__ is Frame:
                packet = event.packet
                cls = packet.__class__
                if cls is StatusPacket:
                    if (request is not None and expected[len(replies)] == packet.servo_id
                            and packet.error & 0x7F != CRC_ERROR):
                        replies.append(event)
                        index += 1
                        if len(replies) == len(expected):  # every reply in: the exchange is written
                            self._index, self._last = index, last
                            out += self._complete(request, request_index, template, plan, replies, version)
                            index, last = self._index, self._last
                            request = None
                        continue
                elif cls is InstructionPacket:
                    # whatever is open closes first, and is written, so the namer is up to date for this one
                    if request is not None:
                        self._index, self._last = index, last
                        self._open_general(request, request_index, plan, replies)
                        request = None
                    if self._open is not None:
                        self._close(general)
                        last = self._last
                    if general:
                        out += self._texts(general)
                        general = []
                        version = namer.version if namer is not None else 0
                    raw = event.raw
                    if last is None or not last[1] or last[0] != raw:  # (a retry: the general path)
                        if packet.instruction == _SYNC_WRITE:
                            text = shapes.write_text(event, None, index, version)
                            if text.__class__ is str:
                                out.append(text)
                                self.count += 1
                                last = (raw, False, index)
                                index += 1
                                continue
                        else:
                            template = shapes.request_template(raw, version)
                            if template is not None:
                                plan = plans.get(raw)
                                if plan is None:
                                    plan = self._plan(event)
                                if plan:
                                    if plan[0]:
                                        request, request_index, expected, replies = event, index, plan[0], []
                                    else:  # nothing to wait for: written now
                                        out.append(shapes.request_text(template, event, None, index, "[]"))
                                        self.count += 1
                                        last = (raw, False, index)
                                    index += 1
                                    continue
            # anything else: the general path, with the open exchange handed over as it would have built it
            self._index, self._last = index, last
            if request is not None:
                self._open_general(request, request_index, plan, replies)
                request = None
            general += RecordStream._push(self, [event])
            index, last = self._index, self._last
        self._index, self._last = index, last
        self._fast = (request, request_index, template, plan, replies) if request is not None else None
        if general:
            out += self._texts(general)
        return out

    def _plan(self, frame: Frame) -> Union[_Plan, bool]:
        """What writing ``frame`` here takes (cached by its bytes), or False when it is the general path's."""
        packet = frame.packet
        shape = self._shapes.get(frame.raw)
        if shape is None:
            shape = self.request_shape(frame)
        expected = shape[1]
        plan: Any = False
        if packet.instruction in _READ_CODES:
            layout = _read_layout(packet)
            spans = tuple(layout.get(servo_id) for servo_id in expected) if layout is not None else (None,)
            if expected and None not in spans:
                plan = (expected, spans, True, tuple({} for _ in expected))
        elif packet.instruction in _ACKED and _ANY not in expected and 0xFE not in expected:
            plan = (expected, None, False, ())
        if len(self._plans) >= SHAPE_LIMIT:
            self._plans.clear()
        self._plans[frame.raw] = plan
        return plan

    def _complete(self, request: Frame, request_index: int, template: Any, plan: _Plan, replies: List[Frame],
                  version: int) -> List[str]:
        """An exchange whose replies are all in, written: from the templates, or else by the general path."""
        shapes = self.shapes
        hits, clean = shapes.hits, shapes.clean
        indices = range(request_index + 1, request_index + 1 + len(replies))
        texts = [shapes.request_text(template, request, None, request_index, _replies_json(indices))]
        spans = plan[1]
        if spans is not None:
            for span, event, index, forms in zip(spans, replies, indices, plan[3]):
                packet = event.packet
                form = packet.error | len(packet.params) << 8 | event.stuffed << 24 | version << 25
                shape = forms.get(form)
                if shape is None:  # this position's first reply of this form: its shape, kept here by a small integer
                    shape = shapes.reply_shape(event, span, None, None, version)
                    if shape.__class__ is not _ReplyShape:
                        break
                    if len(forms) >= _FORMS_LIMIT:
                        forms.clear()
                    forms[form] = shape
                text = shapes.fill_reply(shape, event, None, None, request_index, index)
                if text.__class__ is not str:
                    break
                texts.append(text)
        else:
            # (no ID to add to _answers_writes: an acknowledgement's template was made from one of the same
            # bytes answering the same instruction, on the general path, which added its ID then)
            asked = request.packet.instruction
            for event, index in zip(replies, indices):
                text = shapes.ack_text(event, asked, request_index, False, None, None, index)
                if text.__class__ is not str:
                    break
                texts.append(text)
        self._last = (request.raw, False, request_index)
        if len(texts) == len(replies) + 1:
            self.count += len(texts)
            return texts
        # a reply whose shape has no template yet: the records, written (and templated) by the general path
        shapes.hits, shapes.clean = hits, clean
        self._open_general(request, request_index, plan, replies)
        out: List[Record] = []
        self._close(out)
        return self._texts(out)

    def _open_general(self, request: Frame, request_index: int, plan: _Plan, replies: List[Frame]) -> None:
        """The exchange written here as RecordStream would hold it: its Record, its replies' Records and _Exchange."""
        record = _new(Record)
        record.index, record.event, record.time = request_index, request, None
        record.missing = []
        held = [record]
        packet = request.packet
        index = request_index
        for event in replies:
            index += 1
            reply = _new(Record)
            reply.index, reply.event, reply.time = index, event, None
            reply.reply_to, reply.request = request_index, packet
            held.append(reply)
        record.replies = list(range(request_index + 1, index + 1))
        self._open = _Exchange(record, list(plan[0][len(replies):]), True, None, request.raw, plan[2])
        self._held = held

    def _hand_over(self) -> None:
        fast, self._fast = self._fast, None
        if fast is not None:
            request, request_index, _, plan, replies = fast
            self._open_general(request, request_index, plan, replies)


def write_chunks(chunks: Any, shapes: ShapeRenderer, write_texts: Any, max_length: int = CAPTURE_MAX_LENGTH,
                 protocol: Protocol = 2, byte_s: Optional[float] = None) -> int:
    """Write a whole capture given as ``(bytes, marks)`` chunks to ``write_texts``; return how many records it held."""
    stream = TemplatedStream(shapes, max_length, protocol, byte_s)
    for data, marks in chunks:
        texts = stream.feed(data, marks)
        if texts:
            write_texts(texts)
    texts = stream.close()
    if texts:
        write_texts(texts)
    return stream.count
