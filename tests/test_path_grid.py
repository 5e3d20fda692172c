"""The path sampled on a whole grid at once (harness.core.path_grid) is the one-by-one
sampling, bit for bit: turns by rate and by radius, climbs, orbits about the point and about a
given centre, speed ramps from a standstill, repeated times."""

import dataclasses
import math

import numpy as np
import pytest
from _path_strategies import segments as _segments
from hypothesis import given, settings, strategies as st

from harness.config.scenario import Leader
from harness.core.path import Piece
from harness.core.path_grid import chained
from harness.sim.leader import LeaderPath

_with_centres = st.lists(st.one_of(
    _segments.map(lambda s: s[0] if s else {"type": "straight", "duration_s": 1.0}),
    st.builds(lambda n, r, cn, ce, d: {"type": "orbit", "radius_m": r, "turns": n, "centre_north_m": cn,
                                       "centre_east_m": ce, "direction": d},
              st.floats(0.05, 1), st.floats(60, 300), st.floats(-2000, 2000), st.floats(-2000, 2000),
              st.sampled_from(["left", "right"])),
), max_size=4)


@settings(max_examples=80, deadline=None)
@given(segments=_with_centres, course=st.floats(-400, 400), v0=st.floats(0, 25), v1=st.floats(1, 25),
       ramp=st.one_of(st.just(0.0), st.floats(1e-3, 60)), rate_hz=st.sampled_from([10.0, 40.0, 120.0]),
       duration=st.floats(0.01, 200), extra=st.lists(st.floats(0, 200), max_size=5))
def test_the_grid_sampling_is_the_one_by_one_sampling_bit_for_bit(segments, course, v0, v1, ramp, rate_hz, duration,
                                                                  extra):
    leader = Leader(course_deg=course, north_m=-7.0, east_m=3.5, segments=segments,
                    speed={"initial_mps": v0, "final_mps": v1, "ramp_s": ramp})
    path = LeaderPath(leader)
    times = np.sort(np.concatenate((np.arange(int(duration * rate_hz) + 1) / rate_hz, extra)))  # repeats too
    assert chained(path._pieces)
    got, want = path._sample_grid(times), path._sample_plain(times)
    for f in dataclasses.fields(got):
        assert getattr(got, f.name).tobytes() == getattr(want, f.name).tobytes(), f.name


def test_unsorted_or_negative_times_are_sampled_one_by_one():
    path = LeaderPath(Leader(segments=[{"type": "turn", "duration_s": 5.0, "course_rate_deg_s": 10.0}]))
    times = np.array([3.0, 1.0, 2.0])
    got = path.sample(times)
    assert got.course_rad.tolist() == [path.course_rad(t) for t in times.tolist()]
    with pytest.raises(KeyError):  # a time before the start is not on the path's grid
        path.sample(np.array([-1.0, 0.0]))
    assert not chained([Piece(0.0, 2.0, 0.0, 0.0), Piece(1.0, math.inf, 0.0, 0.0)])  # overlapping pieces
