"""The leader-to-follower datalink and the follower's estimator of the leader's state.

Pure and seeded: a :class:`Link` is fed the leader's true state at every controller update
(:meth:`Link.estimate`) and returns what the follower knows of it then. Its randomness is one
``numpy.random.Generator`` (PCG64) of its own, drawn in a fixed order per message (the noise
of every message, then its dropout draw), so a run is reproducible whatever is dropped.

The model (``harness.config.formation.Datalink``):

* sending: every ``1 / rate_hz`` s; a message is stamped with the last controller update at
  or before its send time (the leader's state is known at those times), and none is sent
  twice from one update. ``rate_hz`` None: at every update.
* content: the leader's position (north, east, up) and velocity (north, east, up) plus white
  Gaussian noise of the configured 1-sigma per axis (GNSS-like), its course rate, its stamp.
  With velocity noise the course and speed are those of the noisy velocity vector.
* dropout: each message is lost with ``dropout_probability``; with ``burst_s > 0`` losses
  follow a two-state Gilbert-Elliott chain whose stationary loss probability is the same and
  whose mean burst lasts ``burst_s`` (geometric, in messages).
* latency: a message is usable ``latency_s`` after its stamp.
* before the first message arrives the follower knows the leader's state at t = 0 (the
  pre-flight briefing), dead-reckoned like any other message.

An exact link (``Datalink.exact``) returns the leader's true state unchanged (the same
floats): the plain single-UAV run is its special case.
"""

from __future__ import annotations

import math
from collections import deque
from typing import NamedTuple

import numpy as np

from harness.config.formation import Datalink


class LeaderState(NamedTuple):
    """The leader's state at ``time_s`` (SI; course unwrapped, positive right; up positive)."""

    time_s: float
    north_m: float
    east_m: float
    alt_m: float
    course_rad: float
    speed_mps: float  # horizontal
    course_rate_radps: float
    vertical_speed_mps: float


