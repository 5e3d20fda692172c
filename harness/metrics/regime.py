"""The regime of a run: which of four behaviours the figures say it is in (docs/metrics.md).

``tracking``, ``limit_cycle``, ``trapped`` or ``diverged``, decided by :func:`classify` from
the regime figures of :func:`regime_figures` and the run's status, with the thresholds of
:data:`THRESHOLDS` (declared once, here; docs/metrics.md gives the reason for each). A claim
compares runs only where every compared run is ``tracking`` (harness/metrics/claims.py).

A controller says which of its logged terms are its velocity command's along-track and
cross-track components and its x integral (``ControllerSpec.regime_terms``); the figures it
has no term for are NaN. Pure functions of the time series.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

REGIMES = ("tracking", "limit_cycle", "trapped", "diverged")
"""The regimes, from the best to the worst (a formation's regime is its worst follower's)."""


@dataclass(frozen=True, slots=True)
class RegimeThresholds:
    """Where one regime ends and the next begins (the reasons: docs/metrics.md, "Regime")."""

    across_course_deg: float = 80.0  # |heading offset| beyond this: the command points across the course
    trapped_across_fraction: float = 0.25  # of the window across the course, and ...
    trapped_at_limit_fraction: float = 0.5  # ... of the window with the airspeed command at a limit: trapped
    limit_cycle_error_m: float = 25.0  # not trapped, max 3-D error over the window beyond this: limit cycle ...
    capture_band_m: float = 5.0  # ... unless the 3-D error came inside this band for good (a capture) ...
    capture_hold_fraction: float = 1.0 / 3.0  # ... at least this fraction of the window before its end


THRESHOLDS = RegimeThresholds()
ACROSS_KEY = "heading_offset_beyond_80deg_fraction"  # a summary key: the threshold in its name
assert ACROSS_KEY == f"heading_offset_beyond_{THRESHOLDS.across_course_deg:g}deg_fraction"


class RegimeTerms(Protocol):
    """What a controller's registration names (harness.controllers.registry.RegimeTerms)."""

    @property
    def velocity_x(self) -> str | None: ...

    @property
    def velocity_y(self) -> str | None: ...

    @property
    def x_integral(self) -> str | None: ...


def _fraction(mask: np.ndarray) -> float:
    return float(np.mean(mask)) if len(mask) else math.nan


def regime_figures(col: Callable[[str], np.ndarray], window: np.ndarray, airspeed_min_mps: float,
                   airspeed_max_mps: float, terms: RegimeTerms | None,
                   thresholds: RegimeThresholds = THRESHOLDS) -> dict[str, float]:
    """The regime figures (docs/metrics.md): ``col(name)`` gives a whole column, ``window``
    the mask of the metrics window's rows; the airspeed limits are the scenario's [m/s]."""
    sp = col("airspeed_setpoint_mps")[window]
    offset = col("heading_offset_deg")[window]
    out = {
        "airspeed_setpoint_at_max_fraction": _fraction(sp >= airspeed_max_mps),
        "airspeed_setpoint_at_min_fraction": _fraction(sp <= airspeed_min_mps),
        ACROSS_KEY: _fraction(np.abs(offset) > thresholds.across_course_deg),
        "vy_exceeds_vx_fraction": math.nan,
        "x_integral_end_m_s": math.nan,
        "along_track_speed_excess_mps": _along_track_excess(col, window),
        "capture_time_s": capture_time_s(col("time_s")[window], _error_3d(col, window), thresholds.capture_band_m),
    }
    if terms is not None and terms.velocity_x and terms.velocity_y:
        vx, vy = col(terms.velocity_x)[window], col(terms.velocity_y)[window]
        out["vy_exceeds_vx_fraction"] = _fraction(np.abs(vy) > np.abs(vx))
    if terms is not None and terms.x_integral:
        acc = col(terms.x_integral)
        out["x_integral_end_m_s"] = float(acc[-1]) if len(acc) else math.nan
    return out


