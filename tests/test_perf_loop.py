"""The optimised loop (harness.sim.loop driving harness.sim.pipeline) gives exactly what the plain loop gave.

``_reference_run`` below is ``run_scenario`` as it was before the speed work
(docs/performance.md): an ``AircraftState`` per sample, a row of floats per update, every
gust evaluated every step, one ``step()`` per sub-step. Both are flown on the same inputs
and their time series must be equal bit for bit (NaN where NaN), with the same divergence.
No timings are asserted here; ``benchmarks/bench_loop.py`` measures them.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from harness.backends.base import AircraftState
from harness.backends.point_mass import FakeBackend
from harness.config import load_scenario, scenario_from_dict
from harness.controllers import TrackingInput, build_controller
from harness.sim.divergence import Divergence
from harness.sim.frames import tracking_error, tracking_error_rate
from harness.sim.log_table import BASE_COLUMNS
from harness.sim.loop import backend_limits, initial_conditions, leader_trajectory, run_scenario

from _reference_gusts import ReferenceGusts

_DEG = 180.0 / math.pi
TWO_PI = 2.0 * math.pi


def _check_state(st: AircraftState, err3d_m, scenario, slow_since_s, t):
    div = scenario.divergence
    vals = (st.north_m, st.east_m, st.alt_m, st.airspeed_mps, st.roll_rad, st.pitch_rad, st.heading_rad)
    if not all(math.isfinite(v) for v in vals):
        return "non-finite state (NaN or inf) from the flight model", slow_since_s
    if st.alt_agl_m < div.min_alt_agl_m:
        return f"ground contact: {st.alt_agl_m:.1f} m above ground (limit {div.min_alt_agl_m:g} m)", slow_since_s
    if err3d_m > div.max_error_m:
        return f"tracking error {err3d_m:.0f} m beyond {div.max_error_m:g} m", slow_since_s
    if st.airspeed_mps < div.stall_airspeed_mps:
        if slow_since_s is None:
            slow_since_s = t
        elif t - slow_since_s >= div.stall_time_s:
            return (f"airspeed below {div.stall_airspeed_mps:g} m/s for {div.stall_time_s:g} s "
                    f"({st.airspeed_mps:.1f} m/s)"), slow_since_s
    else:
        slow_since_s = None
    return None, slow_since_s


def _row(t, err, de, traj, k, st, heading_sp, pitch_sp, airspeed_sp, offset, gust):
    return (
        t, err[0], err[1], err[2], de[0], de[1], de[2],
        traj.north_m[k], traj.east_m[k], traj.alt_m[k], (traj.course_rad[k] * _DEG) % 360.0, traj.speed_mps[k],
        st.north_m, st.east_m, st.alt_m, st.airspeed_mps, st.groundspeed_mps,
        st.roll_rad * _DEG, st.pitch_rad * _DEG, (st.heading_rad * _DEG) % 360.0, st.alpha_rad * _DEG,
        st.beta_rad * _DEG, heading_sp * _DEG, pitch_sp * _DEG, airspeed_sp, offset * _DEG,
        st.wind_north_mps, st.wind_east_mps, st.wind_down_mps, gust[0], gust[1], gust[2],
        st.throttle, st.aileron_rad * _DEG, st.elevator_rad * _DEG, st.rudder_rad * _DEG,
    )


def _reference_run(scenario, backend):
    path, traj = leader_trajectory(scenario)
    controller = build_controller(scenario.controller, backend_limits(scenario))
    columns = BASE_COLUMNS + controller.term_names
    n = scenario.n_updates
    log = np.full((n, len(columns)), np.nan)
    trim = backend.initialize(initial_conditions(scenario, traj), backend_limits(scenario))
    pitch_offset = trim.pitch_rad if scenario.autopilot.pitch_offset == "trim" else 0.0
    if getattr(controller, "absolute_pitch", False):
        pitch_offset = 0.0
    tb = scenario.turbulence
    if tb.kind != "none":
        backend.set_turbulence(kind=tb.kind, windspeed_20ft_mps=tb.windspeed_20ft_mps,
                               severity=tb.severity, seed=scenario.seed)
    gusts = ReferenceGusts(scenario.gusts, path.course_rad)
    gust = (0.0, 0.0, 0.0)
    backend.set_gust_ned_mps(*gust)
    dt_c = 1.0 / scenario.controller_rate_hz
    dt_sim = backend.dt_s
    controller.reset()
    divergence = None
    slow_since = None
    rows = 0
    for k in range(n):
        t = k * dt_c
        st = backend.state()
        course = float(traj.course_rad[k])
        rate = float(traj.course_rate_radps[k])
        speed = float(traj.speed_mps[k])
        ex, ey, ez = tracking_error(traj.north_m[k] - st.north_m, traj.east_m[k] - st.east_m,
                                    traj.alt_m[k] - st.alt_m, course)
        c, s = math.cos(course), math.sin(course)
        de = tracking_error_rate(speed * c - st.vel_north_mps, speed * s - st.vel_east_mps,
                                 float(traj.vertical_speed_mps[k]) + st.vel_down_mps, course, rate, ex, ey)
        u_vel = (c * st.vel_north_mps + s * st.vel_east_mps, -s * st.vel_north_mps + c * st.vel_east_mps,
                 -st.vel_down_mps)
        err3d = math.sqrt(ex * ex + ey * ey + ez * ez)
        cause, slow_since = _check_state(st, err3d, scenario, slow_since, t)
        if cause is None:
            cmd = controller.update(TrackingInput((ex, ey, ez), de, speed, rate, u_vel, st.airspeed_mps, dt_c,
                                                  st.heading_rad - course, st.pitch_rad))
            heading_sp = (course + cmd.heading_offset_rad) % TWO_PI
            pitch_sp = cmd.pitch_rad + pitch_offset
            if not all(math.isfinite(v) for v in (heading_sp, pitch_sp, cmd.airspeed_mps)):
                cause = "non-finite setpoint from the controller"
        if cause is not None:
            divergence = Divergence(time_s=t, cause=cause)
            log[k, :len(BASE_COLUMNS)] = _row(t, (ex, ey, ez), de, traj, k, st, math.nan, math.nan, math.nan,
                                              math.nan, gust)
            rows = k + 1
            break
        backend.set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=cmd.airspeed_mps)
        log[k, :len(BASE_COLUMNS)] = _row(t, (ex, ey, ez), de, traj, k, st, heading_sp, pitch_sp,
                                          cmd.airspeed_mps, cmd.heading_offset_rad, gust)
        log[k, len(BASE_COLUMNS):] = cmd.terms
        rows = k + 1
        if k == n - 1:
            break
        airspeed = st.airspeed_mps
        try:
            for j in range(scenario.steps_per_update):
                if gusts.active:
                    g = gusts.advance(t + j * dt_sim, dt_sim, airspeed)
                    if g != gust:
                        gust = g
                        backend.set_gust_ned_mps(*g)
                backend.step()
        except Exception as exc:
            divergence = Divergence(time_s=t, cause=f"flight model error: {exc}")
            break
    return pd.DataFrame(log[:rows], columns=list(columns)), divergence


def _assert_same(scenario, make_backend):
    ref_frame, ref_div = _reference_run(scenario, make_backend())
    res = run_scenario(scenario, backend=make_backend())
    assert list(res.timeseries.columns) == list(ref_frame.columns)
    a, b = res.timeseries.to_numpy(), ref_frame.to_numpy()
    assert a.shape == b.shape
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    bad = [(ref_frame.columns[j], int(np.argmin(same[:, j]))) for j in range(a.shape[1]) if not same[:, j].all()]
    assert not bad, f"first differing (column, row): {bad[:5]}"
    assert res.divergence == ref_div


FAKE = {
    "duration_s": 40,
    "leader": {"alt_m": 150, "course_deg": 30, "speed": {"initial_mps": 12, "final_mps": 15, "ramp_s": 3},
               "segments": [{"type": "straight", "duration_s": 10}, {"type": "turn", "duration_s": 15,
                                                                     "course_rate_deg_s": 4}]},
    "uav": {"along_track_m": -20, "cross_track_m": -10, "vertical_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1,
                   "delta_dz": 1, "x_form": "normalized"},
    # start and reversal times between controller samples: the loop's per-step path around them
    "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 5, "length_m": 30, "start_s": 8.01,
               "reverse_s": 14.017},
              {"direction": "updraft", "amplitude_mps": 2, "length_m": 10, "start_s": 9.004},
              {"direction_ned": [1, 1, 0], "amplitude_mps": 3, "length_m": 40, "start_s": 20.02, "reverse_s": 21.0333}],
}


@pytest.mark.parametrize("change", [
    {},
    {"gusts": []},
    {"controller": {"type": "pursuit"}},
    {"controller": {"type": "linear_pid"}},
    {"autopilot": {"pitch_offset": "none"}},
    {"divergence": {"max_error_m": 15}},  # diverges at the first sample
    {"sim_rate_hz": 100, "controller_rate_hz": 25},
])
def test_optimised_loop_equals_the_reference_on_the_point_mass(change):
    _assert_same(scenario_from_dict({**FAKE, **change}), FakeBackend)


def test_a_non_finite_state_mid_run_is_the_same_divergence():
    def failing():
        fb = FakeBackend()
        fb.fail_at_s = 12.3
        return fb
    _assert_same(scenario_from_dict(FAKE), failing)


class _Raising(FakeBackend):
    def step(self) -> None:
        if self.t >= 9.1:  # inside the first gust's rise: the per-step path
            raise RuntimeError("the model gave up")
        super().step()

    def step_many(self, n: int) -> None:
        for _ in range(n):
            self.step()


def test_a_flight_model_error_mid_run_is_the_same_divergence():
    _assert_same(scenario_from_dict(FAKE), _Raising)
    _assert_same(scenario_from_dict({**FAKE, "gusts": []}), _Raising)


@pytest.mark.parametrize("name", ["lateral", "combined"])
def test_optimised_loop_equals_the_reference_on_jsbsim(name):
    from harness.backends.jsbsim import JSBSimBackend

    sc = load_scenario(f"scenarios/{name}.yaml")
    _assert_same(sc, lambda: JSBSimBackend(aircraft=sc.aircraft, sim_rate_hz=sc.sim_rate_hz))


def test_the_cached_leader_trajectory_is_the_sampled_one_and_read_only():
    from harness.sim.leader import LeaderPath

    sc = scenario_from_dict(FAKE)
    path, traj = leader_trajectory(sc)
    assert leader_trajectory(sc)[1] is traj  # the second run of the same point reuses it
    fresh = LeaderPath(sc.leader).sample(np.arange(sc.n_updates) / sc.controller_rate_hz)
    for name in ("time_s", "north_m", "east_m", "alt_m", "course_rad", "speed_mps", "course_rate_radps",
                 "vertical_speed_mps"):
        assert np.array_equal(getattr(traj, name), getattr(fresh, name)), name
        with pytest.raises(ValueError):
            getattr(traj, name)[0] = 1.0
    longer = scenario_from_dict({**FAKE, "duration_s": 41})
    assert len(leader_trajectory(longer)[1].time_s) == longer.n_updates
