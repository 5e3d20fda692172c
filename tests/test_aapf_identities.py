"""Analytic identities of the paper's equations (Sections 2-5), as read in equations.md."""

import math

import pytest

from aapf_pid import (
    TERM_NAMES,
    ControllerOutput,
    Gains,
    NonlinearPID,
    equilibrium_error_x_m,
    f_pid_x,
    gate_integral,
    heading_setpoint_rad,
    potential_gradient,
    rotate_by_turn,
    setpoints,
    wrap_angle_rad,
    wrap_heading_rad,
)

V_L = 15.0
DT = 0.02
FULL = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3,
             delta_ix1=1.0, delta_ix2=1.0, delta_iy=1.0, delta_iz=1.0,
             delta_dx1=10.0, delta_dx2=10.0, delta_dy=10.0, delta_dz=10.0)  # fmt: skip
P_ONLY = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3)


def step(ctrl, e, rate=(0.0, 0.0, 0.0), *, v_l=V_L, course_rate=0.0, dt=DT):
    return ctrl.update(e, rate, leader_speed_mps=v_l, leader_course_rate_radps=course_rate, dt_s=dt)


def numerator(gains, x_form, v_l=V_L):
    return gains.alpha * v_l if x_form == "printed" else v_l


# --- eq. 7 / 12: f_PI(x, 0) = P_x, and the value at r = 0 ----------------------------------


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
@pytest.mark.parametrize("r", [-30.0, -1.0, -1e-3, 0.0, 1e-3, 0.5, 1.0, 30.0])
def test_f_pid_x_without_integral_and_derivative_is_p_x(x_form, r):
    p_x, _, _ = potential_gradient(-r, 0.0, 0.0, FULL, V_L, x_form)
    value, slope_raw = f_pid_x(r, 0.0, 0.0, FULL, V_L, x_form)
    assert value == float(p_x)
    assert slope_raw == (FULL.alpha if r >= 0 else FULL.beta)


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
def test_gated_out_integral_leaves_p_x_in_the_loop(x_form):
    # 20 steps 2 m behind (r = -2 < 0): A_x = -20 * 2 * 0.02 = -0.8 < 0. Then the UAV is
    # 0.5 m ahead (r = +0.5 >= 0): A_x = -0.8 + 0.01 = -0.79 < 0 disagrees with r -> I_x = 0.
    ctrl = NonlinearPID(Gains(alpha=10.0, beta=10.0, delta_ix1=5.0, delta_ix2=5.0), x_form)
    for _ in range(20):
        out = step(ctrl, (2.0, 0.0, 0.0))
    assert out.i_x == pytest.approx(-0.8) and out.k_i > 0 and out.pid_x > out.p_x
    out = step(ctrl, (-0.5, 0.0, 0.0))
    assert out.acc_x == pytest.approx(-0.79)
    assert out.i_x == 0.0 and out.k_i == 0.0
    assert out.pid_x == out.p_x


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
@pytest.mark.parametrize("e_x0", [0.0, -0.0])
def test_at_r_zero_the_x_output_is_the_numerator_whatever_i_and_d(x_form, e_x0):
    ctrl = NonlinearPID(FULL, x_form)
    for k in range(50):  # build a large integral ahead of the point (A_x > 0, kept at r = 0)
        step(ctrl, (-5.0 - k, 3.0, -2.0), (40.0, -7.0, 3.0))
    out = step(ctrl, (e_x0, 1.0, 1.0), (-90.0, 5.0, 5.0))
    assert out.k_i != 0.0 and out.k_d != 0.0
    assert out.pid_x == numerator(FULL, x_form)  # alpha V_L (printed) or V_L (normalized)
    assert f_pid_x(0.0, 123.0, -456.0, FULL, V_L, x_form)[0] == numerator(FULL, x_form)


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
@pytest.mark.parametrize("k_i,k_d", [(0.0, 0.0), (3.0, 0.0), (0.0, 2.0), (3.0, -0.1)])
def test_branches_meet_with_equal_value_and_zero_slope(x_form, k_i, k_d):
    n = numerator(FULL, x_form)

    def f(r):
        return f_pid_x(r, k_i, k_d, FULL, V_L, x_form)[0]

    assert f(0.0) == n
    assert f(-1e-300) == pytest.approx(n, rel=1e-15)  # acceleration side limit
    # one-sided difference quotients vanish linearly in h on both sides
    for h in (1e-2, 1e-3, 1e-4):
        right = (f(h) - f(0.0)) / h  # deceleration: (n/(1 + s h^2) - n)/h ~ -n s h
        left = (f(0.0) - f(-h)) / h  # acceleration: (n - (n + s h^2))/h = -s h
        bound = 2.0 * (n * 100.0 + 100.0) * h
        assert abs(right) < bound and abs(left) < bound
    # and they are O(h), not O(1): shrinking h tenfold shrinks the quotient about tenfold
    q1 = (f(1e-3) - f(0.0)) / 1e-3
    q2 = (f(1e-4) - f(0.0)) / 1e-4
    assert q2 == pytest.approx(q1 / 10.0, rel=1e-2)
    # a kink would give a nonzero limit: the quotient beyond the branch is also O(h)
    q3 = (f(0.0) - f(-1e-4)) / 1e-4
    assert abs(q3) < 1e-1


