"""A scenario's speeds against the flown aircraft's envelope (harness/config/speeds.py): the
shipped scenarios are not refused on the shipped aircraft, a speed outside is refused in one
line naming the field, the value and the envelope, and ``speeds: adapt`` flies the scenario at
another aircraft's speeds by its rule (checked against the numbers worked out by hand),
leaving explicit values as set. And a new aircraft needs no bounds: the document's ``expect``
is its own aircraft's."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from harness.config import ScenarioError, apply_overrides, load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
LATERAL = ROOT / "scenarios" / "lateral.yaml"
FAST = "envelope: {min_level_mps: 17.13, max_level_mps: 46.03, cruise_mps: 31.58, altitude_m: 150}\n"


@pytest.fixture
def fast_root(tmp_path, monkeypatch):
    """A project root with the shipped aircraft and ``fast``: the Zagi's files declaring the
    J3Cub's envelope (17.13-46.03 m/s, cruise 31.58), so only the declaration differs."""
    for name in ("zagi", "ultrastick25e"):
        shutil.copytree(ROOT / "aircraft" / name, tmp_path / "aircraft" / name)
    fast = tmp_path / "aircraft" / "fast"
    shutil.copytree(ROOT / "aircraft" / "zagi", fast)
    (fast / "zagi.xml").rename(fast / "fast.xml")
    text = (fast / "aircraft.yaml").read_text(encoding="utf-8").replace("name: zagi", "name: fast", 1)
    text = text[: text.index("envelope:")] + FAST
    (fast / "aircraft.yaml").write_text(text, encoding="utf-8")
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    return tmp_path


@pytest.mark.parametrize("aircraft", ["zagi", "ultrastick25e"])
def test_no_shipped_scenario_is_refused_on_a_shipped_aircraft(aircraft):
    for path in SCENARIOS:
        load_scenario(path, {"aircraft": aircraft})


def test_a_limit_outside_the_zagis_envelope_is_refused_naming_it():
    with pytest.raises(ScenarioError) as err:
        load_scenario(LATERAL, {"limits.airspeed_min_mps": 9.0})
    text = str(err.value)
    assert text.startswith("limits.airspeed_min_mps: outside the level-flight envelope of zagi "
                           "(9.22-24.03 m/s at 150 m")
    assert "speeds: adapt" in text and text.endswith("got 9.0") and "\n" not in text
    assert load_scenario(LATERAL, {"limits.airspeed_min_mps": 9.3}).limits.airspeed_min_mps == 9.3  # inside


def test_a_point_mass_is_not_held_to_the_jsbsim_models_envelope():
    s = load_scenario(LATERAL, {"backend.type": "point_mass", "limits.airspeed_min_mps": 5.0})
    assert s.limits.airspeed_min_mps == 5.0


def test_the_scenario_on_another_envelope_is_refused_in_one_line(fast_root):
    with pytest.raises(ScenarioError, match=r"^leader\.speed\.initial_mps: outside the level-flight envelope of "
                                            r"fast \(17\.13-46\.03 m/s at 150 m, aircraft/fast/aircraft\.yaml\)"):
        load_scenario(LATERAL, {"aircraft": "fast"})


