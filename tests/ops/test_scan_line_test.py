"""scan_bus on a line that loses replies: test pings, rescans and 'unsure', on a scripted bus."""

from __future__ import annotations

from typing import Dict, Set

import pytest

from dxlcli.bus import BroadcastResult, PingReply
from dxlcli.ops.scan import MISS_TARGET, probe_count, rounds_needed, scan_bus

XM430 = 1020


class ScriptedBus:
    """Servos at rates; ``lose_broadcast`` drops chosen broadcast replies, ``fail_probes`` chosen test pings."""

    url = "scripted://"
    latency_s = 0.0

    def __init__(self, servos: Dict[int, int], lose_broadcast: Set[tuple] = frozenset(), fail_probes: Set[int] = frozenset()):
        self.servos = servos  # id -> baud
        self.lose_broadcast = set(lose_broadcast)  # (baud, round at that baud, id)
        self.fail_probes = set(fail_probes)  # probe numbers (0-based, over the whole scan) that get no reply
        self.baud = 57600
        self.rounds: Dict[int, int] = {}
        self.probes = 0

    def set_baud(self, baud: int) -> None:
        self.baud = baud

    def broadcast_ping(self, window_s: float, *, quiet_s=None, wanted=None) -> BroadcastResult:
        n = self.rounds[self.baud] = self.rounds.get(self.baud, 0) + 1
        result = BroadcastResult()
        for servo_id, baud in sorted(self.servos.items()):
            if baud == self.baud and (baud, n, servo_id) not in self.lose_broadcast:
                result.replies[servo_id] = PingReply(servo_id, XM430, 48, 0)
        return result

    def probe(self, servo_id: int, *, retries: int = 0):
        number, self.probes = self.probes, self.probes + 1
        if number in self.fail_probes or self.servos.get(servo_id) != self.baud:
            return None
        return PingReply(servo_id, XM430, 48, 0)


RATES = [57600, 1000000]
IDS = list(range(21))
BENCH = {1: 57600, 2: 57600, 3: 57600, 4: 1000000}


def found(result) -> Dict[int, int]:
    return {f.servo_id: f.baud for f in result.found}


def test_clean_line_one_round_per_rate_and_the_line_tested():
    bus = ScriptedBus(BENCH)
    result = scan_bus(bus, RATES, IDS, rounds=3)
    assert found(result) == BENCH
    assert bus.rounds == {57600: 1, 1000000: 1} and not result.rescanned and not result.unsure
    assert bus.probes == probe_count(57600, 0.0, 20) + probe_count(1000000, 0.0, 20)
    assert all(r.probes >= 64 for r in result.rates)


def test_a_lone_servos_lost_reply_is_found_when_a_test_ping_fails():
    bus = ScriptedBus(BENCH, lose_broadcast={(1000000, 1, 4)}, fail_probes={5})
    result = scan_bus(bus, RATES, IDS, rounds=3)
    assert found(result) == BENCH
    assert result.rescanned and result.rates[1].found_late == [4]
    assert bus.rounds[57600] >= 2 and bus.rounds[1000000] >= 2


def test_without_retries_there_is_no_test_and_the_lost_servo_is_missed():
    bus = ScriptedBus(BENCH, lose_broadcast={(1000000, 1, 4)}, fail_probes={5})
    result = scan_bus(bus, RATES, IDS, rounds=1)
    assert found(result) == {1: 57600, 2: 57600, 3: 57600}
    assert bus.probes == 0 and bus.rounds == {57600: 1, 1000000: 1}


def test_a_servo_missing_from_the_first_round_counts_as_loss():
    # only servos already found are tested, so ID 2 shows up in the rescan a failed test ping starts
    bus = ScriptedBus(BENCH, lose_broadcast={(57600, 1, 2)}, fail_probes={0})
    result = scan_bus(bus, RATES, IDS, rounds=3)
    assert found(result) == BENCH and 2 in result.rates[0].found_late


def test_a_very_lossy_line_needs_more_rounds_than_retries_allow_so_it_is_unsure():
    bus = ScriptedBus(BENCH, fail_probes=set(range(0, 400, 2)))  # half the test pings fail
    result = scan_bus(bus, RATES, IDS, rounds=3)
    assert result.rescanned and result.loss > 0.3
    assert result.rounds_needed > 3 and result.unsure
    assert bus.rounds == {57600: 3, 1000000: 3}


def test_enough_retries_for_the_measured_loss_is_not_unsure():
    bus = ScriptedBus(BENCH, fail_probes={3})
    result = scan_bus(bus, RATES, IDS, rounds=10)
    assert result.rescanned and not result.unsure
    assert bus.rounds[57600] == bus.rounds[1000000] == result.rounds_needed


@pytest.mark.parametrize("loss", [0.01, 0.05, 0.1, 0.3, 0.6])
def test_rounds_needed_meets_the_miss_target(loss):
    k = rounds_needed(loss)
    assert loss**k <= MISS_TARGET * (1 + 1e-9)
    assert k == 2 or loss ** (k - 1) > MISS_TARGET


def test_rounds_2_finds_a_lone_servo_whose_first_reply_left_no_trace():
    bus = ScriptedBus(BENCH, lose_broadcast={(1000000, 1, 4)})  # no test ping fails: no evidence of loss
    assert found(scan_bus(bus, RATES, IDS, rounds=3)) != BENCH  # the default cannot know
    bus = ScriptedBus(BENCH, lose_broadcast={(1000000, 1, 4)})
    result = scan_bus(bus, RATES, IDS, rounds=3, min_rounds=2)
    assert found(result) == BENCH and result.rescanned  # found late: loss seen, so every rate asked again
    assert bus.rounds[57600] >= 2
