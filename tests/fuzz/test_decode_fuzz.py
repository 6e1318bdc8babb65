"""Decoding generated wire bytes into entries, filtered and written: never raises, and every shortcut agrees.

On the fuzzers' hostile streams (tests/fuzz/generators.py), with a ping reply
first so that items get names, values and units: every record gives an entry
or is filtered out; the filter's early decisions (``EntryFilter.decide``)
give the same output as deciding on every built entry; each entry written as
JSON is json's own text, and its text block renders.
"""

from __future__ import annotations

import json
import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dxlcli.capture import iter_records
from dxlcli.capture.filters import EntryFilter
from dxlcli.capture.run import DecodeRun
from dxlcli.cli.render import frame_entry_lines
from dxlcli.ops.entry_json import entry_json
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode, encode_status
from tests.fuzz import generators
from tests.examples import examples

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

SEEDS = st.integers(0, 2**32)
FUZZ = settings(max_examples=examples(250), deadline=None, suppress_health_check=[HealthCheck.too_slow])
NAMED = encode(b.ping(1)) + encode_status(b.ping_reply(1, 1020, 52)) + encode(b.ping(2)) + encode_status(b.ping_reply(2, 1060, 52))
FILTERS = st.sampled_from([
    {}, {"ids": [1]}, {"ids": [2, 254]}, {"errors_only": True}, {"instructions": ["write", "sync-write"]},
    {"instructions": ["status"]}, {"instructions": ["read", "sync-read", "bulk-read"], "ids": [1]},
    {"item": "Goal Position"}, {"item": "Present Position", "errors_only": True}, {"item": "LED", "instructions": ["write"]},
])


def decoded(data: bytes, cuts, max_length: int, options: dict, early: bool):
    namer = stream_namer()
    run = DecodeRun(namer, EntryFilter(namer=namer, **options), units=True, summary=True)
    if not early:
        run.selected.decide = lambda record: None  # every entry built, then filtered
    points = sorted({0, len(data), *[c for c in cuts if c <= len(data)]})
    chunks = [(data[a:z], None) for a, z in zip(points, points[1:])]
    shown = list(run.entries(iter_records(chunks, max_length)))
    return shown, run.summary(), run.clean


def exchanges(rng: random.Random) -> bytes:
    """Traffic of a control loop on IDs 1 and 2 (named after NAMED), with random values and a few edits."""
    def value(size: int) -> bytes:
        return rng.getrandbits(8 * size).to_bytes(size, "little")

    parts = []
    for _ in range(rng.randrange(1, 10)):
        servo_id, address, size = rng.choice([1, 2, 3]), rng.choice([65, 116, 126, 132, 146, 64]), rng.choice([1, 2, 4])
        kind = rng.randrange(5)
        if kind == 0:
            parts += [encode(b.sync_read(address, size, [1, 2])), encode_status(b.status(1, 0, value(size))),
                      encode_status(b.status(2, 0, value(rng.choice([size, size + 1]))))]
        elif kind == 1:
            parts.append(encode(b.sync_write(address, size, {1: value(size), 2: value(size)})))
        elif kind == 2:
            parts += [encode(b.read(servo_id, address, size)), encode_status(b.status(servo_id, rng.choice([0, 0, 0x80, 7]), value(size)))]
        elif kind == 3:
            parts += [encode(b.write(servo_id, address, value(size))), encode_status(b.status(servo_id))]
        else:
            parts.append(generators.packet_bytes(rng))
    return generators.mutate_bytes(rng, b"".join(parts), rng.choice([0, 0, 1, 2, 4]))


@FUZZ
@given(SEEDS, FILTERS)
def test_hostile_streams_decode_filter_and_write_without_error(seed, options):
    rng = random.Random(seed)
    data, cuts, max_length = generators.parser_input(rng)
    data = NAMED + (exchanges(rng) + data if rng.random() < 0.7 else data)
    fast = decoded(data, cuts, max(max_length, 16), options, early=True)
    assert fast == decoded(data, cuts, max(max_length, 16), options, early=False)
    for entry in fast[0]:
        assert entry_json(entry) == json.dumps(entry, separators=(",", ":"))
        assert frame_entry_lines(entry)[0].startswith(f"@{entry['offset']}")
