"""Formation flight: a leader (virtual point or aircraft) and N followers in one loop.

Per controller update, in this order:

    leader's true state (the route's point, or the leader aircraft's state)
      -> leader aircraft only: route follower -> its heading / pitch / airspeed setpoints,
         then the leader advanced by one controller period
      -> per follower: datalink (harness/sim/datalink.py) -> estimated leader state
         -> tracked point = estimate + slot (leader's axes), and the true slot point
         -> the follower's per-update pipeline (harness/sim/pipeline.py, the plain run's):
            error, error rate, outer loop, setpoints, log row, then the follower advanced
            by one controller period (its own gust field, the same gusts and turbulence
            settings for all)

The aircraft are independent flight models (one FDM each) coupled only through what the
followers know of the leader at the controller updates, so advancing them one after the
other over a controller period is the same as interleaving their sub-steps: they are in
lockstep at every update. A plain run is this with one follower of a virtual leader, an
exact link and a zero slot, and flies bit for bit the same (tests/test_formation.py holds
it to that).

Each follower's time series has the columns of the plain run, its errors (``error_*``) the
TRUE error of its slot point (the leader's true state plus the slot, in the leader's true
axes) and ``leader_*`` that slot point; with an inexact link four columns follow: the error
the controller was given (``link_error_*_m``) and the age of the leader information used
(``link_age_s``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
import pandas as pd

from harness.backends import Backend, InitialConditions, make_backend
from harness.config.scenario import Scenario
from harness.controllers import build_controller
from harness.core.interrupts import reraise_interrupt
from harness.sim.datalink import LeaderState, Link
from harness.sim.divergence import Divergence, trim_check
from harness.sim.formation_result import FormationResult, Separation, follower_name, follower_scenario, link_seed  # noqa: F401
from harness.sim.frames import tracking_error
from harness.sim.leader import LeaderTrajectory
from harness.sim.log_table import timeseries_array
from harness.sim.loop import RunResult, _project_version, backend_limits, initial_conditions, leader_trajectory
from harness.sim.navigation import navigation_seed, own_state
from harness.sim.pipeline import TWO_PI, UavLoop
from harness.sim.stepper import prepare_aircraft

LINK_COLUMNS = ("link_error_x_m", "link_error_y_m", "link_error_z_m", "link_age_s")
LEADER_COLUMNS = ("time_s", "north_m", "east_m", "alt_m", "course_deg", "speed_mps", "course_rate_dps",
                  "vertical_speed_mps")

BackendFactory = Callable[[Scenario], Backend]


def _leader_backend_scenario(scenario: Scenario) -> Scenario:
    name = scenario.leader.aircraft or scenario.aircraft
    return scenario.model_copy(update={"aircraft": name, "followers": ()})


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
    nf = len(scenario.followers)
    names = [follower_name(scenario, i) for i in range(nf)]
    subs = [follower_scenario(scenario, i) for i in range(nf)]

    # --- the leader
    aircraft_leader = scenario.leader.type == "aircraft"
    leader_backend = leader_trim = leader_step = None
    leader_pitch_offset = 0.0
    if aircraft_leader:
        lsc = _leader_backend_scenario(scenario)
        leader_backend = make(lsc)
        v0 = min(max(float(traj.speed_mps[0]), limits.airspeed_min_mps), limits.airspeed_max_mps)
        ic = InitialConditions(lat_deg=scenario.origin.lat_deg, lon_deg=scenario.origin.lon_deg,
                               alt_m=float(traj.alt_m[0]), heading_rad=float(traj.course_rad[0]) % TWO_PI,
                               airspeed_mps=v0, north_m=float(traj.north_m[0]), east_m=float(traj.east_m[0]))
        leader_trim, leader_pitch_offset, leader_step = prepare_aircraft(lsc, leader_backend, ic, limits,
                                                                         path.course_rad)
    ap = scenario.formation.leader_autopilot

    # --- the followers: each the plain run's UAV (harness.sim.pipeline), after its slot point
    nav = scenario.navigation  # each follower's knowledge of itself (harness/sim/navigation.py)
    uavs = [UavLoop(sub, make(sub), build_controller(sub.controller, limits), initial_conditions(sub, traj), limits,
                    path.course_rad, own_state=own_state(nav, navigation_seed(nav, scenario.seed, i), dt_c))
            for i, sub in enumerate(subs)]
    links = [Link(scenario.followers[i].datalink or scenario.formation.datalink, link_seed(scenario, i), dt_c)
             for i in range(nf)]

    slots = [(f.slot.along_m, f.slot.cross_m, f.slot.vertical_m) for f in scenario.followers]
    link_log = np.full((nf, n, len(LINK_COLUMNS)), np.nan)
    leader_log = np.full((n, len(LEADER_COLUMNS)), np.nan)
    slot_log = np.full((nf, n, 3), np.nan)  # the true slot point: north, east, alt

    leader_check = trim_check(scenario.divergence, leader_trim)  # a failed trim: lost at 0 s
    divergence: Divergence | None = None
    aircraft_names = (["leader"] if aircraft_leader else []) + names
    sep_min, sep_at, sep_pair = math.inf, math.nan, ("", "")
    loss_at: float | None = None
    loss_pair: tuple[str, str] | None = None
    threshold = scenario.formation.separation_m
    prev_course = None
    rows = 0
    every = max(1, n // 200)
    cos, sin = math.cos, math.sin
    l_north, l_east, l_alt = traj.north_m.tolist(), traj.east_m.tolist(), traj.alt_m.tolist()
    l_course, l_rate = traj.course_rad.tolist(), traj.course_rate_radps.tolist()
    l_speed, l_vz = traj.speed_mps.tolist(), traj.vertical_speed_mps.tolist()
    for k in range(n):
        t = k * dt_c
        positions = []
        # --- the leader's true state
        if aircraft_leader:
            assert leader_backend is not None and leader_step is not None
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
                # on to the next update now: the followers use what is known at this one
                # (independent flight models, stepped in the same order as before: leader first)
                if k < n - 1:
                    try:
                        leader_step(t, lair, (ln, le, -la))
                    except Exception as exc:  # the flight model gave up: a divergence, not a crash
                        reraise_interrupt(exc)
                        divergence = Divergence(time_s=t, cause=f"leader: flight model error: {exc}")
        else:
            truth = LeaderState(t, l_north[k], l_east[k], l_alt[k], l_course[k], l_speed[k], l_rate[k], l_vz[k])
        leader_log[k] = (t, truth.north_m, truth.east_m, truth.alt_m, math.degrees(truth.course_rad) % 360.0,
                         truth.speed_mps, math.degrees(truth.course_rate_radps), truth.vertical_speed_mps)
        tc, ts = cos(truth.course_rad), sin(truth.course_rad)

        # --- each follower: its slot point, as known and true, through the one pipeline
        for i in range(nf):
            a, cr, vz_off = slots[i]
            # the true slot point (the figures of merit are its error in the leader's true axes)
            pn, pe, pa = truth.north_m + (tc * a - ts * cr), truth.east_m + (ts * a + tc * cr), truth.alt_m + vz_off
            slot_log[i, k] = (pn, pe, pa)
            # what the follower knows: the estimate, and the tracked point from it
            est = links[i].estimate(truth)
            rate = est.course_rate_radps
            point_truth: tuple[float, ...] | None = None
            if est is truth:
                en, ee, ea = pn, pe, pa
                course, speed = truth.course_rad, truth.speed_mps
                if a != 0.0 or cr != 0.0:
                    # the slot point's own path (speed, course), as the plain run's point has
                    va = truth.speed_mps - rate * cr
                    course, speed = course + math.atan2(rate * a, va), math.hypot(va, rate * a)
            else:
                ec, es = cos(est.course_rad), sin(est.course_rad)
                en, ee, ea = est.north_m + (ec * a - es * cr), est.east_m + (es * a + ec * cr), est.alt_m + vz_off
                va = est.speed_mps - rate * cr
                course, speed = est.course_rad + math.atan2(rate * a, va), math.hypot(va, rate * a)
            if est is not truth or a != 0.0 or cr != 0.0:
                # the true slot point moves with the leader's true axes: its velocity, their course and rate
                tr = truth.course_rate_radps
                point_truth = (pn, pe, pa, truth.course_rad, tr, truth.speed_mps * tc + tr * -(ts * a + tc * cr),
                               truth.speed_mps * ts + tr * (tc * a - ts * cr), truth.vertical_speed_mps)
            uav = uavs[i]
            cause = uav.update(k, t, en, ee, ea, course, speed, rate, est.vertical_speed_mps, point_truth)
            st = uav.state
            positions.append((st[1], st[2], st[3]))
            if not links[i].exact:
                link_log[i, k] = (*uav.known_error, links[i].age_s)
            if cause is not None and divergence is None:
                divergence = Divergence(time_s=t, cause=f"{names[i]}: {cause}")

        # --- separation between every two aircraft (the virtual point is none)
        for p in range(len(positions)):
            pp = positions[p]
            for q in range(p + 1, len(positions)):
                pq = positions[q]
                d = math.sqrt((pp[0] - pq[0]) ** 2 + (pp[1] - pq[1]) ** 2 + (pp[2] - pq[2]) ** 2)
                if d < sep_min:
                    sep_min, sep_at, sep_pair = d, t, (aircraft_names[p], aircraft_names[q])
                if d < threshold and loss_at is None:
                    loss_at, loss_pair = t, (aircraft_names[p], aircraft_names[q])
        rows = k + 1
        if progress is not None and (k % every == 0 or k == n - 1):
            progress(k + 1, n)
        if divergence is not None:
            break

    leader_df = pd.DataFrame(leader_log[:rows], columns=list(LEADER_COLUMNS))
    results = []
    versions = {"aapf_pid_harness": _project_version(), **uavs[0].backend.versions()}
    for i, uav in enumerate(uavs):
        if slots[i] == (0.0, 0.0, 0.0) and not aircraft_leader:
            straj = traj  # the point itself: the plain run's leader columns, the same floats
        else:
            straj = LeaderTrajectory(
                time_s=leader_log[:rows, 0], north_m=slot_log[i, :rows, 0], east_m=slot_log[i, :rows, 1],
                alt_m=slot_log[i, :rows, 2], course_rad=np.radians(leader_log[:rows, 4]),
                speed_mps=leader_log[:rows, 5], course_rate_radps=np.radians(leader_log[:rows, 6]),
                vertical_speed_mps=leader_log[:rows, 7])
        columns = uav.columns
        data = timeseries_array(uav.log(rows), straj, scenario.controller_rate_hz, columns)
        if not links[i].exact:  # what the controller saw through the link, beside the truth
            data = np.hstack([data, link_log[i, :rows, :]])
            columns = columns + tuple(LINK_COLUMNS)
        results.append(RunResult(scenario=subs[i], columns=columns, data=np.ascontiguousarray(data),
                                 trim=uav.trim, divergence=uav.divergence, wall_s=math.nan, versions=versions))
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
