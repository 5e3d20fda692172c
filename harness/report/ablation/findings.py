"""The ablation page's findings: each a rule over measured numbers, its threshold beside it.

Every sentence of docs/reproduction/ablation.md that states a finding comes from one of these
functions; tests/test_ablation_findings.py feeds each the opposite data and sees it change.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

LOWER_RATIO = 0.8  # an escape "lowers" a figure below 0.8x the paper's law's
HIGHER_RATIO = 1.25  # and "raises" it above 1.25x; in between the two are "about the same"
GOAL_RMS_M = 1.0  # the goal the escapes are measured against: Figure 11 RMS 3-D error under 1 m ...
GOAL_MAX_M = 3.0  # ... and maximum 3-D error under 3 m on every aircraft ...
GOAL_RATIO = 1.5  # ... and held-out mean RMS 3-D within 1.5x of the tuned linear PID
NAV_NOISE_M = 1.0  # the own-position noise of the held-out family (harness/report/ablation/study.py), m
AXES = ("x", "y", "z")
AXIS_WORDS = {"x": "along track (E_x)", "y": "lateral (E_y)", "z": "vertical (E_z)"}


def _m(x: float) -> str:
    return "n/a" if not math.isfinite(x) else (f"{x:.3g}" if abs(x) < 100 else f"{x:.0f}")


def effect(what: str, paper: float, escaped: float) -> str:
    """``what`` (e.g. "x_channel on zagi, Figure 11") against the paper's law's value."""
    if not (math.isfinite(paper) and math.isfinite(escaped)):
        return f"{what}: not measurable (a run failed)."
    ratio = escaped / paper if paper > 0 else math.inf
    if ratio < LOWER_RATIO:
        verb = "lowers"
    elif ratio > HIGHER_RATIO:
        verb = "raises"
    else:
        return f"{what}: about the same as the paper's law ({_m(escaped)} m against {_m(paper)} m RMS 3-D)."
    return f"{what}: {verb} the RMS 3-D error from {_m(paper)} m to {_m(escaped)} m ({ratio:.2g}x the paper's law)."


def in_sample(flight: bool, figure: bool, goal: str = "escape_combined") -> str:
    """What a figure the goal set flies is worth as evidence: ``flight``, the flight is one of
    the set's own training cases; ``figure``, Figure 11 is (the flight is a variant of it, e.g.
    with other own-position noise). Empty when neither: a case the set was not tuned on."""
    if flight:
        return f"in-sample: Figure 11 is one of {goal}'s own training cases, so this is not a held-out result"
    if figure:
        return (f"near in-sample: Figure 11 is one of {goal}'s own training cases; this variant of it is not, but "
                "it is no held-out case either")
    return ""


def _note(sample: str) -> str:
    return f" ({sample})" if sample else ""


def goal_on_figure11(aircraft: str, rms_m: float, max_m: float, sample: str = "") -> str:
    """The goal's Figure 11 part on one aircraft: met or, if not, which bound is missed;
    ``sample`` (:func:`in_sample`) says whether Figure 11 was one of the set's training cases."""
    missed = []
    if not rms_m < GOAL_RMS_M:
        missed.append(f"RMS 3-D {_m(rms_m)} m is not under {GOAL_RMS_M:g} m")
    if not max_m < GOAL_MAX_M:
        missed.append(f"maximum {_m(max_m)} m is not under {GOAL_MAX_M:g} m")
    if not missed:
        return (f"On {aircraft} the escape set meets the Figure 11 goal{_note(sample)}: RMS 3-D {_m(rms_m)} m "
                f"(< {GOAL_RMS_M:g}), maximum {_m(max_m)} m (< {GOAL_MAX_M:g}).")
    return f"On {aircraft} the escape set misses the Figure 11 goal{_note(sample)}: " + "; ".join(missed) + "."


def goal_on_heldout(aircraft: str, family: str, ratio: float) -> str:
    """The goal's held-out part: the escape set's mean RMS 3-D over the tuned linear PID's."""
    if not math.isfinite(ratio):
        return f"On {aircraft}, {family}: not comparable (a run failed)."
    if ratio <= GOAL_RATIO:
        return f"On {aircraft}, {family}: within {GOAL_RATIO:g}x of the tuned linear PID ({ratio:.2f}x)."
    return f"On {aircraft}, {family}: {ratio:.2f}x the tuned linear PID, beyond the goal's {GOAL_RATIO:g}x."


