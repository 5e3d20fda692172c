"""The inner loops of the generic autopilot as linear loops: gain design and margins.

Pure computation (numpy, python-control), no JSBSim: the plants are the transfer functions of
Beard & McLain, *Small Unmanned Aircraft* (2012), ch. 5-6, identified on the model by
:mod:`harness.autopilot.inner_identify`; every gain is in surface radians (or throttle fraction)
per unit of error, positive, and the autopilot supplies the signs.

- roll: ``phi'' = -a_phi1 phi' + a_phi2 da``; the law ``da = kp (phi_c - phi) - kd phi' + ki
  int(phi_c - phi)`` closes ``s^2 + (a_phi1 + kd a_phi2) s + kp a_phi2`` (PD part), so for a
  declared natural frequency ``w`` and damping ``z``: ``kp = w^2 / a_phi2``,
  ``kd = (2 z w - a_phi1) / a_phi2`` (Beard & McLain eq. 6.7-6.8 with ``w`` declared instead of
  derived from the aileron's saturation);
- pitch: ``theta'' = -a_th1 theta' - a_th2 theta + a_th3 de`` (``|a_th3|``: the autopilot flips
  the elevator's sign): ``s^2 + (a_th1 + kd |a_th3|) s + (a_th2 + kp |a_th3|)``, so
  ``kp = (w^2 - a_th2) / |a_th3|``, ``kd = (2 z w - a_th1) / |a_th3|`` (eq. 6.19-6.20);
- airspeed from throttle with the pitch held: ``V' = -a_v V + b_v dt`` (eq. 6.32) through the
  engine's lag: the PI whose loop crosses over at the declared frequency with its zero a quarter
  below it (:func:`design_airspeed_crossover`; Beard & McLain's pole placement, ``ki = w^2 / b_v``,
  ``kp = (2 z w - a_v) / b_v``, is :func:`design_airspeed`);
- heading: ``psi' = (g/Va) phi``; ``phi_c = Va/(g tau) e_psi`` makes it first order with time
  constant ``tau = 1/w`` (the generic autopilot's ``aapf/heading-tau-s``);
- yaw (a rudder): the dutch roll ``beta' = Y_b beta - r``, ``r' = N_b beta + N_r r + N_dr dr``;
  sideslip feedback ``k_b`` stiffens it (``N_b + |N_dr| k_b``), the yaw damper ``k_r`` on the
  (washed-out) yaw rate damps it (``N_r - |N_dr| k_r``), :func:`design_yaw`.

Each integrator is placed a decade (``integrator_ratio``) below its loop's frequency:
``ki = kp w / ratio`` (its zero at ``w / ratio``), except the airspeed PI whose integral is
part of the second-order design.

The loops are python-control transfer functions (:func:`control.tf`, :func:`control.feedback`),
each broken at the surface (throttle) command with the actuator's first-order lag and one frame
of delay ``e^{-s T}`` (its Pade approximant, :func:`control.pade`); :func:`margins` reads the
crossings that :func:`control.stability_margins` finds on them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeAlias

import control as ct
import numpy as np

G_MPS2 = 9.80665

Loop: TypeAlias = ct.TransferFunction  # a loop gain, evaluated at complex s by calling it


@dataclass(frozen=True)
class Pid:
    """Gains of one loop: ``kp`` [unit per rad or per m/s], ``kd_s`` [unit per rad/s],
    ``ki_per_s`` [unit per rad s or per m]."""

    kp: float
    kd_s: float
    ki_per_s: float


@dataclass(frozen=True)
class Margins:
    """Stability margins of one loop: gain crossover [rad/s], phase margin [deg] there, gain
    margin [dB] at the phase crossover [rad/s] (inf and nan where the phase never reaches
    -180 deg with the gain below 1); with no gain crossover the crossover is nan and the phase
    margin inf (the gain below 1 everywhere) or nan; and whether the closed loop is stable."""

    crossover_radps: float
    phase_margin_deg: float
    gain_margin_db: float
    phase_crossover_radps: float
    closed_loop_stable: bool = True


def design_roll(a_phi1: float, a_phi2: float, omega_radps: float, zeta: float,
                integrator_ratio: float = 10.0) -> Pid:
    """Roll-hold PID for the roll plant (Beard & McLain eq. 5.26, 6.7-6.8)."""
    _positive(a_phi2=a_phi2, omega_radps=omega_radps, zeta=zeta)
    kp = omega_radps ** 2 / a_phi2
    kd = max(0.0, (2.0 * zeta * omega_radps - a_phi1) / a_phi2)
    return Pid(kp, kd, kp * omega_radps / integrator_ratio)


def design_pitch(a_th1: float, a_th2: float, a_th3: float, omega_radps: float, zeta: float,
                 integrator_ratio: float = 10.0) -> Pid:
    """Pitch-hold PID for the pitch plant (Beard & McLain eq. 5.29, 6.19-6.20); ``a_th3`` of
    either sign (its magnitude is used)."""
    b = abs(a_th3)
    _positive(a_th3=b, omega_radps=omega_radps, zeta=zeta)
    if omega_radps ** 2 <= a_th2:
        raise ValueError(f"pitch bandwidth {omega_radps:.3g} rad/s is below the airframe's own "
                         f"sqrt(a_th2) = {math.sqrt(a_th2):.3g} rad/s: declare a higher one")
    kp = (omega_radps ** 2 - a_th2) / b
    kd = max(0.0, (2.0 * zeta * omega_radps - a_th1) / b)
    return Pid(kp, kd, kp * omega_radps / integrator_ratio)


def design_airspeed(a_v: float, b_v: float, omega_radps: float, zeta: float) -> Pid:
    """Airspeed-from-throttle PI (Beard & McLain eq. 6.32-6.33): ``kd_s`` 0."""
    _positive(b_v=b_v, omega_radps=omega_radps, zeta=zeta)
    return Pid(max(0.0, (2.0 * zeta * omega_radps - a_v) / b_v), 0.0, omega_radps ** 2 / b_v)


def design_airspeed_crossover(a_v: float, b_v: float, engine_tau_s: float, crossover_radps: float,
                              zero_ratio: float = 4.0) -> Pid:
    """Airspeed-from-throttle PI ``kp (1 + w_z/s)`` whose loop on ``b_v/(s + a_v)`` and the engine
    lag ``1/(tau s + 1)`` crosses over at ``crossover_radps``, its zero ``w_z`` ``zero_ratio``
    below: ``kp = 1/|C1(jw) P(jw)|``. Beard & McLain's pole placement (:func:`design_airspeed`)
    ignores the engine lag, which sets the loop's phase once ``w tau`` nears 1 (a piston engine's
    propeller spins up in 1-3 s), and for a well-damped plant (``a_v > 2 zeta w``) leaves an
    integral-only loop that settles in minutes."""
    _positive(b_v=b_v, crossover_radps=crossover_radps, zero_ratio=zero_ratio)
    w = crossover_radps
    s = 1j * w
    plant = b_v / (s + a_v) / (engine_tau_s * s + 1.0)
    kp = 1.0 / abs((1.0 + (w / zero_ratio) / s) * plant)
    return Pid(kp, 0.0, kp * w / zero_ratio)


@dataclass(frozen=True)
class YawGains:
    """Rudder per rad of sideslip, per rad/s of washed-out yaw rate, and the sideslip
    integrator [1/s]; the dutch roll's natural frequency [rad/s] and damping they give."""

    sideslip_gain: float
    yaw_damper_s: float
    sideslip_ki_per_s: float
    omega_radps: float
    zeta: float


