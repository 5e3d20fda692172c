"""Figures of merit on synthetic signals with known answers."""

import math

import numpy as np
import pandas as pd
import pytest

from harness.metrics.compute import check_expect, event_figures, figures


def _frame(t, ex, ey, ez):
    n = len(t)
    z = np.zeros(n)
    return pd.DataFrame({"time_s": t, "error_x_m": ex, "error_y_m": ey, "error_z_m": ez, "roll_deg": z,
                         "heading_setpoint_deg": z, "pitch_setpoint_deg": z, "airspeed_setpoint_mps": z + 15,
                         "aileron_deg": z, "elevator_deg": z, "throttle": z + 0.5})


def test_rms_of_a_sine_and_a_constant():
    t = np.arange(0, 100, 0.025)
    df = _frame(t, np.full_like(t, 2.0), np.sin(2 * np.pi * t / 10.0), np.zeros_like(t))
    f = figures(df, [], 0.0, None, 5.0, 0.5)
    assert f["rms_error_x_m"] == pytest.approx(2.0)
    assert f["rms_error_y_m"] == pytest.approx(1 / math.sqrt(2), rel=1e-3)
    assert f["rms_error_3d_m"] == pytest.approx(math.sqrt(4 + 0.5), rel=1e-3)
    assert f["max_abs_error_y_m"] == pytest.approx(1.0, abs=1e-3)
    # The window drops the start-up transient.
    df2 = _frame(t, np.where(t < 40, 100.0, 0.0), t * 0, t * 0)
    assert figures(df2, [], 40.0, None, 5.0, 0.5)["rms_error_x_m"] == 0.0


def test_event_figures_of_a_damped_response():
    t = np.arange(0, 100, 0.01)
    # Before 50 s: steady 0.2 m. After: decays from 3.2 to 1.0 m with time constant 2 s.
    e = np.where(t < 50, 0.2, 1.0 + 2.2 * np.exp(-(t - 50) / 2.0))
    (f,) = event_figures(t, e, [50.0], float(t[-1]), 5.0, 0.5)
    assert f["steady_before"] == pytest.approx(0.2)
    assert f["final"] == pytest.approx(1.0, abs=1e-6)
    assert f["overshoot"] == pytest.approx(2.2, abs=1e-3)
    # Settles in the 0.5 m band when 2.2 exp(-T/2) = 0.5: T = 2 ln(4.4) = 2.963 s.
    assert f["settling_time"] == pytest.approx(2 * math.log(4.4), abs=0.02)


def test_unsettled_response_has_no_settling_time():
    t = np.arange(0, 100, 0.01)
    e = np.where(t < 50, 0.0, np.sin(t))  # keeps oscillating by 1 m
    (f,) = event_figures(t, e, [50.0], float(t[-1]), 5.0, 0.5)
    assert math.isnan(f["settling_time"])


def test_check_expect():
    s = {"status": "ok", "rms_error_y_m": 0.9, "max_error_3d_m": float("nan")}
    assert check_expect(s, {"rms_error_y_m": {"max": 1.0}}) == []
    assert check_expect(s, {"rms_error_y_m": {"max": 0.8, "min": None}}) == ["rms_error_y_m = 0.9 above max 0.8"]
    assert check_expect(s, {"rms_error_y_m": {"min": 1.0}}) == ["rms_error_y_m = 0.9 below min 1"]
    assert check_expect(s, {"max_error_3d_m": {"max": 1}})[0].startswith("max_error_3d_m: no value")
