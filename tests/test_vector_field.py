"""The vector-field path follower: analytic identities of the field, properties over wide
inputs, the configuration, and the closed loop on the JSBSim Zagi."""

import importlib.util
import math
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from baselines import OutputLimits
from harness.controllers import build_controller, controller_types
from harness.controllers.vector_field import VectorField, VectorFieldConfig, VectorFieldGains, field_course_rad

ROOT = Path(__file__).resolve().parent.parent
DT_S = 0.025
NO_I = VectorFieldGains(ki_y_radpms=0.0, ki_x=0.0, ki_z=0.0, turn_lead_s=0.0)


def _step(law, e=(0.0, 0.0, 0.0), speed=15.0, rate=0.0, crab=0.0):
    return law.update(e, leader_speed_mps=speed, leader_course_rate_radps=rate, crab_rad=crab, dt_s=DT_S)


def test_on_the_path_and_aligned_the_offset_is_zero():
    out = _step(VectorField())
    assert out.heading_offset_rad == 0.0 and out.field_rad == 0.0
    assert out.pitch_rad == 0.0 and out.airspeed_mps == 15.0


def test_far_from_the_path_the_field_tends_to_chi_inf():
    g = VectorFieldGains()
    for sign in (1.0, -1.0):
        assert field_course_rad(sign * 1e9, g.chi_inf_rad, g.k_path_per_m) == pytest.approx(sign * g.chi_inf_rad,
                                                                                           rel=1e-6)
        out = _step(VectorField(NO_I), (0.0, sign * 1e5, 0.0))
        assert out.heading_offset_rad == pytest.approx(sign * g.chi_inf_rad, rel=1e-4)  # 1 - 2/(pi k e_y)
    # the UAV left of the path (e_y > 0) turns right; at e_y = 1/k_path the field is chi_inf / 2
    assert field_course_rad(1.0 / g.k_path_per_m, g.chi_inf_rad, g.k_path_per_m) == pytest.approx(g.chi_inf_rad / 2)


@pytest.mark.parametrize("ey", [0.3, 4.0, 25.0, 400.0])
def test_the_law_is_odd_in_e_y(ey):
    a, b = VectorField(), VectorField()
    for _ in range(50):
        pa, pb = _step(a, (2.0, ey, 1.0), rate=0.05, crab=0.1), _step(b, (2.0, -ey, 1.0), rate=-0.05, crab=-0.1)
    assert pa.heading_offset_rad == -pb.heading_offset_rad and pa.acc_y == -pb.acc_y
    assert pa.pitch_rad == pb.pitch_rad and pa.airspeed_mps == pb.airspeed_mps


def test_the_cross_track_integral_is_clamped_and_does_not_wind_up_against_the_offset_clamp():
    g = VectorFieldGains(ki_y_radpms=0.05, i_max_y_rad=math.radians(20.0))
    law = VectorField(g)
    for _ in range(4000):  # 100 s at a constant 3 m
        out = _step(law, (0.0, 3.0, 0.0))
    assert out.i_y_rad == pytest.approx(g.i_max_y_rad)
    assert out.heading_offset_rad == pytest.approx(field_course_rad(3.0, g.chi_inf_rad, g.k_path_per_m)
                                                   + g.i_max_y_rad)
    # far out, the field plus the integral would pass the offset clamp: the integral stops
    # below its own bound, where field + integral meet the clamp, and stays there
    g = VectorFieldGains(ki_y_radpms=0.001, i_max_y_rad=math.radians(80.0))
    law = VectorField(g)
    for _ in range(4000):
        out = _step(law, (0.0, 500.0, 0.0))
    frozen = out.i_y_rad
    for _ in range(100):
        out = _step(law, (0.0, 500.0, 0.0))
    assert out.i_y_rad == frozen < g.i_max_y_rad
    assert out.field_rad + frozen <= g.heading_offset_max_rad
    assert out.heading_offset_rad == pytest.approx(g.heading_offset_max_rad, abs=0.001 * 500 * DT_S)


def test_turn_feed_forward_and_crab_are_added():
    g = VectorFieldGains(turn_lead_s=1.5)
    out = _step(VectorField(g), rate=0.1, crab=0.2)
    assert out.heading_offset_rad == pytest.approx(0.15 + 0.2)
    out = _step(VectorField(VectorFieldGains(crab_correction=False)), crab=0.2)
    assert out.heading_offset_rad == 0.0


@settings(max_examples=300, deadline=None)
@given(e=st.tuples(*[st.floats(-1e5, 1e5, allow_nan=False)] * 3), speed=st.floats(0, 40),
       rate=st.floats(-1, 1), crab=st.floats(-1.5, 1.5), steps=st.integers(1, 30))
def test_outputs_stay_inside_the_limits_and_finite(e, speed, rate, crab, steps):
    lim = OutputLimits()
    law = VectorField(limits=lim)
    for _ in range(steps):
        out = _step(law, e, speed, rate, crab)
    assert all(math.isfinite(float(v)) for v in out)
    assert abs(out.heading_offset_rad) <= law.gains.heading_offset_max_rad
    assert abs(out.pitch_rad) <= lim.pitch_max_rad
    assert lim.airspeed_min_mps <= out.airspeed_mps <= lim.airspeed_max_mps
    assert abs(out.i_y_rad) <= law.gains.i_max_y_rad + 1e-12
    assert abs(out.i_x_mps) <= law.gains.i_max_x_mps + 1e-12


@pytest.mark.parametrize("bad, field", [({"k_path_per_m": 0.0}, "k_path_per_m"),
                                        ({"chi_inf_rad": math.pi / 2}, "chi_inf_rad"),
                                        ({"ki_y_radpms": -1.0}, "ki_y_radpms"),
                                        ({"crab_correction": 1}, "crab_correction")])
def test_gains_are_validated_on_construction(bad, field):
    with pytest.raises(ValueError, match=field):
        VectorFieldGains(**bad)


def test_config_in_degrees_becomes_the_gains_in_radians():
    cfg = VectorFieldConfig(type="vector_field", chi_inf_deg=45, i_max_y_deg=10)
    g = cfg.gains()
    assert g.chi_inf_rad == pytest.approx(math.pi / 4) and g.i_max_y_rad == pytest.approx(math.radians(10))
    assert VectorFieldConfig(type="vector_field").gains() == VectorFieldGains()
    assert "vector_field" in controller_types()
    loop = build_controller(VectorFieldConfig(type="vector_field"))
    assert loop.term_names[0] == "term_field_rad"


@pytest.mark.skipif(importlib.util.find_spec("jsbsim") is None, reason="jsbsim not installed")
def test_closed_loop_on_the_zagi_lateral_gust():
    """scenarios/lateral.yaml with the defaults: measured 0.537 m RMS 3-D, 2.01 m maximum from
    40 s (aapf-run ... --set controller.type=vector_field); bounds x1.3."""
    from harness import api

    res = api.run(ROOT / "scenarios" / "lateral.yaml", {"controller.type": "vector_field", "expect": {}})
    assert res.status == "ok"
    assert res.summary["regime"] == "tracking"
    assert res.summary["rms_error_3d_m"] < 0.537 * 1.3
    assert res.summary["max_error_3d_m"] < 2.01 * 1.3
