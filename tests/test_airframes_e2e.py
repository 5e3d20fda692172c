"""Stock models of the jsbsim package end to end, in a temporary copy of the project root
(``AAPF_ROOT``): ``aapf-aircraft new``, ``tune`` (the inner loops, then the outer loop's time
scale measured on the model), ``check``, then the paper's lateral gust case
flown with the linear PID at the model's own speeds (``speeds: adapt``), which must track: regime
``tracking`` and RMS 3-D error at most 5 m (the airframes survey's rule,
harness/report/airframes.py). The J3Cub's own proof is tests/test_adopt_j3cub.py.

Adding a model is one line of :data:`MODELS`; each case is its own xdist group, so the suite's
two workers share them.

``new`` runs in its own process, as the command does; the rest in this one. After the
fokker50's ``new`` (its governed trims diverge to NaN before the blade is held), a ``tune`` in
the same process fails about one time in two (JSBSim's trims diverge or do not converge),
and passes every time in a fresh process; with ``PYTHONHASHSEED`` fixed and address-space
randomisation off it passes every time, so what ``new`` leaves is native memory state, not
a Python cache (clearing every ``lru_cache`` does not help); docs/aircraft.md says so.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from harness.cli.aircraft import main as aircraft
from harness.cli.run import main as run
from harness.report.airframes import TARGETED, Row, classify, read_facts, tracks

ROOT = Path(__file__).resolve().parents[1]


def _case(model: str):
    return pytest.param(model, marks=pytest.mark.xdist_group(f"e2e-{model}"), id=model)


MODELS = [
    _case("c172p"),
    _case("c172r"),
    _case("t6texan2"),
    _case("pa28"),  # its heading hold is 5.5 s: tracks only at the outer loop's measured time scale
    _case("c310"),  # JSBSim's trim fails at 51-56 m/s: tracks only on the envelope past that gap
    # its elevator's 0.05 rad hysteresis band inverted by the wiring (tests/test_wiring_band.py)
    _case("c172x"),
    # its airspeed fit explains 84 % of the increments (a thrust overshoot), 99 % of the speed
    _case("Short_S23"),
    # its own yaw damper in the rudder sum: tuned on the plant the rudder command drives
    _case("A320"),
    # its throttle step's lag at the fit's floor: tuned on the airspeed fitted after a baseline
    _case("f16"),
    # its JSBSim trim stops its Merlin at every speed (the FCS's manifold-pressure PID): flown trims
    _case("p51d"),
    # its rotary engine's slow airspeed loop: tracks with the lateral time scale and kd_x measured behind it
    _case("Camel"),
    # its governed trim diverges to NaN: the blade held at its governor's before any flown trim;
    # every trim after the first on one backend reloads the model, the previous one released first
    _case("fokker50"),
]


@pytest.mark.parametrize("model", MODELS)
def test_a_stock_model_is_adopted_tuned_checked_and_tracks(model, tmp_path, monkeypatch, capsys):
    from harness.backends.jsbsim import package_root

    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    shutil.copytree(ROOT / "scenarios", root / "scenarios")
    monkeypatch.setenv("AAPF_ROOT", str(root))
    name = "e2e"

    new = subprocess.run([sys.executable, "-c", "import sys; from harness.cli.aircraft import main; "
                          f"sys.exit(main(['new', {name!r}, '--from', 'jsbsim:{model}']))"],
                         capture_output=True, text=True, env={**os.environ, "AAPF_ROOT": str(root)}, timeout=900)
    assert new.returncode == 0, new.stderr
    env = yaml.safe_load((root / "aircraft" / name / "aircraft.yaml").read_text())["envelope"]
    pkg = package_root()
    klass, _ = classify(read_facts(pkg / "aircraft" / model / f"{model}.xml", pkg), env["min_level_mps"])
    assert klass == TARGETED
    assert aircraft(["tune", name]) == 0, capsys.readouterr().err
    decl = yaml.safe_load((root / "aircraft" / name / "aircraft.yaml").read_text())
    tau = decl["autopilot"]["settings"]["aapf/heading-tau-s"]
    if tau > 1.2:  # the outer loop measured, never slower than tau_psi / 1.2 s
        assert 1.0 <= decl["outer_loop"]["time_scale"] <= tau / 1.2 + 1e-3
        assert decl["outer_loop"]["heading_tau_s"] == pytest.approx(tau, rel=1e-5)
    assert aircraft(["check", name]) == 0, capsys.readouterr().err
    assert capsys.readouterr().out.splitlines()[-1].startswith(f"{name}: flyable")

    out = tmp_path / "run"
    argv = [str(root / "scenarios" / "lateral.yaml"), "--out", str(out), "--no-plots", "--quiet",
            "--set", f"aircraft={name}", "--set", "controller.type=linear_pid", "--set", "speeds=adapt"]
    assert run(argv) == 0, capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["uav"]["airspeed_mps"] == pytest.approx(env["cruise_mps"], abs=1e-3)
    row = Row(model, klass, "", regime=summary["regime"], rms_3d_m=str(summary["rms_error_3d_m"]))
    assert summary["status"] == "ok" and tracks(row), summary
