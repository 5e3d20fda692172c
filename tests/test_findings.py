"""The reports' findings (harness/report/paper/findings.py): each rule fed data and the opposite data,
and the sentence changes with them."""

from __future__ import annotations

import math

import pandas as pd

from harness.metrics.claims import Claim
from harness.metrics.regime import ACROSS_KEY
from harness.report.paper import findings as F


def _trapped(**over) -> dict:
    s = {"regime": "trapped", "airspeed_setpoint_at_max_fraction": 0.98, "airspeed_setpoint_at_min_fraction": 0.0,
         ACROSS_KEY: 1.0, "vy_exceeds_vx_fraction": 1.0, "mean_error_x_m": -270.0,
         "along_track_speed_excess_mps": 3.35, "x_integral_end_m_s": 18600.7}
    s.update(over)
    return s


def test_what_saturates_follows_the_fractions():
    assert "at its maximum (20 m/s) 98 %" in F.saturation_phrase(_trapped(), 10.0, 20.0)
    low = _trapped(airspeed_setpoint_at_max_fraction=0.0, airspeed_setpoint_at_min_fraction=0.7)
    assert "at its minimum (12 m/s) 70 %" in F.saturation_phrase(low, 12.0, 20.0)  # the limits are the caller's
    relay = _trapped(airspeed_setpoint_at_max_fraction=0.33, airspeed_setpoint_at_min_fraction=0.29)
    assert "switches between its limits" in F.saturation_phrase(relay, 10.0, 20.0)
    free = _trapped(airspeed_setpoint_at_max_fraction=0.1, airspeed_setpoint_at_min_fraction=0.1)
    assert "stays between its limits" in F.saturation_phrase(free, 10.0, 20.0)


def test_ahead_or_behind_and_the_pace_follow_the_signs():
    ahead = F.position_phrase(_trapped())
    assert ahead == "the UAV flies 270 m ahead of the point on average and outruns it by 3.4 m/s"
    behind = F.position_phrase(_trapped(mean_error_x_m=12.0, along_track_speed_excess_mps=-1.3))
    assert behind == "the UAV flies 12 m behind the point on average and falls back by 1.3 m/s"
    assert "keeps pace" in F.position_phrase(_trapped(along_track_speed_excess_mps=0.05))


def test_run_finding_names_the_regime_and_leaves_out_what_a_controller_lacks():
    text = F.run_finding("Figure 11", _trapped(), 10.0, 20.0)
    assert text.startswith("Figure 11: **trapped**;") and "18,601 m s" in text and "|V_y| > |V_x| 100 %" in text
    pursuit = F.run_finding("Figure 11", _trapped(regime="tracking", vy_exceeds_vx_fraction=math.nan,
                                                  x_integral_end_m_s=math.nan), 10.0, 20.0)
    assert "**tracking**" in pursuit and "V_y" not in pursuit and "integral" not in pursuit


def test_regime_counts():
    assert F.regime_counts(["trapped", "trapped", "tracking"]) == "1 tracking, 2 trapped of 3 runs"
    assert F.regime_counts(["tracking"]) == "1 tracking of 1 runs"


def _claims(*verdicts: str) -> list[Claim]:
    out = []
    for i, v in enumerate(verdicts):
        out.append(Claim(f"{i + 1}-x", "s", v == "holds", "f", "trapped in P 1a" if v == "nc" else ""))
    return out


def test_claims_sentences_count_and_judge():
    all_hold = {"printed": _claims("holds", "holds"), "normalized": _claims("holds", "holds")}
    assert F.claims_sentence(all_hold).endswith("The paper's gains give the paper's results here.")
    assert F.holding_sentence(all_hold) == "Claims holding in every reading: 1-x, 2-x."
    assert F.not_comparable_sentence(all_hold).startswith("Every claim is judged")
    mixed = {"printed": _claims("holds", "nc"), "normalized": _claims("no", "nc")}
    text = F.claims_sentence(mixed)
    assert "with `printed` 1 hold, 0 do not and 1 are not comparable" in text
    assert text.endswith("do not give the paper's results here.")
    assert F.holding_sentence(mixed) == "Claims in one reading only: 1-x (printed)."
    assert F.not_comparable_sentence(mixed).startswith(
        "Not comparable, because a compared run is not tracking: 2 by a trapped run")
    none = {"printed": _claims("no", "nc"), "normalized": _claims("nc", "no")}
    assert F.holding_sentence(none) == "No claim holds in either reading."


