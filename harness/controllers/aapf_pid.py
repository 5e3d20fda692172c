"""``controller.type: aapf_pid``: the paper's nonlinear PID (eq. 1-18) as an outer loop.

The defaults are those of :class:`aapf_pid.Gains` (one source of truth): the paper's constant
parameters of Figure 9 with every ``delta`` 0, i.e. the plain AAPF. The escapes
(``airspeed_command``, ``x_integral_reset``, ``lateral_speed_limit_mps``,
``heading_offset_limit_deg``: :mod:`aapf_pid.escapes`, docs/equations.md section 10) default to
the paper's law and, at their defaults, are left out of the scenario's dump and hash, so a
scenario that does not name them writes the same summary.json as before they existed.
"""

from __future__ import annotations

import math
from typing import Annotated, ClassVar, Literal

from pydantic import Field, field_validator

from aapf_pid import TERM_NAMES, X_FORMS, Escapes, Gains, NonlinearPID, make_pid
from harness.controllers.base import Command, TrackingInput, output_limits
from harness.controllers.registry import ControllerConfig, ControllerSpec, RegimeTerms, Tuning, register_controller
from harness.core.base import FilterTime, NonNegFloat, OmitAtDefault, PositiveFloat

_new_command = tuple.__new__  # Command(...) without its Python-level __new__: the same tuple, one call fewer

_G = Gains()
_E = Escapes()
_ESCAPE_KEYS = ("airspeed_command", "x_integral_reset", "lateral_speed_limit_mps", "heading_offset_limit_deg",
                "wind_correction", "wind_filter_s", "pitch_reference", "flight_path_filter_s", "climb_feed_forward")
_HeadingLimitDeg = Annotated[PositiveFloat, Field(le=180)]


class AapfPidConfig(OmitAtDefault, ControllerConfig):
    """The paper's controller; gain names are those of :class:`aapf_pid.Gains`."""

    # an escape at its default is not written: the paper's scenarios keep their dump and hash
    omit_at_default: ClassVar[tuple[str, ...]] = _ESCAPE_KEYS

    type: Literal["aapf_pid"] = "aapf_pid"
    x_form: str = "printed"
    alpha: NonNegFloat = _G.alpha
    beta: NonNegFloat = _G.beta
    gamma: NonNegFloat = _G.gamma
    epsilon: NonNegFloat = _G.epsilon
    delta_ix1: NonNegFloat = _G.delta_ix1
    delta_ix2: NonNegFloat = _G.delta_ix2
    delta_iy: NonNegFloat = _G.delta_iy
    delta_iz: NonNegFloat = _G.delta_iz
    delta_dx1: NonNegFloat = _G.delta_dx1
    delta_dx2: NonNegFloat = _G.delta_dx2
    delta_dy: NonNegFloat = _G.delta_dy
    delta_dz: NonNegFloat = _G.delta_dz
    error_rate: Literal["velocity", "difference"] = "velocity"
    # escapes (docs/equations.md section 10): defaults = the paper
    airspeed_command: Literal["paper", "x_channel"] = "paper"
    x_integral_reset: Literal["never", "zone_change"] = "never"
    lateral_speed_limit_mps: PositiveFloat | None = None
    heading_offset_limit_deg: _HeadingLimitDeg | None = None
    wind_correction: Literal["none", "triangle", "crab"] = "none"
    wind_filter_s: FilterTime = _E.wind_filter_s
    pitch_reference: Literal["attitude", "flight_path"] = "attitude"
    flight_path_filter_s: FilterTime = _E.flight_path_filter_s
    climb_feed_forward: bool = False

    @field_validator("x_form")
    @classmethod
    def _x_form(cls, v: str) -> str:
        if v not in X_FORMS:
            raise ValueError(f"must be one of {', '.join(X_FORMS)}")
        return v

    def gains_dict(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in Gains.field_names()}

    def escapes(self) -> Escapes:
        """The escapes of this config (``Escapes()`` = the paper's law)."""
        limit_deg = self.heading_offset_limit_deg
        return Escapes(
            airspeed_command=self.airspeed_command,
            x_integral_reset=self.x_integral_reset,
            lateral_speed_limit_mps=self.lateral_speed_limit_mps,
            heading_offset_limit_rad=None if limit_deg is None else math.radians(limit_deg),
            wind_correction=self.wind_correction,
            wind_filter_s=self.wind_filter_s,
            pitch_reference=self.pitch_reference,
            flight_path_filter_s=self.flight_path_filter_s,
            climb_feed_forward=self.climb_feed_forward,
        )


assert set(AapfPidConfig.model_fields) == {"type", "x_form", "error_rate", *Gains.field_names(), *_ESCAPE_KEYS}
assert all(getattr(_E, k, None) == AapfPidConfig.model_fields[k].default
           for k in (*_ESCAPE_KEYS[:3], *_ESCAPE_KEYS[4:]))


