"""The ablation's findings are rules over numbers: each fed data on both sides of its threshold
(harness/report/ablation/findings.py), and the page written from a synthetic table says what
the numbers say, not a fixed text."""

import math

import pandas as pd

from harness.report.ablation import findings as F


def test_effect_says_lowers_raises_or_about_the_same_from_the_ratio():
    assert "lowers the RMS 3-D error from 314 m to 2.4 m" in F.effect("x_channel on u", 313.7, 2.4)
    assert "raises the RMS 3-D error from 2.4 m to 314 m" in F.effect("x_channel on u", 2.4, 313.7)
    same = F.effect("x_channel on u", 10.0, 10.0 * (F.LOWER_RATIO + F.HIGHER_RATIO) / 2)
    assert "about the same" in same and "lowers" not in same and "raises" not in same
    assert "lowers" in F.effect("e", 10.0, 10.0 * F.LOWER_RATIO * 0.99)
    assert "lowers" not in F.effect("e", 10.0, 10.0 * F.LOWER_RATIO * 1.01)
    assert "not measurable" in F.effect("e", 10.0, math.nan)


def test_goal_on_figure11_names_each_missed_bound():
    assert "meets the Figure 11 goal" in F.goal_on_figure11("zagi", 0.9, 2.9)
    missed_rms = F.goal_on_figure11("zagi", 1.2, 2.9)
    assert "misses" in missed_rms and "RMS 3-D 1.2 m is not under 1 m" in missed_rms and "maximum" not in missed_rms
    missed_max = F.goal_on_figure11("zagi", 0.9, 3.5)
    assert "misses" in missed_max and "maximum 3.5 m is not under 3 m" in missed_max and "RMS 3-D" not in missed_max


def test_goal_on_heldout_is_the_ratio_against_one_and_a_half():
    assert "within 1.5x" in F.goal_on_heldout("zagi", "gusts", 1.49)
    assert "beyond the goal's 1.5x" in F.goal_on_heldout("zagi", "gusts", 1.51)
    assert "not comparable" in F.goal_on_heldout("zagi", "gusts", math.nan)


def test_against_same_air_data_says_whether_the_law_or_the_wind_information_meets_the_ratio():
    both = F.against_same_air_data("zagi", "gusts", 0.5, 1.2)
    assert "with the same air data too (1.20x)" in both and "only through" not in both
    only_wind = F.against_same_air_data("zagi", "gusts", 1.2, 2.0)
    assert "only through the air data" in only_wind and "2.00x better" in only_wind
    neither = F.against_same_air_data("zagi", "gusts", 2.5, 4.0)
    assert "4.00x the linear PID with the same air data" in neither and "only through" not in neither
    assert "within" not in neither
    assert "not comparable" in F.against_same_air_data("zagi", "gusts", 1.0, math.nan)


def test_goal_under_noise_says_whether_the_bounds_survive_the_noise():
    bad = F.goal_under_noise("zagi", 1.0, 3.13, 9.65, 1.99)
    assert "do not hold: they are met with the exact own state only" in bad and "1.57x the tuned linear PID" in bad
    good = F.goal_under_noise("zagi", 1.0, 0.68, 1.96, 1.49)
    assert "still hold" in good and "do not hold" not in good
    assert "do not hold" in F.goal_under_noise("zagi", 1.0, 0.9, 3.2, 1.0)  # the maximum alone
    assert "not measurable" in F.goal_under_noise("zagi", 1.0, math.nan, 1.0, 1.0)


def test_owes_most_names_the_escape_whose_removal_costs_most_and_the_idle_ones():
    s = F.owes_most("zagi", 0.6, {"wind_correction": 6.0, "pitch_reference": 0.62, "x_integral_reset": 0.9})
    assert "owes most to wind_correction (without it 0.6 -> 6 m RMS 3-D, 10x)" in s
    assert "without pitch_reference about the same" in s and "x_integral_reset about" not in s
    flipped = F.owes_most("zagi", 0.6, {"wind_correction": 0.61, "pitch_reference": 3.0})
    assert "owes most to pitch_reference" in flipped and "without wind_correction about the same" in flipped
    assert "the run fails" in F.owes_most("zagi", 0.6, {"wind_correction": math.nan, "pitch_reference": 1.0})
    assert "not measurable" in F.owes_most("zagi", math.nan, {"wind_correction": 1.0})


