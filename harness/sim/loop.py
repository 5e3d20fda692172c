"""The closed loop of the paper's Figure 5, returning data (no files, no printing).

    tracked point -> tracking error (point axes) -> outer loop (AAPF-PID) ->
    heading / pitch / airspeed setpoints -> autopilot channels -> aircraft,
    with the gusts written into the model's wind every simulation step.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import struct
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from harness.backends import STATE_FIELDS, Backend, InitialConditions, Limits, TrimReport, make_backend
from harness.config.scenario import Scenario
from harness.controllers import OuterLoop, TrackingInput, build_controller
from harness.sim.divergence import DivergenceCheck
from harness.sim.gusts import GustField
from harness.sim.leader import LeaderPath, LeaderTrajectory

if TYPE_CHECKING:  # pandas costs about 0.4 s to import: only a caller who asks for the frame pays it
    import pandas as pd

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
    """Everything a run produced; files, plots and tables are made from this.

    The time series is held as one float64 array (``data``, a row per controller update, the
    columns named by ``columns``); :attr:`timeseries` wraps it in a pandas DataFrame on first
    use, without a copy. The writers and the summary read the array, so a run that asks for
    neither the frame nor a plot never imports pandas (docs/performance.md).
    """

    scenario: Scenario
    columns: tuple[str, ...]
    data: np.ndarray
    trim: TrimReport
    divergence: Divergence | None
    wall_s: float
    versions: dict[str, str] = field(default_factory=dict)
    _summary: dict[str, Any] | None = field(default=None, repr=False)
    _frame: Any = field(default=None, repr=False, compare=False)

    @property
    def status(self) -> str:
        return "ok" if self.divergence is None else "diverged"

    @property
    def timeseries(self) -> pd.DataFrame:
        """The time series as a DataFrame (a view of ``data``: built once, never copied)."""
        if self._frame is None:
            import pandas as pd

            self._frame = pd.DataFrame(self.data, columns=list(self.columns), copy=False)
        return self._frame

    def column(self, name: str) -> np.ndarray:
        """One column of the time series, a view of ``data`` (the same values and layout as
        ``timeseries[name].to_numpy()``)."""
        return self.data[:, self.columns.index(name)]

    @property
    def summary(self) -> dict[str, Any]:
        if self._summary is None:
            from harness.metrics.compute import summarize

            self._summary = summarize(self)
        return self._summary


class LogSink(Protocol):
    """Takes the raw log while the run flies (``aapf-run`` writes ``timeseries.csv`` from it in
    another process: harness.outputs.stream). The loop packs every row into the buffer
    :meth:`open` returns, says how many rows are complete now and then, and at the end how
    many there are. ``columns`` names the time series; ``table(log_rows, start)`` gives the
    time-series rows (``RunResult.data`` from row ``start`` on) of raw log rows."""

    def open(self, nbytes: int, width: int, columns: tuple[str, ...],
             table: Callable[[np.ndarray, int], np.ndarray]) -> Any: ...

    def rows_done(self, rows: int) -> None: ...

    def close(self, rows: int) -> None: ...


def leader_trajectory(scenario: Scenario) -> tuple[LeaderPath, LeaderTrajectory]:
    """The point's path and its samples at the controller's times (arrays read-only).

    Kept for the last few leaders in the process: sampling costs about 10 ms for 100 s at
    40 Hz, an eighth of the flight itself, and a sweep flies the same point many times.
    """
    return _leader_trajectory(scenario.leader, scenario.n_updates, scenario.controller_rate_hz)


@functools.lru_cache(maxsize=16)
def _leader_trajectory(leader, n_updates: int, controller_rate_hz: float) -> tuple[LeaderPath, LeaderTrajectory]:
    path = LeaderPath(leader)
    traj = path.sample(np.arange(n_updates) / controller_rate_hz)
    for f in dataclasses.fields(traj):
        getattr(traj, f.name).setflags(write=False)  # shared between runs: nobody may change them
    return path, traj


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


def run_scenario(
    scenario: Scenario,
    backend: Backend | None = None,
    progress: Callable[[int, int], None] | None = None,
    log_sink: LogSink | None = None,
) -> RunResult:
    """Fly ``scenario`` and return its time series at the controller rate.

    A divergence stops the run; the rows up to and including the sample that showed it
    are kept, and the result says when and why. ``log_sink`` receives the rows as they are
    flown (see :class:`LogSink`); the result is the same with or without it.
    """
    wall0 = time.perf_counter()
    backend = make_backend(scenario) if backend is None else backend
    path, traj = leader_trajectory(scenario)
    limits = backend_limits(scenario)
    controller = build_controller(scenario.controller, limits)

    trim = backend.initialize(initial_conditions(scenario, traj), limits)
    if scenario.autopilot.tuning:  # after the trim, before the first step (harness/backends/jsbsim.py)
        backend.apply_tuning(scenario.autopilot.tuning)
    # Scenario choice autopilot.pitch_offset: eq. 17 plus the trimmed attitude, or as printed.
    pitch_offset = trim.pitch_rad if scenario.autopilot.pitch_offset == "trim" else 0.0
    tb = scenario.turbulence
    if tb.kind != "none":
        backend.set_turbulence(kind=tb.kind, windspeed_20ft_mps=tb.windspeed_20ft_mps,
                               severity=tb.severity, seed=scenario.seed)
    else:  # calm, also on a backend object that flew a turbulent run before (the values of a new one)
        backend.set_turbulence(kind="none", windspeed_20ft_mps=0.0, severity=0, seed=0)
    gusts = GustField(scenario.gusts, path.course_rad)
    backend.set_gust_ned_mps(*_CALM)
    controller.reset()
    columns = BASE_COLUMNS + tuple(controller.term_names)

    def table(log_rows: np.ndarray, start: int) -> np.ndarray:
        return _timeseries_array(log_rows, traj, scenario.controller_rate_hz, columns, start)

    log, rows, divergence = _fly(scenario, backend, controller, gusts, traj, progress, pitch_offset,
                                 log_sink, columns, table)
    if log_sink is not None:
        log_sink.close(rows)
    data = table(log[:rows], 0)
    versions = {"aapf_pid_harness": _project_version(), **backend.versions()}
    return RunResult(scenario=scenario, columns=columns, data=data, trim=trim, divergence=divergence,
                     wall_s=time.perf_counter() - wall0, versions=versions)


# The raw log, one row per controller update: the state (AircraftState order), then
# _LOOP_FIELDS, then the controller's terms. Degrees, wraps and the leader's columns are
# made from it once, vectorised, by _timeseries.
_STATE_FIELDS = STATE_FIELDS
_LOOP_FIELDS = ("error_x_m", "error_y_m", "error_z_m", "error_rate_x_mps", "error_rate_y_mps", "error_rate_z_mps",
                "heading_setpoint_rad", "pitch_setpoint_rad", "airspeed_setpoint_mps", "heading_offset_rad",
                "gust_north_mps", "gust_east_mps", "gust_down_mps")
_CALM = (0.0, 0.0, 0.0)


def _fly(scenario: Scenario, backend: Backend, controller: OuterLoop, gusts: GustField, traj: LeaderTrajectory,
         progress: Callable[[int, int], None] | None,
         pitch_offset: float = 0.0, log_sink: LogSink | None = None, columns: tuple[str, ...] = (),
         table: Callable[[np.ndarray, int], np.ndarray] | None = None) -> tuple[np.ndarray, int, Divergence | None]:
    """The loop of Figure 5; returns the raw log, the number of rows and the divergence.

    Written for speed (docs/performance.md): locals bound once, the state read as a tuple,
    the log packed into a preallocated buffer, the gust skipped while it is constant, the
    sub-steps in one ``step_many`` call when no gust changes during them.
    """
    n = scenario.n_updates
    n_terms = len(controller.term_names)
    width = len(_STATE_FIELDS) + len(_LOOP_FIELDS) + n_terms
    row_format = struct.Struct(f"{width}d")
    if log_sink is None:
        buf = bytearray(row_format.size * n)
    else:
        assert table is not None
        buf = log_sink.open(row_format.size * n, width, columns, table)
    rows_done = log_sink.rows_done if log_sink is not None else None
    pack_into, row_bytes = row_format.pack_into, row_format.size
    nan_terms = (math.nan,) * n_terms

    read_state = backend.state_values
    step_many = backend.step_many
    step = backend.step
    set_setpoints = backend.set_setpoints
    set_gust = backend.set_gust_ned_mps
    update = controller.update
    advance = gusts.advance
    isfinite, cos, sin, sqrt = math.isfinite, math.cos, math.sin, math.sqrt
    new_input = tuple.__new__  # TrackingInput(...) without its Python-level __new__: half the cost, the same tuple
    # the leader's samples as Python floats (same values as the float64 arrays)
    l_north, l_east, l_alt = traj.north_m.tolist(), traj.east_m.tolist(), traj.alt_m.tolist()
    l_course, l_rate = traj.course_rad.tolist(), traj.course_rate_radps.tolist()
    l_speed, l_vz = traj.speed_mps.tolist(), traj.vertical_speed_mps.tolist()
    diverged = DivergenceCheck(scenario.divergence)

    dt_c = 1.0 / scenario.controller_rate_hz
    dt_sim = backend.dt_s
    k_sub = scenario.steps_per_update
    last_sub_s = (k_sub - 1) * dt_sim
    gust = _CALM
    divergence: Divergence | None = None
    rows = 0
    every = max(1, n // 200)
    for k in range(n):
        t = k * dt_c
        st = read_state()
        (_, north, east, alt, agl, vn, ve, vd, airspeed, _, roll, pitch, heading,
         _, _, _, _, _, _, _, _, _, _, _, _) = st
        # tracked point -> tracking error in the point's axes
        course = l_course[k]
        rate = l_rate[k]
        speed = l_speed[k]
        # harness.sim.frames.tracking_error and tracking_error_rate, inlined (the same
        # expressions in the same order: tests/test_perf_loop.py holds them to the functions)
        c, s = cos(course), sin(course)
        dn, de_ = l_north[k] - north, l_east[k] - east
        ex, ey, ez = c * dn + s * de_, -s * dn + c * de_, l_alt[k] - alt
        dvn, dve = speed * c - vn, speed * s - ve
        de = (c * dvn + s * dve + rate * ey, -s * dvn + c * dve - rate * ex, l_vz[k] + vd)
        u_vel = (c * vn + s * ve, -s * vn + c * ve, -vd)
        err3d = sqrt(ex * ex + ey * ey + ez * ez)
        cause = diverged(t, north, east, alt, agl, airspeed, roll, pitch, heading, err3d)
        # error -> outer loop (AAPF-PID) -> setpoints
        if cause is None:
            cmd = update(new_input(TrackingInput, ((ex, ey, ez), de, speed, rate, u_vel, airspeed, dt_c)))
            heading_sp = (course + cmd.heading_offset_rad) % TWO_PI
            pitch_sp, airspeed_sp = cmd.pitch_rad + pitch_offset, cmd.airspeed_mps
            if not isfinite(heading_sp + pitch_sp + airspeed_sp) and not all(
                    isfinite(v) for v in (heading_sp, pitch_sp, airspeed_sp)):
                cause = "non-finite setpoint from the controller"
        if cause is not None:
            divergence = Divergence(time_s=t, cause=cause)
            pack_into(buf, k * row_bytes, *st, ex, ey, ez, de[0], de[1], de[2],
                      math.nan, math.nan, math.nan, math.nan, gust[0], gust[1], gust[2], *nan_terms)
            rows = k + 1
            break
        # setpoints -> autopilot channels -> aircraft
        set_setpoints(heading_rad=heading_sp, pitch_rad=pitch_sp, airspeed_mps=airspeed_sp)
        pack_into(buf, k * row_bytes, *st, ex, ey, ez, de[0], de[1], de[2],
                  heading_sp, pitch_sp, airspeed_sp, cmd.heading_offset_rad, gust[0], gust[1], gust[2], *cmd.terms)
        rows = k + 1
        if k % every == 0 or k == n - 1:
            if progress is not None:
                progress(k + 1, n)
            if rows_done is not None:
                rows_done(k + 1)
        if k == n - 1:
            break
        try:
            if t + last_sub_s + 1e-12 < gusts.steady_until_s:
                step_many(k_sub)  # no gust changes during these sub-steps
            else:
                for j in range(k_sub):
                    g = advance(t + j * dt_sim, dt_sim, airspeed)
                    if g != gust:  # written only when it changes: most of a run it is constant
                        gust = g
                        set_gust(*g)
                    step()
        except Exception as exc:  # the flight model gave up: a divergence, not a crash
            divergence = Divergence(time_s=t, cause=f"flight model error: {exc}")
            break
    log = np.frombuffer(buf, dtype=np.float64).reshape(n, width)
    return log, rows, divergence


def _timeseries(log: np.ndarray, traj: LeaderTrajectory, controller_rate_hz: float,
                columns: tuple[str, ...]) -> pd.DataFrame:
    """The time series (``BASE_COLUMNS`` + terms) from the raw log as a DataFrame, vectorised."""
    import pandas as pd

    out = _timeseries_array(log, traj, controller_rate_hz, columns)
    return pd.DataFrame(out, columns=list(columns), copy=False)  # out is ours alone: no second copy


def _timeseries_array(log: np.ndarray, traj: LeaderTrajectory, controller_rate_hz: float,
                      columns: tuple[str, ...], start: int = 0) -> np.ndarray:
    """The time series (``BASE_COLUMNS`` + terms) from the raw log, vectorised: a C-ordered
    float64 array, a row per update (``RunResult.data``); ``log`` holds the raw rows from
    update ``start`` on (elementwise arithmetic: a block gives the same bits as the whole)."""
    rows = len(log)
    end = start + rows
    ns = len(_STATE_FIELDS)
    st = {name: log[:, i] for i, name in enumerate(_STATE_FIELDS)}
    lp = {name: log[:, ns + i] for i, name in enumerate(_LOOP_FIELDS)}
    out = np.empty((rows, len(columns)))
    cols = (
        np.arange(start, end) * (1.0 / controller_rate_hz),
        lp["error_x_m"], lp["error_y_m"], lp["error_z_m"],
        lp["error_rate_x_mps"], lp["error_rate_y_mps"], lp["error_rate_z_mps"],
        traj.north_m[start:end], traj.east_m[start:end], traj.alt_m[start:end],
        (traj.course_rad[start:end] * _DEG) % 360.0, traj.speed_mps[start:end],
        st["north_m"], st["east_m"], st["alt_m"],
        st["airspeed_mps"], st["groundspeed_mps"],
        st["roll_rad"] * _DEG, st["pitch_rad"] * _DEG, (st["heading_rad"] * _DEG) % 360.0, st["alpha_rad"] * _DEG,
        st["beta_rad"] * _DEG,
        lp["heading_setpoint_rad"] * _DEG, lp["pitch_setpoint_rad"] * _DEG, lp["airspeed_setpoint_mps"],
        lp["heading_offset_rad"] * _DEG,
        st["wind_north_mps"], st["wind_east_mps"], st["wind_down_mps"],
        lp["gust_north_mps"], lp["gust_east_mps"], lp["gust_down_mps"],
        st["throttle"], st["aileron_rad"] * _DEG, st["elevator_rad"] * _DEG, st["rudder_rad"] * _DEG,
    )
    assert len(cols) == len(BASE_COLUMNS)
    for i, col in enumerate(cols):
        out[:, i] = col
    out[:, len(BASE_COLUMNS):] = log[:, ns + len(_LOOP_FIELDS):]
    return out


@functools.cache
def _project_version() -> str:
    try:
        from importlib.metadata import version

        return version("aapf-pid-harness")
    except Exception:
        return "unknown"
