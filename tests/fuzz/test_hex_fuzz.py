"""The hex-text reader on generated text: bytes, or InputError with a one-line message.

Valid hex in every shape it accepts (spaced, unspaced, 0x, separators, brackets,
several lines) must read back as the bytes it was made from.
"""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.fuzz import contracts, generators
from tests.fuzz.helpers import assert_holds
from tests.examples import examples

SEEDS = st.integers(0, 2**32)  # the seed is the whole example: the generator rebuilds it from Random(seed)
FUZZ = settings(max_examples=examples(300), deadline=None)


@FUZZ
@given(st.text(max_size=300))
def test_any_text(text):
    assert_holds("hex", contracts.check_hex, text)


@FUZZ
@given(st.text(alphabet=generators.HEX_ALPHABET + generators.ODD_CHARS, max_size=300))
def test_hex_like_text(text):
    assert_holds("hex", contracts.check_hex, text)


@FUZZ
@given(SEEDS)
def test_valid_hex_reads_back_and_mutations_are_refused_cleanly(seed):
    assert_holds("hex", contracts.check_hex, *generators.hex_input(random.Random(seed)))


@settings(max_examples=examples(100), deadline=None)
@given(st.binary(max_size=64), st.sampled_from([" ", "", ", ", ";", ":", "\n", "\r\n", "\t"]), st.booleans())
def test_round_trip(data, separator, prefixed):
    if prefixed and not separator:
        separator = " "  # 0x00 0x01, never 0x000x01
    text = separator.join(("0x%02X" if prefixed else "%02x") % b for b in data)
    assert_holds("hex", contracts.check_hex, text, data)
