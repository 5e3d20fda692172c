"""The outer loop and the route scaled to the flown aircraft (harness/config/outer_scaling.py,
docs/outer_loop_scaling.md): the time scale and the gains' rescaling against hand-derived values,
the identities they keep (the linear PID's closed-loop damping, a turn's bank), the shipped
aircraft flying every shipped scenario with exactly the gains written, and an explicit gain kept."""

from __future__ import annotations

import copy
import math
import shutil
from pathlib import Path

import pytest
import yaml
from hypothesis import given, strategies as st

from harness.config import outer_scaling as osc
from harness.config.loading import apply_overrides, load_scenario
from harness.controllers.registry import controller_spec

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(p for p in (ROOT / "scenarios").glob("*.yaml") if not p.name.startswith("formation"))


def test_the_time_scale_is_the_heading_hold_over_the_zagis_and_never_below_one():
    assert osc.REFERENCE_HEADING_TAU_S == 1.2  # the Zagi autopilot's own aapf/heading-tau-s
    assert osc.time_scale(1.2) == 1.0 and osc.time_scale(0.8) == 1.0
    assert osc.time_scale(2.4) == 2.0 and osc.time_scale(3.0) == pytest.approx(2.5)


def test_a_gain_scales_with_the_power_of_seconds_in_its_unit():
    assert osc.scaled_gain(2.0, -1, 2.0) == 1.0  # kp [1/s]
    assert osc.scaled_gain(0.5, -2, 2.0) == 0.125  # ki [1/s^2]
    assert osc.scaled_gain(0.3, 1, 2.0) == 0.6  # epsilon [s]
    assert osc.scaled_gain(4.0, 0, 2.0) == 4.0  # kd [-]
    assert osc.scaled_gain(0.123456789, -1, 1.0) == 0.123456789  # s = 1: the value itself, not rounded


def test_each_controllers_declared_powers_are_those_of_its_units():
    assert dict(controller_spec("linear_pid").time_powers) == {
        "kp_x": -1, "kp_y": -1, "kp_z": -1, "ki_x": -2, "ki_y": -2, "ki_z": -2}
    assert dict(controller_spec("aapf_pid").time_powers) == {
        "beta": -1, "gamma": -1, "epsilon": 1, "delta_ix1": -1, "delta_ix2": -2, "delta_iy": -2, "delta_iz": -2,
        "delta_dx1": 1}


@given(kp=st.floats(0.1, 6), ki=st.floats(0.01, 3), kd=st.floats(0.0, 20), s=st.floats(1.0, 10.0))
def test_the_linear_pids_axis_keeps_its_damping_and_slows_by_s(kp, ki, kd, s):
    # each axis closes (1 + kd) e'' + kp e' + ki e = 0 (baselines/linear_pid.py)
    kp2, ki2 = kp * s ** -1, ki * s ** -2
    assert math.sqrt(ki2 / (1 + kd)) == pytest.approx(math.sqrt(ki / (1 + kd)) / s, rel=1e-9)
    assert kp2 / (2 * math.sqrt(ki2 * (1 + kd))) == pytest.approx(kp / (2 * math.sqrt(ki * (1 + kd))), rel=1e-9)


@pytest.mark.parametrize("aircraft, tau", [("zagi", 1.2), ("ultrastick25e", 0.8)])
def test_the_shipped_aircraft_fly_every_shipped_scenario_with_the_gains_written(aircraft, tau):
    assert osc.heading_tau_s(aircraft, {}) == tau
    for path in SHIPPED:
        doc = yaml.safe_load(path.read_text())
        doc["aircraft"] = aircraft
        before, notes = copy.deepcopy(doc), []
        osc.scale_controller(doc, [], notes)
        assert doc == before and notes == [], path.name


@pytest.fixture
def slow_zagi(tmp_path, monkeypatch):
    """A copy of the project's aircraft with ``slowzagi``: the Zagi declaring a 2.4 s heading hold."""
    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    folder = root / "aircraft" / "slowzagi"
    shutil.copytree(root / "aircraft" / "zagi", folder)
    (folder / "zagi.xml").rename(folder / "slowzagi.xml")
    decl = yaml.safe_load((folder / "aircraft.yaml").read_text())
    decl["name"] = "slowzagi"
    decl["autopilot"].setdefault("settings", {})["aapf/heading-tau-s"] = 2.4
    (folder / "aircraft.yaml").write_text(yaml.safe_dump(decl))
    monkeypatch.setenv("AAPF_ROOT", str(root))
    return "slowzagi"


