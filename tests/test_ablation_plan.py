"""The ablation's plan (harness/report/ablation/study.py), without flying: every escape set on every
case, every controller tuned with the same budget from its law's committed tune, the goal
scenario's escapes as the combined row."""

from harness.config import read_yaml
from harness.controllers.aapf_pid import AapfPidConfig
from harness.core.aircraft import project_root
from harness.report.ablation import study as A


def test_every_escape_alone_and_the_goal_scenarios_set_combined():
    sets = A.escape_sets()
    assert sets["paper"] == {}
    alone = [v for k, v in sets.items() if k not in ("paper", "combined")]
    # each escape once, alone (the filters are parameters of two of them, at their defaults there)
    assert sorted(k for v in alone for k in v) == sorted(set(A.ESCAPE_KEYS) - {"wind_filter_s", "flight_path_filter_s"})
    assert all(len(v) == 1 for v in alone)
    goal = read_yaml(project_root() / "scenarios" / "escape_combined.yaml")["controller"]
    assert sets["combined"] == {k: goal[k] for k in A.ESCAPE_KEYS if k in goal}
    assert len(sets["combined"]) >= 2


def test_every_tune_has_the_same_budget_and_starts_from_its_laws_committed_tune():
    budgets = set()
    for label in A.controllers():
        tune = A.make_tune("zagi", label, trials=3)
        budgets.add((tune.spec.trials, len(tune.cases), tune.spec.objective.metric, tune.spec.sampler.seed))
        law = "linear_pid" if label in (A.LINEAR, A.LINEAR_WIND) else "aapf_pid_printed"
        best = read_yaml(project_root() / "tunes" / "results" / "zagi" / law / "best.yaml")["controller"]
        assert tune.start_params() == {k: best[k.split(".", 1)[1]] for k in tune.spec.space}
        for k, v in A.fixed_keys(label).items():
            assert tune.spec.controller[k] == v
    assert A.fixed_keys(A.LINEAR_WIND) == {"wind_correction": "triangle", "pitch_reference": "flight_path"}
    assert A.fixed_keys(A.LINEAR) == {}
    assert budgets == {(4, 4, "rms_error_3d_m", 0)}


def test_the_plan_flies_every_set_on_figure_11_and_both_tables_and_every_tuned_row_held_out():
    tuned = {c: {"controller": {"type": "linear_pid"} if c in (A.LINEAR, A.LINEAR_WIND) else {"type": "aapf_pid"}}
             for c in A.controllers()}
    plan = A.plan("ultrastick25e", tuned, seeds=2)
    sets = list(A.escape_sets())
    fig11 = [c["label"] for c in plan["fig11"]["cases"]]
    assert fig11 == ([f"paper gains | {s}" for s in sets] + [f"tuned | {c}" for c in A.controllers()]
                     + ["shipped | escape_combined"])
    for table in ("table2", "table3"):
        labels = [c["label"] for c in plan[table]["cases"]]
        assert len(labels) == 9 * len(sets) and {lab.split(" | ")[1] for lab in labels} == set(sets)
        pm = plan[f"{table}_pm"]  # the same rows on the point mass like the aircraft (cross-fidelity)
        assert [c["label"] for c in pm["cases"]] == labels
        assert pm["set"]["backend"] == {"type": "point_mass", "like": "ultrastick25e"}
    held = plan["heldout"]["cases"]
    assert {c["label"].rsplit(" | ", 1)[1] for c in held} == {*A.controllers(), "escape_combined"}
    assert max(int(c["label"].split(" | ")[2]) for c in held) == 1  # turbulence cut to 2 seeds
    for key in ("heldout", "heldout_nav"):  # the same held-out rows on the point mass like the aircraft
        pm = plan[f"{key}_pm"]
        assert [c["label"] for c in pm["cases"]] == [c["label"] for c in plan[key]["cases"]]
        assert pm["section"] == "heldout_pm" and pm["set"]["backend"] == {"type": "point_mass", "like": "ultrastick25e"}
    # every case is a valid scenario on the aircraft, with its escapes (a bad path would fail the
    # report only after the tunes)
    from harness.sweep import expand, sweep_from_dict

    runs = expand(sweep_from_dict(plan["table3"], name="t"))
    assert len(runs) == 9 * len(sets) and {r.scenario.aircraft for r in runs} == {"ultrastick25e"}
    for r in runs:
        named = A.escape_sets()[r.label.split(" | ")[1]]
        # the escapes the row names, less any it names at the paper's value (a filter at its default)
        assert r.scenario.controller.escapes().active() == tuple(
            k.replace("heading_offset_limit_deg", "heading_offset_limit_rad")
            for k in A.ESCAPE_KEYS if k in named and named[k] != AapfPidConfig.model_fields[k].default)


