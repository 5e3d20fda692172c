"""The Ultra Stick 25e model (aircraft/ultrastick25e/) and its autopilot, on JSBSim.

Oracles independent of JSBSim: the trims must satisfy the source's own force and moment
balance (UASLab/OpenFlight ParamDef_UltraStick25e.m, beta = 0 column, numbers transcribed
below, not read from the model), the propeller's thrust and power the source's wind-tunnel
polynomials, the servos the source's rate and position limits; the autopilot must reach
its setpoints within the paper's limits, turn left as it turns right, hold a heading in
a crosswind, and stay bounded in turbulence.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
import yaml

from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend
from harness.core.aircraft import aircraft_names

ROOT = Path(__file__).resolve().parent.parent
G = 9.80665
RHO_SL = 1.225
LBF_N = 4.4482216152605

# ParamDef_UltraStick25e.m ("AVL Model")
MASS_KG, S_M2, CBAR_M, SPAN_M = 1.793, 0.3093671232, 0.2530602, 1.26365
THRUST_BELOW_CG_M = 0.027170888  # CG z 0.027171 m, propeller hub z 0 (note 5 of the model)
# beta = 0 column of the rows 10, 14, 16, 20 m/s: trim alpha and elevator, CL_tot and the
# alpha / elevator derivatives of CL and Cm (Cm_tot = 0 at the source's trim)
SRC = {
    10.0: dict(alpha=0.297027113421403, de=-0.409139210587885, cl=0.92827, cla=3.601323, clde=0.488045449892435,
               cma=-1.826516, cmde=-1.16327621145411),
    14.0: dict(alpha=0.145447013214947, de=-0.187855197912831, cl=0.47361, cla=3.879728, clde=0.522021847143693,
               cma=-1.697075, cmde=-1.24956365540081),
    16.0: dict(alpha=0.110665917348279, de=-0.141178810529195, cl=0.3626, cla=3.918981, clde=0.526720101063766,
               cma=-1.668415, cmde=-1.26171036065759),
    20.0: dict(alpha=0.0704217663899436, de=-0.0886550465526032, cl=0.23207, cla=3.951496, clde=0.530673509850168,
               cma=-1.635532, cmde=-1.27196630519043),
}
# Cl_daL - Cl_daR at 14 and 16 m/s (roll power of the differential aileron)
CL_DA_14_16 = (2 * 0.108690093736317, 2 * 0.10966412198804)
# APC 12x6E, AEM wind tunnel (polyval order), D = 0.3048 m
CT = (-0.4314, 1.08, -0.896, 0.1089, 0.0604)
CP = (0.5054, -0.5304, 0.0412, 0.01664, 0.0223)
PROP_D_M = 0.3048
MOTOR_FULL_W = 174.46 + 70.135 - 4.39
SERVO_RATE_RADPS, SERVO_LIMIT_RAD = math.radians(150.0), math.radians(25.0)

RUDDER_POS = jp.Prop("fcs/rudder-pos-rad", "rad", "rudder, + trailing edge left")
PAPER = Limits(math.radians(30.0), math.radians(15.0), 10.0, 20.0)


@pytest.fixture
def us():
    """A fresh JSBSim backend on the Ultra Stick 25e."""
    return JSBSimBackend(aircraft="ultrastick25e")


def _ic(v=15.0, heading_deg=0.0):
    return InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=300.0, heading_rad=math.radians(heading_deg),
                             airspeed_mps=v)


def _isa_density(alt_m: float) -> float:
    t = 288.15 - 0.0065 * alt_m
    return RHO_SL * (t / 288.15) ** 4.2559


def _source_row(v: float) -> dict[str, float]:
    """The source's beta = 0 row at ``v``, linear in airspeed between its rows (as JSBSim's tables)."""
    if v in SRC:
        return SRC[v]
    lo, hi = max(k for k in SRC if k < v), min(k for k in SRC if k > v)
    w = (v - lo) / (hi - lo)
    return {k: (1 - w) * SRC[lo][k] + w * SRC[hi][k] for k in SRC[lo]}


def _polyval(c, x):
    y = 0.0
    for a in c:
        y = y * x + a
    return y


def _finite(states) -> bool:
    """Every field of every state is finite (AircraftState is a flat record of floats)."""
    names = [f.name for f in dataclasses.fields(states[0])]
    return all(math.isfinite(getattr(s, n)) for s in states for n in names)


def _wrap_deg(x: float) -> float:
    return (x + 180.0) % 360.0 - 180.0


def _fly(b, seconds, probe=None):
    states, probes = [], []
    for _ in range(int(round(seconds / b.dt_s))):
        b.step()
        states.append(b.state())
        if probe is not None:
            probes.append(probe())
    return states, probes


def _settle(states, err, band):
    last = None
    for s, e in zip(states, err):
        if abs(e) > band:
            last = s.time_s
    if last is None:
        return 0.0
    return math.inf if last == states[-1].time_s else last


def test_every_catalogued_property_exists(us):
    missing = []
    for name, prop in vars(jp).items():
        if isinstance(prop, jp.Prop) and not name.startswith("IC_"):
            try:
                us.get_property(prop)
            except ValueError:
                missing.append(prop.name)
    assert not missing, f"properties missing from the ultrastick25e model: {missing}"
    us.get_property(RUDDER_POS)


@pytest.mark.parametrize("v", [10.0, 15.0, 20.0])
def test_trim_satisfies_the_sources_force_and_moment_balance(us, v):
    """Lift = weight (gamma = 0) and zero pitching moment, from the source's CL and Cm
    derivatives at the trimmed alpha and elevator; tolerance 1 % of the weight, Cm 2e-3
    (0.1 deg of elevator)."""
    lim = dataclasses.replace(PAPER, pitch_limit_rad=math.radians(20.0))
    rep = us.initialize(_ic(v), lim)
    assert rep.ok, rep.message
    assert 0.0 < rep.throttle < 1.0
    a, de = rep.alpha_rad, us.get_property(jp.ELEVATOR_POS)
    assert rep.pitch_rad == pytest.approx(a, abs=1e-3)  # level
    r = _source_row(v)
    cl0 = r["cl"] - r["cla"] * r["alpha"] - r["clde"] * r["de"]
    cm0 = -r["cma"] * r["alpha"] - r["cmde"] * r["de"]
    qbar = 0.5 * _isa_density(300.0) * v * v
    thrust = us.get_property(jp.THRUST) * LBF_N
    cl = cl0 + r["cla"] * a + r["clde"] * de
    lift = cl * qbar * S_M2 + thrust * math.sin(a)
    figures = f"{v} m/s: alpha {math.degrees(a):.2f} deg, de {math.degrees(de):.2f} deg, CL {cl:.4f}, T {thrust:.2f} N"
    assert lift == pytest.approx(MASS_KG * G, rel=0.01), figures + f", lift {lift:.2f} N vs {MASS_KG * G:.2f} N"
    cm = cm0 + r["cma"] * a + r["cmde"] * de + thrust * THRUST_BELOW_CG_M / (qbar * S_M2 * CBAR_M)
    assert abs(cm) < 2e-3, figures + f", Cm {cm:.2e}"
    # and the source's own trim (no thrust, sea level) is close: within 1.5 deg of alpha
    assert math.degrees(abs(a - r["alpha"])) < 1.5, figures


def test_trim_is_monotone_and_the_propeller_follows_the_wind_tunnel_data(us):
    lim = dataclasses.replace(PAPER, pitch_limit_rad=math.radians(20.0))
    reps = []
    for v in (10.0, 15.0, 20.0):
        reps.append(us.initialize(_ic(v), lim))
        rpm, thrust = us.get_property(jp.PROPELLER_RPM), us.get_property(jp.THRUST) * LBF_N
        n = rpm / 60.0
        # JSBSim's propeller sees the axial (body x) air velocity, V cos(alpha) at beta = 0
        j = v * math.cos(reps[-1].alpha_rad) / (n * PROP_D_M)
        rho = _isa_density(300.0)
        t_src = _polyval(CT, j) * rho * n**2 * PROP_D_M**4
        p_src = _polyval(CP, j) * rho * n**3 * PROP_D_M**5
        assert thrust == pytest.approx(t_src, rel=0.02), (v, j, thrust, t_src)
        # steady state: the propeller absorbs the motor's power (throttle = power fraction)
        assert p_src == pytest.approx(reps[-1].throttle * MOTOR_FULL_W, rel=0.03), (v, j, p_src, reps[-1].throttle)
    alphas = [r.alpha_rad for r in reps]
    elev = [r.elevator_norm for r in reps]
    assert alphas[0] > alphas[1] > alphas[2] > 0, alphas
    assert elev[0] < elev[1] < elev[2] < 0, elev
    assert reps[0].throttle < reps[1].throttle < reps[2].throttle, [r.throttle for r in reps]


def test_servo_rate_and_position_limits(us):
    us.initialize(_ic(15.0), PAPER)
    us.set_property(jp.AP_ENGAGE, 0.0)
    de0 = us.get_property(jp.ELEVATOR_POS)
    us.set_property(jp.PITCH_TRIM_CMD, 0.0)
    us.set_property(jp.ELEVATOR_CMD, 1.0)  # full nose-down
    us.step_many(6)  # 0.05 s
    moved = us.get_property(jp.ELEVATOR_POS) - de0
    assert 0.0 < moved <= SERVO_RATE_RADPS * 6 * us.dt_s * (1 + 1e-6), moved
    assert moved > 0.8 * SERVO_RATE_RADPS * 6 * us.dt_s, moved  # rate limited, not lag limited
    us.step_many(60)
    assert us.get_property(jp.ELEVATOR_POS) == pytest.approx(SERVO_LIMIT_RAD, abs=1e-3)


def test_trim_pitch_at_10_mps_is_above_the_papers_pitch_limit(us):
    """At 10 m/s the source airframe flies level at 16.7 deg of pitch, above the paper's
    15 deg limit: the autopilot then descends (documented); with a 20 deg limit it holds."""
    rep = us.initialize(_ic(10.0), PAPER)
    assert math.degrees(rep.pitch_rad) > 15.0
    states, _ = _fly(us, 20.0)
    assert states[-1].alt_m < 300.0 - 3.0
    us.initialize(_ic(10.0), dataclasses.replace(PAPER, pitch_limit_rad=math.radians(20.0)))
    states, _ = _fly(us, 20.0)
    assert max(abs(s.alt_m - 300.0) for s in states) < 1.0
    assert max(abs(s.airspeed_mps - 10.0) for s in states) < 0.3


@pytest.mark.parametrize("v", [15.0, 20.0])
def test_hands_off_60s_stays_straight_and_level(us, v):
    rep = us.initialize(_ic(v), PAPER)
    assert rep.ok, rep.message
    states, _ = _fly(us, 60.0)
    dalt = max(abs(s.alt_m - 300.0) for s in states)
    dv = max(abs(s.airspeed_mps - v) for s in states)
    roll = max(abs(math.degrees(s.roll_rad)) for s in states)
    beta = max(abs(math.degrees(s.beta_rad)) for s in states)
    s = states[-1]
    assert dalt < 2.0 and dv < 0.5 and roll < 2.0 and beta < 1.0, (dalt, dv, roll, beta)
    assert s.north_m == pytest.approx(60.0 * v, rel=0.01) and abs(s.east_m) < 5.0, (s.north_m, s.east_m)


@pytest.mark.parametrize(
    "v, step_deg, roll_limit_deg",
    [(15.0, 90.0, 30.0), (15.0, -90.0, 30.0), (20.0, 90.0, 30.0), (15.0, 90.0, 20.0), (15.0, 10.0, 30.0)],
)
def test_heading_steps_reach_the_setpoint_within_the_roll_limit(us, v, step_deg, roll_limit_deg):
    rep = us.initialize(_ic(v), dataclasses.replace(PAPER, roll_limit_rad=math.radians(roll_limit_deg)))
    us.set_setpoints(heading_rad=math.radians(step_deg), pitch_rad=rep.pitch_rad, airspeed_mps=v)
    states, cmds = _fly(us, 15.0, lambda: us.get_property(jp.AP_ROLL_CMD))
    err = [_wrap_deg(math.degrees(s.heading_rad) - step_deg) for s in states]
    settle = _settle(states, err, 3.0)
    max_roll = max(abs(math.degrees(s.roll_rad)) for s in states)
    overshoot = max(0.0, max(e * math.copysign(1.0, step_deg) for e in err))
    figures = (f"{step_deg:+.0f} deg at {v} m/s, limit {roll_limit_deg}: settle {settle:.2f} s, overshoot "
               f"{overshoot:.2f} deg, max|roll| {max_roll:.2f} deg, "
               f"max|dalt| {max(abs(s.alt_m - 300) for s in states):.2f} m")
    # the turn rate at the bank limit sets the pace: (g/V) tan(limit)
    t_min = math.radians(abs(step_deg)) / (G / v * math.tan(math.radians(roll_limit_deg)))
    assert settle < t_min + 2.0, figures
    assert overshoot < 1.0 and abs(err[-1]) < 0.5, figures
    assert max(abs(math.degrees(c)) for c in cmds) <= roll_limit_deg + 1e-9, figures
    assert max_roll <= roll_limit_deg, figures
    assert max(abs(s.alt_m - 300.0) for s in states) < 2.0, figures
    # coordinated: the rudder crossfeeds and sideslip PI keep the sideslip small (source's
    # dutch roll alone, 0.18 damping, would swing it by more than 5 deg on turn entry)
    assert max(abs(math.degrees(s.beta_rad)) for s in states) < 4.0, figures


def test_left_and_right_45_deg_steps_mirror_each_other(us):
    fig = {}
    for step in (45.0, -45.0):
        rep = us.initialize(_ic(15.0), PAPER)
        us.set_setpoints(heading_rad=math.radians(step), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
        states, _ = _fly(us, 10.0)
        err = [_wrap_deg(math.degrees(s.heading_rad) - step) for s in states]
        sgn = math.copysign(1.0, step)
        fig[step] = (_settle(states, err, 1.0), max(0.0, max(e * sgn for e in err)),
                     max(math.degrees(s.roll_rad) * sgn for s in states), max(abs(s.alt_m - 300.0) for s in states))
    (s_r, o_r, r_r, a_r), (s_l, o_l, r_l, a_l) = fig[45.0], fig[-45.0]
    text = f"right {fig[45.0]}, left {fig[-45.0]} (settle s, overshoot deg, max bank deg, max dalt m)"
    assert abs(s_r - s_l) < 0.2 and abs(o_r - o_l) < 0.3 and abs(r_r - r_l) < 0.5 and abs(a_r - a_l) < 0.3, text


@pytest.mark.parametrize("step_deg", [5.0, -5.0])
def test_pitch_steps_settle(us, step_deg):
    rep = us.initialize(_ic(15.0), PAPER)
    target = math.degrees(rep.pitch_rad) + step_deg
    us.set_setpoints(heading_rad=0.0, pitch_rad=math.radians(target), airspeed_mps=15.0)
    states, _ = _fly(us, 10.0)
    pitch = [math.degrees(s.pitch_rad) for s in states]
    err = [p - target for p in pitch]
    overshoot = max(0.0, max(e * math.copysign(1.0, step_deg) for e in err))
    tail = pitch[-int(3.0 / us.dt_s):]
    figures = f"pitch step {step_deg:+} deg: settle {_settle(states, err, 0.5):.2f} s, overshoot {overshoot:.2f} deg"
    assert _settle(states, err, 0.5) < 2.0, figures
    assert overshoot < 1.0, figures
    assert max(tail) - min(tail) < 0.1, figures


@pytest.mark.parametrize("v1", [18.0, 12.0])
def test_airspeed_steps_settle(us, v1):
    rep = us.initialize(_ic(15.0), PAPER)
    us.set_setpoints(heading_rad=0.0, pitch_rad=rep.pitch_rad, airspeed_mps=v1)
    states, thr = _fly(us, 15.0, lambda: us.get_property(jp.THROTTLE_POS))
    err = [s.airspeed_mps - v1 for s in states]
    overshoot = max(0.0, max(e * math.copysign(1.0, v1 - 15.0) for e in err))
    figures = f"15 -> {v1} m/s: settle {_settle(states, err, 0.3):.2f} s, overshoot {overshoot:.2f} m/s"
    assert _settle(states, err, 0.3) < 5.0, figures
    assert overshoot < 0.3, figures
    assert 0.0 <= min(thr) and max(thr) <= 1.0


def test_setpoints_beyond_the_limits_give_the_limits(us):
    us.initialize(_ic(15.0), PAPER)
    us.set_setpoints(heading_rad=math.radians(170.0), pitch_rad=math.radians(40.0), airspeed_mps=35.0)
    states, cmds = _fly(us, 3.0, lambda: us.get_property(jp.AP_ROLL_CMD))
    assert math.degrees(us.get_property(jp.AP_PITCH_CMD)) == pytest.approx(15.0, abs=1e-9)
    assert us.get_property(jp.AP_AIRSPEED_CMD) == pytest.approx(20.0, abs=1e-9)
    assert max(math.degrees(c) for c in cmds) == pytest.approx(30.0, abs=1e-9)
    assert max(abs(math.degrees(s.roll_rad)) for s in states) <= 30.0
    # wings level again, pitch held at the limit: the clipped command overshoots by < 1 deg
    us.set_setpoints(heading_rad=states[-1].heading_rad, pitch_rad=math.radians(40.0), airspeed_mps=35.0)
    states, _ = _fly(us, 10.0)
    assert max(math.degrees(s.pitch_rad) for s in states) < 16.0
    tail = [math.degrees(s.pitch_rad) for s in states[-int(3.0 / us.dt_s):]]
    assert 14.7 < min(tail) and max(tail) < 15.3, (min(tail), max(tail))
    assert max(s.airspeed_mps for s in states) < 20.3


def test_crosswind_hold(us):
    rep = us.initialize(_ic(15.0), PAPER)
    assert rep.ok, rep.message
    us.set_gust_ned_mps(0.0, 5.0, 0.0)
    states, _ = _fly(us, 90.0)
    assert _finite(states)
    late = [s for s in states if s.time_s > 20.0]
    assert max(abs(math.degrees(s.roll_rad)) for s in late) < 3.0
    assert max(abs(_wrap_deg(math.degrees(s.heading_rad))) for s in late) < 2.0
    assert max(abs(math.degrees(s.beta_rad)) for s in late) < 1.0
    assert max(abs(s.alt_m - 300.0) for s in states) < 5.0
    s = states[-1]
    assert s.east_m / s.time_s == pytest.approx(5.0, rel=0.05), s.east_m
    assert s.airspeed_mps == pytest.approx(15.0, abs=0.3)


def test_turbulence_flight_stays_bounded(us):
    us.set_turbulence(kind="milspec", windspeed_20ft_mps=5.0, severity=3, seed=7)
    rep = us.initialize(_ic(15.0), PAPER)
    assert rep.ok, rep.message
    us.set_setpoints(heading_rad=math.radians(60.0), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
    states, _ = _fly(us, 40.0)
    assert _finite(states)
    moved = max(math.hypot(s.wind_north_mps, s.wind_east_mps) for s in states)
    assert moved > 0.05, moved
    assert max(abs(math.degrees(s.roll_rad)) for s in states) < 35.0
    assert max(abs(s.alt_m - 300.0) for s in states) < 15.0
    assert min(s.airspeed_mps for s in states) > 12.0
    assert abs(_wrap_deg(math.degrees(states[-1].heading_rad) - 60.0)) < 5.0


_ALPHA_TRIM_15_RAD = math.radians(7.27)


def _lateral_modes_from_the_source(v=15.0, alpha_rad=_ALPHA_TRIM_15_RAD):
    """Eigenvalues of the textbook 4-state lateral model (beta, p, r, phi; body axes) built
    from the source's beta = 0 derivatives at 15 m/s (mean of its 14 and 16 m/s rows)."""
    import numpy as np

    rho = _isa_density(300.0)
    q = 0.5 * rho * v * v
    k = SPAN_M / (2 * v)
    cyb, cyp, cyr = (-0.116094 - 0.114736) / 2, (0.196059 + 0.148078) / 2, (0.105366 + 0.115283) / 2
    clb, clp, clr = (-0.064032 - 0.04947) / 2, (-0.388288 - 0.392379) / 2, (0.128344 + 0.098639) / 2
    cnb, cnp, cnr = (0.065406 + 0.060357) / 2, (-0.047023 - 0.034644) / 2, (-0.069698 - 0.066558) / 2
    ixx, izz, ixz = 0.0437912, 0.119344, -0.000241577  # the source's matrix has -Ixz off the diagonal
    mom = np.linalg.solve(np.array([[ixx, -ixz], [-ixz, izz]]),
                          q * S_M2 * SPAN_M * np.array([[clb, clp * k, clr * k], [cnb, cnp * k, cnr * k]]))
    a = np.zeros((4, 4))
    y = q * S_M2 / (MASS_KG * v)
    a[0] = [y * cyb, y * cyp * k + math.sin(alpha_rad), y * cyr * k - math.cos(alpha_rad), G * math.cos(alpha_rad) / v]
    a[1, :3], a[2, :3] = mom[0], mom[1]
    a[3] = [0.0, 1.0, math.tan(alpha_rad), 0.0]
    return np.linalg.eigvals(a)


