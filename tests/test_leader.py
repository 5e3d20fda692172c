"""The tracked point's path."""

import math

import numpy as np
import pytest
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
        chord = dist * (math.sin(0.5 * turn) / (0.5 * turn) if turn != 0.0 else 1.0)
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


_segments = st.lists(st.one_of(
    st.builds(lambda d: {"type": "straight", "duration_s": d}, st.floats(0.1, 40)),
    st.builds(lambda d, r: {"type": "turn", "duration_s": d, "course_rate_deg_s": r},
              st.floats(0.1, 40), st.floats(0.5, 30) | st.floats(-30, -0.5)),
    st.builds(lambda d, v: {"type": "climb", "duration_s": d, "vertical_speed_mps": v},
              st.floats(0.1, 40), st.floats(-10, 10)),
), max_size=4)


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