def test_dominant_axis_follows_the_largest_rms():
    assert "lateral (E_y)" in F.dominant_axis({"x": 0.5, "y": 2.0, "z": 0.1})
    assert "along track (E_x)" in F.dominant_axis({"x": 2.0, "y": 0.5, "z": 0.1})
    assert "94%" in F.dominant_axis({"x": 0.5, "y": 2.0, "z": 0.0})  # 4 / 4.25


def test_best_of_and_goal_overall():
    assert "is b's (1 m)" in F.best_of({"a": 2.0, "b": 1.0, "c": math.nan}, "x")
    assert "is a's (2 m)" in F.best_of({"a": 2.0, "b": 3.0}, "x")
    assert "meets the whole goal" in F.goal_overall({"zagi": True, "u": True}, {"f": True})
    miss = F.goal_overall({"zagi": False, "u": True}, {"f": True, "g": False})
    assert "does not meet" in miss and "Figure 11 on zagi" in miss and "1 of 2 held-out" in miss


def _frame(goal_rms: float) -> pd.DataFrame:
    rows = []
    for a in ("zagi", "u"):
        for lab, rms in (("paper gains | paper", 300.0), ("paper gains | x_channel", 3.0),
                         ("tuned | paper", 2.0), ("tuned | linear PID", 0.7), ("shipped | escape_combined", goal_rms)):
            rows.append({"aircraft": a, "section": "fig11", "label": lab, "status": "ok", "rms_error_3d_m": rms,
                         "max_error_3d_m": 2 * rms, "rms_error_x_m": rms / 2, "rms_error_y_m": rms / 3,
                         "rms_error_z_m": 0.1})
        for row in ("P 1a", "P 1b"):
            for s, v in (("paper", 50.0), ("x_channel", 5.0)):
                for table in ("table2", "table3"):
                    rows.append({"aircraft": a, "section": table, "label": f"{row} | {s}", "status": "ok",
                                 "rms_error_3d_m": v, "max_error_3d_m": v, "rms_error_x_m": v, "rms_error_y_m": v,
                                 "rms_error_z_m": 0.1})
        for c, v in (("paper", 3.0), ("x_channel", 2.0), ("linear PID", 1.0), ("escape_combined", goal_rms)):
            for seed in (0, 1):
                rows.append({"aircraft": a, "section": "heldout", "label": f"gusts | g1 | {seed} | {c}",
                             "status": "ok", "rms_error_3d_m": v + 0.1 * seed, "max_error_3d_m": v,
                             "rms_error_x_m": v, "rms_error_y_m": v, "rms_error_z_m": 0.1})
    return pd.DataFrame(rows)


def _page_inputs():
    """The tuned rows, budget, escape sets and goal controller the synthetic pages are written with."""
    tuned = {a: {c: {"controller": {}} for c in ("paper", "x_channel", "linear PID")} for a in ("zagi", "u")}
    budget = {"trials": 6, "turbulence_seeds": 4, "workers": 2, "wall_s": 60.0, "phases_s": {"all": 60.0},
              "heading_limit_deg": 60.0, "lateral_limit_mps": 5.0}
    sets = {"paper": {}, "x_channel": {"airspeed_command": "x_channel"}}
    goal = {"type": "aapf_pid", "x_form": "printed", "alpha": 10.0}
    return tuned, budget, sets, goal


def test_the_page_follows_the_numbers(tmp_path):
    from harness.report.ablation.render import write

    tuned, budget, sets, goal = _page_inputs()
    good = write(_frame(0.8), tuned, budget, tmp_path / "good", sets, goal).read_text()
    bad = write(_frame(1.6), tuned, budget, tmp_path / "bad", sets, goal).read_text()
    assert "meets the whole goal" in good and "does not meet" not in good
    assert "does not meet" in bad and "misses the Figure 11 goal" in bad
    assert "closest to the goal on Figure 11 is shipped | escape_combined" in bad and "closest" not in good
    assert "x_channel on zagi (JSBSim), Figure 11 with the paper's gains: lowers" in good
    assert "point mass like each aircraft" in good  # no fig11_pm rows: said missing
    assert "0.949 m ahead of the point" in good  # sqrt((alpha - 1) / alpha) at alpha = 10
    assert (tmp_path / "good" / "ablation.csv").exists() and (tmp_path / "good" / "ablation.json").exists()


