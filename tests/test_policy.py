"""controller.type: policy: a callable from observation to action, loaded from a module, flown
as any controller is (aapf-run, a sweep, aapf-bench as an ``untuned: external`` entry), with
one-line errors naming controller.module and the value."""

from __future__ import annotations

import csv
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import yaml

from harness import api
from harness.bench.plan import check_information
from harness.bench.suite import SuiteError, suite_from_dict
from harness.config import ScenarioError, load_scenario
from harness.controllers.policy import PolicyError, observation_names

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "suites" / "gusttrack.yaml"
EXAMPLE = "examples/linear_pid_policy.py:make_policy"  # relative to the repository's root


def _short(controller, **more):
    """The lateral case, 12 s on the point mass, its gust at 2 s."""
    return load_scenario(ROOT / "scenarios" / "lateral.yaml", {
        "controller": controller, "backend.type": "point_mass", "duration_s": 12, "gusts.0.start_s": 2,
        "gusts.0.reverse_s": 8, "metrics.window_start_s": 0, **more})


def _module(tmp_path: Path, body: str) -> str:
    path = tmp_path / f"pol_{abs(hash(body)):x}.py"
    path.write_text(textwrap.dedent(body))
    return f"{path}:make_policy"


@pytest.mark.parametrize("module, message", [
    ("nope", "controller.module: must be 'package.module:factory' or 'path/to/file.py:factory', got 'nope'"),
    ("no_such_pkg.mod:make", "controller.module: not importable (ModuleNotFoundError: No module named "
                             "'no_such_pkg'), got 'no_such_pkg.mod:make'"),
    ("missing.py:make", "controller.module: not importable (FileNotFoundError: no such file missing.py), "
                        "got 'missing.py:make'"),
    ("harness.controllers.policy:nothing", "controller.module: harness.controllers.policy has no attribute "
                                           "'nothing', got 'harness.controllers.policy:nothing'"),
    ("harness.controllers.policy:ACTION_FIELDS",
     "controller.module: harness.controllers.policy:ACTION_FIELDS is not callable (tuple), "
     "got 'harness.controllers.policy:ACTION_FIELDS'"),
])
def test_a_module_that_cannot_be_a_factory_is_refused_in_one_line(module, message):
    with pytest.raises(ScenarioError) as info:
        _short({"type": "policy", "module": module})
    assert str(info.value) == message


def test_the_example_policy_flies_as_the_controller_it_wraps(monkeypatch):
    monkeypatch.chdir(ROOT)
    tuned = load_scenario(ROOT / "tunes" / "results" / "zagi" / "linear_pid" / "best.yaml").controller
    as_policy = api.run(_short({"type": "policy", "module": EXAMPLE}))
    pid = api.run(_short(tuned.model_dump()))
    assert as_policy.columns == pid.columns[:len(as_policy.columns)] and as_policy.status == "ok"
    assert as_policy.data.tobytes() == np.ascontiguousarray(pid.data[:, :len(as_policy.columns)]).tobytes()
    null = api.run(_short({"type": "policy", "module": "harness.controllers.policy:hold_course"}))
    assert null.summary["rms_error_y_m"] > 2 * pid.summary["rms_error_y_m"]  # the gust blows the null policy off


def test_the_factory_is_told_the_spec_and_a_stateful_policy_is_reset_each_run(tmp_path):
    module = _module(tmp_path, """
        import numpy as np
        SEEN = []

        class Counter:
            def __init__(self, spec):
                self.spec, self.calls, self.resets = spec, 0, 0
                SEEN.append(self)

            def reset(self):
                self.resets += 1

            def __call__(self, obs):
                self.calls += 1
                return np.array([0.0, 0.0, obs[self.spec.observation_names.index("leader_speed_mps")]])

        def make_policy(spec):
            return Counter(spec)
        """)
    sc = _short({"type": "policy", "module": module, "options": {"weights": "w.zip"}, "wind_estimate": True})
    result = api.run(sc)
    mod = sys.modules[[n for n in sys.modules if n.startswith("_aapf_policy_pol_")][-1]]
    made = mod.SEEN[-1]
    assert made.spec.observation_names == observation_names(wind=True) and made.spec.dt_s == 1 / 40
    assert made.spec.options == {"weights": "w.zip"} and made.spec.action_high[2] == 20.0
    assert made.calls == sc.n_updates == len(result.data) and made.resets == 1
    np.testing.assert_array_equal(result.column("heading_offset_deg"), 0.0)
    null = api.run(sc.model_copy(update={"controller": sc.controller.model_copy(
        update={"module": "harness.controllers.policy:hold_course"})}))
    assert result.data.tobytes() == null.data.tobytes()  # the same commands: the same flight


