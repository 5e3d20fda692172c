"""The inner-loop plants of an aircraft, identified on its trimmed JSBSim model.

Each experiment starts from the trim at the tuning speed (:class:`Flight`), excites one axis
with a doublet or a step on the pilot's normalised command (``fcs/*-cmd-norm``: the generic
autopilot's outputs are increments summed with it, so the plant seen from the pilot command is
the one the autopilot drives) and fits a linear model by least squares on the per-frame
increments of the state (``x[k+1] - x[k] = dt (A x[k] + B d[k])``, ``d`` the surface position:
JSBSim integrates at the start of a frame the accelerations of the frame before, so a position
read after frame ``k`` moves the state read after frame ``k + 1``; the fit explains 99.99 % of
the Ultra Stick's roll increments so, against 96 % with ``d[k+1]``):

- actuators: a command step, ``d[k+1] = c d[k] + b (u[k+1] + u[k])`` (JSBSim's lag filter is
  the bilinear transform of ``1/(tau s + 1)``: ``c = (2 - dt/tau)/(2 + dt/tau)``): the deflection
  per unit command ``g = 2 b/(1 - c)`` [rad] (its sign: the sense of the surface) and the lag
  ``tau`` [s];
- roll (autopilot off): an aileron doublet, ``p' = -a_phi1 p + a_phi2 da + L_b beta + L_r r + c``
  (Beard & McLain eq. 5.26, the sideslip and yaw-rate moments fitted beside it), and from the
  same flight ``r' = N_b beta + N_r r + N_p p + N_da da + c`` (the adverse yaw);
- pitch (autopilot off): an elevator doublet, ``q' = -a_th1 q - a_th2 (alpha - alpha0) + a_th3 de + c``
  (eq. 5.29, its stiffness on alpha), and from the same flight the lift's lag of the flight path,
  ``alpha' = q - z_alpha (alpha - alpha0) + z_de de + c``;
- yaw (where there is a rudder; roll held): a rudder doublet, ``beta' + r = Y_b beta + (g/V) phi + c``,
  ``r' = N_b beta + N_r r + N_p p + N_dr dr + c``;
- dutch roll (no rudder; roll held, heading loop off): an aileron doublet, ``beta' + r - (g/V) phi =
  Y_b beta + P_b p + c``, ``r' = N_b beta + N_r r + N_p p + N_da da + c`` (what the sideslip-to-roll
  gain is designed on);
- airspeed (roll and pitch held): a throttle step, ``V' = -a_v (V - V0) + b_v x + c`` with ``x`` the
  throttle through a first-order engine lag (eq. 6.32; its fit is
  :mod:`harness.autopilot.airspeed_identify`).

A fit that explains less than :data:`MIN_R2` of the increments, or whose control derivative is
not clearly non-zero, raises :class:`IdentificationError` naming the axis and what to try.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from harness.autopilot.loop_design import G_MPS2
from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits

if TYPE_CHECKING:
    from harness.autopilot.yaw_fcs import RudderFeedback

SIM_RATE_HZ = 120.0
MIN_R2 = 0.9


class IdentificationError(RuntimeError):
    """A plant that could not be identified: the message names the axis and what to try."""



@dataclass(frozen=True)
class Actuator:
    """Deflection per unit normalised command [rad] (signed), first-order lag [s] and, where the
    FCS clips the command before it scales it (:func:`surface_stop`), the deflection the surface
    stops at [rad, unsigned; inf: none short of the slope's]."""

    full_rad: float
    tau_s: float
    stop_rad: float = math.inf

    @property
    def authority_rad(self) -> float:
        """The largest deflection [rad] the command gets: the slope's at full command or the stop."""
        return min(abs(self.full_rad), self.stop_rad)


@dataclass(frozen=True)
class RollPlant:
    """The roll plant and, from the same aileron doublet, the rolling moments of sideslip and
    yaw rate (``l_beta`` [1/s^2], ``l_r`` [1/s]) and the yawing ones of the roll rate and the
    aileron (``n_p`` [1/s], ``n_da`` [1/s^2 per rad]): what the crossfeeds cancel."""

    a_phi1: float  # [1/s]
    a_phi2: float  # [1/s^2 per rad of surface]
    r2: float
    l_beta: float = 0.0
    l_r: float = 0.0
    n_p: float = 0.0
    n_da: float = 0.0


@dataclass(frozen=True)
class PitchPlant:
    a_th1: float  # [1/s]
    a_th2: float  # [1/s^2]
    a_th3: float  # [1/s^2 per rad of surface], negative: + elevator is nose down
    r2: float
    # the lift's lag of the flight path behind the pitch, alpha' = q - z_alpha alpha (L_alpha/(m V),
    # [1/s]; 0: Beard & McLain's alpha = theta)
    z_alpha: float = 0.0


@dataclass(frozen=True)
class YawPlant:
    y_beta: float  # [1/s]
    n_beta: float  # [1/s^2]
    n_r: float  # [1/s]
    n_dr: float  # [1/s^2 per rad of surface], negative: + rudder is nose left
    r2: float


@dataclass(frozen=True)
class DutchRoll:
    """A rudderless airframe's dutch roll, from an aileron doublet with the roll hold on:
    ``beta' + r = Y_b beta + P_b p + (g/V) phi``, ``r' = N_b beta + N_r r + N_p p + N_da da``."""

    y_beta: float  # [1/s]
    p_beta: float  # [-], the roll rate's sideslip (alpha of the body axes)
    n_beta: float  # [1/s^2]
    n_r: float  # [1/s]
    n_p: float  # [1/s]
    n_da: float  # [1/s^2 per rad of aileron]
    r2: float


@dataclass(frozen=True)
class AirspeedPlant:
    a_v: float  # [1/s]
    b_v: float  # [m/s^2 per unit throttle]
    engine_tau_s: float
    r2: float
    with_gravity: bool = False  # fitted to the acceleration less the along-path gravity
    # with it: the flight path's steady climb per unit speed, d(gamma)/dV [rad per m/s], over the record
    climb_per_mps: float = 0.0
    # the share of the speed's change over the record that the model, flown on the record's throttle, explains
    speed_r2: float = math.nan

    @property
    def loop_a_v(self) -> float:
        """The speed's damping the airspeed loop sees with the pitch held [1/s]: ``a_v`` and, for
        a fit with the gravity taken out, the gravity's share of the climb a faster aircraft
        makes, ``g d(gamma)/dV`` (DHC6 at 49.6 m/s: 0.037 + 0.137 1/s; designed on 0.037 alone
        its PI's integrator was a fifth of what the loop needs and the step crept for minutes)."""
        return self.a_v + G_MPS2 * self.climb_per_mps


@dataclass(frozen=True)
class Plants:
    """Everything identified at one trimmed flight condition."""

    airspeed_mps: float
    alt_m: float
    qbar_pa: float
    dt_s: float
    aileron: Actuator
    elevator: Actuator
    rudder: Actuator | None
    roll: RollPlant
    pitch: PitchPlant
    yaw: YawPlant | None
    airspeed: AirspeedPlant | None  # identified once the attitude loops hold (second pass)
    span_m: float = 0.0  # the wing span, for the crossfeeds' b/(2V)
    dutch_roll: DutchRoll | None = None  # rudderless: identified with the roll hold on
    # the trimmed elevator's change with the lift coefficient W/(qbar S) [rad of surface per unit]
    # between trims at 0.9 and 1.1 of the speed (0: not measured), and the mean chord [m]
    elevator_per_cl_rad: float = 0.0
    chord_m: float = 0.0
    # the model's own feedback of the yaw rate and sideslip to the rudder, where it has one
    # (harness.autopilot.yaw_fcs; the yaw plant and the rudder above are those of the surface)
    rudder_feedback: RudderFeedback | None = None
    # the airspeed fitted again after a baseline of the trim, where the first fit's engine lag sat
    # at its search's floor (harness.autopilot.airspeed_identify.engine_lag_at_floor)
    airspeed_baselined: AirspeedPlant | None = None


@dataclass(frozen=True)
class Flight:
    """Where the experiments start: trimmed level flight at ``airspeed_mps`` and ``alt_m``."""

    airspeed_mps: float
    alt_m: float = 300.0

    def limits(self) -> Limits:
        v = self.airspeed_mps
        return Limits(math.radians(30.0), math.radians(15.0), 0.5 * v, 1.5 * v)


Record = dict[str, np.ndarray]
Schedule = Callable[[float], float]  # time from the start [s] -> command increment


def _record(backend, flight: Flight, cmd: jp.Prop | tuple[jp.Prop, ...], schedule: Schedule, seconds: float, *,
            engaged: bool, settings: Mapping[jp.Prop, float] | None = None) -> Record:
    """Trim, apply ``settings``, then fly ``seconds`` with each of ``cmd`` = its trim + ``schedule(t)``."""
    cmds = cmd if isinstance(cmd, tuple) else (cmd,)
    trim = backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, flight.airspeed_mps),
                              flight.limits())
    if not trim.ok:
        raise IdentificationError(f"trim at {flight.airspeed_mps:g} m/s, {flight.alt_m:g} m failed: "
                                  f"{trim.message} (try another --airspeed)")
    for prop, value in (settings or {}).items():
        backend.set_property(prop, value)
    backend.set_property(jp.AP_ENGAGE, 1.0 if engaged else 0.0)
    backend.set_setpoints(heading_rad=0.0, pitch_rad=trim.pitch_rad, airspeed_mps=trim.airspeed_mps)
    base = [backend.get_property(c) for c in cmds]
    dt = backend.dt_s
    rows = []
    s = backend.state()
    rows.append(s)
    us = [0.0]
    for k in range(int(round(seconds / dt))):
        u = schedule(k * dt)
        for c, b0 in zip(cmds, base):
            backend.set_property(c, b0 + u)
        backend.step()
        rows.append(backend.state())
        us.append(u)
    fields = ("time_s", "airspeed_mps", "roll_rad", "pitch_rad", "alpha_rad", "beta_rad", "p_radps", "q_radps",
              "r_radps", "aileron_rad", "elevator_rad", "rudder_rad")
    out = {f: np.array([getattr(r, f) for r in rows]) for f in fields}
    out["u"] = np.array(us)
    return out


