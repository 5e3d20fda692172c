"""The leaderboard's rules (harness/bench/findings.py) and statistics (harness/bench/stats.py),
each rule fed data for one answer and then the opposite data."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from harness.bench import findings as F
from harness.bench.stats import MIN_CASES, geometric_mean, paired_ratio


def _row(entry: str, ctype: str, info: str, case: str, family: str, score: float, *, aircraft: str = "zagi",
         split: str = "test", condition: str = "nominal", meets: bool = False, regime: str = "tracking",
         max_m: float = 2.0) -> F.LeaderRow:
    return F.LeaderRow(entry=entry, controller=ctype, information=info, aircraft=aircraft, case=case, family=family,
                       seed=0, split=split, condition=condition, rms_error_3d_m=score, max_error_3d_m=max_m,
                       capture_time_s=math.nan, regime=regime, meets_bounds=meets, status="ok", score_m=score,
                       tune_trials=10, tune_objective=1.0)


def _race(aapf_scale: float, family_scale: dict[str, float] | None = None) -> list[F.LeaderRow]:
    """Three entries, two families of four cases: the AAPF entry's errors ``aapf_scale`` times
    the linear PID's (per family, if given), the pursuit twice the linear PID's."""
    rows = []
    rng = np.random.default_rng(1)
    for fam in ("gusts", "capture"):
        scale = (family_scale or {}).get(fam, aapf_scale)
        for i in range(4):
            base = float(rng.uniform(0.5, 5.0))
            noise = float(rng.uniform(0.97, 1.03))
            rows.append(_row("lin", "linear_pid", "none", f"c{i}", fam, base))
            rows.append(_row("aapf", "aapf_pid", "none", f"c{i}", fam, base * scale * noise))
            rows.append(_row("l1", "pursuit", "none", f"c{i}", fam, base * 2.0))
    return rows


def test_geometric_mean_ratio_is_the_geometric_mean_of_the_case_ratios():
    a, b = [1.0, 4.0, 0.5], [2.0, 1.0, 0.25]
    r = paired_ratio(a, b, resamples=500, seed=0)
    assert r.value == pytest.approx(geometric_mean(a) / geometric_mean(b))
    assert r.value == pytest.approx(geometric_mean([x / y for x, y in zip(a, b)]))
    assert r.low <= r.value <= r.high


def test_identical_entries_have_a_ratio_of_one_and_no_spread():
    r = paired_ratio([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], resamples=500, seed=0)
    assert (r.value, r.low, r.high) == (1.0, 1.0, 1.0)
    assert not r.below_one and not r.above_one


def test_too_few_cases_decide_nothing():
    r = paired_ratio([0.1] * (MIN_CASES - 1), [1.0] * (MIN_CASES - 1), resamples=200, seed=0)
    assert r.high < 1.0 and not r.below_one
    r = paired_ratio([0.1] * MIN_CASES, [1.0] * MIN_CASES, resamples=200, seed=0)
    assert r.below_one


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(0.01, 100), st.floats(0.01, 100)), min_size=2, max_size=30),
       st.integers(0, 2**31 - 1))
def test_the_interval_holds_the_estimate_and_swaps_with_the_order(pairs, seed):
    a, b = [p[0] for p in pairs], [p[1] for p in pairs]
    r = paired_ratio(a, b, resamples=300, seed=seed)
    s = paired_ratio(b, a, resamples=300, seed=seed)
    assert r.low <= r.value * (1 + 1e-9) and r.value <= r.high * (1 + 1e-9)
    assert r.value * s.value == pytest.approx(1.0)
    assert r.low * s.high == pytest.approx(1.0) and r.high * s.low == pytest.approx(1.0)


def test_ranking_puts_the_lower_geometric_mean_first_and_counts_wins():
    ranked = F.ranking(_race(3.0), "zagi", resamples=500, seed=0)
    assert [r.entry for r in ranked] == ["lin", "l1", "aapf"]
    assert ranked[0].wins == 8 and ranked[0].ratio.value == 1.0
    assert ranked[2].ratio.value == pytest.approx(3.0, rel=0.05) and ranked[2].ratio.above_one
    # the opposite data: the AAPF entry a third of the linear PID's error leads
    ranked = F.ranking(_race(1 / 3), "zagi", resamples=500, seed=0)
    assert ranked[0].entry == "aapf" and ranked[0].wins == 8
    assert "aapf has the lowest" in F.ranking_sentence("zagi", ranked)
    assert "not chance" in F.ranking_sentence("zagi", ranked)


def test_training_rows_are_never_ranked():
    rows = _race(3.0) + [_row("aapf", "aapf_pid", "none", f"t{i}", "-", 0.01, split="train") for i in range(20)]
    ranked = F.ranking(rows, "zagi", resamples=200, seed=0)
    assert ranked[-1].entry == "aapf" and ranked[-1].cases == 8


def test_question_says_no_when_the_aapf_entry_loses_everywhere():
    lines = F.answer(F.question(_race(2.0), resamples=500, seed=0))
    assert lines[0].startswith("**No.**") and "worse beyond the interval in 2" in lines[0]


def test_question_says_where_when_the_aapf_entry_wins_a_family():
    comps = F.question(_race(2.0, {"capture": 0.5}), resamples=500, seed=0)
    lines = F.answer(comps)
    assert lines[0].startswith("**Yes, in 1 of 2")
    assert "zagi, capture" in lines[1] and "2.01x better" in lines[1] and "lin" in lines[1]


def test_the_rival_must_have_the_same_information():
    rows = [r for r in _race(2.0) if r.entry != "lin"]  # only pursuit left, at 2x the linear PID
    rows += [F.LeaderRow(**{**r.__dict__, "entry": "lin_air", "information": "wind_triangle"})
             for r in _race(2.0) if r.entry == "lin"]
    comps = F.question(rows, resamples=500, seed=0)
    assert {c.rival for c in comps} == {"l1"}  # the better linear PID had more information: not a rival
    lines = F.answer(F.question([r for r in rows if r.entry != "l1"], resamples=200, seed=0))
    assert "cannot answer" in lines[0]


def test_robustness_counts_bounds_not_regimes():
    rows = [_row("a", "aapf_pid", "none", "c", "gusts", 0.5, condition=f"gains {k}", meets=k < 16, max_m=5.0)
            for k in range(20)]
    rows += [_row("b", "linear_pid", "none", "c", "gusts", 0.5, condition=f"gains {k}", meets=True) for k in range(20)]
    rob = {r.entry: r for r in F.robustness(rows)}
    assert (rob["a"].passed, rob["a"].tracking, rob["a"].runs) == (16, 20, 20)
    text = F.robustness_sentences(list(rob.values()))[0]
    assert "b keep the bounds in every gain sample" in text and "a in 16 of 20" in text
    assert "4 of the runs that missed the bounds are labelled `tracking`" in text
    rows = [r for r in rows if r.entry == "b"]  # the opposite: every run meets them
    assert "labelled" not in F.robustness_sentences(F.robustness(rows))[0]


def test_sensing_ratio_is_to_the_same_cases_noiseless_rows():
    rows = [_row("a", "aapf_pid", "none", "c", "gusts", 1.0), _row("b", "linear_pid", "none", "c", "gusts", 1.0)]
    rows += [_row("a", "aapf_pid", "none", "c", "gusts", 3.0, condition="noise 1 m, seed 1"),
             _row("b", "linear_pid", "none", "c", "gusts", 1.5, condition="noise 1 m, seed 1")]
    sen = {s.entry: s for s in F.sensing(rows)}
    assert sen["a"].ratio_to_nominal == pytest.approx(3.0) and sen["b"].ratio_to_nominal == pytest.approx(1.5)
    text = F.sensing_sentences(list(sen.values()))[0]
    assert text.index("b flies the lowest") < text.index("a the highest")
