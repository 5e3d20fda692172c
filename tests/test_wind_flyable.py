"""The ``wind:`` models' flyability check (harness/config/flyable.py), beside the gusts': a wind
the airspeed range or the pitch limit cannot fly against is refused in one line naming the
entry's field and its value, and the same wind the aircraft can hold is accepted.

Oracles by hand: the point at 15 m/s, airspeeds 10-20 m/s, pitch 15 deg (the defaults). A
headwind w needs 15 + w, a tailwind 15 - w, a crosswind sqrt(15^2 + w^2); a vertical wind w
needs a climb of asin(|w| / 20).
"""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, settings, strategies as st

from harness.config import ScenarioError, scenario_from_dict


def _refused(data: dict) -> str:
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(data)
    text = str(info.value)
    assert "\n" not in text
    return text


@pytest.mark.parametrize("entry, message", [
    ({"type": "steady", "speed_mps": 6, "from_deg": 0},  # from the north, the point flies north
     "wind.0.speed_mps: needs an airspeed of 21.0 m/s from 0 s to hold the point's 15 m/s (course 0 deg), "
     "outside 10-20 m/s, got 6.0"),
    ({"type": "steady", "speed_mps": 6, "from_deg": 180},
     "wind.0.speed_mps: needs an airspeed of 9.0 m/s from 0 s"),
    ({"type": "steady", "speed_mps": 0, "down_mps": 6},
     "wind.0.down_mps: 6 m/s down from 0 s needs a 17.5 deg climb at 20 m/s, beyond limits.pitch_deg 15, got 6.0"),
    ({"type": "steady", "speed_mps": 0, "down_mps": -6},
     "wind.0.down_mps: 6 m/s up from 0 s needs a 17.5 deg descent"),
    ({"type": "step", "speed_mps": 6, "from_deg": 0, "start_s": 30},
     "wind.0.speed_mps: needs an airspeed of 21.0 m/s from 30 s"),
    ({"type": "step", "speed_mps": 2, "down_mps": 8, "start_s": 30, "end_s": 60},
     "wind.0.down_mps: 8 m/s down from 30 s needs a 23.6 deg climb"),
    # 5 m/s at 100 m is 5 (150/100)^(1/7) = 5.30 m/s at the point's 150 m
    ({"type": "shear", "speed_mps": 5, "height_m": 100, "from_deg": 0},
     "wind.0.speed_mps: needs an airspeed of 20.3 m/s from 0 s"),
    ({"type": "one_minus_cosine", "direction": "headwind", "amplitude_mps": 6, "start_s": 20},
     "wind.0.amplitude_mps: needs an airspeed of 21.0 m/s from 20 s"),
])
def test_a_wind_beyond_the_aircraft_is_refused_naming_the_entry(entry, message):
    assert _refused({"wind": [entry]}).startswith(message)


@pytest.mark.parametrize("entry", [
    {"type": "steady", "speed_mps": 4, "from_deg": 0},  # 19 m/s
    {"type": "steady", "speed_mps": 4, "from_deg": 180},  # 11 m/s
    {"type": "steady", "speed_mps": 6, "from_deg": 270},  # across: 16.2 m/s
    {"type": "steady", "speed_mps": 0, "down_mps": 5},  # a 14.5 deg climb
    {"type": "step", "speed_mps": 6, "from_deg": 0, "start_s": 30, "end_s": 40},  # after a tailwind gust: 18 m/s
    {"type": "shear", "speed_mps": 5, "height_m": 150, "from_deg": 0},  # 5 m/s at the point's height: 20 m/s
    {"type": "one_minus_cosine", "direction": "headwind", "amplitude_mps": 4, "start_s": 20, "reverse_s": 30},
])
def test_the_same_models_within_the_aircraft_are_accepted(entry):
    gusts = [{"direction": "tailwind", "amplitude_mps": 3, "start_s": 20}] if entry["type"] == "step" else []
    assert len(scenario_from_dict({"wind": [entry], "gusts": gusts}).wind) == 1