def test_built_in_offset_against_the_goal():
    big = F.built_in_offset(-0.78, "printed")
    assert "0.78 m ahead of" in big and "78% of the goal" in big
    small = F.built_in_offset(0.1, "normalized")
    assert "0.1 m behind" in small and "small against" in small


def test_closest_is_the_lowest_worst_aircraft_rms():
    rows = {"a": {"zagi": 2.9, "u": 1.9}, "b": {"zagi": 2.4, "u": 2.6}}
    assert F.closest(rows)[0] == "b" and "worst RMS 3-D over the aircraft 2.6 m" in F.closest(rows)[1]
    rows["b"]["u"] = 3.0
    assert F.closest(rows)[0] == "a"
    assert F.closest({"a": {"zagi": math.nan}})[0] == ""


def test_cross_fidelity_within_or_what_the_point_mass_lacks():
    from harness.report.plant.fidelity import ALPHA_STD_DEG, GOAL_FACTOR, SIDESLIP_RMS_DEG

    ok = F.cross_fidelity("x on zagi", {"Figure 11": (1.5, 1, 1, 1.5), "Table 2": (0.9, 9, 9, 1.8)})
    assert "predicts JSBSim within a factor of 2 in every run" in ok and "not within" not in ok
    calm = {"at_max_fraction": 0.4, "offset_beyond_fraction": 0.0, "rms_beta_deg": 0.5 * SIDESLIP_RMS_DEG,
            "std_alpha_deg": 0.5 * ALPHA_STD_DEG, "throttle_saturated_fraction": 0.0}
    slipping = {**calm, "rms_beta_deg": 2 * SIDESLIP_RMS_DEG}
    under = F.cross_fidelity("x on u", {"Figure 11": (0.2, 0, 1, 0.2), "Table 2": (1.1, 9, 9, 1.9)}, slipping, calm)
    assert "not within a factor of 2 of JSBSim" in under
    assert "Figure 11: 0 of 1 within, median ratio 0.2, furthest 0.2 (under-predicts)" in under
    assert "Table 2" not in under and "sideslip (RMS" in under
    # one row of nine outside, the median inside: the furthest run says which way
    over = F.cross_fidelity("x on u", {"Table 3": (1.1, 8, 9, GOAL_FACTOR * 1.5)}, calm, calm)
    assert "8 of 9 within, median ratio 1.1, furthest 3 (over-predicts)" in over
    assert "none of what the point mass lacks" in over and "sideslip (RMS" not in over
    trapped = F.cross_fidelity("x on u", {"Figure 11": (0.2, 0, 1, 0.2)}, {**calm, "at_max_fraction": 0.95}, calm)
    assert "JSBSim sits at the airspeed maximum much longer" in trapped
    failed = F.cross_fidelity("x on u", {"Table 2": (1.0, 8, 9, math.nan)})
    assert "a run failed" in failed


def test_any_row_meets_names_the_rows_inside_both_bounds_or_the_lowest():
    rows = {"tuned | linear PID": (1.35, 4.76), "shipped | escape_combined": (2.56, 6.0)}
    none = F.any_row_meets("zagi", rows)
    assert "none of the 2 Figure 11 rows" in none and "lowest RMS 3-D is tuned | linear PID's (1.35 m" in none
    rows["tuned | linear PID"] = (0.71, 2.97)
    one = F.any_row_meets("zagi", rows)
    assert "1 of 2 Figure 11 rows are inside both bounds" in one and "tuned | linear PID" in one
    assert "none" not in one
    rows["tuned | linear PID"] = (0.71, F.GOAL_MAX_M)  # the maximum bound is strict
    assert "none of the 2" in F.any_row_meets("zagi", rows)


def test_the_page_gives_the_cross_fidelity_ratios_when_the_point_mass_rows_are_there(tmp_path):
    from harness.report.ablation.render import write

    tuned, budget, sets, goal = _page_inputs()

    def page(factor: float, name: str) -> str:
        df = _frame(1.6)
        pm = df[df["section"].isin(["fig11", "table2", "table3"])].copy()
        pm["section"] = pm["section"] + "_pm"
        pm["rms_error_3d_m"] = pm["rms_error_3d_m"] * factor
        return write(pd.concat([df, pm], ignore_index=True), tuned, budget, tmp_path / name, sets, goal).read_text()

    close, far = page(1.2, "close"), page(10.0, "far")
    assert "## Cross-fidelity" in close and "| paper | 1.2 | 1.2 (2/2) | 1.2 (2/2) |" in close
    assert "x_channel on zagi: the point mass predicts JSBSim within a factor of 2" in close
    assert "x_channel on zagi: the point mass is not within a factor of 2 of JSBSim" in far
    assert "| paper | 10 | 10 (0/2) | 10 (0/2) |" in far


