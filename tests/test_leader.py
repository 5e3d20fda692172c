"""The tracked point's path."""

import math

import numpy as np
import pytest
from _path_strategies import segments as _segments
from hypothesis import given, settings, strategies as st

from harness.config.scenario import Leader
from harness.sim.leader import LeaderPath


def test_straight_with_ramp_covers_the_integral_of_the_speed():
    leader = Leader(alt_m=100, course_deg=0, speed={"initial_mps": 5, "final_mps": 15, "ramp_s": 2})
    traj = LeaderPath(leader).sample(np.arange(0, 10.01, 0.025))
    # 2 s ramp 5 -> 15 m/s covers 20 m, then 15 m/s for 8 s: 140 m.
    assert traj.north_m[-1] == pytest.approx(140.0, abs=1e-9)
    assert np.allclose(traj.east_m, 0.0)
    assert traj.speed_mps[0] == 5 and traj.speed_mps[-1] == 15


def test_constant_turn_lies_on_its_circle():
    rate_deg = 6.0
    turn = {"type": "turn", "duration_s": 60, "course_rate_deg_s": rate_deg}
    leader = Leader(alt_m=100, course_deg=0, segments=[turn])
    traj = LeaderPath(leader).sample(np.arange(0, 60.01, 0.025))
    radius = 15.0 / math.radians(rate_deg)
    # Turning right from north at the origin: the centre is due east at one radius.
    dist = np.hypot(traj.north_m - 0.0, traj.east_m - radius)
    assert np.max(np.abs(dist - radius)) < 1e-6
    assert math.degrees(traj.course_rad[-1]) == pytest.approx(360.0)
    assert traj.course_rate_radps[10] == pytest.approx(math.radians(rate_deg))


def test_climb_then_straight():
    leader = Leader(alt_m=100, segments=[{"type": "climb", "duration_s": 10, "vertical_speed_mps": 2}])
    traj = LeaderPath(leader).sample(np.arange(0, 20.01, 0.5))
    assert traj.alt_m[-1] == pytest.approx(120.0)
    assert traj.vertical_speed_mps[0] == 2 and traj.vertical_speed_mps[-1] == 0
    # A segment boundary between samples is honoured exactly.
    traj2 = LeaderPath(leader).sample(np.array([0.0, 7.3, 13.1]))
    assert traj2.alt_m[1] == pytest.approx(114.6) and traj2.alt_m[2] == pytest.approx(120.0)


def _reference_sample(path: LeaderPath, times: np.ndarray) -> dict[str, np.ndarray]:
    """``LeaderPath.sample`` as it was written before it was made fast: through the path's own
    ``speed_mps``, ``course_rad`` and ``piece_at`` at every step."""
    t_end = float(times[-1]) if len(times) else 0.0
    grid = sorted(set(times.tolist()) | set(path.breakpoints(t_end)))
    n = e = 0.0
    alt = path.leader.alt_m
    pos = {0.0: (n, e, alt)}
    prev = 0.0
    for t in grid:
        if t <= prev:
            continue
        h = t - prev
        _, _, rate, vz, curvature = path.piece_at(prev + 0.5 * h)
        dist = 0.5 * (path.speed_mps(prev) + path.speed_mps(t)) * h
        turn = rate * h if curvature == 0.0 else curvature * dist
        chord = dist * (math.sin(0.5 * turn) / (0.5 * turn) if 0.5 * turn != 0.0 else 1.0)
        mid = path.course_rad(prev) + 0.5 * turn
        n += chord * math.cos(mid)
        e += chord * math.sin(mid)
        alt += vz * h
        pos[t] = (n, e, alt)
        prev = t
    pieces = [path.piece_at(t) for t in times]
    return {
        "north_m": np.array([pos[t][0] for t in times]) + path.leader.north_m,
        "east_m": np.array([pos[t][1] for t in times]) + path.leader.east_m,
        "alt_m": np.array([pos[t][2] for t in times]),
        "course_rad": np.array([path.course_rad(t) for t in times]),
        "speed_mps": np.array([path.speed_mps(t) for t in times]),
        "course_rate_radps": np.array([p[2] if p[4] == 0.0 else p[4] * path.speed_mps(t)
                                       for p, t in zip(pieces, times)]),
        "vertical_speed_mps": np.array([p[3] for p in pieces]),
    }


