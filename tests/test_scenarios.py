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
