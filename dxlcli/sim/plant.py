"""A servo's motion: a DC motor and gearbox under the X-series controller, integrated in 1 ms steps.

What it is based on
-------------------
- The motor: an XM430-W350 at 12 V, from its e-manual specification: stall
  torque 4.1 N.m at 2.3 A, no-load speed 46 rpm, gear ratio 353.5:1. From these:
  armature resistance R = V / I_stall, output torque constant Kt = T_stall /
  I_stall (gear losses included), back-EMF constant Ke from the no-load speed
  less what friction takes there, and a reflected inertia that gives a
  mechanical time constant J.R / (Kt.Ke) of 13.6 ms (a ~0.9 g.cm2 coreless
  rotor seen through 353.5:1). Friction: Coulomb 0.3 % and viscous 5 % (at
  no-load speed) of the stall torque, so no-load current is ~0.12 A; with
  torque off (the gears back-driven) Coulomb friction is 5 % of stall torque,
  so a coasting shaft stops within a fraction of a turn.
- Other models keep those proportions, scaled from their own table: the
  no-load speed is Velocity Limit's initial value (ROBOTIS set it at about the
  rated no-load speed: 45.8 rpm on the XM430-W350, 60.7 on the XL430-W250), the
  stall current scales with Current Limit's maximum (3.21 A on the XM430-W350;
  models without Current Limit keep 2.3 A), at the simulator's supply voltage.
- The controller: the X-series e-manual's Position and Velocity Controllers.
  Goal Position feeds the Profile (Profile Velocity/Acceleration, or the
  time-based profile of Drive Mode bit 2; 0 means infinite: a step) whose
  desired position, velocity and acceleration feed the position PID with
  feedforward: PWM = KPP.e + KPI.sum(e) + KPD.de + KFF1st.v + KFF2nd.a, with
  KPP = P/128, KPI = I/65536, KPD = D/16, KFF = gain/4, e in position units
  and the sums and differences per 1 ms control period (the period is ours;
  the e-manual does not give one). Velocity mode: Goal Velocity through the
  Profile Acceleration ramp, PWM = KVP.e + KVI.sum(e), KVP = P/128, KVI =
  I/65536, e in velocity units. The output is limited by PWM Limit (885 =
  100 % of the supply); the armature current by Current Limit, and in
  Current-based Position mode by Goal Current too (when it is not 0).

What it does not model: coil inductance, temperature, load torque and
gravity, backlash, gear efficiency that varies with load, encoder noise, the
current controller of Current mode, supply sag, the PWM and Current modes (the
servo keeps the simpler motion there), Bus Watchdog and the Following Error
and Overload shutdowns. Imports nothing outside the standard library.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

CONTROL_PERIOD_S = 0.001  # one integration and control step
MAX_STEPS_PER_UPDATE = 10_000  # 10 s simulated per update at most; longer gaps finish the move at once

# XM430-W350 at 12 V (e-manual specification)
REFERENCE_SUPPLY_V = 12.0
REFERENCE_STALL_TORQUE_NM = 4.1
REFERENCE_STALL_CURRENT_A = 2.3
REFERENCE_NO_LOAD_RPM = 46.0
REFERENCE_CURRENT_LIMIT_A = 1193 * 0.00269  # its Current Limit maximum: what stall current scales with
MECHANICAL_TIME_CONSTANT_S = 0.0136
COULOMB_FRACTION = 0.003  # of stall torque; small enough that the factory P Gains (400 on XL330, 800 on XM430) pull the last unit in
VISCOUS_FRACTION = 0.05  # of stall torque, at no-load speed
# torque off, the gear train is back-driven by the rotor's inertia, which takes more than driving it (efficiency
# below the forward one): Coulomb friction of 5 % of stall torque then, about what turning the horn by hand takes
UNPOWERED_COULOMB_FRACTION = 0.05

POSITION_MODES = (3, 4, 5)
VELOCITY_MODE = 1
CURRENT_BASED_POSITION_MODE = 5


@dataclass(frozen=True)
class Motor:
    """Motor and gearbox seen at the output shaft, SI units."""

    supply_v: float
    resistance_ohm: float
    torque_constant: float  # N.m per A at the output
    back_emf: float  # V per rad/s at the output
    inertia: float  # kg.m2 at the output
    coulomb_nm: float
    viscous: float  # N.m per rad/s
    unpowered_coulomb_nm: float = 0.0  # torque off (the gear train back-driven)

    @classmethod
    def scaled(cls, supply_v: float, no_load_rpm: float, stall_current_a: float) -> "Motor":
        """The XM430-W350's motor in proportion, for a servo of this no-load speed and stall current."""
        reference = _reference()
        no_load = no_load_rpm * 2 * math.pi / 60
        resistance = supply_v / stall_current_a
        # at no-load speed friction takes (Coulomb + viscous share) of the stall torque:
        # Kt.(V - Ke.w0)/R = share.Kt.I_stall  ->  Ke = V.(1 - share)/w0; Kt/Ke (the gear losses) as the reference's
        back_emf = supply_v * (1 - COULOMB_FRACTION - VISCOUS_FRACTION) / no_load
        torque_constant = reference.torque_constant / reference.back_emf * back_emf
        return _motor(supply_v, resistance, torque_constant, back_emf, torque_constant * stall_current_a, no_load)