def _prony_oscillation(t, x):
    """omega_n, zeta of the least-damped oscillatory mode of x(t) (4th-order linear prediction)."""
    import numpy as np

    dt = 1.0 / 30.0
    ts = np.arange(t[0], t[-1], dt)
    xs = np.interp(ts, t, x)
    rows = np.array([xs[i:i + 4][::-1] for i in range(len(xs) - 4)])
    coef, *_ = np.linalg.lstsq(rows, xs[4:], rcond=None)
    best = (math.nan, math.inf)
    for z in np.roots(np.concatenate([[1.0], -coef])):
        if z.imag > 1e-9:
            sp = np.log(z) / dt
            if 1.0 < abs(sp) < 20.0 and -sp.real / abs(sp) < best[1]:
                best = (abs(sp), -sp.real / abs(sp))
    return best


def test_open_loop_dutch_roll_matches_the_sources_linear_model(us):
    """A rudder doublet with the autopilot off excites the dutch roll; its frequency and
    damping, fitted to the sideslip, must match the eigenvalues of the lateral model built
    here from the source's derivatives (5.74 rad/s, zeta 0.18; roll mode -19 1/s, and a
    slightly unstable spiral, +0.15 1/s)."""
    ev = _lateral_modes_from_the_source()
    dr = next(e for e in ev if e.imag > 0.1)
    wn_src, zeta_src = abs(dr), -dr.real / abs(dr)
    roll_mode = min(e.real for e in ev if abs(e.imag) < 1e-9)
    assert -25.0 < roll_mode < -15.0, ev
    rep = us.initialize(_ic(15.0), PAPER)
    assert math.radians(7.27) == pytest.approx(rep.alpha_rad, abs=0.01)
    us.set_property(jp.AP_ENGAGE, 0.0)
    t, beta = [], []
    for i in range(int(8.0 / us.dt_s)):
        tt = (i + 1) * us.dt_s
        us.set_property(jp.RUDDER_CMD, 0.3 if tt <= 0.3 else -0.3 if tt <= 0.6 else 0.0)
        us.step()
        if tt > 0.6:
            t.append(tt)
            beta.append(us.state().beta_rad)
    assert max(abs(b) for b in beta) > math.radians(2.0)  # the doublet did excite it
    wn, zeta = _prony_oscillation(t, beta)
    figures = f"JSBSim fit {wn:.3f} rad/s, zeta {zeta:.3f}; source model {wn_src:.3f} rad/s, zeta {zeta_src:.3f}"
    assert wn == pytest.approx(wn_src, rel=0.05), figures
    assert zeta == pytest.approx(zeta_src, abs=0.03), figures


