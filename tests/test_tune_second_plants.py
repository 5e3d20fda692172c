"""``aapf-aircraft tune``'s second designs: where the first design on the identified plants fails,
tune designs and verifies again on the yaw plant the rudder command drives through the model's
own damper (harness/autopilot/yaw_fcs.py) and on the airspeed fitted after a baseline of the trim,
and takes the first that passes; where the first passes it is kept."""

from __future__ import annotations

import pytest

from harness.autopilot import airspeed_identify as ai, inner_identify as ii, yaw_fcs
from harness.autopilot.inner_design import GA

DT = 1.0 / 120.0
V_MPS = 96.0
YB, NB, NR, NDR = -0.175, 1.01, -0.032, -2.32  # the A320's bare airframe at its cruise, as tune fits it
PLAIN = ii.AirspeedPlant(0.0464, 21.8, 0.01, 0.947, False)  # the f16's at 81.23 m/s, the step from the first frame
BASELINED = ii.AirspeedPlant(0.0503, 15.0, 0.291, 0.992, False)  # after a baseline of the trim


def _tune_with(monkeypatch, feedback, first_problems, second_problems, baselined=None, third_problems=()):
    """``inner_tune.tune`` with no model: the identified plants (the A320's yaw at its cruise and
    its rudder as a command step measured it, with its damper's ``feedback`` or none) and each
    pass of the design and verification stood in for; returns the tuning and the plants each pass
    was designed on."""
    import harness.backends.jsbsim as jsb
    from harness.autopilot import inner_tune as it
    from harness.core.autopilot_design import AutopilotDesign

    plants = ii.Plants(V_MPS, 150.0, 5564.0, DT, ii.Actuator(0.3, 0.0), ii.Actuator(0.45, 0.0),
                       ii.Actuator(0.068, 0.172), ii.RollPlant(1.0, 5.0, 0.99), ii.PitchPlant(1.0, 2.0, -3.0, 0.99),
                       ii.YawPlant(YB, NB, NR, NDR, 0.99), PLAIN, rudder_feedback=feedback,
                       airspeed_baselined=baselined)
    passes: list[ii.Plants] = []

    def design_and_verify(backend, flight, p, air, design, envelope):
        passes.append(p)
        problems = (first_problems, second_problems, third_problems, (), ())[len(passes) - 1]
        return it.Tuning(p, (), (), dict(air), tuple(problems), {}, (f"pass {len(passes)}",))

    monkeypatch.setattr(jsb, "JSBSimBackend", lambda **kw: object())
    monkeypatch.setattr(it, "identify", lambda *a: (plants, it.airframe_settings(plants, True)))
    monkeypatch.setattr(it, "_design_and_verify", design_and_verify)
    return it.tune("x", None, V_MPS, 150.0, AutopilotDesign(), has_rudder=True), passes


DAMPER = yaw_fcs.RudderFeedback(0.436, 0.0, 0.872, -2.18, 0.999)


def test_tune_keeps_the_surfaces_plant_where_it_passes(monkeypatch):
    t, passes = _tune_with(monkeypatch, DAMPER, [], [])
    assert len(passes) == 1 and t.choices == ("pass 1",)


def test_tune_designs_on_the_plant_the_command_drives_where_the_surfaces_fails(monkeypatch):
    t, passes = _tune_with(monkeypatch, DAMPER, ["heading: the 10 step never settled"], [])
    assert len(passes) == 2 and not t.problems
    folded = passes[1]
    assert folded.rudder == ii.Actuator(0.436, 0.0) and folded.rudder_feedback is None
    assert folded.yaw.n_r == pytest.approx(NR + NDR * 0.872)
    assert t.settings[GA.RUDDER_FULL.name] == pytest.approx(0.436) and t.settings[GA.RUDDER_SIGN.name] == 1.0
    assert "the model's own damper" in t.choices[0] and "heading: the 10 step" in t.choices[0]


def test_tune_reports_the_first_failure_where_both_plants_fail(monkeypatch):
    t, passes = _tune_with(monkeypatch, DAMPER, ["heading: first"], ["airspeed: second"])
    assert len(passes) == 2 and t.problems == ("heading: first",)
    assert "failed too (airspeed: second)" in t.choices[-1]


def test_tune_without_a_damper_in_the_model_designs_once(monkeypatch):
    t, passes = _tune_with(monkeypatch, None, ["heading: first"], [])
    assert len(passes) == 1 and t.problems == ("heading: first",)


def test_the_engine_lag_at_the_fits_floor_is_told_from_a_lag_above_it():
    assert ai.engine_lag_at_floor(PLAIN) and not ai.engine_lag_at_floor(BASELINED)


def test_tune_designs_on_the_airspeed_after_a_baseline_where_the_first_fails(monkeypatch):
    t, passes = _tune_with(monkeypatch, None, ["airspeed: the 8.1 step never settled"], [], BASELINED)
    assert len(passes) == 2 and passes[1].airspeed == BASELINED and passes[1].airspeed_baselined is None
    assert not t.problems and "after a baseline of the trim b_v 15 m/s^2" in t.choices[0]


def test_tune_tries_both_second_looks_together_last(monkeypatch):
    t, passes = _tune_with(monkeypatch, DAMPER, ["heading: first"], ["heading: folded"], BASELINED,
                           ["airspeed: baselined"])
    assert len(passes) == 4 and passes[3].airspeed == BASELINED and passes[3].rudder == ii.Actuator(0.436, 0.0)
    assert not t.problems and "the model's own damper" in t.choices[0] and "baseline" in t.choices[0]
