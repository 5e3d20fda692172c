"""The cross-fidelity findings (harness/report/plant/fidelity.py): each sentence comes from a rule,
and the opposite data give the opposite sentence."""

from __future__ import annotations

import numpy as np
import pandas as pd

from harness.report.plant import fidelity as F

CALM = {"at_max_fraction": 0.1, "offset_beyond_fraction": 0.0, "rms_beta_deg": 0.2, "std_alpha_deg": 0.3,
        "throttle_saturated_fraction": 0.0}
TRAPPED = {"at_max_fraction": 0.98, "offset_beyond_fraction": 0.9, "rms_beta_deg": 3.0, "std_alpha_deg": 2.5,
           "throttle_saturated_fraction": 0.6}


def _runs(js_rms: float, pm_rms: float) -> pd.DataFrame:
    rows = []
    for plant, rms in ((F.jsbsim_label("a"), js_rms), (F.like_label("a"), pm_rms)):
        for fam, case in (("Figure 11", "combined"), ("Table 2", "P 1a")):
            for xf in ("printed", "normalized"):
                rows.append({"plant": plant, "family": fam, "x_form": xf, "start": "behind", "case": case,
                             "status": "ok", "regime": "trapped" if rms > 100 else "tracking", "rms_error_3d_m": rms})
    return pd.DataFrame(rows)


def test_ratio_rows_pair_each_case_of_both_plants():
    rows = F.ratio_rows(_runs(300.0, 150.0), ["a"])
    assert len(rows) == 4 and set(rows["ratio"]) == {0.5}
    assert [s["within"] for s in F.summary(rows)] == [2, 2]  # 0.5 is on the goal's edge: within


def test_verdict_within_and_outside_the_goal():
    good = F.verdict("a", F.summary(F.ratio_rows(_runs(300.0, 200.0), ["a"])), TRAPPED, TRAPPED)
    assert good.startswith("The point mass like a predicts its JSBSim runs within a factor of 2")
    bad = F.verdict("a", F.summary(F.ratio_rows(_runs(300.0, 2.0), ["a"])), TRAPPED, CALM)
    assert "does not predict" in bad and "under-predicts" in bad and "median ratio 0.0067" in bad
    assert "JSBSim sits at the airspeed maximum much longer than the point mass (98% of the window" in bad
    assert "sideslip (RMS 3.0 deg" in bad and "angle of attack" in bad and "saturated throttle (60%" in bad
    over = F.verdict("a", F.summary(F.ratio_rows(_runs(2.0, 300.0), ["a"])), CALM, TRAPPED)
    assert "over-predicts" in over and "the point mass sits at the airspeed maximum much longer than JSBSim" in over
    assert "shows none of what the point mass lacks" in over  # the JSBSim run is calm: nothing to name


def test_a_failed_run_counts_as_outside():
    runs = _runs(300.0, 200.0)
    runs.loc[runs.index[0], "status"] = "diverged"
    s = F.summary(F.ratio_rows(runs, ["a"]))
    assert s[0]["within"] == 1 and s[0]["n"] == 2


def test_trap_sentence_when_both_sit_alike():
    assert F.trap_sentence(TRAPPED, {**CALM, "at_max_fraction": 0.9}).startswith("both sit at the airspeed maximum")


def test_lacks_names_each_dynamic_only_beyond_its_threshold():
    assert F.lacks(CALM) == []
    just_over = {**CALM, "rms_beta_deg": F.SIDESLIP_RMS_DEG + 0.01}
    assert [s.split(" (")[0] for s in F.lacks(just_over)] == ["sideslip"]


def test_indicators_from_a_series():
    t = np.arange(0.0, 10.0, 0.5)  # 20 samples; window 5-10 s: 10 samples
    ts = {"time_s": t, "airspeed_setpoint_mps": np.where(t >= 7.5, 20.0, 15.0),  # 5 of 10 at the maximum
          "heading_offset_deg": np.where(t >= 9.0, -85.0, 10.0),  # 2 of 10 beyond 80 deg
          "beta_deg": np.full_like(t, 2.0), "alpha_deg": np.where(t % 1.0 == 0.0, 5.0, 7.0),
          "throttle": np.where(t >= 5.0, 1.0, 0.5)}
    got = F.indicators(ts, (5.0, 10.0), 20.0)
    # the window 5-10 s holds the 10 samples 5.0, 5.5, ..., 9.5; alpha alternates 5, 7: std 1
    assert got["at_max_fraction"] == 0.5 and got["offset_beyond_fraction"] == 0.2
    assert got["rms_beta_deg"] == 2.0 and got["std_alpha_deg"] == 1.0 and got["throttle_saturated_fraction"] == 1.0


def test_the_section_renders_its_tables_and_verdicts():
    ind = [{"plant": F.jsbsim_label("a"), "aircraft": "a", **TRAPPED}, {"plant": F.like_label("a"), "aircraft": "a",
                                                                         **CALM}]
    md = F.fidelity_md(_runs(300.0, 2.0), ind)
    assert "| a | Figure 11 | 2 | 0 | 0.00667 |" in md and "- The point mass like a does not predict" in md
    assert "Regimes: JSBSim 4 trapped of 4 runs; the point mass 4 tracking of 4 runs." in md