@pytest.mark.parametrize("body, message", [
    ("def make_policy(spec):\n    return 3\n", "returned 3, not a callable policy"),
    ("def make_policy(spec):\n    return lambda obs: [0.0, 15.0]\n",
     "the action of {module}: must have shape (3,) (heading_offset_rad, pitch_rad, airspeed_mps), got shape (2,)"),
    ("def make_policy(spec):\n    return lambda obs: 'fast'\n", "the action of {module}: must be three numbers"),
])
def test_a_policy_that_cannot_fly_is_bad_input_in_one_line(tmp_path, body, message):
    module = _module(tmp_path, body)
    with pytest.raises(PolicyError) as info:
        api.run(_short({"type": "policy", "module": module}))
    assert message.format(module=module) in str(info.value) and "\n" not in str(info.value)
    scenario = tmp_path / "s.yaml"
    scenario.write_text(yaml.safe_dump(_short({"type": "policy", "module": module}).canonical_dict()))
    p = subprocess.run([sys.executable, "-m", "harness.cli.run", str(scenario), "--out", str(tmp_path / "out"),
                        "--no-plots", "--quiet"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert p.stderr.startswith("aapf-run: error: controller.module: ") and message.format(module=module) in p.stderr
    assert not (tmp_path / "out").exists()


def test_a_non_finite_action_is_a_divergence_of_the_run(tmp_path):
    module = _module(tmp_path, """
        import math

        def make_policy(spec):
            return lambda obs: (0.0, 0.0, math.nan if obs[0] < 15.0 else 15.0)
        """)
    result = api.run(_short({"type": "policy", "module": module}))
    assert result.status == "diverged" and result.divergence.cause == "non-finite setpoint from the controller"
    assert 0.0 < result.divergence.time_s < 12.0


def _suite(tmp_path: Path, policy: dict) -> Path:
    """Two entries (the tuned linear PID, and the policy as untuned: external), one aircraft."""
    data = yaml.safe_load(SHIPPED.read_text())
    data["name"] = "policy_race"
    data["aircraft"] = ["zagi"]
    data["entries"] = [e for e in data["entries"] if e["name"] == "linear_pid"] + [policy]
    for split in ("training", "test"):
        data[split]["base"] = str(ROOT / "scenarios" / "combined.yaml")
    path = tmp_path / "suite.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


POLICY_ENTRY = {"name": "pid_policy", "label": "linear PID as a policy", "information": "none",
                "untuned": "external",
                "training_note": "aapf-tune's best for the Zagi (tunes/results/zagi/linear_pid/best.yaml), 40 trials "
                                 "on its own training set", "controller": {"type": "policy", "module": EXAMPLE}}


def test_a_policys_information_is_the_estimates_in_its_observation(tmp_path):
    read = lambda entry: suite_from_dict(yaml.safe_load(_suite(tmp_path, entry).read_text()),  # noqa: E731
                                         root=tmp_path, name="x", path=tmp_path / "suite.yaml")
    check_information(read(POLICY_ENTRY))
    windy = {**POLICY_ENTRY, "controller": {**POLICY_ENTRY["controller"], "wind_estimate": True}}
    with pytest.raises(SuiteError, match=r"its policy's observation holds 'wind_triangle'.*got 'none'"):
        check_information(read(windy))
    check_information(read({**windy, "information": "wind_triangle"}))


@pytest.mark.xdist_group("bench")
def test_a_policy_module_enters_a_quick_race_as_an_external_entry(tmp_path):
    suite = _suite(tmp_path, POLICY_ENTRY)
    out = tmp_path / "race"
    p = subprocess.run([sys.executable, "-m", "harness.cli.bench", str(suite), "--out", str(out), "--quick",
                        "--backend", "point_mass", "--workers", "1", "--quiet"], capture_output=True, text=True,
                       cwd=ROOT, timeout=600)
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((out / "leaderboard.csv").open()))
    mine = [r for r in rows if r["entry"] == "pid_policy"]
    theirs = [r for r in rows if r["entry"] == "linear_pid"]
    assert mine and len(mine) == len(theirs)
    assert {r["tune_trials"] for r in mine} == {"0"} and {r["tune_trials"] for r in theirs} != {"0"}
    assert {r["split"] for r in mine} == {"train", "test"}
    entry = yaml.safe_load((out / "entries" / "pid_policy.yaml").read_text())
    assert entry["controller"] == {"type": "policy", "module": EXAMPLE}
    md = (out / "leaderboard.md").read_text()
    budget = [ln for ln in md.splitlines() if ln.startswith("| linear PID as a policy | policy |")]
    assert len(budget) == 1 and "0 (untuned: external)" in budget[0]
    assert budget[0].rstrip(" |").endswith(POLICY_ENTRY["training_note"])  # its author's statement, shown
