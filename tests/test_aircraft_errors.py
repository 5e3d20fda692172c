"""Every failure of `aapf-aircraft new`, `tune`, `check`, `measure`, `envelope` is one line on
stderr with exit 1 or 2, never a traceback or a raw validation dump; `list` lines are bounded;
`new` leaves the model's own output files out of the adopted copy. Through the CLI (main(argv),
and a subprocess where the whole process's stderr matters)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from harness.cli.aircraft import LINE_CHARS, main

ROOT = Path(__file__).resolve().parent.parent


def _one_error_line(err: str) -> str:
    assert "Traceback" not in err and err.count("\n") == 1 and err.startswith("aapf-aircraft: "), err
    return err


@pytest.fixture
def root(tmp_path, monkeypatch):
    """A project root holding the shipped aircraft."""
    shutil.copytree(ROOT / "aircraft", tmp_path / "aircraft")
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    return tmp_path


@pytest.fixture
def cub(root, monkeypatch, capsys):
    """The J3Cub adopted as `cub` (the envelope's trims left out: declared by hand)."""
    import harness.airframes.envelope as envelope
    from harness.core.aircraft import Envelope

    monkeypatch.setattr(envelope, "find_envelope", lambda *a, **k: Envelope(
        min_level_mps=17.13, max_level_mps=46.03, cruise_mps=31.58, altitude_m=150.0))
    assert main(["new", "cub", "--from", "jsbsim:J3Cub"]) == 0
    capsys.readouterr()
    monkeypatch.undo()
    monkeypatch.setenv("AAPF_ROOT", str(root))
    return root / "aircraft" / "cub"


@pytest.mark.parametrize("raised, needle", [
    (ValueError("b_v must be positive and finite, got -0.0021"),
     "tune cub failed: airspeed: the identified plant's b_v must be positive and finite, got -0.0021 (the "
     "throttle's measured effect has the wrong sign or none); try another --airspeed"),
    (ValueError("a_phi2 must be positive and finite, got nan"), "tune cub failed: roll: the identified plant's a_phi2"),
    (ZeroDivisionError("float division by zero"),
     "tune cub failed: the design of the inner loops stopped: ZeroDivisionError: float division by zero"),
])
def test_a_design_rule_that_raises_is_one_line_naming_the_loop(cub, monkeypatch, capsys, raised, needle):
    """The C130's case: its identified airspeed plant has a negative throttle gain, and the design
    rule's ValueError used to end `tune` in a traceback."""
    import harness.autopilot.inner_tune as inner_tune

    def raising(*args, **kwargs):
        raise raised

    monkeypatch.setattr(inner_tune, "tune", raising)
    assert main(["tune", "cub"]) == 1
    err = _one_error_line(capsys.readouterr().err)
    assert needle in err, err


def test_an_unforeseen_error_of_any_command_is_one_line_and_exit_1(cub, monkeypatch, capsys):
    import harness.airframes.envelope as envelope
    import harness.autopilot.identify as identify
    from harness.core.aircraft import Envelope

    def bad_envelope(*args, **kwargs):
        return Envelope(min_level_mps=20.0, max_level_mps=10.0, cruise_mps=15.0)  # pydantic refuses it

    def broken(*args, **kwargs):
        raise KeyError("propulsion/engine[3]/thrust-lbs")

    monkeypatch.setattr(envelope, "find_envelope", bad_envelope)
    assert main(["envelope", "cub", "--dry-run"]) == 1
    err = _one_error_line(capsys.readouterr().err)
    assert "validation error" not in err and "min_level_mps: must be below max_level_mps (10), got 20" in err, err
    monkeypatch.setattr(identify, "measure", broken)
    assert main(["measure", "cub"]) == 1
    err = _one_error_line(capsys.readouterr().err)
    assert "measure cub failed: KeyError: 'propulsion/engine[3]/thrust-lbs'" in err, err


def test_list_lines_are_bounded(root):
    """A declaration that does not load is listed with its error; a long one (c310's was 811
    characters) is cut, like a long description."""
    bad = root / "aircraft" / "wordy"
    shutil.copytree(root / "aircraft" / "zagi", bad)
    (bad / "zagi.xml").rename(bad / "wordy.xml")
    text = (bad / "aircraft.yaml").read_text(encoding="utf-8").replace("name: zagi", "name: wordy", 1)
    (bad / "aircraft.yaml").write_text(text.replace("trim:", "trim_typo: {" + ", ".join(
        f"k{i}: {i}" for i in range(200)) + "}\ntrim:", 1), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "harness.cli.aircraft", "list"], capture_output=True, text=True,
                          timeout=120, env={**os.environ, "AAPF_ROOT": str(root)})
    assert proc.returncode == 0 and "Traceback" not in proc.stderr
    lines = proc.stdout.splitlines()
    assert any(line.startswith("wordy") and "bad declaration" in line for line in lines), proc.stdout
    assert max(len(line) for line in lines) <= LINE_CHARS


def test_new_disables_the_models_own_outputs_and_says_so(root, monkeypatch, capsys, tmp_path):
    """The c172x writes JSBout172B.csv from its own <output>: the adopted copy has it as a
    comment, so a flight of the copy writes no file into the working directory."""
    import xml.etree.ElementTree as ET

    import harness.airframes.envelope as envelope
    from harness.core.aircraft import Envelope

    monkeypatch.setattr(envelope, "find_envelope", lambda *a, **k: Envelope(
        min_level_mps=25.0, max_level_mps=55.0, cruise_mps=40.0, altitude_m=150.0))
    assert main(["new", "c172", "--from", "jsbsim:c172x"]) == 0
    out = capsys.readouterr().out
    assert 'outputs  the model\'s own <output name="JSBout172B.csv" type="CSV" rate="10"> disabled' in out, out
    model = root / "aircraft" / "c172" / "c172.xml"
    assert [el for el in ET.parse(model).getroot() if el.tag == "output"] == []
    assert "disabled by aapf-aircraft new" in model.read_text(encoding="utf-8")
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    from harness.backends.base import InitialConditions, Limits
    from harness.backends.jsbsim import JSBSimBackend

    backend = JSBSimBackend(aircraft="c172", root_dir=root)
    backend.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, 40.0), Limits(0.5, 0.26, 30.0, 50.0))
    backend.step_many(120)
    assert list(work.iterdir()) == []
