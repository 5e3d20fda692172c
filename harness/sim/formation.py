"""Formation flight: a leader (virtual point or aircraft) and N followers in one loop.

Per controller update, in this order:

    leader's true state (the route's point, or the leader aircraft's state)
      -> leader aircraft only: route follower -> its heading / pitch / airspeed setpoints
      -> per follower: datalink (harness/sim/datalink.py) -> estimated leader state
         -> tracked point = estimate + slot (leader's axes) -> error, error rate
         -> the follower's outer loop -> its setpoints
      -> every aircraft advanced by one controller period (its own gust field, the same
         gusts and turbulence settings for all)

The aircraft are independent flight models (one FDM each) coupled only through what the
followers know of the leader at the controller updates, so advancing them one after the
other over a controller period is the same as interleaving their sub-steps: they are in
lockstep at every update. The follower's arithmetic is that of ``harness.sim.loop._fly``,
term for term, so one follower of a virtual leader with an exact link and a zero slot flies
the plain run bit for bit (tests/test_formation.py holds it to that).

Each follower's time series has the columns of the plain run, its errors (``error_*``) the
TRUE error of its slot point (the leader's true state plus the slot, in the leader's true
axes) and ``leader_*`` that slot point; with an inexact link four columns follow: the error
the controller was given (``link_error_*_m``) and the age of the leader information used
(``link_age_s``).
"""

from __future__ import annotations

import math
import struct
import time
from collections.abc import Callable

import numpy as np
import pandas as pd

from harness.backends import Backend, InitialConditions, make_backend
from harness.config.scenario import Scenario
from harness.controllers import TrackingInput, build_controller
from harness.sim.datalink import LeaderState, Link
from harness.sim.divergence import DivergenceCheck
from harness.sim.formation_result import FormationResult, Separation, follower_name, follower_scenario, link_seed  # noqa: F401
from harness.sim.frames import tracking_error, tracking_error_rate
from harness.sim.gusts import GustField
from harness.sim.leader import LeaderTrajectory
from harness.sim.loop import (
    _CALM,
    _LOOP_FIELDS,
    _STATE_FIELDS,
    BASE_COLUMNS,
    Divergence,
    RunResult,
    _project_version,
    _timeseries_array,
    backend_limits,
    initial_conditions,
    leader_trajectory,
)

TWO_PI = 2.0 * math.pi
LINK_COLUMNS = ("link_error_x_m", "link_error_y_m", "link_error_z_m", "link_age_s")
LEADER_COLUMNS = ("time_s", "north_m", "east_m", "alt_m", "course_deg", "speed_mps", "course_rate_dps",
                  "vertical_speed_mps")

BackendFactory = Callable[[Scenario], Backend]












def _leader_backend_scenario(scenario: Scenario) -> Scenario:
    name = scenario.leader.aircraft or scenario.aircraft
    return scenario.model_copy(update={"aircraft": name, "followers": ()})


def _set_turbulence(backend: Backend, scenario: Scenario) -> None:
    tb = scenario.turbulence
    if tb.kind != "none":
        backend.set_turbulence(kind=tb.kind, windspeed_20ft_mps=tb.windspeed_20ft_mps,
                               severity=tb.severity, seed=scenario.seed)
    else:
        backend.set_turbulence(kind="none", windspeed_20ft_mps=0.0, severity=0, seed=0)


def _advance(backend: Backend, gusts: GustField, gust: tuple[float, float, float], t: float, k_sub: int,
             dt_sim: float, airspeed: float) -> tuple[float, float, float]:
    """One controller period of one aircraft (as in ``_fly``); returns its gust now."""
    if t + (k_sub - 1) * dt_sim + 1e-12 < gusts.steady_until_s:
        backend.step_many(k_sub)
        return gust
    for j in range(k_sub):
        g = gusts.advance(t + j * dt_sim, dt_sim, airspeed)
        if g != gust:
            gust = g
            backend.set_gust_ned_mps(*g)
        backend.step()
    return gust