# --- conditional integral gate (eq. 8, 10, 11; Figures 3 and 4) ---------------------------


@pytest.mark.parametrize(
    "accumulator,error,expected",
    [
        (0.7, 2.0, 0.7),  # UAV on the error's side, wind pushing it away: integral acts
        (-0.7, -2.0, -0.7),  # the mirror case: acts
        (-0.7, 2.0, 0.0),  # error changed sign while A lags: switched off
        (0.7, -2.0, 0.0),  # mirror: switched off
        (0.0, 0.0, 0.0),
        (0.5, 0.0, 0.5),  # zero error counts as >= 0
        (-0.5, 0.0, 0.0),
    ],
)
def test_gate_four_cases(accumulator, error, expected):
    assert gate_integral(accumulator, error) == expected


def test_gate_in_the_loop_y_axis():
    # Figure 4: a lateral gust keeps the point to the right (e_y = +1) for 10 steps ...
    ctrl = NonlinearPID(Gains(delta_iy=2.0))
    for _ in range(10):
        out = step(ctrl, (0.0, 1.0, 0.0))
    assert out.acc_y == pytest.approx(0.2) and out.i_y == out.acc_y  # (a): I_y = A_y
    assert out.i_contrib_y == pytest.approx(0.4)
    # ... then the UAV overshoots to the right of the point: A_y still > 0, e_y < 0
    out = step(ctrl, (0.0, -0.5, 0.0))
    assert out.acc_y == pytest.approx(0.19) and out.i_y == 0.0  # (b): I_y = 0
    assert out.pid_y == out.p_y == -0.25
    # it stays there long enough for A_y to turn negative: the integral acts again
    for _ in range(30):
        out = step(ctrl, (0.0, -0.5, 0.0))
    assert out.acc_y < 0.0 and out.i_y == out.acc_y
    assert out.pid_y < out.p_y


def test_gate_in_the_loop_x_axis_integrates_r():
    # Figure 3: the UAV behind (e_x = +1, r = -1): A_x = sum r dt < 0 agrees with r < 0
    ctrl = NonlinearPID(Gains(delta_ix2=1.0))
    out = step(ctrl, (1.0, 0.0, 0.0))
    assert out.acc_x == -0.02 and out.i_x == -0.02 and out.k_i == 0.02
    assert out.accel_zone and out.zone == "acceleration"
    out = step(ctrl, (-0.01, 0.0, 0.0))  # now slightly ahead: r > 0 but A_x < 0 -> off
    assert out.i_x == 0.0 and not out.accel_zone and out.zone == "deceleration"


# --- derivative (eq. 12-15) ----------------------------------------------------------------


