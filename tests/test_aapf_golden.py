"""Golden values computed by hand; each step of the arithmetic is written next to the check.

Numbers quoted to 6+ digits were evaluated from the closed-form expression next to them;
the assertions compare against the expression itself, the digits are for the reader.
"""

import math

import pytest

from aapf_pid import Gains, NonlinearPID

REL = 1e-12


def test_p_only_deceleration_printed():
    # Table 2 P (1b): alpha = beta = 10, gamma = 1, epsilon = 0.3; V_L = 15 m/s.
    ctrl = NonlinearPID(Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3), x_form="printed")
    out = ctrl.update((-1.0, 2.0, -0.5), (0.0, 0.0, 0.0),
                      leader_speed_mps=15.0, leader_course_rate_radps=0.0, dt_s=0.02)  # fmt: skip
    # r = -e_x = 1 >= 0: deceleration zone
    assert not out.accel_zone
    # P_x = alpha V_L / (1 + alpha r^2) = 10 * 15 / (1 + 10 * 1) = 150 / 11 = 13.636364
    assert out.p_x == pytest.approx(150.0 / 11.0, rel=REL)
    # P_y = gamma sgn(e_y) e_y^2 = 1 * (+1) * 4 = 4 ;  P_z = 1 * (-1) * 0.25 = -0.25
    assert (out.p_y, out.p_z) == (4.0, -0.25)
    # all deltas 0 and psi_L_dot = 0: V = PID = P = (150/11, 4, -0.25)
    assert out.velocity_mps == pytest.approx((150.0 / 11.0, 4.0, -0.25), rel=REL)
    # eq. 16: atan2(4, 150/11) = atan(44/150) = 0.285329 rad (right of the course)
    assert out.heading_offset_rad == pytest.approx(math.atan(44.0 / 150.0), rel=REL)
    # |V_xy| = sqrt(22500/121 + 1936/121) = sqrt(24436)/11 = 14.210926
    # eq. 17: atan2(-0.25, sqrt(24436)/11) = -atan(2.75 / sqrt(24436)) = -0.0175903 rad
    assert out.pitch_rad == pytest.approx(-math.atan(2.75 / math.sqrt(24436.0)), rel=REL)
    # eq. 18: sqrt(24436/121 + 1/16) = sqrt((24436*16 + 121)/1936) = sqrt(391097)/44 = 14.213125
    assert out.airspeed_mps == pytest.approx(math.sqrt(391097.0) / 44.0, rel=REL)


def test_pi_x_acceleration_with_turn_printed():
    # Table 3 PI (2b): alpha = beta = 1, gamma = 10, epsilon = 0.3, delta_Ix1 = delta_Ix2 = 1.
    g = Gains(alpha=1.0, beta=1.0, gamma=10.0, epsilon=0.3, delta_ix1=1.0, delta_ix2=1.0)
    ctrl = NonlinearPID(g, x_form="printed")
    kw = dict(leader_speed_mps=15.0, leader_course_rate_radps=0.5, dt_s=0.5)
    out = ctrl.update((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), **kw)
    # r = -2 < 0: acceleration zone
    assert out.accel_zone
    # A_x = 0 + r dt = -2 * 0.5 = -1 ; r < 0 and A_x < 0 agree: I_x = -1 ; k_I = |I_x| = 1
    assert (out.acc_x, out.i_x, out.k_i) == (-1.0, -1.0, 1.0)
    # k_D = sign(r) dr/dt = 0 (rates given as zero)
    # slope = beta + delta_Ix2 k_I + delta_Dx2 k_D = 1 + 1 + 0 = 2
    assert (out.slope_x_raw, out.slope_x, out.clamp_active) == (2.0, 2.0, False)
    # P_x = alpha V_L + beta r^2 = 15 + 1*4 = 19 ; PID_x = 15 + 2*4 = 23
    assert (out.p_x, out.pid_x) == (19.0, 23.0)
    # a = epsilon psi_L_dot = 0.3 * 0.5 = 0.15 rad ; PID_y = 0
    # V = (23 cos 0.15, 23 sin 0.15, 0) = (22.741735, 3.437077, 0)
    assert out.turn_angle_rad == pytest.approx(0.15, rel=REL)
    assert out.velocity_mps == pytest.approx((23.0 * math.cos(0.15), 23.0 * math.sin(0.15), 0.0), rel=REL)
    # heading offset = a = 0.15 rad, pitch 0, airspeed = 23
    assert out.heading_offset_rad == pytest.approx(0.15, rel=REL)
    assert (out.pitch_rad, out.airspeed_mps) == (0.0, pytest.approx(23.0, rel=REL))
    # second step, same error: A_x = -2, k_I = 2, slope = 1 + 2 = 3, PID_x = 15 + 3*4 = 27
    out = ctrl.update((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), **kw)
    assert (out.k_i, out.slope_x, out.pid_x) == (2.0, 3.0, 27.0)


