"""The air-data escapes (aapf_pid/air_data.py: WindEstimator, wind_triangle, AlphaEstimator;
docs/equations.md section 10): hand-derived values, the triangle's identities over a wide input
space, the estimator's filter and turn, the paper's law untouched when it is off, and the
closed loop on the point mass, whose kinematics the estimate describes exactly."""

import math

import pytest
from hypothesis import given, settings, strategies as st

from aapf_pid import EscapedPID, Escapes, Gains, NonlinearPID, make_pid
from aapf_pid.air_data import WindEstimator, wind_triangle
from harness import api
from harness.config import ScenarioError, scenario_from_dict

SETTINGS = settings(max_examples=200, deadline=None)
speed = st.floats(0.0, 40.0)
wind = st.floats(-12.0, 12.0)
angle = st.floats(-math.pi, math.pi)


# --- the triangle ------------------------------------------------------------------------------


def test_triangle_golden_values_by_hand():
    # 5 m/s blowing to the right of a straight track at 15 m/s: crab into it by asin(5/15),
    # the airspeed the hypotenuse sqrt(15^2 + 5^2)
    heading, airspeed = wind_triangle(0.0, 15.0, 0.0, 5.0, 15.0)
    assert heading == pytest.approx(-math.asin(1.0 / 3.0))
    assert math.degrees(heading) == pytest.approx(-19.4712, abs=1e-4)
    assert airspeed == pytest.approx(math.sqrt(250.0))
    # a 3 m/s tailwind: the same track, 3 m/s less airspeed
    assert wind_triangle(0.0, 15.0, 3.0, 0.0, 15.0) == pytest.approx((0.0, 12.0))
    # a track 90 deg right with the wind from behind the point (along +x): the wind is across
    # that track, to its left, so the crab is to the right
    heading, airspeed = wind_triangle(math.pi / 2, 10.0, 4.0, 0.0, 12.0)
    assert heading == pytest.approx(math.pi / 2 + math.asin(4.0 / 12.0))
    assert airspeed == pytest.approx(math.hypot(10.0, 4.0))


@SETTINGS
@given(track=angle, ground=speed, va=st.floats(5.0, 40.0))
def test_triangle_in_calm_air_changes_nothing(track, ground, va):
    assert wind_triangle(track, ground, 0.0, 0.0, va) == (track, ground)


@SETTINGS
@given(track=angle, ground=speed, wx=wind, wy=wind)
def test_the_returned_air_vector_plus_the_wind_flies_the_track(track, ground, wx, wy):
    """Flown at the airspeed it returns, the heading puts the ground velocity on the track, at
    the wanted speed along it (when the wind across the track is slower than that airspeed and
    the wind along it slower than the wanted ground speed)."""
    heading, airspeed = wind_triangle(track, ground, wx, wy, 1.0)  # the crab for 1 m/s first
    heading, airspeed = wind_triangle(track, ground, wx, wy, airspeed)  # then for the speed returned
    c, s = math.cos(track), math.sin(track)
    w_along, w_perp = wx * c + wy * s, -wx * s + wy * c
    gx, gy = airspeed * math.cos(heading) + wx, airspeed * math.sin(heading) + wy
    along, across = gx * c + gy * s, -gx * s + gy * c
    if ground > w_along:
        # asin near +-1 (a crab near 90 deg) loses digits: the tolerance is of the speeds' scale
        assert across == pytest.approx(0.0, abs=1e-6)
        assert along == pytest.approx(ground, rel=1e-9, abs=1e-6)
    else:  # no airspeed is wanted along the track: the UAV only holds the crosswind
        assert airspeed == pytest.approx(abs(w_perp), abs=1e-12)


@SETTINGS
@given(track=angle, ground=speed, wx=wind, wy=wind, va=st.floats(0.0, 40.0))
def test_the_crab_is_never_beyond_90_deg(track, ground, wx, wy, va):
    heading, airspeed = wind_triangle(track, ground, wx, wy, va)
    assert abs(heading - track) <= math.pi / 2 + 1e-12 and airspeed >= 0.0


