"""StreamParser and split_fast_reply on generated wire bytes: never raise, lose or invent a byte.

The contract is ``contracts.check_parser``: parsed whole and in chunks, every
byte lands in exactly one event, in order; every Frame passed its CRC; the
chunking does not change the events. The million-input run is bench/fuzz.py.

Three decoders of a status packet are held equal on the same streams
(``helpers.check_status_paths``): the parser with its C speed-up, in pure
Python, and the Bus's fast path ``parser.clean_status``, which may decline a
reply but never decode it differently.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dxlcli.protocol import StatusPacket, builders, encode_instruction, encode_status
from dxlcli.protocol.parser import DEFAULT_MAX_LENGTH, clean_status
from tests.fuzz import contracts, generators
from tests.fuzz.helpers import assert_holds, check_status_paths
from tests.examples import examples

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

SEEDS = st.integers(0, 2**32)  # the seed is the whole example: the generator rebuilds it from Random(seed)
FUZZ = settings(max_examples=examples(300), deadline=None, suppress_health_check=[HealthCheck.too_slow])
MAX_LENGTHS = st.sampled_from([DEFAULT_MAX_LENGTH, 4096, 64, 10, 4, 3])
CUTS = st.lists(st.integers(0, 700), max_size=6)


@FUZZ
@given(st.binary(max_size=700), CUTS, MAX_LENGTHS)
def test_random_bytes(data, cuts, max_length):
    assert_holds("parser", contracts.check_parser, data, cuts, max_length)
    assert_holds("status_paths", check_status_paths, data, None, None, max_length)


@FUZZ
@given(st.lists(st.one_of(st.sampled_from(generators.SPRINKLES), st.binary(max_size=24)), max_size=16).map(b"".join), CUTS, MAX_LENGTHS)
def test_headers_sprinkled(data, cuts, max_length):
    assert_holds("parser", contracts.check_parser, data, cuts, max_length)
    assert_holds("status_paths", check_status_paths, data, None, None, max_length)


@FUZZ
@given(SEEDS)
def test_valid_packets_mutated(seed):
    data, cuts, max_length = generators.parser_input(random.Random(seed))
    assert_holds("parser", contracts.check_parser, data, cuts, max_length)
    assert_holds("status_paths", check_status_paths, data, None, None, max_length)


@FUZZ
@given(SEEDS)
def test_status_replies_decode_the_same_three_ways(seed):
    assert_holds("status_paths", check_status_paths, *generators.status_reply_input(random.Random(seed)))


STUFFY_PARAMS = st.lists(st.one_of(st.binary(max_size=6), st.sampled_from([b"\xff\xff\xfd", b"\xff\xff\xfd\xfd", b"\xff\xff"])), max_size=6).map(b"".join)


@settings(max_examples=examples(100), deadline=None)
@given(st.integers(0, 252), st.integers(0, 255), STUFFY_PARAMS, st.binary(max_size=12))
def test_fast_path_takes_every_clean_status(servo_id, error, params, after):
    """Clean (stuffed as encode_status stuffs) is never declined, whatever follows it."""
    packet = StatusPacket(servo_id, error, params)
    stream = encode_status(packet) + after
    assert clean_status(stream, servo_id, len(params)) == packet
    assert_holds("status_paths", check_status_paths, stream, servo_id, len(params), DEFAULT_MAX_LENGTH)


@settings(max_examples=examples(100), deadline=None)
@given(st.integers(0, 252), st.binary(max_size=40), st.integers(0, 255))
def test_every_chunking_of_a_clean_stream(servo_id, params, error):
    stream = encode_instruction(builders.read(servo_id, 132, 4)) + encode_status(builders.status(servo_id, error, params))
    assert_holds("parser", contracts.check_parser, stream, list(range(len(stream))), DEFAULT_MAX_LENGTH)


@FUZZ
@given(st.binary(max_size=300), st.none() | st.lists(st.integers(0, 8), max_size=6))
def test_fast_split_random(data, lengths):
    assert_holds("fast_split", contracts.check_fast_split, data, lengths)


@FUZZ
@given(SEEDS)
def test_fast_split_mutated(seed):
    assert_holds("fast_split", contracts.check_fast_split, *generators.fast_split_input(random.Random(seed)))
