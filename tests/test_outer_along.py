"""The along-track axis around the tuned airspeed loop (harness/autopilot/outer_along.py)."""

from __future__ import annotations

import math

import pytest

from harness.autopilot import loop_design as ld
from harness.autopilot.outer_along import MIN_PHASE_DEG, along_track_margins, along_track_note

# Camel's rotary engine at 36.62 m/s, as `aapf-aircraft tune` identified and designed it
CAMEL = dict(a_v=0.117, b_v=2.76, engine_tau_s=7.85, speed_pi=ld.Pid(kp=0.0692, kd_s=0.0, ki_per_s=0.00385),
             delay_s=1 / 120)
ZAGI_X = dict(kp_x_per_s=2.0, ki_x_per_s2=0.5, kd_x=4.0)  # the linear PID's defaults


def fast_speed_loop() -> dict:
    pid = ld.design_airspeed_crossover(0.2, 5.0, 0.3, 0.6, 4.0)
    return dict(a_v=0.2, b_v=5.0, engine_tau_s=0.3, speed_pi=pid, delay_s=1 / 120)


def test_a_slow_speed_loop_leaves_the_axis_little_margin_and_is_reported():
    m = along_track_margins(**CAMEL, time_scale=2.821, **ZAGI_X)
    assert m.closed_loop_stable and m.phase_margin_deg < 10.0
    # the flown oscillation: 20 s with the throttle between its stops
    assert 2 * math.pi / m.crossover_radps == pytest.approx(19.4, abs=0.5)
    note = along_track_note(m, 2.821)
    assert note is not None and "phase margin 6.07 deg" in note and "19.4 s" in note


def test_a_fast_speed_loop_gives_no_note():
    m = along_track_margins(**fast_speed_loop(), time_scale=1.0, **ZAGI_X)
    assert m.phase_margin_deg > MIN_PHASE_DEG + 10.0
    assert along_track_note(m, 1.0) is None


def test_the_unscaled_gains_behind_the_slow_loop_are_unstable_and_say_so():
    m = along_track_margins(**CAMEL, time_scale=1.0, **ZAGI_X)
    assert not m.closed_loop_stable
    assert "unstable" in (along_track_note(m, 1.0) or "")


def test_a_slower_outer_loop_gains_margin():
    pms = [along_track_margins(**CAMEL, time_scale=s, **ZAGI_X).phase_margin_deg for s in (2.821, 4.0, 8.0)]
    assert pms == sorted(pms) and pms[-1] > pms[0] + 15.0


@pytest.mark.parametrize("s", [0.0, -1.0, math.nan, math.inf])
def test_a_bad_time_scale_is_refused(s):
    with pytest.raises(ValueError, match="time_scale"):
        along_track_margins(**CAMEL, time_scale=s, **ZAGI_X)


class _Plants:
    def __init__(self, airspeed):
        self.airspeed, self.dt_s = airspeed, 1 / 120


class _Tuning:
    def __init__(self, airspeed, pid):
        self.plants = _Plants(airspeed)
        self.settings = {"aapf/airspeed-kp": pid.kp, "aapf/airspeed-ki": pid.ki_per_s}


def _note(monkeypatch, capsys, plant, pid) -> str:
    from harness.cli import aircraft_tune
    from harness.config import outer_scaling

    monkeypatch.setattr(outer_scaling, "heading_tau_s", lambda name, tuning: 5.29)
    monkeypatch.setattr(outer_scaling, "flown_time_scale", lambda name, tau: (2.821, True))
    aircraft_tune._along_track_note("s_test", _Tuning(plant, pid))
    return capsys.readouterr().err


def test_tune_notes_the_along_track_axis_behind_a_slow_speed_loop(monkeypatch, capsys):
    from harness.autopilot.inner_identify import AirspeedPlant

    slow = AirspeedPlant(a_v=0.117, b_v=2.76, engine_tau_s=7.85, r2=0.99)
    err = _note(monkeypatch, capsys, slow, CAMEL["speed_pi"])
    assert "tune s_test: note: the linear PID's along-track axis at time scale 2.821" in err
    fast = fast_speed_loop()
    plant = AirspeedPlant(a_v=fast["a_v"], b_v=fast["b_v"], engine_tau_s=fast["engine_tau_s"], r2=0.99)
    assert _note(monkeypatch, capsys, plant, fast["speed_pi"]) == ""
    assert _note(monkeypatch, capsys, None, fast["speed_pi"]) == ""



def _outer_flights(monkeypatch, plant, pid) -> tuple[list[tuple], str]:
    """The experiment's flights `tune` makes on a stub model (errors from the Camel's) and the
    outer_loop block it writes."""
    from harness.autopilot import outer_tune
    from harness.cli import aircraft_tune
    from harness.config import outer_scaling
    from harness.core import aircraft

    flown: list[tuple] = []
    written: list[str] = []

    def fly(name, s, kd_y=None, s_y=None, kd_x=None, along_track_m=0.0):
        flown.append((s, kd_y, s_y, kd_x, along_track_m))
        if kd_x is not None:
            rms = {4.0: 8.41, 5.0: 6.5, 6.25: 5.54, 7.81: 5.81}.get(kd_x, 9.0)
        else:
            rms = {2.821: 5.78, 2.257: 5.02}.get(s if s_y is None else s_y, 9.0) * (1.0 if kd_y in (None, 1.0) else 2.0)
        return outer_tune.Rung(s if s_y is None else s_y, "tracking", rms)

    monkeypatch.setattr(outer_scaling, "heading_tau_s", lambda name, tuning: 5.29)
    monkeypatch.setattr(aircraft_tune, "fly_experiment", fly)
    monkeypatch.setattr(aircraft, "replace_section", lambda name, key, text: written.append(text) or f"aircraft/{name}")
    monkeypatch.setattr(outer_tune, "measure", lambda name, s, flight: (flight(name, 2.821), []))
    assert aircraft_tune._tune_outer_loop("s_test", _Tuning(plant, pid)) == 0
    return flown, written[0]


def test_the_lateral_axis_and_kd_x_are_measured_only_behind_a_slow_speed_loop(monkeypatch, capsys):
    from harness.autopilot.inner_identify import AirspeedPlant

    slow = AirspeedPlant(a_v=0.092, b_v=2.26, engine_tau_s=5.89, r2=0.99)
    flown, block = _outer_flights(monkeypatch, slow, ld.Pid(kp=0.0683, kd_s=0.0, ki_per_s=0.0038))
    assert [f for f in flown if f[2] is not None and f[3] is None] == [(2.821, 1.0, 2.257, None, 0.0),
                                                                        (2.821, 1.0, 1.805, None, 0.0)]
    # kd_x from the default up while the model's margin rises, from 20 m behind, at the lateral scale kept
    assert [f[3] for f in flown if f[3] is not None] == [4.0, 5.0, 6.25, 7.81]
    assert all(f[2] == 2.257 and f[4] == -20.0 for f in flown if f[3] is not None)
    assert "    time_scale_y: 2.257\n    kd_x: 6.25\n" in block
    out = capsys.readouterr().out
    assert "the lateral axis at time scale 2.257" in out and "kd_x 6.25" in out
    fast = fast_speed_loop()
    plant = AirspeedPlant(a_v=fast["a_v"], b_v=fast["b_v"], engine_tau_s=fast["engine_tau_s"], r2=0.99)
    flown, block = _outer_flights(monkeypatch, plant, fast["speed_pi"])
    assert all(f[2] is None and f[3] is None for f in flown) and "linear_pid" not in block
    assert "lateral axis" not in capsys.readouterr().out
