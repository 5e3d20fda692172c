"""The pitch loop of ``aapf-aircraft tune``: the plant seen from the command where the FCS feeds
the state back to the elevator (a fly-by-wire), the verifying step's direction, and the retries
that close in on a bandwidth instead of alternating."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness.autopilot import inner_identify as ii, pitch_fcs
from harness.autopilot.inner_tune import _untried
from harness.autopilot.inner_verify import PITCH_STEP_DEG, pitch_step

DT = 1.0 / 120.0
A1, A2, A3, Z = 0.68, -0.24, -2.24, 0.9  # a statically unstable airframe (a_th2 < 0), as the f16's


def _doublet_record(surface) -> ii.Record:
    """A 2 s elevator-command doublet of 0.1 on the bare pitch plant, the surface ``surface(u, q,
    alpha)``, integrated as the fit's increments (``x[k+1] = x[k] + dt (A x[k] + B d[k])``)."""
    n = 240
    u = np.array([0.1 if k * DT < 0.5 else (-0.1 if k * DT < 1.0 else 0.0) for k in range(n + 1)])
    u[0] = 0.0
    q, alpha, de = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
    for k in range(n + 1):
        de[k] = surface(u[k], q[k], alpha[k])
        if k < n:
            q[k + 1] = q[k] + DT * (-A1 * q[k] - A2 * alpha[k] + A3 * de[k])
            alpha[k + 1] = alpha[k] + DT * (q[k] - Z * alpha[k])
    return {"time_s": np.arange(n + 1) * DT, "u": u, "q_radps": q, "alpha_rad": alpha, "elevator_rad": de}


def test_a_surface_that_follows_the_command_leaves_the_plant_as_fitted():
    rec = _doublet_record(lambda u, q, a: 0.35 * u)
    assert pitch_fcs.surface_feedback(rec, ii.Actuator(0.35, 0.0)) is None


def test_a_fly_by_wire_is_folded_into_the_plant_the_command_drives():
    g_u, g_q, g_a = 0.3, 0.7, 1.1
    rec = _doublet_record(lambda u, q, a: g_u * u + g_q * q + g_a * a)
    bare = ii.fit_pitch(rec)
    assert (bare.a_th1, bare.a_th2, bare.a_th3) == pytest.approx((A1, A2, A3), rel=1e-6)
    # the actuator a command step measured with the FCS pulling the surface back
    fb = pitch_fcs.surface_feedback(rec, ii.Actuator(0.055, 0.155))
    assert fb is not None
    assert (fb.per_command_rad, fb.per_q_s, fb.per_alpha, fb.tau_s) == pytest.approx((g_u, g_q, g_a, 0.0), abs=1e-6)
    plant, actuator = pitch_fcs.fold(bare, fb)
    # q' = -(a1 - a3 g_q) q - (a2 - a3 g_a) alpha + a3 g_u u: stable in alpha once folded
    assert plant.a_th1 == pytest.approx(A1 - A3 * g_q) and plant.a_th2 == pytest.approx(A2 - A3 * g_a)
    assert plant.a_th2 > 0.0 and plant.a_th3 == bare.a_th3
    assert actuator == ii.Actuator(pytest.approx(g_u), 0.0)


def test_the_pitch_step_goes_up_where_there_is_room():
    assert pitch_step(math.radians(2.0), math.radians(15.0), -0.1) == PITCH_STEP_DEG


def test_the_pitch_step_goes_down_near_the_pitch_limit_or_the_elevator_stop():
    # f16 at 72 m/s: 14.4 deg of trimmed pitch against the 15 deg limit
    assert pitch_step(math.radians(14.4), math.radians(15.0), -0.3) == -PITCH_STEP_DEG
    # 787-8 at 94 m/s: the trimmed elevator at -0.94, 6 % of its travel from the nose-up stop
    assert pitch_step(math.radians(8.0), math.radians(15.0), -0.94) == -PITCH_STEP_DEG
    # cramped both ways, and down more so: up
    assert pitch_step(math.radians(13.0), math.radians(15.0), 0.95) == PITCH_STEP_DEG


def test_a_retry_closes_in_instead_of_returning_to_a_bandwidth_that_failed():
    assert _untried(1.0, 0.7, [1.0]) == 0.7
    assert _untried(5.42, 3.79, [3.79, 5.42]) == pytest.approx(math.sqrt(5.42 * 3.79))


