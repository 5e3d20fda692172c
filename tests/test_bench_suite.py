"""The suite file of aapf-bench (harness/bench/suite.py, plan.py): what a fair race must be,
refused in one line where it is not, and the plan's perturbations."""

from __future__ import annotations

import copy
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from harness.bench.plan import check_information, controller_for, entry_tune, evaluation_runs, gain_keys, perturbed
from harness.bench.suite import SuiteError, flight_hash, load_suite, suite_from_dict

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "suites" / "gusttrack.yaml"


def _data() -> dict:
    return yaml.safe_load(SHIPPED.read_text())


def _suite(data: dict):
    return suite_from_dict(data, root=SHIPPED.parent, name="t", path=SHIPPED)


def test_the_shipped_suite_is_a_fair_race_of_at_least_30_cases_in_8_families():
    s = load_suite(SHIPPED)
    check_information(s)
    fams = s.spec.test.families
    cases = sum(len(f.cases) * len(f.seed_list()) for f in fams.values())
    assert cases >= 30 and len(fams) >= 8
    assert set(s.spec.aircraft) >= {"zagi", "ultrastick25e"}
    tuned = [e for e in s.entries if e.untuned is None]
    assert {entry_tune(s, e).spec.trials for e in tuned} == {s.spec.budget.trials}
    assert len({len(entry_tune(s, e).cases) for e in tuned}) == 1  # the same training flights for every entry
    assert [e.name for e in s.entries if e.untuned] == ["aapf_paper"]
    train = {flight_hash(c.raw) for c in s.train}
    assert not train & {flight_hash(c.raw) for c in s.test}


def test_a_test_case_that_is_a_training_case_is_refused_naming_both():
    data = _data()
    fig11 = copy.deepcopy(data["training"]["cases"][0])
    # Figure 11 as a test case: the test base drops the gusts, so give the training case's flight back
    base = yaml.safe_load((ROOT / "scenarios" / "combined.yaml").read_text())
    fig11["set"] = {"gusts": base["gusts"], "metrics.window_start_s": 10, "name": "renamed"}
    data["test"]["families"]["gust_amplitude"]["cases"].append({"label": "sneaked in", **{"set": fig11["set"]}})
    data["test"]["families"]["gust_amplitude"]["seeds"] = [7]  # the training seed
    with pytest.raises(SuiteError, match=r"gust_amplitude \(sneaked in, seed 7, zagi\) is the training case "
                                         r"'Figure 11'"):
        _suite(data)
    data["test"]["families"]["gust_amplitude"]["seeds"] = [0]  # a calm flight's seed draws nothing: the same flight
    with pytest.raises(SuiteError, match=r"\(sneaked in, seed 0, zagi\) is the training case 'Figure 11'"):
        _suite(data)
    fam = data["test"]["families"]["gust_amplitude"]
    fam["cases"][-1]["set"] = {**fam["cases"][-1]["set"], "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 5,
                                                                          "severity": 3}}
    _suite(data)  # with turbulence the seed is drawn from: seed 0 is another flight than seed 7


def test_an_entry_cannot_bring_its_own_budget_or_gains():
    data = _data()
    data["entries"][4]["trials"] = 1000
    with pytest.raises(SuiteError, match=r"entries\.4\.trials: unknown key"):
        _suite(data)
    data = _data()
    data["entries"][4] = {"name": "lin_fixed", "information": "none", "controller": {"type": "linear_pid", "kp_x": 3}}
    with pytest.raises(SuiteError, match="fixed gains enter only as untuned"):
        _suite(data)
    data["entries"][4]["untuned"] = "external"
    with pytest.raises(SuiteError, match="needs a training_note"):
        _suite(data)
    data["entries"][4]["training_note"] = "500 trials of random search elsewhere"
    _suite(data)


@pytest.mark.parametrize("index, declared, actual", [
    (4, "wind_triangle+flight_path", "none"),  # the plain linear PID claiming air data
    (5, "none", "wind_triangle+flight_path"),  # the linear PID with air data hiding it
    (3, "wind_triangle", "wind_triangle+flight_path"),
])
def test_the_information_level_is_checked_against_the_controller(index, declared, actual):
    data = _data()
    data["entries"][index]["information"] = declared
    with pytest.raises(SuiteError, match=re.escape(f"information: its controller is given '{actual}'")):
        check_information(_suite(data))


def test_bad_suite_files_are_one_line_errors_with_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    cases = {
        "entries: [\n": "suite",
        yaml.safe_dump({**_data(), "aircraft": ["zagi", "zagi"]}): "aircraft: repeated",
        yaml.safe_dump({**_data(), "bootstrap": 3}): "bootstrap",
        yaml.safe_dump({**_data(), "robustness": {"cases": ["nope/none"]}}): "robustness.cases: not a test case",
    }
    for text, needle in cases.items():
        bad.write_text(text)
        p = subprocess.run([sys.executable, "-m", "harness.cli.bench", str(bad), "--out", str(tmp_path / "o")],
                           capture_output=True, text=True, cwd=ROOT)
        assert p.returncode == 2, p.stderr
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and needle in lines[0] and "Traceback" not in p.stderr, p.stderr
        assert not (tmp_path / "o").exists()


def test_perturbations_are_per_gain_paired_and_seeded():
    ctrl = {"type": "linear_pid", "kp_x": 2.0, "ki_x": 0.5, "error_rate": "velocity"}
    a = perturbed(ctrl, ("kp_x", "ki_x", "error_rate"), 0.1, seed=0, sample=3)
    b = perturbed({**ctrl, "kp_x": 4.0}, ("kp_x",), 0.1, seed=0, sample=3)
    assert a == perturbed(ctrl, ("kp_x", "ki_x", "error_rate"), 0.1, seed=0, sample=3)  # seeded
    assert a["error_rate"] == "velocity" and a["type"] == "linear_pid"
    fa, fb = a["kp_x"] / 2.0, b["kp_x"] / 4.0
    assert fa == pytest.approx(fb) and 0.9 <= fa <= 1.1  # one name, one factor in a sample
    assert a["ki_x"] / 0.5 != pytest.approx(fa)  # each gain its own factor
    factors = [perturbed(ctrl, ("kp_x",), 0.1, 0, k)["kp_x"] / 2.0 for k in range(400)]
    assert min(factors) >= 0.9 and max(factors) <= 1.1 and 0.98 < sum(factors) / 400 < 1.02


def test_the_evaluation_flies_every_entry_on_every_case_and_condition():
    s = load_suite(SHIPPED)
    ctrls = {e.name: controller_for(e, entry_tune(s, e).start_params() if e.untuned is None else {})
             for e in s.entries}
    runs = evaluation_runs(s, ctrls)
    per_entry = len(s.train) + len(s.test) + len(s.spec.aircraft) * len(s.spec.robustness.cases) * (
        s.spec.robustness.samples) + len(s.spec.aircraft) * len(s.spec.sensing.cases) * len(
        s.spec.sensing.levels_m) * len(s.spec.sensing.seeds)
    assert len(runs) == per_entry * len(s.entries)
    assert len({r.spec.run_id for r in runs}) == len(runs)
    paper = next(e for e in s.entries if e.name == "aapf_paper")
    assert set(gain_keys(paper)) >= {"alpha", "beta", "gamma", "delta_dz"}
    noisy = [r for r in runs if r.condition.startswith("noise 1 m")]
    assert noisy and all(r.spec.scenario.navigation.position_noise_m == 1.0 for r in noisy)
