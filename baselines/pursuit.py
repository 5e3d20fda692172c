"""Pursuit guidance as a fixed-wing autopilot flies it when following: L1 + speed + altitude.

Lateral: the L1 guidance law of Park, Deyst & How ("A new nonlinear guidance logic for
trajectory tracking", AIAA GNC 2004) in the form of ArduPlane's ``AP_L1_Control``:

    L1   = max(L1_min, damping * period * V_g / pi)       (AP_L1_Control: 0.3183099 * ...)
    K_L1 = 4 damping^2                                    (= 2, Park's constant, at damping 1/sqrt 2)
    eta  = Nu1 - Nu2,  Nu1 = asin(clamp(e_y / L1, +-sin 45 deg)),  Nu2 = atan2(u_y, u_x)
    a    = K_L1 V_g^2 / L1 * sin(clamp(eta, +-90 deg))    [m/s^2], positive = turn right

The path is the line through the tracked point along its course (the tangent of its path);
the L1 reference point lies on it ``sqrt(L1^2 - e_y^2)`` ahead of the UAV's along-track
projection, so ``Nu1`` is the angle from the path direction to the line of sight to it and
``Nu2`` the angle of the UAV's ground velocity to the path (both positive to the right);
the 45 deg limit on ``Nu1`` is ArduPlane's track-capture angle. On the path and aligned,
``eta = 0`` and ``a = 0``. With ``turn_feed_forward`` the point's centripetal acceleration
``V_g psi_L_dot`` is added (ArduPlane adds the same in its loiter), and the sum is limited to
what the roll limit can give, ``g tan(roll_max)``.

The harness's inner loops take a *heading* setpoint, not a lateral acceleration; the
acceleration is turned into a turn rate ``omega = a / V_g`` and integrated into the heading
setpoint ("turn rate -> heading setpoint"). Integrating, rather than adding
``tau omega`` to the current course, lets the setpoint settle at the crab angle a steady
crosswind needs; the setpoint sent leads the integrated one by ``turn_lead_s * omega``
(a feed-forward through the heading hold's lag). Anti-windup: the setpoint is kept within ``heading_lead_max`` of the
UAV's ground course, so it can never run away from an aircraft that turns slower than asked.
It starts at the UAV's ground course.

Along track, the shape of ArduPlane's follow applet: airspeed
``clamp(V_L + kp_x e_x + ki_x A_x, V_min, V_max)`` with conditional integration and
``|ki_x A_x| <= i_max_x``. Vertical: ``pitch = clamp(kp_z e_z + ki_z A_z, +-pitch_max)``, a PI
in radians, with the same two anti-windup layers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from ._common import OutputLimits, check_inputs, clamp, pitch_pi, speed_pi, validate_fields, wrap_angle_rad

__all__ = ["PursuitGains", "PursuitL1", "PursuitOutput", "PURSUIT_TERM_NAMES", "l1_distance_m",
           "l1_lateral_accel_mps2", "l1_eta_rad"]

G_MPS2 = 9.80665
_SIN_45 = math.sqrt(0.5)
_INV_PI = 1.0 / math.pi


@dataclass(frozen=True, slots=True, kw_only=True)
class PursuitGains:
    """Gains of the pursuit (L1) follower; floats finite and >= 0, the marked ones > 0.

    - ``l1_period_s`` [s], ``l1_damping`` [-]: ArduPlane's ``NAVL1_PERIOD``, ``NAVL1_DAMPING``.
      ArduPlane's defaults are 17 s and 0.75, for aircraft at 20-30 m/s; 17 s gives
      ``L1 = 61 m`` at 15 m/s, far too lazy to hold a point within metres (lateral-gust RMS
      cross-track error 4.6 m on the point mass). Tuned as ArduPlane's guide says (lower the
      period until the aircraft weaves, then back off by 1-2 s): on the Zagi's autopilot
      (with its sideslip-to-bank dutch-roll damping) it weaves at 6 s (+-6 m in calm air), so
      8 s, ``L1 = 28.6 m`` at 15 m/s; on the point mass it weaves at 5 s. The damping is
      ArduPlane's 0.75 (``K_L1 = 2.25``).
    - ``l1_min_m`` [m]: floor of L1 at low ground speed.
    - ``turn_lead_s`` [s]: the heading setpoint leads the integrated heading by
      ``turn_lead_s * omega``, so a first-order heading hold of that time constant turns at
      ``omega`` at once instead of lagging (the L1 law assumes it gets its acceleration
      now). 1 s is the point mass's heading hold (``V / (g k_psi) + tau_roll = 0.76 + 0.3 s``);
      it halves the lateral-gust error there (1.1 m RMS against 2.3 m without). On the
      Zagi, without it the L1 loop weaves at 6 and 8 s; with 0.5-1.5 s it does not, and
      the gust errors are flat over that range (a 3 x 3 x 3 grid of period, lead, kp_x).
    - ``kp_x`` [1/s], ``ki_x`` [1/s^2], ``i_max_x_mps`` [m/s]: the speed loop on ``e_x``
      (``kp_x = 0.5, ki_x = 0.1``: grids over 0.2-2 and 0.01-0.5 on the lateral and
      longitudinal gusts on JSBSim; ``kp_x = 1`` starts a 20 s speed oscillation of +-20 m on
      the Zagi, whose airspeed hold is slow).
    - ``kp_z`` [rad/m], ``ki_z`` [rad/(m s)], ``i_max_z_rad``: the pitch PI on ``e_z``
      (``kp_z = 0.06, ki_z = 0.01``: at 15 m/s a climb-rate time constant ``1 / (V kp_z) = 1.1 s``;
      a grid over 0.03-0.1 and 0.003-0.02 with a 2 m/s climb of the point on JSBSim).
    - ``heading_lead_max_rad``: anti-windup bound of the heading setpoint about the course.
    - ``turn_feed_forward``: add the point's centripetal acceleration.
    """

    l1_period_s: float = 8.0
    l1_damping: float = 0.75
    l1_min_m: float = 5.0
    kp_x: float = 0.5
    ki_x: float = 0.1
    i_max_x_mps: float = 8.0
    kp_z: float = 0.06
    ki_z: float = 0.01
    i_max_z_rad: float = math.radians(10.0)
    heading_lead_max_rad: float = math.radians(45.0)
    turn_lead_s: float = 1.0
    turn_feed_forward: bool = True

    def __post_init__(self) -> None:
        validate_fields(self, positive=("l1_period_s", "l1_damping", "l1_min_m", "i_max_x_mps", "i_max_z_rad",
                                        "heading_lead_max_rad"), flags=("turn_feed_forward",))
        if self.heading_lead_max_rad > math.pi / 2:
            raise ValueError(
                f"PursuitGains.heading_lead_max_rad must be <= pi/2, got {self.heading_lead_max_rad!r}"
            )


def l1_distance_m(period_s: float, damping: float, groundspeed_mps: float, minimum_m: float = 0.0) -> float:
    """ArduPlane's ``L1 = damping * period * V_g / pi``, at least ``minimum_m``."""
    return max(minimum_m, _INV_PI * damping * period_s * groundspeed_mps)


