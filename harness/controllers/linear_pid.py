"""``controller.type: linear_pid``: a linear PID per axis (:mod:`baselines.linear_pid`)."""

from __future__ import annotations

import math
from typing import Annotated, ClassVar, Literal

from pydantic import Field

from aapf_pid.air_data import FLIGHT_PATH_FILTER_S, WIND_FILTER_S, AirData
from baselines import LINEAR_PID_TERM_NAMES, LinearPID, LinearPidGains
from harness.controllers.base import BaselineLoop, Command, TrackingInput
from harness.controllers.registry import ControllerConfig, ControllerSpec, RegimeTerms, Tuning, register_controller
from harness.core.base import FilterTime, NonNegFloat, Number, OmitAtDefault, PositiveFloat

AngleDeg = Annotated[float, Number, Field(ge=1e-6, le=90, allow_inf_nan=False)]  # in radians still > 0
_LP = LinearPidGains()


class LinearPidConfig(OmitAtDefault, ControllerConfig):
    """Keys as :class:`baselines.LinearPidGains` (its defaults), the heading limit in degrees."""

    type: Literal["linear_pid"]
    kp_x: NonNegFloat = _LP.kp_x
    ki_x: NonNegFloat = _LP.ki_x
    kd_x: NonNegFloat = _LP.kd_x
    kp_y: NonNegFloat = _LP.kp_y
    ki_y: NonNegFloat = _LP.ki_y
    kd_y: NonNegFloat = _LP.kd_y
    kp_z: NonNegFloat = _LP.kp_z
    ki_z: NonNegFloat = _LP.ki_z
    kd_z: NonNegFloat = _LP.kd_z
    i_max_x_mps: PositiveFloat = _LP.i_max_x_mps
    i_max_y_mps: PositiveFloat = _LP.i_max_y_mps
    i_max_z_mps: PositiveFloat = _LP.i_max_z_mps
    heading_offset_max_deg: AngleDeg = round(math.degrees(_LP.heading_offset_max_rad), 9)
    error_rate: Literal["velocity", "difference"] = "velocity"
    # the AAPF-PID's wind correction and flight-path pitch (aapf_pid.escapes, docs/equations.md
    # section 10) on this law's output, so that the two laws can be compared with the same air data
    wind_correction: Literal["none", "triangle", "crab"] = "none"
    wind_filter_s: FilterTime = WIND_FILTER_S
    pitch_reference: Literal["attitude", "flight_path"] = "attitude"
    flight_path_filter_s: FilterTime = FLIGHT_PATH_FILTER_S
    # at their defaults the air-data keys are not written: earlier scenarios keep their dump and hash
    omit_at_default: ClassVar[tuple[str, ...]] = ("wind_correction", "wind_filter_s", "pitch_reference",
                                                  "flight_path_filter_s")

    def gains(self) -> LinearPidGains:
        d = self.model_dump(exclude={"type", "error_rate", "heading_offset_max_deg", *self.omit_at_default})
        return LinearPidGains(**d, heading_offset_max_rad=math.radians(self.heading_offset_max_deg))



class LinearPidLoop(BaselineLoop):
    """:class:`baselines.LinearPID` as an outer loop."""

    _law_class = LinearPID
    term_names = LINEAR_PID_TERM_NAMES

    def __init__(self, config: LinearPidConfig, limits: object = None) -> None:
        super().__init__(config, limits)  # type: ignore[arg-type]
        self._use_rate = config.error_rate == "velocity"
        self._air = AirData(config.wind_correction, config.wind_filter_s, config.pitch_reference,
                            config.flight_path_filter_s, self._law.limits.pitch_max_rad)
        self.absolute_pitch = self._air.absolute_pitch  # the pitch setpoint is then the attitude itself

    def reset(self) -> None:
        super().reset()
        self._air.reset()

    def update(self, inp: TrackingInput) -> Command:
        air = self._air
        saved_z = self._law.accumulators_ms[2] if air.alpha is not None else 0.0
        out = self._law.update(inp.error_m, inp.error_rate_mps if self._use_rate else None,
                               leader_speed_mps=inp.leader_speed_mps, dt_s=inp.dt_s)
        if not air.active:
            return self._command(out)
        heading, pitch, airspeed = air.apply(out[0], out[1], out[2], inp.uav_velocity_mps, inp.airspeed_mps,
                                             inp.uav_heading_rel_rad, inp.uav_pitch_rad,
                                             inp.leader_course_rate_radps, inp.dt_s)
        ez = inp.error_m[2]
        if air.pitch_saturation and (air.pitch_saturation > 0) == (ez > 0.0) and ez != 0.0:
            self._law.keep_accumulator_z(saved_z)  # the bound holds the setpoint: no wind-up against it
        return Command(heading, pitch, airspeed, tuple(float(v) for v in out[3:]))


# aapf-tune's search (tools/make_tunes.py): the nine gains on a log scale from the stated defaults.
_RANGES = {f"kp_{a}": (0.1, 6) for a in "xyz"} | {f"ki_{a}": (0.01, 3) for a in "xyz"} | {
    f"kd_{a}": (0.1, 20) for a in "xyz"}
TUNING = Tuning(name="linear_pid", ranges={k: (lo, hi, "log") for k, (lo, hi) in _RANGES.items()},
                start=dict(kp_x=2, ki_x=0.5, kd_x=4, kp_y=2, ki_y=0.5, kd_y=1, kp_z=2, ki_z=0.5, kd_z=1))

SPEC = register_controller(ControllerSpec(
    type="linear_pid", config=LinearPidConfig, build=LinearPidLoop,
    summary="a linear PID per axis with clamped integrators", tunings=(TUNING,),
    # kp [1/s], ki [1/s^2], kd [-]; the integral bounds cover the wind, which no time scale changes
    time_powers={**{f"kp_{a}": -1 for a in "xyz"}, **{f"ki_{a}": -2 for a in "xyz"}},
    # its velocity command before the clamps, and the accumulator of e_x (bounded by i_max_x / ki_x)
    regime_terms=RegimeTerms(velocity_x="term_v_x_mps", velocity_y="term_v_y_mps", x_integral="term_acc_x")))
