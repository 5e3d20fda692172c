"""`aapf-aircraft check NAME` (harness/airframes/checkup.py): every problem of an aircraft at once,
exit 0 only when it is flyable; the shipped aircraft are, and a broken adopted J3Cub names each
of its problems, a trim beyond its envelope the axis that would not trim."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from harness.airframes.adopt import GENERIC_AUTOPILOT, adopt, declaration_text
from harness.cli.aircraft import main

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["zagi", "ultrastick25e"])
def test_the_shipped_aircraft_are_flyable(name, capsys):
    assert main(["check", name]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok, throttle") == 3, out  # the lowest, cruise and highest speed trimmed
    assert out.splitlines()[-1].startswith(f"{name}: flyable"), out


def _cub(tmp_path: Path, envelope: tuple[float, float, float], settings: str = "") -> Path:
    """The J3Cub adopted into a copy of aircraft/, its declaration given an envelope (no search)."""
    from harness.backends.jsbsim import package_root

    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    folder, found = adopt("cub", "jsbsim:J3Cub", root / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    low, cruise, high = envelope
    text = declaration_text("cub", "jsbsim:J3Cub", folder, found, "Systems/generic_autopilot.xml")
    text = text.replace("  settings:", "  settings:" + settings, 1)
    text += f"envelope: {{min_level_mps: {low}, max_level_mps: {high}, cruise_mps: {cruise}, altitude_m: 150}}\n"
    (folder / "aircraft.yaml").write_text(text)
    return root


def test_a_broken_adoption_lists_every_problem_at_once(tmp_path, monkeypatch, capsys):
    root = _cub(tmp_path, (20.0, 30.0, 40.0))
    folder = root / "aircraft" / "cub"
    monkeypatch.setenv("AAPF_ROOT", str(root))
    # three faults: the autopilot copy edited, the wiring's throttle cut, the rudder no longer read
    ap = folder / "Systems" / "generic_autopilot.xml"
    ap.write_text(ap.read_text() + "<!-- edited -->\n")
    wiring = folder / "Systems" / "aapf_wiring.xml"
    assert wiring.read_text().count("<output> fcs/throttle-pos-norm[0] </output>") == 1
    wiring.write_text(wiring.read_text().replace("<output> fcs/throttle-pos-norm[0] </output>", ""))
    fcs = folder / "Systems" / "Conventional Controls.xml"
    fcs.write_text(fcs.read_text().replace("<input>aapf/wiring/rudder-cmd-norm</input>", "<input>fcs/other</input>"))
    assert main(["check", "cub"]) == 1
    err = capsys.readouterr().err
    problems = [line for line in err.splitlines() if line.startswith("  - ")]
    assert err.splitlines()[0] == "cub: not flyable, 3 problems:", err
    assert any("differs from aircraft/common/generic_autopilot.xml" in p for p in problems), problems
    assert any("aapf/throttle-cmd-norm is consumed but does not reach fcs/throttle-pos-norm[0]" in p
               for p in problems), problems
    assert any("aapf/rudder-cmd-norm is consumed but does not reach fcs/rudder-pos-rad" in p
               for p in problems), problems


def test_a_speed_beyond_the_envelope_and_a_wrong_sign_are_named(tmp_path, monkeypatch, capsys):
    """The Cub trims level from about 17 to 46 m/s (its envelope, found by trimming): declared up
    to 50 m/s, the highest speed fails on the throttle (udot), the other two trim. Its + aileron
    rolls it right, as JSBSim's convention: declared the other way (aapf/aileron-sign -1), named."""
    root = _cub(tmp_path, (25.0, 30.0, 50.0), settings="\n    aapf/aileron-sign: -1")
    monkeypatch.setenv("AAPF_ROOT", str(root))
    assert main(["check", "cub"]) == 1
    out, err = capsys.readouterr()
    assert out.count(": ok, throttle") == 2, out
    problems = [line for line in err.splitlines() if line.startswith("  - ")]
    assert len(problems) == 2, problems
    assert "sign: a + fcs/aileron-cmd-norm rolls right (velocities/p-rad_sec +" in problems[0], problems
    assert problems[0].endswith("set autopilot.settings aapf/aileron-sign: 1"), problems
    assert "highest speed, 50.0 m/s" in problems[1] and "udot" in problems[1], problems
