"""``wind: [{type: shear, speed_mps: 5, height_m: 150, from_deg: 270}]``: a wind that grows with
height by the power law of the atmospheric boundary layer, ``V(h) = V_ref (h / h_ref)^p``
(p = 1/7 over open ground), ``h`` the altitude above mean sea level; none at or below it.

It reads the aircraft's height, so it changes whenever the aircraft climbs or sinks: it is
never steady, and a run with it asks the model every step.
"""

from __future__ import annotations

import math
from typing import Annotated, ClassVar, Literal

from pydantic import Field

from harness.core.base import Number
from harness.wind.base import CALM, Wind, WindState, from_compass
from harness.wind.registry import CourseAt, Route, WindConfig, WindSpec, register_wind
from harness.wind.steady import Compass, WindSpeed


class ShearConfig(WindConfig):
    type: Literal["shear"] = "shear"
    speed_mps: WindSpeed  # at height_m
    height_m: Annotated[float, Number, Field(gt=0, le=1e4, allow_inf_nan=False)] = 150.0
    exponent: Annotated[float, Number, Field(ge=0, le=1, allow_inf_nan=False)] = 1.0 / 7.0
    from_deg: Compass = 0.0

    flyable_fields: ClassVar[tuple[str, str]] = ("speed_mps", "speed_mps")

    def held_wind_ned(self, t_s: float, route: Route) -> Wind:
        """At the point's height: the aircraft holds that height, so it meets the wind there."""
        return Shear(from_compass(self.speed_mps, self.from_deg), self.height_m, self.exponent).at_height(
            route.height_at_s(t_s))


class Shear:
    steady_until_s = -math.inf

    def __init__(self, wind_at_ref_ned_mps: Wind, height_m: float, exponent: float) -> None:
        self._n, self._e, _ = wind_at_ref_ned_mps
        self._height_m, self._exponent = height_m, exponent

    def advance(self, state: WindState) -> Wind:
        return self.at_height(-state.pos_ned_m[2])

    def at_height(self, h: float) -> Wind:
        if not h > 0.0:
            return CALM
        k = (h / self._height_m) ** self._exponent
        return (self._n * k, self._e * k, 0.0)


def _build(config: ShearConfig, course_at_s: CourseAt) -> Shear:
    return Shear(from_compass(config.speed_mps, config.from_deg), config.height_m, config.exponent)


register_wind(WindSpec(type="shear", config=ShearConfig, build=_build,
                       summary="wind growing with height by the boundary layer's power law"))
