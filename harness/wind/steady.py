"""``wind: [{type: steady, speed_mps: 3, from_deg: 270}]``: a constant wind, all the flight."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field

from harness.core.base import Number
from harness.wind.base import Wind, WindState, from_compass
from harness.wind.registry import CourseAt, Route, WindConfig, WindSpec, register_wind

WindSpeed = Annotated[float, Number, Field(ge=0, le=50, allow_inf_nan=False)]  # m/s
Compass = Annotated[float, Number, Field(ge=-360, le=360, allow_inf_nan=False)]  # deg, where it blows from
Vertical = Annotated[float, Number, Field(ge=-20, le=20, allow_inf_nan=False)]  # m/s, positive down


class SteadyConfig(WindConfig):
    type: Literal["steady"] = "steady"
    speed_mps: WindSpeed
    from_deg: Compass = 0.0
    down_mps: Vertical = 0.0

    def held_wind_ned(self, t_s: float, route: Route) -> Wind:
        return from_compass(self.speed_mps, self.from_deg, self.down_mps)


class Steady:
    """The same wind from the first step: steady for ever once asked."""

    def __init__(self, wind_ned_mps: Wind) -> None:
        self._wind = wind_ned_mps
        self.steady_until_s = -math.inf  # until the first call, which the loop must make

    def advance(self, state: WindState) -> Wind:
        self.steady_until_s = math.inf
        return self._wind


def _build(config: SteadyConfig, course_at_s: CourseAt) -> Steady:
    return Steady(from_compass(config.speed_mps, config.from_deg, config.down_mps))


register_wind(WindSpec(type="steady", config=SteadyConfig, build=_build,
                       summary="a constant wind from a compass direction"))
