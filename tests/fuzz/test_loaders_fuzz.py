"""The plan, bus-file and dump loaders on generated files: a value, or InputError naming the file.

Inputs: any text, any bytes, and documents close to valid (real model and
item names, plausible and wrong values, YAML and JSON, then edited with YAML
syntax), plus shapes that attack a YAML loader (alias fan-out, self
reference, deep nesting, unhashable keys). Accepted documents must be sane
(``contracts._check_plan`` and friends). Bugs already reported are tolerated
here and reproduced, strictly, in test_known_bugs.py.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz import contracts, generators
from tests.fuzz.helpers import assert_holds
from tests.examples import examples

SEEDS = st.integers(0, 2**32)  # the seed is the whole example: the generator rebuilds it from Random(seed)
FUZZ = settings(max_examples=examples(120), deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
FILE_CHECKS = {"plan": contracts.check_plan_file, "bus_file": contracts.check_bus_file, "dump": contracts.check_dump_file}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz-files")


def _run(target: str, content, folder) -> str:
    path = contracts.write_file(folder / f"{target}.yaml", content)
    return assert_holds(target, FILE_CHECKS[target], path)


@pytest.mark.parametrize("target", sorted(FILE_CHECKS))
@FUZZ
@given(seed=SEEDS)
def test_generated_documents(target, seed, folder):
    _run(target, generators.document_text(random.Random(seed), target), folder)


@pytest.mark.parametrize("target", sorted(FILE_CHECKS))
@settings(max_examples=examples(60), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=300))
def test_any_text(target, text, folder):
    _run(target, text, folder)


@pytest.mark.parametrize("target", sorted(FILE_CHECKS))
@settings(max_examples=examples(40), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=300))
def test_any_bytes(target, data, folder):
    _run(target, data, folder)


@pytest.mark.parametrize("target", sorted(FILE_CHECKS))
@settings(max_examples=examples(25), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=SEEDS)
def test_hostile_yaml(target, seed, folder):
    _run(target, generators.hostile_yaml(random.Random(seed)), folder)


@settings(max_examples=examples(100), deadline=None)
@given(seed=SEEDS)
def test_plan_text_names_the_plan(seed):
    text = generators.yaml_text(random.Random(seed), generators.plan_doc(random.Random(seed)))
    assert_holds("plan", contracts.check_plan_text, text, "bench-plan.yaml")


def test_missing_files_are_input_errors(tmp_path):
    for target, check in FILE_CHECKS.items():
        assert assert_holds(target, check, tmp_path / "nope.yaml") == "rejected"
    assert assert_holds("plan", contracts.check_plan_file, tmp_path) == "rejected"  # a folder
