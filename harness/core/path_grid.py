"""The tracked point's path sampled on a whole grid at once: :func:`harness.core.path.integrate_times`
and :func:`~harness.core.path.course_at_rad` in numpy, bit for bit.

Every value is the plain functions' expression, operation for operation in the same order:
numpy's ``+ - * /`` on float64 are IEEE's, as Python's are, and the running sums are
``np.add.accumulate`` (sequential: each sum is the previous one plus the next term). The
transcendental functions are ``math``'s, mapped over the values (numpy's ``sin`` and ``cos``
may differ from libm's by an ulp). tests/test_leader.py holds the result to the plain
integration.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from harness.core.path import Piece, SpeedRamp


def chained(pieces: Sequence[Piece]) -> bool:
    """Whether each piece starts where the one before ended or later, and ends no earlier
    than it starts: then the pieces before the one holding a time all count in full."""
    return bool(pieces) and all(p.t0_s <= p.t1_s for p in pieces) and all(
        a.t1_s <= b.t0_s for a, b in zip(pieces, pieces[1:]))


def speeds_mps(ramp: SpeedRamp, t_s: np.ndarray) -> np.ndarray:
    """:meth:`SpeedRamp.speed_mps` at each of ``t_s`` (s, none NaN)."""
    ramp_s, v0, v1 = ramp.ramp_s, ramp.initial_mps, ramp.final_mps
    if ramp_s <= 0.0:
        return np.full(len(t_s), v1)
    with np.errstate(over="ignore"):  # a tiny ramp: the branch not taken overflows
        return np.where(t_s >= ramp_s, v1, v0 + (v1 - v0) * np.maximum(t_s, 0.0) / ramp_s)


def _arcs_m(ramp: SpeedRamp, t_s: np.ndarray) -> np.ndarray:
    """:meth:`SpeedRamp.arc_m` at each of ``t_s`` (s, finite)."""
    t_s = np.maximum(t_s, 0.0)
    ramp_s, v0, v1 = ramp.ramp_s, ramp.initial_mps, ramp.final_mps
    if ramp_s <= 0.0:
        return v1 * t_s
    with np.errstate(over="ignore"):
        return np.where(t_s < ramp_s, v0 * t_s + 0.5 * (v1 - v0) * t_s * t_s / ramp_s,
                        0.5 * (v0 + v1) * ramp_s + v1 * (t_s - ramp_s))


def courses_rad(pieces: Sequence[Piece], ramp: SpeedRamp, course0_rad: float, t_s: np.ndarray) -> np.ndarray:
    """:func:`~harness.core.path.course_at_rad` at each of ``t_s`` (s, finite); ``pieces``
    :func:`chained`. The course at ``t`` is the sum of the pieces before the last one that
    starts before ``t`` (each in full, added in order) and that one's part up to ``t``."""
    prefix = [course0_rad]
    for p in pieces[:-1]:  # each in full: min(t, t1) is t1
        prefix.append(prefix[-1] + (p.course_rate_radps * (p.t1_s - p.t0_s) if p.curvature_1pm == 0.0
                                    else p.curvature_1pm * (ramp.arc_m(p.t1_s) - ramp.arc_m(p.t0_s))))
    t0s = np.array([p.t0_s for p in pieces])
    started = np.searchsorted(t0s, t_s, side="left")  # pieces with t0 < t
    last = np.maximum(started - 1, 0)
    t0 = t0s[last]
    upto = np.minimum(t_s, np.array([p.t1_s for p in pieces])[last])
    rate = np.array([p.course_rate_radps for p in pieces])[last]
    curvature = np.array([p.curvature_1pm for p in pieces])[last]
    arc0 = np.array([ramp.arc_m(p.t0_s) for p in pieces])[last]
    with np.errstate(invalid="ignore", over="ignore"):  # the branch not taken may hold inf - inf
        part = np.where(curvature == 0.0, rate * (upto - t0), curvature * (_arcs_m(ramp, upto) - arc0))
        return np.where(started == 0, course0_rad, np.array(prefix)[last] + part)


def piece_index(pieces: Sequence[Piece], t_s: np.ndarray) -> np.ndarray:
    """The index of the first piece ending after each of ``t_s`` (the last piece if none), as
    :meth:`harness.sim.leader.LeaderPath.piece_at`; ``pieces`` :func:`chained`."""
    t1s = np.array([p.t1_s for p in pieces])
    return np.minimum(np.searchsorted(t1s, t_s, side="right"), len(pieces) - 1)


def integrate_grid(pieces: Sequence[Piece], ramp: SpeedRamp, course0_rad: float, alt0_m: float,
                   grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`~harness.core.path.integrate_times` on ``grid`` (0, then increasing times, s,
    finite; every piece's ends and the ramp's end among them); ``pieces`` :func:`chained`.
    Returns the north, east and altitude (m, from the start) and the course (rad) at each."""
    prev, t = grid[:-1], grid[1:]
    h = t - prev
    at = piece_index(pieces, prev + 0.5 * h)
    rate = np.array([p.course_rate_radps for p in pieces])[at]
    vz = np.array([p.vertical_speed_mps for p in pieces])[at]
    curvature = np.array([p.curvature_1pm for p in pieces])[at]
    v = speeds_mps(ramp, grid)
    dist = 0.5 * (v[:-1] + v[1:]) * h
    turn = np.where(curvature == 0.0, rate * h, curvature * dist)
    half = 0.5 * turn
    ratio = np.ones(len(h))
    bent = np.flatnonzero(half != 0.0)
    if len(bent):
        halves = half[bent]
        ratio[bent] = np.array(list(map(math.sin, halves.tolist()))) / halves
    chord = dist * ratio
    course = courses_rad(pieces, ramp, course0_rad, grid)
    cos_mid, sin_mid = _cos_sin(course[:-1] + half)
    north = np.add.accumulate(np.concatenate(([0.0], chord * cos_mid)))
    east = np.add.accumulate(np.concatenate(([0.0], chord * sin_mid)))
    alt = np.add.accumulate(np.concatenate(([alt0_m], vz * h)))
    return north, east, alt, course


def _cos_sin(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``math.cos`` and ``math.sin`` of each of ``x``, computed once per run of the same bits
    (a straight piece holds its course: one value for all its steps)."""
    if not len(x):
        return x.copy(), x.copy()
    bits = x.view(np.int64)
    starts = np.flatnonzero(np.concatenate(([True], bits[1:] != bits[:-1])))
    values = x[starts].tolist()
    counts = np.diff(np.append(starts, len(x)))
    return (np.repeat(np.array(list(map(math.cos, values))), counts),
            np.repeat(np.array(list(map(math.sin, values))), counts))