def test_ratio_and_comparison_words_follow_the_numbers():
    assert "(44 times lower)" in F.ratio_phrase(57.1, 1.29, "RMS E_y")
    assert "(2.7 times higher)" in F.ratio_phrase(37.9, 104.0, "RMS E_x")
    assert "(about the same)" in F.ratio_phrase(34.0, 30.0, "RMS E_x")
    assert "closer" in F.baselines_sentence({"combined": 68.8}, {"combined": ("linear_pid", 1.2)})
    assert "farther" in F.baselines_sentence({"combined": 1.0}, {"combined": ("linear_pid", 9.0)})
    assert "about the same" in F.baselines_sentence({"combined": 1.0}, {"combined": ("linear_pid", 1.2)})
    assert F.predicts_phrase(147.6, 314.0).startswith("ratio 0.47: does not predict")
    assert F.predicts_phrase(200.0, 314.0).startswith("ratio 0.64: predicts")
    assert "lowest with `printed`" in F.lower_sentence({"`printed`": 0.91, "`normalized`": 3.24}, "RMS")
    assert "lowest with `normalized`" in F.lower_sentence({"`printed`": 3.24, "`normalized`": 0.91}, "RMS")
    assert "about the same" in F.lower_sentence({"a": 1.0, "b": 1.1}, "RMS")


def test_relay_follows_alpha_v_l_against_the_limit():
    assert "above the 20 m/s limit, so the along-track channel works as a relay" in F.relay_sentence(10, 15, 20)
    assert "within the 20 m/s limit" in F.relay_sentence(1, 15, 20)
    assert "150 m/s" in F.relay_sentence(10, 15, 20) and "120 m/s" in F.relay_sentence(10, 12, 20)


def test_what_moves_a_figure():
    text = F.moves_sentence({"roll time constant": 98.8, "airspeed time constant": 1.2}, "RMS")
    assert "moved by the roll time constant (98.8x)" in text and "about the same (under 1.5x) over the airspeed" in text
    assert "moved by the airspeed time constant (13.5x)" in F.moves_sentence({"airspeed time constant": 13.5}, "RMS")
    assert F.spread_factor([0.5, 2.0, math.nan]) == 4.0


def test_boundaries_report_the_tested_range_the_crossing_and_non_monotonic_data():
    # a measured case: the bank-command rate limit, where 573 deg/s passed and 1146 did not
    values = [23, 46, 92, 183, 367, 573, 1146]
    passes = [False, False, False, False, False, True, False]
    assert F.boundary_cell(values, passes, larger_is_better=True) == \
        "non-monotonic: passes at 573 only (7 values, 23-1146)"
    mono = [False, False, False, False, False, True, True]
    assert F.boundary_cell(values, mono, larger_is_better=True) == \
        "passes down to 573, fails from 367 (7 values, 23-1146)"
    taus = [0.02, 0.05, 0.1, 0.2]
    assert F.boundary_cell(taus, [True, True, False, False], larger_is_better=False) == \
        "passes up to 0.05, fails from 0.1 (4 values, 0.02-0.2)"
    assert F.boundary_cell(taus, [False] * 4, larger_is_better=False) == "passes at none (4 values, 0.02-0.2)"
    assert F.boundary_cell(taus, [True] * 4, larger_is_better=False) == "passes at every value (4 values, 0.02-0.2)"
    # the best value failing and a worse one passing: non-monotonic, not "passes up to"
    assert F.boundary_cell(taus, [False, True, False, False], larger_is_better=False).startswith("non-monotonic")


def test_plant_boundary_cell_reads_a_sweep_table():
    from harness.report.plant.render import boundary_cell

    df = pd.DataFrame({"case": ["a"] * 3, "value": [0.0, 0.05, 0.1], "status": ["ok", "ok", "diverged"],
                       "rms_error_3d_m": [0.5, 2.0, 0.1]})
    assert boundary_cell(df, "a", larger_is_better=False) == "passes up to 0, fails from 0.05 (3 values, 0-0.1)"
    df["rms_error_3d_m"] = [0.5, 0.6, 0.1]
    assert boundary_cell(df, "a", larger_is_better=False) == "passes up to 0.05, fails from 0.1 (3 values, 0-0.1)"


def test_datalink_rules():
    assert "barely matter" in F.link_matters_sentence({"aapf_pid": 1.1, "pursuit": 1.2}, "Rate and latency")
    assert "matter for pursuit" in F.link_matters_sentence({"aapf_pid": 1.1, "pursuit": 3.0}, "Rate and latency")
    assert "raises the RMS of aapf_pid" in F.reaches_sentence({"aapf_pid": 4.0, "pursuit": 1.0}, "RMS")
    assert "leaves every controller's RMS within" in F.reaches_sentence({"aapf_pid": 1.0}, "RMS")
    assert "at every message rate tested" in F.amplification_sentence(0.1, 0.5, 2.0)
    assert "at some message rates only" in F.amplification_sentence(0.1, 0.12, 2.0)
    assert "at no message rate tested" in F.amplification_sentence(0.1, 0.11, 0.12)
    assert F.spread_sentence(3, 20, 1.1).startswith("bimodal")
    assert F.spread_sentence(0, 20, 1.1).startswith("no grid point")
    assert "median is 3x" in F.spread_sentence(3, 20, 3.0)
