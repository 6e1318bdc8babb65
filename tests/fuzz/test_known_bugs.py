"""The fuzzers' findings, as tests: fixed bugs stay fixed; open ones are reproduced strictly.

``contracts.FIXED``: bugs the first fuzz runs met and that were fixed before
the final runs; each reproduction must keep its target's contract.
``contracts.BUGS``: bugs open now, marked xfail(strict=True): they fail while
the bug is there, and the XPASS after a fix fails the suite, so the entry
(which also lets the random fuzz tests tolerate the bug) moves to FIXED.
``docs/reliability.md`` lists both.
"""

from __future__ import annotations

import pytest

from tests.fuzz import contracts


def _cases():
    for bug_id, bug in contracts.FIXED.items():
        for n, (target, content) in enumerate(bug.reproductions):
            yield pytest.param(target, content, id=f"fixed-{bug_id}-{target}-{n}")
    for bug_id, bug in contracts.BUGS.items():
        mark = pytest.mark.xfail(strict=True, reason=f"{bug_id} {bug.where}: {bug.summary}")
        for n, (target, content) in enumerate(bug.reproductions):
            yield pytest.param(target, content, id=f"open-{bug_id}-{target}-{n}", marks=mark)


@pytest.mark.parametrize("target, content", list(_cases()))
def test_reproduction_keeps_the_contract(target, content, tmp_path):
    path = tmp_path / {"plan": "plan.yaml", "bus_file": "bus.yaml", "dump": "dump.yaml"}.get(target, "input")
    outcome = contracts.run_one(target, contracts.check_content, target, content, path, limit_s=2.0)
    assert outcome.kind in ("ok", "rejected"), f"{outcome.kind} {outcome.signature}: {outcome.message}"
