"""The regime figures and the regime (harness/metrics/regime.py) on signals with known answers,
each rule fed the opposite data; and the ahead trap on the real Ultra Stick model."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from harness.controllers.registry import RegimeTerms, build_controller, controller_spec, controller_types
from harness.metrics.regime import (
    ACROSS_KEY,
    REGIMES,
    THRESHOLDS,
    RegimeThresholds,
    capture_time_s,
    classify,
    regime_figures,
    worst,
)

ROOT = Path(__file__).resolve().parent.parent


def _cols(n: int = 400, **over):
    """A straight flight north at 15 m/s with the point: 40 Hz, every column the figures read."""
    t = np.arange(n) / 40.0
    cols = {"time_s": t, "airspeed_setpoint_mps": np.full(n, 15.0), "heading_offset_deg": np.zeros(n),
            "leader_course_deg": np.zeros(n), "leader_speed_mps": np.full(n, 15.0), "uav_north_m": 15.0 * t,
            "uav_east_m": np.zeros(n), "term_vx": np.full(n, 15.0), "term_vy": np.zeros(n),
            "term_ax": np.linspace(0.0, 7.0, n), "error_x_m": np.zeros(n), "error_y_m": np.zeros(n),
            "error_z_m": np.zeros(n)}
    cols.update(over)
    return cols


TERMS = RegimeTerms(velocity_x="term_vx", velocity_y="term_vy", x_integral="term_ax")


def _figs(cols, terms=TERMS, start=0):
    window = np.arange(len(cols["time_s"])) >= start
    return regime_figures(cols.__getitem__, window, 10.0, 20.0, terms)


def test_fractions_and_end_values_of_known_signals():
    n = 400
    sp = np.full(n, 15.0)
    sp[:100] = 20.0  # a quarter at the maximum (>= counts: the law's |V| is logged unclamped)
    sp[100:120] = 25.0
    sp[-40:] = 10.0  # a tenth at the minimum
    off = np.zeros(n)
    off[::4] = 95.0  # a quarter beyond 80 deg, either sign
    off[1::4] = -81.0
    off[2::4] = 80.0  # exactly 80 is not beyond
    vy = np.where(np.arange(n) < 200, 20.0, -1.0)  # the first half |V_y| > |V_x| = 15
    f = _figs(_cols(airspeed_setpoint_mps=sp, heading_offset_deg=off, term_vy=vy))
    assert f["airspeed_setpoint_at_max_fraction"] == pytest.approx(120 / 400)
    assert f["airspeed_setpoint_at_min_fraction"] == pytest.approx(40 / 400)
    assert f[ACROSS_KEY] == pytest.approx(0.5)
    assert f["vy_exceeds_vx_fraction"] == pytest.approx(0.5)
    assert f["x_integral_end_m_s"] == 7.0  # the last sample of the whole run, not of the window
    assert f["along_track_speed_excess_mps"] == pytest.approx(0.0, abs=1e-9)


def test_the_window_restricts_the_fractions():
    sp = np.full(400, 20.0)
    sp[200:] = 15.0
    f = _figs(_cols(airspeed_setpoint_mps=sp), start=200)
    assert f["airspeed_setpoint_at_max_fraction"] == 0.0


def test_along_track_excess_of_a_uav_outrunning_a_turning_point():
    # The point flies course 30 deg at 15 m/s; the UAV 18 m/s along it plus 5 m/s across it:
    # its speed along the course exceeds the point's by 3 m/s whatever it does across.
    n = 400
    t = np.arange(n) / 40.0
    c = math.radians(30.0)
    north = 18.0 * t * math.cos(c) - 5.0 * t * math.sin(c)
    east = 18.0 * t * math.sin(c) + 5.0 * t * math.cos(c)
    f = _figs(_cols(uav_north_m=north, uav_east_m=east, leader_course_deg=np.full(n, 30.0)))
    assert f["along_track_speed_excess_mps"] == pytest.approx(3.0, abs=1e-9)
    f = _figs(_cols(uav_north_m=12.0 * t))  # the opposite: falls back at 3 m/s
    assert f["along_track_speed_excess_mps"] == pytest.approx(-3.0, abs=1e-9)


def test_a_controller_without_the_terms_has_no_such_figures():
    f = _figs(_cols(), terms=RegimeTerms(x_integral="term_ax"))
    assert math.isnan(f["vy_exceeds_vx_fraction"]) and f["x_integral_end_m_s"] == 7.0
    f = _figs(_cols(), terms=None)
    assert math.isnan(f["vy_exceeds_vx_fraction"]) and math.isnan(f["x_integral_end_m_s"])


def _regime_inputs(across: float, at_max: float, at_min: float = 0.0, max_err: float = 1.0) -> dict[str, float]:
    return {ACROSS_KEY: across, "airspeed_setpoint_at_max_fraction": at_max,
            "airspeed_setpoint_at_min_fraction": at_min, "max_error_3d_m": max_err}


def test_classify_each_rule_and_its_opposite():
    T = THRESHOLDS
    # trapped: across the course for a quarter and at a limit for half the window (the two
    # limits add: the Ultra Stick's Table 2 PID 3c is at the maximum 48 % and the minimum 16 %)
    assert classify("ok", _regime_inputs(T.trapped_across_fraction, 0.35, 0.15, 300.0)) == "trapped"
    assert classify("ok", _regime_inputs(T.trapped_across_fraction - 0.01, 1.0, 0.0, 300.0)) == "limit_cycle"
    assert classify("ok", _regime_inputs(1.0, T.trapped_at_limit_fraction - 0.01, 0.0, 300.0)) == "limit_cycle"
    # not trapped: the error bound decides between a limit cycle and tracking
    assert classify("ok", _regime_inputs(0.1, 0.6, 0.3, T.limit_cycle_error_m + 0.1)) == "limit_cycle"
    assert classify("ok", _regime_inputs(0.1, 0.6, 0.3, T.limit_cycle_error_m - 0.1)) == "tracking"
    # a trapped run is trapped however small its error (the trap, not its size, is the regime)
    assert classify("ok", _regime_inputs(1.0, 1.0, 0.0, 2.0)) == "trapped"
    assert classify("diverged", _regime_inputs(0.0, 0.0)) == "diverged"


def test_thresholds_are_one_frozen_object():
    with pytest.raises(AttributeError):
        THRESHOLDS.limit_cycle_error_m = 1.0  # type: ignore[misc]
    strict = RegimeThresholds(trapped_across_fraction=0.9)
    assert classify("ok", _regime_inputs(0.5, 1.0, 0.0, 300.0), strict) == "limit_cycle"
    assert ACROSS_KEY == f"heading_offset_beyond_{THRESHOLDS.across_course_deg:g}deg_fraction"


def test_worst_regime():
    assert worst(["tracking", "trapped", "limit_cycle"]) == "trapped"
    assert worst(["tracking", "tracking"]) == "tracking"
    assert worst(list(REGIMES)) == "diverged"


@pytest.mark.parametrize("name", controller_types())
def test_every_controller_names_terms_it_logs(name):
    spec = controller_spec(name)
    loop = build_controller(spec.config(type=name))
    for term in (spec.regime_terms.velocity_x, spec.regime_terms.velocity_y, spec.regime_terms.x_integral):
        assert term is None or term in loop.term_names, (name, term)


def test_summary_carries_the_regime_and_its_figures_on_the_point_mass():
    from harness import api

    res = api.run(ROOT / "scenarios" / "tuned_longitudinal.yaml", {"backend.type": "point_mass"})
    s = res.summary
    assert s["regime"] == "tracking", {k: s[k] for k in (ACROSS_KEY, "max_error_3d_m")}
    assert s["x_integral_end_m_s"] == res.column("term_acc_x")[-1]
    assert 0.0 <= s["airspeed_setpoint_at_max_fraction"] <= 1.0


def test_the_ultra_stick_with_the_paper_gains_is_trapped_ahead():
    """The ahead trap on the real model: Table 3's PID 3c gains, i.e.
    scenarios/longitudinal.yaml, on the Ultra Stick 25e. Measured (2026-12-17): airspeed
    setpoint at its maximum 98.7 % of the window, heading offset beyond 80 deg 100 %, the x
    accumulator 18,601 m s at the end, the UAV 3.35 m/s faster along track than the point."""
    from harness import api

    s = api.run(ROOT / "scenarios" / "longitudinal.yaml", {"aircraft": "ultrastick25e"}).summary
    assert s["regime"] == "trapped"
    assert s["airspeed_setpoint_at_max_fraction"] > 0.9
    assert s[ACROSS_KEY] > 0.9 and s["vy_exceeds_vx_fraction"] > 0.9
    assert s["x_integral_end_m_s"] > 10_000.0
    assert s["along_track_speed_excess_mps"] > 2.0  # ahead and outrunning the point


def test_capture_time_is_the_first_sample_after_the_last_one_outside_the_band():
    t = np.arange(10.0)
    e = np.array([200.0, 80.0, 30.0, 6.0, 4.0, 5.5, 3.0, 1.0, 0.5, 0.2])
    assert capture_time_s(t, e, 5.0) == 6.0  # 5.5 m at 5 s was the last excursion
    assert capture_time_s(t, np.ones(10), 5.0) == 0.0  # inside from the start
    assert math.isnan(capture_time_s(t, np.r_[np.ones(9), 6.0], 5.0))  # out at the end: never captured
    assert math.isnan(capture_time_s(t[:0], e[:0], 5.0))


def _capture_run(settle_s: float, oscillate: bool = False, n: int = 6000):
    """150 s at 40 Hz: a 200 m start closing to 0 at ``settle_s``, then 0 (or a 40 m weave)."""
    t = np.arange(n) / 40.0
    e = np.where(t < settle_s, 200.0 * (1.0 - t / settle_s), 0.0)
    if oscillate:
        e = e + 40.0 * (np.sin(0.3 * t) > 0.0)
    return _cols(n, error_x_m=e)


@pytest.mark.parametrize("settle_s, oscillate, regime", [
    (40.0, False, "tracking"),  # a capture that settles with most of the window left
    (140.0, False, "limit_cycle"),  # inside the band only in the last tenth: not shown to hold
    (40.0, True, "limit_cycle"),  # the same start with a sustained 40 m weave after it
])
def test_a_capture_that_settles_is_not_a_limit_cycle(settle_s, oscillate, regime):
    cols = _capture_run(settle_s, oscillate)
    f = _figs(cols, terms=None)
    e3 = np.abs(cols["error_x_m"])
    f.update(max_error_3d_m=float(e3.max()), window_start_s=0.0, window_end_s=float(cols["time_s"][-1]))
    assert f["max_error_3d_m"] > THRESHOLDS.limit_cycle_error_m
    assert classify("ok", f) == regime
    if regime == "tracking":
        assert f["capture_time_s"] == pytest.approx(settle_s - 5.0 / 200.0 * settle_s, abs=0.05)