@settings(max_examples=60, deadline=None)
@given(segments=_segments, course=st.floats(-400, 400), v0=st.floats(8, 25), v1=st.floats(8, 25),
       ramp=st.floats(0, 60), rate_hz=st.sampled_from([10.0, 40.0, 50.0]), duration=st.floats(1, 120))
def test_the_fast_sampling_is_the_plain_integration_bit_for_bit(segments, course, v0, v1, ramp, rate_hz, duration):
    leader = Leader(course_deg=course, north_m=12.5, east_m=-3.0, segments=segments,
                    speed={"initial_mps": v0, "final_mps": v1, "ramp_s": ramp})
    path = LeaderPath(leader)
    times = np.arange(int(duration * rate_hz) + 1) / rate_hz
    got = path.sample(times)
    for name, want in _reference_sample(path, times).items():
        assert getattr(got, name).tobytes() == want.tobytes(), name


# --- turns by radius and orbits: the course grows with the arc length ------------------------


def _circle_error_m(traj, centre_n_m: float, centre_e_m: float, radius_m: float, mask=slice(None)) -> float:
    dist = np.hypot(traj.north_m[mask] - centre_n_m, traj.east_m[mask] - centre_e_m)
    return float(np.max(np.abs(dist - radius_m)))


def test_a_turn_by_radius_at_constant_speed_traces_its_circle():
    radius_m, speed_mps = 150.0, 15.0
    turn = {"type": "turn", "duration_s": 60, "radius_m": radius_m}
    leader = Leader(alt_m=100, course_deg=0, segments=[turn])
    traj = LeaderPath(leader).sample(np.arange(0, 60.01, 0.025))
    # From north at the origin, turning right: the centre is one radius due east.
    assert _circle_error_m(traj, 0.0, radius_m, radius_m) < 1e-6
    assert traj.course_rate_radps[10] == pytest.approx(speed_mps / radius_m, rel=1e-12)
    # 60 s at 15 m/s is 900 m of arc, 6 rad of course.
    assert traj.course_rad[-1] == pytest.approx(900.0 / radius_m, rel=1e-12)


def test_a_turn_by_radius_holds_its_radius_through_the_speed_ramp():
    """The same circle at 5 m/s as at 25 m/s: the rate is speed / radius at every instant."""
    radius_m = 150.0
    leader = Leader(alt_m=100, course_deg=90, speed={"initial_mps": 5, "final_mps": 25, "ramp_s": 40},
                    segments=[{"type": "turn", "duration_s": 80, "radius_m": radius_m, "direction": "left"}])
    traj = LeaderPath(leader).sample(np.arange(0, 80.01, 0.025))
    # Flying east, turning left: the centre is one radius due north.
    assert _circle_error_m(traj, radius_m, 0.0, radius_m) < 1e-6
    # the rate at 80 s is the straight flight's after the turn
    assert np.allclose(traj.course_rate_radps[:-1], -traj.speed_mps[:-1] / radius_m, rtol=1e-12, atol=0)
    # The ramp's distance, 0.5 (5 + 25) 40 = 600 m, then 25 m/s for 40 s.
    assert traj.course_rad[-1] == pytest.approx(math.pi / 2 - (600.0 + 1000.0) / radius_m, rel=1e-12)
    # The rate sugar at the same nominal 15 m/s rate does not hold it: the radius moves with the speed.
    rate = {"type": "turn", "duration_s": 80, "course_rate_deg_s": -math.degrees(15.0 / radius_m)}
    by_rate = LeaderPath(leader.model_copy(update={"segments": (type(leader.segments[0])(**rate),)})).sample(
        np.arange(0, 80.01, 0.025))
    assert _circle_error_m(by_rate, radius_m, 0.0, radius_m) > 10.0


