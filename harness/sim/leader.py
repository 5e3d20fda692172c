"""The tracked point ("virtual leader"): its path, speed profile and axes over time.

The point flies a list of segments (straight, a turn by course rate or by radius, a climb at
constant vertical speed, an orbit; harness/config/segments.py) and then straight on; its speed
ramps linearly from the initial to the final value. The geometry is harness/core/path.py:
a turn by radius integrates its course by arc length, so it holds its radius at any speed.
The trajectory is computed once, before the loop, at the controller's sample times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from harness.config.scenario import Leader
from harness.config.segments import leader_origin, path_pieces, speed_ramp
from harness.core.path import Piece, course_at_rad, integrate_times
from harness.core.path_grid import chained, integrate_grid, piece_index, speeds_mps


@dataclass(frozen=True)
class LeaderTrajectory:
    """Samples of the point's state at ``time_s`` (arrays of equal length, SI, NE-up)."""

    time_s: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    alt_m: np.ndarray
    course_rad: np.ndarray  # horizontal course, unwrapped
    speed_mps: np.ndarray  # horizontal speed
    course_rate_radps: np.ndarray
    vertical_speed_mps: np.ndarray  # positive up


class LeaderPath:
    """Piecewise description of the point; evaluates course analytically at any time."""

    def __init__(self, leader: Leader) -> None:
        self.leader = leader
        self._ramp = speed_ramp(leader)
        self._pieces: list[Piece] = path_pieces(leader.segments, self._ramp, leader_origin(leader))
        self._course0_rad = math.radians(leader.course_deg)

    def speed_mps(self, t: float) -> float:
        return self._ramp.speed_mps(t)

    def piece_at(self, t: float) -> Piece:
        for piece in self._pieces:
            if t < piece.t1_s:
                return piece
        return self._pieces[-1]

    def course_rad(self, t: float) -> float:
        return course_at_rad(self._pieces, self._ramp, self._course0_rad, t)

    def breakpoints(self, t_end: float) -> list[float]:
        pts = {p.t0_s for p in self._pieces} | {p.t1_s for p in self._pieces if math.isfinite(p.t1_s)}
        if 0.0 < self.leader.speed.ramp_s:
            pts.add(self.leader.speed.ramp_s)
        return sorted(p for p in pts if 0.0 < p < t_end)

    def sample(self, time_s: np.ndarray) -> LeaderTrajectory:
        """Integrate the path (:func:`harness.core.path.integrate`): exact in course and
        altitude; for position, the chord rule, exact on a turn by radius and on any turn at
        constant speed. ``tests/test_leader.py`` holds it bit for bit to the plain integration
        that asked :meth:`speed_mps`, :meth:`course_rad` and :meth:`piece_at` at every time.
        Sorted times from 0 on are sampled on the whole grid at once (harness.core.path_grid),
        the same bits; any other times one by one."""
        times = np.asarray(time_s, dtype=float)
        if (len(times) and times[0] >= 0.0 and math.isfinite(times[-1]) and bool(np.all(times[1:] >= times[:-1]))
                and chained(self._pieces)):
            return self._sample_grid(times)
        return self._sample_plain(times)

    def _sample_plain(self, times: np.ndarray) -> LeaderTrajectory:
        """:meth:`sample` of any times, one by one."""
        t_times = times.tolist()
        t_end = t_times[-1] if t_times else 0.0
        grid = sorted(set(t_times) | set(self.breakpoints(t_end)))
        grid_t, grid_pos, grid_course = integrate_times(self._pieces, self._ramp, self._course0_rad,
                                                        self.leader.alt_m, grid)
        idx = _indices(grid_t, t_times)
        speed = self.speed_mps
        at = [grid_pos[i] for i in idx]
        at_pieces = [self.piece_at(t) for t in t_times]
        at_speed = [speed(t) for t in t_times]
        return LeaderTrajectory(
            time_s=times,
            north_m=np.array([p[0] for p in at]) + self.leader.north_m,
            east_m=np.array([p[1] for p in at]) + self.leader.east_m,
            alt_m=np.array([p[2] for p in at]),
            course_rad=np.array([grid_course[i] for i in idx]),
            speed_mps=np.array(at_speed),
            course_rate_radps=np.array([p[2] if p[4] == 0.0 else p[4] * v for p, v in zip(at_pieces, at_speed)]),
            vertical_speed_mps=np.array([p[3] for p in at_pieces]),
        )

    def _sample_grid(self, times: np.ndarray) -> LeaderTrajectory:
        """:meth:`sample` of sorted, finite times from 0 on, in numpy."""
        grid = np.unique(np.concatenate((times, np.array(self.breakpoints(float(times[-1]))))))
        grid = np.concatenate(([0.0], grid[grid > 0.0]))
        north, east, alt, course = integrate_grid(self._pieces, self._ramp, self._course0_rad, self.leader.alt_m, grid)
        idx = np.searchsorted(grid, times, side="left")
        at = piece_index(self._pieces, times)
        rate = np.array([p.course_rate_radps for p in self._pieces])[at]
        curvature = np.array([p.curvature_1pm for p in self._pieces])[at]
        speed = speeds_mps(self._ramp, times)
        return LeaderTrajectory(
            time_s=times,
            north_m=north[idx] + self.leader.north_m,
            east_m=east[idx] + self.leader.east_m,
            alt_m=alt[idx],
            course_rad=course[idx],
            speed_mps=speed,
            course_rate_radps=np.where(curvature == 0.0, rate, curvature * speed),
            vertical_speed_mps=np.array([p.vertical_speed_mps for p in self._pieces])[at],
        )


def _indices(grid_t: list[float], t_times: list[float]) -> list[int]:
    """The index in ``grid_t`` (increasing) of each of ``t_times``: a walk when they are
    sorted, else a lookup (a time not on the grid raises KeyError, as a missing key did)."""
    out: list[int] = []
    j, n = 0, len(grid_t)
    for t in t_times:
        if j < n and grid_t[j] > t:  # unsorted: look it up
            return [{v: i for i, v in enumerate(grid_t)}[u] for u in t_times]
        while j < n and grid_t[j] < t:
            j += 1
        if j == n or grid_t[j] != t:
            raise KeyError(t)
        out.append(j)
    return out
