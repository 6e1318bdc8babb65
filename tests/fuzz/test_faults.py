"""A few seconds of bench/faults.py: on a faulty simulated bus, no value is ever wrong and no servo is lost.

Faults are the simulator's knobs (drop, corrupt, noise, silent; a collision is
two servos on one ID), seeded, so every run here is the same run. Verdicts
are explained in faultlab.py. The bugs these checks found are reproduced,
strictly, at the end (``faultlab.FAULT_BUGS``).
"""

from __future__ import annotations

import pytest

from tests.fuzz import faultlab as lab

ALL_20 = lab.ALL_20
ALL_5 = lab.ALL_5


@pytest.mark.parametrize(
    "text, reads, knobs, ids",
    [
        pytest.param(lab.THREE, 300, ALL_20, (1, 2, 3), id="all-20%"),
        pytest.param(lab.THREE, 150, {"corrupt": 0.2}, (1, 2, 3), id="corrupt-20%"),
        pytest.param(lab.THREE, 150, {"drop": 0.05}, (1, 2, 3), id="drop-5%"),
        pytest.param(lab.THREE, 40, {"silent": 2}, (1, 2, 3), id="silent-ID-2"),
        pytest.param(lab.COLLISION, 40, ALL_5, (1, 2), id="collision-on-ID-1"),
    ],
)
def test_no_read_reports_a_wrong_value(text, reads, knobs, ids):
    tally = lab.read_trial(text, reads, 7, target_ids=ids, **knobs)
    assert tally.wrong == 0 and tally.crashes == 0, tally.wrong_examples
    assert tally.correct > 0 and tally.reads >= reads
    if knobs.get("silent") or text is lab.COLLISION:
        assert tally.errors > 0  # the silent or doubled ID never gives a value


@pytest.mark.parametrize("knobs", [{"corrupt": 0.05}, {"noise": 0.05}], ids=["corrupt-5%", "noise-5%"])
def test_scan_finds_every_servo_or_says_it_is_unsure(knobs):
    tally = lab.scan_trials(lab.SCAN_BENCH, 6, 3, list(range(21)), **knobs)
    assert tally.missed_silently == 0 and tally.phantoms == 0 and tally.crashes == 0, tally.examples


def test_scan_of_a_shared_id_says_unsure():
    verdict, _, detail = lab.scan_trial(lab.COLLISION, 1, list(range(21)))
    assert verdict in ("missed_unsure", "found_all_unsure"), detail


@pytest.mark.parametrize("op", ["set_id", "set_baud", "apply"])
def test_changes_under_5_percent_faults_leave_no_servo_unaccounted(op):
    tally = lab.change_trials(op, 8, 2, **ALL_5)
    assert tally.unaccounted == 0 and tally.wrong_values == 0 and tally.crashes == 0, tally.examples
    assert tally.verified > 0


@pytest.mark.parametrize(
    "bug_id",
    [pytest.param(b, marks=pytest.mark.xfail(strict=True, reason=f"{b} {where}: {what}")) for b, (where, what, *_) in lab.FAULT_BUGS.items()]
    or [pytest.param("none", marks=pytest.mark.skip(reason="no fault bug is open (faultlab.FAULT_BUGS is empty)"))],
)
def test_known_fault_bug(bug_id):
    assert lab.reproduce(bug_id) in ("verified", "found_all", "found_all_unsure", "missed_unsure", "untouched", "reported")


@pytest.mark.parametrize("bug_id", sorted(lab.FIXED_FAULT_REPRODUCTIONS))
def test_fixed_fault_bug_stays_fixed(bug_id):
    assert lab.reproduce(bug_id) in ("verified", "found_all", "found_all_unsure", "missed_unsure", "untouched", "reported")
