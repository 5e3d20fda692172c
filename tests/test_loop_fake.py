"""The closed loop on the point-mass fake backend: fast checks of the wiring."""

import math

import numpy as np
import pytest

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.config import scenario_from_dict

BASE = {
    "duration_s": 60,
    "leader": {"alt_m": 150, "course_deg": 30, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -20, "cross_track_m": -10, "vertical_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1, "delta_dz": 1,
                   "x_form": "normalized"},
}


def _run(data, backend=None):
    return api.run(scenario_from_dict(data), backend=backend or FakeBackend())


def test_loop_closes_the_offset_on_the_point_mass():
    res = _run(BASE)
    df = res.timeseries
    assert res.status == "ok"
    assert len(df) == 60 * 40 + 1
    # Starts 20 m behind, 10 m left, 5 m below: errors point ahead, right, up.
    assert df.error_x_m.iloc[0] == pytest.approx(20, abs=1e-6)
    assert df.error_y_m.iloc[0] == pytest.approx(10, abs=1e-6)
    assert df.error_z_m.iloc[0] == pytest.approx(5, abs=1e-6)
    tail = df[df.time_s > 40]
    for a in "xyz":
        assert tail[f"error_{a}_m"].abs().max() < 1.0, (a, tail[f"error_{a}_m"].abs().max())
    # The setpoints the loop wrote are the point's course plus the offset.
    hd = (df.leader_course_deg + df.heading_offset_deg - df.heading_setpoint_deg + 180) % 360 - 180
    assert np.abs(hd).max() < 1e-6


def test_error_rate_from_velocities_matches_the_difference_of_errors():
    df = _run(BASE).timeseries
    t = df.time_s.to_numpy()
    for a in "xyz":
        fd = np.gradient(df[f"error_{a}_m"].to_numpy(), t)
        rate = df[f"error_rate_{a}_mps"].to_numpy()
        # The point mass changes velocity smoothly: the two agree to a small fraction.
        assert np.median(np.abs(fd[5:-5] - rate[5:-5])) < 0.05, a


def test_turning_point_is_tracked_with_the_feed_forward():
    data = dict(BASE, leader={"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15},
                              "segments": [{"type": "turn", "duration_s": 60, "course_rate_deg_s": 4}]})
    df = _run(data).timeseries
    tail = df[df.time_s > 40]
    assert tail.error_y_m.abs().max() < 2.0


def test_divergence_is_reported_with_time_and_cause_and_data_kept():
    fb = FakeBackend()
    fb.fail_at_s = 12.0
    res = _run(BASE, backend=fb)
    assert res.status == "diverged"
    assert res.divergence.time_s == pytest.approx(12.0, abs=0.05)
    assert "non-finite" in res.divergence.cause
    assert res.timeseries.time_s.iloc[-1] == pytest.approx(res.divergence.time_s)
    assert len(res.timeseries) == pytest.approx(12 * 40 + 1, abs=2)
    assert res.summary["status"] == "diverged" and res.summary["diverged_at_s"] == res.divergence.time_s


def test_error_bound_divergence():
    data = dict(BASE, divergence={"max_error_m": 15})
    res = _run(data)
    assert res.status == "diverged" and "tracking error" in res.divergence.cause
    assert res.divergence.time_s == 0.0


def test_gust_is_applied_and_logged():
    data = dict(BASE, gusts=[{"direction": "lateral_from_left", "amplitude_mps": 5, "length_m": 30,
                              "start_s": 20, "reverse_s": 40}])
    df = _run(data).timeseries
    course = math.radians(30)
    # lateral_from_left on a 30 deg course blows towards 120 deg.
    at = df[(df.time_s > 25) & (df.time_s < 39)]
    assert np.allclose(at.wind_north_mps, 5 * -math.sin(course), atol=1e-9)
    assert np.allclose(at.wind_east_mps, 5 * math.cos(course), atol=1e-9)
    late = df[df.time_s > 45]
    assert np.allclose(late.wind_east_mps, -5 * math.cos(course), atol=1e-9)
    assert (df[df.time_s < 20].wind_east_mps == 0).all()


def test_same_scenario_same_csv(tmp_path):
    a, b = _run(BASE), _run(BASE)
    api.write(a, tmp_path / "a", plots=False)
    api.write(b, tmp_path / "b", plots=False)
    assert (tmp_path / "a" / "timeseries.csv").read_bytes() == (tmp_path / "b" / "timeseries.csv").read_bytes()
    assert (tmp_path / "a" / "summary.json").read_bytes() == (tmp_path / "b" / "summary.json").read_bytes()


def test_aapf_adapter_terms_are_the_libraries_terms_in_order():
    """The adapter's fast tuple equals ControllerOutput.terms(), key by key, as floats."""
    from aapf_pid import TERM_NAMES, Gains, NonlinearPID
    from harness.controllers import TrackingInput, build_controller

    sc = scenario_from_dict(BASE)
    loop = build_controller(sc.controller)
    ref = NonlinearPID(Gains(**sc.controller.gains_dict()), x_form=sc.controller.x_form)
    assert loop.term_names == TERM_NAMES
    for err in ((3.0, -2.0, 1.0), (-4.0, 0.5, -0.2), (0.0, 0.0, 0.0)):
        cmd = loop.update(TrackingInput(err, (0.3, -0.1, 0.05), 15.0, 0.02, (15.0, 0.0, 0.0), 15.0, 0.025, 0.0, 0.0))
        out = ref.update(error_m=err, error_rate_mps=(0.3, -0.1, 0.05), leader_speed_mps=15.0,
                         leader_course_rate_radps=0.02, dt_s=0.025)
        assert [float(v) for v in cmd.terms] == list(out.terms().values())
        assert (cmd.heading_offset_rad, cmd.pitch_rad, cmd.airspeed_mps) == (out.heading_offset_rad, out.pitch_rad,
                                                                             out.airspeed_mps)