def _wrap_pi(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class Link:
    """One follower's link. Call :meth:`estimate` once per controller update, in time order."""

    def __init__(self, config: Datalink, seed: int, dt_s: float) -> None:
        self.config = config
        self.exact = config.exact
        self._rng = np.random.Generator(np.random.PCG64(seed))
        self._dt = dt_s
        self._next_send_s = 0.0
        self._period = math.inf if config.rate_hz is None else 1.0 / config.rate_hz
        self._queue: deque[LeaderState] = deque()
        self._last: LeaderState | None = None  # the newest message received
        self._prev: LeaderState | None = None  # the one before it
        self._bad = False  # Gilbert-Elliott state: in a loss burst
        self._filt: list[float] | None = None  # filter state: n, e, alt, vn, ve, vz, rate at _filt_t
        self._filt_t = 0.0
        self.sent = self.dropped = 0
        self.age_s = 0.0  # age of the information used at the last estimate

    # -- the link ------------------------------------------------------------------------------
    def _send(self, truth: LeaderState) -> None:
        c = self.config
        n, e, alt = truth.north_m, truth.east_m, truth.alt_m
        course, speed, vz = truth.course_rad, truth.speed_mps, truth.vertical_speed_mps
        noise = self._rng.standard_normal(6)  # always drawn: the stream does not depend on the config
        if c.position_noise_m > 0.0:
            n += c.position_noise_m * float(noise[0])
            e += c.position_noise_m * float(noise[1])
        if c.vertical_noise_m > 0.0:
            alt += c.vertical_noise_m * float(noise[2])
        if c.velocity_noise_mps > 0.0:
            vn = speed * math.cos(course) + c.velocity_noise_mps * float(noise[3])
            ve = speed * math.sin(course) + c.velocity_noise_mps * float(noise[4])
            vz += c.velocity_noise_mps * float(noise[5])
            # the received course stays on the leader's unwrapped branch
            course = course + _wrap_pi(math.atan2(ve, vn) - course)
            speed = math.hypot(vn, ve)
        u = float(self._rng.random())
        p = c.dropout_probability
        if c.burst_s > 0.0 and p > 0.0:
            # Gilbert-Elliott: leave a burst with r = 1/(mean burst in messages); enter one with
            # p r / (1 - p), so that the stationary loss probability is p.
            period = self._period if math.isfinite(self._period) else self._dt
            r = 1.0 / max(1.0, c.burst_s / period)
            self._bad = (u >= r) if self._bad else (u < min(1.0, p * r / (1.0 - p)))
            lost = self._bad
        else:
            lost = u < p
        self.sent += 1
        if lost:
            self.dropped += 1
            return
        self._queue.append(LeaderState(truth.time_s, n, e, alt, course, speed, truth.course_rate_radps, vz))

    def estimate(self, truth: LeaderState) -> LeaderState:
        """What the follower knows of the leader at ``truth.time_s`` (its stamp is that time)."""
        if self.exact:
            return truth
        t = truth.time_s
        if self._last is None:  # the briefing: the state at the first update, t = 0
            self._last = truth
            self._on_receive(truth)
        if t + 1e-9 >= self._next_send_s:
            self._send(truth)
            # the next send time on the grid k / rate_hz after this update (inf period: every update)
            self._next_send_s = ((math.floor((t + 1e-9) / self._period) + 1) * self._period
                                 if math.isfinite(self._period) else -math.inf)
        latency = self.config.latency_s
        while self._queue and self._queue[0].time_s + latency <= t + 1e-9:
            self._prev, self._last = self._last, self._queue.popleft()
            self._on_receive(self._last)
        return self._estimate_at(t)

    # -- the estimator ---------------------------------------------------------------------------
    def _rate(self, msg: LeaderState) -> float:
        if self.config.course_rate == "message":
            return msg.course_rate_radps
        prev = self._prev
        if prev is None or msg.time_s <= prev.time_s:
            return 0.0
        return _wrap_pi(msg.course_rad - prev.course_rad) / (msg.time_s - prev.time_s)

    def _on_receive(self, msg: LeaderState) -> None:
        if self.config.estimator != "filter":
            return
        vn, ve = msg.speed_mps * math.cos(msg.course_rad), msg.speed_mps * math.sin(msg.course_rad)
        z = [msg.north_m, msg.east_m, msg.alt_m, vn, ve, msg.vertical_speed_mps, self._rate(msg)]
        if self._filt is None:
            self._filt, self._filt_t = z, msg.time_s
            return
        h = max(0.0, msg.time_s - self._filt_t)
        f = self._filt
        # predict to the message's stamp with the filtered velocity, then blend in the message
        pred = [f[0] + f[3] * h, f[1] + f[4] * h, f[2] + f[5] * h, f[3], f[4], f[5], f[6]]
        a = 1.0 - math.exp(-max(h, self._dt) / self.config.filter_tau_s)
        self._filt = [p + a * (m - p) for p, m in zip(pred, z, strict=True)]
        self._filt_t = msg.time_s

    def _estimate_at(self, t: float) -> LeaderState:
        msg = self._last
        assert msg is not None
        est = self.config.estimator
        if est == "filter" and self._filt is not None:
            f = self._filt
            age = t - self._filt_t
            self.age_s = age
            speed = math.hypot(f[3], f[4])
            course = msg.course_rad + _wrap_pi(math.atan2(f[4], f[3]) - msg.course_rad) if speed > 0 else msg.course_rad
            rate = f[6]
            north, east = _dead_reckon(f[0], f[1], course, speed, rate, age)
            return LeaderState(t, north, east, f[2] + f[5] * age, course + rate * age, speed, rate, f[5])
        rate = self._rate(msg)
        age = t - msg.time_s
        self.age_s = age
        if est == "hold" or age == 0.0:
            return LeaderState(t, msg.north_m, msg.east_m, msg.alt_m, msg.course_rad, msg.speed_mps, rate,
                               msg.vertical_speed_mps)
        north, east = _dead_reckon(msg.north_m, msg.east_m, msg.course_rad, msg.speed_mps, rate, age)
        return LeaderState(t, north, east, msg.alt_m + msg.vertical_speed_mps * age,
                           msg.course_rad + rate * age, msg.speed_mps, rate, msg.vertical_speed_mps)


def _dead_reckon(north: float, east: float, course: float, speed: float, rate: float,
                 age: float) -> tuple[float, float]:
    """Position after ``age`` s on a circular arc (constant speed and course rate): the chord."""
    turn = rate * age
    dist = speed * age
    chord = dist * (math.sin(0.5 * turn) / (0.5 * turn) if 0.5 * turn != 0.0 else 1.0)
    mid = course + 0.5 * turn
    return north + chord * math.cos(mid), east + chord * math.sin(mid)