def test_speeds_adapt_scales_to_the_cruise_and_clamps_into_the_envelope(fast_root):
    """By hand: k = cruise / the point's final speed = 31.58 / 15 = 2.105333; lateral.yaml's point
    goes 10 -> 15 m/s, the UAV starts at 15, the limits are 10-20, the stall 7: x k gives
    21.053, 31.58, 31.58, 21.053-42.107, 14.737, all inside 17.13-46.03 (none clamped)."""
    notes: list[str] = []
    s = load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt"}, notes)
    assert (s.leader.speed.initial_mps, s.leader.speed.final_mps, s.uav.airspeed_mps) == (21.053, 31.58, 31.58)
    assert (s.limits.airspeed_min_mps, s.limits.airspeed_max_mps) == (21.053, 42.107)
    assert s.divergence.stall_airspeed_mps == 14.737
    head = "speeds: adapt: to the envelope of fast (17.13-46.03 m/s), every speed x 2.105"
    assert any(n.startswith(head) for n in notes)
    # clamped: a point from 5 m/s and limits 10-40: 5 x k = 10.53 and 40 x k = 84.2 leave the
    # envelope, so they are its ends, 17.13 and 46.03; 10 x k = 21.053 stays
    raw = {"aircraft": "fast", "speeds": "adapt", "leader": {"speed": {"initial_mps": 5, "final_mps": 15, "ramp_s": 2}},
           "limits": {"airspeed_min_mps": 10, "airspeed_max_mps": 40}}
    s = scenario_from_dict(apply_overrides(raw, []))
    assert (s.leader.speed.initial_mps, s.limits.airspeed_min_mps, s.limits.airspeed_max_mps) == (17.13, 21.053, 46.03)


def test_explicit_values_win_and_are_still_checked(fast_root):
    s = load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt", "uav.airspeed_mps": 25.0})
    assert s.uav.airspeed_mps == 25.0 and s.leader.speed.final_mps == 31.58
    with pytest.raises(ScenarioError, match=r"^limits\.airspeed_min_mps: outside the level-flight envelope of fast.*"
                                            r"speeds: adapt leaves the speeds set explicitly as they are, got 12\.0$"):
        load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt", "limits.airspeed_min_mps": 12.0})


def test_adapt_changes_nothing_inside_the_envelope_and_is_idempotent(fast_root):
    plain, adapted = load_scenario(LATERAL), load_scenario(LATERAL, {"speeds": "adapt"})
    assert adapted.speeds == "adapt" and plain.speeds == "check" and "speeds" not in plain.canonical_dict()
    for part in ("leader", "uav", "limits", "divergence"):
        assert getattr(adapted, part) == getattr(plain, part)
    once = load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt"})
    again = scenario_from_dict(apply_overrides(once.canonical_dict(), []))
    assert again.hash() == once.hash()


def test_a_formation_is_held_to_each_followers_aircraft(fast_root):
    """The scenario's aircraft is the Zagi (the default), but one follower flies ``fast``: the
    point's 15 m/s is outside fast's envelope; with only Zagi followers it flies."""
    raw = {"followers": [{"aircraft": "zagi"}, {"aircraft": "fast", "slot": {"cross_m": 20}}]}
    with pytest.raises(ScenarioError, match=r"^leader\.speed\.initial_mps: outside the level-flight envelope of fast"):
        scenario_from_dict(apply_overrides(raw, []))
    scenario_from_dict(apply_overrides({"followers": [{"aircraft": "zagi"}]}, []))


def test_another_aircraft_flies_without_the_documents_bounds(fast_root):
    notes: list[str] = []
    s = load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt"}, notes)
    assert s.expect == {} and s.expectations == {}
    assert "aircraft: zagi -> fast: the expect bounds are zagi's and expect_for names none for fast" in notes[0]
    us = load_scenario(LATERAL, {"aircraft": "ultrastick25e"})  # listed in expect_for: its own bounds
    assert us.expectations == us.expect_for["ultrastick25e"] and us.expect
    asked = load_scenario(LATERAL, {"aircraft": "fast", "speeds": "adapt", "expect.rms_error_y_m.max": 3.0})
    assert asked.expectations["rms_error_y_m"].max == 3.0


