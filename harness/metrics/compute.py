"""Figures of merit of a run, from its time series (definitions: docs/metrics.md).

Pure functions of the data: the same time series always gives the same figures.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from harness.backends.model_ranges import TableRanges, table_ranges
from harness.core.aircraft import aircraft_file
from harness.metrics.names import AXES
from harness.metrics.regime import RegimeTerms, classify, regime_figures
from harness.metrics.validity import validity_figures

if TYPE_CHECKING:
    from harness.backends.base import TrimReport


class RunLike(Protocol):
    """What :func:`summarize` reads of a run (:class:`harness.sim.loop.RunResult` has it);
    a protocol, so the figures of merit do not depend on the simulation package."""

    scenario: Any  # a harness.config.scenario.Scenario (metrics sit beneath the configuration)
    trim: TrimReport
    divergence: Any
    wall_s: float
    versions: dict[str, str]

    @property
    def status(self) -> str: ...

    def column(self, name: str) -> np.ndarray: ...



class _Columns:
    """Columns by name as numpy arrays, from a DataFrame or any ``name -> array`` mapping
    (a run's :meth:`~harness.sim.loop.RunResult.column`), optionally restricted to the rows
    of a mask. Summaries are computed without pandas: the same arrays, so the same figures."""

    __slots__ = ("_get", "_mask")

    def __init__(self, get, mask: np.ndarray | None = None) -> None:
        self._get, self._mask = get, mask

    def __getitem__(self, name: str) -> np.ndarray:
        col = np.asarray(self._get(name))
        return col if self._mask is None else col[self._mask]


def _columns(df) -> _Columns:
    if isinstance(df, _Columns):
        return df
    return _Columns(df.__getitem__)


def _window_mask(cols: _Columns, start_s: float, end_s: float | None) -> np.ndarray:
    """The rows of the metrics window (``end_s`` None: to the last row; needs a row)."""
    t = cols["time_s"]
    end = t[-1] if end_s is None else end_s
    return (t >= start_s - 1e-9) & (t <= end + 1e-9)


def _window(df, start_s: float, end_s: float | None) -> _Columns:
    cols = _columns(df)
    return _Columns(cols._get, _window_mask(cols, start_s, end_s))


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(a)))) if len(a) else math.nan


def _rate_rms(t: np.ndarray, y: np.ndarray, wrap_deg: bool = False) -> float:
    if len(y) < 2:
        return math.nan
    dy = np.diff(y)
    if wrap_deg:
        dy = (dy + 180.0) % 360.0 - 180.0
    return _rms(dy / np.diff(t))


def event_figures(t: np.ndarray, e: np.ndarray, events_s: list[float], t_end: float, steady_s: float,
                  band_m: float) -> list[dict[str, float]]:
    """Per gust change: steady error before it, overshoot and settling time after it.

    The interval after event i runs to the next event (or the end). ``final`` is the mean
    error over its last ``steady_s``; overshoot is the largest ``|e - final|`` in the
    interval; settling time is from the event to the last sample outside ``final +- band``
    (NaN when the error is still outside the band within the final steady window).
    """
    out = []
    bounds = list(events_s) + [t_end]
    for i, t0 in enumerate(events_s):
        t1 = bounds[i + 1]
        before = e[(t >= t0 - steady_s - 1e-9) & (t < t0 - 1e-9)]
        sel = (t >= t0 - 1e-9) & (t < t1 - 1e-9) if i + 1 < len(events_s) else (t >= t0 - 1e-9)
        ti, ei = t[sel], e[sel]
        fig = {"steady_before": float(np.mean(before)) if len(before) else math.nan,
               "overshoot": math.nan, "settling_time": math.nan, "final": math.nan}
        if len(ei):
            tail = ei[ti >= ti[-1] - steady_s + 1e-9]
            final = float(np.mean(tail))
            dev = np.abs(ei - final)
            fig["final"] = final
            fig["overshoot"] = float(np.max(dev))
            outside = np.nonzero(dev > band_m)[0]
            if len(outside) == 0:
                fig["settling_time"] = 0.0
            elif ti[outside[-1]] < ti[-1] - steady_s:
                fig["settling_time"] = float(ti[outside[-1]] - t0)
        out.append(fig)
    return out


def summarize(result: RunLike, regime_terms: RegimeTerms | None = None) -> dict[str, Any]:
    """The summary of a :class:`~harness.sim.loop.RunResult` (JSON-ready). ``regime_terms``:
    the controller's logged terms for the regime figures (its registration's), None for none."""
    sc = result.scenario
    df = _Columns(result.column)
    m = sc.metrics
    summary: dict = {"status": result.status}
    if result.divergence is not None:
        summary["cause"] = result.divergence.cause
        summary["diverged_at_s"] = result.divergence.time_s
    summary.update(figures(df, sc.gust_event_times_s(), m.window_start_s, m.window_end_s,
                           m.steady_window_s, m.settling_band_m))
    summary.update(run_regime(df, m.window_start_s, m.window_end_s, sc.limits.airspeed_min_mps,
                              sc.limits.airspeed_max_mps, regime_terms))
    summary["regime"] = classify(result.status, summary)
    summary.update(run_validity(df, m.window_start_s, m.window_end_s, model_ranges(sc)))
    summary.update(run_extra(df, m.window_start_s, m.window_end_s))
    t = df["time_s"]
    if result.divergence is None and len(t) and math.isnan(summary.get("window_start_s", 0.0)):
        # flown to the end with no update in the window: flagged, never a silent n/a
        summary["warnings"] = [f"metrics.window_start_s {m.window_start_s:g} s is after the flight's last update "
                               f"at {float(t[-1]):g} s: the window's figures are n/a"]
    summary["scenario_name"] = sc.name
    summary["scenario_hash"] = sc.hash()
    summary["versions"] = dict(result.versions)
    summary["trim"] = {"ok": result.trim.ok, "airspeed_mps": result.trim.airspeed_mps,
                       "alpha_deg": math.degrees(result.trim.alpha_rad),
                       "throttle": result.trim.throttle, "message": result.trim.message}
    summary["wall_s"] = result.wall_s
    summary["expect_failures"] = check_expect(summary, {k: b.model_dump() for k, b in sc.expectations.items()})
    summary["scenario"] = sc.canonical_dict()
    return summary


def figures(df, events_s: list[float], window_start_s: float, window_end_s: float | None,
            steady_s: float, band_m: float) -> dict[str, float]:
    """Scalar figures of merit (flat keys, so a sweep row can hold them).

    ``df``: the time series, a DataFrame or anything that gives a column's array by name."""
    out: dict[str, float] = {}
    df = _columns(df)
    t_all = df["time_s"]
    if len(t_all) == 0:
        return out
    w = _window(df, window_start_s, window_end_s)
    t = w["time_s"]
    e = {a: w[f"error_{a}_m"] for a in AXES}
    out["window_start_s"] = float(t[0]) if len(t) else math.nan
    out["window_end_s"] = float(t[-1]) if len(t) else math.nan
    for a in AXES:
        out[f"rms_error_{a}_m"] = _rms(e[a])
    e_3d = np.sqrt(e["x"] ** 2 + e["y"] ** 2 + e["z"] ** 2)
    out["rms_error_3d_m"] = _rms(e_3d)
    for a in AXES:
        out[f"max_abs_error_{a}_m"] = float(np.max(np.abs(e[a]))) if len(t) else math.nan
    out["max_error_3d_m"] = float(np.max(e_3d)) if len(t) else math.nan
    for a in AXES:
        out[f"mean_error_{a}_m"] = float(np.mean(e[a])) if len(t) else math.nan

    # Gust changes: figures per event and axis, over the whole run (not only the window).
    t_end = float(t_all[-1])
    ev = [x for x in events_s if x <= t_end]
    for a in AXES:
        e_all = df[f"error_{a}_m"]
        figs = event_figures(t_all, e_all, ev, t_end, steady_s, band_m)
        for i, f in enumerate(figs, start=1):
            out[f"steady_error_{a}_m_before_e{i}"] = f["steady_before"]
            out[f"overshoot_{a}_m_e{i}"] = f["overshoot"]
            out[f"settling_time_{a}_s_e{i}"] = f["settling_time"]
        tail = e_all[t_all >= t_end - steady_s + 1e-9]
        out[f"steady_error_{a}_m_end"] = float(np.mean(tail))
        out[f"max_overshoot_{a}_m"] = max((f["overshoot"] for f in figs), default=math.nan)
        st = [f["settling_time"] for f in figs]
        out[f"max_settling_time_{a}_s"] = (math.nan if any(math.isnan(s) for s in st) else max(st)) if st else math.nan

    # Control effort over the window.
    out["rms_roll_deg"] = _rms(w["roll_deg"])
    out["rms_heading_setpoint_rate_dps"] = _rate_rms(t, w["heading_setpoint_deg"], wrap_deg=True)
    out["rms_pitch_setpoint_rate_dps"] = _rate_rms(t, w["pitch_setpoint_deg"])
    out["rms_airspeed_setpoint_rate_mps2"] = _rate_rms(t, w["airspeed_setpoint_mps"])
    out["rms_aileron_deg"] = _rms(w["aileron_deg"])
    out["rms_elevator_deg"] = _rms(w["elevator_deg"])
    out["mean_throttle"] = float(np.mean(w["throttle"])) if len(t) else math.nan
    return out