def against_same_air_data(aircraft: str, family: str, ratio_plain: float, ratio_air: float) -> str:
    """The goal's held-out ratio read beside the same ratio against the linear PID given the
    same air data (``ratio_air``: the wind triangle and flight-path pitch of the escapes):
    whether the law or the air data meets it."""
    if not (math.isfinite(ratio_plain) and math.isfinite(ratio_air)):
        return (f"On {aircraft}, {family}: against the linear PID with the same air data not comparable "
                "(a run failed).")
    if ratio_air <= GOAL_RATIO:
        return (f"On {aircraft}, {family}: within {GOAL_RATIO:g}x of the linear PID with the same air data "
                f"too ({ratio_air:.2f}x).")
    if ratio_plain <= GOAL_RATIO:
        return (f"On {aircraft}, {family}: within {GOAL_RATIO:g}x of the plain linear PID only through the air "
                f"data: the linear PID given the same air data is {ratio_air:.2f}x better.")
    return f"On {aircraft}, {family}: {ratio_air:.2f}x the linear PID with the same air data."


def owes_most(aircraft: str, all_on_m: float, without_m: Mapping[str, float]) -> str:
    """Which of the set's escapes its Figure 11 RMS 3-D owes most to (the largest rise when it
    alone is off), and which change it by less than the "about the same" band."""
    finite = {k: v for k, v in without_m.items() if math.isfinite(v)}
    failed = sorted(set(without_m) - set(finite))
    if not math.isfinite(all_on_m) or all_on_m <= 0 or not (finite or failed):
        return f"On {aircraft}, what the set owes to each escape is not measurable (a run failed)."
    parts = []
    if failed:
        parts.append(f"without {', '.join(failed)} the run fails")
    if finite:
        key = max(finite, key=finite.__getitem__)
        parts.append(f"it owes most to {key} (without it {_m(all_on_m)} -> {_m(finite[key])} m RMS 3-D, "
                     f"{finite[key] / all_on_m:.2g}x)")
        idle = [k for k, v in finite.items() if LOWER_RATIO <= v / all_on_m <= HIGHER_RATIO]
        if idle:
            parts.append(f"without {', '.join(idle)} about the same ({LOWER_RATIO:g}-{HIGHER_RATIO:g}x)")
    return f"On {aircraft}, Figure 11: " + "; ".join(parts) + "."


def dominant_axis(rms_m: Mapping[str, float]) -> str:
    """Which axis carries most of a run's error (``{"x": .., "y": .., "z": ..}`` RMS [m])."""
    axis = max(AXES, key=lambda a: rms_m.get(a, -math.inf) if math.isfinite(rms_m.get(a, math.nan)) else -math.inf)
    total = math.sqrt(sum(rms_m[a] ** 2 for a in AXES if math.isfinite(rms_m.get(a, math.nan))))
    share = rms_m[axis] ** 2 / total**2 if total > 0 else math.nan
    return (f"most of its error is {AXIS_WORDS[axis]}: {_m(rms_m[axis])} m RMS, "
            f"{share:.0%} of the squared 3-D RMS")


def best_of(values: Mapping[str, float], what: str) -> str:
    """The row with the lowest finite value (``what``: the figure, e.g. "mean held-out RMS 3-D")."""
    finite = {k: v for k, v in values.items() if math.isfinite(v)}
    if not finite:
        return f"No row has a measurable {what}."
    best = min(finite, key=finite.__getitem__)
    return f"The lowest {what} is {best}'s ({_m(finite[best])} m)."


def goal_overall(figure11_met: Mapping[str, bool], heldout_met: Mapping[str, bool], figure11_in_sample: bool = False,
                 equal_budget: bool = True) -> str:
    """The whole goal: Figure 11 on every aircraft and every held-out family. Met with Figure 11
    one of the set's training cases (``figure11_in_sample``) or with a larger tuning budget than
    the rows it is held against (not ``equal_budget``), the goal as stated is met but says
    nothing held-out of the law: the sentence says which of the two it rests on."""
    fails = [a for a, ok in figure11_met.items() if not ok]
    held = [k for k, ok in heldout_met.items() if not ok]
    caveats = []
    if figure11_in_sample:
        caveats.append("its Figure 11 part is in-sample (Figure 11 is one of the set's own training cases)")
    if not equal_budget:
        caveats.append("its held-out part compares it with rows that had a smaller tuning budget and other "
                       "training cases (Budget, above)")
    if not fails and not held:
        if not caveats:
            return "The escape set meets the whole goal: Figure 11 on every aircraft and every held-out family."
        return ("The escape set meets the goal's bounds as the goal states them (Figure 11 on every aircraft, every "
                "held-out family), but this is not a held-out conclusion: " + "; ".join(caveats) + ".")
    parts = []
    if fails:
        parts.append("Figure 11 on " + ", ".join(fails))
    if held:
        parts.append(f"{len(held)} of {len(heldout_met)} held-out family comparisons")
    return ("The escape set does not meet the goal: it misses " + " and ".join(parts)
            + (f" ({'; '.join(caveats)})" if caveats else "") + ".")