def design_yaw(y_beta: float, n_beta: float, n_r: float, n_dr: float, zeta: float,
               stiffening: float = 1.2, integrator_ratio: float = 10.0, min_sideslip_gain: float = 0.0) -> YawGains:
    """Sideslip gain that raises the dutch roll's frequency by ``stiffening`` (at least
    ``min_sideslip_gain``, rad of rudder per rad), then the yaw
    damper that gives it damping ``zeta`` (the two-state dutch roll, washout ignored at its
    frequency): with ``x = N_r'``, ``s^2 - (Y_b + x) s + (N_b' + Y_b x)``, so
    ``4 z^2 (N_b' + Y_b x) = (Y_b + x)^2``, the root with ``Y_b + x < 0``."""
    b = abs(n_dr)
    _positive(n_dr=b, zeta=zeta)
    w0_sq = n_beta + y_beta * n_r
    if w0_sq == 0.0:
        raise ValueError("the dutch roll has no stiffness (omega^2 = 0): a sideslip loop cannot be designed on it")
    # N_b' + Y_b N_r = stiffening^2 * |w0^2| (the frequency with the damper still off); a statically
    # unstable airframe (w0^2 < 0, its divergence's rate |w0|) is given its mirror image's stiffness
    n_beta2 = stiffening ** 2 * abs(w0_sq) - y_beta * n_r
    k_beta = max(0.0, (n_beta2 - n_beta) / b, min_sideslip_gain)
    n_beta2 = n_beta + b * k_beta
    c = 1.0 - 2.0 * zeta ** 2
    disc = (y_beta * c) ** 2 - y_beta ** 2 + 4.0 * zeta ** 2 * n_beta2
    open_zeta = -(y_beta + n_r) / (2.0 * math.sqrt(n_beta2 + y_beta * n_r))
    if open_zeta >= zeta or disc < 0.0:  # damped enough already (no damper reaches zeta: none needed)
        k_r = 0.0
    else:
        k_r = max(0.0, (n_r - (-y_beta * c - math.sqrt(disc))) / b)
    n_r2 = n_r - b * k_r
    w = math.sqrt(max(0.0, n_beta2 + y_beta * n_r2))
    z = -(y_beta + n_r2) / (2.0 * w) if w > 0 else math.nan
    return YawGains(k_beta, k_r, k_beta * w / integrator_ratio, w, z)