def run_regime(df, window_start_s: float, window_end_s: float | None, airspeed_min_mps: float,
               airspeed_max_mps: float, terms: RegimeTerms | None) -> dict[str, float]:
    """The regime figures of :mod:`harness.metrics.regime` over the metrics window."""
    cols = _columns(df)
    if len(cols["time_s"]) == 0:
        return {}
    window = _window_mask(cols, window_start_s, window_end_s)
    return regime_figures(cols.__getitem__, window, airspeed_min_mps, airspeed_max_mps, terms)


def model_ranges(scenario) -> TableRanges | None:
    """The aerodynamic-table ranges of the scenario's plant: its aircraft's JSBSim model, or
    None for a plant without tables (a point mass)."""
    if not type(scenario.backend).flies_aero_tables:
        return None
    return table_ranges(aircraft_file(scenario.aircraft))


def run_validity(df, window_start_s: float, window_end_s: float | None,
                 ranges: TableRanges | None) -> dict:
    """The validity figures of :mod:`harness.metrics.validity` over the metrics window."""
    cols = _columns(df)
    if len(cols["time_s"]) == 0:
        return {}
    window = _window_mask(cols, window_start_s, window_end_s)
    return validity_figures(cols.__getitem__, window, ranges)


def run_extra(df, window_start_s: float, window_end_s: float | None) -> dict[str, float]:
    """The plug-in figures of :mod:`harness.metrics.extra` over the metrics window, after the
    built-in ones (none registered: nothing, and the summary is the table's alone)."""
    from harness.metrics.extra import extra_figures

    cols = _columns(df)
    if len(cols["time_s"]) == 0:
        return {}
    return extra_figures(cols._get, _window_mask(cols, window_start_s, window_end_s))


def check_expect(summary: Mapping, expect: Mapping[str, Mapping]) -> list[str]:
    """One line per failed ``expect`` bound (empty: all met)."""
    fails = []
    for key, bound in expect.items():
        value = summary.get(key)
        if value is None or (isinstance(value, float) and math.isnan(value)):
            fails.append(f"{key}: no value (run {summary.get('status')})")
            continue
        lo, hi = bound.get("min"), bound.get("max")
        if lo is not None and value < lo:
            fails.append(f"{key} = {value:.4g} below min {lo:g}")
        if hi is not None and value > hi:
            fails.append(f"{key} = {value:.4g} above max {hi:g}")
    return fails
