"""The baseline laws alone (baselines/): signs, hand-computed values, symmetry, anti-windup,
L1 geometry, validation, purity. No simulator."""

import json
import math
import subprocess
import sys

import pytest

from baselines import (
    LinearPID,
    LinearPidGains,
    OutputLimits,
    PursuitGains,
    PursuitL1,
    SymmetricAPF,
    SymmetricApfGains,
    l1_distance_m,
    l1_eta_rad,
    l1_lateral_accel_mps2,
    reversal_distance_m,
)
from baselines.symmetric_apf import potential, velocity

V_L = 15.0
DT = 0.025
UNIT = dict(kp_x=1.0, ki_x=0.1, kd_x=0.5, kp_y=1.0, ki_y=0.1, kd_y=0.5, kp_z=1.0, ki_z=0.1, kd_z=0.5)


def _lin(**kw):
    return LinearPID(LinearPidGains(**{**UNIT, **kw}))


# --- purity -----------------------------------------------------------------------------------


def test_import_pulls_in_nothing_forbidden():
    code = ("import json, sys\nimport baselines, baselines.linear_pid, baselines.symmetric_apf, baselines.pursuit\n"
            "print(json.dumps(sorted(sys.modules)))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    modules = json.loads(done.stdout)
    assert "baselines.pursuit" in modules
    bad = sorted(m for m in modules
                 if m.split(".")[0] in ("harness", "jsbsim", "yaml", "matplotlib", "pandas", "pydantic", "aapf_pid"))
    assert bad == [], f"baselines imported {bad}"


# --- validation -------------------------------------------------------------------------------


@pytest.mark.parametrize("cls, field, value", [
    (LinearPidGains, "kp_y", -1.0), (LinearPidGains, "ki_x", math.nan), (LinearPidGains, "i_max_y_mps", 0.0),
    (LinearPidGains, "heading_offset_max_rad", 2.0), (LinearPidGains, "kd_z", "1"),
    (SymmetricApfGains, "k", 0.0), (SymmetricApfGains, "k", math.inf),
    (PursuitGains, "l1_period_s", 0.0), (PursuitGains, "l1_damping", -0.1), (PursuitGains, "kp_x", True),
    (PursuitGains, "turn_feed_forward", 1), (PursuitGains, "heading_lead_max_rad", 3.0),
])
def test_gains_validated_on_construction_naming_field_and_value(cls, field, value):
    with pytest.raises(ValueError, match=rf"{cls.__name__}\.{field}.*{value!r}".replace("(", r"\(")
                       .replace(")", r"\)")):
        cls(**{field: value})


def test_gains_are_frozen_and_stored_as_float():
    g = LinearPidGains(kp_x=2)
    assert isinstance(g.kp_x, float)
    with pytest.raises(AttributeError):
        g.kp_x = 3.0  # type: ignore[misc]


def test_output_limits_validated():
    with pytest.raises(ValueError, match="airspeed_min_mps"):
        OutputLimits(airspeed_min_mps=20.0, airspeed_max_mps=10.0)
    with pytest.raises(ValueError, match="pitch_max_rad"):
        OutputLimits(pitch_max_rad=-0.1)


def test_bad_inputs_refused_before_state_changes():
    law = _lin()
    with pytest.raises(ValueError, match="dt_s"):
        law.update((1.0, 0.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=0.0)
    with pytest.raises(ValueError, match=r"e_y"):
        law.update((1.0, math.nan, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert law.accumulators_ms == (0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="uav_velocity"):
        PursuitL1().update((0, 0, 0), (math.inf, 0, 0), leader_speed_mps=V_L, dt_s=DT)


# --- linear PID -------------------------------------------------------------------------------


def test_linear_pid_golden_first_step():
    # Hand computation, gains kp = 1, ki = 0.1, kd = 0.5 on every axis, dt = 0.1:
    # A = e dt = (0.2, 0.1, -0.05)
    # V_x = 15 + 1*2 + 0.5*0.4 + 0.1*0.2          = 17.22
    # v_y =      1*1 + 0.5*(-0.2) + 0.1*0.1       = 0.91
    # v_z =      1*(-0.5) + 0.5*0.1 + 0.1*(-0.05) = -0.455
    out = _lin().update((2.0, 1.0, -0.5), (0.4, -0.2, 0.1), leader_speed_mps=V_L, dt_s=0.1)
    assert out.airspeed_mps == pytest.approx(17.22, abs=1e-12)
    assert out.v_y_mps == pytest.approx(0.91, abs=1e-12)
    assert out.v_z_mps == pytest.approx(-0.455, abs=1e-12)
    assert out.heading_offset_rad == pytest.approx(math.atan2(0.91, 17.22), abs=1e-12)
    assert out.pitch_rad == pytest.approx(math.atan2(-0.455, 17.22), abs=1e-12)
    assert (out.acc_x, out.acc_y, out.acc_z) == pytest.approx((0.2, 0.1, -0.05))


@pytest.mark.parametrize("error, check", [
    ((0.0, 3.0, 0.0), lambda o: o.heading_offset_rad > 0),  # point to the right: turn right
    ((0.0, -3.0, 0.0), lambda o: o.heading_offset_rad < 0),
    ((3.0, 0.0, 0.0), lambda o: o.airspeed_mps > V_L),  # point ahead: speed up
    ((-3.0, 0.0, 0.0), lambda o: o.airspeed_mps < V_L),
    ((0.0, 0.0, 3.0), lambda o: o.pitch_rad > 0),  # point above: nose up
    ((0.0, 0.0, -3.0), lambda o: o.pitch_rad < 0),
])
def test_linear_pid_signs(error, check):
    assert check(LinearPID().update(error, (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT))


def test_linear_pid_zero_error_flies_the_point():
    out = LinearPID().update((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert (out.heading_offset_rad, out.pitch_rad, out.airspeed_mps) == (0.0, 0.0, V_L)


def test_linear_pid_mirror_symmetry():
    a, b = LinearPID(), LinearPID()
    for k in range(200):
        e = (1.0 + 0.01 * k, 2.0 * math.sin(0.05 * k), 1.5 * math.cos(0.03 * k))
        r = (0.1, 0.3 * math.cos(0.05 * k), -0.2)
        oa = a.update(e, r, leader_speed_mps=V_L, dt_s=DT)
        ob = b.update((e[0], -e[1], -e[2]), (r[0], -r[1], -r[2]), leader_speed_mps=V_L, dt_s=DT)
        assert ob.heading_offset_rad == pytest.approx(-oa.heading_offset_rad, abs=1e-12)
        assert ob.pitch_rad == pytest.approx(-oa.pitch_rad, abs=1e-12)
        assert ob.airspeed_mps == pytest.approx(oa.airspeed_mps, abs=1e-12)


def test_linear_pid_finite_difference_when_no_rate():
    law = _lin(ki_x=0.0, ki_y=0.0, ki_z=0.0)
    first = law.update((1.0, 1.0, 1.0), None, leader_speed_mps=V_L, dt_s=0.1)
    assert (first.rate_x, first.rate_y, first.rate_z) == (0.0, 0.0, 0.0)
    second = law.update((1.5, 0.5, 1.0), None, leader_speed_mps=V_L, dt_s=0.1)
    assert (second.rate_x, second.rate_y, second.rate_z) == pytest.approx((5.0, -5.0, 0.0))


def test_linear_pid_no_windup_while_airspeed_saturated():
    """Conditional integration: a long stretch at the airspeed limit leaves no integral behind."""
    law = LinearPID()
    for _ in range(4000):  # 100 s, 30 m behind: V_L + kp e far above 20 m/s
        out = law.update((30.0, 0.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
        assert out.airspeed_mps == 20.0 and out.sat_x
    assert law.accumulators_ms[0] == 0.0
    back = law.update((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert back.airspeed_mps == pytest.approx(V_L)


def test_linear_pid_no_windup_while_heading_and_pitch_saturated():
    law = LinearPID()
    for _ in range(4000):
        out = law.update((0.0, 50.0, -50.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert out.heading_offset_rad == pytest.approx(math.radians(60.0))
    assert out.pitch_rad == pytest.approx(-math.radians(15.0))
    assert law.accumulators_ms[1:] == (0.0, 0.0)


def test_linear_pid_integral_contribution_bounded():
    """Below saturation the integral still stops at |ki A| = i_max."""
    g = LinearPidGains(kp_y=0.0, kd_y=0.0, ki_y=0.5, i_max_y_mps=3.0)
    law = LinearPID(g)
    for _ in range(8000):  # 200 s at 1 m: unbounded, ki A would reach 100 m/s
        out = law.update((0.0, 1.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
        assert abs(out.i_y_mps) <= 3.0 + 1e-12
    assert out.i_y_mps == pytest.approx(3.0)
    assert out.heading_offset_rad == pytest.approx(math.atan2(3.0, V_L))
    assert not out.sat_y


def test_linear_pid_outputs_always_within_limits():
    lim = OutputLimits(airspeed_min_mps=11.0, airspeed_max_mps=19.0, pitch_max_rad=0.2)
    law = LinearPID(limits=lim)
    for k in range(2000):
        e = (40 * math.sin(0.01 * k), 40 * math.cos(0.013 * k), 30 * math.sin(0.007 * k))
        out = law.update(e, None, leader_speed_mps=V_L, dt_s=DT)
        assert 11.0 <= out.airspeed_mps <= 19.0
        assert abs(out.pitch_rad) <= 0.2
        assert abs(out.heading_offset_rad) <= math.radians(60.0) + 1e-12


def test_linear_pid_reset():
    law = LinearPID()
    law.update((1.0, 1.0, 1.0), None, leader_speed_mps=V_L, dt_s=DT)
    law.reset()
    assert law.accumulators_ms == (0.0, 0.0, 0.0)
    assert law.update((2.0, 0.0, 0.0), None, leader_speed_mps=V_L, dt_s=DT).rate_x == 0.0


# --- symmetric APF ----------------------------------------------------------------------------


def test_symmetric_apf_golden():
    # k = 0.5, e = (2, 4, -2): V = (15 + 1, 2, -1); heading atan2(2, 16); pitch atan2(-1, hypot(16, 2));
    # |V| = sqrt(256 + 4 + 1) = sqrt(261) = 16.155; U = 0.25 * (4 + 16 + 4) = 6
    out = SymmetricAPF(SymmetricApfGains(k=0.5)).update((2.0, 4.0, -2.0), leader_speed_mps=V_L)
    assert (out.vel_x, out.vel_y, out.vel_z) == (16.0, 2.0, -1.0)
    assert out.heading_offset_rad == pytest.approx(math.atan2(2.0, 16.0), abs=1e-15)
    assert out.pitch_rad == pytest.approx(math.atan2(-1.0, math.hypot(16.0, 2.0)), abs=1e-15)
    assert out.airspeed_mps == pytest.approx(math.sqrt(261.0), abs=1e-12)
    assert out.potential == pytest.approx(6.0)
    assert not out.backwards


def test_symmetric_apf_field_is_feed_forward_plus_gradient():
    """V - V_L x_hat = k e = grad_e U (finite differences), the same in every direction."""
    k, h = 0.7, 1e-6
    for e in [(3.0, -1.0, 2.0), (-5.0, 2.0, 0.5), (0.1, 0.0, -4.0)]:
        v = velocity(e, k, V_L)
        for i in range(3):
            ep = list(e)
            em = list(e)
            ep[i] += h
            em[i] -= h
            grad = (potential(ep, k) - potential(em, k)) / (2 * h)
            assert v[i] - (V_L if i == 0 else 0.0) == pytest.approx(grad, rel=1e-6)
    # symmetric: |k e| depends on |e| only
    speed_345 = math.dist(velocity((3, 4, 0), k, 0), (0, 0, 0))
    assert speed_345 == pytest.approx(math.dist(velocity((0, 0, -5), k, 0), (0, 0, 0)))


@pytest.mark.parametrize("error, check", [
    ((0.0, 3.0, 0.0), lambda o: o.heading_offset_rad > 0),
    ((3.0, 0.0, 0.0), lambda o: o.airspeed_mps > V_L),
    ((0.0, 0.0, 3.0), lambda o: o.pitch_rad > 0),
])
def test_symmetric_apf_signs(error, check):
    assert check(SymmetricAPF().update(error, leader_speed_mps=V_L))


def test_symmetric_apf_mirror_symmetry():
    law = SymmetricAPF()
    for e in [(1.0, 2.0, 3.0), (-20.0, 0.5, -1.0), (-3.0, 7.0, 0.2)]:
        a = law.update(e, leader_speed_mps=V_L)
        b = law.update((e[0], -e[1], -e[2]), leader_speed_mps=V_L)
        assert b.heading_offset_rad == pytest.approx(-a.heading_offset_rad)
        assert b.pitch_rad == pytest.approx(-a.pitch_rad)
        assert b.airspeed_mps == a.airspeed_mps


def test_symmetric_apf_points_backwards_beyond_the_reversal_distance():
    """The paper's objection: ahead of the point by more than V_L / k the field points back,
    and the commanded heading flips by ~180 deg across e_y = 0."""
    k = 1.0
    d = reversal_distance_m(k, V_L)
    assert d == 15.0
    law = SymmetricAPF(SymmetricApfGains(k=k))
    inside = law.update((-(d - 1.0), 0.5, 0.0), leader_speed_mps=V_L)
    assert abs(inside.heading_offset_rad) < math.pi / 2 and not inside.backwards
    right = law.update((-(d + 5.0), 0.5, 0.0), leader_speed_mps=V_L)
    left = law.update((-(d + 5.0), -0.5, 0.0), leader_speed_mps=V_L)
    assert right.backwards and left.backwards
    assert abs(right.heading_offset_rad) > math.radians(170)
    assert math.remainder(right.heading_offset_rad - left.heading_offset_rad, math.tau) == pytest.approx(
        -2 * (math.pi - abs(right.heading_offset_rad)), abs=1e-12)  # a 1 m step in e_y: nearly a full flip


def test_symmetric_apf_outputs_clamped():
    out = SymmetricAPF(SymmetricApfGains(k=5.0)).update((10.0, 0.0, 30.0), leader_speed_mps=V_L)
    assert out.airspeed_mps == 20.0 and out.pitch_rad == pytest.approx(math.radians(15.0))
    assert out.vel_x == 65.0  # the field itself is logged unclamped


# --- pursuit (L1) -----------------------------------------------------------------------------


def test_l1_distance_as_arduplane():
    # ArduPlane: L1 = 1/pi * damping * period * V_g. Defaults 17 s, 0.75 at 20 m/s: 255/pi = 81.17 m.
    assert l1_distance_m(17.0, 0.75, 20.0) == pytest.approx(255.0 / math.pi)
    assert l1_distance_m(6.0, 0.75, 15.0) == pytest.approx(21.4859, abs=1e-4)
    assert l1_distance_m(6.0, 0.75, 0.0, minimum_m=5.0) == 5.0


def test_l1_lateral_accel_matches_park_deyst_how():
    # At damping 1/sqrt(2), K_L1 = 4 * 0.5 = 2: a = 2 V^2 / L1 sin(eta) (Park et al. 2004).
    # V = 15, L1 = 30, eta = 0.3: 2 * 225 / 30 * sin 0.3 = 15 * 0.2955202 = 4.432803
    assert l1_lateral_accel_mps2(0.3, 15.0, 30.0, 1 / math.sqrt(2)) == pytest.approx(4.432803, abs=1e-6)
    # ArduPlane's K_L1 = 4 damping^2 = 2.25 at 0.75
    assert l1_lateral_accel_mps2(0.3, 15.0, 30.0, 0.75) == pytest.approx(2.25 * 225 / 30 * math.sin(0.3))


def test_l1_eta_geometry():
    # e_y = 10 m with L1 = 20 m: the L1 point is 30 deg right of the path (asin 0.5);
    # ground course 10 deg right of the path: eta = 20 deg.
    assert l1_eta_rad(10.0, 20.0, math.radians(10.0)) == pytest.approx(math.radians(20.0))
    # Far off the path: ArduPlane's 45 deg capture angle.
    assert l1_eta_rad(100.0, 20.0, 0.0) == pytest.approx(math.radians(45.0))
    # Flying away from the path: eta limited to 90 deg.
    assert l1_eta_rad(0.0, 20.0, math.radians(-150.0)) == pytest.approx(math.pi / 2)


def test_l1_on_the_path_and_aligned_commands_nothing():
    law = PursuitL1()
    for _ in range(400):
        out = law.update((0.0, 0.0, 0.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
        assert out.eta_rad == 0.0 and out.lat_accel_mps2 == 0.0 and out.heading_offset_rad == 0.0
        assert out.airspeed_mps == V_L and out.pitch_rad == 0.0


def test_l1_feed_forward_of_a_turning_point():
    """On the path and aligned, a point turning at psi_dot asks for a = V psi_dot, and the
    heading setpoint, kept relative to the point's course, does not fall behind."""
    law = PursuitL1()
    rate = math.radians(6.0)
    out = law.update((0.0, 0.0, 0.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, leader_course_rate_radps=rate, dt_s=DT)
    assert out.lat_accel_mps2 == pytest.approx(V_L * rate)
    assert out.turn_rate_radps == pytest.approx(rate)
    assert out.heading_offset_rad == pytest.approx(PursuitGains().turn_lead_s * rate)


@pytest.mark.parametrize("error, check", [
    ((0.0, 3.0, 0.0), lambda o: o.lat_accel_mps2 > 0 and o.heading_offset_rad > 0),
    ((0.0, -3.0, 0.0), lambda o: o.lat_accel_mps2 < 0 and o.heading_offset_rad < 0),
    ((3.0, 0.0, 0.0), lambda o: o.airspeed_mps > V_L),
    ((-3.0, 0.0, 0.0), lambda o: o.airspeed_mps < V_L),
    ((0.0, 0.0, 3.0), lambda o: o.pitch_rad > 0),
])
def test_pursuit_signs(error, check):
    assert check(PursuitL1().update(error, (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT))


def test_pursuit_heading_setpoint_golden_first_step():
    # Period 6 s, damping 0.75, turn lead 1 s. e_y = 4 m, aligned at V_g = 15:
    # L1 = 0.75 * 6 * 15 / pi = 21.486 m; eta = asin(4 / 21.486);
    # a = 2.25 * 225 / 21.486 * sin(eta) = 2.25 * 225 * 4 / 21.486^2 = 4.3865 m/s^2 (below g tan 30 = 5.662);
    # omega = a / 15; heading = 0 + omega dt + turn_lead * omega.
    law = PursuitL1(PursuitGains(l1_period_s=6.0, l1_damping=0.75, turn_lead_s=1.0))
    out = law.update((0.0, 4.0, 0.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    l1 = 0.75 * 6.0 * 15.0 / math.pi
    a = 2.25 * 225.0 * 4.0 / l1 ** 2
    assert out.l1_m == pytest.approx(l1)
    assert out.lat_accel_mps2 == pytest.approx(a)
    assert out.heading_offset_rad == pytest.approx(a / 15.0 * (DT + 1.0))


def test_pursuit_mirror_symmetry():
    a, b = PursuitL1(), PursuitL1()
    for k in range(300):
        e = (2.0 * math.sin(0.02 * k), 5.0 * math.cos(0.03 * k), 1.0 * math.sin(0.01 * k))
        u = (V_L, 2.0 * math.sin(0.04 * k), 0.0)
        oa = a.update(e, u, leader_speed_mps=V_L, leader_course_rate_radps=0.05, dt_s=DT)
        ob = b.update((e[0], -e[1], -e[2]), (u[0], -u[1], 0.0), leader_speed_mps=V_L,
                      leader_course_rate_radps=-0.05, dt_s=DT)
        assert ob.heading_offset_rad == pytest.approx(-oa.heading_offset_rad, abs=1e-12)
        assert ob.pitch_rad == pytest.approx(-oa.pitch_rad, abs=1e-12)
        assert ob.airspeed_mps == pytest.approx(oa.airspeed_mps, abs=1e-12)


def test_pursuit_lateral_accel_limited_by_the_roll_limit():
    out = PursuitL1().update((0.0, 100.0, 0.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert out.lat_accel_mps2 == pytest.approx(9.80665 * math.tan(math.radians(30.0)))


def test_pursuit_heading_setpoint_cannot_run_away_from_the_course():
    """Anti-windup: an aircraft that never turns leaves the setpoint at most heading_lead_max ahead."""
    law = PursuitL1()
    lead = PursuitGains().heading_lead_max_rad
    for _ in range(2000):
        out = law.update((0.0, 50.0, 0.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
        assert abs(out.heading_offset_rad - out.course_rel_rad) <= lead + 0.6  # + turn_lead * omega_max
    # and the integrated part itself sits at the bound
    assert math.remainder(law._heading - out.course_rel_rad, math.tau) == pytest.approx(lead)


def test_pursuit_speed_and_pitch_integrators_do_not_wind_up():
    law = PursuitL1()
    for _ in range(4000):
        out = law.update((40.0, 0.0, 40.0), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert out.airspeed_mps == 20.0 and out.pitch_rad == pytest.approx(math.radians(15.0))
    assert out.acc_x == 0.0 and out.acc_z == 0.0
    # below saturation (wide output limits) the bounds hold: |ki A| <= i_max
    law = PursuitL1(PursuitGains(kp_x=0.0, kp_z=0.0), OutputLimits(airspeed_max_mps=30.0, pitch_max_rad=0.5))
    for _ in range(40000):
        out = law.update((0.5, 0.0, 0.5), (V_L, 0.0, 0.0), leader_speed_mps=V_L, dt_s=DT)
    assert out.i_x_mps == pytest.approx(PursuitGains().i_max_x_mps)
    assert out.i_z_rad == pytest.approx(PursuitGains().i_max_z_rad)
