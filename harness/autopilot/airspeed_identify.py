"""The airspeed plant of an aircraft, identified on its trimmed JSBSim model: a throttle step with
roll and pitch held, ``V' = -a_v (V - V0) + b_v x + c`` with ``x`` the throttle through a
first-order engine lag (:func:`scipy.signal.lfilter`), the lag the one that minimises the fit's
residual (:func:`scipy.optimize.least_squares`; Beard & McLain eq. 6.32). The record and the
least squares are :mod:`harness.autopilot.inner_identify`'s.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from scipy import optimize, signal

from harness.autopilot.inner_identify import (
    MIN_R2,
    AirspeedPlant,
    IdentificationError,
    Record,
    _check,
    _lstsq,
    rec_dt,
)
from harness.autopilot.loop_design import G_MPS2

# the share of the speed's change a plant refused by its increments must explain: a step's speed is
# mostly its ramp, which a wrong plant also follows (a swinging flight path fitted without its
# gravity: a_v -0.016 1/s for 0.03, 96 % of the speed; Short_S23 after a baseline: 99.3 %)
MIN_SPEED_R2 = 0.98


class AgainstThrottle(IdentificationError):
    """An airspeed fit whose throttle coefficient came out negative."""


def engine_lagged(u: np.ndarray, tau_s: float, dt_s: float) -> np.ndarray:
    """The throttle ``u`` through the first-order engine lag ``x[k] = x[k-1] + (1 - e^{-dt/tau})
    (u[k] - x[k-1])`` from ``x[0] = 0``."""
    a = 1.0 - math.exp(-dt_s / tau_s)
    return signal.lfilter([a], [1.0, a - 1.0], np.r_[0.0, u[1:]])


ENGINE_TAU_MAX_S = 5.0  # the engine lag's first search bound: a propeller's spin-up, 1-3 s
ENGINE_TAU_MIN_S = 0.01  # its lower bound: a lag of about a frame, the throttle a step


def engine_lag_at_floor(plant: AirspeedPlant) -> bool:
    """Whether the fit's engine lag sits at the search's lower bound (within 1 %): the lagged
    throttle of a step from the first frame is then a constant, which the fit's constant shares
    with the throttle's coefficient (a record with a baseline of the trim before the step tells
    them apart)."""
    return plant.engine_tau_s <= 1.01 * ENGINE_TAU_MIN_S


def engine_lag_bounded(plant: AirspeedPlant, bound_s: float = ENGINE_TAU_MAX_S) -> bool:
    """Whether the fit's engine lag sits at the search's upper bound (within 1 %): the response
    is slower than the bound, and a longer record fitted to a wider bound is needed."""
    return plant.engine_tau_s >= 0.99 * bound_s


def fit_airspeed(rec: Record, tau_range_s: tuple[float, float] = (ENGINE_TAU_MIN_S, ENGINE_TAU_MAX_S)
                 ) -> AirspeedPlant:
    """The airspeed's first-order response to the throttle through the engine lag that fits best:
    the linear fit's residual minimised over the lag (:func:`scipy.optimize.least_squares` on its
    logarithm, from the best of a coarse grid within ``tau_range_s``: the residual has a second,
    shallower minimum at a few seconds). Where that explains less than :data:`MIN_R2` and the
    record has the pitch and the angle of attack, the same fit of the acceleration less the
    along-path gravity, ``V' + g (sin gamma - sin gamma0)`` with ``gamma = theta - alpha``: with
    the pitch held a faster aircraft flies a lower alpha and climbs, which a first-order model of
    the speed alone does not explain (c172x: 78 % plain, 99 % with it); the better of the two.

    Where neither explains :data:`MIN_R2` of the increments, the better of the two by the speed
    the model flies on the record's throttle (:attr:`AirspeedPlant.speed_r2`), which must then
    explain :data:`MIN_SPEED_R2` of the speed's change: the loop is designed on the speed, while the
    increments also hold what a first-order model has not (Short_S23's thrust overshoots its
    steady value by 2.3 times 2 s after the step: 84 % of the increments, 99 % of the speed)."""
    lost = departure(rec)
    if lost:
        raise IdentificationError(f"airspeed: {lost}: the attitude diverged, not the engine (check the yaw and roll "
                                  "plants at this speed, or try another --airspeed)")
    plain = _fit_airspeed(rec, tau_range_s, None)
    if plain[0].r2 >= MIN_R2 or "pitch_rad" not in rec or "alpha_rad" not in rec:
        return _checked_airspeed(rec, *plain)
    gamma = rec["pitch_rad"] - rec["alpha_rad"]
    gravity = _fit_airspeed(rec, tau_range_s, G_MPS2 * (np.sin(gamma[:-1]) - math.sin(gamma[0])))
    by = "r2" if max(plain[0].r2, gravity[0].r2) >= MIN_R2 else "speed_r2"
    chosen = max(plain, gravity, key=lambda f: getattr(f[0], by))
    if chosen is gravity:
        dv, dg = rec["airspeed_mps"] - rec["airspeed_mps"][0], gamma - gamma[0]
        climb = float(dv @ dg / (dv @ dv)) if float(dv @ dv) > 0.0 else 0.0
        chosen = (replace(gravity[0], climb_per_mps=max(climb, 0.0)), gravity[1])
    return _checked_airspeed(rec, *chosen)


def _fit_airspeed(rec: Record, tau_range_s: tuple[float, float], gravity: np.ndarray | None
                  ) -> tuple[AirspeedPlant, float]:
    """The fit of :func:`fit_airspeed` on ``V'`` plus ``gravity`` (per frame, or none): the plant
    (its ``r2`` the fit's) and the throttle coefficient's standard error."""
    dt = rec_dt(rec)
    v, u = rec["airspeed_mps"], rec["u"]
    y = np.diff(v) / dt + (gravity if gravity is not None else 0.0)

    def columns(log_tau: float) -> dict[str, np.ndarray]:
        return {"v": v[:-1] - v[0], "x": engine_lagged(u, math.exp(log_tau), dt)[1:], "c": np.ones(len(y))}

    def residual(log_tau: np.ndarray) -> np.ndarray:
        cols = columns(float(log_tau[0]))
        coef, _, _ = _lstsq(y, cols)
        return y - sum(coef[k] * cols[k] for k in cols)

    lo, hi = math.log(tau_range_s[0]), math.log(tau_range_s[1])
    start = max(np.linspace(lo, hi, 12), key=lambda lt: _lstsq(y, columns(float(lt)))[1])
    log_tau = float(optimize.least_squares(residual, [start], bounds=([lo], [hi]), xtol=1e-12, ftol=1e-12,
                                           gtol=1e-12).x[0])
    cols = columns(log_tau)
    coef, r2, se = _lstsq(y, cols)
    # the model flown on the record's throttle, dV[k+1] = dV[k] + dt (-a_v dV[k] + b_v x[k+1] - gravity[k]):
    # without the fit's constant, which a step from the first frame makes a part of the throttle's
    # effect (Short_S23: 99.6 % of the speed with it, 31 % without; after a baseline of the trim 99 %)
    force = coef["x"] * cols["x"] - (gravity if gravity is not None else 0.0)
    flown = np.r_[0.0, signal.lfilter([dt], [1.0, -(1.0 - dt * -coef["v"])], force)]
    dv = v - v[0]
    ss = float(np.sum((dv - np.mean(dv)) ** 2))
    speed_r2 = 1.0 - float(np.sum((dv - flown) ** 2)) / ss if ss > 0.0 else 0.0
    return (AirspeedPlant(-coef["v"], coef["x"], math.exp(log_tau), r2, gravity is not None, speed_r2=speed_r2),
            se["x"])


DEPARTED_DEG = 10.0  # an attitude this far from the trim's with the holds on: the holds lost the aircraft


def departure(rec: Record) -> str:
    """Where the sideslip, bank or pitch of the record moved more than :data:`DEPARTED_DEG` from
    their first values, what the refusal says (XB-70 at 93.2 m/s: the sideslip doubling every
    second to 31 deg at 11 s with the throttle unchanged, which a fit had called a throttle against
    the speed, -19 m/s in 12 s); else ''."""
    for key, name in (("beta_rad", "sideslip"), ("roll_rad", "bank"), ("pitch_rad", "pitch")):
        if key not in rec:
            continue
        moved = np.abs(rec[key] - rec[key][0])
        far = np.flatnonzero(~(moved <= math.radians(DEPARTED_DEG)))
        if len(far):
            k = int(far[0])
            return (f"the {name} moved {math.degrees(float(moved[k])):.0f} deg from the trim's "
                    f"{float(rec['time_s'][k] - rec['time_s'][0]):.1f} s into the throttle step's record")
    return ""


TRIM_DRIFT_MPS2 = 0.1  # a trim's speed drifting faster than this before the step does not hold


def trim_drift(rec: Record) -> str:
    """Where the record holds the trim for a second or more before the step and the speed drifts
    by more than :data:`TRIM_DRIFT_MPS2` there: what the refusal says instead of blaming the
    throttle (C130: -1.5 m/s in 2 s, its propellers' blades falling from 30 to 10 deg after the
    trim); else ''."""
    moved = np.flatnonzero(rec["u"] != 0.0)
    k0 = int(moved[0]) if len(moved) else 0
    held_s = k0 * rec_dt(rec)
    if held_s < 1.0:
        return ""
    dv = float(rec["airspeed_mps"][k0] - rec["airspeed_mps"][0])
    if abs(dv) <= TRIM_DRIFT_MPS2 * held_s:
        return ""
    return (f"the trim does not hold: with the throttle unchanged the airspeed changed by {dv:+.2g} m/s in the "
            f"{held_s:.0f} s before the step (an engine, propeller or lever that JSBSim's trim set moves after it)")


def _checked_airspeed(rec: Record, plant: AirspeedPlant, se_x: float) -> AirspeedPlant:
    """The plant, or the refusal naming why: a trim that drifts before the step while the
    throttle does not explain the speed (the fit's constant took the drift), then the fit's own."""
    drift = trim_drift(rec)
    speed = plant.speed_r2 if math.isfinite(plant.speed_r2) else 0.0
    if drift and speed < MIN_SPEED_R2:
        raise IdentificationError(f"airspeed: {drift}, and the throttle explains {max(speed, 0.0):.0%} of the "
                                  "speed's change after it: try another --airspeed, or declare the engine's levers "
                                  "(propulsion.levers)")
    return _checked_fit(rec, plant, se_x)


def _checked_fit(rec: Record, plant: AirspeedPlant, se_x: float) -> AirspeedPlant:
    speed = plant.speed_r2 if math.isfinite(plant.speed_r2) else 0.0
    if plant.r2 < MIN_R2 and speed >= MIN_SPEED_R2 and abs(plant.b_v) > 5.0 * se_x:
        pass  # the speed explained where the increments are not
    elif plant.r2 < MIN_R2:
        raise IdentificationError(
            f"airspeed: the acceleration fit explains {plant.r2:.0%} of the increments and its speed {speed:.0%} "
            f"of the speed's change (needs {MIN_R2:.0%} or {MIN_SPEED_R2:.0%}) with the control derivative "
            f"{plant.b_v:.3g} +- {se_x:.2g}: the model does not respond linearly to a small airspeed input at this "
            "speed; try another --airspeed, or check that the FCS sums the command")
    else:
        _check("airspeed", plant.r2, plant.b_v, se_x, "acceleration")
    if plant.b_v <= 0.0:
        v, u = rec["airspeed_mps"], rec["u"]
        raise AgainstThrottle(
            f"airspeed: a throttle step of {float(u[-1]):+.2g} changed the airspeed by {float(v[-1] - v[0]):+.2g} m/s "
            f"in {float(rec['time_s'][-1] - rec['time_s'][0]):.0f} s, against the throttle (acceleration per unit "
            f"throttle {plant.b_v:.3g} m/s^2): the engine does not answer the throttle within the experiment; "
            "try another --airspeed")
    return plant
