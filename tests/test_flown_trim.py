"""The flown trim's rules (harness/backends/flown_trim.py, harness/airframes/envelope.py): when a
flown record counts as settled, and when the envelope search turns from JSBSim's trim to flying."""

from __future__ import annotations

import math

import pytest

from harness.airframes.envelope import _Trim, jsbsim_trim_broken
from harness.backends import flown_trim as ft


def _record(seconds: float, airspeed=lambda t: 40.0, climb=lambda t: 0.0, q=lambda t: 0.0) -> list[ft.Sample]:
    n = int(round(seconds / ft.SAMPLE_S))
    return [ft.Sample(k * ft.SAMPLE_S, airspeed(k * ft.SAMPLE_S), climb(k * ft.SAMPLE_S), 0.0, q(k * ft.SAMPLE_S),
                      0.0, 0.0, 0.0, 0.0, 0.0, 0.0) for k in range(n + 1)]


def test_a_steady_record_is_settled_for_its_whole_length():
    assert ft.settled_for_s(_record(10.0), 40.0) == pytest.approx(10.0)
    assert ft.settled_for_s(_record(10.0), 40.0) >= ft.SETTLE_WINDOW_S


def test_a_record_settled_only_lately_counts_from_its_last_unsettled_sample():
    late = _record(10.0, airspeed=lambda t: 40.0 if t >= 7.0 - 1e-9 else 41.0)
    assert ft.settled_for_s(late, 40.0) == pytest.approx(3.0)
    assert ft.settled_for_s(late, 40.0) < ft.SETTLE_WINDOW_S


@pytest.mark.parametrize("record", [
    _record(10.0, airspeed=lambda t: 40.0 + 0.5 * math.sin(2.0 * math.pi * t / 8.0)),  # a phugoid in the speed
    _record(10.0, climb=lambda t: 0.5),  # holding the speed, but descending
    _record(10.0, q=lambda t: 0.02 * math.sin(t)),  # pitching
])
def test_an_oscillating_or_descending_record_is_not_settled(record):
    assert ft.settled_for_s(record, 40.0) < ft.SETTLE_WINDOW_S


def test_a_steady_record_at_another_speed_than_asked_is_not_settled():
    assert ft.settled_for_s(_record(10.0, airspeed=lambda t: 40.5), 40.0) == 0.0
    assert ft.settled_for_s([], 40.0) == 0.0


def test_an_unsettled_sample_names_what_is_beyond_its_tolerance_and_a_settled_one_nothing():
    settled = _record(1.0)[-1]
    assert ft.unsettled_by(settled, 40.0) == ""
    moving = ft.Sample(9.0, 40.6, 0.5, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    assert ft.unsettled_by(moving, 40.0) == "airspeed 40.60 m/s, vertical speed -0.50 m/s, body rate 0.57 deg/s"


def _t(v, ok=False, axis="", stopped=False, nan=False):
    return _Trim(v, ok, axis, 0.5, 0.0, stopped=stopped, nan=nan)


def test_the_search_flies_where_jsbsims_trim_stopped_the_engines_at_every_speed():
    assert "stopped the engines" in jsbsim_trim_broken([_t(30, stopped=True), _t(33, stopped=True)])


def test_the_search_flies_where_jsbsims_trim_diverged_and_names_the_speeds():
    why = jsbsim_trim_broken([_t(7), _t(8, nan=True), _t(9, nan=True), _t(10, nan=True), _t(12)])
    assert "NaN" in why and "8-10 m/s" in why


@pytest.mark.parametrize("tried", [
    [_t(30, axis="udot/throttle"), _t(33, axis="qdot/elevator")],  # failures at the controls' ends
    [_t(30, stopped=True), _t(33, ok=True)],  # a trim that converged: JSBSim's trim works on the model
    [_t(30, stopped=True), _t(33, axis="wdot/alpha")],  # not every trim stopped them, none diverged
    [],
])
def test_the_search_does_not_fly_where_jsbsims_trim_itself_works(tried):
    assert jsbsim_trim_broken(tried) == ""


def test_the_p51d_whose_jsbsim_trim_stops_its_engine_is_adopted_with_a_flown_trim(tmp_path, monkeypatch, capsys):
    import shutil
    from pathlib import Path

    import yaml

    from harness.airframes.envelope import level_ic
    from harness.backends.base import Limits
    from harness.backends.jsbsim import JSBSimBackend
    from harness.cli.aircraft import main as aircraft

    root = tmp_path / "root"
    shutil.copytree(Path(__file__).resolve().parents[1] / "aircraft", root / "aircraft")
    monkeypatch.setenv("AAPF_ROOT", str(root))
    assert aircraft(["new", "p51d", "--from", "jsbsim:p51d"]) == 0
    out = capsys.readouterr().out
    assert "trim     flown: JSBSim's trim stopped the engines at every speed tried" in out, out
    decl = yaml.safe_load((root / "aircraft" / "p51d" / "aircraft.yaml").read_text())
    assert decl["trim"]["method"] == "flown"
    env = decl["envelope"]
    assert env["found_by"].startswith("flown level trims") and 45.0 < env["min_level_mps"] < 60.0, env
    backend = JSBSimBackend(aircraft="p51d", root_dir=root)
    v = env["cruise_mps"]
    trim = backend.initialize(level_ic(env["altitude_m"], v), Limits(0.5, 0.25, v, v))
    assert trim.ok and trim.message.startswith("flown trim ok"), trim.message
    assert 0.0 < trim.throttle < 1.0 and abs(trim.elevator_norm) < 1.0
    # the same flight whatever the caller's limits (the check's are the trim speed's, the search's 1-100 m/s)
    other = JSBSimBackend(aircraft="p51d", root_dir=root).initialize(level_ic(env["altitude_m"], v),
                                                                     Limits(0.5, 0.25, 1.0, 100.0))
    assert (other.throttle, other.elevator_norm, other.message) == (trim.throttle, trim.elevator_norm, trim.message)
    start = backend.state()  # it flew on while settling, but starts where the initial conditions put it
    assert abs(start.north_m) < 1.0 and abs(start.east_m) < 1.0 and abs(start.alt_m - env["altitude_m"]) < 2.0, start
    backend.step_many(round(10.0 / backend.dt_s))  # engaged at the trim: it stays there
    s = backend.state()
    assert abs(s.airspeed_mps - v) < 0.3 and abs(s.alt_m - env["altitude_m"]) < 3.0 and abs(s.roll_rad) < 0.02, s
