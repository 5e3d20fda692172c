"""The closed loop on the real JSBSim model: wind, turbulence, seeds, frames."""

import math

import numpy as np
import pytest

from harness import api
from harness.config import scenario_from_dict

BASE = {
    "duration_s": 20,
    "leader": {"alt_m": 150, "course_deg": 0, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -5, "cross_track_m": 0, "airspeed_mps": 15},
    "controller": {"type": "linear_pid"},
    "metrics": {"window_start_s": 0},
}


def _run(**extra):
    return api.run(scenario_from_dict({**BASE, **extra}))


def test_turbulence_from_the_scenario_is_applied_and_seeded():
    turb = {"kind": "milspec", "windspeed_20ft_mps": 8.0, "severity": 4}
    a = _run(turbulence=turb, seed=1).timeseries
    b = _run(turbulence=turb, seed=1).timeseries
    c = _run(turbulence=turb, seed=2).timeseries
    calm = _run().timeseries
    assert a.equals(b), "same scenario and seed must fly the same"
    assert not a.wind_east_mps.equals(c.wind_east_mps), "another seed must give other turbulence"
    assert float(a.wind_east_mps.std()) > 0.05 and float(a.wind_down_mps.std()) > 0.01
    assert float(calm.wind_east_mps.abs().max()) == 0.0


def test_steady_gust_is_the_applied_wind_and_the_uav_crabs_into_it():
    """A 4 m/s wind from the west on a north-bound point: JSBSim's applied wind is the gust,
    and the UAV, holding the track, points its nose left of the course by about asin(4/15)."""
    gust = [{"direction": "lateral_from_left", "amplitude_mps": 4.0, "length_m": 15.0, "start_s": 1.0}]
    res = _run(gusts=gust, duration_s=40)
    df = res.timeseries
    late = df[df.time_s > 25]
    assert np.allclose(late.wind_east_mps, 4.0, atol=1e-6) and np.allclose(late.wind_north_mps, 0.0, atol=1e-6)
    crab = float(((late.heading_deg + 180) % 360 - 180).mean())
    expected = -math.degrees(math.asin(4.0 / float(late.airspeed_mps.mean())))
    assert crab == pytest.approx(expected, abs=2.0), (crab, expected)
    assert float(late.error_y_m.abs().max()) < 1.0


def test_point_to_the_east_gives_positive_cross_track_error_on_jsbsim():
    """Frames end to end: the UAV starts 30 m west (left) of a north-bound point."""
    res = _run(uav={"along_track_m": 0, "cross_track_m": -30, "airspeed_mps": 15}, duration_s=1)
    row = res.timeseries.iloc[0]
    assert row.error_y_m == pytest.approx(30.0, abs=1e-6) and row.error_x_m == pytest.approx(0.0, abs=1e-6)
    assert row.uav_east_m == pytest.approx(-30.0, abs=1e-6)


@pytest.mark.parametrize("name,tol_m", [("tuned_longitudinal", 0.1), ("tuned_longitudinal_normalized", 0.15)])
def test_calm_along_track_offset_is_the_analytic_equilibrium(name, tol_m):
    """Closed loop vs closed form: with no wind and no x integral the UAV settles where
    P_x = V_L (aapf_pid.equilibrium_error_x_m): -sqrt((alpha-1)/alpha) for the printed form
    (-0.784 m for alpha = 2.592; measured -0.815), 0 for the normalized one (measured 0.076)."""
    from pathlib import Path

    from aapf_pid import Gains, equilibrium_error_x_m

    path = Path(__file__).resolve().parent.parent / "scenarios" / f"{name}.yaml"
    res = api.run(path, {"gusts": [], "controller.delta_ix1": 0.0, "controller.delta_ix2": 0.0, "expect": {}})
    cfg = res.scenario.controller
    expected = equilibrium_error_x_m(Gains(**cfg.gains_dict()), 15.0, cfg.x_form)
    tail = res.timeseries[res.timeseries.time_s > 80]
    assert float(tail.error_x_m.mean()) == pytest.approx(expected, abs=tol_m), (cfg.x_form, expected)
    assert float(tail.error_x_m.std()) < 0.1
