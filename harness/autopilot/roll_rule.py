"""The roll hold's automatic bandwidth from the bank command's rate limit (pure computation,
python-control, no JSBSim).

Beard & McLain's saturation rule (sec. 6.1.1) sizes the roll loop for a step of the bank
command: full aileron at a bank error of ``saturation_error_deg``. The generic autopilot never
steps its bank command: it is rate limited at ``R`` (``aapf/roll-cmd-rate-limit-radps``, a
fraction of the steady roll rate at full aileron), so the aileron sees ramps at ``R``, the worst
of them a reversal (the command sweeping to ``+range`` and straight back to ``-range``). A loop
faster than the saturation rule keeps the aileron within full command through that reversal on
the airframes whose roll is slow against its damping (airliners, ``a_phi1`` near 1 1/s): their
saturation rule gives 0.8-2 rad/s, a reversal allows about twice that, and the outer loop's
limit cycle begins at a time scale inversely proportional to the roll loop's bandwidth.
:func:`reversal_bandwidth` is the fastest such loop, never slower than the saturation rule's.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np

from harness.autopilot import loop_design as ld

CAP = 4.0  # the bandwidth searched up to this many times the saturation rule's
_BISECTIONS = 12
_SAMPLE_S = 0.01
_SETTLE_S = 20.0  # simulated after the reversal has ended


def reversal_peak(a_phi1: float, a_phi2: float, gains: ld.Pid, rate_radps: float, range_rad: float,
                  servo_tau_s: float, delay_s: float) -> float:
    """The largest aileron command [rad] of the roll hold ``gains`` on the roll plant while its
    bank command ramps at ``rate_radps`` from 0 to ``+range_rad``, straight back to ``-range_rad``
    and home to 0 (the proportional and integral terms on the error, the derivative on the roll
    rate, as the generic autopilot: ``u = (kp + ki/s) phi_c / (1 + L)``)."""
    loop = ld.roll_loop(a_phi1, a_phi2, gains, servo_tau_s, delay_s)
    pi = ct.tf([gains.kp, gains.ki_per_s], [1.0, 0.0])
    to_aileron = ct.minreal(pi * ct.feedback(ct.tf([1.0], [1.0]), loop), verbose=False)
    t1 = range_rad / rate_radps
    t = np.arange(0.0, 4.0 * t1 + _SETTLE_S, _SAMPLE_S)
    command = np.interp(t, [0.0, t1, 3.0 * t1, 4.0 * t1], [0.0, range_rad, -range_rad, 0.0])
    _, u = ct.forced_response(to_aileron, t, command)
    return float(np.max(np.abs(u)))


def reversal_bandwidth(a_phi1: float, a_phi2: float, zeta: float, integrator_ratio: float, full_rad: float,
                       rate_radps: float, range_rad: float, servo_tau_s: float, delay_s: float,
                       saturation_radps: float) -> float:
    """The roll loop's natural frequency [rad/s]: the highest from ``saturation_radps`` (the
    saturation rule's) up to :data:`CAP` times it whose :func:`reversal_peak` stays within
    ``full_rad`` (bisection; the peak grows with the bandwidth), ``saturation_radps`` where even
    that one exceeds it."""
    def fits(w: float) -> bool:
        pid = ld.design_roll(a_phi1, a_phi2, w, zeta, integrator_ratio)
        peak = reversal_peak(a_phi1, a_phi2, pid, rate_radps, range_rad, servo_tau_s, delay_s)
        return math.isfinite(peak) and peak <= full_rad

    lo, hi = saturation_radps, CAP * saturation_radps
    if not fits(lo):
        return lo
    if fits(hi):
        return hi
    for _ in range(_BISECTIONS):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if fits(mid) else (lo, mid)
    return lo