def test_k_d_is_the_growth_rate_of_the_along_track_error_magnitude():
    ctrl = NonlinearPID(FULL)
    # behind (e_x = 2 > 0) and falling further behind (de_x/dt = +3): |r| grows at 3 m/s
    assert step(ctrl, (2.0, 0.0, 0.0), (3.0, 0.0, 0.0)).k_d == 3.0
    # ahead (e_x = -2, r = 2) and getting further ahead (de_x/dt = -3, dr/dt = +3)
    assert step(ctrl, (-2.0, 0.0, 0.0), (-3.0, 0.0, 0.0)).k_d == 3.0
    # ahead and closing (de_x/dt = +3): |r| shrinks
    assert step(ctrl, (-2.0, 0.0, 0.0), (3.0, 0.0, 0.0)).k_d == -3.0


def test_y_z_derivative_adds():
    ctrl = NonlinearPID(Gains(delta_dy=10.0, delta_dz=4.0))
    out = step(ctrl, (0.0, 0.0, 0.0), (0.0, 0.5, -0.25))
    assert (out.d_contrib_y, out.d_contrib_z) == (5.0, -1.0)
    assert (out.pid_y, out.pid_z) == (5.0, -1.0)


def test_finite_difference_when_rate_is_none():
    ctrl = NonlinearPID(Gains())
    first = ctrl.update((1.0, 2.0, 3.0), None, leader_speed_mps=V_L, dt_s=0.5)
    assert (first.rate_x, first.rate_y, first.rate_z) == (0.0, 0.0, 0.0)
    second = ctrl.update((2.0, 1.0, 3.5), leader_speed_mps=V_L, dt_s=0.5)
    assert (second.rate_x, second.rate_y, second.rate_z) == (2.0, -2.0, 1.0)
    ctrl.reset()
    assert ctrl.accumulators_ms == (0.0, 0.0, 0.0)
    again = ctrl.update((9.0, 9.0, 9.0), leader_speed_mps=V_L, dt_s=0.5)
    assert (again.rate_x, again.rate_y, again.rate_z) == (0.0, 0.0, 0.0)
    assert again.acc_x == -4.5  # reset zeroed the accumulator: 0 + r dt = -9 * 0.5


def test_given_rate_is_used_as_is_and_still_updates_the_difference_memory():
    ctrl = NonlinearPID(Gains())
    out = ctrl.update((1.0, 0.0, 0.0), (7.0, 8.0, 9.0), leader_speed_mps=V_L, dt_s=0.1)
    assert (out.rate_x, out.rate_y, out.rate_z) == (7.0, 8.0, 9.0)
    out = ctrl.update((1.5, 0.0, 0.0), None, leader_speed_mps=V_L, dt_s=0.5)
    assert out.rate_x == 1.0  # (1.5 - 1.0) / 0.5


# --- turn rotation (eq. 3) -----------------------------------------------------------------


@pytest.mark.parametrize("epsilon,course_rate", [(0.3, 0.0), (0.0, 0.7), (0.0, 0.0)])
def test_zero_turn_angle_is_the_identity(epsilon, course_rate):
    ctrl = NonlinearPID(Gains(epsilon=epsilon, delta_iy=1.0, delta_dz=2.0))
    out = step(ctrl, (-1.2, 3.0, -0.7), (0.1, 0.2, 0.3), course_rate=course_rate)
    assert out.turn_angle_rad == 0.0
    assert out.velocity_mps == (out.pid_x, out.pid_y, out.pid_z)


@pytest.mark.parametrize("angle", [1e-6, 0.1, -0.3, 1.0, 2.5, -3.0, 3.14159, 10.0])
@pytest.mark.parametrize("v", [(1.0, 0.0), (13.0, 4.0), (2.0, -7.5), (0.0, 1.0)])
def test_rotation_preserves_norm_and_rotates_by_exactly_the_angle(angle, v):
    rx, ry = rotate_by_turn(v[0], v[1], angle)
    assert math.hypot(rx, ry) == pytest.approx(math.hypot(*v), rel=1e-14)
    turned = wrap_angle_rad(math.atan2(ry, rx) - math.atan2(v[1], v[0]))
    assert turned == pytest.approx(wrap_angle_rad(angle), abs=1e-13)


