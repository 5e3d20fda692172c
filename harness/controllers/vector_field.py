"""``controller.type: vector_field``: the straight-line vector-field path follower of Nelson,
Barber, McLain & Beard ("Vector field path following for miniature air vehicles", IEEE Trans.
Robotics 23(3), 2007; Beard & McLain, *Small Unmanned Aircraft*, ch. 10), with a speed PI
along track and a pitch PI vertically; angles in degrees in the configuration.

The path is the line through the tracked point along its course. The error ``e`` is point
minus UAV in the point's axes (x ahead, y right, z up), so the UAV's cross-track position is
``-e_y``. Lateral, the heading offset from the point's course:

    chi_vf = chi_inf (2/pi) atan(k_path e_y)        (the UAV left of the path turns right)
    chi    = clamp(chi_vf + ki_y A_y + turn_lead_s psi_L_dot,  +-heading_offset_max)

``chi_vf`` is Nelson's field (their ``chi_q - chi_inf 2/pi atan(k e_py)``, with ``e_py = -e_y``
and the course taken relative to the path's). It tends to ``+-chi_inf`` far from the path and
is zero on it. ``A_y`` is the cross-track integral (``|ki_y A_y| <= i_max_y``, not advanced in a
step where the offset is clamped and ``e_y`` pushes further into the clamp). A steady
crosswind needs a crab angle between heading and course, and the integral holds it: the
field alone leaves a steady ``e_y`` (the crab's ``tan`` over ``chi_inf 2/pi k_path``). The
feed-forward adds the point's course rate times ``turn_lead_s``, the lag of the heading hold,
so the setpoint in a turn leads instead of trailing (docs/baselines.md gives the measurements).

Along track, airspeed ``clamp(V_L + kp_x e_x + ki_x A_x, V_min, V_max)``; vertically
``pitch = clamp(kp_z e_z + ki_z A_z, +-pitch_max)``; each with its integral's contribution
bounded and conditional integration (as :mod:`baselines.pursuit`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Literal, NamedTuple

from pydantic import Field

from baselines import OutputLimits
from baselines._common import (
    bounded_integral,
    check_inputs,
    clamp,
    pitch_pi,
    speed_pi,
    validate_fields,
    wrap_angle_rad,
)
from harness.controllers.base import BaselineLoop, Command, TrackingInput
from harness.controllers.registry import ControllerConfig, ControllerSpec, RegimeTerms, Tuning, register_controller
from harness.core.base import NonNegFloat, Number, PositiveFloat

__all__ = ["VECTOR_FIELD_TERM_NAMES", "VectorField", "VectorFieldConfig", "VectorFieldGains", "VectorFieldLoop",
           "VectorFieldOutput", "field_course_rad"]

_TWO_OVER_PI = 2.0 / math.pi


@dataclass(frozen=True, slots=True, kw_only=True)
class VectorFieldGains:
    """Gains of the vector-field follower; floats finite and >= 0, the marked ones > 0.

    - ``chi_inf_rad`` (> 0, < pi/2): the approach angle to the path far from it (Nelson's
      ``chi_inf``); 60 deg, Beard & McLain's choice.
    - ``k_path_per_m`` (> 0) [1/m]: how fast the field turns onto the path; near it the
      field is the gain ``chi_inf (2/pi) k_path`` [rad/m], which at 15 m/s closes the cross
      track with a time constant ``1 / (V chi_inf (2/pi) k_path)``.
    - ``ki_y_radpms`` [rad/(m s)], ``i_max_y_rad`` (> 0): the cross-track integral and the
      bound of its contribution (30 deg holds the 19.5 deg crab of a 5 m/s crosswind at 15 m/s).
    - ``heading_offset_max_rad`` (> 0, <= pi/2): clamp of the heading offset.
    - ``turn_lead_s`` [s]: the point's course rate times this is added to the offset.
    - ``kp_x`` [1/s], ``ki_x`` [1/s^2], ``i_max_x_mps`` (> 0): the speed PI on ``e_x``.
    - ``kp_z`` [rad/m], ``ki_z`` [rad/(m s)], ``i_max_z_rad`` (> 0): the pitch PI on ``e_z``.
    """

    chi_inf_rad: float = math.radians(60.0)
    k_path_per_m: float = 0.08
    ki_y_radpms: float = 0.0
    i_max_y_rad: float = math.radians(30.0)
    heading_offset_max_rad: float = math.radians(90.0)
    turn_lead_s: float = 1.0
    kp_x: float = 0.5
    ki_x: float = 0.1
    i_max_x_mps: float = 8.0
    kp_z: float = 0.06
    ki_z: float = 0.01
    i_max_z_rad: float = math.radians(10.0)
    crab_correction: bool = True

    def __post_init__(self) -> None:
        validate_fields(self, positive=("chi_inf_rad", "k_path_per_m", "i_max_y_rad", "heading_offset_max_rad",
                                        "i_max_x_mps", "i_max_z_rad"), flags=("crab_correction",))
        if not self.chi_inf_rad < math.pi / 2:
            raise ValueError(f"VectorFieldGains.chi_inf_rad must be < pi/2, got {self.chi_inf_rad!r}")
        if self.heading_offset_max_rad > math.pi / 2:
            raise ValueError(
                f"VectorFieldGains.heading_offset_max_rad must be <= pi/2, got {self.heading_offset_max_rad!r}")


def field_course_rad(cross_track_error_m: float, chi_inf_rad: float, k_path_per_m: float) -> float:
    """Nelson's straight-line field [rad]: ``chi_inf (2/pi) atan(k_path e_y)``, the course
    offset from the path's for an error ``e_y`` [m] (point minus UAV, positive right)."""
    return chi_inf_rad * _TWO_OVER_PI * math.atan(k_path_per_m * cross_track_error_m)


