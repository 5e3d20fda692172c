"""The order of `new`'s fallbacks where JSBSim's trim is broken (harness/cli/aircraft_adopt.py
`_search`): a governed turboprop's blade held first, which mends JSBSim's trim, flown trims
only where no lever applies; and tune's step to a nearby speed where a design speed's trim fails
(harness/autopilot/trim_speed.py)."""

from __future__ import annotations

import pytest

import harness.airframes.envelope as envelope
import harness.cli.aircraft_adopt as adopt
from harness.autopilot.trim_speed import STEPS, nearby_trimmed

ENV = object()  # stands for the envelope found


class _Bar:
    count = 7

    def update(self, speed_mps, ok, count):
        self.count = count


def _fake(monkeypatch, why: str, blade: bool) -> list[dict]:
    calls: list[dict] = []

    def find(name, root, **kw):
        calls.append(kw)
        if kw.get("fly_if_broken") is False:
            raise envelope.EnvelopeError(f"{name}: no level trim", trim_broken=why)
        return ENV

    monkeypatch.setattr(envelope, "find_envelope", find)
    monkeypatch.setattr(adopt, "_turboprop_blade", lambda *a: blade)
    return calls


def test_a_governed_turboprop_whose_trim_diverged_holds_its_blade_before_flying(monkeypatch):
    calls = _fake(monkeypatch, "JSBSim's trim diverged (NaN) at 36 m/s", blade=True)
    assert adopt._search("f50", None, None, _Bar()) is ENV
    assert [c.get("fly_if_broken") for c in calls] == [False, None]
    assert "after" not in calls[1]  # JSBSim's trim again, with the blade held


def test_without_a_lever_to_hold_a_broken_trim_flies_at_once(monkeypatch):
    calls = _fake(monkeypatch, "JSBSim's trim stopped the engines at every speed tried", blade=False)
    assert adopt._search("p51d", None, None, _Bar()) is ENV
    assert calls[1]["after"].trim_broken.startswith("JSBSim's trim stopped")
    bar = _Bar()
    adopt._search("p51d", None, None, bar)
    calls[-1]["progress"](50.0, True, 2)
    assert bar.count == 9  # the count goes on from JSBSim's 7 trims


def test_a_trim_that_is_not_broken_is_not_flown(monkeypatch):
    calls = _fake(monkeypatch, "", blade=True)
    with pytest.raises(envelope.EnvelopeError, match="no level trim"):
        adopt._search("glider", None, None, _Bar())
    assert len(calls) == 1


def test_tune_steps_to_the_nearest_speed_that_trims_and_says_so():
    trims = {81.0: False, 79.2: True, 81.6: True}
    v, note = nearby_trimmed(80.0, lambda v: trims.get(v, False), (60.0, 100.0))
    assert v == 79.2 and "designed at 79.2 m/s" in note and "-1%" in note


def test_tune_does_not_step_outside_the_envelope_or_where_nothing_near_trims():
    assert nearby_trimmed(80.0, lambda v: v > 80.0, (60.0, 80.5)) is None  # +1 % is 80.8, above the top
    assert nearby_trimmed(80.0, lambda v: False) is None
    tried: list[float] = []
    nearby_trimmed(80.0, lambda v: tried.append(v) or False)
    assert tried == [round(80.0 * (1 + s), 2) for s in STEPS]


def _fake_tune(monkeypatch, converges: set[float]) -> list[float]:
    import types

    import harness.backends.jsbsim as jsbsim
    from harness.autopilot import inner_identify as ii, inner_tune

    asked: list[float] = []

    class Backend:
        def __init__(self, **kw):
            pass

        def initialize(self, ic, limits):
            return types.SimpleNamespace(ok=ic.airspeed_mps in converges)

    def tune_at(backend, flight, *a):
        asked.append(flight.airspeed_mps)
        if flight.airspeed_mps not in converges:
            raise ii.TrimFailed(f"trim at {flight.airspeed_mps:g} m/s, 150 m failed: did not converge")
        return inner_tune.Tuning(None, (), (), {}, ())  # type: ignore[arg-type]

    monkeypatch.setattr(jsbsim, "JSBSimBackend", Backend)
    monkeypatch.setattr(inner_tune, "_tune_at", tune_at)
    return asked


def test_tune_designs_at_a_nearby_speed_only_where_the_asked_one_does_not_trim(monkeypatch):
    from harness.autopilot import inner_identify as ii
    from harness.autopilot.inner_tune import tune

    asked = _fake_tune(monkeypatch, {80.0, 80.8})
    t = tune("f50", None, 80.0, 150.0, None, True, envelope=(60.0, 100.0))  # type: ignore[arg-type]
    assert asked == [80.0] and t.airspeed_mps is None and t.stepped == ""
    asked = _fake_tune(monkeypatch, {80.8})
    t = tune("f50", None, 80.0, 150.0, None, True, envelope=(60.0, 100.0))  # type: ignore[arg-type]
    assert asked == [80.0, 80.8] and t.airspeed_mps == 80.8 and "does not converge at 80 m/s" in t.stepped
    _fake_tune(monkeypatch, set())
    with pytest.raises(ii.TrimFailed, match="trim at 80 m/s"):
        tune("f50", None, 80.0, 150.0, None, True, envelope=(60.0, 100.0))  # type: ignore[arg-type]