def test_the_models_and_the_gusts_are_summed_as_they_blow():
    """A 6 m/s headwind step alone needs 21 m/s; after a 3 m/s tailwind gust, 18 m/s. Two
    steady 3 m/s headwinds need 21 m/s together, the larger named; each alone is flown."""
    step = {"type": "step", "speed_mps": 6, "from_deg": 0, "start_s": 30}
    gust = {"direction": "tailwind", "amplitude_mps": 3, "start_s": 20}
    assert scenario_from_dict({"wind": [step], "gusts": [gust]}).wind
    assert _refused({"wind": [step], "gusts": [dict(gust, start_s=40)]}).startswith(
        "wind.0.speed_mps: needs an airspeed of 21.0 m/s from 30 s")
    one = {"type": "steady", "speed_mps": 3, "from_deg": 0}
    assert scenario_from_dict({"wind": [one]}).wind
    assert _refused({"wind": [one, dict(one, speed_mps=3.5)]}).startswith(
        "wind.1.speed_mps: needs an airspeed of 21.5 m/s")


def test_a_turn_meets_a_side_wind_head_on():
    """6 m/s from the west across a northbound straight needs 16.2 m/s; a full orbit flies
    west into it, 21 m/s: refused, naming the course; a 4 m/s one needs 19 m/s there."""
    orbit = {"segments": [{"type": "orbit", "radius_m": 150, "turns": 1}]}
    west = {"type": "steady", "speed_mps": 6, "from_deg": 270}
    assert scenario_from_dict({"wind": [west], "duration_s": 100}).wind
    assert _refused({"wind": [west], "leader": orbit, "duration_s": 100}).startswith(
        "wind.0.speed_mps: needs an airspeed of 21.0 m/s from 0 s to hold the point's 15 m/s (course 270 deg)")
    assert scenario_from_dict({"wind": [dict(west, speed_mps=4)], "leader": orbit, "duration_s": 100}).wind
    # an eighth of a turn right, north to north-east: the west wind never straight ahead or
    # behind, 11.6 m/s needed at the end; a quarter turn ends heading east with it behind: 9 m/s
    eighth = {"segments": [{"type": "turn", "radius_m": 150, "duration_s": 150 * math.pi / 4 / 15}]}
    assert scenario_from_dict({"wind": [west], "leader": eighth, "duration_s": 100}).wind
    quarter = {"segments": [{"type": "turn", "radius_m": 150, "duration_s": 150 * math.pi / 2 / 15}]}
    assert _refused({"wind": [west], "leader": quarter, "duration_s": 100}).startswith(
        "wind.0.speed_mps: needs an airspeed of 9.0 m/s from 0 s to hold the point's 15 m/s (course 90 deg)")


def test_a_shear_is_met_at_the_heights_the_point_flies():
    """5 m/s at 100 m: at 50 m, 4.53 m/s (19.5 m/s needed); climbing to 150 m, 5.30 m/s: the
    climb's end is refused, the descent's start too, the flight that stays low is not."""
    shear = {"type": "shear", "speed_mps": 5, "height_m": 100, "from_deg": 0}
    low = {"alt_m": 50}
    assert scenario_from_dict({"wind": [shear], "leader": low}).wind
    climb = {"alt_m": 50, "segments": [{"type": "climb", "duration_s": 50, "vertical_speed_mps": 2}]}
    assert _refused({"wind": [shear], "leader": climb, "duration_s": 100}).startswith(
        "wind.0.speed_mps: needs an airspeed of 20.3 m/s from 50 s")
    descent = {"alt_m": 150, "segments": [{"type": "climb", "duration_s": 50, "vertical_speed_mps": -2}]}
    assert _refused({"wind": [shear], "leader": descent, "duration_s": 100}).startswith(
        "wind.0.speed_mps: needs an airspeed of 20.3 m/s from 0 s")


@settings(max_examples=40, deadline=None)
@given(speed=st.floats(0, 12), from_deg=st.floats(-360, 360))
def test_an_orbit_in_a_steady_wind_is_flown_iff_head_and_tail_winds_are(speed, from_deg):
    """Over a full circle the point flies into and with the wind: 15 + w <= 20 and 15 - w >= 10."""
    assume(abs(speed - 5.0) > 1e-6)
    data = {"wind": [{"type": "steady", "speed_mps": speed, "from_deg": from_deg}], "duration_s": 100,
            "leader": {"segments": [{"type": "orbit", "radius_m": 150, "turns": 1}]}}
    if speed < 5.0:
        assert scenario_from_dict(data).wind
    else:
        assert _refused(data).startswith("wind.0.speed_mps: needs an airspeed of")
