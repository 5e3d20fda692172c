"""The order of `new`'s fallbacks where JSBSim's trim is broken (harness/cli/aircraft_adopt.py
`_search`): a governed turboprop's blade held first, which mends JSBSim's trim, flown trims
only where no lever applies."""

from __future__ import annotations

import pytest

import harness.airframes.envelope as envelope
import harness.cli.aircraft_adopt as adopt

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
