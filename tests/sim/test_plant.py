"""The simulator's plant model (dxlcli/sim/plant.py) seen from the control table, as a tuning session sees it.

Every test drives a SimServo through its instructions and reads Present
Position/Velocity/Current back, in simulated time (update with explicit
``now`` values, 1 ms apart), so runs are deterministic and fast.
"""

from __future__ import annotations

from typing import List, Tuple

import pytest

from dxlcli.ops.step import step_metrics
from dxlcli.protocol import builders
from dxlcli.registry import get_registry, to_bytes
from dxlcli.sim.servo import SimServo

START = 2048  # where a fresh X-series servo sits
Sample = Tuple[float, int, int, int]  # time, Present Position, Present Velocity, Present Current


def make(model: str = "XM430-W350", **values: int) -> SimServo:
    table = get_registry().model(model)
    servo = SimServo(table, 1, 57600, values={name.replace("_", " "): value for name, value in values.items()})
    servo.update(0.0)
    return servo


def write(servo: SimServo, name: str, value: int, now: float) -> None:
    item = servo.table.item(name)
    response = servo.handle(builders.write(1, item.address, to_bytes(item, value)), now)
    assert response.error == 0


def read(servo: SimServo, name: str) -> int:
    return servo.get(servo.table.item(name))


def record(servo: SimServo, start: float, seconds: float, dt: float = 0.001) -> List[Sample]:
    """Present Position, Velocity and Current every ``dt`` from ``start`` for ``seconds``."""
    samples = []
    for k in range(1, int(round(seconds / dt)) + 1):
        now = start + k * dt
        servo.update(now)
        current = read(servo, "Present Current") if servo.table.find("Present Current") else 0
        samples.append((now, read(servo, "Present Position"), read(servo, "Present Velocity"), current))
    return samples


def position_step(target: int, seconds: float = 1.0, **values: int) -> Tuple[SimServo, List[Sample]]:
    servo = make(**values)
    write(servo, "Torque Enable", 1, 0.0)
    write(servo, "Goal Position", target, 0.0)
    return servo, record(servo, 0.0, seconds)


def overshoot_of(samples: List[Sample], target: int) -> float:
    return step_metrics([t for t, *_ in samples], [p for _, p, _, _ in samples], START, target)["overshoot_pct"]


def test_raising_position_p_gain_gives_more_overshoot():
    target = START + 100
    overshoot = {gain: overshoot_of(position_step(target, Position_P_Gain=gain)[1], target) for gain in (800, 1600, 3200)}
    assert overshoot[800] <= 1.0  # the factory gain: a clean step
    assert overshoot[800] < overshoot[1600] < overshoot[3200]
    assert overshoot[3200] >= 5.0


def test_the_default_gains_reach_the_goal_exactly_and_stop():
    servo, samples = position_step(3000, seconds=2.0)
    arrived = next(t for t, position, _, _ in samples if position == 3000)
    assert 0.2 < arrived < 0.6  # 952 units at about the no-load speed (46 rpm, 3140 units/s), as the old motion took
    assert [p for _, p, _, _ in samples[-200:]] == [3000] * 200
    assert read(servo, "Moving") == 0 and read(servo, "Present Velocity") == 0


def test_a_low_profile_velocity_limits_the_peak_velocity():
    _, free = position_step(3000)
    _, limited = position_step(3000, seconds=4.0, Profile_Velocity=20)  # 952 units at 20 x 0.229 rpm: 3.05 s
    assert max(v for _, _, v, _ in free) > 150  # unprofiled, it runs near Velocity Limit (200)
    assert max(abs(v) for _, _, v, _ in limited) == pytest.approx(20, abs=2)
    assert limited[-1][1] == 3000


def test_profile_acceleration_ramps_the_velocity_and_sets_the_profile_kind():
    servo, samples = position_step(3000, seconds=0.6, Profile_Velocity=100, Profile_Acceleration=20)
    velocity_at = {round(t, 3): v for t, _, v, _ in samples}
    # 20 x 214.577 rev/min2 is 71.5 rpm/s, 312 velocity units/s: the trajectory is at 31 units 0.1 s in, at 100 from 0.32 s
    assert 10 <= velocity_at[0.1] <= 35
    assert velocity_at[0.6] == pytest.approx(100, abs=3)
    assert read(servo, "Moving") == 1
    assert read(servo, "Moving Status") & 0x02  # profile ongoing
    assert (read(servo, "Moving Status") >> 4) & 0x03 == 3  # trapezoidal: the move is long enough to reach 100