# --- the estimator -----------------------------------------------------------------------------


def test_estimator_unfiltered_is_ground_minus_air_velocity():
    est = WindEstimator(0.0)
    # heading 30 deg right of the point's course at 15 m/s, ground velocity (14, 9)
    w = est.update((14.0, 9.0, 0.0), 15.0, math.radians(30.0), 0.0, 0.025)
    assert w == pytest.approx((14.0 - 15.0 * math.cos(math.radians(30)), 9.0 - 7.5))


def test_estimator_filter_is_first_order_from_the_first_raw_value():
    est = WindEstimator(0.5)
    assert est.update((15.0, 0.0, 0.0), 15.0, 0.0, 0.0, 0.025) == (0.0, 0.0)  # starts at the raw estimate
    w = est.update((15.0, 5.0, 0.0), 15.0, 0.0, 0.0, 0.025)  # a 5 m/s step across
    a = 0.025 / 0.525
    assert w == pytest.approx((0.0, 5.0 * a))
    for _ in range(40 * 5 - 1):  # 5 s, ten time constants
        w = est.update((15.0, 5.0, 0.0), 15.0, 0.0, 0.0, 0.025)
    assert w[1] == pytest.approx(5.0 * (1.0 - (1.0 - a) ** 200)) and w[1] > 4.99
    est.reset()
    assert est.wind_mps is None


def test_estimator_holds_a_steady_wind_while_the_point_turns():
    """A wind fixed in the earth's axes seen from axes that turn at 0.2 rad/s: the filtered
    estimate follows it with no lag, because the old estimate is turned with the axes."""
    est = WindEstimator(2.0)
    wn, we, rate, dt = 3.0, -4.0, 0.2, 0.025
    for k in range(400):
        course = rate * dt * k
        c, s = math.cos(course), math.sin(course)
        wx, wy = c * wn + s * we, -s * wn + c * we
        heading_rel = 0.3  # the UAV's heading relative to the course, air velocity 15 m/s along it
        ground = (15.0 * math.cos(heading_rel) + wx, 15.0 * math.sin(heading_rel) + wy, 0.0)
        w = est.update(ground, 15.0, heading_rel, rate, dt)
        assert w == pytest.approx((wx, wy), abs=1e-9)


def test_bad_estimator_values_are_refused():
    with pytest.raises(ValueError, match="filter_s"):
        WindEstimator(-1.0)
    with pytest.raises(ValueError, match="wind_filter_s"):
        Escapes(wind_filter_s=math.inf)
    with pytest.raises(ValueError, match="wind_correction"):
        Escapes(wind_correction="vane")


# --- the law with it ---------------------------------------------------------------------------


def test_off_is_the_papers_class_whatever_the_filter():
    assert Escapes(wind_filter_s=2.0).is_paper  # nothing reads the filter with the correction off
    assert type(make_pid(Gains(), "printed", Escapes(wind_filter_s=2.0))) is NonlinearPID
    assert Escapes(wind_correction="crab").active() == ("wind_correction",)
    assert Escapes(wind_correction="triangle", wind_filter_s=2.0).active() == ("wind_correction", "wind_filter_s")