def _reference() -> Motor:
    """The XM430-W350 from its specification (see the module docstring)."""
    resistance = REFERENCE_SUPPLY_V / REFERENCE_STALL_CURRENT_A
    torque_constant = REFERENCE_STALL_TORQUE_NM / REFERENCE_STALL_CURRENT_A
    no_load = REFERENCE_NO_LOAD_RPM * 2 * math.pi / 60
    friction = (COULOMB_FRACTION + VISCOUS_FRACTION) * REFERENCE_STALL_TORQUE_NM
    back_emf = (REFERENCE_SUPPLY_V - resistance * friction / torque_constant) / no_load
    return _motor(REFERENCE_SUPPLY_V, resistance, torque_constant, back_emf, REFERENCE_STALL_TORQUE_NM, no_load)


def _motor(supply_v: float, resistance: float, torque_constant: float, back_emf: float, stall_torque: float, no_load: float) -> Motor:
    """A Motor from its electrical constants: inertia from the mechanical time constant, friction as shares of stall torque."""
    return Motor(
        supply_v=supply_v,
        resistance_ohm=resistance,
        torque_constant=torque_constant,
        back_emf=back_emf,
        inertia=MECHANICAL_TIME_CONSTANT_S * torque_constant * back_emf / resistance,
        coulomb_nm=COULOMB_FRACTION * stall_torque,
        viscous=VISCOUS_FRACTION * stall_torque / no_load,
        unpowered_coulomb_nm=UNPOWERED_COULOMB_FRACTION * stall_torque,
    )


@dataclass
class Command:
    """What the control table asks for, in plant units (position units, seconds, PWM units, A)."""

    torque_on: bool = False
    mode: int = 3
    goal: float = 0.0  # position units
    goal_velocity: float = 0.0  # position units / s
    kpp: float = 0.0
    kpi: float = 0.0
    kpd: float = 0.0
    kff1: float = 0.0
    kff2: float = 0.0
    kvp: float = 0.0
    kvi: float = 0.0
    velocity_unit: float = 1.0  # position units / s in one velocity unit (the velocity loop's error unit)
    pwm_limit: float = 885.0
    volts_per_pwm: float = 12.0 / 885.0
    current_limit_a: float = math.inf
    profile_velocity: float = math.inf  # position units / s; inf: none (Profile Velocity 0)
    profile_acceleration: float = math.inf  # position units / s2
    time_based: bool = False  # Drive Mode bit 2: Profile Velocity/Acceleration are times (ms)
    profile_time_s: float = 0.0
    acceleration_time_s: float = 0.0