def test_sensitivity_gives_the_spread_and_calls_a_wide_maximum_sensitive():
    steady = F.sensitivity("u", {0.99: (2.1, 3.3), 1.0: (2.2, 3.4), 1.01: (2.15, 3.35)})
    assert "RMS 3-D 2.1 to 2.2 m, maximum 3.3 to 3.4 m" in steady and "hold in 0 of 3" in steady
    assert "steady" in steady and "moves by more than" not in steady
    wide = F.sensitivity("zagi", {0.99: (0.9, 2.0), 1.0: (2.4, 8.7), 1.01: (2.2, 3.4)})
    assert "hold in 1 of 3" in wide and "moves by more than 20% for gain changes of at most 1%" in wide


def test_seeds_alike_only_when_every_controllers_runs_are_the_same_flight():
    same = F.seeds_alike("u (point mass)", "turbulence", {"linear PID": 0.0, "paper": 1e-12})
    assert same is not None and "the seeds change nothing on this plant" in same
    assert F.seeds_alike("u (JSBSim)", "turbulence", {"linear PID": 0.0, "paper": 0.05}) is None
    assert F.seeds_alike("u", "turbulence", {"paper": math.nan}) is None


def test_in_sample_qualifies_a_figure_only_when_its_flight_is_a_training_case():
    exact = F.in_sample(True, True)
    assert "in-sample" in exact and "one of escape_combined's own training cases" in exact and "near" not in exact
    near = F.in_sample(False, True)
    assert "near in-sample" in near and "this variant of it is not" in near and "no held-out case" in near
    assert F.in_sample(False, False) == ""
    for note, said in ((exact, True), ("", False)):
        lines = (F.goal_on_figure11("zagi", 0.5, 2.0, note), F.goal_on_figure11("zagi", 1.5, 2.0, note),
                 F.goal_under_noise("zagi", 1.0, 3.1, 9.6, 2.0, note),
                 F.sensitivity("zagi", {0.99: (0.5, 2.4), 1.01: (0.6, 2.8)}, note))
        for line in lines:
            assert ("in-sample" in line) is said and ("training case" in line) is said
    assert "meets the Figure 11 goal (in-sample" in F.goal_on_figure11("zagi", 0.5, 2.0, exact)
    assert "noise (near in-sample" in F.goal_under_noise("zagi", 1.0, 3.1, 9.6, 2.0, near)


def test_goal_overall_met_in_sample_or_on_a_larger_budget_is_not_a_held_out_conclusion():
    met = {"zagi": True, "u": True}
    inside = F.goal_overall(met, {"f": True}, figure11_in_sample=True)
    assert "meets the whole goal" not in inside and "not a held-out conclusion" in inside
    assert "in-sample" in inside and "smaller tuning budget" not in inside
    richer = F.goal_overall(met, {"f": True}, equal_budget=False)
    assert "not a held-out conclusion" in richer and "smaller tuning budget" in richer and "in-sample" not in richer
    both = F.goal_overall(met, {"f": True}, True, False)
    assert "in-sample" in both and "smaller tuning budget" in both
    fair = F.goal_overall(met, {"f": True}, False, True)
    assert "meets the whole goal" in fair and "held-out conclusion" not in fair
    miss = F.goal_overall({"zagi": False}, {"f": True}, figure11_in_sample=True)
    assert "does not meet" in miss and "in-sample" in miss


def test_budgets_say_whether_every_row_had_the_same_and_point_to_the_fair_race():
    same = {c: (44, 2, "tunes/training.yaml", 4) for c in ("paper", "x_channel", "linear PID")}
    equal = F.budgets(same)
    assert "Every row had the same tuning budget: 44 trials over 2 searches on the 4 cases" in equal
    assert "not of equal budgets" not in equal and F.FAIR_RACE not in equal
    rows = {**same, "zone_change": (44, 2, "tunes/training.yaml", 4),
            "escape_combined": (1339, 6, "tunes/escape_combined_training.yaml", 14)}
    unequal = F.budgets(rows)
    assert "did not have the same tuning budget" in unequal and "not of equal budgets" in unequal
    assert ("`escape_combined` had 1339 trials over 6 searches on the 14 cases of "
            "`tunes/escape_combined_training.yaml`") in unequal
    assert "the other 4 rows had 44 trials over 2 searches" in unequal and "(30x between" in unequal
    assert f"[`{F.FAIR_RACE}`]({F.FAIR_RACE})" in unequal
    # the same trials on another training set is not the same budget either
    other = F.budgets({"a": (44, 2, "tunes/training.yaml", 4), "b": (44, 2, "tunes/other.yaml", 4)})
    assert "did not have the same" in other and "`a` had 44 trials" in other and "`b` had 44 trials" in other
    assert "No row's tuning budget" in F.budgets({})


