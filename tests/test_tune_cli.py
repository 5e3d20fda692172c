"""``aapf-aircraft tune``: bad input, an aircraft with its own autopilot, and the table and the
``autopilot.settings`` block it writes."""

from __future__ import annotations

import math

from harness.autopilot import inner_identify as ii, loop_design as ld
from harness.autopilot.inner_tune import LoopResult, StepCheck, Tuning
from harness.cli import aircraft as cli, aircraft_tune as ct


def test_bad_name_and_own_autopilot_are_one_line_errors(capsys):
    assert cli.main(["tune", "nosuch"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "NAME: no such aircraft" in err[0]
    assert cli.main(["tune", "zagi"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "zagi flies its own autopilot" in err[0] and "generic_autopilot.xml" in err[0]


def _tuning() -> Tuning:
    act = ii.Actuator(0.3, 0.0)
    plants = ii.Plants(30.0, 300.0, 540.0, 1 / 120, act, act, None, ii.RollPlant(5.0, 40.0, 0.999),
                       ii.PitchPlant(3.0, 20.0, -30.0, 0.998), None, None)
    m = ld.Margins(3.0, 60.0, 12.5, 20.0)
    bad = ld.Margins(9.0, 20.0, 3.0, 12.0)
    loops = (LoopResult("roll", {"aapf/roll-kp": 0.5}, "omega_n 4 rad/s, zeta 0.90", m, True),
             LoopResult("pitch", {"aapf/pitch-kp": 1.0}, "omega_n 6 rad/s, zeta 0.70", bad, False))
    steps = (StepCheck("heading", 10.0, 2.5, 0.01, True, airspeed_mps=30.0),
             StepCheck("pitch", 3.0, math.nan, 0.0, False))
    return Tuning(plants, loops, steps, {"aapf/roll-kp": 0.5, "aapf/pitch-kp": 1.0}, ("pitch: margins not met",))


def test_the_table_says_each_loops_margins_and_verdict():
    text = ct.margins_table("cub", _tuning())
    assert "| roll | roll-kp 0.5 | omega_n 4 rad/s, zeta 0.90 | 3 | 60 | 12.5 | met |" in text
    assert "| pitch | pitch-kp 1 | omega_n 6 rad/s, zeta 0.70 | 9 | 20 | 3.0 | NOT MET |" in text
    assert "| heading | 10 deg | 2.50 | 1% | - | 30 | ok |" in text
    assert "| pitch | 3 deg | - | 0% | - | - | FAILED |" in text


def test_the_settings_block_keeps_what_it_did_not_tune():
    block = ct.settings_block("cub", {"aapf/roll-kp": 0.5}, {"aapf/roll-guard-gain": 1.5}, 30.0, 300.0)
    lines = block.splitlines()
    assert lines[0] == "  settings:"
    assert "    aapf/roll-kp: 0.5" in lines and "    aapf/roll-guard-gain: 1.5" in lines
    assert lines.index("    # kept") < lines.index("    aapf/roll-guard-gain: 1.5")
    assert all(ln.startswith("    ") for ln in lines[1:])



def test_a_tune_failed_at_every_speed_is_one_line():
    from harness.cli.aircraft_tune import _failures

    same = ["at 30 m/s: airspeed: fit 87 %", "at 40 m/s: airspeed: fit 87 %"]
    assert _failures([30.0, 40.0], same) == "airspeed: fit 87 % (at 30, 40 m/s)"
    differ = ["at 30 m/s: airspeed: fit 87 %", "at 40 m/s: pitch: never settled"]
    assert _failures([30.0, 40.0], differ) == "at 30 m/s: airspeed: fit 87 %; at 40 m/s: pitch: never settled"
    assert _failures([30.0], same[:1]) == "airspeed: fit 87 %"
