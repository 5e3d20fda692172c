"""The CI check of RMS error bounds: every file in scenarios/ flies and meets its `expect`."""

from pathlib import Path

import pytest

from harness import api

SCENARIOS = sorted((Path(__file__).resolve().parent.parent / "scenarios").glob("*.yaml"))


def test_there_are_scenarios():
    names = {p.stem for p in SCENARIOS}
    assert {"lateral", "longitudinal", "combined", "high_gain", "turn"} <= names


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario_meets_its_expect_bounds(path):
    scenario = api.load(path)
    assert scenario.expect, f"{path.name} has no expect bounds: CI would check nothing"
    result = api.run(scenario)
    s = result.summary
    figures = ", ".join(f"{k}={s[k]:.3g}" for k in scenario.expect)
    assert result.status == "ok", f"{path.name}: {s.get('cause')} at {s.get('diverged_at_s')} s"
    assert not s["expect_failures"], f"{path.name}: {'; '.join(s['expect_failures'])} (measured {figures})"


def _other_aircraft_cases():
    cases = []
    for path in SCENARIOS:
        for name in api.load(path).expect_for:
            cases.append(pytest.param(path, name, id=f"{path.stem}-{name}"))
    return cases


@pytest.mark.parametrize("path, aircraft", _other_aircraft_cases())
def test_scenario_on_another_aircraft_meets_its_bounds(path, aircraft):
    """``--set aircraft=NAME``: the same scenario on another airframe, held to that aircraft's
    own measured bounds (``expect_for``), which then replace ``expect``."""
    scenario = api.load(path, {"aircraft": aircraft})
    assert scenario.expectations == scenario.expect_for[aircraft] != scenario.expect
    result = api.run(scenario)
    s = result.summary
    assert result.status == "ok", f"{path.name} on {aircraft}: {s.get('cause')} at {s.get('diverged_at_s')} s"
    assert not s["expect_failures"], f"{path.name} on {aircraft}: {'; '.join(s['expect_failures'])}"


SHIPPED = ("zagi", "ultrastick25e")  # the aircraft the project ships; another added to aircraft/ needs no bounds


def test_the_paper_scenarios_name_bounds_for_every_other_shipped_aircraft():
    """``expect_for`` for the shipped aircraft only: on an aircraft it does not list, a scenario
    flies without bounds (harness/config/loading.py drops the document's ``expect``, its own
    aircraft's), so a new aircraft in aircraft/ passes the suite without any typed by hand."""
    from harness.core.aircraft import aircraft_names

    assert set(SHIPPED) <= set(aircraft_names())
    others = set(SHIPPED) - {"zagi"}
    for stem in ("lateral", "longitudinal", "combined", "high_gain", "turn"):
        scenario = api.load(Path(SCENARIOS[0]).parent / f"{stem}.yaml")
        missing = others - set(scenario.expect_for)
        assert not missing, f"{stem}.yaml has no expect_for for {missing}"


def test_the_orbit_scenario_loiters_on_its_circle_and_the_uav_with_it():
    """scenarios/orbit.yaml: the point on the 150 m circle (its centre 150 m right of where the
    orbit begins, 145 m north: 2 s of ramp 10 -> 15 m/s and 8 s at 15 m/s) for the two turns,
    and the UAV within a few metres of it, in the wind."""
    import numpy as np

    result = api.run(api.load(SCENARIOS[0].parent / "orbit.yaml"))
    ts = result.timeseries
    orbit = ts[(ts.time_s >= 10.0) & (ts.time_s <= 10.0 + 4 * np.pi * 150.0 / 15.0)]
    point_r = np.hypot(orbit.leader_north_m - 145.0, orbit.leader_east_m - 150.0)
    uav_r = np.hypot(orbit.uav_north_m - 145.0, orbit.uav_east_m - 150.0)
    assert np.max(np.abs(point_r - 150.0)) < 1e-6
    assert np.max(np.abs(uav_r - 150.0)) < 6.0
    assert result.status == "ok"


def test_the_shear_scenario_blows_by_the_power_law_at_the_uav_height():
    """scenarios/shear.yaml: the crosswind the UAV meets is 6 (h / 150)^(1/7) m/s from the west,
    falling from 6.25 m/s at 200 m to 4.97 m/s at 40 m as it follows the point down."""
    import numpy as np

    result = api.run(api.load(SCENARIOS[0].parent / "shear.yaml"))
    ts = result.timeseries[result.timeseries.time_s >= 1.0]
    want = 6.0 * (ts.uav_alt_m / 150.0) ** (1.0 / 7.0)
    # the wind of a step is the one read at its controller update: within one update's climb
    assert np.max(np.abs(ts.wind_east_mps - want)) < 0.01
    assert np.max(np.abs(ts.wind_north_mps)) < 1e-9
    assert ts.wind_east_mps.iloc[-1] == pytest.approx(6.0 * (40.0 / 150.0) ** (1.0 / 7.0), abs=0.01)
    assert ts.wind_east_mps.max() > 6.2