def test_aapf_run_refuses_with_exit_2_and_no_traceback(fast_root):
    proc = subprocess.run([sys.executable, "-m", "harness.cli.run", str(LATERAL), "--set", "aircraft=fast",
                           "--out", str(fast_root / "out")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.strip().count("\n") == 0 and "envelope of fast" in proc.stderr


def test_speeds_adapt_without_an_envelope_is_refused_in_one_line(fast_root):
    """Nothing to adapt to: refused by the scenario's validation (exit 2), where it used to fly
    the document's 15 m/s and fail the trim at 0 s (exit 1)."""
    text = (fast_root / "aircraft" / "fast" / "aircraft.yaml").read_text(encoding="utf-8")
    (fast_root / "aircraft" / "fast" / "aircraft.yaml").write_text(text.replace(FAST, ""), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "harness.cli.run", str(LATERAL), "--set", "aircraft=fast",
                           "--set", "speeds=adapt", "--out", str(fast_root / "out")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and proc.stderr.strip().count("\n") == 0
    assert "speeds: aircraft fast declares no envelope to adapt to" in proc.stderr, proc.stderr
    assert not (fast_root / "out").exists()


def test_adapted_speeds_lie_inside_the_envelope_whatever_the_document_says(fast_root):
    """Property: for any speeds, ``speeds: adapt`` on ``fast`` gives a scenario whose speeds all
    lie inside 17.13-46.03 m/s with the limits still ordered around the UAV's, or a one-line
    refusal (limits that the clamp makes equal, a UAV outside its limits); never a traceback.
    Opposite data: the same documents with ``speeds: check`` are refused unless already inside."""
    from hypothesis import given, settings, strategies as st

    speed = st.floats(0.5, 99.0, allow_nan=False)

    @settings(max_examples=60, deadline=None)
    @given(speed, speed, speed, speed, speed)
    def check(v0, v1, uav, lo, hi):
        lo, hi = sorted((lo, hi))
        raw = {"aircraft": "fast", "leader": {"speed": {"initial_mps": v0, "final_mps": v1, "ramp_s": 2}},
               "uav": {"airspeed_mps": uav}, "limits": {"airspeed_min_mps": lo, "airspeed_max_mps": hi}}
        inside = all(17.13 <= v <= 46.03 for v in (v0, v1, uav, lo, hi))
        for mode in ("adapt", "check"):
            try:
                s = scenario_from_dict(apply_overrides({**raw, "speeds": mode}, []))
            except ScenarioError as err:
                assert "\n" not in str(err)
                assert mode == "adapt" or not inside or "limits" in str(err) or "uav" in str(err)
                continue
            got = (s.leader.speed.initial_mps, s.leader.speed.final_mps, s.uav.airspeed_mps,
                   s.limits.airspeed_min_mps, s.limits.airspeed_max_mps)
            assert all(17.13 <= v <= 46.03 for v in got), got
            assert s.limits.airspeed_min_mps <= s.uav.airspeed_mps <= s.limits.airspeed_max_mps
            assert mode == "adapt" or inside

    check()


def test_measure_flies_the_papers_speeds_or_the_same_adapted_to_the_envelope(fast_root, capsys):
    """``aapf-aircraft measure``'s trim and airspeed range: the paper's 15 m/s in 10-20 m/s on the
    shipped aircraft (their envelopes hold them), and on ``fast`` the same x 31.58 / 15 (by hand:
    31.58, 21.053, 42.107 m/s) by speeds: adapt's rule."""
    from harness.autopilot.identify import measured_speeds
    from harness.cli import aircraft as cli
    from harness.core.aircraft import load_aircraft

    assert measured_speeds(load_aircraft("zagi").envelope) == (15.0, 10.0, 20.0)
    assert measured_speeds(load_aircraft("ultrastick25e").envelope) == (15.0, 10.0, 20.0)
    assert measured_speeds(None) == (15.0, 10.0, 20.0)
    assert measured_speeds(load_aircraft("fast").envelope) == (31.58, 21.053, 42.107)
    assert cli.main(["measure", "fast", "--airspeed", "15", "--dry-run"]) == 2
    assert cli.main(["measure", "zagi", "--airspeed", "25", "--dry-run"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["aapf-aircraft: error: --airspeed: must be within fast's adapted 21.053-42.107 m/s, got 15",
                   "aapf-aircraft: error: --airspeed: must be within the paper's 10-20 m/s, got 25"]
