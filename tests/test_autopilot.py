"""The Zagi autopilot channels (aircraft/zagi/Systems/zagi_autopilot.xml) on JSBSim.

Requirements: a 90 deg heading change settles within 3 deg with the roll
never past the limit (also with a 20 deg limit); pitch and airspeed steps across the
envelope settle without sustained oscillation; a setpoint beyond a limit gives the
limit; heading setpoints wrap (350 -> 10 turns the short way).
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits


def _wrap_deg(x: float) -> float:
    return (x + 180.0) % 360.0 - 180.0


def _fly(backend, seconds: float, probe=None):
    """Step ``seconds``; return per-step lists of states and of ``probe()`` values."""
    states, probes = [], []
    for _ in range(int(round(seconds / backend.dt_s))):
        backend.step()
        states.append(backend.state())
        if probe is not None:
            probes.append(probe())
    return states, probes


def _settle_time(times, errors, band):
    """Time after which |error| stays within ``band`` (inf if it is outside at the end)."""
    last_out = None
    for t, e in zip(times, errors):
        if abs(e) > band:
            last_out = t
    if last_out is None:
        return 0.0
    return math.inf if last_out == times[-1] else last_out


@pytest.mark.parametrize(
    "airspeed_mps, step_deg, roll_limit_deg",
    [(15.0, 90.0, 30.0), (15.0, -90.0, 30.0), (15.0, 90.0, 20.0), (15.0, -90.0, 20.0), (20.0, 90.0, 30.0)],
)
def test_heading_step_settles_and_respects_roll_limit(zagi, airspeed_mps, step_deg, roll_limit_deg):
    lim = Limits(math.radians(roll_limit_deg), math.radians(15.0), 10.0, 20.0)
    rep = zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, airspeed_mps), lim)
    assert rep.ok, rep.message
    zagi.set_setpoints(heading_rad=math.radians(step_deg), pitch_rad=rep.pitch_rad, airspeed_mps=airspeed_mps)
    states, roll_cmds = _fly(zagi, 20.0, lambda: zagi.get_property(jp.AP_ROLL_CMD))
    t = [s.time_s for s in states]
    err = [_wrap_deg(math.degrees(s.heading_rad) - step_deg) for s in states]
    settle = _settle_time(t, err, 3.0)
    max_roll = max(abs(math.degrees(s.roll_rad)) for s in states)
    max_cmd = max(abs(math.degrees(c)) for c in roll_cmds)
    alt_dev = max(abs(s.alt_m - 300.0) for s in states)
    figures = (f"{step_deg:+.0f} deg step at {airspeed_mps} m/s, roll limit {roll_limit_deg}: settle "
               f"{settle:.2f} s, final error {err[-1]:.2f} deg, max|roll| {max_roll:.2f} deg, "
               f"max|roll cmd| {max_cmd:.3f} deg, max|dalt| {alt_dev:.2f} m")
    assert settle < 12.0, figures
    assert max(abs(e) for e in err[-int(5.0 / zagi.dt_s):]) < 1.0, figures
    assert max_cmd <= roll_limit_deg + 1e-9, figures
    assert max_roll <= roll_limit_deg, figures
    assert max_roll > roll_limit_deg - 3.0, figures  # the turn does use the available bank
    assert alt_dev < 3.0, figures  # turn compensation: no altitude lost in the turn


def test_left_and_right_turns_mirror_each_other(zagi, cruise_ic, paper_limits):
    """A symmetric airframe: +90 and -90 deg steps differ only by the propeller's torque."""
    figures = {}
    for step in (90.0, -90.0):
        rep = zagi.initialize(cruise_ic, paper_limits)
        zagi.set_setpoints(heading_rad=math.radians(step), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
        states, _ = _fly(zagi, 15.0)
        err = [_wrap_deg(math.degrees(s.heading_rad) - step) for s in states]
        sgn = math.copysign(1.0, step)
        figures[step] = (
            _settle_time([s.time_s for s in states], err, 3.0),
            max(0.0, max(e * sgn for e in err)),
            max(abs(s.alt_m - 300.0) for s in states),
        )
    (s_r, o_r, a_r), (s_l, o_l, a_l) = figures[90.0], figures[-90.0]
    text = (f"right: settle {s_r:.2f} s, overshoot {o_r:.2f} deg, max|dalt| {a_r:.2f} m; "
            f"left: settle {s_l:.2f} s, overshoot {o_l:.2f} deg, max|dalt| {a_l:.2f} m")
    assert abs(s_r - s_l) < 0.5, text
    assert o_r < 1.0 and o_l < 1.0, text
    assert abs(a_r - a_l) < 0.5, text


def test_changed_roll_limit_at_run_time(zagi, cruise_ic, paper_limits):
    rep = zagi.initialize(cruise_ic, paper_limits)
    zagi.set_limits(dataclasses.replace(paper_limits, roll_limit_rad=math.radians(12.0)))
    assert zagi.get_property(jp.AP_ROLL_LIMIT) == pytest.approx(12.0)
    zagi.set_setpoints(heading_rad=math.radians(120.0), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
    states, _ = _fly(zagi, 25.0)
    max_roll = max(abs(math.degrees(s.roll_rad)) for s in states)
    assert 10.0 < max_roll <= 12.0, f"max|roll| {max_roll:.2f} deg with a 12 deg limit"
    assert abs(_wrap_deg(math.degrees(states[-1].heading_rad) - 120.0)) < 1.0, math.degrees(states[-1].heading_rad)


@pytest.mark.parametrize(
    "start_deg, setpoint_deg",
    [(350.0, 10.0), (350.0, 370.0), (10.0, -10.0), (10.0, 710.0), (170.0, -170.0)],
)
def test_heading_wrap_turns_the_short_way(zagi, paper_limits, start_deg, setpoint_deg):
    rep = zagi.initialize(InitialConditions(52.0, 21.0, 300.0, math.radians(start_deg), 15.0), paper_limits)
    short = _wrap_deg(setpoint_deg - start_deg)  # +20 or -20
    zagi.set_setpoints(heading_rad=math.radians(setpoint_deg), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
    states, _ = _fly(zagi, 15.0)
    travelled = [_wrap_deg(math.degrees(s.heading_rad) - start_deg) for s in states]
    rolls = [math.degrees(s.roll_rad) for s in states]
    figures = (f"{start_deg} -> {setpoint_deg}: heading change range [{min(travelled):.1f}, {max(travelled):.1f}] "
               f"deg, roll range [{min(rolls):.1f}, {max(rolls):.1f}] deg, final {travelled[-1]:.2f} deg")
    assert travelled[-1] == pytest.approx(short, abs=1.0), figures
    # the short way: never more than a few degrees the other way, never far past the target
    assert min(x * math.copysign(1.0, short) for x in travelled) > -3.0, figures
    assert max(abs(x) for x in travelled) < abs(short) + 5.0, figures
    assert max(r * math.copysign(1.0, short) for r in rolls) > 5.0, figures  # banked towards the target


@pytest.mark.parametrize(
    "airspeed_mps, pitch_step_deg, absolute",
    [(15.0, 8.3, False), (15.0, -15.0, False), (20.0, 10.0, False), (20.0, -10.0, False),
     (10.0, -10.0, False), (15.0, 5.0, False),
     (10.0, -15.0, True), (15.0, -15.0, True), (20.0, -15.0, True), (20.0, 15.0, True), (15.0, 15.0, True)],
)
def test_pitch_steps_settle_without_sustained_oscillation(zagi, paper_limits, airspeed_mps, pitch_step_deg, absolute):
    rep = zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, airspeed_mps), paper_limits)
    target = pitch_step_deg if absolute else math.degrees(rep.pitch_rad) + pitch_step_deg
    target = max(-15.0, min(15.0, target))
    zagi.set_setpoints(heading_rad=0.0, pitch_rad=math.radians(target), airspeed_mps=airspeed_mps)
    states, _ = _fly(zagi, 20.0)
    t = [s.time_s for s in states]
    pitch = [math.degrees(s.pitch_rad) for s in states]
    err = [p - target for p in pitch]
    tail = pitch[-int(5.0 / zagi.dt_s):]
    settle = _settle_time(t, err, 1.0)
    sgn = math.copysign(1.0, target - math.degrees(rep.pitch_rad))
    overshoot = max(0.0, max(e * sgn for e in err))
    figures = (f"pitch {math.degrees(rep.pitch_rad):.2f} -> {target:.2f} deg at {airspeed_mps} m/s: settle "
               f"{settle:.2f} s, overshoot {overshoot:.2f} deg, last-5 s peak-to-peak {max(tail) - min(tail):.3f} deg")
    assert settle < 6.0, figures
    # overshoot within 20 % of the step (2 deg at least): large nose-down steps accelerate the
    # aircraft, and the trim moves under the loop
    assert overshoot < max(2.0, 0.2 * abs(target - math.degrees(rep.pitch_rad))), figures
    assert max(tail) - min(tail) < 0.2, figures
    assert all(math.isfinite(x) for x in pitch)


@pytest.mark.parametrize(
    "v0_mps, v1_mps", [(15.0, 20.0), (15.0, 10.0), (20.0, 10.0), (20.0, 15.0), (10.0, 15.0)],
)
def test_airspeed_steps_settle_without_sustained_oscillation(zagi, paper_limits, v0_mps, v1_mps):
    # pitch held at the starting trim pitch (the channels are independent, as in Figure 5)
    rep = zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v0_mps), paper_limits)
    zagi.set_setpoints(heading_rad=0.0, pitch_rad=rep.pitch_rad, airspeed_mps=v1_mps)
    states, throttles = _fly(zagi, 25.0, lambda: zagi.get_property(jp.THROTTLE_POS))
    t = [s.time_s for s in states]
    v = [s.airspeed_mps for s in states]
    err = [x - v1_mps for x in v]
    tail = v[-int(5.0 / zagi.dt_s):]
    settle = _settle_time(t, err, 0.5)
    sgn = math.copysign(1.0, v1_mps - v0_mps)
    overshoot = max(0.0, max(e * sgn for e in err))
    figures = (f"airspeed {v0_mps} -> {v1_mps} m/s: settle {settle:.2f} s, overshoot {overshoot:.2f} m/s, "
               f"last-5 s peak-to-peak {max(tail) - min(tail):.3f} m/s, throttle range "
               f"[{min(throttles):.2f}, {max(throttles):.2f}]")
    assert settle < 15.0, figures
    assert overshoot < 1.0, figures
    assert max(tail) - min(tail) < 0.1, figures
    assert 0.0 <= min(throttles) and max(throttles) <= 1.0, figures