def heading_tau_s(roll_omega_radps: float, separation: float) -> float:
    """The heading loop's time constant: its bandwidth ``separation`` times below the roll
    loop's (Beard & McLain sec. 6.1.2: 5-10)."""
    _positive(roll_omega_radps=roll_omega_radps, separation=separation)
    return separation / roll_omega_radps


# ---------------------------------------------------------------- linear loops

# the frame delay's Pade approximant: its phase within 1e-8 deg of e^{-j w T} up to w T = pi (the
# frame rate's Nyquist frequency), within 1e-12 deg up to pi/2
PADE_ORDER = 8


def lag(tau_s: float) -> Loop:
    """A first-order lag ``1/(tau s + 1)`` (1 for ``tau_s`` 0)."""
    return ct.tf([1.0], [tau_s, 1.0]) if tau_s > 0.0 else ct.tf([1.0], [1.0])


def delay(t_s: float) -> Loop:
    """``e^{-s T}`` as its Pade approximant of order :data:`PADE_ORDER` (1 for ``t_s`` 0)."""
    if t_s <= 0.0:
        return ct.tf([1.0], [1.0])
    num, den = ct.pade(t_s, PADE_ORDER)
    return ct.tf(num, den)


def pid(gains: Pid) -> Loop:
    """``kp + ki/s + kd s``."""
    return ct.tf([gains.kd_s, gains.kp, gains.ki_per_s], [1.0, 0.0])


def roll_loop(a_phi1: float, a_phi2: float, gains: Pid, servo_tau_s: float, delay_s: float) -> Loop:
    """Roll loop broken at the aileron command: ``(kp + ki/s + kd s) a_phi2 / (s (s + a_phi1))``
    times the servo and the delay."""
    return pid(gains) * ct.tf([a_phi2], [1.0, a_phi1, 0.0]) * lag(servo_tau_s) * delay(delay_s)


def pitch_plant(a_th1: float, a_th2: float, a_th3: float, z_alpha: float = 0.0) -> Loop:
    """``theta / de`` (sign folded): ``q' = -a_th1 q - a_th2 alpha + |a_th3| de``, ``alpha' = q -
    z_alpha alpha`` give ``|a_th3| (s + z) / (s ((s + a_th1)(s + z) + a_th2))``; with ``z_alpha``
    0 (alpha = theta) Beard & McLain's ``|a_th3| / (s^2 + a_th1 s + a_th2)``."""
    den = np.polymul([1.0, 0.0], np.polyadd(np.polymul([1.0, a_th1], [1.0, z_alpha]), [a_th2]))
    return ct.minreal(ct.tf(abs(a_th3) * np.array([1.0, z_alpha]), den), verbose=False)