def doublet(amplitude: float, half_s: float) -> Schedule:
    return lambda t: amplitude if t < half_s else (-amplitude if t < 2.0 * half_s else 0.0)


def step(amplitude: float, at_s: float = 0.0) -> Schedule:
    """``amplitude`` from ``at_s`` on (0 before: a baseline of the trim)."""
    return lambda t: amplitude if t >= at_s else 0.0


def _lstsq(y: np.ndarray, columns: Mapping[str, np.ndarray]) -> tuple[dict[str, float], float, dict[str, float]]:
    """Coefficients, R^2 and each coefficient's standard error of ``y ~ sum c_i x_i``."""
    names = list(columns)
    x = np.column_stack([columns[n] for n in names])
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        bad = next((n for n in names if not np.all(np.isfinite(columns[n]))), "the response")
        raise IdentificationError(f"the model diverged during the experiment ({bad} not finite): "
                                  "try another --airspeed")
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    resid = y - x @ coef
    ss = float(np.sum((y - np.mean(y)) ** 2))
    r2 = 1.0 - float(np.sum(resid ** 2)) / ss if ss > 0 else 0.0
    dof = max(1, len(y) - len(names))
    cov = np.linalg.pinv(x.T @ x) * float(np.sum(resid ** 2)) / dof
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    return dict(zip(names, map(float, coef))), r2, dict(zip(names, map(float, se)))