def test_turning_right_turns_the_velocity_right():
    ctrl = NonlinearPID(Gains(epsilon=0.3))
    out = step(ctrl, (0.0, 0.0, 0.0), course_rate=0.2)  # point turning right at 0.2 rad/s
    assert out.turn_angle_rad == pytest.approx(0.06)
    assert out.heading_offset_rad == pytest.approx(0.06, abs=1e-15)
    assert out.velocity_mps[1] > 0.0
    assert out.airspeed_mps == pytest.approx(out.pid_x, rel=1e-15)


# --- setpoints (eq. 16-18): directions and mirror symmetry ---------------------------------


def test_point_to_the_right_gives_a_right_heading_offset():
    out = step(NonlinearPID(P_ONLY), (0.0, 2.0, 0.0))
    assert out.heading_offset_rad > 0.0 and out.pitch_rad == 0.0


def test_point_above_gives_nose_up():
    out = step(NonlinearPID(P_ONLY), (0.0, 0.0, 2.0))
    assert out.pitch_rad > 0.0 and out.heading_offset_rad == 0.0


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
def test_point_ahead_gives_more_speed(x_form):
    speeds = [step(NonlinearPID(FULL, x_form), (e_x, 0.0, 0.0)).airspeed_mps for e_x in (-3, -1, 0, 1, 3)]
    assert speeds == sorted(speeds) and len(set(speeds)) == 5


@pytest.mark.parametrize("course_rate", [0.0, 0.25])
def test_mirrored_errors_give_mirrored_outputs(course_rate):
    a, b = NonlinearPID(FULL), NonlinearPID(FULL)
    for k in range(40):
        # no error exactly zero: there the gate counts 0 as positive, which breaks the mirror
        e = (1.0 - 0.1 * k, 2.0 * math.sin(0.3 * k + 0.1), 0.5123 - 0.05 * k)
        rate = (-0.1, 0.6 * math.cos(0.3 * k), -0.05)
        oa = step(a, e, rate, course_rate=course_rate)
        ob = step(b, (e[0], -e[1], -e[2]), (rate[0], -rate[1], -rate[2]), course_rate=-course_rate)
        assert ob.pid_x == oa.pid_x and ob.pid_y == -oa.pid_y and ob.pid_z == -oa.pid_z
        assert ob.velocity_mps[0] == pytest.approx(oa.velocity_mps[0], rel=1e-15)
        assert ob.velocity_mps[1] == pytest.approx(-oa.velocity_mps[1], rel=1e-15, abs=1e-15)
        assert ob.velocity_mps[2] == -oa.velocity_mps[2]
        assert ob.heading_offset_rad == pytest.approx(-oa.heading_offset_rad, abs=1e-15)
        assert ob.pitch_rad == -oa.pitch_rad
        assert ob.airspeed_mps == pytest.approx(oa.airspeed_mps, rel=1e-15)


def test_setpoints_helper_and_heading_wrap():
    heading, pitch, airspeed = setpoints(3.0, 4.0, 12.0)
    assert heading == math.atan2(4.0, 3.0)
    assert pitch == math.atan2(12.0, 5.0) and airspeed == 13.0
    assert setpoints(-1.0, -0.0, 0.0)[0] == math.pi  # never -pi
    assert wrap_angle_rad(-math.pi) == math.pi and wrap_angle_rad(3 * math.pi) == pytest.approx(math.pi)
    assert wrap_heading_rad(-1e-20) == 0.0 and wrap_heading_rad(-math.pi / 2) == 1.5 * math.pi
    assert heading_setpoint_rad(6.0, 0.5) == pytest.approx(6.5 - 2 * math.pi)


# --- the printed form's settling offset ----------------------------------------------------