class AapfPidLoop:
    """The paper's nonlinear PID (eq. 1-18) as an outer loop.

    The limits are not used by the paper's law: it feeds eq. 16-18 to the inner loops unclamped,
    and the AAPF's integrals are gated, not clamped (docs/equations.md); the autopilot clips
    them. Only the flight-path pitch escape is bounded by the pitch limit (an attitude it would
    otherwise ask beyond any aircraft's reach).
    """

    def __init__(self, config: AapfPidConfig, limits: object = None) -> None:
        # the paper's NonlinearPID itself unless an escape is set (aapf_pid.make_pid)
        self._pid = make_pid(Gains(**config.gains_dict()), config.x_form, config.escapes(),
                             output_limits(limits).pitch_max_rad)  # type: ignore[arg-type]
        self._use_rate = config.error_rate == "velocity"
        self._own = bool(getattr(self._pid, "reads_own_state", False))
        self.absolute_pitch = bool(getattr(self._pid, "absolute_pitch", False))
        self.term_names = TERM_NAMES
        # the loop's fast path (harness.controllers.base.ErrorLaw): the paper's law's positional
        # step, whose command depends on the error, its rate, the point's speed and course rate
        # alone (an escape's update does more than step)
        self.error_law = self._pid.step if self._use_rate and type(self._pid) is NonlinearPID else None

    def reset(self) -> None:
        self._pid.reset()

    def update(self, inp: TrackingInput) -> Command:
        if self._own:  # the UAV's own measurements for the wind and angle-of-attack estimates (aapf_pid.escapes)
            out = self._pid.update(
                error_m=inp.error_m,
                error_rate_mps=inp.error_rate_mps if self._use_rate else None,
                leader_speed_mps=inp.leader_speed_mps,
                leader_course_rate_radps=inp.leader_course_rate_radps,
                dt_s=inp.dt_s,
                ground_velocity_mps=inp.uav_velocity_mps,  # type: ignore[call-arg]
                airspeed_mps=inp.airspeed_mps,
                heading_rel_rad=inp.uav_heading_rel_rad,
                pitch_attitude_rad=inp.uav_pitch_rad,
                # the point's climb rate: the error's rate plus the UAV's own (both up)
                leader_climb_rate_mps=inp.error_rate_mps[2] + inp.uav_velocity_mps[2] if inp.error_rate_mps else 0.0,
            )
            return _new_command(Command, (out.heading_offset_rad, out.pitch_rad, out.airspeed_mps, out[0] + out[1:]))
        out = self._pid.update(
            error_m=inp.error_m,
            error_rate_mps=inp.error_rate_mps if self._use_rate else None,
            leader_speed_mps=inp.leader_speed_mps,
            leader_course_rate_radps=inp.leader_course_rate_radps,
            dt_s=inp.dt_s,
        )
        # The terms in TERM_NAMES order without building the dict of out.terms() (a third of
        # the adapter's cost), and without converting every value to float (another quarter):
        # the two flags stay bools, which the loop's log packs as 1.0/0.0, the bits float() gives.
        return _new_command(Command, (out.heading_offset_rad, out.pitch_rad, out.airspeed_mps, out[0] + out[1:]))


# aapf-tune's search (tools/make_tunes.py): every gain on a log scale, one tune per reading of
# the x numerator, each started from its hand-tuned set (scenarios/tuned_combined*.yaml, docs/tuning.md).
_RANGES = {
    "alpha": (0.1, 30), "beta": (0.03, 30), "gamma": (0.01, 10), "epsilon": (0.003, 10),
    "delta_ix1": (0.0003, 3), "delta_ix2": (0.0003, 3), "delta_iy": (0.0003, 3), "delta_iz": (0.0003, 3),
    "delta_dx1": (0.03, 100), "delta_dx2": (0.03, 100), "delta_dy": (0.03, 100), "delta_dz": (0.03, 100),
}
_HAND = {
    "printed": dict(alpha=2.592, beta=3.2, gamma=0.3617, epsilon=0.01954, delta_ix1=0.009692, delta_ix2=0.01307,
                    delta_iy=0.008849, delta_iz=0.6179, delta_dx1=3.294, delta_dx2=61.47, delta_dy=2.341,
                    delta_dz=5.253),
    "normalized": dict(alpha=2.089, beta=0.1936, gamma=0.2171, epsilon=2.513, delta_ix1=0.3834, delta_ix2=0.002648,
                       delta_iy=0.1284, delta_iz=0.00387, delta_dx1=0.5158, delta_dx2=0.3114, delta_dy=1.998,
                       delta_dz=2.905),
}
TUNINGS = tuple(Tuning(name=f"aapf_pid_{form}", label=f"AAPF-PID {form}", fixed={"x_form": form},
                       ranges={k: (lo, hi, "log") for k, (lo, hi) in _RANGES.items()}, start=_HAND[form])
                for form in ("printed", "normalized"))

SPEC = register_controller(ControllerSpec(
    type="aapf_pid", config=AapfPidConfig, build=AapfPidLoop,
    summary="the paper's AAPF nonlinear PID (eq. 1-18), unclamped", tunings=TUNINGS,
    # the units with r, e in m and the accumulators in m s (docs/outer_loop_scaling.md): beta,
    # gamma [1/(m s)], epsilon [s], delta_ix1 [1/(m^3 s)], delta_ix2 [1/(m^2 s^2)], delta_iy,
    # delta_iz [1/s^2], delta_dx1 [s/m^3]; alpha [1/m^2] and the other deltas hold no second
    time_powers=dict(beta=-1, gamma=-1, epsilon=1, delta_ix1=-1, delta_ix2=-2, delta_iy=-2, delta_iz=-2,
                     delta_dx1=1),
    # V_x, V_y after the turn rotation (eq. 3), the vector eq. 16 and 18 read; the x integral is
    # the accumulator A_x of r = -e_x, which the sign gate (eq. 8) reads and never resets
    regime_terms=RegimeTerms(velocity_x="term_vel_x", velocity_y="term_vel_y", x_integral="term_acc_x")))