def test_the_law_needs_the_uavs_measurements_and_bad_ones_change_no_state():
    pid = EscapedPID(Gains(delta_iy=1.0), escapes=Escapes(wind_correction="triangle"))
    with pytest.raises(ValueError, match="ground_velocity_mps"):
        pid.update((1.0, 2.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.025)
    with pytest.raises(ValueError, match="finite"):
        pid.update((1.0, 2.0, 0.0), (0.0, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.025,
                   ground_velocity_mps=(math.nan, 0.0, 0.0), airspeed_mps=15.0, heading_rel_rad=0.0)
    assert pid.accumulators_ms == (0.0, 0.0, 0.0) and pid.wind_mps is None


def test_with_the_triangle_the_law_flies_its_own_setpoints_in_calm_air_and_crabs_in_wind():
    g = Gains(alpha=1.6, beta=0.4, gamma=0.7)
    esc = Escapes(airspeed_command="x_channel", heading_offset_limit_rad=0.5)
    plain = EscapedPID(g, escapes=esc)
    tri = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel", heading_offset_limit_rad=0.5,
                                        wind_correction="triangle", wind_filter_s=0.0))
    crab = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel", heading_offset_limit_rad=0.5,
                                         wind_correction="crab", wind_filter_s=0.0))
    kw = dict(leader_speed_mps=15.0, dt_s=0.025)
    p = plain.update((0.5, 1.0, 0.0), (0.0, 0.0, 0.0), **kw)
    t = tri.update((0.5, 1.0, 0.0), (0.0, 0.0, 0.0), **kw, ground_velocity_mps=(15.0, 0.0, 0.0),
                   airspeed_mps=15.0, heading_rel_rad=0.0)
    assert (t.heading_offset_rad, t.airspeed_mps) == pytest.approx((p.heading_offset_rad, p.airspeed_mps), abs=1e-12)
    # 5 m/s to the right of the course (the UAV heads along it and drifts right at 5 m/s)
    p = plain.update((0.5, 1.0, 0.0), (0.0, 0.0, 0.0), **kw)
    t = tri.update((0.5, 1.0, 0.0), (0.0, 0.0, 0.0), **kw, ground_velocity_mps=(15.0, 5.0, 0.0),
                   airspeed_mps=15.0, heading_rel_rad=0.0)
    c = crab.update((0.5, 1.0, 0.0), (0.0, 0.0, 0.0), **kw, ground_velocity_mps=(15.0, 5.0, 0.0),
                    airspeed_mps=15.0, heading_rel_rad=0.0)
    expect_heading, expect_air = wind_triangle(p.heading_offset_rad, p.airspeed_mps, 0.0, 5.0, 15.0)
    assert t.heading_offset_rad == pytest.approx(expect_heading) and t.airspeed_mps == pytest.approx(expect_air)
    assert c.heading_offset_rad == pytest.approx(expect_heading) and c.airspeed_mps == p.airspeed_mps
    assert t.heading_offset_rad < p.heading_offset_rad - 0.3  # crabbed left into the wind


# --- the scenario keys and the closed loop -------------------------------------------------------

_CROSSWIND = {"duration_s": 60, "backend": {"type": "point_mass"}, "expect": {},
              "uav": {"along_track_m": -5, "cross_track_m": -2, "airspeed_mps": 15},
              "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 5, "length_m": 30, "start_s": 20}],
              "metrics": {"window_start_s": 40},
              "controller": {"type": "aapf_pid", "alpha": 1.6, "beta": 0.43, "gamma": 0.68, "epsilon": 0.0088,
                             "delta_iy": 0.0, "delta_dy": 1.65, "airspeed_command": "x_channel",
                             "x_integral_reset": "zone_change", "heading_offset_limit_deg": 29}}


def _crosswind(**controller):
    return scenario_from_dict({**_CROSSWIND, "controller": {**_CROSSWIND["controller"], **controller}})


def test_in_a_steady_crosswind_the_triangle_removes_the_standing_lateral_error():
    """Without an integral the paper's heading loop holds a 5 m/s crosswind only with a standing
    lateral error (its V_y must make the crab); the triangle gives the crab, and the error goes."""
    off = api.run(_crosswind()).summary
    on = api.run(_crosswind(wind_correction="triangle")).summary
    assert abs(off["steady_error_y_m_end"]) > 1.5  # gamma e_y^2 ~ 15 tan(19.5 deg) = 5.3 m/s: e_y ~ 2.8 m
    assert abs(on["steady_error_y_m_end"]) < 0.2
    assert on["rms_error_y_m"] < off["rms_error_y_m"] / 5


