"""Tune's step to a nearby speed where a design speed's trim fails (harness/autopilot/trim_speed.py)."""

from __future__ import annotations

import pytest

from harness.autopilot.trim_speed import STEPS, nearby_trimmed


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