def test_the_side_by_direction_or_by_sign_is_the_same_turn():
    times = np.arange(0, 30.01, 0.1)
    signed = LeaderPath(Leader(segments=[{"type": "turn", "duration_s": 30, "radius_m": -80}])).sample(times)
    named = LeaderPath(Leader(segments=[{"type": "turn", "duration_s": 30, "radius_m": 80,
                                         "direction": "left"}])).sample(times)
    assert signed.east_m.tobytes() == named.east_m.tobytes() and signed.north_m.tobytes() == named.north_m.tobytes()
    assert signed.east_m[-1] < 0.0  # turning left from north: west


def test_an_orbit_closes_after_one_turn_and_then_flies_straight_on():
    radius_m, speed_mps = 150.0, 15.0
    leader = Leader(north_m=100, east_m=-50, course_deg=30, speed={"initial_mps": speed_mps, "final_mps": speed_mps},
                    segments=[{"type": "straight", "duration_s": 10},
                              {"type": "orbit", "radius_m": radius_m, "direction": "left", "turns": 1}])
    path = LeaderPath(leader)
    t_end_s = 10.0 + 2.0 * math.pi * radius_m / speed_mps
    assert path.breakpoints(1e9) == [10.0, pytest.approx(t_end_s, rel=1e-14)]
    times = np.array([10.0, 10.0 + 0.25 * (t_end_s - 10.0), t_end_s, t_end_s + 10.0])
    traj = path.sample(np.concatenate([np.arange(0, 10, 0.025), times]))
    n0, e0, n1, e1 = traj.north_m[-4], traj.east_m[-4], traj.north_m[-2], traj.east_m[-2]
    assert math.hypot(n1 - n0, e1 - e0) < 1e-6
    assert traj.course_rad[-2] - traj.course_rad[-4] == pytest.approx(-2.0 * math.pi, abs=1e-12)
    # A quarter of the way: a quarter turn left of 30 deg about the centre on the left.
    course0 = math.radians(30.0)
    centre_n, centre_e = n0 + radius_m * math.sin(course0), e0 - radius_m * math.cos(course0)
    assert _circle_error_m(traj, centre_n, centre_e, radius_m, slice(-4, -1)) < 1e-6
    assert traj.course_rad[-3] == pytest.approx(course0 - math.pi / 2, abs=1e-12)
    # After it, straight on at the entry course, 150 m further along it.
    assert traj.course_rate_radps[-1] == 0.0
    assert traj.north_m[-1] - n1 == pytest.approx(150.0 * math.cos(course0), abs=1e-6)


def test_an_orbit_by_turns_closes_through_the_speed_ramp_too():
    """Two turns flown while the speed ramps 8 -> 20 m/s: the end time solves the ramp's
    distance, 2 x 2 pi 100 m, and the point is back where it entered."""
    leader = Leader(speed={"initial_mps": 8, "final_mps": 20, "ramp_s": 50},
                    segments=[{"type": "orbit", "radius_m": 100, "turns": 2}])
    path = LeaderPath(leader)
    (t_end_s,) = path.breakpoints(1e9)[-1:]
    # 0.5 (8 + 20) 50 = 700 m in the ramp; the rest, 400 pi - 700 m, at 20 m/s.
    assert t_end_s == pytest.approx(50.0 + (400.0 * math.pi - 700.0) / 20.0, rel=1e-13)
    traj = path.sample(np.append(np.arange(0, t_end_s, 0.025), t_end_s))
    assert math.hypot(traj.north_m[-1], traj.east_m[-1]) < 1e-6
    assert _circle_error_m(traj, 0.0, 100.0, 100.0) < 1e-6
    assert traj.course_rad[-1] == pytest.approx(4.0 * math.pi, rel=1e-12)


