"""The tracked point's path."""

import math

import numpy as np
import pytest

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
