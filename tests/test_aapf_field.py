"""The potential (eq. 1), its gradient (eq. 2) and the velocity field (eq. 3) on grids."""

import math

import numpy as np
import pytest

from aapf_pid import Gains, NonlinearPID, potential, potential_gradient, velocity_field

V_L = 15.0
G = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3)
X_FORMS = ("printed", "normalized")


@pytest.mark.parametrize("x_form", X_FORMS)
@pytest.mark.parametrize("gains", [G, Gains(alpha=0.1, beta=0.3, gamma=10.0), Gains(alpha=0.0, beta=2.0)])
def test_gradient_is_the_derivative_of_the_potential(x_form, gains):
    # central differences in the paper's coordinates (r = -e_x, e_y, e_z)
    rng = np.random.default_rng(7)
    e = rng.uniform(-3.0, 3.0, size=(3, 400))
    h = 1e-5
    p_x, p_y, p_z = potential_gradient(*e, gains, V_L, x_form)

    def u(ex, ey, ez):
        return potential(ex, ey, ez, gains, V_L, x_form)

    du_dr = (u(e[0] - h, e[1], e[2]) - u(e[0] + h, e[1], e[2])) / (2 * h)  # d/dr = -d/de_x
    du_dy = (u(e[0], e[1] + h, e[2]) - u(e[0], e[1] - h, e[2])) / (2 * h)
    du_dz = (u(e[0], e[1], e[2] + h) - u(e[0], e[1], e[2] - h)) / (2 * h)
    scale = 1.0 + np.abs(p_x).max()
    np.testing.assert_allclose(du_dr, p_x, rtol=1e-6, atol=1e-6 * scale)
    np.testing.assert_allclose(du_dy, p_y, rtol=1e-6, atol=1e-6 * gains.gamma * 9)
    np.testing.assert_allclose(du_dz, p_z, rtol=1e-6, atol=1e-6 * gains.gamma * 9)


def test_potential_closed_forms():
    # zero at the origin
    assert float(potential(0.0, 0.0, 0.0, G, V_L)) == 0.0
    # deceleration, printed: U_x(1) = sqrt(alpha) V_L atan(sqrt(alpha) * 1) = sqrt(10)*15*atan(sqrt(10))
    assert float(potential(-1.0, 0.0, 0.0, G, V_L, "printed")) == pytest.approx(
        math.sqrt(10.0) * 15.0 * math.atan(math.sqrt(10.0)), rel=1e-14
    )
    # ... normalized: V_L atan(sqrt(alpha) r) / sqrt(alpha)
    assert float(potential(-1.0, 0.0, 0.0, G, V_L, "normalized")) == pytest.approx(
        15.0 * math.atan(math.sqrt(10.0)) / math.sqrt(10.0), rel=1e-14
    )
    # acceleration, printed: U_x(-2) = alpha V_L r + beta r^3 / 3 = 150 * (-2) + 10 * (-8) / 3
    assert float(potential(2.0, 0.0, 0.0, G, V_L, "printed")) == pytest.approx(-300.0 - 80.0 / 3.0, rel=1e-14)
    # y, z: gamma |e|^3 / 3, even in e
    assert float(potential(0.0, -3.0, 0.0, G, V_L)) == pytest.approx(9.0, rel=1e-14)
    assert float(potential(0.0, 0.0, 3.0, G, V_L)) == pytest.approx(9.0, rel=1e-14)
    # alpha = 0, normalized: the limit n r
    assert float(potential(-2.0, 0.0, 0.0, Gains(alpha=0.0), V_L, "normalized")) == 30.0


def test_potential_y_z_part_is_a_lyapunov_candidate_and_x_is_monotone():
    e = np.linspace(-5.0, 5.0, 101)
    u_y = potential(0.0, e, 0.0, G, V_L)
    assert (u_y >= 0).all() and u_y[50] == 0.0
    u_x = potential(-e, 0.0, 0.0, G, V_L)  # as a function of r = e (ascending)
    assert (np.diff(u_x) > 0).all()  # increasing in r: its slope P_x is the forward speed


@pytest.mark.parametrize("x_form", X_FORMS)
@pytest.mark.parametrize("course_rate", [0.0, 0.2, -1.3])
def test_grid_field_agrees_exactly_with_update_without_i_and_d(x_form, course_rate):
    # Figure 1d / 2a: the x-y plane, including r = 0 and e_y = 0 exactly, and a z offset
    ex, ey = np.meshgrid(np.linspace(-10.0, 10.0, 21), np.linspace(-8.0, 8.0, 17))
    for e_z in (0.0, -1.5):
        v_x, v_y, v_z = velocity_field(ex, ey, e_z, G, V_L, x_form, course_rate)
        assert v_x.shape == v_y.shape == v_z.shape == ex.shape
        ctrl = NonlinearPID(G, x_form)
        for i, j in np.ndindex(ex.shape):
            ctrl.reset()  # zero accumulators and zero rate on the first call
            out = ctrl.update((float(ex[i, j]), float(ey[i, j]), e_z), leader_speed_mps=V_L,
                              leader_course_rate_radps=course_rate, dt_s=0.02)  # fmt: skip
            assert out.velocity_mps == (v_x[i, j], v_y[i, j], v_z[i, j])


def test_grid_gradient_equals_update_p_terms_even_with_i_and_d_gains():
    g = Gains(alpha=3.0, beta=7.0, gamma=2.0, delta_ix1=5.0, delta_iy=5.0, delta_dx1=9.0, delta_dz=4.0)
    rng = np.random.default_rng(3)
    pts = rng.uniform(-50.0, 50.0, size=(200, 3))
    p_x, p_y, p_z = potential_gradient(pts[:, 0], pts[:, 1], pts[:, 2], g, V_L)
    ctrl = NonlinearPID(g)
    for k, e in enumerate(pts):
        out = ctrl.update(tuple(map(float, e)), (1.0, -2.0, 3.0), leader_speed_mps=V_L, dt_s=0.05)
        assert (out.p_x, out.p_y, out.p_z) == (p_x[k], p_y[k], p_z[k])


def test_field_speed_is_v_l_scaled_at_the_origin_and_points_at_the_axis():
    v_x, v_y, v_z = velocity_field(0.0, 0.0, 0.0, G, V_L, "printed")
    assert (float(v_x), float(v_y), float(v_z)) == (150.0, 0.0, 0.0)
    v_x, _, _ = velocity_field(0.0, 0.0, 0.0, G, V_L, "normalized")
    assert float(v_x) == V_L
    # lateral field points from the UAV towards the point (e_y > 0 -> V_y > 0)
    _, v_y, _ = velocity_field(0.0, np.array([-2.0, 2.0]), 0.0, G, V_L)
    assert v_y[0] < 0 < v_y[1]
