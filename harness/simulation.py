"""The closed loop of the paper's Figure 5, returning data (no files, no printing).

    tracked point -> tracking error (point axes) -> outer loop (AAPF-PID) ->
    heading / pitch / airspeed setpoints -> autopilot channels -> aircraft,
    with the gusts written into the model's wind every simulation step.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pandas as pd

from harness.backend import AircraftState, Backend, InitialConditions, Limits, TrimReport
from harness.controllers import TrackingInput, build_controller
from harness.frames import tracking_error, tracking_error_rate
from harness.gusts import GustField
from harness.leader import LeaderPath, LeaderTrajectory
from harness.scenario import Scenario

_DEG = 180.0 / math.pi
TWO_PI = 2.0 * math.pi

BASE_COLUMNS: tuple[str, ...] = (
    "time_s",
    "error_x_m", "error_y_m", "error_z_m",
    "error_rate_x_mps", "error_rate_y_mps", "error_rate_z_mps",
    "leader_north_m", "leader_east_m", "leader_alt_m", "leader_course_deg", "leader_speed_mps",
    "uav_north_m", "uav_east_m", "uav_alt_m",
    "airspeed_mps", "groundspeed_mps",
    "roll_deg", "pitch_deg", "heading_deg", "alpha_deg", "beta_deg",
    "heading_setpoint_deg", "pitch_setpoint_deg", "airspeed_setpoint_mps",
    "heading_offset_deg",
    "wind_north_mps", "wind_east_mps", "wind_down_mps",
    "gust_north_mps", "gust_east_mps", "gust_down_mps",
    "throttle", "aileron_deg", "elevator_deg", "rudder_deg",
)


@dataclass(frozen=True)
class Divergence:
    time_s: float
    cause: str


@dataclass
class RunResult:
    """Everything a run produced; files, plots and tables are made from this."""

    scenario: Scenario
    timeseries: pd.DataFrame
    trim: TrimReport
    divergence: Divergence | None
    wall_s: float
    versions: dict[str, str] = field(default_factory=dict)
    _summary: dict | None = field(default=None, repr=False)

    @property
    def status(self) -> str:
        return "ok" if self.divergence is None else "diverged"

    @property
    def summary(self) -> dict:
        if self._summary is None:
            from harness.metrics import summarize

            self._summary = summarize(self)
        return self._summary


def make_backend(scenario: Scenario) -> Backend:
    from harness.jsbsim_backend import JSBSimBackend  # the only JSBSim import, kept lazy

    return JSBSimBackend(aircraft=scenario.aircraft, sim_rate_hz=scenario.sim_rate_hz)


def leader_trajectory(scenario: Scenario) -> tuple[LeaderPath, LeaderTrajectory]:
    path = LeaderPath(scenario.leader)
    times = np.arange(scenario.n_updates) / scenario.controller_rate_hz
    return path, path.sample(times)


def initial_conditions(scenario: Scenario, traj: LeaderTrajectory) -> InitialConditions:
    u = scenario.uav
    course = float(traj.course_rad[0])
    c, s = math.cos(course), math.sin(course)
    # The UAV's offset from the point, in the point's axes, to north/east.
    north = float(traj.north_m[0]) + c * u.along_track_m - s * u.cross_track_m
    east = float(traj.east_m[0]) + s * u.along_track_m + c * u.cross_track_m
    return InitialConditions(
        lat_deg=scenario.origin.lat_deg,
        lon_deg=scenario.origin.lon_deg,
        alt_m=float(traj.alt_m[0]) + u.vertical_m,
        heading_rad=(course + math.radians(u.heading_offset_deg)) % TWO_PI,
        airspeed_mps=u.airspeed_mps,
        north_m=north,
        east_m=east,
    )


def backend_limits(scenario: Scenario) -> Limits:
    lim = scenario.limits
    return Limits(
        roll_limit_rad=math.radians(lim.roll_deg),
        pitch_limit_rad=math.radians(lim.pitch_deg),
        airspeed_min_mps=lim.airspeed_min_mps,
        airspeed_max_mps=lim.airspeed_max_mps,
    )


def _check_state(st: AircraftState, err3d_m: float, scenario: Scenario, slow_since_s: float | None,
                 t: float) -> tuple[str | None, float | None]:
    """Return (cause or None, updated start time of a low-airspeed spell)."""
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


def run_scenario(
    scenario: Scenario,
    backend: Backend | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> RunResult:
    """Fly ``scenario`` and return its time series at the controller rate.

    A divergence stops the run; the rows up to and including the sample that showed it
    are kept, and the result says when and why.
    """
    wall0 = time.perf_counter()
    backend = make_backend(scenario) if backend is None else backend
    path, traj = leader_trajectory(scenario)
    controller = build_controller(scenario.controller)
    term_names = controller.term_names
    columns = BASE_COLUMNS + term_names
    n = scenario.n_updates
    log = np.full((n, len(columns)), np.nan)

    trim = backend.initialize(initial_conditions(scenario, traj), backend_limits(scenario))
    tb = scenario.turbulence
    if tb.kind != "none":
        backend.set_turbulence(kind=tb.kind, windspeed_20ft_mps=tb.windspeed_20ft_mps,
                               severity=tb.severity, seed=scenario.seed)
    gusts = GustField(scenario.gusts, path.course_rad)
    gust = (0.0, 0.0, 0.0)
    backend.set_gust_ned_mps(*gust)

    dt_c = 1.0 / scenario.controller_rate_hz
    dt_sim = backend.dt_s
    k_sub = scenario.steps_per_update
    controller.reset()
    divergence: Divergence | None = None
    slow_since: float | None = None
    rows = 0
    every = max(1, n // 200)
    for k in range(n):
        t = k * dt_c
        st = backend.state()
        course = float(traj.course_rad[k])
        rate = float(traj.course_rate_radps[k])
        speed = float(traj.speed_mps[k])
        ex, ey, ez = tracking_error(traj.north_m[k] - st.north_m, traj.east_m[k] - st.east_m,
                                    traj.alt_m[k] - st.alt_m, course)
        c, s = math.cos(course), math.sin(course)
        vz_l = float(traj.vertical_speed_mps[k])
        de = tracking_error_rate(speed * c - st.vel_north_mps, speed * s - st.vel_east_mps,
                                 vz_l + st.vel_down_mps, course, rate, ex, ey)
        u_vel = (c * st.vel_north_mps + s * st.vel_east_mps,
                 -s * st.vel_north_mps + c * st.vel_east_mps, -st.vel_down_mps)
        err3d = math.sqrt(ex * ex + ey * ey + ez * ez)
        cause, slow_since = _check_state(st, err3d, scenario, slow_since, t)
        if cause is None:
            cmd = controller.update(TrackingInput((ex, ey, ez), de, speed, rate, u_vel, st.airspeed_mps, dt_c))
            heading_sp = (course + cmd.heading_offset_rad) % TWO_PI
            if not all(math.isfinite(v) for v in (heading_sp, cmd.pitch_rad, cmd.airspeed_mps)):
                cause = "non-finite setpoint from the controller"
        if cause is not None:
            divergence = Divergence(time_s=t, cause=cause)
            log[k, :len(BASE_COLUMNS)] = _row(t, (ex, ey, ez), de, traj, k, st, math.nan, math.nan,
                                              math.nan, math.nan, gust)
            rows = k + 1
            break
        backend.set_setpoints(heading_rad=heading_sp, pitch_rad=cmd.pitch_rad, airspeed_mps=cmd.airspeed_mps)
        log[k, :len(BASE_COLUMNS)] = _row(t, (ex, ey, ez), de, traj, k, st, heading_sp, cmd.pitch_rad,
                                          cmd.airspeed_mps, cmd.heading_offset_rad, gust)
        log[k, len(BASE_COLUMNS):] = cmd.terms
        rows = k + 1
        if progress is not None and (k % every == 0 or k == n - 1):
            progress(k + 1, n)
        if k == n - 1:
            break
        airspeed = st.airspeed_mps
        try:
            for j in range(k_sub):
                if gusts.active:
                    g = gusts.advance(t + j * dt_sim, dt_sim, airspeed)
                    if g != gust:  # written only when it changes: most of a run it is constant
                        gust = g
                        backend.set_gust_ned_mps(*g)
                backend.step()
        except Exception as exc:  # the flight model gave up: a divergence, not a crash
            divergence = Divergence(time_s=t, cause=f"flight model error: {exc}")
            break

    frame = pd.DataFrame(log[:rows], columns=list(columns))
    versions = {"aapf_pid_harness": _project_version()}
    jv = getattr(backend, "jsbsim_version", None)
    if jv:
        versions["jsbsim"] = str(jv)
    return RunResult(scenario=scenario, timeseries=frame, trim=trim, divergence=divergence,
                     wall_s=time.perf_counter() - wall0, versions=versions)


def _row(t, err, de, traj: LeaderTrajectory, k: int, st: AircraftState, heading_sp, pitch_sp, airspeed_sp,
         offset, gust) -> tuple[float, ...]:
    return (
        t, err[0], err[1], err[2], de[0], de[1], de[2],
        traj.north_m[k], traj.east_m[k], traj.alt_m[k], (traj.course_rad[k] * _DEG) % 360.0, traj.speed_mps[k],
        st.north_m, st.east_m, st.alt_m,
        st.airspeed_mps, st.groundspeed_mps,
        st.roll_rad * _DEG, st.pitch_rad * _DEG, (st.heading_rad * _DEG) % 360.0, st.alpha_rad * _DEG,
        st.beta_rad * _DEG,
        heading_sp * _DEG, pitch_sp * _DEG, airspeed_sp, offset * _DEG,
        st.wind_north_mps, st.wind_east_mps, st.wind_down_mps,
        gust[0], gust[1], gust[2],
        st.throttle, st.aileron_rad * _DEG, st.elevator_rad * _DEG, st.rudder_rad * _DEG,
    )


def _project_version() -> str:
    try:
        from importlib.metadata import version

        return version("aapf-pid-harness")
    except Exception:
        return "unknown"
