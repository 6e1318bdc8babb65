"""The capture readers (open_capture: binary, hex, xxd/hexdump/od, CSV exports) and the pairing on top.

Every capture either reads (a clean capture with its format named gives back
exactly its bytes, and every time mark is finite and inside its chunk) or is
refused with a one-line InputError; ``iter_records`` never raises on the bytes.
"""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from dxlcli.capture.detect import INPUT_FORMATS
from tests.fuzz import contracts, generators
from tests.fuzz.helpers import assert_holds
from tests.examples import examples

SEEDS = st.integers(0, 2**32)  # the seed is the whole example: the generator rebuilds it from Random(seed)
FORMATS = st.sampled_from(list(INPUT_FORMATS))


@settings(max_examples=examples(250), deadline=None)
@given(SEEDS)
def test_rendered_and_mutated_captures(seed):
    assert_holds("capture", contracts.check_capture, *generators.capture_input(random.Random(seed)))


@settings(max_examples=examples(120), deadline=None)
@given(st.binary(max_size=500), FORMATS)
def test_any_bytes(data, fmt):
    assert_holds("capture", contracts.check_capture, data, fmt)


@settings(max_examples=examples(120), deadline=None)
@given(st.text(alphabet=generators.HEX_ALPHABET + generators.ODD_CHARS + "|*>.<-e", max_size=400), FORMATS)
def test_any_text(text, fmt):
    assert_holds("capture", contracts.check_capture, text.encode("utf-8", "surrogatepass"), fmt)
