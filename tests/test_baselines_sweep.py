"""sweeps/baselines.yaml: it is the four scenario files with the controller swapped, for every
registered controller, and the comparison runs end to end at reduced size (20 s per run)
through harness.sweep."""

import importlib.util
from pathlib import Path

import pytest

from harness import sweep
from harness.config import load_scenario, read_yaml
from harness.controllers import DEFAULT_CONTROLLER, controller_types

ROOT = Path(__file__).resolve().parent.parent
SWEEP = ROOT / "sweeps" / "baselines.yaml"
SCENARIOS = ("lateral", "longitudinal", "combined", "turn")
needs_jsbsim = pytest.mark.skipif(importlib.util.find_spec("jsbsim") is None, reason="jsbsim not installed")


def _compare_module():
    spec = importlib.util.spec_from_file_location("compare_baselines", ROOT / "benchmarks" / "compare_baselines.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_every_controller_on_every_scenario():
    runs = sweep.expand(SWEEP)
    got = {(r.label, r.params["controller.type"]) for r in runs}
    assert got == {(s, c) for s in SCENARIOS for c in controller_types()}
    for r in runs:
        assert r.scenario.name == r.label and r.scenario.controller.type == r.params["controller.type"]


def test_each_case_is_its_scenario_file_but_for_the_controller():
    """Same aircraft, start, gusts, seed, limits, autopilot and figures of merit as
    scenarios/<name>.yaml; the files' `expect` bounds (the AAPF-PID's) are dropped."""
    for r in sweep.expand(SWEEP):
        mine = r.scenario.canonical_dict()
        ref = load_scenario(ROOT / "scenarios" / f"{r.scenario.name}.yaml").canonical_dict()
        differ = {k for k in mine if mine[k] != ref[k]}
        assert differ <= {"controller", "description", "expect", "expect_for"}, (r.label, differ)
        assert r.scenario.expect == {} and r.scenario.expect_for == {}


def test_the_aapf_pid_flies_the_figure_11_gains_everywhere_and_the_others_their_defaults():
    from harness.controllers import parse_controller

    fig11 = load_scenario(ROOT / "scenarios" / "combined.yaml").controller
    for r in sweep.expand(SWEEP):
        if r.scenario.controller.type == DEFAULT_CONTROLLER:
            assert r.scenario.controller == fig11, r.label
        else:
            assert r.scenario.controller == parse_controller({"type": r.scenario.controller.type}), r.label


def test_short_sweep_compresses_time_and_leaves_the_file_alone():
    mod = _compare_module()
    data = read_yaml(SWEEP)
    short = mod.short_sweep(data, 20.0)
    assert read_yaml(SWEEP) == data
    runs = sweep.expand(sweep.sweep_from_dict(short, root=SWEEP.parent))
    assert len(runs) == len(SCENARIOS) * len(controller_types())
    for r in runs:
        s = r.scenario
        assert s.duration_s == 20.0
        assert s.metrics.window_start_s == pytest.approx(40.0 * 20.0 / (120 if s.name == "turn" else 100))
        if s.name == "lateral":
            assert (s.gusts[0].start_s, s.gusts[0].reverse_s) == (10.0, 14.0)


def _fly_short(tmp_path, backend):
    mod = _compare_module()
    out = tmp_path / "baselines_short.csv"
    spec = sweep.sweep_from_dict(mod.short_sweep(read_yaml(SWEEP), 20.0), root=SWEEP.parent, name="baselines_short")
    result = sweep.run_sweep(spec, out=out, workers=0, backend=backend)
    assert result.complete
    table = mod.read_rows(out)
    assert set(table) == {(s, c) for s in SCENARIOS for c in controller_types()}
    text = mod.markdown(table, "rms_error_3d_m")
    lines = [ln for ln in text.splitlines() if ln.startswith("| ")]
    assert lines[0] == "| controller | lateral | longitudinal | combined | turn |"
    assert [ln.split(" | ")[0] for ln in lines[1:]] == [f"| {c}" for c in controller_types()]
    return table


def test_comparison_sweep_runs_at_reduced_size_on_the_point_mass(tmp_path):
    table = _fly_short(tmp_path, "point_mass")
    for key, row in table.items():
        assert row["status"] == "ok", key
        assert float(row["rms_error_3d_m"]) < 50.0, key  # finite and sane; measured 0.9-37 m


@needs_jsbsim
def test_comparison_sweep_runs_at_reduced_size_on_jsbsim(tmp_path):
    table = _fly_short(tmp_path, "jsbsim")
    for (scenario, controller), row in table.items():
        assert row["status"] in ("ok", "diverged"), (scenario, controller, row["message"])
        assert row["trim_ok"].lower() == "true"
    for c in set(controller_types()) - {DEFAULT_CONTROLLER}:  # the baselines finish every run
        assert all(table[(s, c)]["status"] == "ok" for s in SCENARIOS), c


def test_short_sweep_scales_an_orbit_by_turns_and_the_wind_models_times():
    """An orbit given by turns has no duration: it is flown for the same share of the run (a
    quarter of the turns in a quarter of the time); a step of the wind moves with the time line."""
    mod = _compare_module()
    data = {"base": "../scenarios/orbit.yaml", "cases": [{"label": "loiter", "set": {
        "duration_s": 80, "leader.segments": [{"type": "straight", "duration_s": 8},
                                              {"type": "orbit", "radius_m": 150, "turns": 2}],
        "wind": [{"type": "step", "speed_mps": 2, "start_s": 40, "end_s": 60}]}}]}
    short = mod.short_sweep(data, 20.0)
    s = short["cases"][0]["set"]
    assert s["leader.segments"] == [{"type": "straight", "duration_s": 2.0},
                                    {"type": "orbit", "radius_m": 150, "turns": 0.5}]
    assert s["wind"] == [{"type": "step", "speed_mps": 2, "start_s": 10.0, "end_s": 15.0}]
    assert data["cases"][0]["set"]["leader.segments"][1] == {"type": "orbit", "radius_m": 150, "turns": 2}
    (run,) = sweep.expand(sweep.sweep_from_dict(short, root=SWEEP.parent))
    assert run.scenario.leader.segments[1].turns == 0.5 and run.scenario.wind[0].start_s == 10.0
