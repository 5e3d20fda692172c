"""The airspeed PI chosen by its step response on the identified plant (pure computation, no
JSBSim): the design ``aapf-aircraft tune`` tries when the crossover rule's step settles too late.

The crossover rule (:func:`harness.autopilot.loop_design.design_airspeed_crossover`, its zero a
fixed ratio below the crossover) suits a speed plant faster than its PI's zero. A slow engine
behind a slow speed pole (Camel's rotary engine: lag 7.7 s, ``a_v`` 0.11 1/s) leaves a closed-loop
pole near that zero, and the step creeps into its 5 % band for half a minute (the rule's PI:
30 s on the model, 35 s on the plant). Here the zero and the crossover are both searched: every
PI of a grid whose loop meets the declared margins is stepped on ``b_v/(s + a_v)`` through the
engine lag, and the one that settles soonest with at most half the allowed overshoot (the other
half for what the plant does not model) is chosen; Camel's settles in 15.5 s on the plant and
14.8 s on the model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg, signal

from harness.autopilot import loop_design as ld

CROSSOVER_SPAN = 20.0  # the grid's crossovers from the rule's bandwidth down to this many times below it
CROSSOVERS = 20
ZERO_RATIOS = (1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0)
STEP_HORIZON = 4.0  # the plant's step is flown this many times the longest settling allowed
SETTLE_BAND = 0.05  # the verification's: into 5 % of the step


@dataclass(frozen=True)
class SteppedPi:
    """A PI, its loop's margins, its crossover [rad/s], zero ratio, and its unit step on the
    plant: settling time into 5 % [s] and overshoot (a fraction of the step)."""

    pid: ld.Pid
    margins: ld.Margins
    crossover_radps: float
    zero_ratio: float
    settle_s: float
    overshoot: float


def plant_step(a_v: float, b_v: float, engine_tau_s: float, pid: ld.Pid, horizon_s: float,
               dt_s: float = 0.2) -> tuple[float, float]:
    """Settling time into 5 % [s] (nan: not within ``horizon_s``) and overshoot of the closed
    loop's unit step: the PI on ``b_v/(s + a_v)`` behind the engine lag ``1/(tau s + 1)``."""
    # (kp s + ki) b / (s (s + a_v) (tau s + 1) + (kp s + ki) b)
    num = np.array([pid.kp, pid.ki_per_s]) * b_v
    den = np.polyadd(np.polymul([1.0, 0.0], np.polymul([1.0, a_v], [engine_tau_s, 1.0])), num)
    a, b, c, d = signal.tf2ss(num, den)
    n = a.shape[0]
    # the exact discretisation of a held unit input (zero-order hold over dt_s)
    m = linalg.expm(np.block([[a, b], [np.zeros((1, n + 1))]]) * dt_s)
    ad, bd = m[:n, :n], m[:n, n]
    steps = int(round(horizon_s / dt_s))
    t = np.arange(steps + 1) * dt_s
    x, y = np.zeros(n), np.empty(steps + 1)
    for k in range(steps + 1):
        y[k] = float(c[0] @ x + d[0, 0])
        x = ad @ x + bd
    if not np.all(np.isfinite(y)):
        return math.nan, math.inf
    outside = np.flatnonzero(np.abs(y - 1.0) > SETTLE_BAND)
    if len(outside) and outside[-1] == len(y) - 1:
        return math.nan, max(0.0, float(y.max()) - 1.0)
    settle = float(t[outside[-1] + 1]) if len(outside) else 0.0
    return settle, max(0.0, float(y.max()) - 1.0)


def fastest_pi(a_v: float, b_v: float, engine_tau_s: float, delay_s: float, max_crossover_radps: float,
               phase_deg: float, gain_db: float, max_overshoot: float, horizon_s: float) -> SteppedPi | None:
    """The PI of the grid (crossovers up to ``max_crossover_radps``, :data:`ZERO_RATIOS`) whose
    loop (engine lag and ``delay_s``, :func:`harness.autopilot.loop_design.airspeed_loop`) meets
    ``phase_deg`` and ``gain_db`` and whose step on the plant settles soonest within ``horizon_s``
    with at most half of ``max_overshoot`` (ties: the lower crossover); None where none does."""
    best: SteppedPi | None = None
    top = max(max_crossover_radps, 1e-6)
    for w in np.geomspace(top / CROSSOVER_SPAN, top, CROSSOVERS):
        for ratio in ZERO_RATIOS:
            pid = ld.design_airspeed_crossover(a_v, b_v, engine_tau_s, float(w), ratio)
            settle, over = plant_step(a_v, b_v, engine_tau_s, pid, horizon_s)
            if not math.isfinite(settle) or over > 0.5 * max_overshoot:
                continue
            if best is not None and settle >= best.settle_s - 1e-9:
                continue
            # the margins (the costlier test) only for a step that would be chosen
            m = ld.margins(ld.airspeed_loop(a_v, b_v, pid, engine_tau_s, delay_s))
            if math.isfinite(m.phase_margin_deg) and m.phase_margin_deg >= phase_deg and m.gain_margin_db >= gain_db:
                best = SteppedPi(pid, m, float(w), ratio, settle, over)
    return best
