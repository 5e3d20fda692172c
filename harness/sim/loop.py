"""The plain run: one UAV tracking the route's point, returning data (no files, no printing).

    tracked point -> tracking error (point axes) -> outer loop (AAPF-PID) ->
    heading / pitch / airspeed setpoints -> autopilot channels -> aircraft,
    with the gusts written into the model's wind every simulation step.

A plain run is a formation of one follower tracking a virtual leader (the tracked point)
through an exact link from a zero slot: its per-update pipeline is the one every follower
of a formation flies, :class:`harness.sim.pipeline.UavLoop`; this module is its driver (the
point's samples in, the rows out) and the run's result.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from harness.backends import Backend, InitialConditions, Limits, TrimReport, make_backend
from harness.config.scenario import Scenario
from harness.controllers import build_controller
from harness.core.interrupts import reraise_interrupt
from harness.sim.divergence import Divergence
from harness.sim.leader import LeaderPath, LeaderTrajectory
from harness.sim.log_table import BASE_COLUMNS, timeseries_array
from harness.sim.navigation import navigation_seed, own_state
from harness.sim.pipeline import TWO_PI, UavLoop

if TYPE_CHECKING:  # pandas costs about 0.4 s to import: only a caller who asks for the frame pays it
    import pandas as pd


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
            from harness.controllers.registry import controller_spec
            from harness.metrics.compute import summarize

            self._summary = summarize(self, controller_spec(self.scenario.controller.type).regime_terms)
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
    columns = BASE_COLUMNS + tuple(controller.term_names)

    def table(log_rows: np.ndarray, start: int) -> np.ndarray:
        return timeseries_array(log_rows, traj, scenario.controller_rate_hz, columns, start)

    def open_log(nbytes: int, width: int) -> Any:
        assert log_sink is not None
        return log_sink.open(nbytes, width, columns, table)

    nav = scenario.navigation  # what the UAV knows of itself (harness/sim/navigation.py); exact: None
    uav = UavLoop(scenario, backend, controller, initial_conditions(scenario, traj), limits, path.course_rad,
                  open_log=None if log_sink is None else open_log,
                  own_state=own_state(nav, navigation_seed(nav, scenario.seed), 1.0 / scenario.controller_rate_hz))
    rows = fly_route(uav, traj, scenario.controller_rate_hz, progress,
                     None if log_sink is None else log_sink.rows_done)
    if log_sink is not None:
        log_sink.close(rows)
    data = table(uav.log(rows), 0)
    versions = {"aapf_pid_harness": _project_version(), **backend.versions()}
    return RunResult(scenario=scenario, columns=columns, data=data, trim=uav.trim, divergence=uav.divergence,
                     wall_s=time.perf_counter() - wall0, versions=versions)


def fly_route(uav: UavLoop, traj: LeaderTrajectory, controller_rate_hz: float,
              progress: Callable[[int, int], None] | None = None,
              rows_done: Callable[[int], None] | None = None) -> int:
    """Fly ``uav`` after the point of ``traj``, its own truth; returns the number of rows logged.

    The point's samples are Python floats (the same values as the float64 arrays), handed to
    the update one by one (no tuple per update).
    """
    update = uav.update
    l_north, l_east, l_alt = traj.north_m.tolist(), traj.east_m.tolist(), traj.alt_m.tolist()
    l_course, l_rate = traj.course_rad.tolist(), traj.course_rate_radps.tolist()
    l_speed, l_vz = traj.speed_mps.tolist(), traj.vertical_speed_mps.tolist()
    n = len(l_north)
    dt_c = 1.0 / controller_rate_hz
    last = n - 1
    every = max(1, n // 200)
    notice = 0  # the next update whose row is announced (every ``every``-th, and the last)
    for k in range(n):
        if update(k, k * dt_c, l_north[k], l_east[k], l_alt[k], l_course[k], l_speed[k], l_rate[k], l_vz[k],
                  None) is not None:
            return k + 1
        if k == notice or k == last:
            notice += every
            if progress is not None:
                progress(k + 1, n)
            if rows_done is not None:
                rows_done(k + 1)
    return n


@functools.cache
def _project_version() -> str:
    try:
        from importlib.metadata import version

        return version("aapf-pid-harness")
    except Exception as exc:
        reraise_interrupt(exc)  # not cached as "unknown"
        return "unknown"