def _error_3d(col: Callable[[str], np.ndarray], window: np.ndarray) -> np.ndarray:
    ex, ey, ez = (col(f"error_{a}_m")[window] for a in "xyz")
    return np.sqrt(ex * ex + ey * ey + ez * ez)


def capture_time_s(t: np.ndarray, error_3d_m: np.ndarray, band_m: float) -> float:
    """The time [s] from which the 3-D error stays inside ``band_m`` to the last sample: the
    first sample after the last one outside the band (the first sample when none is); NaN
    when the last sample is outside (never captured) or there is none."""
    if len(t) == 0:
        return math.nan
    outside = np.flatnonzero(error_3d_m > band_m)
    if len(outside) == 0:
        return float(t[0])
    last = int(outside[-1])
    return float(t[last + 1]) if last + 1 < len(t) else math.nan


def captured(figures: dict[str, float], thresholds: RegimeThresholds = THRESHOLDS) -> bool:
    """Whether the run came inside the capture band for good with at least
    ``capture_hold_fraction`` of the window left: a transient that settles, not a cycle."""
    t_c = figures.get("capture_time_s", math.nan)
    t0, t1 = figures.get("window_start_s", math.nan), figures.get("window_end_s", math.nan)
    if not (math.isfinite(t_c) and math.isfinite(t0) and math.isfinite(t1)) or t1 <= t0:
        return False
    return t1 - t_c >= thresholds.capture_hold_fraction * (t1 - t0) - 1e-9


def _along_track_excess(col: Callable[[str], np.ndarray], window: np.ndarray) -> float:
    """Mean over the window of the UAV's ground speed along the point's course minus the
    point's speed [m/s] (positive: the UAV outruns the point). Positions differenced from
    each sample to the next, projected on the course at the first of the two."""
    t = col("time_s")
    if len(t) < 2:
        return math.nan
    dt = np.diff(t)
    c = np.radians(col("leader_course_deg")[:-1])
    along = (np.diff(col("uav_north_m")) * np.cos(c) + np.diff(col("uav_east_m")) * np.sin(c)) / dt
    excess = along - col("leader_speed_mps")[:-1]
    sel = window[:-1]
    return float(np.mean(excess[sel])) if sel.any() else math.nan


def classify(status: str, figures: dict[str, float], thresholds: RegimeThresholds = THRESHOLDS) -> str:
    """The regime of a run from its status and figures (docs/metrics.md, "Regime").

    ``diverged``: the run was stopped. ``trapped``: the heading command points across the
    course for at least ``trapped_across_fraction`` of the window *and* the airspeed command
    sits at a limit for at least ``trapped_at_limit_fraction`` of it (the ahead trap of eq.
    16-18: V_x near 0, |V| ~ |V_y|). ``limit_cycle``: not trapped, the 3-D error exceeds
    ``limit_cycle_error_m`` in the window, and the run was not :func:`captured` (a large start
    that settles inside ``capture_band_m`` with a third of the window left is a capture, and
    tracks). ``tracking``: anything else.
    """
    if status != "ok":
        return "diverged"
    T = thresholds
    across = figures.get(ACROSS_KEY, math.nan)
    at_limit = (figures.get("airspeed_setpoint_at_max_fraction", math.nan)
                + figures.get("airspeed_setpoint_at_min_fraction", math.nan))
    if across >= T.trapped_across_fraction and at_limit >= T.trapped_at_limit_fraction:
        return "trapped"
    if figures.get("max_error_3d_m", math.nan) > T.limit_cycle_error_m and not captured(figures, T):
        return "limit_cycle"
    return "tracking"


def worst(regimes: list[str]) -> str:
    """The worst of some regimes (in :data:`REGIMES` order); ``tracking`` for none."""
    return max(regimes, key=REGIMES.index, default="tracking")
