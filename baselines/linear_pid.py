"""A linear PID position tracker: the textbook alternative to the AAPF-PID.

Three independent PIDs on the tracking error in the point's axes (x ahead, y right, z up,
``e`` = point minus UAV), each producing a velocity in m/s, turned into the same three
setpoints the AAPF-PID gives (eq. 16-18 of the paper, with linear terms):

    V_x = clamp(V_L + kp_x e_x + ki_x A_x + kd_x de_x/dt,  V_min, V_max)   -> airspeed
    v_y = kp_y e_y + ki_y A_y + kd_y de_y/dt                             [m/s]
    v_z = kp_z e_z + ki_z A_z + kd_z de_z/dt                             [m/s]
    heading offset = clamp(atan2(v_y, V_x), +-heading_offset_max)
    pitch          = clamp(atan2(v_z, V_x), +-pitch_max)

The lateral and vertical PIDs command a *velocity* (the choice a textbook offers: "via
atan of a lateral velocity command"), so their gains have the units of the along-track ones
and a 1 m error means the same thing on every axis. The derivative is the error rate from
the simulated velocities (as for the AAPF-PID), or the finite difference of errors.

Anti-windup, two layers (both documented in docs/baselines.md):

1. conditional integration (clamping): the accumulator of an axis is not advanced in a step
   where that axis's output is saturated (airspeed outside ``[V_min, V_max]``, heading offset
   beyond ``heading_offset_max``, pitch beyond ``pitch_max``) and the error would push it
   further into saturation;
2. a bound on the integral's contribution: ``|ki A| <= i_max`` (m/s) per axis.

The controller clamps its own outputs to :class:`~baselines.OutputLimits` (the scenario's
limits): the aircraft saturates anyway, and the clamp is what the anti-windup tests against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from ._common import OutputLimits, bounded_integral, check_inputs, clamp, validate_fields

__all__ = ["LinearPidGains", "LinearPID", "LinearPidOutput", "LINEAR_PID_TERM_NAMES"]


@dataclass(frozen=True, slots=True, kw_only=True)
class LinearPidGains:
    """Gains of the linear PID; every value finite and >= 0, limits > 0.

    Units: ``kp`` [1/s], ``ki`` [1/s^2], ``kd`` [-] (a velocity per metre, per metre-second,
    per metre-per-second); ``i_max_*`` [m/s]; ``heading_offset_max_rad`` [rad].

    Tuning (docs/baselines.md): each axis closes ``de/dt ~ -(kp e + ki A + kd de/dt)``, i.e.
    ``(1 + kd) e'' + kp e' + ki e = 0``, so ``omega_n = sqrt(ki / (1 + kd))`` and
    ``zeta = kp / (2 sqrt(ki (1 + kd)))``. Grids over kp 0.5/1/2, ki 0.1/0.2/0.5, kd 1/2/4 on
    the JSBSim Zagi (lateral, longitudinal, combined, turn scenarios; sum of 3-D RMS errors
    from 40 s), confirmed on the point mass:
    y and z: ``kp = 2, ki = 0.5, kd = 1`` (``omega_n = 0.5 rad/s``, ``zeta = 1.0``; kd = 2
    already shows a lateral oscillation in calm air on JSBSim); x: ``kp = 2, ki = 0.5,
    kd = 4`` (``omega_n = 0.32 rad/s``, ``zeta = 0.63``; the slow airspeed hold wants the
    larger damping). The integral bound of 8 m/s covers the crab of the paper's 5 m/s
    crosswind at 15 m/s (5.3 m/s) and a 3 m/s head/tailwind.
    """

    kp_x: float = 2.0
    ki_x: float = 0.5
    kd_x: float = 4.0
    kp_y: float = 2.0
    ki_y: float = 0.5
    kd_y: float = 1.0
    kp_z: float = 2.0
    ki_z: float = 0.5
    kd_z: float = 1.0
    i_max_x_mps: float = 8.0
    i_max_y_mps: float = 8.0
    i_max_z_mps: float = 8.0
    heading_offset_max_rad: float = math.radians(60.0)

    def __post_init__(self) -> None:
        validate_fields(self, positive=("i_max_x_mps", "i_max_y_mps", "i_max_z_mps", "heading_offset_max_rad"))
        if self.heading_offset_max_rad > math.pi / 2:
            raise ValueError(
                f"LinearPidGains.heading_offset_max_rad must be <= pi/2, got {self.heading_offset_max_rad!r}"
            )


class LinearPidOutput(NamedTuple):
    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    v_x_mps: float  # V_L + PID_x before the clamp
    v_y_mps: float  # lateral velocity command
    v_z_mps: float  # vertical velocity command
    acc_x: float  # accumulators A [m s]
    acc_y: float
    acc_z: float
    i_x_mps: float  # integral contributions ki A, after the bound [m/s]
    i_y_mps: float
    i_z_mps: float
    rate_x: float  # error rates used [m/s]
    rate_y: float
    rate_z: float
    sat_x: bool  # the axis's output was clamped this step
    sat_y: bool
    sat_z: bool


LINEAR_PID_TERM_NAMES = tuple("term_" + n for n in LinearPidOutput._fields[3:])
"""Logged terms: every field after the three setpoints, prefixed ``term_``."""


def _angle_axis(acc: float, e: float, rate: float, dt: float, kp: float, ki: float, kd: float, i_max: float,
                airspeed: float, angle_max: float) -> tuple[float, float, float, bool]:
    """The y or z axis: the PID's velocity ``v`` [m/s] as the angle ``atan2(v, airspeed)``,
    clamped to ``+-angle_max``; the accumulator frozen (conditional integration) when the
    angle is beyond the limit on the error's side. Returns ``(A, v, clamped angle, saturated)``."""
    c = bounded_integral(acc, e, dt, ki, i_max)
    v = kp * e + kd * rate + ki * c
    angle = math.atan2(v, airspeed)
    if abs(angle) > angle_max and (angle > 0.0) == (e > 0.0) and e != 0.0:
        c = acc  # conditional integration: freeze
        v = kp * e + kd * rate + ki * c
        angle = math.atan2(v, airspeed)
    return c, v, clamp(angle, -angle_max, angle_max), abs(angle) > angle_max


