"""``aapf-aircraft tune`` on a real JSBSim model flying the generic autopilot: the Ultra Stick's
model with aircraft/common/generic_autopilot.xml in a temporary root (about 2 s of JSBSim each)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from harness.cli import aircraft as cli
from harness.core import aircraft as A


def _generic_ultrastick(root: Path, design: str = "") -> Path:
    """The Ultra Stick's model flying the generic autopilot, as ``usgen`` in ``root``."""
    folder = root / "aircraft" / "usgen"
    shutil.copytree(A.project_root() / "aircraft" / "ultrastick25e", folder, ignore=shutil.ignore_patterns("tools"))
    model = (folder / "ultrastick25e.xml").read_text(encoding="utf-8")
    (folder / "ultrastick25e.xml").unlink()
    (folder / "usgen.xml").write_text(model.replace('<system file="ultrastick25e_autopilot"/>',
                                                    '<system file="generic_autopilot"/>'), encoding="utf-8")
    shutil.copy(A.project_root() / "aircraft" / "common" / "generic_autopilot.xml", folder / "Systems")
    (folder / "aircraft.yaml").write_text(
        "name: usgen\ntrim: {mode: full}\n"
        "surfaces: {aileron_pos: fcs/effective-aileron-pos-rad, elevator_pos: fcs/elevator-pos-rad, "
        "rudder_pos: fcs/rudder-pos-rad}\n"
        "autopilot:\n  file: Systems/generic_autopilot.xml\n" + design
        + "  settings: {aapf/roll-guard-gain: 1.5}\n# the end\n", encoding="utf-8")
    return folder / "aircraft.yaml"


def test_tune_writes_the_gains_it_designed_and_keeps_the_rest(tmp_path, monkeypatch, capsys):
    path = _generic_ultrastick(tmp_path)
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    assert cli.main(["tune", "usgen"]) == 0
    out = capsys.readouterr().out
    assert "| roll | roll-kp " in out and out.count("| met |") == 5 and out.count("| ok |") == 4
    # the crossfeeds keep the sideslip of the 60 deg turn small (without them: 5.9 deg)
    beta_60 = float(next(ln for ln in out.splitlines() if ln.startswith("| heading | 60 deg")).split("|")[5])
    assert beta_60 < 4.5
    settings = A.load_aircraft("usgen", tmp_path).autopilot.settings
    assert settings["aapf/roll-guard-gain"] == 1.5  # not tuned: kept
    assert settings["aapf/has-rudder"] == 1.0 and settings["aapf/aileron-full-rad"] == pytest.approx(0.4363, rel=1e-4)
    # the hand design of the Ultra Stick's own autopilot, within a factor of 2 (its derivation:
    # docs/aircraft_design.md), from the rules alone
    for key, hand in (("aapf/roll-kp", 1.0), ("aapf/pitch-kp", 2.0), ("aapf/yaw-damper-gain-s", 0.3),
                      ("aapf/sideslip-to-rudder-gain", 0.5), ("aapf/heading-tau-s", 0.8),
                      ("aapf/roll-cmd-rate-limit-radps", 2.0)):
        assert hand / 2 < settings[key] < hand * 2, key
    text = path.read_text(encoding="utf-8")
    assert text.endswith("# the end\n")
    # a second tune starts from the first one's settings (the adapter writes them at load) and
    # must come to the same: tune sets every property it designs in every experiment
    assert cli.main(["tune", "usgen"]) == 0
    assert path.read_text(encoding="utf-8") == text


def test_a_declared_bandwidth_the_margins_refuse_names_the_loop_and_writes_nothing(tmp_path, monkeypatch, capsys):
    # 60 rad/s on a roll loop with a 50 rad/s servo and a 120 Hz frame: the phase margin is gone
    path = _generic_ultrastick(tmp_path, "  design: {roll: {bandwidth_radps: 60}}\n")
    before = path.read_text(encoding="utf-8")
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    assert cli.main(["tune", "usgen"]) == 1
    err = capsys.readouterr().err
    assert "tune usgen: roll: margins not met" in err and "autopilot.design.roll.bandwidth_radps" in err
    assert "nothing written" in err and path.read_text(encoding="utf-8") == before


def test_bad_design_key_speed_and_untrimmable_speed_are_one_line_errors(tmp_path, monkeypatch, capsys):
    path = _generic_ultrastick(tmp_path, "  design: {roll: {bandwith_radps: 10}}\n")
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    assert cli.main(["tune", "usgen"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "autopilot.design.roll.bandwith_radps" in err[0]
    path.write_text(path.read_text(encoding="utf-8").replace("  design: {roll: {bandwith_radps: 10}}\n", ""),
                    encoding="utf-8")
    assert cli.main(["tune", "usgen", "--airspeed", "nan"]) == 2
    assert "--airspeed" in capsys.readouterr().err
    before = path.read_text(encoding="utf-8")
    assert cli.main(["tune", "usgen", "--airspeed", "4"]) == 1  # far below the stall: no trim
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "trim at 4 m/s" in err[0] and "try another --airspeed" in err[0]
    assert path.read_text(encoding="utf-8") == before


def test_tune_designs_the_dutch_roll_damping_of_a_rudderless_flying_wing(tmp_path, monkeypatch, capsys):
    # The Zagi's model flying the generic autopilot with its surface deflections only (as
    # benchmarks/generic_autopilot.py makes it): its dutch roll (about 3.8 rad/s, damping under
    # 0.1) has no rudder to damp it, so without a sideslip-to-roll gain tune's own 10 deg heading
    # step overshoots about 33 % and tune refuses it (measured before the gain was designed);
    # about 2 s of JSBSim.
    from harness.airframes.generic_autopilot import copy_with_generic_autopilot

    copy_with_generic_autopilot("zagi", tmp_path, {"aapf/aileron-full-rad": 0.5236, "aapf/elevator-full-rad": 0.7854})
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    assert cli.main(["tune", "zagi"]) == 0, capsys.readouterr().err
    out = capsys.readouterr().out
    row = next(ln for ln in out.splitlines() if ln.startswith("| sideslip |"))
    assert "no rudder: dutch roll" in row and row.endswith("| met |")
    gain = A.load_aircraft("zagi").autopilot.settings["aapf/sideslip-to-roll-gain"]
    assert gain > 0.5
    heading = [ln for ln in out.splitlines() if ln.startswith("| heading | 10 deg")]
    assert heading and heading[0].endswith("| ok |")
    # the pitch hold designed on Beard's model (alpha = theta) put its integrator above the flight
    # path's pole (1.2 rad/s): the 3 deg step overshot 24-26 %; below it, 9 % (measured)
    pitch = next(ln for ln in out.splitlines() if ln.startswith("| pitch | 3 deg"))
    assert float(pitch.split("|")[4].strip().rstrip("%")) < 15.0
    # the lift feed-forward from two trims (0.9 and 1.1 of the cruise): the Zagi's own autopilot
    # derived -0.57624 rad per unit CL from its aerodynamic tables (zagi_autopilot.xml), measured -0.546
    settings = A.load_aircraft("zagi").autopilot.settings
    assert settings["aapf/elevator-ff-dcl-gain"] == pytest.approx(-0.57624, rel=0.1)
