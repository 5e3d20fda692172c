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

from harness.autopilot.inner_identify import Actuator, Record, YawPlant
from harness.autopilot.pitch_fcs import state_feedback_fit
from harness.autopilot.rudder_feedback import RudderFeedback


def rudder_feedback(rec: Record, actuator: Actuator) -> RudderFeedback | None:
    """The FCS's feedback to the rudder over the rudder doublet ``rec``
    (:func:`harness.autopilot.pitch_fcs.state_feedback_fit` on the yaw rate and the sideslip)."""
    fit = state_feedback_fit(rec, "rudder_rad", actuator, {
        "r": rec["r_radps"] - rec["r_radps"][0], "beta": rec["beta_rad"] - rec["beta_rad"][0]})
    if fit is None:
        return None
    coef, tau, r2 = fit
    return RudderFeedback(coef["x"], tau, coef["r"], coef["beta"], r2)


def fold(yaw: YawPlant, fb: RudderFeedback) -> tuple[YawPlant, Actuator]:
    """The yaw plant and the rudder's actuator seen from the command (module docstring)."""
    n = yaw.n_dr
    return (replace(yaw, n_beta=yaw.n_beta + n * fb.per_beta, n_r=yaw.n_r + n * fb.per_r_s),
            Actuator(fb.per_command_rad, fb.tau_s))