def test_printed_form_settles_ahead_where_field_speed_is_v_l():
    # alpha V_L / (1 + alpha r^2) = V_L  <=>  1 + alpha r^2 = alpha  <=>  r = sqrt((alpha-1)/alpha)
    # alpha = 10: r = sqrt(0.9) = 0.9486833 m, the UAV ahead of the point (e_x = -r)
    e_x = equilibrium_error_x_m(P_ONLY, V_L, "printed")
    assert e_x == -math.sqrt(0.9)
    assert e_x == pytest.approx(-0.9486833, abs=1e-7)
    p_x, _, _ = potential_gradient(e_x, 0.0, 0.0, P_ONLY, V_L, "printed")
    assert float(p_x) == pytest.approx(V_L, rel=1e-14)
    # not sqrt((alpha - 1) / alpha^2) = 0.3 m: there the field is still much faster than V_L
    assert float(potential_gradient(-0.3, 0.0, 0.0, P_ONLY, V_L, "printed")[0]) > 5 * V_L


def test_printed_form_with_small_alpha_settles_behind():
    # alpha < 1: alpha V_L + beta r^2 = V_L  <=>  r = -sqrt((1 - alpha) V_L / beta)
    # Table 3 P (1a): alpha = beta = 0.1: e_x = sqrt(0.9 * 15 / 0.1) = sqrt(135) = 11.62 m
    g = Gains(alpha=0.1, beta=0.1, gamma=10.0)
    e_x = equilibrium_error_x_m(g, V_L, "printed")
    assert e_x == pytest.approx(math.sqrt(135.0), rel=1e-15)
    assert float(potential_gradient(e_x, 0.0, 0.0, g, V_L, "printed")[0]) == pytest.approx(V_L, rel=1e-14)
    assert equilibrium_error_x_m(Gains(alpha=0.5, beta=0.0), V_L, "printed") == math.inf
    assert equilibrium_error_x_m(Gains(alpha=1.0), V_L, "printed") == 0.0


def test_normalized_form_settles_on_the_point():
    assert equilibrium_error_x_m(P_ONLY, V_L, "normalized") == 0.0
    assert step(NonlinearPID(P_ONLY, "normalized"), (0.0, 0.0, 0.0)).airspeed_mps == V_L


# --- the clamp -----------------------------------------------------------------------------


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
def test_clamp_in_the_deceleration_zone(x_form):
    # ahead (r = 1) and closing fast (de_x/dt = +5, so k_D = dr/dt = -5): slope 10 - 100*5 < 0
    out = step(NonlinearPID(Gains(delta_dx1=100.0), x_form), (-1.0, 0.0, 0.0), (5.0, 0.0, 0.0))
    assert out.k_d == -5.0 and out.slope_x_raw == 10.0 - 500.0
    assert out.clamp_active and out.slope_x == 0.0
    assert out.pid_x == numerator(Gains(), x_form)  # denominator 1 + 0 r^2 = 1, not <= 0


@pytest.mark.parametrize("x_form", ["printed", "normalized"])
def test_clamp_in_the_acceleration_zone_never_brakes(x_form):
    # behind (r = -1) and catching up (de_x/dt = -5, k_D = -5): slope 10 - 100*5 < 0
    out = step(NonlinearPID(Gains(delta_dx2=100.0), x_form), (1.0, 0.0, 0.0), (-5.0, 0.0, 0.0))
    assert out.clamp_active and out.slope_x == 0.0
    assert out.pid_x == numerator(Gains(), x_form)  # never below the speed at r = 0


def test_no_clamp_when_the_slope_stays_positive():
    out = step(NonlinearPID(Gains(delta_dx1=1.0)), (-1.0, 0.0, 0.0), (5.0, 0.0, 0.0))
    assert not out.clamp_active and out.slope_x == out.slope_x_raw == 5.0
    assert out.pid_x == 150.0 / 6.0


# --- the result object and input validation ------------------------------------------------


