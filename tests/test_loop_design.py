"""The inner-loop design formulas and the margins computation of harness/autopilot/loop_design.py:
analytic identities, hand-derived golden values, and the Ultra Stick's documented margins."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from harness.autopilot import loop_design as ld
from harness.autopilot.inner_design import _meets
from harness.core.autopilot_design import AutopilotDesign


def _poles_damping(poly: list[float]) -> tuple[float, float]:
    """(natural frequency, damping) of the complex pair or double root of a quadratic."""
    w = math.sqrt(poly[2] / poly[0])
    return w, poly[1] / (2.0 * w * poly[0])


def test_roll_design_golden_ultrastick():
    # a_phi1 20.2 1/s, a_phi2 269 1/s^2 (the Ultra Stick autopilot's header), omega 16.4, zeta 1:
    # kp = 16.4^2 / 269 = 268.96 / 269 = 0.999851; kd = (2 * 16.4 - 20.2) / 269 = 12.6 / 269 = 0.046840;
    # ki = kp * 16.4 / 10 = 1.63976 (the header's hand design: kp 1.0, kd 0.05)
    pid = ld.design_roll(20.2, 269.0, 16.4, 1.0)
    assert pid.kp == pytest.approx(0.999851, abs=1e-6)
    assert pid.kd_s == pytest.approx(0.046840, abs=1e-6)
    assert pid.ki_per_s == pytest.approx(1.63976, abs=1e-5)


def test_pitch_design_golden_ultrastick():
    # a_th1 11.8, a_th2 217, a_th3 -162, omega 23.3, zeta 0.7 (the header's design: kp 2.0, kd 0.13):
    # kp = (23.3^2 - 217) / 162 = (542.89 - 217) / 162 = 2.011667;
    # kd = (2 * 0.7 * 23.3 - 11.8) / 162 = (32.62 - 11.8) / 162 = 0.128519
    pid = ld.design_pitch(11.8, 217.0, -162.0, 23.3, 0.7)
    assert pid.kp == pytest.approx(2.011667, abs=1e-6)
    assert pid.kd_s == pytest.approx(0.128519, abs=1e-6)


def test_airspeed_design_golden():
    # a_v 0.19, b_v 5.4, omega 2, zeta 1: kp = (4 - 0.19) / 5.4 = 0.705556, ki = 4 / 5.4 = 0.740741
    pid = ld.design_airspeed(0.19, 5.4, 2.0, 1.0)
    assert (pid.kp, pid.kd_s, pid.ki_per_s) == pytest.approx((0.705556, 0.0, 0.740741), abs=1e-6)


@settings(max_examples=60, deadline=None)
@given(a1=st.floats(0.5, 50), a2=st.floats(1, 1000), w=st.floats(0.5, 40), z=st.floats(0.3, 1.5))
def test_roll_design_places_the_declared_poles(a1, a2, w, z):
    pid = ld.design_roll(a1, a2, w, z)
    if 2 * z * w <= a1:  # the airframe is more damped than asked: no negative damping gain
        assert pid.kd_s == 0.0
        return
    wn, zeta = _poles_damping([1.0, a1 + pid.kd_s * a2, pid.kp * a2])
    assert (wn, zeta) == pytest.approx((w, z), rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(t1=st.floats(0.5, 30), t2=st.floats(0, 400), t3=st.floats(-500, -1), extra=st.floats(1.05, 4),
       z=st.floats(0.3, 1.5))
def test_pitch_design_places_the_declared_poles(t1, t2, t3, extra, z):
    w = extra * math.sqrt(t2 + 1.0)
    pid = ld.design_pitch(t1, t2, t3, w, z)
    if 2 * z * w <= t1:
        assert pid.kd_s == 0.0
        return
    wn, zeta = _poles_damping([1.0, t1 + pid.kd_s * abs(t3), t2 + pid.kp * abs(t3)])
    assert (wn, zeta) == pytest.approx((w, z), rel=1e-9)


def test_pitch_bandwidth_below_the_airframes_own_is_refused():
    with pytest.raises(ValueError, match="below the airframe's own"):
        ld.design_pitch(10.0, 100.0, -50.0, 9.0, 0.7)


@settings(max_examples=60, deadline=None)
@given(yb=st.floats(-3, -0.05), nb=st.floats(1, 100), nr=st.floats(-5, 0.5), ndr=st.floats(-60, -1),
       z=st.floats(0.3, 0.95), k=st.floats(1.0, 2.0))
def test_yaw_design_gives_the_declared_dutch_roll(yb, nb, nr, ndr, z, k):
    w0_sq = nb + yb * nr
    assume(w0_sq > 0.1)  # a statically unstable dutch roll is mirrored (test below)
    g = ld.design_yaw(yb, nb, nr, ndr, z, k)
    a = np.array([[yb, -1.0], [nb + abs(ndr) * g.sideslip_gain, nr - abs(ndr) * g.yaw_damper_s]])
    poles = np.linalg.eigvals(a)
    w = math.sqrt(abs(poles[0] * poles[1]))
    zeta = -float(np.real(poles.sum())) / (2.0 * w)
    assert w == pytest.approx(g.omega_radps, rel=1e-6)
    # the sideslip gain alone (damper off) raises the frequency by the stiffening factor
    assert nb + abs(ndr) * g.sideslip_gain + yb * nr == pytest.approx(k * k * w0_sq, rel=1e-6)
    if g.yaw_damper_s > 0.0:  # else the airframe is already more damped than asked
        assert zeta == pytest.approx(z, rel=1e-6)


def test_yaw_loop_return_difference_vanishes_at_the_designed_poles():
    # Without servo, delay, integrator and washout (time constant huge), 1 + L(s) is the
    # characteristic polynomial over the open loop's: zero at the closed-loop poles.
    g = ld.design_yaw(-0.8, 28.0, -1.3, -23.0, 0.7, 1.2)
    g = ld.YawGains(g.sideslip_gain, g.yaw_damper_s, 0.0, g.omega_radps, g.zeta)
    loop = ld.yaw_loop(-0.8, 28.0, -1.3, -23.0, g, 1e9, 0.0, 0.0)
    wn, z = g.omega_radps, g.zeta
    pole = complex(-z * wn, wn * math.sqrt(1 - z * z))
    assert abs(1.0 + loop(np.array([pole]))[0]) < 1e-6


def test_an_unstable_dutch_roll_is_given_its_mirror_images_stiffness():
    # XB-70 at 89.8 m/s (rudder doublet, roll held): N_beta -1.75, the sideslip diverging at 1.3 1/s
    yb, nb, nr, ndr = -0.246, -1.75, -0.244, -0.405
    w0_sq = nb + yb * nr
    g = ld.design_yaw(yb, nb, nr, ndr, 0.7, 1.2)
    assert nb + abs(ndr) * g.sideslip_gain + yb * nr == pytest.approx(1.44 * -w0_sq, rel=1e-6)
    a = np.array([[yb, -1.0], [nb + abs(ndr) * g.sideslip_gain, nr - abs(ndr) * g.yaw_damper_s]])
    assert np.all(np.linalg.eigvals(a).real < 0.0) and g.zeta == pytest.approx(0.7, rel=1e-6)
    # the opposite data: without the loop the airframe diverges; with no stiffness there is nothing to mirror
    a0 = np.array([[yb, -1.0], [nb, nr]])
    assert np.max(np.linalg.eigvals(a0).real) > 1.0
    with pytest.raises(ValueError, match="no stiffness"):
        ld.design_yaw(-0.5, 0.5, 1.0, -20.0, 0.7)


def test_an_unstable_airframes_yaw_loop_is_stable_when_closed():
    # one denominator: the unstable root of the airframe is not left in the closed loop twice
    yb, nb, nr, ndr = -0.246, -1.75, -0.244, -0.405
    loop = ld.yaw_loop(yb, nb, nr, ndr, ld.design_yaw(yb, nb, nr, ndr, 0.7, 1.5), 1.0, 0.008, 1 / 120)
    assert ld.margins(loop).closed_loop_stable
    # the opposite data: a sideslip loop too weak to hold it leaves the closed loop unstable
    weak = ld.YawGains(0.5, 0.3, 0.0, 1.0, 0.7)
    assert not ld.margins(ld.yaw_loop(yb, nb, nr, ndr, weak, 1.0, 0.008, 1 / 120)).closed_loop_stable


def test_heading_tau_is_the_separation_over_the_roll_bandwidth():
    assert ld.heading_tau_s(16.0, 10.0) == pytest.approx(0.625)


def test_margins_of_hand_cases():
    # sqrt(2)/(s (s + 1)): |L| = 1 where w^2 (w^2 + 1) = 2, w = 1; phase -90 - 45 = -135: PM 45 deg;
    # the phase never reaches -180: no gain margin
    m = ld.margins(ct.tf([math.sqrt(2.0)], [1.0, 1.0, 0.0]))
    assert (m.crossover_radps, m.phase_margin_deg) == pytest.approx((1.0, 45.0), abs=1e-6)
    assert m.gain_margin_db == math.inf
    # 2/(s + 1)^3: phase -180 at w = sqrt(3) (3 x 60 deg), |L| = 2/8: GM 20 log10(4) = 12.04 dB;
    # |L| = 1 at (1 + w^2)^1.5 = 2, w = sqrt(2^(2/3) - 1) = 0.76642, PM = 180 - 3 atan(0.76642) = 67.598 deg
    m = ld.margins(ct.tf([2.0], [1.0, 3.0, 3.0, 1.0]))
    assert m.crossover_radps == pytest.approx(math.sqrt(2 ** (2 / 3) - 1), abs=1e-6)
    assert m.phase_margin_deg == pytest.approx(67.598, abs=1e-3)
    assert m.gain_margin_db == pytest.approx(20 * math.log10(4), abs=1e-6)
    assert m.phase_crossover_radps == pytest.approx(math.sqrt(3), abs=1e-6)
    # the delay alone: e^{-0.1 s}/s crosses at w = 1, PM = 90 - 0.1 rad = 84.27 deg; phase -180 at
    # w = pi/0.2 = 15.708 where |L| = 0.2/pi: GM 20 log10(pi/0.2) = 23.92 dB
    m = ld.margins(ld.delay(0.1) * ct.tf([1.0], [1.0, 0.0]))
    assert m.phase_margin_deg == pytest.approx(90 - math.degrees(0.1), abs=1e-6)
    assert m.gain_margin_db == pytest.approx(20 * math.log10(math.pi / 0.2), abs=1e-6)


def test_a_loop_below_unit_gain_everywhere_has_an_infinite_phase_margin_not_nan():
    # 0.5/(s + 1): |L| <= 0.5, no gain crossover; the closed loop s + 1.5 is stable
    m = ld.margins(ct.tf([0.5], [1.0, 1.0]))
    assert math.isnan(m.crossover_radps) and m.phase_margin_deg == math.inf and m.closed_loop_stable
    assert _meets(m, AutopilotDesign())


def test_an_unstable_closed_loop_is_never_met_whatever_the_crossings_say():
    # 0.5/(s - 1): no crossover either, but the closed loop s - 0.5 grows
    m = ld.margins(ct.tf([0.5], [1.0, -1.0]))
    assert m.phase_margin_deg == math.inf and not m.closed_loop_stable
    assert not _meets(m, AutopilotDesign())
    # 2/(s - 1): crosses at sqrt(3) with the closed loop s + 1 stable (a gain above 1 stabilises it)
    m = ld.margins(ct.tf([2.0], [1.0, -1.0]))
    assert m.closed_loop_stable and m.crossover_radps == pytest.approx(math.sqrt(3.0), abs=1e-6)


def test_a_loop_of_gain_zero_has_no_closed_loop_pole_to_grow():
    # a design that asks no gain (the Wright Flyer's sideslip-to-roll, k = 0): 0/(s + 1) closes to 0,
    # no pole; the rule read the largest of none and raised
    m = ld.margins(ct.tf([0.0], [1.0, 1.0]))
    assert m.closed_loop_stable and m.phase_margin_deg == math.inf
    assert not ld.closed_loop_stable(ct.tf([0.5], [1.0, -1.0]))  # a loop that does close still grows


def test_the_frame_delay_is_exact_to_the_frame_rates_nyquist_frequency():
    # the Pade approximant the margins use in place of e^{-s T}: all-pass, and its phase that of
    # the delay up to w T = pi, where a loop sampled every frame stops (1 / 120 s: 377 rad/s)
    for t in (1 / 120, 0.1):
        w = np.linspace(0.01, math.pi / t, 400)
        d = ld.delay(t)(1j * w)
        assert np.max(np.abs(np.abs(d) - 1.0)) < 1e-12
        assert np.max(np.abs(np.degrees(np.angle(d * np.exp(1j * w * t))))) < 1e-8
    assert ld.delay(0.0)(1j * 5.0) == 1.0


def test_margins_reproduce_the_ultrasticks_documented_table():
    # docs/aircraft_design.md's Ultra Stick table (its autopilot's header): the roll loop with kp 1.0,
    # kd 0.05, ki 0.5 on a_phi1 20.2 / a_phi2 269, the 50.27 rad/s servo, one 120 Hz frame:
    # crossover 12.7 rad/s, PM 68 deg, GM 19.6 dB at 73 rad/s; the pitch loop (kp 2.0, kd 0.13,
    # ki 2.5 on 11.8 / 217 / -162): 26 rad/s, 53 deg, 14.6 dB
    roll = ld.margins(ld.roll_loop(20.2, 269.0, ld.Pid(1.0, 0.05, 0.5), 1 / 50.27, 1 / 120))
    assert (round(roll.crossover_radps, 1), round(roll.phase_margin_deg), round(roll.gain_margin_db, 1)) \
        == (12.7, 68, 19.6)
    assert round(roll.phase_crossover_radps) == 73
    pitch = ld.margins(ld.pitch_loop(11.8, 217.0, -162.0, ld.Pid(2.0, 0.13, 2.5), 1 / 50.27, 1 / 120))
    assert (round(pitch.crossover_radps), round(pitch.phase_margin_deg), round(pitch.gain_margin_db, 1)) \
        == (26, 53, 14.6)


def test_more_delay_means_less_margin():
    loop = [ld.margins(ld.roll_loop(20.0, 260.0, ld.Pid(0.8, 0.03, 1.0), 0.02, t)) for t in (0.0, 1 / 120, 0.05)]
    assert loop[0].phase_margin_deg > loop[1].phase_margin_deg > loop[2].phase_margin_deg
    assert loop[0].gain_margin_db > loop[1].gain_margin_db > loop[2].gain_margin_db


@settings(max_examples=40, deadline=None)
@given(l_beta=st.floats(-200, 200), l_r=st.floats(-20, 20), n_p=st.floats(-3, 3), n_da=st.floats(-10, 10),
       a1=st.floats(1, 30), a2=st.floats(-500, 500).filter(lambda x: abs(x) > 1), n_r=st.floats(-3, 0),
       n_dr=st.floats(-50, 50).filter(lambda x: abs(x) > 0.5), v=st.floats(10, 60), span=st.floats(0.5, 15))
def test_crossfeeds_cancel_the_moments_they_are_for(l_beta, l_r, n_p, n_da, a1, a2, n_r, n_dr, v, span):
    from harness.autopilot import inner_identify as ii
    from harness.autopilot.inner_tune import GA, crossfeeds

    act = ii.Actuator(0.3, 0.0)
    plants = ii.Plants(v, 300.0, 500.0, 1 / 120, act, act, act, ii.RollPlant(a1, a2, 1.0, l_beta, l_r, n_p, n_da),
                       ii.PitchPlant(3.0, 20.0, -30.0, 1.0), ii.YawPlant(-0.5, 5.0, n_r, n_dr, 1.0), None, span)
    c = crossfeeds(plants)
    b2v = span / (2 * v)
    beta, r, p = 0.1, 0.2, 0.3
    # the autopilot's aileron (+: roll right, |a2| per rad) cancels L_b beta + L_r r
    da = c[GA.AILERON_FF_BETA.name] * beta + c[GA.AILERON_FF_R.name] * r * b2v
    assert abs(a2) * da + l_beta * beta + l_r * r == pytest.approx(0, abs=1e-9)
    # its rudder (+: yaw left, |N_dr| per rad) cancels the steady roll's yaw (the roll rate's and
    # that of the aileron holding it, a1/a2 p), the turn's yaw damping and spins the turn rate up
    dr = c[GA.RUDDER_FF_P.name] * p * b2v + c[GA.RUDDER_FF_R.name] * r * b2v
    assert -abs(n_dr) * dr + n_p * p + n_da * (a1 / a2) * p + n_r * r == pytest.approx(0, abs=1e-9)
    assert -abs(n_dr) * c[GA.RUDDER_FF_ACCEL.name] == pytest.approx(1.0)


@settings(max_examples=40, deadline=None)
@given(per_cl=st.floats(-2, 2).filter(lambda x: abs(x) > 1e-3), full=st.sampled_from([0.4, -0.4]),
       a3=st.sampled_from([-30.0, 30.0]), a1=st.floats(0.5, 30), v=st.floats(10, 60), chord=st.floats(0.1, 3))
def test_lift_feedforward_holds_the_trim_of_the_lift_and_the_turn_pitch_rate(per_cl, full, a3, a1, v, chord):
    from harness.autopilot import inner_identify as ii
    from harness.autopilot.inner_tune import GA, crossfeeds

    act, elev = ii.Actuator(0.3, 0.0), ii.Actuator(full, 0.0)
    plants = ii.Plants(v, 300.0, 500.0, 1 / 120, act, elev, None, ii.RollPlant(5.0, 50.0, 1.0),
                       ii.PitchPlant(a1, 20.0, a3, 1.0), None, None, 1.0, elevator_per_cl_rad=per_cl, chord_m=chord)
    c = crossfeeds(plants)
    # the autopilot's elevator command e [rad, + nose down] moves the surface by e sign(full) x its
    # elevator sign (+1 where + surface a3 < 0 pitches down): the surface the trims asked for
    sign = 1.0 if a3 * full < 0 else -1.0
    assert c[GA.ELEVATOR_FF_DCL.name] * sign * math.copysign(1.0, full) == pytest.approx(per_cl)
    # and the q feed-forward cancels the pitch damping of a steady q: |a3| e_up = a1 q
    q = 0.1
    assert -c[GA.ELEVATOR_FF_Q.name] * q * chord / (2 * v) * abs(a3) == pytest.approx(a1 * q)
    assert GA.ELEVATOR_FF_DCL.name not in crossfeeds(ii.Plants(v, 300.0, 500.0, 1 / 120, act, elev, None,
                                                               ii.RollPlant(5.0, 50.0, 1.0),
                                                               ii.PitchPlant(a1, 20.0, a3, 1.0), None, None, 1.0))


def _lateral(**over: float) -> ld.Lateral:
    # the Zagi's generic copy as tune identifies it at 16.6 m/s (docs/aircraft_results.md)
    base = dict(y_beta=-0.47, p_beta=0.05, n_beta=14.2, n_r=-0.34, n_p=-0.26, n_da=-0.39, a_phi1=7.36,
                a_phi2=90.1, l_beta=-15.1, l_r=0.70, airspeed_mps=16.6)
    return ld.Lateral(**{**base, **over})


ROLL = ld.Pid(1.58, 0.156, 1.88)


def test_lateral_model_holds_the_two_state_dutch_roll_where_it_decouples():
    # with no side force (Y_b = P_b = 0) and no yawing moment of roll or aileron (N_p = N_da = 0)
    # the sideslip and yaw rate are driven by the bank only: beta' = -r + (g/V) phi,
    # r' = N_b beta + N_r r, so among the modes is s^2 - N_r s + N_b: omega = sqrt(14.2) = 3.768,
    # zeta = 0.34 / (2 * 3.768) = 0.04511 (the roll and heading modes are far better damped)
    p = _lateral(y_beta=0.0, p_beta=0.0, n_p=0.0, n_da=0.0)
    a, _, _ = ld.lateral_matrices(p, ROLL, 0.0333, 0.84)
    assert ld.least_damping(a) == pytest.approx(0.04511, abs=1e-4)


def test_sideslip_to_roll_raises_the_dutch_roll_damping_of_a_rudderless_airframe():
    p = _lateral()
    a, b, c = ld.lateral_matrices(p, ROLL, 0.0333, 0.84)
    open_zeta = ld.least_damping(a)
    k, z = ld.design_sideslip_to_roll(p, ROLL, 0.0333, 0.84, 0.7)
    assert open_zeta < 0.15 and k > 0.0 and z > 2.0 * open_zeta
    assert z == pytest.approx(ld.least_damping(a - k * np.outer(b, c)))
    # the smallest gain on the grid that reaches an easier target
    k2, z2 = ld.design_sideslip_to_roll(p, ROLL, 0.0333, 0.84, 0.2)
    assert z2 >= 0.2 and k2 < k and ld.least_damping(a - (k2 - 4.0 / 160) * np.outer(b, c)) < 0.2
    m = ld.margins(ld.sideslip_roll_loop(p, ROLL, k, 0.0333, 0.84, 1.0 / 120.0))
    assert m.phase_margin_deg > 45.0 and m.gain_margin_db > 6.0


def test_pitch_plant_with_no_lift_lag_is_beards_and_the_flight_path_pole_is_the_pd_loops_slowest():
    s = np.array([0.3j, 2.0j, 11.0j])
    beard = 83.7 / (s * s + 3.45 * s + 148.0)
    assert np.allclose(ld.pitch_plant(3.45, 148.0, -83.7)(s), beard)
    # the Zagi's pitch with its lift lag z = 5.65 1/s and the PD part kp 0.72, kd 0.2: without a
    # servo the loop closes s ((s + a1)(s + z) + a2) + b (kp + kd s)(s + z) = 0
    a1, a2, b, z, kp, kd = 3.45, 148.0, 83.7, 5.65, 0.72, 0.2
    poly = np.polyadd(np.polymul([1.0, 0.0], np.polyadd(np.polymul([1.0, a1], [1.0, z]), [a2])),
                      b * np.polymul([kd, kp], [1.0, z]))
    slowest = float(np.min(np.abs(np.roots(poly))))
    assert 0.5 < slowest < 3.0  # the flight path, far below the pitch loop's 14 rad/s
    pole = ld.flight_path_pole(a1, a2, -b, z, ld.Pid(kp, kd, 1.0), 1e-3)
    assert pole == pytest.approx(slowest, rel=0.02)
    assert ld.flight_path_pole(a1, a2, -b, 0.0, ld.Pid(kp, kd, 1.0), 0.03) == math.inf


def test_a_stop_measured_one_way_leaves_the_roll_design_on_the_slope():
    """The stop is read with the command held one way (+1 over the trim), which an asymmetric
    travel shows too (the L410's elevator stops at 0.14 rad nose-down of a 0.35 rad slope): the
    roll and pitch designs stay on the slope's deflection; only the rudder's sideslip floor reads
    the stop (test_a_rudder_stop_floors_the_sideslip_gain_at_the_saturation_rule)."""
    from harness.autopilot import inner_identify as ii
    from harness.autopilot.inner_design import GA, design_loops

    def gains(aileron: ii.Actuator, elevator: ii.Actuator) -> dict[str, float]:
        plants = ii.Plants(30.0, 300.0, 540.0, 1 / 120, aileron, elevator, None,
                           ii.RollPlant(5.0, 40.0, 1.0), ii.PitchPlant(3.0, 20.0, -30.0, 1.0), None, None)
        return design_loops(plants, AutopilotDesign())[1]

    free = gains(ii.Actuator(0.35, 0.0), ii.Actuator(0.3, 0.0))
    stopped = gains(ii.Actuator(0.35, 0.0, 0.1225), ii.Actuator(0.3, 0.0, 0.1))
    assert stopped[GA.ROLL_RATE_LIMIT.name] == free[GA.ROLL_RATE_LIMIT.name]
    assert stopped == free
    # the slope itself does move the design: half the aileron, a slower bank command
    assert gains(ii.Actuator(0.175, 0.0), ii.Actuator(0.3, 0.0))[GA.ROLL_RATE_LIMIT.name] < \
        free[GA.ROLL_RATE_LIMIT.name]