def test_the_keys_are_validated_and_off_leaves_the_dump_as_it_was():
    assert _crosswind().hash() == _crosswind(wind_correction="none", wind_filter_s=0.5).hash()
    assert "wind_correction" not in _crosswind().canonical_dict()["controller"]
    assert _crosswind(wind_correction="triangle").hash() != _crosswind().hash()
    with pytest.raises(ScenarioError, match="wind_correction"):
        _crosswind(wind_correction="vane")
    with pytest.raises(ScenarioError, match="wind_filter_s"):
        _crosswind(wind_filter_s=-1)


# --- the same correction on the linear PID (the ablation's fair baseline) -----------------------


def test_the_linear_pid_takes_the_same_correction_and_keeps_its_dump_without_it():
    from harness.controllers import TrackingInput, build_controller

    base = {**_CROSSWIND, "controller": {"type": "linear_pid"}}
    plain = scenario_from_dict(base)
    assert not {"wind_correction", "wind_filter_s"} & set(plain.canonical_dict()["controller"])
    assert scenario_from_dict({**base, "controller": {"type": "linear_pid", "wind_correction": "none"}}).hash() \
        == plain.hash()
    tri = scenario_from_dict({**base, "controller": {"type": "linear_pid", "wind_correction": "triangle",
                                                     "wind_filter_s": 0.0}})
    loops = [build_controller(s.controller) for s in (plain, tri)]
    # the UAV heads along the course and drifts right at 5 m/s
    inp = TrackingInput((0.0, 0.5, 0.0), (0.0, 0.0, 0.0), 15.0, 0.0, (15.0, 5.0, 0.0), 15.0, 0.025, 0.0, 0.0)
    for loop in loops:
        loop.reset()
    p, t = (loop.update(inp) for loop in loops)
    heading, airspeed = wind_triangle(p.heading_offset_rad, p.airspeed_mps, 0.0, 5.0, 15.0)
    assert t.heading_offset_rad == pytest.approx(heading) and t.airspeed_mps == pytest.approx(airspeed)
    assert t.pitch_rad == p.pitch_rad and t.terms == p.terms
    # closed loop, the window over the gust's onset at 20 s: the linear PID's integral removes the
    # standing error either way; the crab shortens the transient (measured 0.60 -> 0.32 m RMS E_y)
    window = {"metrics": {"window_start_s": 15}}
    off = api.run(scenario_from_dict({**base, **window})).summary
    on = api.run(scenario_from_dict({**base, **window, "controller": {"type": "linear_pid",
                                                                       "wind_correction": "triangle"}})).summary
    assert on["rms_error_y_m"] < 0.7 * off["rms_error_y_m"]
    assert on["max_abs_error_y_m"] < off["max_abs_error_y_m"]


# --- the flight-path pitch ---------------------------------------------------------------------


def test_alpha_estimate_golden_value_and_filter():
    from aapf_pid import AlphaEstimator

    est = AlphaEstimator(0.0)
    # pitch 8 deg climbing at 1 m/s at 15 m/s: alpha = 8 deg - asin(1/15) = 8 - 3.8226 deg
    assert math.degrees(est.update(math.radians(8.0), 1.0, 15.0, 0.025)) == pytest.approx(4.1774, abs=1e-4)
    slow = AlphaEstimator(0.3)
    assert slow.update(0.1, 0.0, 15.0, 0.025) == 0.1  # from the first raw value
    assert slow.update(0.2, 0.0, 15.0, 0.025) == pytest.approx(0.1 + 0.1 * 0.025 / 0.325)
    slow.reset()
    assert slow.alpha_rad is None
    with pytest.raises(ValueError, match="pitch_reference"):
        Escapes(pitch_reference="gamma")
    with pytest.raises(ValueError, match="flight_path_filter_s"):
        Escapes(flight_path_filter_s=-0.1)


