"""The tracked point's path as pieces of a plane curve: pure geometry, SI units, NE-up.

A piece lasts from ``t0_s`` to ``t1_s``, climbs at a constant ``vertical_speed_mps`` and turns
in one of two ways: at a ``course_rate_radps`` (the course grows with time, so the radius
is speed / rate and moves with the speed), or with a ``curvature_1pm`` (rad/m: the course
grows with the arc length flown, so the radius, 1 / curvature, holds at any speed). Positive
turns right (the course increasing). The speed is the scenario's ramp: linear from
``initial_mps`` to ``final_mps`` over ``ramp_s``, then constant, so every distance here is
exact in closed form.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple


@dataclass(frozen=True)
class SpeedRamp:
    """The point's horizontal speed (m/s): linear from ``initial_mps`` to ``final_mps`` over
    ``ramp_s`` (s), then ``final_mps``."""

    initial_mps: float
    final_mps: float
    ramp_s: float

    def speed_mps(self, t_s: float) -> float:
        ramp_s = self.ramp_s
        if ramp_s <= 0.0 or t_s >= ramp_s:
            return self.final_mps
        return self.initial_mps + (self.final_mps - self.initial_mps) * max(t_s, 0.0) / ramp_s

    def fastest_mps(self) -> float:
        return max(self.initial_mps, self.final_mps) if self.ramp_s > 0.0 else self.final_mps

    def arc_m(self, t_s: float) -> float:
        """The distance flown (m) from 0 to ``t_s`` (s); 0 before 0."""
        t_s = max(t_s, 0.0)
        ramp_s, v0, v1 = self.ramp_s, self.initial_mps, self.final_mps
        if ramp_s <= 0.0:
            return v1 * t_s
        if t_s < ramp_s:
            return v0 * t_s + 0.5 * (v1 - v0) * t_s * t_s / ramp_s
        return 0.5 * (v0 + v1) * ramp_s + v1 * (t_s - ramp_s)

    def time_at_arc_s(self, arc_m: float) -> float:
        """The first time (s) at which the distance flown reaches ``arc_m``; inf if never."""
        if arc_m <= 0.0:
            return 0.0
        ramp_s, v0, v1 = self.ramp_s, self.initial_mps, self.final_mps
        ramp_arc_m = 0.5 * (v0 + v1) * ramp_s if ramp_s > 0.0 else 0.0
        if arc_m < ramp_arc_m:
            accel_mps2 = (v1 - v0) / ramp_s
            # the root of v0 t + a t^2 / 2 = s, in the form without cancellation
            return 2.0 * arc_m / (v0 + math.sqrt(max(v0 * v0 + 2.0 * accel_mps2 * arc_m, 0.0)))
        if v1 <= 0.0:
            return math.inf
        return max(ramp_s, 0.0) + (arc_m - ramp_arc_m) / v1


class Piece(NamedTuple):
    """One piece of the path, from ``t0_s`` to ``t1_s`` (s): a course rate (rad/s) or a
    curvature (rad/m, one of them zero), and a vertical speed (m/s, positive up)."""

    t0_s: float
    t1_s: float
    course_rate_radps: float
    vertical_speed_mps: float
    curvature_1pm: float = 0.0


def course_at_rad(pieces: Sequence[Piece], ramp: SpeedRamp, course0_rad: float, t_s: float) -> float:
    """The course (rad, unwrapped) at ``t_s``: exact, by time for a rate, by arc length for a curvature."""
    course = course0_rad
    for t0, t1, rate, _, curvature in pieces:
        if t_s <= t0:
            break
        if curvature == 0.0:
            course += rate * (min(t_s, t1) - t0)
        else:
            course += curvature * (ramp.arc_m(min(t_s, t1)) - ramp.arc_m(t0))
    return course


def side_centre_m(north_m: float, east_m: float, course_rad: float, radius_m: float) -> tuple[float, float]:
    """The centre of the circle of signed ``radius_m`` (positive: to the right) tangent to the
    course at (``north_m``, ``east_m``)."""
    return north_m - radius_m * math.sin(course_rad), east_m + radius_m * math.cos(course_rad)


def integrate(pieces: Sequence[Piece], ramp: SpeedRamp, course0_rad: float, alt0_m: float,
              grid: Sequence[float]) -> tuple[dict[float, tuple[float, float, float]], dict[float, float]]:
    """Position (north, east, altitude; m, from the start) and course (rad) at each time of
    ``grid`` (sorted, s; it must hold every piece's ends and the ramp's end): :func:`integrate_times`
    as two dicts keyed by time."""
    times, pos, course = integrate_times(pieces, ramp, course0_rad, alt0_m, grid)
    return dict(zip(times, pos, strict=True)), dict(zip(times, course, strict=True))


def integrate_times(pieces: Sequence[Piece], ramp: SpeedRamp, course0_rad: float, alt0_m: float,
                    grid: Sequence[float]) -> tuple[list[float], list[tuple[float, float, float]], list[float]]:
    """The times (s: 0, then those of ``grid`` after it, each once, increasing), and the
    position (north, east, altitude; m, from the start) and course (rad) at each; ``grid``
    sorted, holding every piece's ends and the ramp's end. Lists, not dicts keyed by time:
    the hashes of times k / 40 share their low bits, and such a dict probes at every access.

    Each step is the chord of a circular arc: exact at constant speed and rate, and for a
    curvature at any speed (the speed is linear within a step, so the distance is exact)."""
    speed = ramp.speed_mps
    sin, cos = math.sin, math.cos

    def piece(t_s: float) -> Piece:
        for p in pieces:
            if t_s < p.t1_s:
                return p
        return pieces[-1]

    n = e = 0.0
    alt = alt0_m
    times = [0.0]
    pos = [(n, e, alt)]
    c0 = course_at_rad(pieces, ramp, course0_rad, 0.0)
    course = [c0]
    prev = 0.0
    v0 = speed(prev)
    for t in grid:
        if t <= prev:
            continue
        h = t - prev
        _, _, rate, vz, curvature = piece(prev + 0.5 * h)
        v1 = speed(t)
        dist = 0.5 * (v0 + v1) * h  # the speed is linear within a piece
        turn = rate * h if curvature == 0.0 else curvature * dist
        chord = dist * (sin(0.5 * turn) / (0.5 * turn) if 0.5 * turn != 0.0 else 1.0)  # a subnormal turn: straight
        mid = c0 + 0.5 * turn
        n += chord * cos(mid)
        e += chord * sin(mid)
        alt += vz * h
        times.append(t)
        pos.append((n, e, alt))
        c0 = course_at_rad(pieces, ramp, course0_rad, t)  # the course at t: the next step's start
        course.append(c0)
        prev, v0 = t, v1
    return times, pos, course