def test_setpoints_beyond_limits_give_the_limits(zagi, cruise_ic, paper_limits):
    zagi.initialize(cruise_ic, paper_limits)
    # pitch far above the limit, airspeed far above the maximum, heading far away
    zagi.set_setpoints(heading_rad=math.radians(150.0), pitch_rad=math.radians(40.0), airspeed_mps=35.0)
    zagi.step()
    assert math.degrees(zagi.get_property(jp.AP_PITCH_CMD)) == pytest.approx(15.0, abs=1e-9)
    assert zagi.get_property(jp.AP_AIRSPEED_CMD) == pytest.approx(20.0, abs=1e-9)
    states, cmds = _fly(zagi, 3.0, lambda: zagi.get_property(jp.AP_ROLL_CMD))
    assert max(math.degrees(c) for c in cmds) == pytest.approx(30.0, abs=1e-9)
    # and the aircraft goes to the limit, not beyond: level the wings, check pitch and airspeed
    zagi.set_setpoints(heading_rad=states[-1].heading_rad, pitch_rad=math.radians(40.0), airspeed_mps=35.0)
    states, _ = _fly(zagi, 25.0)
    tail = states[-int(5.0 / zagi.dt_s):]
    pitch = [math.degrees(s.pitch_rad) for s in tail]
    assert max(pitch) < 15.5 and min(pitch) > 14.5, f"pitch with a 40 deg setpoint: {min(pitch):.2f}..{max(pitch):.2f}"
    # climbing at 15 deg pitch the airspeed cannot reach 20 m/s; it must not exceed it either
    assert max(s.airspeed_mps for s in states) < 20.3
    # below the minimum: the airspeed command is the minimum, and the aircraft settles there
    zagi.initialize(cruise_ic, paper_limits)
    zagi.set_setpoints(heading_rad=0.0, pitch_rad=math.radians(4.0), airspeed_mps=2.0)
    states, _ = _fly(zagi, 30.0)
    assert zagi.get_property(jp.AP_AIRSPEED_CMD) == pytest.approx(10.0, abs=1e-9)
    v_tail = [s.airspeed_mps for s in states[-int(5.0 / zagi.dt_s):]]
    assert min(v_tail) > 9.7 and max(v_tail) < 10.3, (
        f"airspeed with a 2 m/s setpoint: {min(v_tail):.2f}..{max(v_tail):.2f}"
    )
    # pitch below the negative limit
    zagi.set_setpoints(heading_rad=0.0, pitch_rad=math.radians(-60.0), airspeed_mps=15.0)
    zagi.step()
    assert math.degrees(zagi.get_property(jp.AP_PITCH_CMD)) == pytest.approx(-15.0, abs=1e-9)