def test_current_limit_bounds_present_current():
    _, free = position_step(3000)
    _, limited = position_step(3000, Current_Limit=200)
    assert max(abs(c) for _, _, _, c in free) > 400  # the step draws well over 200 x 2.69 mA when nothing stops it
    assert max(abs(c) for _, _, _, c in limited) <= 200
    assert limited[-1][1] == 3000  # slower, but it still gets there


def test_velocity_mode_follows_goal_velocity():
    servo = make(Operating_Mode=1)
    write(servo, "Torque Enable", 1, 0.0)
    write(servo, "Goal Velocity", 100, 0.0)
    forward = record(servo, 0.0, 1.5)
    assert forward[-1][2] == pytest.approx(100, abs=1)
    travelled = forward[-1][1] - forward[-501][1]  # the last 0.5 s at 100 x 0.229 rpm: 781 units
    assert travelled == pytest.approx(100 * 0.229 / 60 * 4096 * 0.5, rel=0.05)
    write(servo, "Goal Velocity", -50, 1.5)
    backward = record(servo, 1.5, 1.5)
    assert backward[-1][2] == pytest.approx(-50, abs=1)
    assert backward[-1][1] < backward[-100][1]


def test_torque_off_the_shaft_coasts_to_a_stop():
    servo = make(Operating_Mode=1)
    write(servo, "Torque Enable", 1, 0.0)
    write(servo, "Goal Velocity", 150, 0.0)
    record(servo, 0.0, 1.5)
    write(servo, "Torque Enable", 0, 1.5)
    coasting = record(servo, 1.5, 2.0)
    assert coasting[0][2] > 100  # still turning just after: nothing brakes it at once
    assert coasting[-1][2] == 0 and read(servo, "Moving") == 0
    stopped_at = coasting[-1][1]
    assert stopped_at - coasting[0][1] > 10  # it coasted on
    assert [p for _, p, _, _ in coasting[-500:]] == [stopped_at] * 500  # then friction held it


def test_the_i_gain_settles_to_the_goal_where_p_alone_stops_short():
    _, p_only = position_step(START + 100, seconds=3.0, Position_P_Gain=200)
    _, with_i = position_step(START + 100, seconds=6.0, Position_P_Gain=200, Position_I_Gain=1000)
    assert p_only[-1][1] < START + 100  # friction holds it short of the goal: P alone leaves an error
    assert [p for _, p, _, _ in with_i[-200:]] == [START + 100] * 200


def test_the_same_updates_give_the_same_response():
    assert position_step(2500, Position_P_Gain=3000)[1] == position_step(2500, Position_P_Gain=3000)[1]


def test_present_values_follow_the_plant_between_sparse_updates():
    """One update after a long gap (a test advancing a fake clock) still ends where the move ends."""
    servo = make(Operating_Mode=4)
    write(servo, "Torque Enable", 1, 0.0)
    write(servo, "Goal Position", 9000, 0.0)
    servo.update(10.0)
    assert read(servo, "Present Position") == 9000 and read(servo, "Moving") == 0


def test_a_model_without_the_x_series_gains_keeps_the_simple_motion():
    servo = make("XL-320")
    write(servo, "Torque Enable", 1, 0.0)
    goal = servo.table.role("goal_position")
    write(servo, goal.name, 600, 0.0)
    servo.update(5.0)
    assert servo.get(servo.table.role("present_position")) == 600


def test_step_metrics_of_a_known_response():
    """The measure the tests above use (dxlcli.ops.step.step_metrics), on a response drawn by hand."""
    times = [-0.01, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    values = [0, 0, 20, 60, 100, 120, 110, 99, 101, 100, 100]  # a step of 100: up, 20 % over, back within 2 %
    metrics = step_metrics(times, values, 0, 100)
    # 10 % at 0.05 s, 90 % at 0.275 s (interpolated)
    assert metrics["rise_time_s"] == pytest.approx(0.225)
    assert metrics["overshoot_pct"] == pytest.approx(20.0)
    assert metrics["settling_time_s"] == pytest.approx(0.6)  # the first sample after 110, the last outside 98..102
    assert metrics["steady_state_error"] == pytest.approx(0.0)  # the last 10 %: one sample, 100
    assert metrics["peak"] == 120
    falling = step_metrics(times, [100 - v for v in values], 100, 0)  # the same step downwards
    assert (falling["rise_time_s"], falling["overshoot_pct"], falling["peak"]) == (metrics["rise_time_s"], metrics["overshoot_pct"], -20)


def test_step_metrics_of_a_response_that_never_gets_there():
    metrics = step_metrics([0.0, 0.1, 0.2, 0.3], [0, 30, 50, 50], 0, 100)
    assert metrics["rise_time_s"] is None and metrics["settling_time_s"] is None
    assert metrics["overshoot_pct"] == 0.0 and metrics["steady_state_error"] == 50
