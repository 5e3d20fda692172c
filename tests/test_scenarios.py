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
