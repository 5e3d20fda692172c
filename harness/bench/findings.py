"""The leaderboard's findings: every sentence of the page made by a rule from the rows.

Pure functions of :class:`LeaderRow` lists (no files), so each rule can be fed the opposite
data in a test (tests/test_bench_findings.py). Only ``split == "test"`` rows are results; a
training row is never ranked, compared or quoted.

- :func:`ranking`: per aircraft, the entries by the geometric mean of their nominal test RMS
  3-D error (harness/bench/stats.py says why geometric), each with its ratio to the best and
  a paired bootstrap interval over the test cases, and its wins (cases where it is the best);
- :func:`question`: per aircraft and family, every AAPF entry against the best non-AAPF entry
  *with the same information* (the race's one fair comparison), and :func:`answer` the
  sentences: where an AAPF entry's interval lies wholly below 1, it beats it there;
- :func:`robustness` and :func:`sensing`: the gain samples' pass rate and worst case, the
  noise levels against the nominal rows of the same cases.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from harness.bench.stats import Ratio, geometric_mean, paired_ratio

AAPF_TYPE = "aapf_pid"
NOMINAL = "nominal"


@dataclass(frozen=True)
class LeaderRow:
    """One row of leaderboard.csv (the figure ``score_m`` is ``rms_error_3d_m`` penalised:
    clipped at the objective's failure value, which a failed run counts)."""

    entry: str
    controller: str
    information: str
    aircraft: str
    case: str
    family: str
    seed: int
    split: str
    condition: str
    rms_error_3d_m: float
    max_error_3d_m: float
    capture_time_s: float
    regime: str
    meets_bounds: bool
    status: str
    score_m: float
    tune_trials: int
    tune_objective: float
    run_id: str = ""

    @property
    def key(self) -> tuple[str, str, int]:
        """The case this row flew (family, case, seed): rows of two entries pair on it."""
        return self.family, self.case, self.seed


@dataclass(frozen=True)
class Ranked:
    entry: str
    score_m: float  # geometric mean of score_m over the test cases
    mean_m: float  # arithmetic mean, for reference
    ratio: Ratio  # to the best entry, paired over the cases
    wins: int
    cases: int
    meets: int  # test cases whose bounds it met


def _nominal_test(rows: Iterable[LeaderRow], aircraft: str) -> dict[str, dict[tuple[str, str, int], LeaderRow]]:
    by: dict[str, dict[tuple[str, str, int], LeaderRow]] = defaultdict(dict)
    for r in rows:
        if r.split == "test" and r.condition == NOMINAL and r.aircraft == aircraft:
            by[r.entry][r.key] = r
    return by


def _paired(a: dict, b: dict) -> tuple[list[float], list[float]]:
    keys = sorted(set(a) & set(b))
    return [a[k].score_m for k in keys], [b[k].score_m for k in keys]


def ranking(rows: Sequence[LeaderRow], aircraft: str, *, resamples: int, seed: int,
            family: str | None = None) -> list[Ranked]:
    """The entries on ``aircraft`` (one ``family``, or all), best first (module docstring)."""
    by = _nominal_test(rows, aircraft)
    if family is not None:
        by = {e: {k: r for k, r in d.items() if k[0] == family} for e, d in by.items()}
    by = {e: d for e, d in by.items() if d}
    if not by:
        return []
    gm = {e: geometric_mean([r.score_m for r in d.values()]) for e, d in by.items()}
    order = sorted(by, key=lambda e: (gm[e], e))
    best = order[0]
    keys = set().union(*(set(d) for d in by.values()))
    wins = dict.fromkeys(by, 0)
    for k in keys:
        scores = {e: d[k].score_m for e, d in by.items() if k in d}
        low = min(scores.values())
        for e, v in scores.items():
            wins[e] += v == low
    out = []
    for e in order:
        a, b = _paired(by[e], by[best])
        ratio = paired_ratio(a, b, resamples=resamples, seed=seed)
        vals = [r.score_m for r in by[e].values()]
        out.append(Ranked(e, gm[e], sum(vals) / len(vals), ratio, wins[e], len(vals),
                          sum(r.meets_bounds for r in by[e].values())))
    return out


@dataclass(frozen=True)
class Comparison:
    aircraft: str
    family: str
    aapf: str
    rival: str | None  # the best non-AAPF entry with the same information (None: there is none)
    information: str
    ratio: Ratio | None


def _info(rows: Iterable[LeaderRow]) -> dict[str, tuple[str, str]]:
    return {r.entry: (r.controller, r.information) for r in rows}


def question(rows: Sequence[LeaderRow], *, resamples: int, seed: int) -> list[Comparison]:
    """Per aircraft and family: each AAPF entry's geometric-mean ratio to the best non-AAPF
    entry with its information on that family (paired bootstrap over the family's cases)."""
    info = _info(rows)
    aircraft = sorted({r.aircraft for r in rows if r.split == "test"})
    out = []
    for ac in aircraft:
        by = _nominal_test(rows, ac)
        families = sorted({k[0] for d in by.values() for k in d})
        for fam in families:
            sub = {e: {k: r for k, r in d.items() if k[0] == fam} for e, d in by.items()}
            sub = {e: d for e, d in sub.items() if d}
            gm = {e: geometric_mean([r.score_m for r in d.values()]) for e, d in sub.items()}
            for e in sorted(sub):
                ctype, level = info[e]
                if ctype != AAPF_TYPE:
                    continue
                rivals = [x for x in sub if info[x][0] != AAPF_TYPE and info[x][1] == level]
                if not rivals:
                    out.append(Comparison(ac, fam, e, None, level, None))
                    continue
                rival = min(rivals, key=lambda x: (gm[x], x))
                a, b = _paired(sub[e], sub[rival])
                out.append(Comparison(ac, fam, e, rival, level, paired_ratio(a, b, resamples=resamples, seed=seed)))
    return out


def _x(r: Ratio) -> str:
    return f"{r.value:.2f}x (95 % interval {r.low:.2f}-{r.high:.2f}, {r.n} cases)"


def answer(comparisons: Sequence[Comparison], titles: dict[str, str] | None = None) -> list[str]:
    """The answer to the race's question, as sentences: where an AAPF entry beats the best
    non-AAPF entry with the same information (interval wholly below 1); else that none does,
    with how many comparisons were worse beyond doubt and how many undecided."""
    t = titles or {}
    compared = [c for c in comparisons if c.ratio is not None]
    if not compared:
        return ["No AAPF entry has a non-AAPF rival with the same information in this suite: the race "
                "cannot answer its question (add such an entry)."]
    wins = [c for c in compared if c.ratio is not None and c.ratio.below_one]
    worse = [c for c in compared if c.ratio is not None and c.ratio.above_one]
    undecided = len(compared) - len(wins) - len(worse)
    lines = []
    if not wins:
        lines.append(f"**No.** In none of the {len(compared)} comparisons (each AAPF entry against the best "
                     f"non-AAPF entry with the same information, per aircraft and test family) does an AAPF "
                     f"entry beat its rival with the interval of the ratio below 1. It is worse beyond the "
                     f"interval in {len(worse)} and not separated in {undecided}.")
    else:
        lines.append(f"**Yes, in {len(wins)} of {len(compared)} comparisons** (each AAPF entry against the best "
                     f"non-AAPF entry with the same information, per aircraft and test family); worse beyond the "
                     f"interval in {len(worse)}, not separated in {undecided}. Where it wins:")
        for c in wins:
            assert c.ratio is not None and c.rival is not None
            lines.append(f"- {c.aircraft}, {c.family}: {t.get(c.aapf, c.aapf)} flies {_x(c.ratio)} the RMS 3-D "
                         f"error of {t.get(c.rival, c.rival)} (information: {c.information}), "
                         f"{1 / c.ratio.value:.2f}x better.")
    missing = [c for c in comparisons if c.ratio is None]
    if missing:
        lines.append(f"{len(missing)} AAPF comparisons have no non-AAPF rival with the same information "
                     f"({', '.join(sorted({c.information for c in missing}))}).")
    return lines


def ranking_sentence(aircraft: str, ranked: Sequence[Ranked], titles: dict[str, str] | None = None) -> str:
    """Who leads on ``aircraft``, and whether the interval separates it from the runner-up."""
    t = titles or {}
    if not ranked:
        return f"On the {aircraft}: no test rows."
    best = ranked[0]
    head = (f"On the {aircraft}, {t.get(best.entry, best.entry)} has the lowest geometric-mean test RMS 3-D "
            f"error ({best.score_m:.3g} m over {best.cases} cases, best in {best.wins})")
    if len(ranked) == 1:
        return head + "."
    second = ranked[1]
    if second.ratio.above_one:
        return head + (f"; the runner-up, {t.get(second.entry, second.entry)}, flies {_x(second.ratio)} its "
                       f"error, an interval wholly above 1: the lead is not chance over these cases.")
    return head + (f"; the runner-up, {t.get(second.entry, second.entry)}, at {_x(second.ratio)}, is not "
                   f"separated from it by the interval.")


@dataclass(frozen=True)
class RobustRow:
    entry: str
    aircraft: str
    runs: int
    passed: int  # runs that met the bounds (both, or the family's)
    tracking: int  # runs whose regime was 'tracking'
    worst_rms_m: float
    worst_max_m: float

    @property
    def pass_rate(self) -> float:
        return self.passed / self.runs if self.runs else math.nan


def robustness(rows: Sequence[LeaderRow]) -> list[RobustRow]:
    """The gain-sample rows (condition ``gains k``) of every entry and aircraft."""
    groups: dict[tuple[str, str], list[LeaderRow]] = defaultdict(list)
    for r in rows:
        if r.split == "test" and r.condition.startswith("gains "):
            groups[(r.entry, r.aircraft)].append(r)
    out = []
    for (e, ac), rs in groups.items():
        out.append(RobustRow(e, ac, len(rs), sum(r.meets_bounds for r in rs), sum(r.regime == "tracking" for r in rs),
                             max(r.score_m for r in rs), max(r.max_error_3d_m if math.isfinite(r.max_error_3d_m)
                                                             else math.inf for r in rs)))
    return out


def robustness_sentences(rob: Sequence[RobustRow], titles: dict[str, str] | None = None) -> list[str]:
    """Per aircraft: who keeps the bounds in every gain sample, who does not (and how often
    those runs were labelled ``tracking`` all the same: the regime says 'no limit cycle', not 'good')."""
    t = titles or {}
    out = []
    for ac in sorted({r.aircraft for r in rob}):
        rs = sorted((r for r in rob if r.aircraft == ac), key=lambda r: (-r.pass_rate, r.worst_rms_m, r.entry))
        every = [t.get(r.entry, r.entry) for r in rs if r.passed == r.runs]
        short = [r for r in rs if r.passed < r.runs]
        text = f"On the {ac}, "
        text += (f"{', '.join(every)} keep the bounds in every gain sample" if every
                 else "no entry keeps the bounds in every gain sample")
        if short:
            mislabelled = sum(r.tracking - r.passed for r in short if r.tracking > r.passed)
            text += "; " + "; ".join(f"{t.get(r.entry, r.entry)} in {r.passed} of {r.runs} (worst "
                                     f"{r.worst_rms_m:.3g} m RMS, {r.worst_max_m:.3g} m max)" for r in short)
            if mislabelled:
                text += (f". {mislabelled} of the runs that missed the bounds are labelled `tracking`: the regime "
                         f"says the run did not limit-cycle, `meets_bounds` whether it was good")
        out.append(text + ".")
    return out


@dataclass(frozen=True)
class SensingRow:
    entry: str
    aircraft: str
    level_m: float
    score_m: float  # geometric mean over the sensing cases and seeds
    ratio_to_nominal: float  # the same cases' nominal rows
    passed: int
    runs: int


def sensing(rows: Sequence[LeaderRow]) -> list[SensingRow]:
    nominal: dict[tuple[str, str, tuple[str, str, int]], LeaderRow] = {}
    groups: dict[tuple[str, str, float], list[LeaderRow]] = defaultdict(list)
    for r in rows:
        if r.split != "test":
            continue
        if r.condition == NOMINAL:
            nominal[(r.entry, r.aircraft, r.key)] = r
        elif r.condition.startswith("noise "):
            level = float(r.condition.split()[1])
            groups[(r.entry, r.aircraft, level)].append(r)
    out = []
    for (e, ac, level), rs in sorted(groups.items()):
        base = [nominal[(e, ac, r.key)].score_m for r in rs if (e, ac, r.key) in nominal]
        gm = geometric_mean([r.score_m for r in rs])
        out.append(SensingRow(e, ac, level, gm, gm / geometric_mean(base) if base else math.nan,
                              sum(r.meets_bounds for r in rs), len(rs)))
    return out


def sensing_sentences(sen: Sequence[SensingRow], titles: dict[str, str] | None = None) -> list[str]:
    """Per aircraft and level: the entry least hurt by the noise and the one most hurt."""
    t = titles or {}
    out = []
    for ac, level in sorted({(s.aircraft, s.level_m) for s in sen}):
        rs = sorted((s for s in sen if s.aircraft == ac and s.level_m == level), key=lambda s: (s.score_m, s.entry))
        if not rs:
            continue
        best, worst = rs[0], rs[-1]
        out.append(f"On the {ac} with {level:g} m of own-position noise, {t.get(best.entry, best.entry)} flies the "
                   f"lowest error ({best.score_m:.3g} m, {best.ratio_to_nominal:.2f}x its noiseless figure on the "
                   f"same cases) and {t.get(worst.entry, worst.entry)} the highest ({worst.score_m:.3g} m, "
                   f"{worst.ratio_to_nominal:.2f}x).")
    return out