def test_tuned_with_keys_says_which_rows_kept_the_start_found_without_their_keys():
    air = ("pitch_reference", "wind_correction")
    kept = F.tuned_with_keys({"linear PID": ((), {"zagi": 0, "u": 0}, 4),
                              "linear PID + air data": (air, {"zagi": 0, "u": 0}, 4)})
    assert "`linear PID + air data` kept the start on every aircraft (best trial 0 of the 4 trials" in kept
    assert "not gains tuned with them" in kept and "`linear PID`," not in kept and "found better" not in kept
    assert "with its keys" in kept
    two = F.tuned_with_keys({"a": (air, {"zagi": 0}, 4), "b": (air, {"zagi": 0}, 4)})
    assert "`a`, `b` kept the start" in two and "with their keys" in two
    moved = F.tuned_with_keys({"linear PID + air data": (air, {"zagi": 0, "u": 3}, 4)})
    assert "kept the start" not in moved and "`linear PID + air data` (best trial 0 on zagi, 3 on u) found better" \
        in moved
    assert "No tuned row fixes keys" in F.tuned_with_keys({"linear PID": ((), {"zagi": 0}, 4)})


def test_tuned_intro_follows_the_budgets_and_the_training_set():
    fair = F.tuned_intro("escape_combined", True, False)
    assert "with the same budget" in fair and "in-sample" not in fair
    unfair = F.tuned_intro("escape_combined", False, True)
    assert "same budget" not in unfair and "not equal" in unfair
    assert "its Figure 11 column is in-sample" in unfair


def _budgeted(in_sample: bool):
    """_page_inputs with each tuned row's budget and the goal set's, Figure 11 among its training
    cases or not."""
    tuned, budget, sets, goal = _page_inputs()
    for rows in tuned.values():
        for c, row in rows.items():
            row.update({"committed_trials": 40, "finished": 4, "best_trial": 0, "training": "tunes/training.yaml",
                        "cases": 4, "keys": ["airspeed_command"] if c == "x_channel" else []})
    flags = {"fig11": in_sample, "fig11_sens": in_sample, "fig11_loo": in_sample, "fig11_nav": False}
    budget = {**budget, "goal": {"trials": [240, 300, 300, 129, 250, 120], "cases": 14, "source": "its header",
                                 "training": "tunes/escape_combined_training.yaml",
                                 "in_sample": {a: dict(flags) for a in ("zagi", "u")}}}
    return tuned, budget, sets, goal


def test_the_page_states_each_rows_budget_and_says_when_figure_11_is_in_sample(tmp_path):
    from harness.report.ablation.render import write

    def page(in_sample: bool, name: str) -> str:
        tuned, budget, sets, goal = _budgeted(in_sample)
        return write(_frame(0.8), tuned, budget, tmp_path / name, sets, goal).read_text()

    inside, outside = page(True, "in"), page(False, "out")
    for page in (inside, outside):
        assert "same budget" not in page and "did not have the same tuning budget" in page
        assert "| escape_combined | its escapes | 240 + 300 + 300 + 129 + 250 + 120 = 1339 |" in page
        assert "| x_channel | airspeed_command | 40 + 4 | `tunes/training.yaml` (4 cases) | 0 (the start) |" in page
        assert "`x_channel` kept the start on every aircraft" in page
        assert "14-case training set (`tunes/escape_combined_training.yaml`" in page
        assert "meets the whole goal" not in page and "smaller tuning budget" in page
    assert "the escape set meets the Figure 11 goal (in-sample: Figure 11 is one of escape_combined's own" in inside
    assert "which holds Figure 11" in inside and "its Figure 11 column is in-sample" in inside
    assert "in-sample" not in outside and "own training case" not in outside and "which holds Figure 11" not in outside