def goal_under_noise(aircraft: str, noise_m: float, rms_m: float, max_m: float, base_rms_m: float,
                     sample: str = "") -> str:
    """Figure 11 flown with ``noise_m`` of own-position noise: whether the goal's bounds still hold,
    and the RMS against the tuned linear PID's on the same noisy case (``base_rms_m``);
    ``sample`` as :func:`goal_on_figure11`'s."""
    where = f"On {aircraft}, Figure 11 with {noise_m:g} m of own-position noise{_note(sample)}"
    if not (math.isfinite(rms_m) and math.isfinite(max_m)):
        return f"{where}: not measurable (a run failed)."
    ratio = rms_m / base_rms_m if math.isfinite(base_rms_m) and base_rms_m > 0 else math.nan
    against = f"; {ratio:.2f}x the tuned linear PID's {_m(base_rms_m)} m" if math.isfinite(ratio) else ""
    held = rms_m < GOAL_RMS_M and max_m < GOAL_MAX_M
    verdict = ("the goal's bounds still hold" if held else
               "the goal's bounds do not hold: they are met with the exact own state only")
    return f"{where}: RMS 3-D {_m(rms_m)} m, maximum {_m(max_m)} m, {verdict}{against}."


OFFSET_SHARE = 0.5  # a built-in offset of half the goal's RMS bound or more "takes up" the budget


def built_in_offset(offset_m: float, x_form: str) -> str:
    """The along-track settling offset the gains build in (eq. 2, ``equilibrium_error_x_m``)
    against the goal's RMS bound: a floor under RMS E_x that no gust causes."""
    size = abs(offset_m)
    where = "ahead of" if offset_m < 0 else "behind"
    if size >= OFFSET_SHARE * GOAL_RMS_M:
        return (f"Its gains ({x_form} form) settle {_m(size)} m {where} the point with no wind at all "
                f"(eq. 2), {size / GOAL_RMS_M:.0%} of the goal's {GOAL_RMS_M:g} m RMS by itself.")
    return (f"Its gains ({x_form} form) settle {_m(size)} m {where} the point with no wind (eq. 2), "
            f"small against the goal's {GOAL_RMS_M:g} m RMS.")


def closest(rows: Mapping[str, Mapping[str, float]]) -> tuple[str, str]:
    """The row nearest the goal on Figure 11: the lowest worst-aircraft RMS 3-D (``rows``:
    label -> aircraft -> RMS 3-D [m]). Returns the label and the sentence."""
    worst = {lab: max(v.values()) for lab, v in rows.items() if v and all(math.isfinite(x) for x in v.values())}
    if not worst:
        return "", "No AAPF-PID row flew Figure 11 on every aircraft."
    best = min(worst, key=worst.__getitem__)
    each = ", ".join(f"{a} {_m(x)} m" for a, x in rows[best].items())
    return best, (f"The AAPF-PID row closest to the goal on Figure 11 is {best}: worst RMS 3-D over the aircraft "
                  f"{_m(worst[best])} m ({each}).")


def cross_fidelity(what: str, ratios: Mapping[str, tuple[float, int, int, float]],
                   js: Mapping[str, float] | None = None, pm: Mapping[str, float] | None = None) -> str:
    """Whether the point mass like an aircraft predicts its JSBSim runs for one row of the
    ablation: ``ratios`` family -> (median ratio of RMS 3-D, point mass / JSBSim; runs within
    the factor of harness/report/plant/fidelity.py; runs; the ratio furthest from 1). Where a family
    is not, what the JSBSim Figure 11 run (indicators ``js``, the point mass's ``pm``) shows
    that the point mass lacks."""
    from harness.report.plant.fidelity import GOAL_FACTOR, figure11_difference

    outside = {f: r for f, r in ratios.items() if r[1] < r[2]}
    if not outside:
        return (f"{what}: the point mass predicts JSBSim within a factor of {GOAL_FACTOR:g} in every run ("
                + ", ".join(f"{f}: ratio {r[0]:.2g}" for f, r in ratios.items()) + ").")
    parts = []
    for f, (median, k, n, far) in outside.items():
        word = "a run failed" if not math.isfinite(far) else ("under-predicts" if far < 1.0 else "over-predicts")
        parts.append(f"{f}: {k} of {n} within, median ratio {median:.2g}, furthest {far:.2g} ({word})")
    text = (f"{what}: the point mass is not within a factor of {GOAL_FACTOR:g} of JSBSim in every run ("
            + "; ".join(parts) + ").")
    return text + figure11_difference(js, pm)