def _check(axis: str, r2: float, coef: float, se: float, what: str) -> None:
    if not (math.isfinite(r2) and r2 >= MIN_R2) or not (math.isfinite(coef) and abs(coef) > 5.0 * se):
        raise IdentificationError(
            f"{axis}: the {what} fit explains {r2:.0%} of the response (needs {MIN_R2:.0%}) with the "
            f"control derivative {coef:.3g} +- {se:.2g}: the model does not respond linearly to a small "
            f"{axis} input at this speed; try another --airspeed, or check that the FCS sums the command")


def fit_actuator(rec: Record, surface: str, axis: str) -> Actuator:
    """The deflection per unit command and the lag of ``surface`` after a command step."""
    d, u = rec[surface] - rec[surface][0], rec["u"]
    dt = rec_dt(rec)
    coef, r2, _ = _lstsq(d[1:], {"c": d[:-1], "b": u[1:] + u[:-1]})
    c, b = coef["c"], coef["b"]
    if abs(c) < 1e-6 or abs(b) < 1e-9 or r2 < MIN_R2 or not -1.0 < c < 1.0:
        moved = u[1:] != 0
        gain = float(np.median(d[1:][moved] / u[1:][moved])) if np.any(moved) else 0.0
        if abs(gain) < 1e-9:
            raise IdentificationError(
                f"{axis} actuator: a command step does not move {surface.removesuffix('_rad')} "
                f"(surfaces.{surface.replace('_rad', '_pos')} of aircraft.yaml); check the declared surface "
                "property and the FCS wiring")
        return Actuator(gain, 0.0)  # no lag: the surface is the command scaled
    return Actuator(2.0 * b / (1.0 - c), dt * (1.0 + c) / (2.0 * (1.0 - c)))


