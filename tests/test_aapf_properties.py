"""Properties over wide inputs: gains up to 1e5, errors up to 1 km, rates up to 100 m/s,
integrals accumulated over many steps. Each update is also cross-checked against the pure
reference pieces (gate, f_PID(x), rotation, setpoints) and, for P-only gains, the grid field.
"""

import math

import numpy as np
from hypothesis import given, settings, strategies as st

from aapf_pid import (
    Gains,
    NonlinearPID,
    f_pid_x,
    gate_integral,
    rotate_by_turn,
    setpoints,
    velocity_field,
)

SETTINGS = settings(max_examples=120, deadline=None)  # local: no global profile for others

GAIN_MAX = 1e5
gain = st.one_of(st.just(0.0), st.floats(1e-3, GAIN_MAX))
positive_gain = st.floats(1e-3, GAIN_MAX)
error = st.floats(-1000.0, 1000.0)
rate = st.floats(-100.0, 100.0)
x_forms = st.sampled_from(["printed", "normalized"])


@st.composite
def gains_st(draw):
    return Gains(
        alpha=draw(positive_gain), beta=draw(gain), gamma=draw(gain), epsilon=draw(st.floats(0.0, 10.0)),
        delta_ix1=draw(gain), delta_ix2=draw(gain), delta_iy=draw(gain), delta_iz=draw(gain),
        delta_dx1=draw(gain), delta_dx2=draw(gain), delta_dy=draw(gain), delta_dz=draw(gain),
    )  # fmt: skip


step_st = st.tuples(
    st.tuples(error, error, error),
    st.one_of(st.none(), st.tuples(rate, rate, rate)),
    st.floats(-1.0, 1.0),  # course rate [rad/s]
)


@st.composite
def history_st(draw):
    """A constant error held for many steps (to build large integrals), then random steps."""
    hold = draw(st.tuples(error, error, error))
    n_hold = draw(st.integers(0, 3000))
    steps = draw(st.lists(step_st, min_size=1, max_size=25))
    return hold, n_hold, steps


def check_output(out, ctrl, e, v_l, course_rate, expected_acc, prev_e, dt, given_rate):
    x_form = ctrl.x_form
    g = ctrl.gains
    values = out.as_dict()
    assert all(math.isfinite(v) for v in values.values()), values
    # forward speed positive before the rotation; the deceleration denominator >= 1
    assert out.pid_x > 0.0
    assert out.slope_x >= 0.0 and 1.0 + out.slope_x * e[0] * e[0] >= 1.0
    assert out.clamp_active == (out.slope_x_raw < 0.0)
    n = g.alpha * v_l if x_form == "printed" else v_l
    if out.accel_zone:
        assert out.pid_x >= n
    else:
        assert out.pid_x <= n
    # setpoint ranges
    assert -math.pi < out.heading_offset_rad <= math.pi
    assert -math.pi / 2 <= out.pitch_rad <= math.pi / 2
    assert out.airspeed_mps >= 0.0
    # cross-check against the reference pieces, exactly
    r = -e[0]
    assert out.accel_zone == (e[0] > 0.0)
    assert (out.acc_x, out.acc_y, out.acc_z) == expected_acc
    assert out.i_x == gate_integral(out.acc_x, r)
    assert out.i_y == gate_integral(out.acc_y, e[1])
    assert out.i_z == gate_integral(out.acc_z, e[2])
    assert out.k_i == abs(out.i_x)
    if given_rate is not None:
        assert (out.rate_x, out.rate_y, out.rate_z) == given_rate
    elif prev_e is None:
        assert (out.rate_x, out.rate_y, out.rate_z) == (0.0, 0.0, 0.0)
    else:
        assert out.rate_x == (e[0] - prev_e[0]) / dt
    assert out.k_d == (-out.rate_x if r >= 0.0 else out.rate_x)
    assert (out.pid_x, out.slope_x_raw) == f_pid_x(r, out.k_i, out.k_d, g, v_l, x_form)
    assert out.pid_y == out.p_y + g.delta_iy * out.i_y + g.delta_dy * out.rate_y
    assert out.pid_z == out.p_z + g.delta_iz * out.i_z + g.delta_dz * out.rate_z
    v_x, v_y = rotate_by_turn(out.pid_x, out.pid_y, g.epsilon * course_rate)
    assert out.velocity_mps == (v_x, v_y, out.pid_z)
    assert (out.heading_offset_rad, out.pitch_rad, out.airspeed_mps) == setpoints(*out.velocity_mps)


