"""What a wind model is given and what it returns: the one seam between the environment and
the per-update pipeline (harness/sim/pipeline.py), so a new model never touches the loop.

Each simulation step the pipeline hands every model one :class:`WindState` and writes the
sum of their answers (the air-mass velocity in NED, m/s) into the flight model. A model that
knows its value cannot change before some time says so through ``steady_until_s``: while
every model is steady the loop advances the aircraft without calling any of them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

Wind = tuple[float, float, float]
CALM: Wind = (0.0, 0.0, 0.0)


@dataclass(frozen=True, slots=True)
class WindState:
    """The step a model is asked about: it starts at ``time_s`` and lasts ``dt_s``; the
    aircraft's position (NED in the harness's local frame, m; ``-pos_ned_m[2]`` is the altitude
    above mean sea level, as the scenario's ``alt_m``) and airspeed are those read at the controller update the step
    belongs to."""

    time_s: float
    dt_s: float
    pos_ned_m: tuple[float, float, float]
    airspeed_mps: float


class WindModel(Protocol):
    """``advance(state)``: the wind (NED, m/s) to apply during that step; called once per step
    in time order, except while ``state.time_s + 1e-12 < steady_until_s`` (then the model's
    last value holds and the call may be skipped; ``-inf``: no promise)."""

    @property
    def steady_until_s(self) -> float: ...

    def advance(self, state: WindState) -> Wind: ...


class Calm:
    """No wind, for ever."""

    steady_until_s = math.inf

    def advance(self, state: WindState) -> Wind:
        return CALM


class WindSum:
    """Several models blowing at once: their winds added in the scenario's order; steady
    until the first of them may change."""

    def __init__(self, models: Sequence[WindModel]) -> None:
        self._models = tuple(models)

    @property
    def steady_until_s(self) -> float:
        return min(m.steady_until_s for m in self._models)

    def advance(self, state: WindState) -> Wind:
        n = e = d = 0.0
        for m in self._models:
            wn, we, wd = m.advance(state)
            n += wn
            e += we
            d += wd
        return (n, e, d)


def combined(models: Sequence[WindModel]) -> WindModel:
    """The one model the loop calls: calm, the single model itself, or their sum."""
    if not models:
        return Calm()
    if len(models) == 1:
        return models[0]
    return WindSum(models)


def from_compass(speed_mps: float, from_deg: float, down_mps: float = 0.0) -> Wind:
    """The air's velocity (NED) for a wind of ``speed_mps`` blowing from ``from_deg`` (compass,
    as a weather report gives it: 270 is a west wind, which moves the air east)."""
    to_rad = math.radians(from_deg + 180.0)
    return (speed_mps * math.cos(to_rad), speed_mps * math.sin(to_rad), down_mps)
