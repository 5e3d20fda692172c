"""The proof that a JSBSim model is adopted with no hand edit: the J3Cub that ships inside the
jsbsim package, in a temporary copy of the project root (``AAPF_ROOT``): ``aapf-aircraft new``
(copy, wiring, surfaces, engines, the envelope found by trimming), ``aapf-aircraft tune`` (the
generic autopilot's inner-loop gains from the model's measured responses), ``aapf-aircraft
check`` (the contract, the autopilot copy, trims at the envelope's lowest, cruise and highest
speed, the surfaces' signs), then the paper's lateral gust case flown at the Cub's own speeds
with the linear PID.

The Cub's speeds come from the envelope ``new`` declared, by the scenario's ``speeds: adapt``
(every speed times the cruise over the point's 15 m/s, clamped into the envelope).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from harness.cli.aircraft import main as aircraft
from harness.cli.run import main as run

ROOT = Path(__file__).resolve().parents[1]


def test_the_j3cub_is_adopted_tuned_checked_and_flown_with_no_file_edited(tmp_path, monkeypatch, capsys):
    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    shutil.copytree(ROOT / "scenarios", root / "scenarios")
    monkeypatch.setenv("AAPF_ROOT", str(root))

    assert aircraft(["new", "cub", "--from", "jsbsim:J3Cub"]) == 0
    out = capsys.readouterr().out
    assert "adopted jsbsim:J3Cub as aircraft/cub/" in out and "engines  1: Continental A-65-8 (piston)" in out
    folder = root / "aircraft" / "cub"
    written = {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()}
    assert sorted(written) == ["Engines/CM7445 MCCauley.xml", "Engines/Continental A-65-8.xml",
                               "Systems/Conventional Controls.xml", "Systems/aapf_wiring.xml",
                               "Systems/generic_autopilot.xml", "aircraft.yaml", "cub.xml"]
    decl = yaml.safe_load(written["aircraft.yaml"])
    env = decl["envelope"]
    # the Cub (stall about 17 m/s, 65 hp): level flight from the stall to full throttle
    assert 15.0 < env["min_level_mps"] < 20.0 < 40.0 < env["max_level_mps"] < 50.0, env
    assert env["min_level_mps"] < env["cruise_mps"] < env["max_level_mps"]
    assert decl["propulsion"] == {"engines": ["piston"], "start": {"method": "set_running"}, "levers": {"mixture": 1}}
    assert decl["trim"]["mode"] == "full" and decl["surfaces"]["rudder_pos"] == "fcs/rudder-pos-rad"

    assert aircraft(["tune", "cub"]) == 0
    out = capsys.readouterr().out
    assert "| roll |" in out and "wrote autopilot.settings" in out, out
    tuned = yaml.safe_load((folder / "aircraft.yaml").read_text())["autopilot"]["settings"]
    assert {"aapf/roll-kp", "aapf/pitch-kp", "aapf/airspeed-kp", "aapf/yaw-damper-gain-s"} <= set(tuned)
    assert tuned["aapf/has-rudder"] == 1 and tuned["aapf/elevator-full-rad"] == 0.14  # new's settings kept
    written["aircraft.yaml"] = (folder / "aircraft.yaml").read_bytes()
    decl_outer = yaml.safe_load(written["aircraft.yaml"])["outer_loop"]

    assert aircraft(["check", "cub"]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok, throttle") == 3 and out.splitlines()[-1].startswith("cub: flyable"), out
    assert {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()} == written

    # at the Cub's own speeds by the scenario's documented rule (harness/config/speeds.py): every
    # speed x cruise / the point's 15 m/s, clamped into the envelope `new` found
    argv = [str(root / "scenarios" / "lateral.yaml"), "--out", str(tmp_path / "run"), "--no-plots", "--quiet",
            "--set", "aircraft=cub", "--set", "controller.type=linear_pid", "--set", "speeds=adapt"]
    assert run(argv) == 0, capsys.readouterr().err
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    flown = summary["scenario"]
    cruise = pytest.approx(env["cruise_mps"], abs=1e-3)
    assert flown["uav"]["airspeed_mps"] == cruise and flown["leader"]["speed"]["final_mps"] == cruise
    assert summary["status"] == "ok" and summary["regime"] == "tracking"
    # the outer loop at the time scale tune measured on the Cub (harness/autopilot/outer_tune.py: 1,
    # 1.2 m RMS 3-D; 2.9 m at rule 1's tau / 1.2 s = 1.9); a bank-command rate limit too slow for
    # the outer loop gives a limit cycle of about 100 m
    assert 1.0 <= decl_outer["time_scale"] < tuned["aapf/heading-tau-s"] / 1.2, decl_outer
    assert summary["rms_error_y_m"] < 2.0 and summary["max_error_3d_m"] < 12.0, summary
    assert not summary["extrapolated"]
