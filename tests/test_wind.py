"""The wind registry: every model honours the one contract the loop relies on, the
``gusts:`` list and a ``wind:`` one-minus-cosine entry are the same physics, and a new model
is one declaration flown with no edit of the loop.

Oracles: the closed forms of each model (a compass wind's components, the power law at its
reference and at twice it), and the loop's own skip rule replayed against calling every step.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from harness import api
from harness.config import ScenarioError, scenario_from_dict
from harness.wind import (
    CALM,
    WindConfig,
    WindSpec,
    WindState,
    build_wind,
    combined,
    from_compass,
    parse_wind,
    registered_wind,
    wind_spec,
    wind_types,
)

HEIGHT_M = 150.0
AT = (0.0, 0.0, -HEIGHT_M)
EXAMPLES = {  # one valid entry per built-in type
    "one_minus_cosine": {"direction": "lateral_from_left", "amplitude_mps": 3, "start_s": 2, "reverse_s": 4},
    "steady": {"speed_mps": 3, "from_deg": 270},
    "step": {"speed_mps": 2, "from_deg": 90, "start_s": 3, "end_s": 5},
    "shear": {"speed_mps": 4, "height_m": 100, "from_deg": 180},
}
SHORT = {"duration_s": 8, "backend": {"type": "point_mass"}, "metrics": {"window_start_s": 0}}


def _series(model, times_s, dt_s=1 / 120, airspeed_mps=15.0, pos=AT, skip=False):
    """The model's wind at each time; with ``skip``, calls left out as the loop leaves them."""
    out, last = [], CALM
    for t in times_s:
        if skip and t + 1e-12 < model.steady_until_s:
            out.append(last)
            continue
        last = model.advance(WindState(t, dt_s, pos, airspeed_mps))
        out.append(last)
    return out


def test_every_builtin_is_registered_with_an_example():
    assert set(EXAMPLES) <= set(wind_types())
    for name in wind_types():
        assert wind_spec(name).summary, name


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_every_model_skipped_while_steady_gives_what_every_call_gives(name):
    config = parse_wind({"type": name, **EXAMPLES[name]})
    times = [k / 120 for k in range(900)]
    every = _series(build_wind([config], lambda t: 0.3)[0], times)
    skipped = _series(build_wind([config], lambda t: 0.3)[0], times, skip=True)
    assert every == skipped
    assert all(len(w) == 3 and all(math.isfinite(c) for c in w) for w in every)


def test_a_compass_wind_moves_the_air_away_from_where_it_blows_from():
    n, e, d = from_compass(3.0, 270.0)  # a west wind blows east
    assert n == pytest.approx(0.0, abs=1e-12) and e == pytest.approx(3.0) and d == 0.0
    n, e, _ = from_compass(2.0, 0.0)  # a north wind blows south
    assert n == pytest.approx(-2.0) and e == pytest.approx(0.0, abs=1e-12)


def test_a_step_is_calm_before_its_start_and_after_its_end():
    model = build_wind([parse_wind({"type": "step", **EXAMPLES["step"]})], lambda t: 0.0)[0]
    wind = from_compass(2.0, 90.0)
    got = dict(zip((2.9, 3.0, 4.9, 5.0), _series(model, (2.9, 3.0, 4.9, 5.0)), strict=True))
    assert got == {2.9: CALM, 3.0: wind, 4.9: wind, 5.0: CALM}


def test_the_shear_follows_the_power_law_of_the_height():
    model = build_wind([parse_wind({"type": "shear", **EXAMPLES["shear"]})], lambda t: 0.0)[0]
    at_ref = from_compass(4.0, 180.0)

    def north_at(h):
        return model.advance(WindState(0.0, 0.01, (0.0, 0.0, -h), 15.0))[0]

    assert north_at(100.0) == pytest.approx(at_ref[0])
    assert north_at(200.0) == pytest.approx(at_ref[0] * 2.0 ** (1.0 / 7.0))
    assert north_at(0.0) == 0.0 and north_at(-5.0) == 0.0