def pitch_loop(a_th1: float, a_th2: float, a_th3: float, gains: Pid, servo_tau_s: float, delay_s: float,
               z_alpha: float = 0.0) -> Loop:
    return pid(gains) * pitch_plant(a_th1, a_th2, a_th3, z_alpha) * lag(servo_tau_s) * delay(delay_s)


def pitch_matrix(a_th1: float, a_th2: float, a_th3: float, z_alpha: float, pid: Pid, servo_tau_s: float) -> np.ndarray:
    """``x' = A x`` of the pitch hold on the plant of :func:`pitch_plant`, states ``theta, q,
    alpha, de, int(e)`` (the derivative on the pitch rate, as the generic autopilot)."""
    b, tau = abs(a_th3), max(servo_tau_s, 1e-3)
    a = np.zeros((5, 5))
    a[0, 1] = 1.0
    a[1, [1, 2, 3]] = [-a_th1, -a_th2, b]
    a[2, [1, 2]] = [1.0, -z_alpha]
    a[3, [0, 1, 3, 4]] = [-pid.kp / tau, -pid.kd_s / tau, -1.0 / tau, pid.ki_per_s / tau]
    a[4, 0] = -1.0
    return a


def flight_path_pole(a_th1: float, a_th2: float, a_th3: float, z_alpha: float, pid: Pid,
                     servo_tau_s: float) -> float:
    """The slowest pole [rad/s] of the pitch hold's PD part on the lagged plant: the flight path
    catching up with the pitch (inf with no lag). An integrator faster than it keeps pushing
    after the flight path has brought the pitch home, so the pitch overshoots."""
    if z_alpha <= 0.0:
        return math.inf
    lam = np.linalg.eigvals(pitch_matrix(a_th1, a_th2, a_th3, z_alpha, Pid(pid.kp, pid.kd_s, 0.0), servo_tau_s))
    moving = np.abs(lam)[np.abs(lam) > 1e-9]  # the integrator's state stands still with ki 0
    return float(np.min(moving)) if len(moving) else math.inf


def airspeed_loop(a_v: float, b_v: float, gains: Pid, engine_tau_s: float, delay_s: float) -> Loop:
    return pid(gains) * ct.tf([b_v], [1.0, a_v]) * lag(engine_tau_s) * delay(delay_s)


def roll_closed(a_phi1: float, a_phi2: float, gains: Pid, servo_tau_s: float, delay_s: float) -> Loop:
    """``phi / phi_c`` of the roll hold (the proportional and integral terms act on the error,
    the derivative on the roll rate): ``(kp + ki/s) G / (1 + G (kp + ki/s + kd s))``."""
    g = ct.tf([a_phi2], [1.0, a_phi1, 0.0]) * lag(servo_tau_s) * delay(delay_s)
    pi = ct.tf([gains.kp, gains.ki_per_s], [1.0, 0.0])
    return ct.minreal(pi * ct.feedback(g, pid(gains)), verbose=False)


def heading_loop(tau_s: float, roll_closed_loop: Loop) -> Loop:
    """Heading loop broken at the bank command: ``T_phi(s) / (tau s)``."""
    return roll_closed_loop * ct.tf([1.0], [tau_s, 0.0])