def test_flight_path_pitch_is_eq_17_plus_the_estimated_alpha_and_absolute():
    g = Gains(gamma=0.5, delta_dz=2.0)
    plain = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel"))
    fp = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel", pitch_reference="flight_path",
                                       flight_path_filter_s=0.0))
    assert fp.absolute_pitch and not plain.absolute_pitch
    assert Escapes(flight_path_filter_s=1.0).is_paper  # unread with the attitude reference
    kw = dict(leader_speed_mps=15.0, dt_s=0.025)
    p = plain.update((0.0, 0.0, 1.5), (0.0, 0.0, 0.3), **kw)
    with pytest.raises(ValueError, match="pitch_attitude_rad"):
        fp.update((0.0, 0.0, 1.5), (0.0, 0.0, 0.3), **kw, ground_velocity_mps=(15.0, 0.0, 0.5), airspeed_mps=15.0)
    f = fp.update((0.0, 0.0, 1.5), (0.0, 0.0, 0.3), **kw, ground_velocity_mps=(15.0, 0.0, 0.5), airspeed_mps=15.0,
                  pitch_attitude_rad=0.12)
    assert f.pitch_rad == pytest.approx(p.pitch_rad + 0.12 - math.asin(0.5 / 15.0))
    assert (f.heading_offset_rad, f.airspeed_mps) == (p.heading_offset_rad, p.airspeed_mps)


def test_on_jsbsim_the_flight_path_pitch_removes_the_height_error_of_the_airspeed_changes():
    """Figure 11 on the Zagi with the shipped escape set: the tail- and headwind halves move the
    airspeed to about 13 and 19 m/s, the angle of attack by 2-3 deg, which the trimmed pitch does
    not follow; the flight-path pitch does. (Were the trimmed pitch still added to the absolute
    setpoint, the UAV would climb away: this holds that too.)"""
    from harness.config import load_scenario
    from harness.core.aircraft import project_root

    shipped = load_scenario(project_root() / "scenarios" / "escape_combined.yaml")
    runs = {ref: api.run(shipped, {"aircraft": "zagi", "controller.pitch_reference": ref, "expect": {},
                                   "expect_for": {}}).summary
            for ref in ("attitude", "flight_path")}
    assert runs["flight_path"]["rms_error_z_m"] < 0.3 * runs["attitude"]["rms_error_z_m"]
    assert runs["flight_path"]["rms_error_z_m"] < 0.2


# --- the climb feed-forward ----------------------------------------------------------------------


def test_climb_feed_forward_adds_the_points_climb_rate_to_v_z_before_eq_17():
    g = Gains(gamma=0.5, delta_dz=2.0)
    plain = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel"))
    ff = EscapedPID(g, escapes=Escapes(airspeed_command="x_channel", climb_feed_forward=True))
    kw = dict(leader_speed_mps=15.0, dt_s=0.025)
    p = plain.update((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), **kw, leader_climb_rate_mps=1.5)
    f = ff.update((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), **kw, leader_climb_rate_mps=1.5)
    assert p.pitch_rad == 0.0  # on the point, the paper's field asks for no climb
    assert f.pitch_rad == pytest.approx(math.atan2(1.5, f.velocity_mps[0]))  # and this one for the point's
    assert f.velocity_mps == p.velocity_mps  # the logged field is the paper's
    assert Escapes(climb_feed_forward=True).active() == ("climb_feed_forward",)
    with pytest.raises(ValueError, match="climb_feed_forward"):
        Escapes(climb_feed_forward=1)


def test_the_loop_feeds_the_points_climb_rate_from_the_error_rate_and_the_uavs_own():
    from harness.controllers import TrackingInput, build_controller

    sc = _crosswind(climb_feed_forward=True, gamma=0.0, delta_dy=0.0)
    loop = build_controller(sc.controller)
    loop.reset()
    # the point climbs at 2 m/s, the UAV at 0.5 m/s: de_z/dt = 1.5, the UAV's own 0.5 (up)
    cmd = loop.update(TrackingInput((0.0, 0.0, 0.0), (0.0, 0.0, 1.5), 15.0, 0.0, (15.0, 0.0, 0.5), 15.0, 0.025,
                                    0.0, 0.0))
    v_x = cmd.terms[0]
    v_z = 1.5 * sc.controller.delta_dz  # the D term on the error rate (eq. 15), then the point's 2 m/s
    assert cmd.pitch_rad == pytest.approx(math.atan2(v_z + 2.0, v_x))


