"""The yaw plant seen from the rudder command where the model's FCS feeds the state back to the
rudder (a yaw damper in the model's own flight controls: the A320's rudder sum adds 2 r and
-5 beta, normalised, to the pedals' command before the rudder).

The yaw fit of :mod:`harness.autopilot.inner_identify` is on the rudder's position, so it finds
the bare airframe, and the actuator identified from a command step sees the rudder pulled back
by the damper as the aircraft answers (the A320's: 0.068 rad at full command where the direct
path is 0.436 rad). The autopilot then scales its rudder gains by the smaller figure and adds
its own damper to the model's: at the A320's cruise the two swung the rudder from stop to stop,
the heading +-12 deg at 0.3 Hz with the wings level. As for the elevator of a fly-by-wire
(:mod:`harness.autopilot.pitch_fcs`), where the actuator's model of the command explains less
than :data:`~harness.autopilot.inner_identify.MIN_R2` of the rudder over the rudder doublet, the
rudder is fitted on the lagged command, the yaw rate and the sideslip,
``dr = g_u x + g_r r + g_b beta + c``, and those terms are folded into the plant:
``r' = (N_b + N_dr g_b) beta + (N_r + N_dr g_r) r + N_dr g_u x``, the rudder's actuator becoming
``g_u`` per unit command with that lag.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from harness.autopilot.inner_identify import MIN_R2, Actuator, Record, YawPlant, _lstsq, rec_dt
from harness.autopilot.pitch_fcs import LAGS_S, lagged
from harness.autopilot.rudder_feedback import RudderFeedback


def rudder_feedback(rec: Record, actuator: Actuator) -> RudderFeedback | None:
    """The FCS's feedback to the rudder over the rudder doublet ``rec``; None where the actuator's
    model of the command explains :data:`MIN_R2` of the rudder's motion (no state feedback: the
    plant on the surface is the one the command drives) or where the state's terms do not
    explain it either."""
    d = rec["rudder_rad"] - rec["rudder_rad"][0]
    if float(np.ptp(d)) <= 0.0:
        return None
    dt, u, ones = rec_dt(rec), rec["u"], np.ones(len(d))
    _, r2_command, _ = _lstsq(d, {"x": lagged(u, actuator.tau_s, dt), "c": ones})
    if r2_command >= MIN_R2:
        return None
    r, beta = rec["r_radps"] - rec["r_radps"][0], rec["beta_rad"] - rec["beta_rad"][0]
    best: RudderFeedback | None = None
    for tau in sorted({actuator.tau_s, *LAGS_S}):
        coef, r2, _ = _lstsq(d, {"x": lagged(u, tau, dt), "r": r, "beta": beta, "c": ones})
        if best is None or r2 > best.r2:
            best = RudderFeedback(coef["x"], tau, coef["r"], coef["beta"], r2)
    return best if best is not None and best.r2 >= MIN_R2 and abs(best.per_command_rad) > 1e-9 else None


def fold(yaw: YawPlant, fb: RudderFeedback) -> tuple[YawPlant, Actuator]:
    """The yaw plant and the rudder's actuator seen from the command (module docstring)."""
    n = yaw.n_dr
    return (replace(yaw, n_beta=yaw.n_beta + n * fb.per_beta, n_r=yaw.n_r + n * fb.per_r_s),
            Actuator(fb.per_command_rad, fb.tau_s))