def test_an_orbit_for_a_duration_about_the_centre_the_route_gives():
    leader = Leader(speed={"initial_mps": 12, "final_mps": 12},
                    segments=[{"type": "straight", "duration_s": 5},
                              {"type": "orbit", "radius_m": 60, "duration_s": 20}])
    traj = LeaderPath(leader).sample(np.arange(0, 30.01, 0.05))
    inside = (traj.time_s >= 5) & (traj.time_s <= 25)
    assert _circle_error_m(traj, 60.0, 60.0, 60.0, inside) < 1e-6  # 60 m ahead, then 60 m to the right
    assert traj.course_rad[-1] == pytest.approx(20.0 * 12.0 / 60.0, rel=1e-12)
    # the same centre given: the same pieces, so the same flight
    given = leader.model_copy(update={"segments": (leader.segments[0], leader.segments[1].model_copy(
        update={"centre_north_m": 60.0, "centre_east_m": 60.0}))})
    same = LeaderPath(given).sample(np.arange(0, 30.01, 0.05))
    assert np.array_equal(same.north_m, traj.north_m) and np.array_equal(same.course_rad, traj.course_rad)


def test_an_orbit_about_a_given_centre_is_joined_by_a_turn_and_its_tangent():
    """From north at the origin, a right orbit of 100 m about (0, 500): the turn's circle is
    centred at (0, 100), so the join is a quarter turn right (157.1 m, course 90 deg) then 400 m
    east, reaching (100, 500), the top of the orbit, heading east; then one full circle."""
    leader = Leader(speed={"initial_mps": 10, "final_mps": 10},
                    segments=[{"type": "orbit", "radius_m": 100, "turns": 1,
                               "centre_north_m": 0, "centre_east_m": 500}])
    path = LeaderPath(leader)
    join_s = (100.0 * math.pi / 2 + 400.0) / 10.0
    assert path.breakpoints(1e6)[:2] == pytest.approx([100.0 * math.pi / 2 / 10.0, join_s], rel=1e-12)
    end_s = join_s + 2.0 * math.pi * 100.0 / 10.0
    times = np.append(np.arange(0, end_s, 0.05), end_s)
    traj = path.sample(times)
    joined = traj.time_s >= join_s
    assert _circle_error_m(traj, 0.0, 500.0, 100.0, joined) < 1e-6
    assert _circle_error_m(traj, 0.0, 100.0, 100.0, traj.time_s <= join_s - 40.0) < 1e-6  # the first turn
    k = int(np.searchsorted(traj.time_s, join_s))
    assert (traj.north_m[k], traj.east_m[k]) == pytest.approx((100.0, 500.0), abs=0.6)  # within a step of it
    assert traj.course_rad[-1] == pytest.approx(math.pi / 2 + 2.0 * math.pi, rel=1e-12)
    # continuous: no step longer than the distance flown in it
    assert np.max(np.hypot(np.diff(traj.north_m), np.diff(traj.east_m))) <= 10.0 * 0.05 + 1e-9


@settings(max_examples=40, deadline=None)
@given(north=st.floats(-2000, 2000), east=st.floats(-2000, 2000), radius=st.floats(60, 500),
       left=st.booleans(), course=st.floats(-360, 360), v0=st.floats(8, 25), v1=st.floats(8, 25),
       ramp=st.floats(0, 30), lead_s=st.floats(0, 20))
def test_an_orbit_about_any_given_centre_stays_on_its_circle_once_joined(north, east, radius, left, course, v0, v1,
                                                                        ramp, lead_s):
    segments = ([{"type": "straight", "duration_s": lead_s}] if lead_s > 0 else []) + [
        {"type": "orbit", "radius_m": radius, "direction": "left" if left else "right", "turns": 1,
         "centre_north_m": north, "centre_east_m": east}]
    leader = Leader(course_deg=course, speed={"initial_mps": v0, "final_mps": v1, "ramp_s": ramp},
                    segments=segments)
    path = LeaderPath(leader)
    pieces = path._pieces
    join_s, end_s = pieces[-2].t0_s, pieces[-2].t1_s  # the loiter is the last piece before straight on
    times = np.append(np.arange(0, end_s, 0.1), [join_s, end_s])
    traj = path.sample(np.unique(times))
    joined = traj.time_s >= join_s
    assert _circle_error_m(traj, north, east, radius, joined) < 1e-6 * max(1.0, math.hypot(north, east) / 100.0)
    # one full turn of course on the circle
    on = traj.course_rad[joined]
    assert abs(on[-1] - on[0]) == pytest.approx(2.0 * math.pi, rel=1e-9)


