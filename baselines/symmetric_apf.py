"""The classic symmetric artificial potential field, as a position tracker.

The attractive potential is the quadratic bowl ``U(e) = k/2 |e|^2`` around the tracked
point; the commanded velocity is the point's own velocity (feed-forward) plus the field's
pull ``-grad_r U = k e`` towards the point (``e`` = point minus UAV, x ahead, y right, z up):

    V = V_L x_hat + k e = (V_L + k e_x,  k e_y,  k e_z)

and the setpoints follow the paper's eq. 16-18: heading offset ``atan2(V_y, V_x)``, pitch
``atan2(V_z, |V_xy|)``, airspeed ``|V|``. The field is the same in every direction around the
point; that is the whole difference from the AAPF, whose x component never changes sign.

The failure the paper names (Section 1, ref. [19]): when the UAV is ahead of the point by
more than ``V_L / k``, ``V_x < 0``: the field points *backwards* and the heading setpoint jumps
by up to 180 deg. A fixed-wing cannot stop or reverse; it turns round, flies past the point,
turns round again. ``atan2`` also flips sign across ``e_y = 0`` in that region, so the commanded
turn direction chatters. :func:`reversal_distance_m` gives the distance at which it starts.

The controller clamps its airspeed and pitch to :class:`~baselines.OutputLimits` (no integral,
so there is nothing to wind up); the heading offset is not clamped, as the field means it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from ._common import OutputLimits, check_inputs, clamp, validate_fields

__all__ = ["SymmetricApfGains", "SymmetricAPF", "SymmetricApfOutput", "SYMMETRIC_APF_TERM_NAMES",
           "potential", "velocity", "reversal_distance_m"]


@dataclass(frozen=True, slots=True, kw_only=True)
class SymmetricApfGains:
    """``k`` [1/s]: the stiffness of the bowl, the speed per metre of error, > 0.

    Tuning (docs/baselines.md): ``k`` swept over 0.5-3 on the JSBSim Zagi and the point mass.
    The error falls as ``1/k`` (no integral: a steady wind leaves an offset ``~ needed speed / k``)
    until the reversal distance ``V_L / k`` comes within the overshoot and the Zagi loses the
    point in every scenario of sweeps/baselines.yaml: at ``k = 3`` (5 m), on an earlier version
    of its autopilot already at ``k = 2`` (7.5 m). ``k = 1`` (reversal 15 m ahead of a 15 m/s
    point) keeps a factor of two to three to that cliff.
    """

    k: float = 1.0

    def __post_init__(self) -> None:
        validate_fields(self, positive=("k",))


def potential(error_m, k: float) -> float:
    """``U = k/2 |e|^2`` [m^2/s]."""
    ex, ey, ez = error_m
    return 0.5 * k * (ex * ex + ey * ey + ez * ez)


def velocity(error_m, k: float, leader_speed_mps: float) -> tuple[float, float, float]:
    """The commanded velocity ``V_L x_hat + k e`` [m/s] in the point's axes."""
    ex, ey, ez = error_m
    return leader_speed_mps + k * ex, k * ey, k * ez


def reversal_distance_m(k: float, leader_speed_mps: float) -> float:
    """How far ahead of the point (``-e_x``) the field starts to point backwards: ``V_L / k``."""
    return leader_speed_mps / k


class SymmetricApfOutput(NamedTuple):
    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    vel_x: float  # the field's velocity, before any clamp [m/s]
    vel_y: float
    vel_z: float
    potential: float  # U [m^2/s]
    backwards: bool  # V_x < 0: the field points behind the point's course


SYMMETRIC_APF_TERM_NAMES = tuple("term_" + n for n in SymmetricApfOutput._fields[3:])


class SymmetricAPF:
    """Stateless apart from nothing: ``reset`` exists for the interface."""

    __slots__ = ("gains", "limits")

    def __init__(self, gains: SymmetricApfGains | None = None, limits: OutputLimits | None = None) -> None:
        self.gains = SymmetricApfGains() if gains is None else gains
        self.limits = OutputLimits() if limits is None else limits
        if not isinstance(self.gains, SymmetricApfGains):
            raise TypeError(f"gains must be a SymmetricApfGains, got {type(self.gains).__name__}")

    def reset(self) -> None:
        pass

    def update(self, error_m, *, leader_speed_mps: float, dt_s: float = 1.0) -> SymmetricApfOutput:
        ex, ey, ez = (float(v) for v in error_m)
        check_inputs((ex, ey, ez), (0.0, 0.0, 0.0), leader_speed_mps, dt_s)
        k = self.gains.k
        vx, vy, vz = velocity((ex, ey, ez), k, leader_speed_mps)
        heading = math.atan2(vy, vx)
        if heading == -math.pi:
            heading = math.pi
        lim = self.limits
        pitch = clamp(math.atan2(vz, math.hypot(vx, vy)), -lim.pitch_max_rad, lim.pitch_max_rad)
        airspeed = clamp(math.hypot(vx, vy, vz), lim.airspeed_min_mps, lim.airspeed_max_mps)
        return SymmetricApfOutput(heading, pitch, airspeed, vx, vy, vz, potential((ex, ey, ez), k), vx < 0.0)

    def __repr__(self) -> str:
        return f"SymmetricAPF({self.gains!r}, {self.limits!r})"