def test_a_sum_adds_in_order_and_is_steady_until_the_first_change():
    steady = parse_wind({"type": "steady", **EXAMPLES["steady"]})
    step = parse_wind({"type": "step", **EXAMPLES["step"]})
    total = combined(build_wind([steady, step], lambda t: 0.0))
    a, b = from_compass(3.0, 270.0), from_compass(2.0, 90.0)
    assert total.advance(WindState(1.0, 0.01, AT, 15.0)) == a
    assert total.steady_until_s == 3.0
    assert total.advance(WindState(3.0, 0.01, AT, 15.0)) == (a[0] + b[0], a[1] + b[1], a[2] + b[2])
    assert combined([]).steady_until_s == math.inf


@settings(max_examples=20, deadline=None)
@given(direction=st.sampled_from(["lateral_from_left", "tailwind", "updraft"]), amp=st.floats(0.5, 5.0),
       start=st.floats(0.5, 4.0), rev=st.one_of(st.none(), st.floats(0.5, 2.0)))
def test_a_wind_entry_of_one_minus_cosine_flies_as_the_same_gust_in_gusts(direction, amp, start, rev):
    gust = {"direction": direction, "amplitude_mps": amp, "start_s": start,
            "reverse_s": None if rev is None else start + rev}
    as_gust = api.run(scenario_from_dict({**SHORT, "gusts": [gust]}))
    as_wind = api.run(scenario_from_dict({**SHORT, "wind": [{"type": "one_minus_cosine", **gust}]}))
    assert np.array_equal(as_gust.data, as_wind.data, equal_nan=True)
    assert as_wind.scenario.gust_event_times_s() == as_gust.scenario.gust_event_times_s()


def test_a_wind_list_is_validated_naming_the_entry():
    with pytest.raises(ScenarioError, match=r"wind\.0\.type"):
        scenario_from_dict({**SHORT, "wind": [{"type": "hurricane"}]})
    with pytest.raises(ScenarioError, match=r"wind\.0\.speed_mps"):
        scenario_from_dict({**SHORT, "wind": [{"type": "steady", "speed_mps": -1}]})
    with pytest.raises(ScenarioError, match=r"wind\.0.*beyond duration_s"):
        scenario_from_dict({**SHORT, "wind": [{"type": "step", "speed_mps": 1, "start_s": 9}]})


def test_a_steady_wind_reaches_the_flight_model_and_the_log():
    result = api.run(scenario_from_dict({**SHORT, "wind": [{"type": "steady", **EXAMPLES["steady"]}]}))
    ts = result.timeseries
    n, e, d = from_compass(3.0, 270.0)
    assert np.allclose(ts["gust_east_mps"].iloc[1:], e) and np.allclose(ts["gust_north_mps"].iloc[1:], n)


class _UpdraftConfig(WindConfig):
    type: Literal["toy_updraft"] = "toy_updraft"
    up_mps: float = 1.0


class _Updraft:
    steady_until_s = -math.inf

    def __init__(self, up_mps: float) -> None:
        self._up = up_mps

    def advance(self, state: WindState):
        return (0.0, 0.0, -self._up if state.time_s >= 2.0 else 0.0)


def test_a_new_model_is_one_declaration_and_flies_with_no_edit_of_the_loop():
    spec = WindSpec(type="toy_updraft", config=_UpdraftConfig, build=lambda c, course: _Updraft(c.up_mps),
                    summary="a toy")
    with registered_wind(spec):
        assert "toy_updraft" in wind_types()
        result = api.run(scenario_from_dict({**SHORT, "wind": [{"type": "toy_updraft", "up_mps": 2.0}]}))
        down = result.timeseries.set_index("time_s")["gust_down_mps"]
        assert (down[down.index > 2.1] == -2.0).all() and (down[down.index < 1.9] == 0.0).all()
    assert "toy_updraft" not in wind_types()


def test_the_loop_gives_a_model_the_aircraft_s_altitude_at_each_update():
    entry = {"type": "shear", "speed_mps": 4, "height_m": 100, "from_deg": 180}
    ts = api.run(scenario_from_dict({**SHORT, "wind": [entry]})).timeseries
    north_at_ref = from_compass(4.0, 180.0)[0]
    # each row logs the wind of the period before it, asked at the previous update's altitude
    alt_m = ts["uav_alt_m"].to_numpy()
    expected = north_at_ref * (alt_m[:-1] / 100.0) ** (1.0 / 7.0)
    assert np.allclose(ts["gust_north_mps"].to_numpy()[1:], expected, rtol=0, atol=1e-9)