# The time-parametrised turn as it flew before turns by radius existed: the sha256 of the
# sampled arrays' bytes and a few values, printed by the code of that time.
_GOLDEN_RATE_ROUTES = {
    "turn_yaml": (
        {"alt_m": 150, "course_deg": 0, "speed": {"initial_mps": 10, "final_mps": 15, "ramp_s": 2},
         "segments": [{"type": "straight", "duration_s": 30},
                      {"type": "turn", "duration_s": 60, "course_rate_deg_s": 6}]},
        "3b2e33c471f686e88adee2243b86aa039c74a8a4924fcfe7963a01601060301b",
        {2000: (569.0490014699118, 214.8591731740587, 150.0, 2.0943951023931957),
         4000: (595.0000000000175, 1.7021104672548414e-13, 150.0, 6.283185307179587)}),
    "mixed": (
        {"alt_m": 120, "course_deg": 37.5, "north_m": 12.5, "east_m": -3.0,
         "speed": {"initial_mps": 8, "final_mps": 21, "ramp_s": 13.7},
         "segments": [{"type": "turn", "duration_s": 7.3, "course_rate_deg_s": -8},
                      {"type": "climb", "duration_s": 5.1, "vertical_speed_mps": 1.7},
                      {"type": "turn", "duration_s": 11.9, "course_rate_deg_s": 3.3},
                      {"type": "straight", "duration_s": 4}]},
        "63be32057043a8450fca330b1af2ea991e131fdb641edcaf622fe72cbce3937f",
        {400: (133.25517970088293, -11.188128740686718, 124.59000000000043, -0.36477381366681494),
         2000: (931.4394517655983, 137.80858101995176, 128.67000000000058, 0.32061698359135815)}),
}


@pytest.mark.parametrize("name", sorted(_GOLDEN_RATE_ROUTES))
def test_a_turn_by_course_rate_flies_as_it_always_did(name):
    import hashlib

    route, digest, values = _GOLDEN_RATE_ROUTES[name]
    traj = LeaderPath(Leader(**route)).sample(np.arange(0, 4001) / 40.0)
    h = hashlib.sha256()
    for f in ("time_s", "north_m", "east_m", "alt_m", "course_rad", "speed_mps", "course_rate_radps",
              "vertical_speed_mps"):
        h.update(getattr(traj, f).tobytes())
    for i, (n, e, alt, course) in values.items():
        assert (traj.north_m[i], traj.east_m[i], traj.alt_m[i], traj.course_rad[i]) == (n, e, alt, course)
    assert h.hexdigest() == digest


@settings(max_examples=60, deadline=None)
@given(v0=st.floats(5, 30), v1=st.floats(5, 30), ramp=st.floats(0, 60), radius=st.floats(60, 3000),
       left=st.booleans(), course=st.floats(-360, 360), duration=st.floats(1, 120))
def test_a_turn_by_radius_stays_on_its_circle_at_any_speed(v0, v1, ramp, radius, left, course, duration):
    """Over speeds, ramps and radii: every sample on the circle tangent to the entry course,
    and the course the entry's plus the arc flown over the radius."""
    leader = Leader(course_deg=course, speed={"initial_mps": v0, "final_mps": v1, "ramp_s": ramp},
                    segments=[{"type": "turn", "duration_s": duration, "radius_m": radius,
                               "direction": "left" if left else "right"}])
    times = np.append(np.arange(0, duration, 0.05), duration)
    traj = LeaderPath(leader).sample(times)
    signed = -radius if left else radius
    c0 = math.radians(course)
    centre_n, centre_e = -signed * math.sin(c0), signed * math.cos(c0)
    assert _circle_error_m(traj, centre_n, centre_e, radius) < 1e-6 * max(1.0, radius / 100.0)
    t_ramp = np.minimum(times, ramp)
    # the ramp's distance, written so that a ramp of 1e-309 s does not overflow
    arc = v0 * t_ramp + 0.5 * (v1 - v0) * t_ramp * (t_ramp / ramp) + v1 * (times - t_ramp) if ramp > 0 else v1 * times
    assert np.allclose(traj.course_rad, c0 + arc / signed, rtol=0, atol=1e-9)


