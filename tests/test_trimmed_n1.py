"""A turboprop's N1 kept through the first frame after JSBSim's trim (harness/backends/engines.py's
``hold_trimmed_n1``): FGTurboProp sets it to idle on that frame, so the frame runs with the
airframe frozen and each N1 is set back; a model without a turboprop is not run at all."""

from __future__ import annotations

import pytest

from harness.backends import engines, properties as jp
from harness.core.aircraft import AircraftSpec

IDLE_N1 = 60.0


class _FakeTurboprops:
    """Engines that drop their N1 to idle on the first frame run, as FGTurboProp does after a trim."""

    def __init__(self, kinds: list[str], n1: float) -> None:
        self.kinds = kinds
        self.values = {p.name: 1.0 for p in jp.INTEGRATORS}
        self.values |= {jp.engine_n1(i).name: n1 for i, k in enumerate(kinds) if k in ("turboprop", "turbine")}
        self.frames: list[dict[str, float]] = []

    def run(self) -> None:
        self.frames.append(dict(self.values))
        for i, kind in enumerate(self.kinds):
            if kind == "turboprop":
                self.values[jp.engine_n1(i).name] = IDLE_N1

    def model(self) -> engines.Model:
        return engines.Model(lambda p: self.values[p.name], lambda p, v: self.values.__setitem__(p.name, v),
                             lambda p: p.name in self.values, self.run, lambda: None)


def _spec(kinds: list[str]) -> AircraftSpec:
    return AircraftSpec.model_validate({
        "name": "x", "surfaces": {"aileron_pos": "a", "elevator_pos": "e"}, "autopilot": {"file": "f"},
        "propulsion": {"engines": kinds, "start": {"method": "set_running"}}})


def test_each_turboprops_trimmed_n1_outlasts_the_frame_that_sets_it_to_idle():
    fake = _FakeTurboprops(["turboprop", "turboprop"], 84.48)
    engines.hold_trimmed_n1(fake.model(), _spec(fake.kinds))
    assert len(fake.frames) == 1
    assert all(fake.frames[0][p.name] == 0.0 for p in jp.INTEGRATORS)  # that frame with the airframe frozen
    assert all(fake.values[p.name] == 1.0 for p in jp.INTEGRATORS)  # and the integrators back after it
    assert [fake.values[jp.engine_n1(i).name] for i in (0, 1)] == [pytest.approx(84.48)] * 2
    fake.run()  # without the hold the next frame would reset it: the fake does what FGTurboProp does
    assert fake.values[jp.engine_n1(0).name] == IDLE_N1


@pytest.mark.parametrize("kinds", [["piston"], ["turbine", "turbine"], ["electric"]])
def test_a_model_without_a_turboprop_runs_no_frame(kinds):
    fake = _FakeTurboprops(kinds, 90.0)
    before = dict(fake.values)
    engines.hold_trimmed_n1(fake.model(), _spec(kinds))
    assert fake.frames == [] and fake.values == before
