"""``wind: [{type: one_minus_cosine, ...}]`` and the scenario's ``gusts:`` list: MIL-F-8785C
discrete gusts of 1-cosine shape, with reversal (paper, Section 5).

The standard shapes the gust by the distance ``d`` flown into it,
``v(d) = Vm/2 * (1 - cos(pi d / dm))`` for ``0 <= d <= dm`` and ``Vm`` beyond. A reversal
"by about 180 deg" is a 1-cosine change from ``+Vm`` to ``-Vm`` over the same length,
``v = Vm * cos(pi d' / dm)``. The distance is the air distance the aircraft has flown since
the gust (or the reversal) began, so the ramp time follows from the airspeed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Literal, Protocol

from pydantic import Field, model_validator

from harness.core.base import FieldError, FiniteFloat, Number
from harness.wind.base import CALM, Wind, WindState
from harness.wind.registry import CourseAt, Route, WindConfig, WindSpec, register_wind

GUST_DIRECTIONS = (
    "lateral_from_left",
    "lateral_from_right",
    "tailwind",
    "headwind",
    "updraft",
    "downdraft",
)


class GustParameters(Protocol):
    """What a gust is given: a ``gusts:`` entry (harness.config.scenario.Gust) or a ``wind:``
    entry of this type."""

    direction: str | None
    direction_ned: tuple[float, float, float] | None
    amplitude_mps: float
    length_m: float
    start_s: float
    reverse_s: float | None


def one_minus_cosine(distance_m: float, amplitude_mps: float, length_m: float) -> float:
    """MIL-F-8785C 1-cosine discrete gust velocity (m/s) at ``distance_m`` into it."""
    if distance_m <= 0.0:
        return 0.0
    if distance_m >= length_m:
        return amplitude_mps
    return 0.5 * amplitude_mps * (1.0 - math.cos(math.pi * distance_m / length_m))


def reversal(distance_m: float, amplitude_mps: float, length_m: float) -> float:
    """1-cosine transition from ``+Vm`` to ``-Vm`` at ``distance_m`` into the reversal."""
    if distance_m <= 0.0:
        return amplitude_mps
    if distance_m >= length_m:
        return -amplitude_mps
    return amplitude_mps * math.cos(math.pi * distance_m / length_m)


@dataclass(slots=True)
class _GustState:
    unit_ned: tuple[float, float, float] | None  # frozen when the gust starts
    amplitude_mps: float
    length_m: float
    start_s: float
    reverse_s: float | None
    direction: str | None
    direction_ned: tuple[float, float, float] | None
    distance_m: float = 0.0  # air distance flown since the current phase began
    phase: int = 0  # 0 before, 1 rising, 2 reversing


class GustField:
    """The sum of several discrete gusts, advanced with the aircraft's airspeed.

    Call :meth:`advance` once per simulation step (its :class:`WindState`: the time at the
    start of the step, the step and the current airspeed; the position is not used); it
    returns the gust velocity NED (m/s) to apply during that step. Deterministic: it depends
    only on its inputs.

    Most of a run every gust is in a constant phase (not started yet, fully risen, fully
    reversed): then the value cannot change before the next start or reversal time,
    :attr:`steady_until_s`, and :meth:`advance` returns the last value (the same tuple)
    without computing it. A caller may skip the calls entirely while
    ``time_s + 1e-12 < steady_until_s``: the air distance flown does not matter in a
    constant phase.
    """

    def __init__(self, gusts: Sequence[GustParameters], course_at_s: Callable[[float], float]) -> None:
        self._gusts = [
            _GustState(None, g.amplitude_mps, g.length_m, g.start_s, g.reverse_s, g.direction,
                       g.direction_ned)  # a validated 3-tuple (or None)
            for g in gusts
        ]
        self._course_at_s = course_at_s
        self.active = bool(self._gusts)
        self._steady_until_s = -math.inf if self._gusts else math.inf  # -inf: nothing computed yet
        self._steady: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def steady_until_s(self) -> float:
        """Calls with ``time_s + 1e-12`` below this return the last value (-inf: unknown)."""
        return self._steady_until_s

    def advance(self, state: WindState) -> Wind:
        time_s = state.time_s
        step_m = max(state.airspeed_mps, 0.0) * state.dt_s
        if time_s + 1e-12 < self._steady_until_s and 0.0 <= step_m < math.inf:
            return self._steady
        n = e = d = 0.0
        # steady: every gust returned its constant value, and will until the next event
        steady = 0.0 <= step_m < math.inf
        until = math.inf
        for g in self._gusts:
            if time_s + 1e-12 < g.start_s:
                if g.start_s < until:
                    until = g.start_s
                continue
            if g.phase == 0:
                g.phase = 1
                g.distance_m = 0.0
                g.unit_ned = gust_unit_vector_ned(g.direction, g.direction_ned, self._course_at_s(g.start_s))
            elif g.phase == 1 and g.reverse_s is not None and time_s + 1e-12 >= g.reverse_s:
                g.phase = 2
                g.distance_m = 0.0
            if g.phase == 1:
                v = one_minus_cosine(g.distance_m, g.amplitude_mps, g.length_m)
                if g.reverse_s is not None and g.reverse_s < until:
                    until = g.reverse_s
            else:
                v = reversal(g.distance_m, g.amplitude_mps, g.length_m)
            # constant from here on: both shapes return +-Vm once 0 < distance >= length
            steady = steady and 0.0 < g.distance_m >= g.length_m
            g.distance_m += step_m
            u = g.unit_ned
            assert u is not None  # frozen when the gust started (phase >= 1)
            n += v * u[0]
            e += v * u[1]
            d += v * u[2]
        out = (n, e, d)
        if steady:
            self._steady, self._steady_until_s = out, until
        else:
            self._steady_until_s = -math.inf
        return out


def gust_unit_vector_ned(
    direction: str | None, direction_ned: Sequence[float] | None, course_rad: float
) -> tuple[float, float, float]:
    """Unit vector of the air-mass motion in NED for a gust named relative to a course.

    ``lateral_from_left`` blows from the left of the path towards its right; ``tailwind``
    blows along the course; ``updraft`` moves the air up (negative down component).
    """
    if direction_ned is not None:
        n, e, d = direction_ned
        squares = n * n + e * e + d * d
        if not 1e-300 < squares < math.inf:  # the squares overflow or underflow: scale first
            big = max(abs(n), abs(e), abs(d))
            if not 0.0 < big < math.inf:
                return (0.0, 0.0, 0.0)  # no direction (refused by Gust's validator)
            n, e, d = n / big, e / big, d / big
            squares = n * n + e * e + d * d
        norm = math.sqrt(squares)
        return (n / norm, e / norm, d / norm)
    c, s = math.cos(course_rad), math.sin(course_rad)
    right = (-s, c, 0.0)
    along = (c, s, 0.0)
    table = {
        "lateral_from_left": right,
        "lateral_from_right": (-right[0], -right[1], 0.0),
        "tailwind": along,
        "headwind": (-along[0], -along[1], 0.0),
        "updraft": (0.0, 0.0, -1.0),
        "downdraft": (0.0, 0.0, 1.0),
    }
    try:
        return table[direction]  # type: ignore[index]
    except KeyError:
        raise ValueError(f"unknown gust direction {direction!r}") from None


def check_gust(g: GustParameters) -> None:
    """One gust's own consistency (the times against the scenario's duration are the
    scenario's check); raises :class:`FieldError` naming the field."""
    if (g.direction is None) == (g.direction_ned is None):
        raise FieldError("direction_ned", g.direction_ned, "give exactly one of direction, direction_ned")
    if g.direction_ned is not None and not any(gust_unit_vector_ned(None, g.direction_ned, 0.0)):
        raise FieldError("direction_ned", list(g.direction_ned), "must not be zero")
    if g.reverse_s is not None and g.reverse_s <= g.start_s:
        raise FieldError("reverse_s", g.reverse_s, f"must come after start_s ({g.start_s:g})")