def test_terms_dict_and_names():
    out = step(NonlinearPID(FULL), (1.0, 2.0, 3.0), (0.1, 0.2, 0.3), course_rate=0.1)
    terms = out.terms()
    assert tuple(terms) == TERM_NAMES == ControllerOutput.term_names()
    assert all(type(v) is float for v in terms.values())
    for key in ("term_p_x", "term_p_y", "term_p_z", "term_i_x", "term_acc_x", "term_pid_x",
                "term_i_contrib_y", "term_d_contrib_z", "term_slope_x_raw", "term_clamp_active",
                "term_accel_zone", "term_k_i", "term_k_d", "term_heading_offset_rad"):  # fmt: skip
        assert key in terms
    assert terms["term_vel_y"] == out.velocity_mps[1]
    assert terms["term_accel_zone"] == 1.0 and terms["term_clamp_active"] == 0.0
    assert out.as_dict()["p_y"] == out.p_y == terms["term_p_y"]
    assert len(TERM_NAMES) == len(set(TERM_NAMES))


def test_output_is_immutable():
    out = step(NonlinearPID(P_ONLY), (1.0, 0.0, 0.0))
    with pytest.raises(AttributeError):
        out.pid_x = 0.0  # type: ignore[misc]
    assert not hasattr(out, "__dict__")


@pytest.mark.parametrize("dt", [0.0, -0.02, math.nan, math.inf])
def test_bad_dt_is_refused(dt):
    with pytest.raises(ValueError, match=rf"dt_s must be finite and > 0, got {dt!r}"):
        step(NonlinearPID(P_ONLY), (1.0, 0.0, 0.0), dt=dt)


@pytest.mark.parametrize("v_l", [-1.0, math.nan, math.inf])
def test_bad_leader_speed_is_refused(v_l):
    with pytest.raises(ValueError, match="leader_speed_mps"):
        step(NonlinearPID(P_ONLY), (1.0, 0.0, 0.0), v_l=v_l)


def test_non_finite_inputs_are_refused_before_state_changes():
    ctrl = NonlinearPID(FULL)
    step(ctrl, (1.0, 1.0, 1.0))
    before = ctrl.accumulators_ms
    with pytest.raises(ValueError, match=r"error_m\[1\] \(e_y\) must be finite, got nan"):
        step(ctrl, (1.0, math.nan, 1.0))
    with pytest.raises(ValueError, match=r"error_rate_mps\[2\]"):
        step(ctrl, (1.0, 1.0, 1.0), (0.0, 0.0, math.inf))
    with pytest.raises(ValueError, match="leader_course_rate_radps"):
        step(ctrl, (1.0, 1.0, 1.0), course_rate=math.nan)
    assert ctrl.accumulators_ms == before


def test_each_zone_uses_its_own_x_gains():
    # delta_Ix1 / delta_Dx1 act only in the deceleration zone, delta_Ix2 / delta_Dx2 only in the
    # acceleration zone (equations.md: the paper's delta_Ix2 in eq. 12's first branch means delta_Ix1)
    g = Gains(alpha=10.0, beta=10.0, delta_ix1=1.0, delta_ix2=100.0, delta_dx1=2.0, delta_dx2=200.0)
    ahead = step(NonlinearPID(g), (-1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), dt=1.0)
    # r = 1: A_x = 1, k_I = 1 ; dr/dt = +1, k_D = 1 ; slope = 10 + 1*1 + 2*1 = 13
    assert (ahead.i_contrib_x, ahead.d_contrib_x, ahead.slope_x_raw) == (1.0, 2.0, 13.0)
    behind = step(NonlinearPID(g), (1.0, 0.0, 0.0), (1.0, 0.0, 0.0), dt=1.0)
    # r = -1: A_x = -1, k_I = 1 ; de_x/dt = +1, k_D = 1 ; slope = 10 + 100 + 200 = 310
    assert (behind.i_contrib_x, behind.d_contrib_x, behind.slope_x_raw) == (100.0, 200.0, 310.0)


def test_zero_error_counts_as_positive_in_the_loop():
    ctrl = NonlinearPID(Gains(delta_iy=1.0, delta_iz=1.0))
    step(ctrl, (0.0, 1.0, -1.0), dt=1.0)  # A_y = 1, A_z = -1
    out = step(ctrl, (0.0, 0.0, 0.0), dt=1.0)  # zero error: A_y >= 0 agrees, A_z < 0 does not
    assert (out.i_y, out.i_z) == (1.0, 0.0)
    assert (out.pid_y, out.pid_z) == (1.0, 0.0)