class VectorFieldOutput(NamedTuple):
    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    field_rad: float  # chi_vf
    feed_forward_rad: float  # turn_lead_s * the point's course rate
    acc_x: float  # accumulators [m s]
    acc_y: float
    acc_z: float
    i_x_mps: float
    i_y_rad: float
    i_z_rad: float
    sat_x: bool
    sat_y: bool
    sat_z: bool


VECTOR_FIELD_TERM_NAMES = tuple("term_" + n for n in VectorFieldOutput._fields[3:])


class VectorField:
    """Stateful vector-field follower: the cross-track, speed and height integrators."""

    __slots__ = ("gains", "limits", "_acc_x", "_acc_y", "_acc_z")

    def __init__(self, gains: VectorFieldGains | None = None, limits: OutputLimits | None = None) -> None:
        self.gains = VectorFieldGains() if gains is None else gains
        self.limits = OutputLimits() if limits is None else limits
        if not isinstance(self.gains, VectorFieldGains):
            raise TypeError(f"gains must be a VectorFieldGains, got {type(self.gains).__name__}")
        self.reset()

    def reset(self) -> None:
        self._acc_x = 0.0
        self._acc_y = 0.0
        self._acc_z = 0.0

    def update(self, error_m, *, leader_speed_mps: float, leader_course_rate_radps: float = 0.0,
               crab_rad: float = 0.0, dt_s: float) -> VectorFieldOutput:
        """One step: ``error_m`` [m] in the point's axes, the point's speed [m/s] and course
        rate [rad/s], the UAV's heading minus its ground course ``crab_rad`` [rad] (added to
        the offset with ``crab_correction``), the step ``dt_s`` [s]."""
        ex, ey, ez = (float(v) for v in error_m)
        check_inputs((ex, ey, ez), (0.0, 0.0, 0.0), leader_speed_mps, dt_s)
        for name, value in (("leader_course_rate_radps", leader_course_rate_radps), ("crab_rad", crab_rad)):
            if not math.isfinite(value):
                raise ValueError(f"{name} must be finite, got {value!r}")
        g, lim = self.gains, self.limits

        # lateral: the field, the cross-track integral, the turn feed-forward
        chi_vf = field_course_rad(ey, g.chi_inf_rad, g.k_path_per_m)
        ff = g.turn_lead_s * leader_course_rate_radps
        if g.crab_correction:
            ff += crab_rad
        cap = g.heading_offset_max_rad
        acc_y = bounded_integral(self._acc_y, ey, dt_s, g.ki_y_radpms, g.i_max_y_rad)
        chi = chi_vf + g.ki_y_radpms * acc_y + ff
        if abs(chi) > cap and (chi > 0.0) == (ey > 0.0) and ey != 0.0:
            acc_y = self._acc_y
            chi = chi_vf + g.ki_y_radpms * acc_y + ff
        sat_y = abs(chi) > cap
        heading = clamp(chi, -cap, cap)
        self._acc_y = acc_y

        # along track: speed PI; vertical: pitch PI (the pursuit's, baselines._common)
        acc_x, airspeed, sat_x = speed_pi(self._acc_x, ex, dt_s, leader_speed_mps, g.kp_x, g.ki_x, g.i_max_x_mps,
                                          lim)
        self._acc_x = acc_x
        acc_z, pitch, sat_z = pitch_pi(self._acc_z, ez, dt_s, g.kp_z, g.ki_z, g.i_max_z_rad, lim.pitch_max_rad)
        self._acc_z = acc_z

        return VectorFieldOutput(heading, pitch, airspeed, chi_vf, ff, acc_x, acc_y, acc_z, g.ki_x * acc_x,
                                 g.ki_y_radpms * acc_y, g.ki_z * acc_z, sat_x, sat_y, sat_z)

    def __repr__(self) -> str:
        return f"VectorField({self.gains!r}, {self.limits!r})"