class LinearPID:
    """Stateful linear PID tracker; ``update`` once per outer-loop step."""

    __slots__ = ("gains", "limits", "_acc", "_prev")

    def __init__(self, gains: LinearPidGains | None = None, limits: OutputLimits | None = None) -> None:
        self.gains = LinearPidGains() if gains is None else gains
        self.limits = OutputLimits() if limits is None else limits
        if not isinstance(self.gains, LinearPidGains):
            raise TypeError(f"gains must be a LinearPidGains, got {type(self.gains).__name__}")
        self.reset()

    def reset(self) -> None:
        self._acc = [0.0, 0.0, 0.0]
        self._prev: tuple[float, float, float] | None = None

    @property
    def accumulators_ms(self) -> tuple[float, float, float]:
        return tuple(self._acc)  # type: ignore[return-value]

    def keep_accumulator_z(self, acc_z_ms: float) -> None:
        """Set the z accumulator [m s] back to ``acc_z_ms``: a caller that bounds the pitch
        setpoint further (the flight-path pitch) freezes the integral against its bound."""
        self._acc[2] = float(acc_z_ms)

    def update(self, error_m, error_rate_mps=None, *, leader_speed_mps: float, dt_s: float) -> LinearPidOutput:
        """One step: ``error_m`` (e_x, e_y, e_z) [m], ``error_rate_mps`` or ``None`` (finite
        difference of errors, zero on the first call), ``leader_speed_mps`` V_L, ``dt_s``."""
        ex, ey, ez = (float(v) for v in error_m)
        rates: tuple[float, ...]
        if error_rate_mps is None:
            p = self._prev
            rates = (0.0, 0.0, 0.0) if p is None else ((ex - p[0]) / dt_s, (ey - p[1]) / dt_s, (ez - p[2]) / dt_s)
        else:
            rates = tuple(float(v) for v in error_rate_mps)
        check_inputs((ex, ey, ez), rates, leader_speed_mps, dt_s)
        self._prev = (ex, ey, ez)
        rx, ry, rz = rates
        g, lim = self.gains, self.limits
        a_x, a_y, a_z = self._acc

        # x: airspeed. Candidate accumulator; keep it unless saturated in the error's direction.
        c_x = bounded_integral(a_x, ex, dt_s, g.ki_x, g.i_max_x_mps)
        v_x = leader_speed_mps + g.kp_x * ex + g.kd_x * rx + g.ki_x * c_x
        if (v_x > lim.airspeed_max_mps and ex > 0.0) or (v_x < lim.airspeed_min_mps and ex < 0.0):
            c_x = a_x  # conditional integration: freeze
            v_x = leader_speed_mps + g.kp_x * ex + g.kd_x * rx + g.ki_x * c_x
        sat_x = not lim.airspeed_min_mps <= v_x <= lim.airspeed_max_mps
        airspeed = clamp(v_x, lim.airspeed_min_mps, lim.airspeed_max_mps)

        # y: lateral velocity -> heading offset; z: vertical velocity -> pitch.
        c_y, v_y, heading, sat_y = _angle_axis(a_y, ey, ry, dt_s, g.kp_y, g.ki_y, g.kd_y, g.i_max_y_mps,
                                               airspeed, g.heading_offset_max_rad)
        c_z, v_z, pitch, sat_z = _angle_axis(a_z, ez, rz, dt_s, g.kp_z, g.ki_z, g.kd_z, g.i_max_z_mps,
                                             airspeed, lim.pitch_max_rad)

        self._acc = [c_x, c_y, c_z]
        return LinearPidOutput(
            heading, pitch, airspeed, v_x, v_y, v_z, c_x, c_y, c_z,
            g.ki_x * c_x, g.ki_y * c_y, g.ki_z * c_z, rx, ry, rz, sat_x, sat_y, sat_z,
        )  # fmt: skip

    def __repr__(self) -> str:
        return f"LinearPID({self.gains!r}, {self.limits!r})"