@pytest.mark.parametrize("segments, message", [
    ([{"type": "turn", "duration_s": 5, "radius_m": 0}],
     "leader.segments.0.radius_m: must be within 1-100000 m either way (the sign gives the side), got 0"),
    ([{"type": "turn", "duration_s": 5, "radius_m": 20}],
     "leader.segments.0.radius_m: turns at 43 deg/s at the point's fastest speed 15 m/s, beyond 30 deg/s, got 20.0"),
    ([{"type": "turn", "duration_s": 5, "radius_m": -150, "direction": "left"}],
     "leader.segments.0.radius_m: negative with direction: left; give the side once, got -150.0"),
    ([{"type": "turn", "duration_s": 5}],
     "leader.segments.0.radius_m: a turn takes one of course_rate_deg_s and radius_m, got None"),
    ([{"type": "turn", "duration_s": 5, "radius_m": 150, "course_rate_deg_s": 3}],
     "leader.segments.0.radius_m: a turn takes one of course_rate_deg_s and radius_m, got 150.0"),
    ([{"type": "orbit", "radius_m": 150}],
     "leader.segments.0.turns: an orbit takes one of duration_s and turns, got None"),
    ([{"type": "orbit", "radius_m": 150, "turns": 0}],
     "leader.segments.0.turns: Input should be greater than 0, got 0"),
    ([{"type": "orbit", "radius_m": 150, "turns": 1, "centre_north_m": 3}],
     "leader.segments.0.centre_east_m: give centre_north_m and centre_east_m together, got None"),
    ([{"type": "orbit", "radius_m": 150, "turns": 1, "centre_north_m": 3e5, "centre_east_m": 0}],
     "leader.segments.0.centre_north_m: Input should be less than or equal to 100000, got 300000"),
    ([{"type": "orbit", "radius_m": 150, "direction": "up", "turns": 1}], "leader.segments.0.direction"),
])
def test_a_bad_turn_or_orbit_is_refused_in_one_line_naming_the_field(segments, message):
    _refused(segments, message)


def test_an_orbit_about_a_centre_the_point_stops_before_is_refused_naming_it():
    """A centre 1 km away while the point ramps to a stop in 10 s (75 m flown): never reached,
    naming the centre; without one the orbit begins at once and is refused as unending. At a
    steady 15 m/s the same centre is joined."""
    stop = {"initial_mps": 15, "final_mps": 0, "ramp_s": 10}
    _refused([{"type": "orbit", "radius_m": 150, "turns": 1, "centre_north_m": 1000, "centre_east_m": 0}],
             "leader.segments.0.centre_north_m: never reached: the point stops (speed.final_mps 0) on its way to "
             "the circle, got (1000.0, 0.0)", stop)
    _refused([{"type": "orbit", "radius_m": 150, "turns": 1}],
             "leader.segments.0.turns: never completes: the point stops (speed.final_mps 0) before, got 1.0", stop)
    from harness.config import scenario_from_dict

    flown = {"type": "orbit", "radius_m": 150, "duration_s": 60, "centre_north_m": 1000, "centre_east_m": 0}
    assert scenario_from_dict({"duration_s": 150, "leader": {"segments": [flown]}}).leader.segments[0].centre_north_m


def _refused(segments, message, speed=None):
    from harness.config import ScenarioError, scenario_from_dict

    speed = speed or {"initial_mps": 15, "final_mps": 15}
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict({"leader": {"speed": speed, "segments": segments}})
    assert str(err.value).startswith(message) and "\n" not in str(err.value)


def test_an_orbit_by_turns_that_never_ends_is_refused():
    from harness.config import ScenarioError, scenario_from_dict

    with pytest.raises(ScenarioError, match=r"^leader.segments.1.turns: never completes"):
        scenario_from_dict({"leader": {"speed": {"initial_mps": 15, "final_mps": 0, "ramp_s": 10},
                                       "segments": [{"type": "straight", "duration_s": 1},
                                                    {"type": "orbit", "radius_m": 150, "turns": 1}]},
                            "speeds": "adapt"})