def l1_eta_rad(cross_track_m: float, l1_m: float, course_rel_rad: float) -> float:
    """``eta = Nu1 - Nu2`` [rad]: from the ground velocity to the line of sight to the L1 point,
    positive to the right; ``Nu1`` limited to +-45 deg, ``eta`` to +-90 deg (ArduPlane)."""
    nu1 = math.asin(clamp(cross_track_m / l1_m, -_SIN_45, _SIN_45))
    return clamp(wrap_angle_rad(nu1 - course_rel_rad), -0.5 * math.pi, 0.5 * math.pi)


def l1_lateral_accel_mps2(eta_rad: float, groundspeed_mps: float, l1_m: float, damping: float) -> float:
    """``a = 4 damping^2 V_g^2 / L1 sin(eta)`` [m/s^2] (Park et al.'s ``2 V^2/L1 sin eta`` at
    damping ``1/sqrt 2``)."""
    return 4.0 * damping * damping * groundspeed_mps * groundspeed_mps / l1_m * math.sin(eta_rad)


class PursuitOutput(NamedTuple):
    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    l1_m: float
    eta_rad: float
    lat_accel_mps2: float  # L1 demand plus feed-forward, after the roll-limit clamp
    turn_rate_radps: float
    course_rel_rad: float  # UAV ground course relative to the point's course
    acc_x: float  # accumulators [m s]
    acc_z: float
    i_x_mps: float
    i_z_rad: float
    sat_x: bool
    sat_z: bool


