"""The reports' findings: each sentence that states what the runs show is made here, by a rule
from the measured numbers, with its threshold beside it.

Pure functions of plain numbers and mappings (a run's summary, a sweep row, a claim): the
reports (build.py, aircraft.py, plant_render.py, formation.py) call them, and
tests/test_findings.py feeds each rule data and the opposite data and sees the sentence change.
No measured value and no scenario constant is typed into the prose: the point's speed and the
limits come in as arguments, read from the scenario by the caller.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from harness.metrics.regime import ACROSS_KEY, REGIMES

# Thresholds of the rules, each stated once.
MOSTLY = 0.5  # a fraction of the window above this is "most of the window"
SPEED_MATCH_MPS = 0.1  # |mean along-track speed - the point's| under this: "keeps pace"
SAME_FACTOR = 1.5  # two figures within this factor of each other are "about the same"
PREDICTS_FACTOR = 2.0  # one plant predicts another's RMS if the ratio lies within this factor
FAR_OFF_M = 5.0  # a formation grid point with an RMS 3-D error beyond this is "far off"


def _f(v: Any) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def pct(x: float) -> str:
    return "n/a" if not math.isfinite(x) else f"{100.0 * x:.0f} %"


def g3(x: float) -> str:
    return "n/a" if not math.isfinite(x) else f"{x:.3g}"


# --- one run: what saturates, where the UAV is ---------------------------------------------


def saturation_phrase(summary: Mapping, airspeed_min_mps: float, airspeed_max_mps: float) -> str:
    """What the airspeed setpoint does over the window, from its two limit fractions."""
    hi = _f(summary.get("airspeed_setpoint_at_max_fraction"))
    lo = _f(summary.get("airspeed_setpoint_at_min_fraction"))
    if not (math.isfinite(hi) and math.isfinite(lo)):
        return "the airspeed setpoint: no data"
    if hi > MOSTLY:
        return f"the airspeed setpoint sits at its maximum ({airspeed_max_mps:g} m/s) {pct(hi)} of the window"
    if lo > MOSTLY:
        return f"the airspeed setpoint sits at its minimum ({airspeed_min_mps:g} m/s) {pct(lo)} of the window"
    if hi + lo > MOSTLY:
        return (f"the airspeed setpoint switches between its limits ({airspeed_min_mps:g} and "
                f"{airspeed_max_mps:g} m/s: {pct(lo)} and {pct(hi)} of the window)")
    return (f"the airspeed setpoint stays between its limits most of the window (at the maximum {pct(hi)}, "
            f"the minimum {pct(lo)})")


def heading_phrase(summary: Mapping) -> str:
    """How much of the window the heading command points across the course, and whether the
    lateral command dominates (the second only for a controller that has V_x, V_y)."""
    across = _f(summary.get(ACROSS_KEY))
    vy = _f(summary.get("vy_exceeds_vx_fraction"))
    text = f"the heading offset is beyond 80 deg {pct(across)} of the window"
    if math.isfinite(vy):
        text += f" and |V_y| > |V_x| {pct(vy)}"
    return text


def position_phrase(summary: Mapping) -> str:
    """Ahead of or behind the point (the sign of the mean E_x: positive, the point is ahead)
    and whether the UAV outruns it, falls back or keeps pace (the mean along-track speed
    against the point's, :data:`SPEED_MATCH_MPS`)."""
    ex = _f(summary.get("mean_error_x_m"))
    dv = _f(summary.get("along_track_speed_excess_mps"))
    if not math.isfinite(ex):
        return "its position along track: no data"
    where = f"{abs(ex):.3g} m {'ahead of' if ex < 0 else 'behind'} the point on average"
    if not math.isfinite(dv):
        return f"the UAV flies {where}"
    if dv > SPEED_MATCH_MPS:
        pace = f"outruns it by {dv:.2g} m/s"
    elif dv < -SPEED_MATCH_MPS:
        pace = f"falls back by {-dv:.2g} m/s"
    else:
        pace = f"keeps pace with it (within {SPEED_MATCH_MPS:g} m/s)"
    return f"the UAV flies {where} and {pace}"


def run_finding(label: str, summary: Mapping, airspeed_min_mps: float, airspeed_max_mps: float) -> str:
    """One run in a sentence: its regime, what saturates, the heading, where the UAV is and
    the x integral at the end."""
    regime = str(summary.get("regime", "unknown"))
    parts = [saturation_phrase(summary, airspeed_min_mps, airspeed_max_mps), heading_phrase(summary),
             position_phrase(summary)]
    x_int = _f(summary.get("x_integral_end_m_s"))
    if math.isfinite(x_int):
        parts.append(f"the x integral ends at {x_int:,.0f} m s")
    return f"{label}: **{regime}**; " + "; ".join(parts) + "."


def regime_counts(regimes: Sequence[str]) -> str:
    """'12 trapped, 1 limit_cycle of 13 runs' (in the order of :data:`REGIMES`)."""
    n = len(regimes)
    parts = [f"{sum(r == name for r in regimes)} {name}" for name in REGIMES if name in regimes]
    other = [r for r in regimes if r not in REGIMES]
    if other:
        parts.append(f"{len(other)} without a regime")
    return ", ".join(parts) + f" of {n} runs"


# --- claims ----------------------------------------------------------------------------------


def claim_counts(claims: Sequence[Any]) -> dict[str, int]:
    """holds / does not hold / not comparable, counted."""
    out = {"holds": 0, "does not hold": 0, "not comparable": 0}
    for c in claims:
        out["not comparable" if not c.comparable else "holds" if c.holds else "does not hold"] += 1
    return out


def claims_sentence(by_reading: Mapping[str, Sequence[Any]]) -> str:
    """How many checks hold, fail and cannot be judged, per reading; then whether the paper's
    results are reproduced (all judged claims hold and none is unjudged)."""
    parts, reproduced = [], True
    for reading, claims in by_reading.items():
        k = claim_counts(claims)
        parts.append(f"with `{reading}` {k['holds']} hold, {k['does not hold']} do not and "
                     f"{k['not comparable']} are not comparable")
        reproduced &= k["holds"] == len(claims)
    n = len(next(iter(by_reading.values()), []))
    verdict = ("The paper's gains give the paper's results here." if reproduced else
               "The paper's gains do not give the paper's results here.")
    return f"Of the {n} checks, " + "; ".join(parts) + f". {verdict}"


def holding_sentence(by_reading: Mapping[str, Sequence[Any]]) -> str:
    """Which claims hold in every reading, which in some; or that none does."""
    keys = list(dict.fromkeys(c.key for cs in by_reading.values() for c in cs))
    holds = {k: [r for r, cs in by_reading.items() for c in cs if c.key == k and c.comparable and c.holds]
             for k in keys}
    every = [k for k in keys if len(holds[k]) == len(by_reading)]
    some = [k for k in keys if 0 < len(holds[k]) < len(by_reading)]
    if not every and not some:
        return "No claim holds in either reading."
    out = []
    if every:
        out.append("holding in every reading: " + ", ".join(every))
    if some:
        out.append("in one reading only: " + ", ".join(f"{k} ({', '.join(holds[k])})" for k in some))
    return "Claims " + "; ".join(out) + "."


def not_comparable_sentence(by_reading: Mapping[str, Sequence[Any]]) -> str:
    """Why the unjudged claims are unjudged: the regimes that stop them, counted."""
    why: dict[str, int] = {}
    for cs in by_reading.values():
        for c in cs:
            if not c.comparable:
                regime = c.not_comparable.split(" in ", 1)[0]
                why[regime] = why.get(regime, 0) + 1
    if not why:
        return "Every claim is judged: each compared run is tracking."
    return ("Not comparable, because a compared run is not tracking: "
            + ", ".join(f"{n} by a {r} run" for r, n in why.items()) + " (harness/metrics/regime.py).")


# --- the law's own arithmetic, stated when the data call for it -----------------------------

TRAP_MECHANISM = (
    "How eq. 12-18 make the trap, in the law's own terms (the regime figures above measure it): once "
    "the UAV is ahead of the point (r = -e_x > 0), eq. 12 gives PID_x = n / (1 + s r^2), which falls "
    "towards 0 as r grows; V_x follows it, so eq. 16's heading offset atan2(V_y, V_x) goes to +-90 deg "
    "with the sign of V_y, and eq. 18's |V| becomes |V_y|, beyond the airspeed limit whenever |V_y| is. "
    "With delta_Ix1 > 0 the gated x integral adds delta_Ix1 |I_x| to the slope s: eq. 8's gate passes "
    "the accumulator while it and r share a sign, and nothing resets it.")
"""Printed by the reports only when a run is ``trapped`` (the rule is at the call)."""


def relay_sentence(alpha: float, v_l_mps: float, v_max_mps: float) -> str:
    """Whether the printed reading's command at the point, alpha V_L, is beyond the airspeed
    limit (the along-track channel then acts as a relay)."""
    n = alpha * v_l_mps
    if n > v_max_mps:
        return (f"For alpha = {alpha:g} the commanded speed at the point is {n:g} m/s, above the "
                f"{v_max_mps:g} m/s limit, so the along-track channel works as a relay.")
    return (f"For alpha = {alpha:g} the commanded speed at the point is {n:g} m/s, within the "
            f"{v_max_mps:g} m/s limit.")


def lower_sentence(values: Mapping[str, float], subject: str) -> str:
    """Which of some labelled values is the lowest, and by what factor over the next
    (:data:`SAME_FACTOR`: 'about the same')."""
    finite = sorted((v, k) for k, v in values.items() if math.isfinite(v))
    if len(finite) < 2:
        return f"{subject}: not enough data."
    (v0, k0), (v1, _) = finite[0], finite[1]
    listing = ", ".join(f"{k} {g3(v)} m" for k, v in values.items())
    if v0 > 0 and v1 / v0 < SAME_FACTOR:
        return f"{subject} is about the same in both ({listing})."
    return f"{subject} is lowest with {k0} ({listing})."


# --- comparisons of two numbers ----------------------------------------------------------


def ratio_phrase(a: float, b: float, what: str) -> str:
    """'<what> X -> Y m (N times lower)' / '(about the same)' / '(N times higher)'."""
    if not (math.isfinite(a) and math.isfinite(b)) or a <= 0 or b <= 0:
        return f"{what} {g3(a)} -> {g3(b)} m"
    r = a / b
    if r >= SAME_FACTOR:
        word = f"{r:.2g} times lower"
    elif r <= 1.0 / SAME_FACTOR:
        word = f"{1.0 / r:.2g} times higher"
    else:
        word = "about the same"
    return f"{what} {g3(a)} -> {g3(b)} m ({word})"


def baselines_sentence(aapf_rms: Mapping[str, float], best: Mapping[str, tuple[str, float]]) -> str:
    """Per scenario, the AAPF-PID's RMS 3-D with the paper's gains against the best baseline's:
    closer or farther by what factor (:data:`SAME_FACTOR` for 'about the same')."""
    parts = []
    for scen, rms in aapf_rms.items():
        if scen not in best:
            continue
        name, b = best[scen]
        parts.append(f"{scen}: {name} {g3(b)} m against {g3(rms)} m ("
                     + ("closer" if b * SAME_FACTOR <= rms else "farther" if b >= rms * SAME_FACTOR
                        else "about the same") + ")")
    if not parts:
        return "No baseline flew these scenarios."
    return "The best baseline on each scenario, RMS 3-D against the AAPF-PID's with the paper's gains: " + \
        "; ".join(parts) + "."


def predicts_phrase(predicted: float, measured: float) -> str:
    """Whether one plant's RMS predicts another's: the ratio, within :data:`PREDICTS_FACTOR` or not."""
    if not (math.isfinite(predicted) and math.isfinite(measured)) or predicted <= 0 or measured <= 0:
        return "no ratio (a run without figures)"
    r = predicted / measured
    ok = 1.0 / PREDICTS_FACTOR <= r <= PREDICTS_FACTOR
    return f"ratio {r:.2g}: {'predicts' if ok else 'does not predict'} it (within {PREDICTS_FACTOR:g}x)"


def spread_factor(values: Sequence[float]) -> float:
    """max / min of the finite positive values (1 for one value, NaN for none)."""
    v = [x for x in values if math.isfinite(x) and x > 0]
    return max(v) / min(v) if v else math.nan


def moves_sentence(factors: Mapping[str, float], subject: str) -> str:
    """Which varied properties move a figure by more than :data:`SAME_FACTOR` over the values
    tested, and which leave it about the same."""
    big = {k: v for k, v in factors.items() if math.isfinite(v) and v >= SAME_FACTOR}
    small = {k: v for k, v in factors.items() if math.isfinite(v) and v < SAME_FACTOR}
    out = []
    if big:
        out.append("moved by " + ", ".join(f"the {k} ({v:.3g}x)" for k, v in sorted(big.items(), key=lambda i: -i[1])))
    if small:
        out.append("about the same (under " + f"{SAME_FACTOR:g}x) over the " + ", ".join(small) + " tested")
    return f"{subject}: " + "; ".join(out) + "." if out else f"{subject}: no data."


# --- boundaries --------------------------------------------------------------------------


def boundary_cell(values: Sequence[float], passes: Sequence[bool], larger_is_better: bool, unit: str = "") -> str:
    """What a boundary sweep found, from its values and whether each passed: the range tested,
    and where the pass/fail line was crossed; a line crossed more than once is said to be
    non-monotonic, with the values that pass."""
    pairs = sorted(zip(values, passes, strict=True), reverse=larger_is_better)  # from the best plant
    if not pairs:
        return "none tested"
    lo, hi = min(values), max(values)
    tested = f"{len(pairs)} values, {lo:g}-{hi:g}{unit}"
    ok = [v for v, p in pairs if p]
    if not ok:
        return f"passes at none ({tested})"
    if len(ok) == len(pairs):
        return f"passes at every value ({tested})"
    flips = sum(1 for (_, a), (_, b) in zip(pairs, pairs[1:], strict=False) if a != b)
    if flips == 1 and pairs[0][1]:
        last_ok = ok[-1]
        first_bad = next(v for v, p in pairs if not p)
        word = "down to" if larger_is_better else "up to"
        return f"passes {word} {last_ok:g}{unit}, fails from {first_bad:g}{unit} ({tested})"
    return f"non-monotonic: passes at {', '.join(f'{v:g}' for v in ok)}{unit} only ({tested})"


# --- the datalink study (formation.py) -----------------------------------------------------


def link_matters_sentence(worst_ratio: Mapping[str, float], condition: str) -> str:
    """Whether a link condition matters: the worst RMS 3-D ratio to the exact link per
    controller, against :data:`SAME_FACTOR`."""
    listing = ", ".join(f"{c} {g3(v)}x" for c, v in worst_ratio.items())
    big = [c for c, v in worst_ratio.items() if math.isfinite(v) and v >= SAME_FACTOR]
    if not big:
        verdict = f"barely matter (every controller within {SAME_FACTOR:g}x of its exact-link error)"
    else:
        verdict = f"matter for {', '.join(big)} (beyond {SAME_FACTOR:g}x of the exact-link error)"
    return f"{condition} {verdict}: over the grid the worst RMS 3-D error is {listing} its exact-link value."


def reaches_sentence(ratio: Mapping[str, float], what: str) -> str:
    """Which controllers' figure the noise raises beyond :data:`SAME_FACTOR` (median ratios)."""
    listing = ", ".join(f"{c} {g3(v)}x" for c, v in ratio.items())
    big = [c for c, v in ratio.items() if math.isfinite(v) and v >= SAME_FACTOR]
    head = (f"the noise raises the {what} of {', '.join(big)} beyond {SAME_FACTOR:g}x" if big
            else f"the noise leaves every controller's {what} within {SAME_FACTOR:g}x")
    return f"{head} (median over the grid, as a multiple of the exact link's: {listing})"


def amplification_sentence(no_noise: float, lo: float, hi: float) -> str:
    """The D term's RMS with noise against without: amplified at every grid point if even the
    smallest ratio passes :data:`SAME_FACTOR`."""
    if not (math.isfinite(no_noise) and no_noise > 0):
        return "The D contribution: no data."
    r_lo, r_hi = lo / no_noise, hi / no_noise
    where = ("at every message rate tested" if r_lo >= SAME_FACTOR else
             "at some message rates only" if r_hi >= SAME_FACTOR else "at no message rate tested")
    return (f"The AAPF-PID's D contribution: {g3(no_noise)} m/s (median) without noise, {g3(lo)} to {g3(hi)} m/s "
            f"with 1 m noise ({g3(r_lo)} to {g3(r_hi)} times): the derivative terms amplify the noise {where} "
            f"(amplify: beyond {SAME_FACTOR:g}x).")


def spread_sentence(n_far: int, n: int, median_ratio: float) -> str:
    """Whether the error is bimodal over the grid: most points near the exact link's (median
    within :data:`SAME_FACTOR`) and some far off (beyond :data:`FAR_OFF_M`)."""
    if n_far and math.isfinite(median_ratio) and median_ratio < SAME_FACTOR:
        return (f"bimodal: the median grid point is within {SAME_FACTOR:g}x of the exact link, "
                f"{n_far} of {n} are beyond {FAR_OFF_M:g} m")
    if n_far:
        return (f"{n_far} of {n} grid points are beyond {FAR_OFF_M:g} m, and the median is {g3(median_ratio)}x "
                "the exact link")
    return f"no grid point beyond {FAR_OFF_M:g} m"
