"""MIL-F-8785C discrete gusts of 1-cosine shape, with reversal (paper, Section 5).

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

from harness.config.scenario import Gust, gust_unit_vector_ned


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

    Call :meth:`advance` once per simulation step with the time at the start of the step,
    the step and the current airspeed; it returns the gust velocity NED (m/s) to apply
    during that step. Deterministic: it depends only on its inputs.

    Most of a run every gust is in a constant phase (not started yet, fully risen, fully
    reversed): then the value cannot change before the next start or reversal time,
    :attr:`steady_until_s`, and :meth:`advance` returns the last value (the same tuple)
    without computing it. A caller may skip the calls entirely while
    ``time_s + 1e-12 < steady_until_s``: the air distance flown does not matter in a
    constant phase.
    """

    def __init__(self, gusts: Sequence[Gust], course_at_s: Callable[[float], float]) -> None:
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

    def advance(self, time_s: float, dt_s: float, airspeed_mps: float) -> tuple[float, float, float]:
        step_m = max(airspeed_mps, 0.0) * dt_s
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
