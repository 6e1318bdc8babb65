"""ops.entry_json writes json.dumps(value, separators=(",", ":")), whichever way it runs.

Differential: entries of every kind (decoded from a capture with every fault,
names, units and times) and random values (hypothesis: every JSON type, the
types json treats its own way, strings needing escapes), through the C writer
and the pure-Python path, against json itself. The C writer is skipped where
the speed-up was not built.
"""

from __future__ import annotations

import enum
import io
import json
import math

import pytest
from hypothesis import given, settings, strategies as st

from dxlcli.capture import open_capture
from dxlcli.ops import entry_json as writer_module
from dxlcli.ops.entry_json import entry_json
from dxlcli.capture.decode import decode_chunks
from dxlcli.ops.naming import stream_namer
from tests.capture.streams import control_loop, logic2_csv
from tests.examples import examples

needs_writer = pytest.mark.skipif(writer_module.compact_json is None, reason=f"C speed-up not in use: {writer_module.why_not}")


def reference(value) -> str:
    return json.dumps(value, separators=(",", ":"))


@pytest.fixture(params=["c", "python"])
def writer(request, monkeypatch):
    if request.param == "c" and writer_module.compact_json is None:
        pytest.skip(f"C speed-up not in use: {writer_module.why_not}")
    if request.param == "python":
        monkeypatch.setattr(writer_module, "compact_json", None)
    return request.param


def decoded_entries():
    bus, _ = control_loop(cycles=4)
    capture = open_capture(io.BytesIO(logic2_csv(bytes(bus.data), bus.times).encode()), "auto", "test")
    return list(decode_chunks(capture.chunks(), stream_namer(), units=True))


def test_every_entry_of_a_faulty_capture_is_written_as_json_writes_it(writer):
    entries = decoded_entries()
    kinds = {(e["kind"], e.get("crc_ok")) for e in entries}
    assert {("instruction", True), ("status", True), ("status", False), ("skipped", None)} <= kinds
    assert any(isinstance(e["time"], float) for e in entries) and any(e.get("latency_s") for e in entries)
    assert any("value_in_unit" in (e.get("fields") or {}) for e in entries)
    for entry in entries:
        assert entry_json(entry) == reference(entry)
        assert json.loads(entry_json(entry)) == entry


class Level(enum.IntEnum):
    LOW = 1


class Tagged(dict):
    pass


scalars = st.one_of(
    st.none(), st.booleans(),
    st.integers(), st.integers(-(2**70), 2**70),
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0.0, -0.0, 1e-7, 1e16, 123456789.123456789]),
    st.text(), st.text(alphabet=st.sampled_from('"\\\n\r\t\b\f\x00\x1f\x7f aZ~é\u2028\U0001f600\ud800')),
    st.text(alphabet=st.characters(max_codepoint=0x7F)),  # ASCII: the writer's own path, and its edges
    st.just(Level.LOW),
)
keys = st.one_of(st.text(max_size=6), st.integers(-3, 3), st.booleans(), st.none(), st.floats(allow_nan=False))
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=5),
        st.lists(inner, max_size=3).map(tuple),
        st.dictionaries(st.text(max_size=8), inner, max_size=5),
        st.dictionaries(keys, inner, max_size=4),
        st.dictionaries(st.text(max_size=4), inner, max_size=3).map(Tagged),
    ),
    max_leaves=25,
)


@settings(max_examples=examples(600), deadline=None)
@given(values)
def test_any_value_is_written_as_json_writes_it(value):
    for path in ("c", "python"):
        saved = writer_module.compact_json
        if path == "python":
            writer_module.compact_json = None
        try:
            assert entry_json(value) == reference(value), path
        finally:
            writer_module.compact_json = saved


def test_nesting_deeper_than_the_writer_goes_is_left_to_json(writer):
    deep: object = {"end": [1.5, "x"]}
    for level in range(60):
        deep = [deep, level] if level % 2 else {"level": level, "inner": deep}
    assert entry_json(deep) == reference(deep)


def test_what_json_refuses_is_refused_the_same_way(writer):
    with pytest.raises(TypeError, match="set is not JSON serializable"):
        entry_json({"fields": {"ids": {1, 2}}})
    loop: list = []
    loop.append(loop)
    with pytest.raises(ValueError, match="Circular reference"):
        entry_json({"a": loop})


@needs_writer
def test_the_writer_escapes_what_json_escapes():
    text = 'say "hi" \\ \x01 é \U0001f600'
    assert writer_module.compact_json({"t": text}, reference, json.encoder.encode_basestring_ascii) == reference({"t": text})
    assert math.isnan(json.loads(writer_module.compact_json(float("nan"), reference, json.encoder.encode_basestring_ascii)))