def any_row_meets(aircraft: str, rows: Mapping[str, tuple[float, float]]) -> str:
    """Whether any Figure 11 row of the ablation on ``aircraft`` (``rows``: label -> (RMS 3-D,
    maximum 3-D) [m]; every controller, the tuned linear PID included) is inside both of the
    goal's bounds; if none is, the lowest RMS and the lowest maximum and whose they are: a bound
    no controller measured here reaches is a limit of the airframe as flown, not of one law."""
    finite = {k: v for k, v in rows.items() if all(math.isfinite(x) for x in v)}
    if not finite:
        return f"On {aircraft} no row flew Figure 11."
    ok = [k for k, (rms, mx) in finite.items() if rms < GOAL_RMS_M and mx < GOAL_MAX_M]
    if ok:
        return (f"On {aircraft}, {len(ok)} of {len(finite)} Figure 11 rows are inside both bounds "
                f"(RMS 3-D < {GOAL_RMS_M:g} m, maximum < {GOAL_MAX_M:g} m): " + ", ".join(ok) + ".")
    best_rms = min(finite, key=lambda k: finite[k][0])
    best_max = min(finite, key=lambda k: finite[k][1])
    return (f"On {aircraft} none of the {len(finite)} Figure 11 rows, the tuned linear PID included, is inside both "
            f"bounds: the lowest RMS 3-D is {best_rms}'s ({_m(finite[best_rms][0])} m, maximum "
            f"{_m(finite[best_rms][1])} m), the lowest maximum {best_max}'s ({_m(finite[best_max][1])} m).")


def sensitivity(aircraft: str, scales: Mapping[float, tuple[float, float]], sample: str = "") -> str:
    """Figure 11 with the shipped gains all scaled by each factor (``scales``: factor -> (RMS 3-D,
    maximum 3-D) [m]): the spread of both, and in how many runs both goal bounds hold. A spread
    that straddles a bound, or that is wide against the nominal, says that the set's figure is
    one draw of a sensitive flight, not a margin. ``sample`` as :func:`goal_on_figure11`'s."""
    ok = {f: v for f, v in scales.items() if all(math.isfinite(x) for x in v)}
    if not ok:
        return f"On {aircraft} no scaled-gain run flew Figure 11."
    rms = [v[0] for v in ok.values()]
    mx = [v[1] for v in ok.values()]
    inside = sum(r < GOAL_RMS_M and m < GOAL_MAX_M for r, m in ok.values())
    lo, hi = min(ok), max(ok)
    wide = (max(mx) - min(mx)) > SPREAD_SHARE * min(mx)
    return (f"On {aircraft}, Figure 11 with the shipped gains all scaled by {lo:g} to {hi:g} ({len(ok)} runs"
            f"{'; ' + sample if sample else ''}): "
            f"RMS 3-D {_m(min(rms))} to {_m(max(rms))} m, maximum {_m(min(mx))} to {_m(max(mx))} m; both goal bounds "
            f"hold in {inside} of {len(ok)}" + (f"; the maximum moves by more than {SPREAD_SHARE:.0%} for gain "
                                                 f"changes of at most {max(abs(hi - 1), abs(1 - lo)):.0%}."
                                                 if wide else "; the maximum is steady."))


SPREAD_SHARE = 0.2  # a maximum that moves by more than 20 % of its lowest value is "sensitive"


def seeds_alike(where: str, family: str, spreads: Mapping[str, float]) -> str | None:
    """A held-out family whose seeds fly alike: ``spreads`` controller -> the largest minus the
    smallest RMS 3-D over the family's runs [m]. If every controller's runs are identical
    (within :data:`SAME_M`), the seeds change nothing on this plant (no turbulence model), and
    the family's ratios compare nothing; None when the runs differ."""
    finite = [v for v in spreads.values() if math.isfinite(v)]
    if not finite or max(finite) > SAME_M:
        return None
    return (f"On {where}, {family}: every run of every controller flies alike whatever its seed (spread at most "
            f"{max(finite):.2g} m): the seeds change nothing on this plant, so this family's ratios compare nothing.")


