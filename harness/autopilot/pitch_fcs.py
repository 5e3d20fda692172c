"""The pitch plant seen from the elevator command where the model's FCS feeds the state back to
the surface (a fly-by-wire: the f16's pitch channel adds the pitch rate and the angle of attack
to the stick's command before the elevator).

The pitch fit of :mod:`harness.autopilot.inner_identify` is on the surface's position, so it
finds the bare airframe (the f16's statically unstable one, ``a_th2 < 0``), and the actuator
identified from a command step sees the surface pulled back by the FCS as the aircraft answers
(0.055 rad at full command where the direct path is 0.3 rad). The autopilot drives the command,
not the surface: where the actuator's model of the command does not explain the surface over
the pitch doublet, the surface is fitted on the lagged command, the pitch rate and the angle of
attack, ``de = g_u x + g_q q + g_a (alpha - alpha0) + c`` (``x`` the command through the lag of
:data:`LAGS_S` that fits best), and those terms are folded into the plant:
``q' = -(a_th1 - a_th3 g_q) q - (a_th2 - a_th3 g_a) alpha + a_th3 g_u x``, the elevator's
actuator becoming ``g_u`` per unit command with that lag.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from harness.autopilot.inner_identify import MIN_R2, Actuator, PitchPlant, Record, _lstsq, rec_dt

LAGS_S = (0.0, 0.01, 0.02, 0.05, 0.1, 0.2)  # the direct path's lags tried [s]


@dataclass(frozen=True)
class SurfaceFeedback:
    """The elevator as the FCS moves it: ``per_command_rad`` of surface per unit command
    through a lag of ``tau_s`` [s], ``per_q_s`` [rad per rad/s of pitch rate], ``per_alpha``
    [rad per rad of angle of attack]; ``r2`` of the fit."""

    per_command_rad: float
    tau_s: float
    per_q_s: float
    per_alpha: float
    r2: float


def lagged(u: np.ndarray, tau_s: float, dt_s: float) -> np.ndarray:
    """``u`` through JSBSim's lag filter ``1/(tau s + 1)`` (its bilinear transform), unit gain,
    from 0; ``u`` itself for ``tau_s`` 0."""
    if tau_s <= 0.0:
        return np.asarray(u, dtype=float).copy()
    c = (2.0 - dt_s / tau_s) / (2.0 + dt_s / tau_s)
    b = 0.5 * (1.0 - c)
    x = np.zeros(len(u))
    for k in range(1, len(u)):
        x[k] = c * x[k - 1] + b * (u[k] + u[k - 1])
    return x


def state_feedback_fit(rec: Record, surface: str, actuator: Actuator,
                       states: dict[str, np.ndarray]) -> tuple[dict[str, float], float, float] | None:
    """(coefficients, lag [s], r2) of ``surface``'s motion over the doublet ``rec`` fitted on the
    lagged command (``"x"``) and ``states`` (each its name's coefficient), the lag the best of
    :data:`LAGS_S` and the actuator's; None where the actuator's model of the command alone
    explains :data:`MIN_R2` of the motion (no state feedback), where the best fit explains less,
    or where the command has no effect in it."""
    d = rec[surface] - rec[surface][0]
    if float(np.ptp(d)) <= 0.0:
        return None
    dt, u, ones = rec_dt(rec), rec["u"], np.ones(len(d))
    _, r2_command, _ = _lstsq(d, {"x": lagged(u, actuator.tau_s, dt), "c": ones})
    if r2_command >= MIN_R2:
        return None
    best: tuple[dict[str, float], float, float] | None = None
    for tau in sorted({actuator.tau_s, *LAGS_S}):
        coef, r2, _ = _lstsq(d, {"x": lagged(u, tau, dt), **states, "c": ones})
        if best is None or r2 > best[2]:
            best = (coef, tau, r2)
    return best if best is not None and best[2] >= MIN_R2 and abs(best[0]["x"]) > 1e-9 else None


def surface_feedback(rec: Record, actuator: Actuator) -> SurfaceFeedback | None:
    """The FCS's feedback to the elevator over the pitch doublet ``rec`` (:func:`state_feedback_fit`
    on the pitch rate and the angle of attack)."""
    fit = state_feedback_fit(rec, "elevator_rad", actuator,
                             {"q": rec["q_radps"], "alpha": rec["alpha_rad"] - rec["alpha_rad"][0]})
    if fit is None:
        return None
    coef, tau, r2 = fit
    return SurfaceFeedback(coef["x"], tau, coef["q"], coef["alpha"], r2)


def fold(pitch: PitchPlant, fb: SurfaceFeedback) -> tuple[PitchPlant, Actuator]:
    """The pitch plant and the elevator's actuator seen from the command (module docstring)."""
    a3 = pitch.a_th3
    return (replace(pitch, a_th1=pitch.a_th1 - a3 * fb.per_q_s, a_th2=pitch.a_th2 - a3 * fb.per_alpha),
            Actuator(fb.per_command_rad, fb.tau_s))