def test_a_slower_heading_hold_slows_the_gains_and_keeps_what_was_set(slow_zagi):
    doc = {"aircraft": slow_zagi, "controller": {"type": "linear_pid", "kp_y": 3.0}}
    notes: list[str] = []
    osc.scale_controller(doc, [("controller", "kp_y")], notes)
    c = doc["controller"]
    assert c["kp_y"] == 3.0  # set explicitly: kept
    assert c["kp_x"] == 1.0 and c["kp_z"] == 1.0 and c["ki_x"] == c["ki_y"] == c["ki_z"] == 0.125
    assert "kd_x" not in c and "i_max_y_mps" not in c  # dimensionless, and a bound on the wind's crab
    assert "2.4 s, x 2" in notes[0]
    aapf = {"aircraft": slow_zagi}  # no controller: the default, the paper's law
    osc.scale_controller(aapf, [], [])
    assert aapf["controller"] == {"beta": 5.0, "gamma": 0.5, "epsilon": 0.6}  # deltas 0 stay 0
    tuned = {"aircraft": slow_zagi, "autopilot": {"tuning": {"aapf/heading-tau-s": 1.2}}, "controller": {}}
    osc.scale_controller(tuned, [], [])
    assert tuned["controller"] == {}  # the scenario's own heading hold is the Zagi's
    point_mass = {"aircraft": slow_zagi, "backend": {"type": "point_mass"}, "controller": {}}
    osc.scale_controller(point_mass, [], [])
    assert point_mass["controller"] == {}


def test_the_rule_reaches_a_loaded_scenario(slow_zagi):
    doc = yaml.safe_load((ROOT / "scenarios" / "lateral.yaml").read_text())
    notes: list[str] = []
    data = apply_overrides(doc, [("aircraft", slow_zagi), ("controller.type", "linear_pid")], notes)
    assert data["controller"]["kp_y"] == 1.0 and any(n.startswith("outer loop:") for n in notes)
    flown = load_scenario(ROOT / "scenarios" / "lateral.yaml", [("aircraft", slow_zagi)])
    assert flown.controller.gamma == 0.5 and flown.controller.epsilon == 0.6


def test_the_routes_turns_keep_their_bank_at_k_times_the_speed():
    doc = {"leader": {"segments": [
        {"type": "straight", "duration_s": 10}, {"type": "turn", "duration_s": 60, "course_rate_deg_s": 6},
        {"type": "orbit", "radius_m": 150, "turns": 2}, {"type": "turn", "duration_s": 5, "radius_m": 80},
        {"type": "orbit", "radius_m": 150, "turns": 1, "centre_north_m": 0, "centre_east_m": 150}]}}
    notes: list[str] = []
    osc.scale_route(doc, 2.0, [("leader", "segments", "3", "radius_m")], notes)
    seg = doc["leader"]["segments"]
    assert seg[1]["course_rate_deg_s"] == 3.0 and seg[2]["radius_m"] == 600.0
    assert seg[3]["radius_m"] == 80 and seg[4]["radius_m"] == 150  # set explicitly; a given centre
    assert seg[1]["duration_s"] == 60 and len(notes) == 1
    g, v, k = 9.80665, 15.0, 2.0
    assert math.atan(k * v * math.radians(3.0) / g) == pytest.approx(math.atan(v * math.radians(6.0) / g))
    assert math.atan((k * v) ** 2 / (g * 600.0)) == pytest.approx(math.atan(v ** 2 / (g * 150.0)))
    same = copy.deepcopy(doc)
    osc.scale_route(doc, 1.0, [], [])
    assert doc == same


def _with_outer_loop(name: str, time_scale: float, heading_tau_s: float) -> None:
    from harness.core.aircraft import project_root, replace_section

    replace_section(name, "outer_loop", f"outer_loop:\n  time_scale: {time_scale}\n  heading_tau_s: {heading_tau_s}\n")
    assert yaml.safe_load((project_root() / "aircraft" / name / "aircraft.yaml").read_text())["outer_loop"]


def test_a_measured_time_scale_is_flown_only_for_the_heading_hold_it_was_measured_with(slow_zagi):
    _with_outer_loop(slow_zagi, 1.6, 2.4)
    assert osc.flown_time_scale(slow_zagi, 2.4) == (1.6, True)
    assert osc.flown_time_scale(slow_zagi, 3.0) == (2.5, False)  # another heading hold: tau / 1.2 s
    doc, notes = {"aircraft": slow_zagi, "controller": {"type": "linear_pid"}}, []
    osc.scale_controller(doc, [], notes)
    assert doc["controller"]["kp_y"] == 1.25 and doc["controller"]["ki_y"] == pytest.approx(0.5 / 1.6 ** 2, rel=1e-5)
    assert "measured on the model" in notes[0] and "would be x 2" in notes[0]
    tuned = {"aircraft": slow_zagi, "autopilot": {"tuning": {"aapf/heading-tau-s": 3.6}},
             "controller": {"type": "linear_pid"}}
    osc.scale_controller(tuned, [], [])
    assert tuned["controller"]["kp_y"] == pytest.approx(2.0 / 3.0, rel=1e-5)  # the scenario's heading hold: rule 1


