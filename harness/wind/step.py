"""``wind: [{type: step, speed_mps: 4, from_deg: 90, start_s: 30}]``: calm, then a constant
wind from ``start_s`` on (until ``end_s``, if given): the sharpest change a model can make."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from harness.core.base import FieldError, Number
from harness.wind.base import CALM, Wind, WindState, from_compass
from harness.wind.registry import CourseAt, Route, WindConfig, WindSpec, register_wind
from harness.wind.steady import Compass, Vertical, WindSpeed

_Time = Annotated[float, Number, Field(ge=0, le=86400.0, allow_inf_nan=False)]  # s


class StepConfig(WindConfig):
    type: Literal["step"] = "step"
    speed_mps: WindSpeed
    from_deg: Compass = 0.0
    down_mps: Vertical = 0.0
    start_s: _Time
    end_s: _Time | None = None

    @model_validator(mode="after")
    def _order(self) -> Any:
        if self.end_s is not None and self.end_s <= self.start_s:
            raise FieldError("end_s", self.end_s, f"must come after start_s ({self.start_s:g})")
        return self

    def event_times_s(self) -> tuple[float, ...]:
        return (self.start_s,) if self.end_s is None else (self.start_s, self.end_s)

    def held_wind_ned(self, t_s: float, route: Route) -> Wind:
        t = t_s + 1e-12  # the loop's tolerance on event times
        if t < self.start_s or (self.end_s is not None and t >= self.end_s):
            return CALM
        return from_compass(self.speed_mps, self.from_deg, self.down_mps)


class Step:
    """Calm before ``start_s``, the wind from then, calm again from ``end_s``; steady between."""

    def __init__(self, wind_ned_mps: Wind, start_s: float, end_s: float | None) -> None:
        self._wind, self._start_s, self._end_s = wind_ned_mps, start_s, end_s
        self.steady_until_s = -math.inf

    def advance(self, state: WindState) -> Wind:
        t = state.time_s + 1e-12  # the loop's tolerance on event times
        if t < self._start_s:
            self.steady_until_s = self._start_s
            return CALM
        if self._end_s is None or t < self._end_s:
            self.steady_until_s = math.inf if self._end_s is None else self._end_s
            return self._wind
        self.steady_until_s = math.inf
        return CALM


def _build(config: StepConfig, course_at_s: CourseAt) -> Step:
    return Step(from_compass(config.speed_mps, config.from_deg, config.down_mps), config.start_s, config.end_s)


register_wind(WindSpec(type="step", config=StepConfig, build=_build,
                       summary="calm, then a constant wind from start_s (to end_s)"))