# --- the flight-path pitch bounded by the pitch limit, with conditional integration ----------------

_LIMIT_RAD = math.radians(15.0)
# a 3 m/s downdraft: the UAV sinks at 3 m/s with its nose 15 deg up at 15 m/s, so the estimated
# angle of attack is 15 deg + asin(3/15) = 26.5 deg, and the point is 20 m above it
_DOWNDRAFT = dict(ground_velocity_mps=(15.0, 0.0, -3.0), airspeed_mps=15.0, pitch_attitude_rad=_LIMIT_RAD)
_GENTLE = dict(ground_velocity_mps=(15.0, 0.0, 0.2), airspeed_mps=15.0, pitch_attitude_rad=0.08)


def _aapf_fp(bound):
    return EscapedPID(Gains(gamma=0.5, delta_dz=2.0), escapes=Escapes(airspeed_command="x_channel",
                      pitch_reference="flight_path", flight_path_filter_s=0.0), pitch_max_rad=bound)


def _linear_fp(bound_deg):
    from harness.backends.base import Limits
    from harness.controllers.linear_pid import LinearPidConfig, LinearPidLoop

    limits = Limits(roll_limit_rad=math.radians(30.0), pitch_limit_rad=math.radians(bound_deg),
                    airspeed_min_mps=10.0, airspeed_max_mps=20.0)
    return LinearPidLoop(LinearPidConfig(type="linear_pid", pitch_reference="flight_path",
                                         flight_path_filter_s=0.0), limits)


def _linear_input(error_m, own):
    from harness.controllers.base import TrackingInput

    return TrackingInput(error_m, (0.0, 0.0, 0.0), 15.0, 0.0, own["ground_velocity_mps"], own["airspeed_mps"], 0.025,
                         0.0, own["pitch_attitude_rad"])


def test_flight_path_pitch_is_held_at_the_limit_and_its_z_integral_frozen_aapf():
    pid = _aapf_fp(_LIMIT_RAD)
    accs = []
    for _ in range(200):
        out = pid.update((0.0, 0.0, 20.0), (0.0, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.025, **_DOWNDRAFT)
        assert out.pitch_rad == _LIMIT_RAD
        accs.append(pid.accumulators_ms[2])
    assert accs[-1] == accs[0] == 0.0  # never advanced while the bound held the setpoint
    free = _aapf_fp(None)
    f = free.update((0.0, 0.0, 20.0), (0.0, 0.0, 0.0), leader_speed_mps=15.0, dt_s=0.025, **_DOWNDRAFT)
    assert f.pitch_rad > _LIMIT_RAD and free.accumulators_ms[2] == pytest.approx(20.0 * 0.025)


def test_flight_path_pitch_is_held_at_the_limit_and_its_z_integral_frozen_linear_pid():
    loop = _linear_fp(15.0)
    for _ in range(200):
        cmd = loop.update(_linear_input((0.0, 0.0, 20.0), _DOWNDRAFT))
        assert cmd.pitch_rad == pytest.approx(_LIMIT_RAD, abs=1e-15)
    assert loop._law.accumulators_ms[2] == 0.0


def test_below_the_limit_the_bound_changes_nothing_for_either_law():
    bounded, free = _aapf_fp(_LIMIT_RAD), _aapf_fp(None)
    lin_b, lin_free = _linear_fp(15.0), _linear_fp(89.0)
    for k in range(100):
        e = (0.5, -0.3, 0.8 * math.sin(0.1 * k))
        kw = dict(leader_speed_mps=15.0, dt_s=0.025, **_GENTLE)
        assert bounded.update(e, (0.0, 0.0, 0.1), **kw) == free.update(e, (0.0, 0.0, 0.1), **kw)
        a, b = lin_b.update(_linear_input(e, _GENTLE)), lin_free.update(_linear_input(e, _GENTLE))
        assert abs(a.pitch_rad) < _LIMIT_RAD and a == b
    assert bounded.accumulators_ms == free.accumulators_ms
