"""The gust profile against the MIL-F-8785C 1-cosine formula."""

import math

import pytest
from hypothesis import given, strategies as st

from harness.config.scenario import Gust
from harness.wind import WindState
from harness.wind.one_minus_cosine import GustField, gust_unit_vector_ned, one_minus_cosine, reversal

ORIGIN = (0.0, 0.0, -150.0)  # a gust does not read the position


@given(d=st.floats(0, 100), vm=st.floats(0, 20), dm=st.floats(1, 200))
def test_one_minus_cosine_matches_the_standard(d, vm, dm):
    expected = vm / 2 * (1 - math.cos(math.pi * d / dm)) if d <= dm else vm
    assert one_minus_cosine(d, vm, dm) == pytest.approx(expected, abs=1e-12)


def test_one_minus_cosine_golden_points():
    # Half way into the gust the velocity is Vm/2; a quarter in, Vm/2 (1 - cos(pi/4)).
    assert one_minus_cosine(15.0, 5.0, 30.0) == pytest.approx(2.5)
    assert one_minus_cosine(7.5, 5.0, 30.0) == pytest.approx(2.5 * (1 - math.sqrt(0.5)))
    assert one_minus_cosine(-1.0, 5.0, 30.0) == 0.0
    assert one_minus_cosine(31.0, 5.0, 30.0) == 5.0


def test_reversal_goes_from_plus_to_minus_vm_through_zero():
    assert reversal(0.0, 5.0, 30.0) == 5.0
    assert reversal(15.0, 5.0, 30.0) == pytest.approx(0.0, abs=1e-12)
    assert reversal(30.0, 5.0, 30.0) == -5.0
    # The reversal is the 1-cosine shape of amplitude 2 Vm, subtracted from Vm.
    for d in (3.0, 11.0, 22.0):
        assert reversal(d, 5.0, 30.0) == pytest.approx(5.0 - one_minus_cosine(d, 10.0, 30.0))


@pytest.mark.parametrize(
    "direction,course_deg,expected",
    [
        ("lateral_from_left", 0.0, (0.0, 1.0, 0.0)),  # north-bound: from the west, blows east
        ("lateral_from_left", 90.0, (-1.0, 0.0, 0.0)),  # east-bound: from the north, blows south
        ("lateral_from_right", 0.0, (0.0, -1.0, 0.0)),
        ("tailwind", 0.0, (1.0, 0.0, 0.0)),
        ("headwind", 90.0, (0.0, -1.0, 0.0)),
        ("updraft", 37.0, (0.0, 0.0, -1.0)),
    ],
)
def test_named_directions_relative_to_the_course(direction, course_deg, expected):
    got = gust_unit_vector_ned(direction, None, math.radians(course_deg))
    assert got == pytest.approx(expected, abs=1e-12)


def test_gust_field_follows_the_distance_flown_and_reverses():
    g = Gust(direction="lateral_from_left", amplitude_mps=5.0, length_m=30.0, start_s=1.0, reverse_s=4.0)
    field = GustField([g], lambda t: 0.0)
    dt, v = 0.01, 15.0
    samples = {}
    for k in range(700):
        t = k * dt
        samples[round(t, 6)] = field.advance(WindState(t, dt, ORIGIN, v))
    assert samples[0.5] == (0.0, 0.0, 0.0)
    # 1 s after the start the aircraft has flown 15 m into it: half of Vm.
    assert samples[2.0][1] == pytest.approx(2.5, abs=1e-9)
    assert samples[3.5][1] == pytest.approx(5.0)
    # 1 s into the reversal (15 m of 30 m): zero; 2 s in: -Vm.
    assert samples[5.0][1] == pytest.approx(0.0, abs=1e-9)
    assert samples[6.5][1] == pytest.approx(-5.0)
    assert all(s[0] == 0.0 and s[2] == 0.0 for s in samples.values())


def test_gust_direction_is_frozen_at_its_start():
    g = Gust(direction="tailwind", amplitude_mps=3.0, length_m=1.0, start_s=0.0)
    field = GustField([g], lambda t: math.radians(90.0) if t >= 0 else 0.0)
    for k in range(100):
        w = field.advance(WindState(k * 0.01, 0.01, ORIGIN, 15.0))
    assert w == pytest.approx((0.0, 3.0, 0.0), abs=1e-12)


def test_several_gusts_add_up():
    gs = [Gust(direction="tailwind", amplitude_mps=3.0, length_m=1.0, start_s=0.0),
          Gust(direction="lateral_from_left", amplitude_mps=5.0, length_m=1.0, start_s=0.0)]
    field = GustField(gs, lambda t: 0.0)
    for k in range(10):
        w = field.advance(WindState(k * 0.1, 0.1, ORIGIN, 15.0))
    assert w == pytest.approx((3.0, 5.0, 0.0))