def test_a_measured_time_scale_below_one_is_refused_naming_the_field(slow_zagi):
    from harness.core.aircraft import AircraftError

    with pytest.raises(AircraftError, match="time_scale"):
        _with_outer_loop(slow_zagi, 0.5, 2.4)


def test_the_measured_lateral_damping_is_flown_by_the_linear_pid_only(slow_zagi):
    from harness.autopilot import outer_tune as ot

    chosen, rungs = ot.Rung(1.6, "tracking", 3.0), [ot.Rung(2.0, "tracking", 4.0), ot.Rung(1.6, "tracking", 3.0)]
    damped = ot.Rung(1.28, "tracking", 2.0)
    from harness.core.aircraft import load_aircraft, replace_section

    replace_section(slow_zagi, "outer_loop", ot.outer_loop_block(chosen, rungs, 2.4, (2.0, damped, [(2.0, [damped])])))
    assert load_aircraft(slow_zagi).outer_loop.linear_pid.kd_y == 2.0
    assert osc.linear_pid_damping(slow_zagi, 2.4) == (2.0, 1.28)
    assert osc.linear_pid_damping(slow_zagi, 3.0) is None  # another heading hold
    doc, notes = {"aircraft": slow_zagi, "controller": {"type": "linear_pid"}}, []
    osc.scale_controller(doc, [], notes)
    c = doc["controller"]
    assert c["kd_y"] == 2.0 and c["kp_y"] == pytest.approx(2.0 / 1.28, rel=1e-5) and "kd_y 1 -> 2" in notes[0]
    assert c["kp_x"] == c["kp_z"] == 1.25 and c["ki_z"] == pytest.approx(0.5 / 1.6 ** 2, rel=1e-5)  # time_scale
    for setting in ([("controller", "kd_y")], []):  # set, or written other than the default: kept, at time_scale
        kept = {"aircraft": slow_zagi, "controller": {"type": "linear_pid", "kd_y": 0.5}}
        osc.scale_controller(kept, setting, [])
        assert kept["controller"]["kd_y"] == 0.5 and kept["controller"]["kp_y"] == pytest.approx(2.0 / 1.6, rel=1e-5)
    aapf = {"aircraft": slow_zagi}  # the paper's law flies the time scale measured at kd_y 1
    osc.scale_controller(aapf, [], [])
    assert aapf["controller"]["beta"] == pytest.approx(10.0 / 1.6, rel=1e-5) and "kd_y" not in aapf["controller"]


def test_the_measured_speed_feedback_is_flown_by_the_linear_pid_unless_set(slow_zagi):
    from harness.autopilot import outer_tune as ot
    from harness.core.aircraft import replace_section

    chosen = ot.Rung(1.6, "tracking", 3.0)
    speed = (6.25, [(4.0, ot.Rung(1.6, "tracking", 8.4)), (6.25, ot.Rung(1.6, "tracking", 5.5))])
    replace_section(slow_zagi, "outer_loop", ot.outer_loop_block(chosen, [chosen], 2.4, (1.0, chosen, []), None, speed))
    assert osc.linear_pid_speed_feedback(slow_zagi, 2.4) == 6.25
    assert osc.linear_pid_speed_feedback(slow_zagi, 3.0) is None  # another heading hold
    doc, notes = {"aircraft": slow_zagi, "controller": {"type": "linear_pid"}}, []
    osc.scale_controller(doc, [], notes)
    assert doc["controller"]["kd_x"] == 6.25 and doc["controller"]["kd_y"] == 1.0
    assert any("kd_x 4 -> 6.25" in n for n in notes) and not any("kd_y 1 -> 1" in n for n in notes)
    kept = {"aircraft": slow_zagi, "controller": {"type": "linear_pid", "kd_x": 3.0}}
    osc.scale_controller(kept, [("controller", "kd_x")], [])
    assert kept["controller"]["kd_x"] == 3.0
    aapf = {"aircraft": slow_zagi}
    osc.scale_controller(aapf, [], [])
    assert "kd_x" not in aapf["controller"]
    # the default kd_x kept: nothing written for it
    same = (4.0, [(4.0, ot.Rung(1.6, "tracking", 8.4)), (5.0, ot.Rung(1.6, "tracking", 8.3))])
    assert "kd_x" not in ot.outer_loop_block(chosen, [chosen], 2.4, (1.0, chosen, []), None, same)