@pytest.mark.parametrize("name", aircraft_names())
def test_aircraft_yaml_declares_what_the_model_has(name):
    """Every aircraft of aircraft/ (a new folder is checked with no edit here); the two whose
    sources give the trim constants are held to them."""
    d = yaml.safe_load((ROOT / "aircraft" / name / "aircraft.yaml").read_text())
    assert d["name"] == name and d["sources"] and d["description"]
    assert d["trim"]["mode"] in ("longitudinal", "full")
    assert d["trim"]["propeller_torque"] in ("aileron", "none")
    assert (ROOT / "aircraft" / name / d["autopilot"]["file"]).is_file()
    b = JSBSimBackend(aircraft=name)
    for key in ("aileron_pos", "elevator_pos", "rudder_pos"):
        if d["surfaces"][key] is not None:
            b.get_property(jp.Prop(d["surfaces"][key], "rad"))
    assert d["autopilot"]["tunable"], "no tunable properties declared"
    for prop, spec in d["autopilot"]["tunable"].items():
        assert prop.startswith("aapf/") and spec["unit"] and spec["doc"], prop
        value = b.get_property(jp.Prop(prop, spec["unit"]))  # raises if the model lacks it
        assert spec["min"] <= value <= spec["max"], f"{prop} default {value} outside [{spec['min']}, {spec['max']}]"
    if name == "ultrastick25e":  # golden values from the source data above
        # roll power at 15 m/s from the source's aileron columns (14/16 m/s mean)
        assert d["trim"]["cl_da_per_rad"] == pytest.approx(sum(CL_DA_14_16) / 2, abs=1e-4)
        assert d["trim"]["aileron_full_rad"] == pytest.approx(SERVO_LIMIT_RAD, abs=1e-4)
        assert d["trim"]["elevator_full_rad"] == pytest.approx(SERVO_LIMIT_RAD, abs=1e-4)
    elif name == "zagi":
        assert d["trim"]["cl_da_per_rad"] == 0.1682  # Beard & McLain Table E.1, C_l_delta_a
        # zagi.xml: fcs/aileron-cmd-norm = 1 is 30 deg of differential elevon, elevator 45 deg
        assert d["trim"]["aileron_full_rad"] == pytest.approx(math.radians(30.0), abs=1e-4)
        assert d["trim"]["elevator_full_rad"] == pytest.approx(math.radians(45.0), abs=1e-4)
        assert d["surfaces"]["rudder_pos"] is None
