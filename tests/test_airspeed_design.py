"""The airspeed plant of a slow engine (harness/autopilot/inner_identify.py): an engine lag longer
than the fit's first bound found from a longer record."""

from __future__ import annotations

import numpy as np
import pytest

from harness.autopilot import airspeed_identify as ai, inner_identify as ii

DT = 1.0 / 120.0
# Camel's throttle response at 36.6 m/s, fitted over a 30 s record
CAMEL = (0.113, 2.65, 7.67)


def _throttle_step(a_v: float, b_v: float, tau_s: float, seconds: float, du: float = 0.1) -> dict[str, np.ndarray]:
    n = int(round(seconds / DT)) + 1
    u = np.r_[0.0, np.full(n - 1, du)]
    x = ai.engine_lagged(u, tau_s, DT)
    v = np.full(n, 36.6)
    for k in range(1, n):
        v[k] = v[k - 1] + DT * (-a_v * (v[k - 1] - 36.6) + b_v * x[k])
    return {"time_s": np.arange(n) * DT, "u": u, "airspeed_mps": v}


def test_a_lag_longer_than_the_bound_is_found_from_a_longer_record():
    short = ai.fit_airspeed(_throttle_step(*CAMEL, 10.0))
    assert ai.engine_lag_bounded(short)  # the first search stops at its bound
    assert short.engine_tau_s == pytest.approx(ai.ENGINE_TAU_MAX_S, rel=1e-6)
    long = ai.fit_airspeed(_throttle_step(*CAMEL, 30.0), (0.01, 30.0))
    assert (long.a_v, long.b_v, long.engine_tau_s) == pytest.approx(CAMEL, rel=1e-4)
    # the opposite data: a propeller's spin-up (c172x's 1.4 s) is inside the bound
    assert not ai.engine_lag_bounded(ai.fit_airspeed(_throttle_step(0.03, 4.4, 1.4, 10.0)))


def _climbing_step(climb_per_mps: float) -> dict[str, np.ndarray]:
    # a first-order speed (a_v 0.04, b_v 11, lag 3.9 s: DHC6's) less g sin(gamma), the flight path
    # (pitch held at 0) climbing by climb_per_mps per m/s of speed gained, and swinging by 1.1 deg
    # at 1.5 rad/s, which the speed alone does not explain (the plain fit then falls short)
    n = int(10.0 / DT) + 1
    t = np.arange(n) * DT
    u = np.r_[0.0, np.full(n - 1, 0.1)]
    x = ai.engine_lagged(u, 3.9, DT)
    v, alpha = np.full(n, 49.5), np.zeros(n)
    for k in range(1, n):
        gamma = -alpha[k - 1]
        v[k] = v[k - 1] + DT * (-0.04 * (v[k - 1] - 49.5) + 11.0 * x[k] - 9.80665 * np.sin(gamma))
        alpha[k] = -climb_per_mps * (v[k] - 49.5) + 0.02 * np.sin(1.5 * t[k])
    return {"time_s": t, "u": u, "airspeed_mps": v, "pitch_rad": np.zeros(n), "alpha_rad": alpha}


def test_the_loop_sees_the_climbs_gravity_beside_the_speeds_own_damping():
    plant = ai.fit_airspeed(_climbing_step(0.014))
    assert plant.with_gravity and plant.a_v == pytest.approx(0.04, rel=0.05)
    # g x 0.014 = 0.137 1/s more damping with the pitch held
    assert plant.loop_a_v == pytest.approx(0.04 + 9.80665 * 0.014, rel=0.1)
    # the opposite data: a path that swings but does not climb with the speed
    level = ai.fit_airspeed(_climbing_step(0.0))
    assert level.with_gravity and level.loop_a_v == pytest.approx(level.a_v + 9.80665 * level.climb_per_mps)
    assert level.loop_a_v == pytest.approx(0.04, abs=0.01)


def test_the_pi_chosen_by_its_step_settles_where_the_crossover_rules_creeps():
    from harness.autopilot import airspeed_design as ad, loop_design as ld

    a_v, b_v, tau = CAMEL
    rule = ld.design_airspeed_crossover(a_v, b_v, tau, 0.191, 4.0)  # what tune's rule gave Camel
    settle_rule, _ = ad.plant_step(a_v, b_v, tau, rule, 80.0)
    assert settle_rule > 30.0  # the zero's slow pole: the step creeps into its band
    fast = ad.fastest_pi(a_v, b_v, tau, DT, 0.5, 45.0, 6.0, 0.25, 80.0)
    assert fast is not None and fast.settle_s < 20.0 and fast.overshoot <= 0.125
    assert fast.margins.phase_margin_deg >= 45.0 and fast.margins.gain_margin_db >= 6.0
    # its own step, stepped again, is what it reports
    assert ad.plant_step(a_v, b_v, tau, fast.pid, 80.0)[0] == pytest.approx(fast.settle_s)
    # the opposite data: margins no PI of the grid can meet leave the choice to the rule
    assert ad.fastest_pi(a_v, b_v, tau, DT, 0.5, 89.0, 6.0, 0.25, 80.0) is None