def test_the_own_position_noise_family_is_every_held_out_row_with_distinct_noise_seeds():
    from harness.sweep import expand, sweep_from_dict

    tuned = {c: {"controller": {"type": "linear_pid"} if c in (A.LINEAR, A.LINEAR_WIND) else {"type": "aapf_pid"}}
             for c in A.controllers()}
    plan = A.plan("zagi", tuned, seeds=2)
    nav = plan["heldout_nav"]
    assert nav["section"] == "heldout"  # rendered as one more held-out family
    data = {k: v for k, v in nav.items() if k != "section"}
    runs = expand(sweep_from_dict(data, name="n"))
    assert {r.label.split(" | ")[0] for r in runs} == {A.NAV_FAMILY}
    assert {r.label.rsplit(" | ", 1)[1] for r in runs} == {*A.controllers(), "escape_combined"}
    navs = {(r.scenario.navigation.position_noise_m, r.scenario.navigation.seed) for r in runs}
    assert navs == {(A.NAV_NOISE_M, 1), (A.NAV_NOISE_M, 2)}  # the noise is on, two distinct streams
    assert len({r.run_id for r in runs}) == len(runs) == 2 * len({*A.controllers(), "escape_combined"})


def test_the_goal_tune_scores_one_gain_set_on_every_aircraft_and_the_shipped_set_is_in_its_space():
    from harness.core.aircraft import aircraft_names
    from harness.tune.spec import load_tune

    tune = load_tune(project_root() / "tunes" / "escape_combined.yaml")
    flown = [tune.scenario_for(c, tune.start_params()).aircraft for c in tune.cases]
    assert sorted(set(flown)) == sorted(aircraft_names())
    assert len({flown.count(a) for a in set(flown)}) == 1  # as many cases on each aircraft
    goal = A.goal_controller()
    for k, v in tune.spec.controller.items():  # the escapes and the form are fixed as shipped
        assert goal[k] == v
    for path, p in tune.spec.space.items():  # the shipped gains are a point of the search
        value = goal[path.split(".", 1)[1]]
        assert value in p.choices if p.choices is not None else p.min <= value <= p.max


def _tuned_stub():
    return {c: {"controller": {"type": "linear_pid"} if c in (A.LINEAR, A.LINEAR_WIND) else {"type": "aapf_pid"}}
            for c in A.controllers()}


def test_figure_11_is_in_sample_for_the_escape_set_only_if_its_training_set_flies_it(tmp_path):
    import yaml

    plan = A.plan("zagi", _tuned_stub(), seeds=1)
    shipped = A.in_sample(plan, A.training_flights())
    # Figure 11, its scaled gains and its one-escape-off runs fly a training flight; 1 m of noise is not one
    assert shipped == {"fig11": True, "fig11_sens": True, "fig11_loo": True, "fig11_nav": False}
    # the same tune with Figure 11 taken out of its training set: nothing the page quotes is in-sample
    tunes = project_root() / "tunes"
    training = read_yaml(tunes / "escape_combined_training.yaml")
    training["base"] = str(tunes / training["base"])
    training["cases"] = [c for c in training["cases"] if not c["label"].startswith("Figure 11,")]
    (tmp_path / "training.yaml").write_text(yaml.safe_dump(training))
    tune = read_yaml(tunes / "escape_combined.yaml")
    tune["training"] = "training.yaml"
    (tmp_path / "tune.yaml").write_text(yaml.safe_dump(tune))
    without = A.in_sample(plan, A.training_flights(tmp_path / "tune.yaml"))
    assert without == {k: False for k in shipped}


def test_the_flight_key_leaves_out_the_seed_only_where_nothing_draws_from_it():
    base = read_yaml(project_root() / "scenarios" / "combined.yaml")
    assert A.flight_key({**base, "seed": 0}) == A.flight_key({**base, "seed": 7})
    assert A.flight_key(base) == A.flight_key({**base, "controller": {"type": "linear_pid"}, "name": "other"})
    turb = {**base, "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 5, "severity": 3}}
    assert A.flight_key({**turb, "seed": 0}) != A.flight_key({**turb, "seed": 7})
    noisy = {**base, "navigation": {"position_noise_m": 1.0}}  # its noise seeded from the scenario's seed
    assert A.flight_key({**noisy, "seed": 0}) != A.flight_key({**noisy, "seed": 7})
    assert A.flight_key(base) != A.flight_key({**base, "gusts": []})


def test_the_budgets_are_counted_from_the_tune_files_and_their_trials():
    import re

    goal = A.goal_budget()
    header = (project_root() / "tunes" / "escape_combined.yaml").read_text().split("\nname:", 1)[0]
    # every earlier search the header names, in order, and the file's own trials
    assert list(A.GOAL_EARLIER_TRIALS) == [int(n) for n in re.findall(r"\b(\d+) (?:trials )?with\b", header)]
    assert goal["trials"] == [*A.GOAL_EARLIER_TRIALS, read_yaml(project_root() / "tunes" / "escape_combined.yaml")
                              ["trials"]]
    assert goal["training"] == "tunes/escape_combined_training.yaml" and goal["cases"] == 14
    row = A.row_budget("zagi", A.LINEAR_WIND, A.make_tune("zagi", A.LINEAR_WIND, trials=3))
    assert row == {"committed_trials": 40, "training": "tunes/training.yaml", "cases": 4,
                   "keys": ["pitch_reference", "wind_correction"]}
    assert A.row_budget("zagi", A.LINEAR, A.make_tune("zagi", A.LINEAR, trials=3))["keys"] == []