def test_changed_pitch_and_airspeed_limits(zagi, cruise_ic, paper_limits):
    zagi.initialize(cruise_ic, Limits(paper_limits.roll_limit_rad, math.radians(8.0), 12.0, 17.0))
    zagi.set_setpoints(heading_rad=0.0, pitch_rad=math.radians(20.0), airspeed_mps=25.0)
    zagi.step()
    assert math.degrees(zagi.get_property(jp.AP_PITCH_CMD)) == pytest.approx(8.0, abs=1e-9)
    assert zagi.get_property(jp.AP_AIRSPEED_CMD) == pytest.approx(17.0, abs=1e-9)


def test_outer_loop_rate_setpoint_changes_stay_stable(zagi, cruise_ic, paper_limits):
    """40 Hz setpoint updates sweeping heading +-40 deg and airspeed 12..18 m/s."""
    rep = zagi.initialize(cruise_ic, paper_limits)
    worst_roll, worst_alt = 0.0, 0.0
    for k in range(int(60.0 * 40)):
        t = k / 40.0
        hdg = math.radians(40.0) * math.sin(2 * math.pi * t / 20.0)
        spd = 15.0 + 3.0 * math.sin(2 * math.pi * t / 15.0)
        zagi.set_setpoints(heading_rad=hdg, pitch_rad=rep.pitch_rad, airspeed_mps=spd)
        zagi.step_many(3)
        s = zagi.state()
        assert all(math.isfinite(v) for v in dataclasses.astuple(s)), s
        worst_roll = max(worst_roll, abs(math.degrees(s.roll_rad)))
        worst_alt = max(worst_alt, abs(s.alt_m - 300.0))
    assert worst_roll <= 30.0, f"max|roll| {worst_roll:.2f} deg"
    assert worst_alt < 60.0, f"max|dalt| {worst_alt:.1f} m"