@SETTINGS
@given(gains_st(), x_forms, history_st(), st.floats(0.1, 100.0), st.floats(1e-3, 0.1))
def test_outputs_stay_finite_and_well_formed(gains, x_form, history, v_l, dt):
    hold, n_hold, steps = history
    ctrl = NonlinearPID(gains, x_form)
    acc = [0.0, 0.0, 0.0]
    prev = None
    seq = [(hold, None, 0.0)] * n_hold + steps
    for e, given_rate, course_rate in seq:
        out = ctrl.update(e, given_rate, leader_speed_mps=v_l, leader_course_rate_radps=course_rate, dt_s=dt)
        acc = [acc[0] + (-e[0]) * dt, acc[1] + e[1] * dt, acc[2] + e[2] * dt]
        check_output(out, ctrl, e, v_l, course_rate, tuple(acc), prev, dt, given_rate)
        prev = e


@SETTINGS
@given(gains_st(), x_forms, st.lists(step_st, min_size=1, max_size=20), st.floats(0.1, 100.0))
def test_mirrored_lateral_and_vertical_errors_mirror_the_command(gains, x_form, steps, v_l):
    a, b = NonlinearPID(gains, x_form), NonlinearPID(gains, x_form)
    for e, rate_in, course_rate in steps:
        if e[1] == 0.0 or e[2] == 0.0:
            continue  # the gate counts a zero error as positive: no mirror there
        rate_m = None if rate_in is None else (rate_in[0], -rate_in[1], -rate_in[2])
        kw = dict(leader_speed_mps=v_l, dt_s=0.02)
        oa = a.update(e, rate_in, leader_course_rate_radps=course_rate, **kw)
        ob = b.update((e[0], -e[1], -e[2]), rate_m, leader_course_rate_radps=-course_rate, **kw)
        assert ob.pid_x == oa.pid_x and ob.pid_y == -oa.pid_y and ob.pid_z == -oa.pid_z
        assert ob.pitch_rad == -oa.pitch_rad
        assert math.isclose(ob.airspeed_mps, oa.airspeed_mps, rel_tol=1e-14)
        assert math.isclose(ob.velocity_mps[1], -oa.velocity_mps[1], rel_tol=1e-12, abs_tol=1e-12 * oa.airspeed_mps)
        if abs(oa.heading_offset_rad) < math.pi - 1e-9:  # away from the +-pi seam
            assert math.isclose(ob.heading_offset_rad, -oa.heading_offset_rad, rel_tol=1e-12, abs_tol=1e-12)


@SETTINGS
@given(
    st.builds(Gains, alpha=positive_gain, beta=gain, gamma=gain, epsilon=st.floats(0.0, 10.0)),
    x_forms,
    st.lists(st.tuples(error, error, error), min_size=1, max_size=30),
    st.floats(0.1, 100.0),
    st.floats(-1.0, 1.0),
)
def test_p_only_update_equals_the_grid_field(gains, x_form, errors, v_l, course_rate):
    arr = np.array(errors)
    v_x, v_y, v_z = velocity_field(arr[:, 0], arr[:, 1], arr[:, 2], gains, v_l, x_form, course_rate)
    ctrl = NonlinearPID(gains, x_form)
    for k, e in enumerate(errors):
        out = ctrl.update(e, (3.0, -4.0, 5.0), leader_speed_mps=v_l, leader_course_rate_radps=course_rate, dt_s=0.02)
        assert out.velocity_mps == (v_x[k], v_y[k], v_z[k])
