"""The pieces that let a stock light aircraft be tuned: the actuator experiment against a
hysteresis band (harness/autopilot/inner_identify.py), the airspeed PI designed for a crossover
through the engine lag (harness/autopilot/loop_design.py), the throttle and verifying steps sized
to the throttle's room and the envelope (harness/autopilot/inner_tune.py), the along-path gravity
in the airspeed fit, and the levers found in a model and set before its start
(harness/airframes/levers.py, harness/backends/engines.py)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from harness.airframes.levers import constant_speed, find_levers, levers_block
from harness.autopilot import airspeed_identify as ai, inner_identify as ii, inner_tune as it, loop_design as ld
from harness.backends import engines, properties as jp
from harness.core.aircraft import AircraftSpec, Levers
from harness.core.base import ConfigError

DT = 1.0 / 120.0


def _hysteresis_actuator(gain_rad: float, width_rad: float, tau_s: float):
    """A recorder of JSBSim's actuator: the command times ``gain_rad`` through a hysteresis band
    of ``width_rad`` (the output moves only when the input is more than half of it away) and the
    bilinear lag of ``tau_s``, from rest."""
    c = (2 - DT / tau_s) / (2 + DT / tau_s)

    def record(schedule, seconds: float) -> dict[str, np.ndarray]:
        n = int(round(seconds / DT)) + 1
        u = np.array([0.0] + [schedule(k * DT) for k in range(n - 1)])
        held = np.zeros(n)
        y = np.zeros(n)
        for k in range(1, n):
            x = gain_rad * u[k]
            held[k] = x - width_rad / 2 if x - held[k - 1] > width_rad / 2 else (
                x + width_rad / 2 if held[k - 1] - x > width_rad / 2 else held[k - 1])
            y[k] = c * y[k - 1] + (1 - c) / 2 * (held[k] + held[k - 1])
        return {"time_s": np.arange(n) * DT, "u": u, "elevator_rad": y}

    return record


def test_a_hysteresis_band_that_swallows_the_first_step_is_stepped_through():
    # c172x's elevator: 0.05 rad of hysteresis on 0.34 rad of travel; a 0.05 command is 0.017 rad
    record = _hysteresis_actuator(0.34, 0.05, 1.0 / 60.0)
    with pytest.raises(ii.IdentificationError, match="elevator actuator"):
        ii.fit_actuator(record(ii.step(0.05), 0.5), "elevator_rad", "elevator")
    act, size = ii.identify_actuator(record, "elevator_rad", "elevator")
    # 0.1 x 0.34 = 0.034 rad is past the half band (0.025); the second step then moves 1:1
    assert size == 0.1
    assert (act.full_rad, act.tau_s) == pytest.approx((0.34, 1.0 / 60.0), rel=1e-6)


@settings(max_examples=25, deadline=None)
@given(gain=st.floats(0.1, 0.6), width_fraction=st.floats(0.0, 0.9), tau=st.floats(0.01, 0.1))
def test_any_band_narrower_than_the_largest_step_gives_the_actuator(gain, width_fraction, tau):
    # a band up to 0.9 of the largest step's deflection: the smallest step past its half is found
    width = width_fraction * 2 * 0.4 * gain
    act, size = ii.identify_actuator(_hysteresis_actuator(gain, width, tau), "elevator_rad", "elevator")
    assert size * gain > width / 2 or size == ii.ACTUATOR_STEPS[0]
    assert act.full_rad == pytest.approx(gain, rel=1e-4)
    assert act.tau_s == pytest.approx(tau, rel=1e-3)


def test_a_band_wider_than_every_step_is_named():
    record = _hysteresis_actuator(0.3, 0.5, 0.02)  # half band 0.25 rad > 0.4 x 0.3
    with pytest.raises(ii.IdentificationError, match="does not move elevator"):
        ii.identify_actuator(record, "elevator_rad", "elevator")


def test_the_airspeed_pi_crosses_over_where_it_was_designed():
    # pa28's plant at 46 m/s: a_v 0.179 1/s, b_v 7.67 m/s^2, engine lag 1.55 s
    pid = ld.design_airspeed_crossover(0.179, 7.67, 1.55, 0.6, 4.0)
    w = 0.6
    s = 1j * w
    # by hand: |P(j0.6)| = 7.67 / |0.6j + 0.179| / |0.93j + 1| = 7.67 / 0.6261 / 1.3657 = 8.970,
    # |1 + 0.15/(0.6j)| = sqrt(1 + 0.25^2) = 1.0308: kp = 1/(8.970 x 1.0308) = 0.10815
    assert pid.kp == pytest.approx(0.10815, rel=1e-3) and pid.ki_per_s == pytest.approx(0.10815 * 0.15, rel=1e-3)
    loop = ld.airspeed_loop(0.179, 7.67, pid, 1.55, 0.0)
    assert abs(complex(loop(s))) == pytest.approx(1.0, rel=1e-9)
    m = ld.margins(loop)
    assert m.crossover_radps == pytest.approx(0.6, rel=1e-6) and m.phase_margin_deg > 45.0
    # Beard & McLain's pole placement on the same plant at 0.12 rad/s: integral only
    assert ld.design_airspeed(0.352, 12.0, 0.122, 1.0).kp == 0.0


def test_the_throttle_step_keeps_inside_the_throttle():
    assert it.throttle_step(0.6) == 0.1  # the J3Cub's cruise
    assert it.throttle_step(0.885) == pytest.approx(-0.1)  # pa28's cruise at the coarse stop
    assert it.throttle_step(0.95) == pytest.approx(-0.1)
    assert it.throttle_step(0.15) == 0.1
    assert it.throttle_step(0.1) == pytest.approx(0.1)  # 0.9 of room up
    assert it.throttle_step(0.5) == 0.1


def test_the_verifying_airspeed_step_stays_inside_the_envelope_and_the_throttle():
    # c310 at the coarse stop: cruise 49.63 in 46.8-52.46; +10 % would be 54.6 m/s, above the top
    step = it.airspeed_step(49.63, 0.7, 0.01, (46.8, 52.46))
    assert step == pytest.approx(-2.5) and 46.8 < 49.63 + step < 52.46
    # room in the envelope, none in the throttle upward: 0.98 - 0.95 over 0.02 per m/s = 1.5 m/s
    # up, 4.6 m/s down
    assert it.airspeed_step(46.0, 0.95, 0.02, (30.0, 60.0)) == pytest.approx(-4.6)
    assert it.airspeed_step(46.0, 0.6, 0.02, (30.0, 60.0)) == pytest.approx(4.6)  # 10 % up fits


def test_the_airspeed_fit_takes_the_along_path_gravity_where_the_plain_fit_falls_short():
    # a first-order speed (a_v 0.03, b_v 4.4, lag 1.4 s, c172x's) less g sin(gamma) of a flight
    # path that swings (gamma = theta - alpha, theta held, alpha swinging by 0.5 deg at 1.5 rad/s),
    # which the speed alone does not explain
    n = int(10 / DT) + 1
    t = np.arange(n) * DT
    u = np.r_[0.0, np.full(n - 1, 0.1)]
    alpha = 0.02 + 0.0087 * np.sin(1.5 * t)
    x, v = np.zeros(n), np.full(n, 43.5)
    for k in range(1, n):
        x[k] = x[k - 1] + (1 - math.exp(-DT / 1.4)) * (u[k] - x[k - 1])
        v[k] = v[k - 1] + DT * (-0.03 * (v[k - 1] - 43.5) + 4.4 * x[k]
                                - 9.80665 * (math.sin(-alpha[k - 1]) - math.sin(-alpha[0])))
    rec = {"time_s": t, "u": u, "airspeed_mps": v, "pitch_rad": np.zeros(n), "alpha_rad": alpha}
    with pytest.raises(ii.IdentificationError, match="airspeed: the acceleration fit explains"):
        ai.fit_airspeed({k: rec[k] for k in ("time_s", "u", "airspeed_mps")})
    plant = ai.fit_airspeed(rec)
    assert plant.with_gravity and plant.r2 > 0.999
    assert (plant.a_v, plant.b_v, plant.engine_tau_s) == pytest.approx((0.03, 4.4, 1.4), rel=1e-3)


def test_a_throttle_that_slows_the_aircraft_is_an_identification_error_not_a_value_error():
    # C130's tune raised "b_v must be positive and finite" from the design: the fit's sign is checked
    n = 1200
    u = np.r_[0.0, np.full(n - 1, 0.1)]
    x, v = np.zeros(n), np.full(n, 60.0)
    for k in range(1, n):
        x[k] = x[k - 1] + (1 - math.exp(-DT / 0.8)) * (u[k] - x[k - 1])
        v[k] = v[k - 1] + DT * (-0.1 * (v[k - 1] - 60.0) - 3.0 * x[k])
    with pytest.raises(ii.IdentificationError, match="against the throttle"):
        ai.fit_airspeed({"time_s": np.arange(n) * DT, "u": u, "airspeed_mps": v})


_PROPS = {
    "propC8v": "<propeller><minpitch>11</minpitch><maxpitch>27</maxpitch><minrpm>700</minrpm>"
               "<maxrpm>2700</maxrpm></propeller>",
    "fixed": "<propeller><minpitch>22</minpitch><maxpitch>22</maxpitch></propeller>",
    "manual": "<propeller><minpitch>10</minpitch><maxpitch>30</maxpitch></propeller>",
    "off": "<propeller><minpitch>10</minpitch><maxpitch>30</maxpitch><minrpm>900</minrpm>"
           "<constspeed>0</constspeed></propeller>",
}


@pytest.mark.parametrize(("name", "expect"), [("propC8v", "pitch 11-27 deg, 700-2700 rpm"), ("fixed", None),
                                              ("manual", None), ("off", None)])
def test_a_constant_speed_propeller_is_told_as_jsbsim_reads_it(name, expect):
    assert constant_speed(ET.fromstring(_PROPS[name])) == expect


def test_levers_are_found_in_the_model_files(tmp_path):
    (tmp_path / "Engines").mkdir()
    (tmp_path / "Engines" / "propC8v.xml").write_text(_PROPS["propC8v"], encoding="utf-8")
    root = ET.fromstring(
        "<fdm_config><ground_reactions><contact type='BOGEY' name='NOSE'><retractable>1</retractable></contact>"
        "<contact type='STRUCTURE' name='TAIL'><retractable>1</retractable></contact></ground_reactions>"
        "<propulsion><engine file='eng'><thruster file='propC8v'/></engine></propulsion></fdm_config>")
    found = find_levers(root, tmp_path, None, ["piston"])
    assert found.mixture and found.gear_up and found.governed == ("propC8v.xml (pitch 11-27 deg, 700-2700 rpm)",)
    text = "\n".join(levers_block(found, 14.53))
    assert "mixture: 1" in text and "propeller_blade_deg: 14.53" in text and "gear_up: true" in text
    assert "(<retractable>1: NOSE)" in text  # the tail skid is no gear
    assert levers_block(find_levers(ET.fromstring("<fdm_config/>"), tmp_path, None, ["electric"])) == []


class _Model:
    """A model of properties for the start: every write recorded."""

    def __init__(self, present: set[str]) -> None:
        self.values: dict[str, float] = {}
        self.present = present
        self.writes: list[tuple[str, float]] = []

    def model(self) -> engines.Model:
        return engines.Model(lambda p: self.values.get(p.name, 0.0), self._set,
                             lambda p: p.name in self.present, lambda: None, lambda: None)

    def _set(self, p: jp.Prop, v: float) -> None:
        self.values[p.name] = v
        self.writes.append((p.name, v))


def _spec(levers: dict) -> AircraftSpec:
    return AircraftSpec.model_validate({
        "name": "x", "surfaces": {"aileron_pos": "a", "elevator_pos": "e"}, "autopilot": {"file": "f"},
        "propulsion": {"engines": ["piston", "turbine"], "start": {"method": "set_running", "duration_s": 0},
                       "levers": levers}})


def test_the_declared_levers_are_set_on_every_engine_that_has_them():
    m = _Model({"fcs/mixture-cmd-norm[0]", "fcs/mixture-cmd-norm[1]", "propulsion/engine[0]/blade-angle"})
    engines.set_levers(m.model(), _spec({"mixture": 0.9, "propeller_blade_deg": 14.5}))
    assert m.writes == [("fcs/mixture-cmd-norm[0]", 0.9), ("propulsion/engine[0]/constant-speed-mode", 0.0),
                        ("propulsion/engine[0]/blade-angle", 14.5), ("fcs/mixture-cmd-norm[1]", 0.9)]
    m = _Model({"fcs/mixture-cmd-norm[0]"})
    engines.set_levers(m.model(), _spec({}))
    assert m.writes == []  # none declared: the model's own, nothing written


def test_gear_up_is_written_before_the_initial_conditions():
    m = _Model(set())
    engines._frozen_run(m.model(), _spec({"gear_up": True}), 15.0, 0.0, DT, lambda: None)
    names = [n for n, _ in m.writes]
    assert names[:3] == ["gear/gear-cmd-norm", "gear/gear-pos-norm", "ic/h-sl-ft"]
    m = _Model(set())
    engines._frozen_run(m.model(), _spec({}), 15.0, 0.0, DT, lambda: None)
    assert not any(n.startswith("gear/") for n, _ in m.writes)


@pytest.mark.parametrize(("field", "value"), [("mixture", 1.5), ("propeller_blade_deg", 120.0),
                                              ("mixture", float("nan"))])
def test_a_bad_lever_is_refused_naming_it(field, value):
    with pytest.raises((ConfigError, ValueError), match=field):
        Levers.model_validate({field: value})