def yaw_loop(y_beta: float, n_beta: float, n_r: float, n_dr: float, gains: YawGains, washout_s: float,
             servo_tau_s: float, delay_s: float) -> Loop:
    """Yaw loop broken at the rudder command: the rudder's path through the two-state dutch
    roll to the sideslip (PI) and the washed-out yaw rate: ``-K(s) (sI - A)^-1 B``."""
    b = abs(n_dr)
    # (sI - A)^-1 B for A = [[Y_b, -1], [N_b, N_r]], B = [0, -b] (the rudder's sense folded into
    # the feedback's sign): beta = b/det, r = -b (s - Y_b)/det; the controller's output for a unit
    # rudder, sign flipped (negative feedback): 1 + L = (det + b (k_b + k_bi/s) + b k_r (s - Y_b)) / det,
    # the design's polynomial
    # over one denominator s (T_w s + 1) det: a sum of the two paths' transfer functions would hold
    # det twice, and an unstable airframe's root left uncancelled in the closed loop (XB-70's N_b < 0)
    det = np.polyadd(np.polymul([1.0, -y_beta], [1.0, -n_r]), [n_beta])
    pi_path = b * np.polymul([gains.sideslip_gain, gains.sideslip_ki_per_s], [washout_s, 1.0])
    damper_path = gains.yaw_damper_s * washout_s * b * np.array([1.0, -y_beta, 0.0, 0.0])
    loop = ct.tf(np.polyadd(pi_path, damper_path), np.polymul([washout_s, 1.0, 0.0], det))
    return loop * lag(servo_tau_s) * delay(delay_s)


# ---------------------------------------------------------------- margins


def margins(loop: Loop) -> Margins:
    """Crossover, phase margin and gain margin of the loop gain ``loop`` (broken loop), from
    every crossing that :func:`control.stability_margins` finds.

    The gain crossover is the highest frequency where ``|L|`` is 1 (for the loops here it is
    unique); the gain margin is the factor by which the gain may rise before the phase
    crossover (phase -180 deg + k 360 deg) with ``|L| < 1`` nearest above it reaches 1 (the
    crossings where ``|L| > 1``, at low frequency with an integrator, bound how far the gain may
    fall instead and are not reported)."""
    gm, pm, _, w180, wc, _ = ct.stability_margins(loop, returnall=True)
    stable = closed_loop_stable(loop)
    if len(wc) == 0:
        # |L| never reaches 1: below it everywhere there is no phase to lose (python-control's
        # convention, an infinite margin); above it everywhere there is no margin to give
        below = abs(complex(loop(1j))) < 1.0
        w_c, phase_margin = math.nan, (math.inf if below else math.nan)
    else:
        i = int(np.argmax(wc))
        w_c, phase_margin = float(wc[i]), float(pm[i])
    above = [(float(g), float(w)) for g, w in zip(gm, w180)
             if g > 1.0 and (math.isnan(w_c) or w > w_c * 0.999)]
    if not above:
        return Margins(w_c, phase_margin, math.inf, math.nan, stable)
    g, w = min(above)
    return Margins(w_c, phase_margin, 20.0 * math.log10(g), w, stable)


def closed_loop_stable(loop: Loop) -> bool:
    """Whether the loop closed with unit negative feedback has every pole in the left half plane:
    what the margins read from the Bode crossings assume, and do not show for a loop that is
    unstable when open (an unstable airframe's, or a too weak loop's)."""
    poles = ct.poles(ct.feedback(loop, 1))
    if poles.size == 0:  # a loop of gain zero (a design that asks no gain): nothing to grow
        return True
    # a pole at the origin cancelled to rounding (an integrator's against a plant's zero) is not growth
    return bool(np.all(poles.real <= 1e-9 * max(1.0, float(np.max(np.abs(poles)))) ))


def _positive(**values: float) -> None:
    for name, v in values.items():
        if not (math.isfinite(v) and v > 0.0):
            raise ValueError(f"{name} must be positive and finite, got {v!r}")


# ---------------------------------------------------------------- rudderless dutch roll


@dataclass(frozen=True)
class Lateral:
    """The lateral plant of a rudderless airframe with its roll hold (identified with the roll
    hold on): ``beta' = Y_b beta + P_b p - r + (g/V) phi``, ``r' = N_b beta + N_r r + N_p p +
    N_da da`` (``da`` the whole aileron, the crossfeed's included), ``p' = -a_phi1 p + a_phi2 da
    + L_b beta + L_r r``; the crossfeed ``-(L_b beta + L_r r)/a_phi2`` cancels the last two."""

    y_beta: float
    p_beta: float
    n_beta: float
    n_r: float
    n_p: float
    n_da: float
    a_phi1: float
    a_phi2: float
    l_beta: float
    l_r: float
    airspeed_mps: float