# --- configuration and loop ---------------------------------------------------------------------

AngleDeg = Annotated[float, Number, Field(ge=1e-6, le=90, allow_inf_nan=False)]  # in radians still > 0
ApproachDeg = Annotated[float, Number, Field(ge=1e-6, lt=90, allow_inf_nan=False)]
_VF = VectorFieldGains()
_ANGLES = ("chi_inf", "i_max_y", "heading_offset_max", "i_max_z")


def _deg(rad: float) -> float:
    return round(math.degrees(rad), 9)


class VectorFieldConfig(ControllerConfig):
    type: Literal["vector_field"]
    chi_inf_deg: ApproachDeg = _deg(_VF.chi_inf_rad)
    k_path_per_m: PositiveFloat = _VF.k_path_per_m
    ki_y_radpms: NonNegFloat = _VF.ki_y_radpms
    i_max_y_deg: AngleDeg = _deg(_VF.i_max_y_rad)
    heading_offset_max_deg: AngleDeg = _deg(_VF.heading_offset_max_rad)
    turn_lead_s: NonNegFloat = _VF.turn_lead_s
    kp_x: NonNegFloat = _VF.kp_x
    ki_x: NonNegFloat = _VF.ki_x
    i_max_x_mps: PositiveFloat = _VF.i_max_x_mps
    kp_z: NonNegFloat = _VF.kp_z
    ki_z: NonNegFloat = _VF.ki_z
    i_max_z_deg: AngleDeg = _deg(_VF.i_max_z_rad)
    crab_correction: bool = _VF.crab_correction

    def gains(self) -> VectorFieldGains:
        d = self.model_dump(exclude={"type", *(f"{a}_deg" for a in _ANGLES)})
        d.update({f"{a}_rad": math.radians(getattr(self, f"{a}_deg")) for a in _ANGLES})
        return VectorFieldGains(**d)


class VectorFieldLoop(BaselineLoop):
    """:class:`VectorField` as an outer loop."""

    _law_class = VectorField
    term_names = VECTOR_FIELD_TERM_NAMES

    def update(self, inp: TrackingInput) -> Command:
        ux, uy, _ = inp.uav_velocity_mps
        crab = wrap_angle_rad(inp.uav_heading_rel_rad - math.atan2(uy, ux)) if math.hypot(ux, uy) > 1.0 else 0.0
        return self._command(self._law.update(
            inp.error_m, leader_speed_mps=inp.leader_speed_mps,
            leader_course_rate_radps=inp.leader_course_rate_radps, crab_rad=crab, dt_s=inp.dt_s))


# aapf-tune's search (tools/make_tunes.py): from the stated defaults.
_RANGES = {"chi_inf_deg": (20, 85, "linear"), "k_path_per_m": (0.01, 0.5, "log"), "ki_y_radpms": (0.0, 0.02, "linear"),
           "turn_lead_s": (0.05, 4, "log"), "kp_x": (0.05, 3, "log"), "ki_x": (0.005, 1, "log"),
           "kp_z": (0.005, 0.5, "log"), "ki_z": (0.0005, 0.2, "log")}
TUNING = Tuning(name="vector_field", ranges=_RANGES,
                start=dict(chi_inf_deg=60, k_path_per_m=_VF.k_path_per_m, ki_y_radpms=_VF.ki_y_radpms,
                           turn_lead_s=_VF.turn_lead_s, kp_x=0.5, ki_x=0.1, kp_z=0.06, ki_z=0.01))

SPEC = register_controller(ControllerSpec(
    type="vector_field", config=VectorFieldConfig, build=VectorFieldLoop,
    summary="straight-line vector-field path following (Nelson et al. 2007) with speed and pitch PI loops",
    tunings=(TUNING,),
    regime_terms=RegimeTerms(x_integral="term_acc_x")))  # steers by a course field, not a velocity vector
