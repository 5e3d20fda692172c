"""A stock constant-speed light aircraft adopted, tuned and checked with no hand edit: the jsbsim
package's pa28 (a 180 hp Piper PA-28, a governed two-blade propeller) in a temporary copy of the
project root (``AAPF_ROOT``). Without its propeller lever it flew at the coarse stop (1600 rpm,
106 hp: level only from 36.5 to 52.1 m/s) and ``tune`` failed its airspeed loop; with the blade
``new`` measures, and the airspeed PI designed through the engine lag, the three commands pass and
every verifying step settles in seconds."""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from harness.cli.aircraft import main as aircraft

ROOT = Path(__file__).resolve().parents[1]


def _step(out: str, name: str) -> tuple[float, float, str]:
    steps = out.split("| step (closed loop, JSBSim) |", 1)[1]
    row = next(ln for ln in steps.splitlines() if ln.startswith(f"| {name} |"))
    cells = [c.strip() for c in row.split("|")]
    return float(cells[3]), float(cells[4].rstrip("%")) / 100.0, cells[7]


def test_the_pa28_is_adopted_with_its_levers_tuned_and_checked(tmp_path, monkeypatch, capsys):
    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    monkeypatch.setenv("AAPF_ROOT", str(root))

    assert aircraft(["new", "pa28", "--from", "jsbsim:pa28"]) == 0
    out = capsys.readouterr().out
    assert "propeller blade held at" in out, out
    decl = yaml.safe_load((root / "aircraft" / "pa28" / "aircraft.yaml").read_text())
    levers = decl["propulsion"]["levers"]
    # the blade the model's governor holds at 2700 rpm, full throttle, 50 m/s: between its stops
    assert levers["mixture"] == 1 and 11.0 < levers["propeller_blade_deg"] < 20.0 and "gear_up" not in levers
    env = decl["envelope"]
    assert env["min_level_mps"] < 35.0 and env["max_level_mps"] > 57.0, env  # the coarse stop's: 36.5-52.1

    assert aircraft(["tune", "pa28"]) == 0
    out = capsys.readouterr().out
    assert "wrote autopilot.settings" in out, out
    settle, over, ok = _step(out, "airspeed")
    assert ok == "ok" and settle < 15.0 and over < 0.15, out  # at the coarse stop: 68 s, 20 %
    settle, over, ok = _step(out, "pitch")
    assert ok == "ok" and settle < 20.0, out
    tuned = yaml.safe_load((root / "aircraft" / "pa28" / "aircraft.yaml").read_text())["autopilot"]["settings"]
    assert tuned["aapf/airspeed-kp"] > 0.05  # the PI, not an integrator alone (kp 0, ki 0.0012 before)

    assert aircraft(["check", "pa28"]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok, throttle") == 3 and out.splitlines()[-1].startswith("pa28: flyable"), out