# the command steps tried until one moves the surface beyond its actuator's hysteresis or deadband
ACTUATOR_STEPS = (0.05, 0.1, 0.2, 0.4)
PRELOAD_S = 0.5  # how long the first step holds before the second (the actuator settles)


def preloaded_step(first: float, second: float, at_s: float = PRELOAD_S) -> Schedule:
    """``first``, then ``first + second`` from ``at_s`` on: the second step starts from a surface
    already pushed through its hysteresis band, so it moves it as a linear actuator would."""
    return lambda t: first if t < at_s else first + second


def identify_actuator(record: Callable[[Schedule, float], Record], surface: str, axis: str) -> tuple[Actuator, float]:
    """The actuator of ``surface`` and the smallest command step of :data:`ACTUATOR_STEPS` that
    moves it, from that step and a second one of the same size after it (:func:`preloaded_step`).
    The fit starts where the surface starts moving and has a constant beside the lag's terms:
    past a hysteresis band or a deadband the surface follows the command less a constant (c172x's
    elevator, 0.05 rad of hysteresis on 0.34 rad of travel, does not move for a 0.05 step, and a
    band narrower than the step would shrink the gain of a fit without the constant)."""
    for size in ACTUATOR_STEPS:
        rec = record(preloaded_step(size, size), PRELOAD_S + 0.5)
        d = rec[surface] - rec[surface][0]
        moving = np.flatnonzero(np.abs(d) > 1e-9)
        if len(moving) == 0 or moving[0] > len(d) // 2:
            continue
        k0 = int(moving[0])  # the first frame moved: from it on the surface is past the band
        try:
            return _fit_moving(d[k0:], rec["u"][k0:], rec_dt(rec), surface, axis), size
        except IdentificationError:
            continue
    raise IdentificationError(
        f"{axis} actuator: a command step of up to {ACTUATOR_STEPS[-1]:g} does not move "
        f"{surface.removesuffix('_rad')} (surfaces.{surface.replace('_rad', '_pos')} of aircraft.yaml) as a "
        "lagged gain; check the declared surface property and the FCS wiring")


def _fit_moving(d: np.ndarray, u: np.ndarray, dt: float, surface: str, axis: str) -> Actuator:
    """The lag and gain of ``d`` after ``u`` (:func:`fit_actuator`'s model) with a constant; a
    surface that follows the command at once is its static gain (with a constant)."""
    ones = np.ones(len(d) - 1)
    coef, r2, _ = _lstsq(d[1:], {"c": d[:-1], "b": u[1:] + u[:-1], "e": ones})
    c, b = coef["c"], coef["b"]
    if abs(c) >= 1e-6 and abs(b) >= 1e-9 and r2 >= MIN_R2 and -1.0 < c < 1.0:
        return Actuator(2.0 * b / (1.0 - c), dt * (1.0 + c) / (2.0 * (1.0 - c)))
    static, r2_static, _ = _lstsq(d[1:], {"g": u[1:], "e": ones})
    if abs(static["g"]) < 1e-9 or r2_static < MIN_R2:
        raise IdentificationError(f"{axis} actuator: {surface.removesuffix('_rad')} does not follow the command")
    return Actuator(static["g"], 0.0)


# a surface held at full command short of this fraction of its slope's deflection has a stop
# before its scale: a hysteresis band or a lag takes less (c172x's band is 15 % of its travel)
STOP_FRACTION = 0.75


def surface_stop(record: Callable[[Schedule, float], Record], surface: str, actuator: Actuator) -> float:
    """The deflection [rad] ``surface`` stops at with the command held a full unit above its trim,
    where that is short of :data:`STOP_FRACTION` of the actuator's slope (the Camel's rudder:
    0.35 rad per unit command, clipped at 0.35 first: 0.1225 rad); ``inf`` otherwise."""
    rec = record(lambda t: 1.0, max(PRELOAD_S + 0.5, 5.0 * actuator.tau_s))
    reached = abs(float(rec[surface][-1]))
    return reached if reached < STOP_FRACTION * abs(actuator.full_rad) else math.inf