def lateral_matrices(p: Lateral, roll: Pid, servo_tau_s: float, heading_tau_s: float
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``x' = A x + B phi_extra`` and ``beta = C x`` of the heading and roll holds on the
    lateral plant, states ``beta, r, p, phi, da, int(e_phi), chi`` (``chi = psi + beta``, the
    air course the heading loop steers; ``phi_c = V/(g tau) (chi_c - chi) + phi_extra``):
    the sideslip-to-roll loop ``phi_extra = -k_beta beta`` is broken at ``phi_extra``."""
    g_v = G_MPS2 / p.airspeed_mps
    k_psi = 1.0 / (g_v * heading_tau_s)
    tau = max(servo_tau_s, 1e-3)
    ff_b, ff_r = -p.l_beta / p.a_phi2, -p.l_r / p.a_phi2  # the crossfeed's aileron per beta, per r
    a = np.zeros((7, 7))
    b = np.zeros(7)
    # beta, r, p, phi, da, i, chi
    a[0, [0, 1, 2, 3]] = [p.y_beta, -1.0, p.p_beta, g_v]
    a[1, [0, 1, 2, 4]] = [p.n_beta + p.n_da * ff_b, p.n_r + p.n_da * ff_r, p.n_p, p.n_da]
    a[2, [2, 4]] = [-p.a_phi1, p.a_phi2]
    a[3, 2] = 1.0
    # da' = (kp (phi_c - phi) + ki i - kd p - da) / tau, phi_c = -k_psi chi + phi_extra
    a[4, [2, 3, 4, 5, 6]] = [-roll.kd_s / tau, -roll.kp / tau, -1.0 / tau, roll.ki_per_s / tau, -roll.kp * k_psi / tau]
    b[4] = roll.kp / tau
    a[5, [3, 6]] = [-1.0, -k_psi]
    b[5] = 1.0
    a[6, [0, 3]] = [p.y_beta, g_v]
    c = np.zeros(7)
    c[0] = 1.0
    return a, b, c


def least_damping(a: np.ndarray) -> float:
    """The smallest damping ratio of the oscillatory modes of ``x' = A x`` (-inf if unstable,
    1 where none oscillates)."""
    lam = np.linalg.eigvals(a)
    if np.any(lam.real >= 0.0):
        return -math.inf
    osc = lam[np.abs(lam.imag) > 1e-6]
    return float(np.min(-osc.real / np.abs(osc))) if len(osc) else 1.0


def design_sideslip_to_roll(p: Lateral, roll: Pid, servo_tau_s: float, heading_tau_s: float, zeta: float,
                            k_max: float = 4.0, steps: int = 160) -> tuple[float, float]:
    """The sideslip-to-roll gain ``k_beta`` [rad of bank per rad of sideslip] of a rudderless
    airframe: the smallest on a grid to ``k_max`` whose closed loop's least-damped mode (the
    dutch roll) has damping ``zeta``, else the one with the most; returns ``(k_beta, damping)``.
    Banking against the sideslip turns the velocity toward the nose (``chi' = Y_b beta +
    (g/V) phi``): the rudderless airframe's only handle on its dutch roll."""
    a, b, c = lateral_matrices(p, roll, servo_tau_s, heading_tau_s)
    best = (0.0, least_damping(a))
    for k in np.linspace(0.0, k_max, steps + 1):
        z = least_damping(a - float(k) * np.outer(b, c))
        if z >= zeta:
            return float(k), z
        if z > best[1] + 1e-9:
            best = (float(k), z)
    return best


def sideslip_roll_loop(p: Lateral, roll: Pid, k_beta: float, servo_tau_s: float, heading_tau_s: float,
                       delay_s: float) -> Loop:
    """The sideslip-to-roll loop broken at the bank command: ``k_beta C (sI - A)^-1 B`` with one
    frame of delay."""
    a, b, c = lateral_matrices(p, roll, servo_tau_s, heading_tau_s)
    return k_beta * ct.ss2tf(a, b.reshape(-1, 1), c.reshape(1, -1), 0.0) * delay(delay_s)