class Plant:
    """State of one shaft and its controller; ``run`` advances it."""

    def __init__(self, motor: Motor, ticks_per_turn: int, position: float = 0.0) -> None:
        self.motor = motor
        rad_per_tick = 2 * math.pi / ticks_per_turn
        # constants folded into position units, so that each step is a few multiplications
        self._ke = motor.back_emf * rad_per_tick  # V per (unit/s)
        self._viscous = motor.viscous * rad_per_tick  # N.m per (unit/s)
        self._ticks_per_nm_s2 = 1.0 / (motor.inertia * rad_per_tick)  # (unit/s2) per N.m
        self.position = position  # position units, not rounded (the encoder rounds)
        self.velocity = 0.0  # units / s
        self.current = 0.0  # A
        self.pwm = 0.0  # PWM units
        self.desired_position = position
        self.desired_velocity = 0.0
        self.desired_acceleration = 0.0
        self.enabled = False  # torque was on at the last step
        self._integral = 0.0
        self._last_error = 0.0
        self._debt = 0.0  # time not yet stepped (less than one period)
        self._profile_goal: Optional[float] = None
        self._profile_max_v = math.inf
        self._profile_max_a = math.inf
        self.profile_kind = 0  # Moving Status bits 5-4: 0 step, 1 rectangular, 2 triangular, 3 trapezoidal
        self._mode: Optional[int] = None
        self.settled = False  # at rest at the last step, and further steps would change nothing
        self._still = False

    # ------------------------------------------------------------ public
    def place(self, position: float) -> None:
        """The shaft is at ``position`` at rest (a reset, a reboot, a Homing Offset change): start over there."""
        self.settled = False
        self.position = position
        self.velocity = 0.0
        self.current = self.pwm = 0.0
        self._hold_here()

    def shift(self, delta: float) -> None:
        """Present Position's frame moved by ``delta`` (Homing Offset): the shaft did not."""
        self.position += delta
        self.desired_position += delta
        if self._profile_goal is not None:
            self._profile_goal += delta

    @property
    def profile_ongoing(self) -> bool:
        """Whether the desired trajectory has not reached its goal yet (position modes)."""
        return self._profile_goal is not None and (self.desired_position != self._profile_goal or self.desired_velocity != 0.0)

    @property
    def position_control(self) -> bool:
        """Whether the last run was in a position mode (where Moving Status' in-position bit means something)."""
        return self._mode in POSITION_MODES

    def run(self, seconds: float, command: Command) -> bool:
        """Advance by ``seconds`` (in whole control periods; the rest is kept for the next call).
        False when less than a period has gone by: nothing changed."""
        # torque, mode and goal changes take effect at once (Moving reads 1 right after a new goal)
        if not command.torque_on:
            self._prepare_off()
        elif not self.enabled or command.mode != self._mode:
            self._hold_here()
        self._mode = command.mode
        self.enabled = command.torque_on
        if command.torque_on and command.mode in POSITION_MODES and float(command.goal) != self._profile_goal:
            self._new_goal(command)
        total = self._debt + max(0.0, seconds)
        steps = int(total / CONTROL_PERIOD_S)
        self._debt = total - steps * CONTROL_PERIOD_S
        if steps == 0:
            return False
        settled = self.settled = self._steps(min(steps, MAX_STEPS_PER_UPDATE), command)
        if not settled and steps > MAX_STEPS_PER_UPDATE:
            self._finish(command, (steps - MAX_STEPS_PER_UPDATE) * CONTROL_PERIOD_S)
        return True

    # ------------------------------------------------------------ internals
    def _hold_here(self) -> None:
        """Torque just came on (or the mode changed): the controller starts from where the shaft is."""
        here = float(round(self.position))
        self.desired_position = here
        self.desired_velocity = self.desired_acceleration = 0.0
        self._integral = 0.0
        self._last_error = here - self.position
        self._profile_goal = None
        self.profile_kind = 0

    def _prepare_off(self) -> None:
        self.pwm = 0.0
        self.current = 0.0
        self._profile_goal = None
        self.desired_velocity = self.desired_acceleration = 0.0
        self._integral = 0.0

    def _finish(self, command: Command, seconds: float) -> None:
        """A gap too long to step through: put the shaft where it ends up."""
        if not command.torque_on:
            self.velocity = 0.0  # coasting ends within seconds
        elif command.mode in POSITION_MODES:
            self.position = self.desired_position = float(command.goal)
            self._profile_goal = float(command.goal)
            self.velocity = self.desired_velocity = self.desired_acceleration = 0.0
            self.current = self.pwm = 0.0
            self._integral = 0.0
        else:
            self.position += self.velocity * seconds

    def _new_goal(self, command: Command) -> None:
        """Goal Position changed: the profile's limits for this move, and its kind (Moving Status)."""
        goal = float(command.goal)
        self._profile_goal = goal
        distance = abs(goal - self.desired_position)
        if command.time_based:
            total, ramp = command.profile_time_s, command.acceleration_time_s
            if total <= 0.0 or distance == 0.0:
                self._profile_max_v = self._profile_max_a = math.inf
                self.profile_kind = 0
                return
            ramp = min(ramp, total / 2)
            self._profile_max_v = distance / (total - ramp)
            self._profile_max_a = self._profile_max_v / ramp if ramp > 0 else math.inf
        else:
            self._profile_max_v = command.profile_velocity
            self._profile_max_a = command.profile_acceleration
        v, a = self._profile_max_v, self._profile_max_a
        if math.isinf(a):
            self.profile_kind = 0 if math.isinf(v) else 1
        else:
            self.profile_kind = 2 if math.isinf(v) or distance <= v * v / a else 3

    def _profile_step(self, goal: float, dt: float) -> None:
        """One period of the desired trajectory toward ``goal`` (time-optimal under the profile's limits)."""
        p, v = self.desired_position, self.desired_velocity
        max_v, max_a = self._profile_max_v, self._profile_max_a
        d = goal - p
        if d == 0.0 and v == 0.0:
            self.desired_acceleration = 0.0
            return
        if math.isinf(max_a):
            if math.isinf(max_v) or abs(d) <= max_v * dt:
                new_p, new_v = goal, 0.0
            else:
                new_v = math.copysign(max_v, d)
                new_p = p + new_v * dt
            self.desired_acceleration = 0.0
        else:
            aim = math.copysign(min(max_v, math.sqrt(2 * max_a * abs(d))), d)
            change = max(-max_a * dt, min(max_a * dt, aim - v))
            new_v = v + change
            new_p = p + (v + new_v) * 0.5 * dt
            left = goal - new_p
            if (left == 0.0 or (left > 0) != (d > 0) or abs(left) < 0.5 * max_a * dt * dt) and abs(new_v) <= max_a * dt * 2:
                new_p, new_v = goal, 0.0  # arrived: within what one period's deceleration would cover
            self.desired_acceleration = (new_v - v) / dt
        self.desired_position, self.desired_velocity = new_p, new_v

    def _steps(self, steps: int, c: Command) -> bool:
        """Run up to ``steps`` periods; stops early once nothing can change any more (then True)."""
        dt = CONTROL_PERIOD_S
        m = self.motor
        r, kt, ke, viscous = m.resistance_ohm, m.torque_constant, self._ke, self._viscous
        coulomb = m.coulomb_nm if c.torque_on else m.unpowered_coulomb_nm
        to_acceleration = self._ticks_per_nm_s2
        position, velocity = self.position, self.velocity
        torque_on, mode = c.torque_on, c.mode
        position_mode = mode in POSITION_MODES
        current_limit = c.current_limit_a
        pwm_limit, volts_per_pwm = c.pwm_limit, c.volts_per_pwm
        goal = float(c.goal)
        integral_limit = math.inf
        if torque_on and position_mode and c.kpi > 0:
            integral_limit = pwm_limit / c.kpi
        elif torque_on and mode == VELOCITY_MODE and c.kvi > 0:
            integral_limit = pwm_limit / c.kvi
        integral, last_error = self._integral, self._last_error
        pwm = current = 0.0
        done = 0
        still = self._still  # the shaft did not move in the previous period either (so the D term is 0 now)
        settled = False
        while done < steps:
            done += 1
            if torque_on:
                if position_mode:
                    self._profile_step(goal, dt)
                    desired = self.desired_position
                    error = desired - round(position)  # the encoder's whole units
                    integral = max(-integral_limit, min(integral_limit, integral + error))
                    smooth_error = desired - position
                    pwm = (c.kpp * error + c.kpi * integral + c.kpd * (smooth_error - last_error)
                           + c.kff1 * self.desired_velocity * dt + c.kff2 * self.desired_acceleration * dt * dt)
                    last_error = smooth_error
                else:  # velocity mode: Goal Velocity through the acceleration ramp
                    target, v = c.goal_velocity, self.desired_velocity
                    step = c.profile_acceleration * dt
                    v = target if math.isinf(step) or abs(target - v) <= step else v + math.copysign(step, target - v)
                    self.desired_velocity = v
                    error = (v - velocity) / c.velocity_unit
                    integral = max(-integral_limit, min(integral_limit, integral + error))
                    pwm = c.kvp * error + c.kvi * integral
                pwm = max(-pwm_limit, min(pwm_limit, pwm))
                current = (pwm * volts_per_pwm - ke * velocity) / r
                if current > current_limit:
                    current = current_limit
                elif current < -current_limit:
                    current = -current_limit
                drive = kt * current - viscous * velocity
            else:
                drive = -viscous * velocity  # bridge off: the shaft coasts against friction
            if velocity == 0.0:
                if -coulomb <= drive <= coulomb:
                    new_velocity = 0.0  # held by static friction
                else:
                    new_velocity = (drive - math.copysign(coulomb, drive)) * to_acceleration * dt
            else:
                new_velocity = velocity + (drive - math.copysign(coulomb, velocity)) * to_acceleration * dt
                if (new_velocity > 0.0) != (velocity > 0.0) and -coulomb <= drive <= coulomb:
                    new_velocity = 0.0  # friction stops it; it does not push it back
            velocity = new_velocity
            position += velocity * dt
            if velocity != 0.0:
                still = False
            elif still and self._settled(torque_on, position_mode, goal, position, c):
                settled = True
                break
            else:
                still = True
        self.position, self.velocity = position, velocity
        self.current, self.pwm = current, pwm
        self._integral, self._last_error = integral, last_error
        self._still = still and velocity == 0.0
        if not torque_on:
            self.desired_position = position
        return settled

    def _settled(self, torque_on: bool, position_mode: bool, goal: float, position: float, c: Command) -> bool:
        """At rest, and the next periods would change nothing (the rest of the gap can be skipped)."""
        if not torque_on:
            return True
        if position_mode:
            if self.desired_position != goal or self.desired_velocity != 0.0:
                return False
            return c.kpi == 0.0 or round(position) == goal
        return self.desired_velocity == 0.0 and c.goal_velocity == 0.0