def rec_dt(rec: Record) -> float:
    return float(rec["time_s"][1] - rec["time_s"][0])


def _rates(rec: Record, name: str) -> np.ndarray:
    return np.diff(rec[name]) / rec_dt(rec)


def fit_roll(rec: Record) -> RollPlant:
    n = len(rec["u"]) - 1
    coef, r2, se = _lstsq(_rates(rec, "p_radps"), {
        "p": rec["p_radps"][:-1], "da": rec["aileron_rad"][:-1] - rec["aileron_rad"][0],
        "beta": rec["beta_rad"][:-1], "r": rec["r_radps"][:-1], "c": np.ones(n)})
    _check("roll", r2, coef["da"], se["da"], "roll-rate")
    yaw, _, _ = _lstsq(_rates(rec, "r_radps"), {
        "beta": rec["beta_rad"][:-1], "r": rec["r_radps"][:-1], "p": rec["p_radps"][:-1],
        "da": rec["aileron_rad"][:-1] - rec["aileron_rad"][0], "c": np.ones(n)})
    return RollPlant(-coef["p"], coef["da"], r2, coef["beta"], coef["r"], yaw["p"], yaw["da"])


def fit_pitch(rec: Record) -> PitchPlant:
    n = len(rec["u"]) - 1
    coef, r2, se = _lstsq(_rates(rec, "q_radps"), {
        "q": rec["q_radps"][:-1], "alpha": rec["alpha_rad"][:-1] - rec["alpha_rad"][0],
        "de": rec["elevator_rad"][:-1] - rec["elevator_rad"][0], "c": np.ones(n)})
    _check("pitch", r2, coef["de"], se["de"], "pitch-rate")
    lift, r2_lift, _ = _lstsq(_rates(rec, "alpha_rad") - rec["q_radps"][:-1], {
        "alpha": rec["alpha_rad"][:-1] - rec["alpha_rad"][0],
        "de": rec["elevator_rad"][:-1] - rec["elevator_rad"][0], "c": np.ones(n)})
    # a lift fit that does not explain the flight path leaves Beard's model (no lag)
    z = -lift["alpha"] if r2_lift >= MIN_R2 and math.isfinite(lift["alpha"]) and lift["alpha"] < 0.0 else 0.0
    return PitchPlant(-coef["q"], -coef["alpha"], coef["de"], r2, z)


def fit_yaw(rec: Record, airspeed_mps: float) -> YawPlant:
    n = len(rec["u"]) - 1
    beta, r = rec["beta_rad"], rec["r_radps"]
    side, r2_side, _ = _lstsq(_rates(rec, "beta_rad") + r[:-1], {
        "beta": beta[:-1], "phi": rec["roll_rad"][:-1] * G_MPS2 / airspeed_mps, "c": np.ones(n)})
    coef, r2, se = _lstsq(_rates(rec, "r_radps"), {
        "beta": beta[:-1], "r": r[:-1], "p": rec["p_radps"][:-1],
        "dr": rec["rudder_rad"][:-1] - rec["rudder_rad"][0], "c": np.ones(n)})
    _check("yaw", r2, coef["dr"], se["dr"], "yaw-rate")
    return YawPlant(side["beta"], coef["beta"], coef["r"], coef["dr"], min(r2, r2_side))


def fit_dutch_roll(rec: Record, airspeed_mps: float) -> DutchRoll:
    """The dutch roll of a rudderless airframe (:class:`DutchRoll`); the yaw-rate fit must
    explain :data:`MIN_R2` of its increments with the sideslip's stiffness clearly non-zero."""
    n = len(rec["u"]) - 1
    beta, r, p = rec["beta_rad"], rec["r_radps"], rec["p_radps"]
    side, _, _ = _lstsq(_rates(rec, "beta_rad") + r[:-1] - rec["roll_rad"][:-1] * G_MPS2 / airspeed_mps,
                        {"beta": beta[:-1], "p": p[:-1], "c": np.ones(n)})
    coef, r2, se = _lstsq(_rates(rec, "r_radps"), {
        "beta": beta[:-1], "r": r[:-1], "p": p[:-1], "da": rec["aileron_rad"][:-1] - rec["aileron_rad"][0],
        "c": np.ones(n)})
    _check("dutch roll", r2, coef["beta"], se["beta"], "yaw-rate")
    return DutchRoll(side["beta"], side["p"], coef["beta"], coef["r"], coef["p"], coef["da"], r2)
