"""The tracked point ("virtual leader"): its path, speed profile and axes over time.

The point flies a list of segments (straight, constant-rate turn, constant vertical speed
climb) and then straight on; its speed ramps linearly from the initial to the final value.
The trajectory is computed once, before the loop, at the controller's sample times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from harness.config.scenario import Leader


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
        self._pieces: list[tuple[float, float, float, float]] = []  # (t0, t1, rate_radps, vz_mps)
        t = 0.0
        for seg in leader.segments:
            rate = math.radians(getattr(seg, "course_rate_deg_s", 0.0))
            vz = getattr(seg, "vertical_speed_mps", 0.0)
            self._pieces.append((t, t + seg.duration_s, rate, vz))
            t += seg.duration_s
        self._pieces.append((t, math.inf, 0.0, 0.0))
        # read once: sample() asks for these at every time (two model lookups and a radians each)
        sp = leader.speed
        self._ramp_s, self._v_initial, self._v_final = sp.ramp_s, sp.initial_mps, sp.final_mps
        self._course0_rad = math.radians(leader.course_deg)

    def speed_mps(self, t: float) -> float:
        ramp_s = self._ramp_s
        if ramp_s <= 0.0 or t >= ramp_s:
            return self._v_final
        return self._v_initial + (self._v_final - self._v_initial) * max(t, 0.0) / ramp_s

    def piece_at(self, t: float) -> tuple[float, float, float, float]:
        for piece in self._pieces:
            if t < piece[1]:
                return piece
        return self._pieces[-1]

    def course_rad(self, t: float) -> float:
        course = self._course0_rad
        for t0, t1, rate, _ in self._pieces:
            if t <= t0:
                break
            course += rate * (min(t, t1) - t0)
        return course

    def breakpoints(self, t_end: float) -> list[float]:
        pts = {p[0] for p in self._pieces} | {p[1] for p in self._pieces if math.isfinite(p[1])}
        if 0.0 < self.leader.speed.ramp_s:
            pts.add(self.leader.speed.ramp_s)
        return sorted(p for p in pts if 0.0 < p < t_end)

    def sample(self, time_s: np.ndarray) -> LeaderTrajectory:
        """Integrate the path; exact in course and altitude, chord rule for position.

        Each speed and course computed once per time, by :meth:`speed_mps`, :meth:`course_rad`
        and :meth:`piece_at` (a single ``aapf-run`` pays this before the flight: it was a tenth
        of the loop); ``tests/test_leader.py`` holds it bit for bit to the plain integration
        that asked for each twice."""
        times = np.asarray(time_s, dtype=float)
        t_times = times.tolist()
        t_end = t_times[-1] if t_times else 0.0
        grid = sorted(set(t_times) | set(self.breakpoints(t_end)))
        speed, course_at, piece = self.speed_mps, self.course_rad, self.piece_at
        sin, cos = math.sin, math.cos

        n = e = 0.0
        alt = self.leader.alt_m
        pos = {0.0: (n, e, alt)}
        course_of = {0.0: course_at(0.0)}
        prev = 0.0
        v0 = speed(prev)
        for t in grid:
            if t <= prev:
                continue
            h = t - prev
            _, _, rate, vz = piece(prev + 0.5 * h)
            v1 = speed(t)
            dist = 0.5 * (v0 + v1) * h  # the speed is linear within a piece
            c0 = course_of[prev]
            turn = rate * h
            # Chord of a circular arc: exact at constant speed and rate.
            chord = dist * (sin(0.5 * turn) / (0.5 * turn) if turn != 0.0 else 1.0)
            mid = c0 + 0.5 * turn
            n += chord * cos(mid)
            e += chord * sin(mid)
            alt += vz * h
            pos[t] = (n, e, alt)
            course_of[t] = course_at(t)
            prev, v0 = t, v1
        at = [pos[t] for t in t_times]
        at_pieces = [piece(t) for t in t_times]
        return LeaderTrajectory(
            time_s=times,
            north_m=np.array([p[0] for p in at]) + self.leader.north_m,
            east_m=np.array([p[1] for p in at]) + self.leader.east_m,
            alt_m=np.array([p[2] for p in at]),
            course_rad=np.array([course_of[t] if t in course_of else course_at(t) for t in t_times]),
            speed_mps=np.array([speed(t) for t in t_times]),
            course_rate_radps=np.array([p[2] for p in at_pieces]),
            vertical_speed_mps=np.array([p[3] for p in at_pieces]),
        )
