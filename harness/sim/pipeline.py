"""One UAV's per-update pipeline: the plain run's and every formation follower's (Figure 5).

Per controller update, for one UAV:

    own state (backend) -> own_state (what the UAV knows of itself; the exact state by default)
      -> tracking error and its rate in the tracked point's axes
      -> divergence rules -> outer loop (controller) -> heading / pitch / airspeed setpoints
      -> the raw log row -> the aircraft advanced by one controller period, with its gusts

A plain run is a formation of one follower tracking a virtual leader: ``harness.sim.loop``
flies one :class:`UavLoop` whose point at every update is the route's sample, which is its
own truth (an exact link from a zero slot). ``harness.sim.formation`` flies one per follower,
its point what the follower knows of its slot point (``harness.sim.datalink``), its truth
the slot point itself. The logged error (``error_*``) is always the true one: the true slot
point against the true own state; the controller gets the error of what the UAV knows.

Written for speed (docs/performance.md): the update is a closure over locals bound once, the
state read as one tuple, the row packed into a preallocated buffer, the gust skipped while
it is constant and the sub-steps then in one ``step_many`` call. Its arithmetic is that of
``harness.sim.frames`` inlined (tests/test_perf_loop.py holds it to those functions).
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable
from typing import Any

import numpy as np

from harness.backends import STATE_FIELDS, Backend, InitialConditions, Limits
from harness.config.scenario import Scenario
from harness.controllers import Command, OuterLoop, TrackingInput
from harness.core.interrupts import reraise_interrupt
from harness.sim import loop_kernel
from harness.sim.divergence import Divergence, DivergenceCheck, trim_check
from harness.sim.log_table import BASE_COLUMNS, LOOP_FIELDS
from harness.sim.stepper import CALM, Stepper, prepare_with_wind
from harness.wind import WindModel

TWO_PI = 2.0 * math.pi

OwnState = Callable[[float, tuple[float, ...]], tuple[float, ...]]
"""``own_state(t_s, state_values) -> state_values``: what the UAV knows of itself at ``t_s``
(the AircraftState order). The error and its rate are computed from its position and ground
velocity; the airframe (attitude, airspeed, height above ground: the autopilot's own sensors)
and the divergence rules stay on the true state, and the logged error is the true one."""

Update = Callable[[int, float, float, float, float, float, float, float, float,
                   "tuple[float, ...] | None"], "str | None"]
Sense = Callable[[int, float, float, float, float, float, float, float, float,
                  "tuple[float, ...] | None"], "TrackingInput | None"]
Act = Callable[[int, Command], "str | None"]


class _Reading:
    """What an update leaves for its driver (kept apart from :class:`UavLoop` so that the
    update's closure holds no reference back to it: the flight model is freed with it)."""

    __slots__ = ("state", "known_error", "error_3d_m", "divergence")

    def __init__(self) -> None:
        self.state: tuple[float, ...] = ()
        self.error_3d_m = math.nan
        self.known_error: tuple[float, float, float] = (math.nan, math.nan, math.nan)
        self.divergence: Divergence | None = None

    @property
    def cause(self) -> str | None:
        return None if self.divergence is None else self.divergence.cause


class UavLoop:
    """One UAV under its outer loop, set up as every run sets up a UAV: initial conditions
    and trim, the autopilot's tuning, turbulence, its gust field, calm gust, controller reset.

    :attr:`update` is the per-update pipeline, ``update(k, t_s, north_m, east_m, alt_m,
    course_rad, speed_mps, course_rate_radps, vertical_speed_mps, truth)``: the tracked point
    as the UAV knows it (its position; its course, horizontal speed and course rate: its axes
    and velocity; its climb rate up), and ``truth`` the true point for the logged error,
    ``(north_m, east_m, alt_m, axes_course_rad, axes_rate_radps, vel_north_mps, vel_east_mps,
    vertical_speed_mps)``, or None when the known point is the truth. It logs row ``k`` and,
    unless ``k`` is the last update or the run diverged, advances the aircraft to the next
    update; it returns None, or the cause of the divergence (then in :attr:`divergence`).

    The update is two halves, :attr:`sense` and :attr:`act`, for a driver that asks for the
    command elsewhere (harness/gym: a policy between two calls): ``sense(k, ...)``, with the
    same arguments, reads the state and returns the controller's :class:`TrackingInput`, or
    None on a divergence (its row logged); ``act(k, command)`` writes the setpoints of
    ``command``, logs row ``k`` and advances; :attr:`update` is
    ``act(k, controller.update(sense(k, ...)))``.

    ``open_log(nbytes, width)`` gives the raw log's buffer (default a bytearray);
    ``own_state`` is the navigation seam (:data:`OwnState`; None: the exact state, no call).
    """

    __slots__ = ("backend", "controller", "trim", "columns", "width", "sense", "act", "update", "_buf", "_n",
                 "_reading", "_kernel")

    def __init__(self, scenario: Scenario, backend: Backend, controller: OuterLoop, ic: InitialConditions,
                 limits: Limits, course_at_s: Callable[[float], float], *,
                 open_log: Callable[[int, int], Any] | None = None, own_state: OwnState | None = None) -> None:
        self.backend, self.controller = backend, controller
        self.trim, pitch_offset, advance, wind = prepare_with_wind(scenario, backend, ic, limits, course_at_s)
        if getattr(controller, "absolute_pitch", False):  # its pitch is the attitude: no trimmed pitch added
            pitch_offset = 0.0
        controller.reset()
        self.columns = BASE_COLUMNS + tuple(controller.term_names)
        n = self._n = scenario.n_updates
        n_terms = len(controller.term_names)
        width = self.width = len(STATE_FIELDS) + len(LOOP_FIELDS) + n_terms
        row_format = struct.Struct(f"{width}d")
        buf = self._buf = bytearray(row_format.size * n) if open_log is None else open_log(row_format.size * n, width)
        reading = self._reading = _Reading()
        self.sense, self.act, self.update, self._kernel = _pipeline(
            reading, buf, row_format, n_terms, backend, controller, trim_check(scenario.divergence, self.trim), advance,
            wind, scenario.steps_per_update, 1.0 / scenario.controller_rate_hz, pitch_offset, n - 1, own_state)

    @property
    def state(self) -> tuple[float, ...]:
        """The (true) state read at the last update (by :attr:`update` on a backend with a
        ``loop_values`` read: ``time_s`` and the body rates NaN, unread)."""
        return self._reading.state if self._kernel is None else self._kernel.state()

    @property
    def known_error(self) -> tuple[float, float, float]:
        """The error the controller was given at the last update where it was not the logged one."""
        return self._reading.known_error if self._kernel is None else self._kernel.known_error()

    @property
    def error_3d_m(self) -> float:
        """The logged (true) 3-D error at the last update [m]."""
        return self._reading.error_3d_m if self._kernel is None else self._kernel.error_3d_m()

    @property
    def divergence(self) -> Divergence | None:
        return self._reading.divergence

    @property
    def cause(self) -> str | None:
        """The divergence's cause, or None."""
        return self._reading.cause

    def log(self, rows: int) -> np.ndarray:
        """The first ``rows`` rows of the raw log (a view)."""
        return np.frombuffer(self._buf, dtype=np.float64).reshape(self._n, self.width)[:rows]


def _pipeline(reading: _Reading, buf: Any, row_format: struct.Struct, n_terms: int, backend: Backend,
              controller: OuterLoop, check: DivergenceCheck, advance: Stepper, wind: WindModel, steps: int,
              dt_c: float, pitch_offset: float, last: int,
              own_state: OwnState | None) -> tuple[Sense, Act, Update, Any]:
    """The halves of the update of :class:`UavLoop` (see there) and the update itself, their
    locals bound once. With the exact own state the update is :func:`fused`: the two halves
    in one function (the same expressions in the same order), the divergence rules' common
    case tested inline, the controller's :data:`~harness.controllers.base.ErrorLaw` called
    positionally when it has one, and the setpoints and a steady period's sub-steps one
    ``fly`` call (tests/test_perf_loop.py holds it to the halves, bit for bit). Where the
    compiled update copies it exactly (:mod:`harness.sim.loop_kernel`), the update is that
    kernel's, returned fourth (else None)."""
    pack_into, row_bytes = row_format.pack_into, row_format.size
    nan_terms = (math.nan,) * n_terms
    read_state = backend.state_values
    set_setpoints = backend.set_setpoints
    update = controller.update
    diverged = check.__call__  # a bound method: a faster call than through the instance
    isfinite, cos, sin, sqrt = math.isfinite, math.cos, math.sin, math.sqrt
    new_input = tuple.__new__  # TrackingInput(...) without its Python-level __new__: half the cost, the same tuple
    nan = math.nan
    exact_state = own_state is None
    gust = CALM
    # what sense leaves for act: the state, the time, the point's course, the logged error and its rate
    held: tuple[Any, ...] = ()

    def lost(k: int, t: float, cause: str, st: tuple[float, ...], tx: float, ty: float, tz: float,
             tde: tuple[float, float, float]) -> str:
        reading.divergence = Divergence(time_s=t, cause=cause)
        pack_into(buf, k * row_bytes, *st, tx, ty, tz, tde[0], tde[1], tde[2],
                  nan, nan, nan, nan, gust[0], gust[1], gust[2], *nan_terms)
        return cause

    def sense(k: int, t: float, pn: float, pe: float, pa: float, course: float, speed: float, rate: float,
              vz: float, truth: tuple[float, ...] | None) -> TrackingInput | None:
        nonlocal held
        st = read_state()
        reading.state = st
        (_, north, east, alt, agl, vn, ve, vd, airspeed, _, roll, pitch, heading,
         _, _, _, _, _, _, _, _, _, _, _, _) = st
        if exact_state:
            un = north
            ue = east
            ua = alt
            uvn = vn
            uve = ve
            uvd = vd
        else:
            (_, un, ue, ua, _, uvn, uve, uvd, *_) = own_state(t, st)  # type: ignore[misc]
        # the point as known -> the controller's error in the point's axes
        # (harness.sim.frames.tracking_error and tracking_error_rate, inlined: the same
        # expressions in the same order; tests/test_perf_loop.py holds them to the functions)
        c, s = cos(course), sin(course)
        dn, de_ = pn - un, pe - ue
        ex, ey, ez = c * dn + s * de_, -s * dn + c * de_, pa - ua
        dvn, dve = speed * c - uvn, speed * s - uve
        de = (c * dvn + s * dve + rate * ey, -s * dvn + c * dve - rate * ex, vz + uvd)
        u_vel = (c * uvn + s * uve, -s * uvn + c * uve, -uvd)
        if truth is None and exact_state:  # the known point and state are the truth: one error
            tx = ex
            ty = ey
            tz = ez
            tde = de
        else:  # the true point against the true state, in the true point's axes: the logged error
            tn, te, ta, tcourse, trate, tvn, tve, tvz = (
                (pn, pe, pa, course, rate, speed * c, speed * s, vz) if truth is None else truth)
            tc, ts = cos(tcourse), sin(tcourse)
            dn, de_ = tn - north, te - east
            tx, ty, tz = tc * dn + ts * de_, -ts * dn + tc * de_, ta - alt
            dvn, dve = tvn - vn, tve - ve
            tde = (tc * dvn + ts * dve + trate * ty, -ts * dvn + tc * dve - trate * tx, tvz + vd)
            reading.known_error = (ex, ey, ez)
        reading.error_3d_m = e3 = sqrt(tx * tx + ty * ty + tz * tz)
        cause = diverged(t, north, east, alt, agl, airspeed, roll, pitch, heading, e3)
        if cause is not None:
            lost(k, t, cause, st, tx, ty, tz, tde)
            return None
        held = (st, t, course, tx, ty, tz, tde)
        return new_input(TrackingInput, ((ex, ey, ez), de, speed, rate, u_vel, airspeed, dt_c,
                                         heading - course, pitch, roll))

    def act(k: int, cmd: Command) -> str | None:
        nonlocal gust
        st, t, course, tx, ty, tz, tde = held
        # the outer loop's command -> setpoints
        heading_sp = (course + cmd.heading_offset_rad) % TWO_PI
        pitch_sp, airspeed_sp = cmd.pitch_rad + pitch_offset, cmd.airspeed_mps
        if not isfinite(heading_sp + pitch_sp + airspeed_sp) and not all(
                isfinite(v) for v in (heading_sp, pitch_sp, airspeed_sp)):
            return lost(k, t, "non-finite setpoint from the controller", st, tx, ty, tz, tde)
        # setpoints -> autopilot channels -> aircraft
        set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=airspeed_sp)
        pack_into(buf, k * row_bytes, *st, tx, ty, tz, tde[0], tde[1], tde[2],
                  heading_sp, pitch_sp, airspeed_sp, cmd.heading_offset_rad, gust[0], gust[1], gust[2], *cmd.terms)
        if k == last:
            return None
        try:
            gust = advance(t, st[8], (st[1], st[2], -st[3]))
        except Exception as exc:  # the flight model gave up: a divergence, not a crash
            reraise_interrupt(exc)
            cause = f"flight model error: {exc}"
            reading.divergence = Divergence(time_s=t, cause=cause)
            return cause
        return None

    def pipeline(k: int, t: float, pn: float, pe: float, pa: float, course: float, speed: float, rate: float,
                 vz: float, truth: tuple[float, ...] | None) -> str | None:
        inp = sense(k, t, pn, pe, pa, course, speed, rate, vz, truth)
        if inp is None:  # diverged: the row is logged
            return reading.cause
        # error -> outer loop -> setpoints
        return act(k, update(inp))

    if not exact_state:
        return sense, act, pipeline, None
    law = getattr(controller, "error_law", None)
    fly = backend.fly
    # the backend's lighter read when its class has one (a wrapper's __getattr__ would skip the
    # wrapper): the same values but time and the body rates, which this update never uses
    read_loop = backend.loop_values if hasattr(type(backend), "loop_values") else read_state  # type: ignore[attr-defined]
    # the rules' common case inline: a finite airframe above the ground, the error within
    # bounds, the airspeed above the stall's and no stall being timed; else the check decides
    plain_check = type(check) is DivergenceCheck
    min_agl, max_error, stall = check.min_agl_m, check.max_error_m, check.stall_mps
    last_sub_s = (steps - 1) * backend.dt_s  # as make_stepper's

    def on_lost(t: float, cause: str) -> None:
        reading.divergence = Divergence(time_s=t, cause=cause)

    def on_error(t: float, exc: BaseException) -> str:
        cause = f"flight model error: {exc}"
        reading.divergence = Divergence(time_s=t, cause=cause)
        return cause

    kernel = loop_kernel.build(backend, law, check, wind, advance, buf, row_bytes // 8, steps, dt_c, pitch_offset,
                               last, on_lost, on_error) if plain_check else None
    if kernel is not None:
        return sense, act, kernel.update, kernel

    def fused(k: int, t: float, pn: float, pe: float, pa: float, course: float, speed: float, rate: float,
              vz: float, truth: tuple[float, ...] | None) -> str | None:
        nonlocal gust
        st = read_loop()
        reading.state = st
        (_, north, east, alt, agl, vn, ve, vd, airspeed, _, roll, pitch, heading,
         _, _, _, _, _, _, _, _, _, _, _, _) = st
        # sense's arithmetic with the exact state (un = north, ...)
        c, s = cos(course), sin(course)
        dn, de_ = pn - north, pe - east
        ex, ey, ez = c * dn + s * de_, -s * dn + c * de_, pa - alt
        dvn, dve = speed * c - vn, speed * s - ve
        rx, ry, rz = c * dvn + s * dve + rate * ey, -s * dvn + c * dve - rate * ex, vz + vd
        if truth is None:  # the known point is the truth: one error
            tx = ex
            ty = ey
            tz = ez
            trx = rx
            try_ = ry
            trz = rz
        else:
            tn, te, ta, tcourse, trate, tvn, tve, tvz = truth
            tc, ts = cos(tcourse), sin(tcourse)
            dn, de_ = tn - north, te - east
            tx, ty, tz = tc * dn + ts * de_, -ts * dn + tc * de_, ta - alt
            dvn, dve = tvn - vn, tve - ve
            trx, try_, trz = tc * dvn + ts * dve + trate * ty, -ts * dvn + tc * dve - trate * tx, tvz + vd
            reading.known_error = (ex, ey, ez)
        reading.error_3d_m = e3 = sqrt(tx * tx + ty * ty + tz * tz)
        if not (plain_check and isfinite(north + east + alt + airspeed + roll + pitch + heading) and agl >= min_agl
                and e3 <= max_error and airspeed >= stall and check.slow_since_s is None):
            cause = diverged(t, north, east, alt, agl, airspeed, roll, pitch, heading, e3)
            if cause is not None:
                return lost(k, t, cause, st, tx, ty, tz, (trx, try_, trz))
        # error -> outer loop
        if law is not None:
            terms = law(ex, ey, ez, rx, ry, rz, speed, rate, dt_c)
            offset = terms[3]
            pitch_cmd = terms[4]
            airspeed_sp = terms[5]
        else:
            u_vel = (c * vn + s * ve, -s * vn + c * ve, -vd)
            offset, pitch_cmd, airspeed_sp, terms = update(new_input(TrackingInput, (
                (ex, ey, ez), (rx, ry, rz), speed, rate, u_vel, airspeed, dt_c, heading - course, pitch, roll)))
        # the command -> setpoints
        heading_sp = (course + offset) % TWO_PI
        pitch_sp = pitch_cmd + pitch_offset
        if not isfinite(heading_sp + pitch_sp + airspeed_sp) and not all(
                isfinite(v) for v in (heading_sp, pitch_sp, airspeed_sp)):
            return lost(k, t, "non-finite setpoint from the controller", st, tx, ty, tz, (trx, try_, trz))
        pack_into(buf, k * row_bytes, *st, tx, ty, tz, trx, try_, trz,
                  heading_sp, pitch_sp, airspeed_sp, offset, gust[0], gust[1], gust[2], *terms)
        try:
            if k == last:
                set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=airspeed_sp)
            elif t + last_sub_s + 1e-12 < wind.steady_until_s:  # make_stepper's steady test
                fly(heading_sp, pitch_sp, airspeed_sp, steps)
            else:
                set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=airspeed_sp)
                gust = advance(t, airspeed, (north, east, -alt))
        except Exception as exc:  # the flight model gave up: a divergence, not a crash
            reraise_interrupt(exc)
            cause = f"flight model error: {exc}"
            reading.divergence = Divergence(time_s=t, cause=cause)
            return cause
        return None

    return sense, act, fused, None