def test_pid_y_with_finite_difference_normalized():
    # gamma = 1, delta_Iy = 1, delta_Dy = 10 (Table 2 PID (3c) lateral gains); normalized x.
    g = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3, delta_iy=1.0, delta_dy=10.0)
    ctrl = NonlinearPID(g, x_form="normalized")
    out = ctrl.update((0.0, 1.0, 0.0), (0.0, -0.5, 0.0), leader_speed_mps=15.0, dt_s=0.1)
    # r = -0.0 >= 0: deceleration branch; normalized: P_x = V_L / (1 + 10 * 0) = 15
    assert out.pid_x == 15.0
    # A_y = 1 * 0.1 = 0.1 ; e_y >= 0 and A_y >= 0: I_y = 0.1
    # PID_y = P_y + dIy I_y + dDy de_y/dt = 1 + 0.1 + 10 * (-0.5) = -3.9
    assert out.pid_y == pytest.approx(-3.9, rel=REL)
    # heading = atan2(-3.9, 15) = -0.254368 rad (left), airspeed = sqrt(225 + 15.21) = 15.498710
    assert out.heading_offset_rad == pytest.approx(math.atan2(-3.9, 15.0), rel=REL)
    assert out.airspeed_mps == pytest.approx(math.sqrt(240.21), rel=REL)
    # step 2 without a rate: de_y/dt = (0.8 - 1) / 0.1 = -2
    out = ctrl.update((0.0, 0.8, 0.0), None, leader_speed_mps=15.0, dt_s=0.1)
    assert out.rate_y == pytest.approx(-2.0, rel=REL)
    # A_y = 0.1 + 0.8 * 0.1 = 0.18 ; P_y = 0.64 ; PID_y = 0.64 + 0.18 + 10 * (-2) = -19.18
    assert out.acc_y == pytest.approx(0.18, rel=REL)
    assert out.pid_y == pytest.approx(-19.18, rel=REL)


def test_clamp_then_release_figure_11_gains_printed():
    # Figure 11: alpha = beta = gamma = 10, every delta_I = 1, every delta_D = 10; V_L = 15.
    g = Gains(alpha=10.0, beta=10.0, gamma=10.0, epsilon=0.3,
              delta_ix1=1.0, delta_ix2=1.0, delta_iy=1.0, delta_iz=1.0,
              delta_dx1=10.0, delta_dx2=10.0, delta_dy=10.0, delta_dz=10.0)  # fmt: skip
    ctrl = NonlinearPID(g, x_form="printed")
    out = ctrl.update((-2.0, 0.0, 0.0), (1.5, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.02)
    # r = 2 >= 0 (UAV 2 m ahead): A_x = 2 * 0.02 = 0.04 = I_x ; k_I = 0.04
    assert out.k_i == pytest.approx(0.04, rel=REL)
    # dr/dt = -de_x/dt = -1.5 ; k_D = sign(r) dr/dt = -1.5 (closing in)
    assert out.k_d == -1.5
    # slope = alpha + dIx1 k_I + dDx1 k_D = 10 + 0.04 - 15 = -4.96 < 0 -> clamped to 0
    assert out.slope_x_raw == pytest.approx(-4.96, rel=REL)
    assert out.clamp_active and out.slope_x == 0.0
    # PID_x = alpha V_L / (1 + 0 * r^2) = 150 ; P_x = 150 / (1 + 10 * 4) = 150/41 = 3.658537
    assert out.pid_x == 150.0
    assert out.p_x == pytest.approx(150.0 / 41.0, rel=REL)
    # step 2, slower closing: A_x = 0.08, k_D = -0.5: slope = 10 + 0.08 - 5 = 5.08
    # PID_x = 150 / (1 + 5.08 * 4) = 150 / 21.32 = 7.035647
    out = ctrl.update((-2.0, 0.0, 0.0), (0.5, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.02)
    assert not out.clamp_active
    assert out.slope_x == pytest.approx(5.08, rel=REL)
    assert out.pid_x == pytest.approx(150.0 / 21.32, rel=REL)