def _overshooting_thrust(seconds: float, baseline_s: float) -> dict[str, np.ndarray]:
    # Short_S23's shape: the thrust overshoots its steady value about 2 s after the throttle step
    # (a fast path less a slower one), behind a slow speed (a_v 0.07 1/s), and the acceleration
    # shakes at 6 rad/s by 0.2 m/s^2 (a short period: 0.03 m/s of speed); the record starts with
    # the trim held for baseline_s
    n = int(round(seconds / DT)) + 1
    t = np.arange(n) * DT
    u = np.where(t >= baseline_s, 0.1, 0.0)
    thrust = 3.0 * (2.3 * ai.engine_lagged(u, 0.7, DT) - 1.3 * ai.engine_lagged(u, 2.0, DT))
    v = np.full(n, 64.4)
    for k in range(1, n):
        v[k] = v[k - 1] + DT * (-0.07 * (v[k - 1] - 64.4) + thrust[k] + 0.2 * np.sin(6.0 * t[k]))
    return {"time_s": t, "u": u, "airspeed_mps": v}


def test_a_speed_the_model_flies_is_accepted_where_its_increments_are_not():
    plant = ai.fit_airspeed(_overshooting_thrust(12.0, 2.0))
    assert plant.r2 < ii.MIN_R2 and plant.speed_r2 >= ai.MIN_SPEED_R2
    # the speed's damping and the steady speed per unit throttle (3.0/0.07) of the true plant
    assert plant.a_v == pytest.approx(0.07, abs=0.05) and plant.b_v / plant.a_v == pytest.approx(3.0 / 0.07, rel=0.25)
    # the opposite data: the step from the first frame, whose constant the fit takes for a part of
    # the throttle's effect, is refused by name (what tune then flies after a baseline)
    with pytest.raises(ii.IdentificationError, match="of the increments and its speed"):
        ai.fit_airspeed(_overshooting_thrust(10.0, 0.0))


def test_a_trim_that_drifts_before_the_step_is_named_not_fitted():
    # C130's shape: after the trim the speed falls by 0.75 m/s^2 with the throttle unchanged
    # (its propellers' blades fall to their stop) and goes on falling after the step
    rec = _overshooting_thrust(12.0, 2.0)
    drifting = {**rec, "airspeed_mps": rec["airspeed_mps"] - 0.75 * rec["time_s"]}
    with pytest.raises(ii.IdentificationError, match=r"the trim does not hold: .* changed by -1\.5 m/s in the 2 s"):
        ai.fit_airspeed(drifting)
    # the opposite data: the trim held, the same step is a plant
    assert ai.trim_drift(rec) == "" and ai.fit_airspeed(rec).b_v > 0.0


def _engaging_step(baseline_s: float) -> dict[str, np.ndarray]:
    # a jet's step after a baseline: a fast engine (lag 0.3 s) behind a slow speed (a_v 0.09 1/s,
    # b_v 3.7), and the hold's engagement after the trim pushing the speed by 0.3 m/s^2 briefly
    n = int(round((10.0 + baseline_s) / DT)) + 1
    t = np.arange(n) * DT
    u = np.where(t >= baseline_s, 0.1, 0.0)
    u[0] = 0.0
    x = ai.engine_lagged(u, 0.3, DT)
    v = np.full(n, 88.8)
    for k in range(1, n):
        v[k] = v[k - 1] + DT * (-0.09 * (v[k - 1] - 88.8) + 3.7 * x[k] + 0.3 * np.exp(-t[k] / 0.3))
    return {"time_s": t, "u": u, "airspeed_mps": v}


def test_an_attitude_that_departs_is_named_not_fitted_as_the_throttle():
    # XB-70's shape: the sideslip doubling every second with the holds on, the speed falling after it
    rec = _engaging_step(2.0)
    t = rec["time_s"]
    beta = 1e-4 * np.exp(t * np.log(2.0))
    departing = {**rec, "beta_rad": beta, "roll_rad": np.zeros_like(t), "pitch_rad": np.zeros_like(t),
                 "airspeed_mps": rec["airspeed_mps"] - 0.01 * np.exp(t * np.log(2.0))}
    with pytest.raises(ii.IdentificationError, match=r"the sideslip moved 10 deg .* 10\.\d s into"):
        ai.fit_airspeed(departing)
    # the opposite data: the same step with the sideslip held near its trim is a plant
    held = {**departing, "beta_rad": 0.01 * np.sin(t), "airspeed_mps": rec["airspeed_mps"]}
    assert ai.departure(held) == "" and ai.fit_airspeed(held).b_v > 0.0