_Time = Annotated[float, Number, Field(ge=0, le=86400.0, allow_inf_nan=False)]  # s, within a day's run


class OneMinusCosineConfig(WindConfig):
    """A ``wind:`` entry that is one gust of the ``gusts:`` list: the same keys, the same physics."""

    type: Literal["one_minus_cosine"] = "one_minus_cosine"
    direction: Literal[GUST_DIRECTIONS] | None = None  # type: ignore[valid-type]
    direction_ned: tuple[FiniteFloat, FiniteFloat, FiniteFloat] | None = None
    amplitude_mps: Annotated[float, Number, Field(ge=0, le=50, allow_inf_nan=False)]
    length_m: Annotated[float, Number, Field(gt=0, le=1e4, allow_inf_nan=False)] = 30.0
    start_s: _Time
    reverse_s: _Time | None = None

    @model_validator(mode="after")
    def _check(self) -> Any:
        check_gust(self)
        return self

    def event_times_s(self) -> tuple[float, ...]:
        return (self.start_s,) if self.reverse_s is None else (self.start_s, self.reverse_s)

    flyable_fields: ClassVar[tuple[str, str]] = ("amplitude_mps", "amplitude_mps")

    def held_wind_ned(self, t_s: float, route: Route) -> Wind:
        """Fully risen: ``+A`` from its start, ``-A`` from its reversal (as ``gusts:`` are checked)."""
        t = t_s + 1e-12
        if t < self.start_s:
            return CALM
        sign = -1.0 if self.reverse_s is not None and t >= self.reverse_s else 1.0
        unit = gust_unit_vector_ned(self.direction, self.direction_ned, route.course_at_s(self.start_s))
        return (sign * self.amplitude_mps * unit[0], sign * self.amplitude_mps * unit[1],
                sign * self.amplitude_mps * unit[2])


def _build(config: OneMinusCosineConfig, course_at_s: CourseAt) -> GustField:
    return GustField([config], course_at_s)


register_wind(WindSpec(type="one_minus_cosine", config=OneMinusCosineConfig, build=_build,
                       summary="MIL-F-8785C discrete 1-cosine gust with reversal, by the air distance flown"))