def run_formation(scenario: Scenario, backend_factory: BackendFactory | None = None,
                  progress: Callable[[int, int], None] | None = None) -> FormationResult:
    """Fly the formation of ``scenario`` (``followers`` non-empty). ``backend_factory``: the
    flight model for a (follower's or leader's) plain scenario; default the scenario's own."""
    if not scenario.followers:
        raise ValueError("followers: a formation needs at least one follower")
    wall0 = time.perf_counter()
    make = backend_factory or make_backend
    path, traj = leader_trajectory(scenario)
    limits = backend_limits(scenario)
    n = scenario.n_updates
    dt_c = 1.0 / scenario.controller_rate_hz
    k_sub = scenario.steps_per_update
    nf = len(scenario.followers)
    names = [follower_name(scenario, i) for i in range(nf)]
    subs = [follower_scenario(scenario, i) for i in range(nf)]

    # --- the leader
    aircraft_leader = scenario.leader.type == "aircraft"
    leader_backend = leader_trim = leader_gusts = None
    leader_pitch_offset = 0.0
    if aircraft_leader:
        lsc = _leader_backend_scenario(scenario)
        leader_backend = make(lsc)
        v0 = min(max(float(traj.speed_mps[0]), limits.airspeed_min_mps), limits.airspeed_max_mps)
        ic = InitialConditions(lat_deg=scenario.origin.lat_deg, lon_deg=scenario.origin.lon_deg,
                               alt_m=float(traj.alt_m[0]), heading_rad=float(traj.course_rad[0]) % TWO_PI,
                               airspeed_mps=v0, north_m=float(traj.north_m[0]), east_m=float(traj.east_m[0]))
        leader_trim = leader_backend.initialize(ic, limits)
        if lsc.autopilot.tuning:  # as run_scenario: after the trim, before the first step
            leader_backend.apply_tuning(lsc.autopilot.tuning)
        leader_pitch_offset = leader_trim.pitch_rad if scenario.autopilot.pitch_offset == "trim" else 0.0
        _set_turbulence(leader_backend, scenario)
        leader_gusts = GustField(scenario.gusts, path.course_rad)
        leader_backend.set_gust_ned_mps(*_CALM)
    ap = scenario.formation.leader_autopilot

    # --- the followers (each as run_scenario sets up its one UAV)
    backends, controllers, gust_fields, trims, pitch_offsets, links = [], [], [], [], [], []
    for i, sub in enumerate(subs):
        b = make(sub)
        ctl = build_controller(sub.controller, limits)
        trim = b.initialize(initial_conditions(sub, traj), limits)
        if sub.autopilot.tuning:  # as run_scenario: after the trim, before the first step
            b.apply_tuning(sub.autopilot.tuning)
        pitch_offsets.append(trim.pitch_rad if sub.autopilot.pitch_offset == "trim" else 0.0)
        _set_turbulence(b, sub)
        gust_fields.append(GustField(sub.gusts, path.course_rad))
        b.set_gust_ned_mps(*_CALM)
        ctl.reset()
        backends.append(b)
        controllers.append(ctl)
        trims.append(trim)
        links.append(Link(scenario.followers[i].datalink or scenario.formation.datalink, link_seed(scenario, i), dt_c))

    slots = [(f.slot.along_m, f.slot.cross_m, f.slot.vertical_m) for f in scenario.followers]
    widths = [len(_STATE_FIELDS) + len(_LOOP_FIELDS) + len(c.term_names) for c in controllers]
    formats = [struct.Struct(f"{w}d") for w in widths]
    bufs = [bytearray(fm.size * n) for fm in formats]
    link_log = np.full((nf, n, len(LINK_COLUMNS)), np.nan)
    leader_log = np.full((n, len(LEADER_COLUMNS)), np.nan)
    slot_log = np.full((nf, n, 3), np.nan)  # the true slot point: north, east, alt

    checks = [DivergenceCheck(scenario.divergence) for _ in range(nf)]
    leader_check = DivergenceCheck(scenario.divergence)
    dt_sim = backends[0].dt_s
    gusts_now = [_CALM] * nf
    leader_gust = _CALM
    fdivs: list[Divergence | None] = [None] * nf
    divergence: Divergence | None = None
    aircraft_names = (["leader"] if aircraft_leader else []) + names
    sep_min, sep_at, sep_pair = math.inf, math.nan, ("", "")
    loss_at: float | None = None
    loss_pair: tuple[str, str] | None = None
    threshold = scenario.formation.separation_m
    prev_course = None
    rows = 0
    every = max(1, n // 200)
    cos, sin, sqrt, isfinite = math.cos, math.sin, math.sqrt, math.isfinite
    l_north, l_east, l_alt = traj.north_m.tolist(), traj.east_m.tolist(), traj.alt_m.tolist()
    l_course, l_rate = traj.course_rad.tolist(), traj.course_rate_radps.tolist()
    l_speed, l_vz = traj.speed_mps.tolist(), traj.vertical_speed_mps.tolist()
    for k in range(n):
        t = k * dt_c
        positions = []
        # --- the leader's true state
        if aircraft_leader:
            assert leader_backend is not None
            lst = leader_backend.state_values()
            (_, ln, le, la, lagl, lvn, lve, lvd, lair, _, lroll, lpitch, lhead, *_rest) = lst
            course = math.atan2(lve, lvn)
            if prev_course is not None:
                course = prev_course + ((course - prev_course + math.pi) % TWO_PI - math.pi)  # unwrapped
            rate = 0.0 if prev_course is None else (course - prev_course) / dt_c
            prev_course = course
            truth = LeaderState(t, ln, le, la, course, math.hypot(lvn, lve), rate, -lvd)
            positions.append((ln, le, la))
            cause = leader_check.airframe(ln, le, la, lagl, lair, lroll, lpitch, lhead)
            if cause is not None:
                divergence = Divergence(time_s=t, cause=f"leader: {cause}")
            else:
                # the route follower: setpoints towards the route's point
                rc = l_course[k]
                rx, ry, rz = tracking_error(l_north[k] - ln, l_east[k] - le, l_alt[k] - la, rc)
                heading_sp = (rc + math.atan(ry / ap.lookahead_m)) % TWO_PI
                climb = math.atan2(l_vz[k], max(l_speed[k], 1e-6))
                pitch_sp = leader_pitch_offset + climb + math.atan(rz / ap.lookahead_z_m)
                pitch_sp = min(max(pitch_sp, -limits.pitch_limit_rad), limits.pitch_limit_rad)
                air_sp = min(max(l_speed[k] + ap.k_along_per_s * rx, limits.airspeed_min_mps),
                             limits.airspeed_max_mps)
                leader_backend.set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=air_sp)
        else:
            truth = LeaderState(t, l_north[k], l_east[k], l_alt[k], l_course[k], l_speed[k], l_rate[k], l_vz[k])
        leader_log[k] = (t, truth.north_m, truth.east_m, truth.alt_m, math.degrees(truth.course_rad) % 360.0,
                         truth.speed_mps, math.degrees(truth.course_rate_radps), truth.vertical_speed_mps)
        tc, ts = cos(truth.course_rad), sin(truth.course_rad)

        # --- each follower
        airspeeds = []
        for i in range(nf):
            st = backends[i].state_values()
            (_, north, east, alt, agl, vn, ve, vd, airspeed, _, roll, pitch, heading,
             _, _, _, _, _, _, _, _, _, _, _, _) = st
            airspeeds.append(airspeed)
            positions.append((north, east, alt))
            a, cr, vz_off = slots[i]
            # the true slot point and its error, in the leader's true axes (the figures of merit)
            pn, pe, pa = truth.north_m + (tc * a - ts * cr), truth.east_m + (ts * a + tc * cr), truth.alt_m + vz_off
            slot_log[i, k] = (pn, pe, pa)
            tx, ty, tz = tracking_error(pn - north, pe - east, pa - alt, truth.course_rad)
            # what the follower knows: the estimate, and the tracked point from it
            est = links[i].estimate(truth)
            rate = est.course_rate_radps
            if est is truth:
                ex, ey, ez = tx, ty, tz
                course, speed = truth.course_rad, truth.speed_mps
                if a != 0.0 or cr != 0.0:
                    # the slot point's own path (speed, course), as the plain run's point has
                    va = truth.speed_mps - rate * cr
                    course, speed = course + math.atan2(rate * a, va), math.hypot(va, rate * a)
                    ex, ey, ez = tracking_error(pn - north, pe - east, pa - alt, course)
            else:
                ec, es = cos(est.course_rad), sin(est.course_rad)
                en, ee = est.north_m + (ec * a - es * cr), est.east_m + (es * a + ec * cr)
                va = est.speed_mps - rate * cr
                course, speed = est.course_rad + math.atan2(rate * a, va), math.hypot(va, rate * a)
                ex, ey, ez = tracking_error(en - north, ee - east, est.alt_m + vz_off - alt, course)
            c, s = cos(course), sin(course)
            # the slot point moves along its own course at its own speed (the leader's for a zero slot)
            de = tracking_error_rate(speed * c - vn, speed * s - ve, est.vertical_speed_mps + vd, course, rate,
                                     ex, ey)
            # the true error's rate in the leader's true axes, for the log (the same in the plain case)
            if est is truth and a == 0.0 and cr == 0.0:
                tde = de
            else:
                tr = truth.course_rate_radps
                tvn = truth.speed_mps * tc + tr * -(ts * a + tc * cr)
                tve = truth.speed_mps * ts + tr * (tc * a - ts * cr)
                tde = tracking_error_rate(tvn - vn, tve - ve, truth.vertical_speed_mps + vd, truth.course_rad,
                                          tr, tx, ty)
            if not links[i].exact:
                link_log[i, k] = (ex, ey, ez, links[i].age_s)
            u_vel = (c * vn + s * ve, -s * vn + c * ve, -vd)
            err3d = sqrt(tx * tx + ty * ty + tz * tz)
            cause = checks[i](t, north, east, alt, agl, airspeed, roll, pitch, heading, err3d)
            if cause is None:
                cmd = controllers[i].update(TrackingInput((ex, ey, ez), de, speed, rate, u_vel,
                                                          airspeed, dt_c))
                heading_sp = (course + cmd.heading_offset_rad) % TWO_PI
                pitch_sp, airspeed_sp = cmd.pitch_rad + pitch_offsets[i], cmd.airspeed_mps
                if not isfinite(heading_sp + pitch_sp + airspeed_sp) and not all(
                        isfinite(v) for v in (heading_sp, pitch_sp, airspeed_sp)):
                    cause = "non-finite setpoint from the controller"
            g = gusts_now[i]
            if cause is not None:
                fdivs[i] = Divergence(time_s=t, cause=cause)
                if divergence is None:
                    divergence = Divergence(time_s=t, cause=f"{names[i]}: {cause}")
                formats[i].pack_into(bufs[i], k * formats[i].size, *st, tx, ty, tz, tde[0], tde[1], tde[2],
                                     math.nan, math.nan, math.nan, math.nan, g[0], g[1], g[2],
                                     *((math.nan,) * len(controllers[i].term_names)))
                continue
            backends[i].set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=airspeed_sp)
            formats[i].pack_into(bufs[i], k * formats[i].size, *st, tx, ty, tz, tde[0], tde[1], tde[2],
                                 heading_sp, pitch_sp, airspeed_sp, cmd.heading_offset_rad, g[0], g[1], g[2],
                                 *cmd.terms)

        # --- separation between every two aircraft (the virtual point is none)
        for p in range(len(positions)):
            pp = positions[p]
            for q in range(p + 1, len(positions)):
                pq = positions[q]
                d = sqrt((pp[0] - pq[0]) ** 2 + (pp[1] - pq[1]) ** 2 + (pp[2] - pq[2]) ** 2)
                if d < sep_min:
                    sep_min, sep_at, sep_pair = d, t, (aircraft_names[p], aircraft_names[q])
                if d < threshold and loss_at is None:
                    loss_at, loss_pair = t, (aircraft_names[p], aircraft_names[q])
        rows = k + 1
        if progress is not None and (k % every == 0 or k == n - 1):
            progress(k + 1, n)
        if divergence is not None or k == n - 1:
            break
        # --- every aircraft through one controller period
        try:
            if aircraft_leader:
                assert leader_backend is not None and leader_gusts is not None
                leader_gust = _advance(leader_backend, leader_gusts, leader_gust, t, k_sub, dt_sim, lair)
            for i in range(nf):
                gusts_now[i] = _advance(backends[i], gust_fields[i], gusts_now[i], t, k_sub, dt_sim, airspeeds[i])
        except Exception as exc:  # the flight model gave up: a divergence, not a crash
            divergence = Divergence(time_s=t, cause=f"flight model error: {exc}")
            break

    leader_df = pd.DataFrame(leader_log[:rows], columns=list(LEADER_COLUMNS))
    results = []
    versions = {"aapf_pid_harness": _project_version(), **backends[0].versions()}
    for i in range(nf):
        log = np.frombuffer(bufs[i], dtype=np.float64).reshape(n, widths[i])[:rows]
        if slots[i] == (0.0, 0.0, 0.0) and not aircraft_leader:
            straj = traj  # the point itself: the plain run's leader columns, the same floats
        else:
            straj = LeaderTrajectory(
                time_s=leader_log[:rows, 0], north_m=slot_log[i, :rows, 0], east_m=slot_log[i, :rows, 1],
                alt_m=slot_log[i, :rows, 2], course_rad=np.radians(leader_log[:rows, 4]),
                speed_mps=leader_log[:rows, 5], course_rate_radps=np.radians(leader_log[:rows, 6]),
                vertical_speed_mps=leader_log[:rows, 7])
        columns = BASE_COLUMNS + controllers[i].term_names
        data = _timeseries_array(log, straj, scenario.controller_rate_hz, columns)
        if not links[i].exact:  # what the controller saw through the link, beside the truth
            data = np.hstack([data, link_log[i, :rows, :]])
            columns = columns + tuple(LINK_COLUMNS)
        results.append(RunResult(scenario=subs[i], columns=columns, data=np.ascontiguousarray(data),
                                 trim=trims[i], divergence=fdivs[i], wall_s=math.nan, versions=versions))
    sep = Separation(min_m=sep_min if math.isfinite(sep_min) else math.nan, at_s=sep_at, pair=sep_pair,
                     threshold_m=threshold, loss=loss_at is not None, loss_at_s=loss_at, loss_pair=loss_pair)
    link_stats = [{"sent": lk.sent, "dropped": lk.dropped, "seed": link_seed(scenario, i), "exact": lk.exact}
                  for i, lk in enumerate(links)]
    wall = time.perf_counter() - wall0
    for r in results:
        r.wall_s = wall
    return FormationResult(scenario=scenario, followers=results, names=names, leader=leader_df,
                           leader_trim=leader_trim, separation=sep, divergence=divergence, links=link_stats,
                           wall_s=wall, versions=versions)