SAME_M = 1e-9  # runs whose RMS 3-D differ by no more than this [m] are the same flight


FAIR_RACE = "leaderboard/leaderboard.md"  # the fair race (aapf-bench suites/gusttrack.yaml), beside the page


def budgets(rows: Mapping[str, tuple[int, int, str, int]]) -> str:
    """Whether every row had the same tuning budget: ``rows`` label -> (trials that went into
    its gains, how many searches they came from, its training set, that set's cases). Rows of
    one budget are named together; where budgets differ the sentence says the comparison is not
    one of equal budgets and points to the fair race (:data:`FAIR_RACE`)."""
    if not rows:
        return "No row's tuning budget is known."
    groups: dict[tuple[int, int, str, int], list[str]] = {}
    for label, b in rows.items():
        groups.setdefault(tuple(b), []).append(label)  # type: ignore[arg-type]

    def what(b: tuple[int, int, str, int]) -> str:
        trials, searches, training, cases = b
        return (f"{trials} trials over {searches} search{'es' if searches != 1 else ''} on the {cases} cases of "
                f"`{training}`")

    if len(groups) == 1:
        ((b, _),) = groups.items()
        return f"Every row had the same tuning budget: {what(b)}."
    order = sorted(groups.items(), key=lambda kv: (len(kv[1]), -kv[0][0]))
    parts = []
    for i, (b, labels) in enumerate(order):
        last = i == len(order) - 1
        who = f"the other {len(labels)} rows" if last and len(labels) > 3 else ", ".join(f"`{x}`" for x in labels)
        parts.append(f"{who} had {what(b)}")
    trials = [b[0] for b in groups]
    return ("The rows did not have the same tuning budget: " + "; ".join(parts)
            + f" ({max(trials) / min(trials):.0f}x between the largest and the smallest trial count). The comparisons "
            "between these rows are therefore not of equal budgets; the fair race, one budget and one training "
            f"set for every entry, is [`{FAIR_RACE}`]({FAIR_RACE}).")


def tuned_with_keys(rows: Mapping[str, tuple[tuple[str, ...], Mapping[str, int], int]]) -> str:
    """Whether the rows that fix keys on top of their law's tune (escapes, air data) were tuned
    with them: ``rows`` label -> (the keys, aircraft -> the best trial, trials flown with the
    keys on each aircraft). A best trial 0 is the start, the law's gains found without the keys."""
    keyed = {k: v for k, v in rows.items() if v[0]}
    if not keyed:
        return "No tuned row fixes keys of its own on top of its law's tune."
    kept = [k for k, (_, best, _) in keyed.items() if all(b == 0 for b in best.values())]
    moved = {k: best for k, (_, best, _) in keyed.items() if k not in kept}
    parts = []
    if kept:
        n = sorted({v[2] for k, v in keyed.items() if k in kept})
        runs = f"{n[0]}" if len(n) == 1 else f"{n[0]}-{n[-1]}"
        its = "its" if len(kept) == 1 else "their"
        parts.append(", ".join(f"`{k}`" for k in kept) + f" kept the start on every aircraft (best trial 0 of the "
                     f"{runs} trials flown with {its} keys): the gains flown are {its} law's committed tune, found "
                     "without those keys, with the keys switched on, not gains tuned with them")
    if moved:
        parts.append(", ".join(f"`{k}` (best trial " + ", ".join(f"{b} on {a}" for a, b in best.items()) + ")"
                               for k, best in moved.items()) + " found better gains with its keys than the start")
    return "Of the tuned rows that fix keys of their own: " + "; ".join(parts) + "."


def tuned_intro(goal: str, equal_budget: bool, figure11_in_sample: bool) -> str:
    """The opening of the tuned rows' section: how the rows were tuned, and what the goal set's
    Figure 11 column is worth (:func:`in_sample`)."""
    how = ("Every row tuned by aapf-tune with the same budget (above)" if equal_budget else
           f"Every row but `{goal}` tuned by this command, with the budgets above (not equal ones)")
    sample = (", and its Figure 11 column is in-sample: Figure 11 is one of its own training cases"
              if figure11_in_sample else "")
    return (f"{how}; `{goal}` is `scenarios/{goal}.yaml` as shipped (one gain set for both aircraft, not tuned by "
            f"this command{sample}).")