PURSUIT_TERM_NAMES = tuple("term_" + n for n in PursuitOutput._fields[3:])


class PursuitL1:
    """Stateful pursuit follower: heading setpoint, speed and altitude integrators."""

    __slots__ = ("gains", "limits", "_heading", "_acc_x", "_acc_z")

    def __init__(self, gains: PursuitGains | None = None, limits: OutputLimits | None = None) -> None:
        self.gains = PursuitGains() if gains is None else gains
        self.limits = OutputLimits() if limits is None else limits
        if not isinstance(self.gains, PursuitGains):
            raise TypeError(f"gains must be a PursuitGains, got {type(self.gains).__name__}")
        self.reset()

    def reset(self) -> None:
        self._heading: float | None = None  # heading setpoint relative to the point's course
        self._acc_x = 0.0
        self._acc_z = 0.0

    def update(self, error_m, uav_velocity_mps, *, leader_speed_mps: float, leader_course_rate_radps: float = 0.0,
               dt_s: float) -> PursuitOutput:
        """One step. ``uav_velocity_mps``: the UAV's ground velocity in the point's axes."""
        ex, ey, ez = (float(v) for v in error_m)
        ux, uy, _ = (float(v) for v in uav_velocity_mps)
        check_inputs((ex, ey, ez), (0.0, 0.0, 0.0), leader_speed_mps, dt_s)
        for name, value in (("uav_velocity_mps[0]", ux), ("uav_velocity_mps[1]", uy),
                            ("leader_course_rate_radps", leader_course_rate_radps)):
            if not math.isfinite(value):
                raise ValueError(f"{name} must be finite, got {value!r}")
        g, lim = self.gains, self.limits

        # lateral: L1
        vg = max(math.hypot(ux, uy), 1.0)
        chi = math.atan2(uy, ux) if math.hypot(ux, uy) > 0.1 else 0.0
        l1 = l1_distance_m(g.l1_period_s, g.l1_damping, vg, g.l1_min_m)
        eta = l1_eta_rad(ey, l1, chi)
        a = l1_lateral_accel_mps2(eta, vg, l1, g.l1_damping)
        if g.turn_feed_forward:
            a += vg * leader_course_rate_radps
        a_max = G_MPS2 * math.tan(lim.roll_max_rad)
        a = clamp(a, -a_max, a_max)
        omega = a / vg
        psi = chi if self._heading is None else self._heading
        psi = psi + (omega - leader_course_rate_radps) * dt_s  # the setpoint is kept relative to the point
        lead = g.heading_lead_max_rad
        psi = chi + clamp(wrap_angle_rad(psi - chi), -lead, lead)  # anti-windup about the course
        psi = wrap_angle_rad(psi)
        self._heading = psi
        psi = wrap_angle_rad(psi + g.turn_lead_s * omega)

        # along track: speed PI; vertical: pitch PI
        acc_x, airspeed, sat_x = speed_pi(self._acc_x, ex, dt_s, leader_speed_mps, g.kp_x, g.ki_x, g.i_max_x_mps,
                                          lim)
        self._acc_x = acc_x
        acc_z, pitch, sat_z = pitch_pi(self._acc_z, ez, dt_s, g.kp_z, g.ki_z, g.i_max_z_rad, lim.pitch_max_rad)
        self._acc_z = acc_z

        return PursuitOutput(psi, pitch, airspeed, l1, eta, a, omega, chi, acc_x, acc_z,
                             g.ki_x * acc_x, g.ki_z * acc_z, sat_x, sat_z)

    def __repr__(self) -> str:
        return f"PursuitL1({self.gains!r}, {self.limits!r})"