class _PitchOnly:
    """A backend whose pitch follows its setpoint in 1 s, trimmed at ``trim_pitch_deg`` whatever
    the altitude; it keeps the altitudes it was trimmed at and the frames it flew."""

    dt_s = 0.1

    def __init__(self, trim_pitch_deg: float) -> None:
        self.trim_pitch = math.radians(trim_pitch_deg)
        self.altitudes: list[float] = []
        self.frames = 0
        self.pitch = self.setpoint = self.trim_pitch

    def initialize(self, ic, limits):
        from harness.backends.base import TrimReport

        self.altitudes.append(ic.alt_m)
        self.pitch = self.setpoint = self.trim_pitch
        self.frames = 0
        return TrimReport(True, ic.airspeed_mps, 0.0, self.trim_pitch, 0.5, -0.2)

    def set_property(self, prop, value) -> None:
        pass

    def get_property(self, prop) -> float:
        return 0.0

    def set_setpoints(self, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        self.setpoint = pitch_rad

    def step(self) -> None:
        self.pitch += (self.setpoint - self.pitch) * self.dt_s
        self.frames += 1

    def state(self):
        from types import SimpleNamespace

        return SimpleNamespace(pitch_rad=self.pitch, heading_rad=0.0, airspeed_mps=30.0, beta_rad=0.0)


def test_a_step_down_starts_as_high_as_it_descends_and_its_record_is_bounded():
    from harness.autopilot.inner_verify import verify
    from harness.core.autopilot_design import AutopilotDesign

    design = AutopilotDesign()
    backend = _PitchOnly(trim_pitch_deg=14.4)  # the f16's at 71.85 m/s, against the 15 deg limit
    taus = {"heading": 1.0, "pitch": 40.0, "airspeed": 1.0}  # 3 + 8 tau: 323 s
    (check,) = verify(backend, ii.Flight(30.0, 150.0), {}, design, taus, only=("pitch",))
    seconds = 2.0 * (design.max_settle_s + 2.0)
    assert check.size == -PITCH_STEP_DEG and check.ok and check.settle_s < 5.0
    assert check.note == "stepped down: trimmed at 14.4 deg of pitch against the 15 deg limit"
    assert backend.frames == round(seconds / backend.dt_s)
    # trimmed at the tuning altitude, then again above it by the descent the step makes
    assert backend.altitudes == [150.0, pytest.approx(150.0 + 30.0 * math.sin(math.radians(3.0)) * seconds)]
    up = _PitchOnly(trim_pitch_deg=2.0)
    (check,) = verify(up, ii.Flight(30.0, 150.0), {}, design, taus, only=("pitch",))
    assert check.size == PITCH_STEP_DEG and up.altitudes == [150.0] and check.note == ""


def test_a_failed_step_down_says_what_left_no_room_up():
    from harness.autopilot.inner_verify import StepCheck, _step_problem, pitch_step_note
    from harness.core.autopilot_design import AutopilotDesign

    note = pitch_step_note(math.radians(8.0), math.radians(15.0), -0.94)
    assert note == "stepped down: the trimmed elevator at -0.94, near its nose-up stop (-1)"
    s = StepCheck("pitch", -3.0, math.nan, 0.08, False, 0.0, 93.81, note)
    assert _step_problem(s, AutopilotDesign()) == f"the -3 step never settled within 5 % ({note})"


def test_a_loop_that_failed_after_retries_says_which_bandwidths_tune_tried():
    from harness.autopilot.inner_tune import _tried_text

    assert _tried_text({"pitch": [3.79, 5.42, 4.53, 3.79]}, "pitch") == " (designed at 3.79, 5.42, 4.53 rad/s in turn)"
    assert _tried_text({"pitch": [3.79]}, "pitch") == "" and _tried_text({}, "airspeed") == ""


def test_a_redesign_that_gives_the_same_gains_is_not_retried(monkeypatch):
    """A pitch step that never settles is designed again lower, but below the airframe's own
    frequency the design is the floor's every time (787-8 at 93.81 m/s: 1.69, 1.18, 0.83 and
    0.58 rad/s all gave kp 0.116): tune stops there and says so."""
    from harness.autopilot.inner_verify import StepCheck

    floor = 1.72
    designed: list[float] = []

    def design_loops(plants, design, start, airspeed_by_step=False):
        w = start.get("pitch", 2.42)
        designed.append(w)
        kp = max(w, floor) ** 2 - 2.68  # the gains of max(w, floor): the same below the floor
        return _pitch_design(w, kp)

    def verify(backend, flight, settings, design, taus, per_mps, envelope, only=()):
        return [StepCheck("pitch", 3.0, math.nan, 0.0, False, 0.0, flight.airspeed_mps)] if "pitch" in only else []

    t = _tune_pitch_only(monkeypatch, design_loops, verify, 93.81)
    # 2.42, then 1.69 (the floor's gains), then 1.18: the floor's again, and no further
    assert designed == [2.42, pytest.approx(2.42 * 0.7), pytest.approx(2.42 * 0.49)]
    assert "not retried" in t.choices[-1] and t.problems and "in turn" in t.problems[0]


class _SlowPitch(_PitchOnly):
    """Pitch answering its step through a lag of ``tau_s``, to ``gain`` times the step."""

    def __init__(self, tau_s: float, gain: float = 1.0) -> None:
        super().__init__(trim_pitch_deg=2.0)
        self.tau_s, self.gain = tau_s, gain

    def step(self) -> None:
        target = self.trim_pitch + self.gain * (self.setpoint - self.trim_pitch)
        self.pitch += (target - self.pitch) * self.dt_s / self.tau_s
        self.frames += 1


def test_a_step_still_short_of_its_band_when_its_record_ends_is_slow_not_unsettled():
    """A pitch record ends at twice the slowest allowed settling (44 s): a step creeping up on
    its target then is too slow, and tune raises its bandwidth; one that ended past its band has
    not settled, and tune lowers it (the MD11's first pitch design settled in 59 s)."""
    from harness.autopilot.inner_verify import _step_problem, verify
    from harness.core.autopilot_design import AutopilotDesign

    design = AutopilotDesign()
    taus = {"heading": 1.0, "pitch": 40.0, "airspeed": 1.0}
    (creeping,) = verify(_SlowPitch(tau_s=20.0), ii.Flight(30.0, 150.0), {}, design, taus, only=("pitch",))
    assert not creeping.ok and math.isnan(creeping.settle_s) and creeping.short
    assert _step_problem(creeping, design).endswith(
        "never settled within 5 % (still short of it when the record ended)")
    (past,) = verify(_SlowPitch(tau_s=2.0, gain=1.3), ii.Flight(30.0, 150.0), {}, design, taus, only=("pitch",))
    assert not past.ok and math.isnan(past.settle_s) and not past.short
    (fast,) = verify(_SlowPitch(tau_s=1.0), ii.Flight(30.0, 150.0), {}, design, taus, only=("pitch",))
    assert fast.ok and not fast.short


@pytest.mark.parametrize("short, factor", [(True, 1 / 0.7), (False, 0.7)])
def test_tune_raises_a_creeping_steps_bandwidth_and_lowers_an_unsettled_ones(monkeypatch, short, factor):
    from harness.autopilot.inner_verify import StepCheck

    designed: list[float] = []

    def design_loops(plants, design, start, airspeed_by_step=False):
        w = start.get("pitch", 0.706)
        designed.append(w)
        return _pitch_design(w, w)

    def verify(backend, flight, settings, design, taus, per_mps, envelope, only=()):
        ok = len(designed) > 1
        step = StepCheck("pitch", 3.0, 4.0 if ok else math.nan, 0.0, ok, 0.0, flight.airspeed_mps, "", short)
        return [step] if "pitch" in only else []

    _tune_pitch_only(monkeypatch, design_loops, verify, 92.38)
    assert designed[:2] == [0.706, pytest.approx(0.706 * factor)]


def _pitch_design(bandwidth_radps: float, kp: float):
    """What ``design_loops`` returns for a pitch loop alone: its result, gains and no problem."""
    from harness.autopilot.inner_design import LoopResult
    from harness.autopilot.loop_design import Margins
    from harness.backends import properties as jp

    gains = {jp.GENERIC_AP.PITCH_KP.name: kp}
    return [LoopResult("pitch", gains, "", Margins(1.0, 60.0, 20.0, 10.0), True, bandwidth_radps)], dict(gains), []


def _tune_pitch_only(monkeypatch, design_loops, verify, airspeed_mps: float):
    """``inner_tune.tune`` with no model: ``design_loops`` and ``verify`` stand in for the design
    and the flown steps, identification and the feeds empty."""
    import harness.backends.jsbsim as jsb
    from harness.autopilot import inner_tune as it
    from harness.core.autopilot_design import AutopilotDesign

    monkeypatch.setattr(jsb, "JSBSimBackend", lambda **kw: object())
    plants = type("P", (), {"airspeed": None, "rudder_feedback": None, "airspeed_baselined": None})()
    monkeypatch.setattr(it, "identify", lambda *a: (plants, {}))
    monkeypatch.setattr(it, "crossfeeds", lambda p: {})
    monkeypatch.setattr(it, "_taus", lambda *a: {})
    monkeypatch.setattr(it, "design_loops", design_loops)
    monkeypatch.setattr(it, "verify", verify)
    return it.tune("x", None, airspeed_mps, 150.0, AutopilotDesign(), has_rudder=True)
