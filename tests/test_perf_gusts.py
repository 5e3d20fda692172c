"""GustField's constant-phase shortcut returns exactly what the full computation returns.

The reference (tests/_reference_gusts.py) is GustField.advance as it was before the
shortcut (every gust evaluated every call); the optimised field must agree with it bit for bit, whether the
caller calls every step or skips the calls while ``steady_until_s`` says nothing changes.
"""

import math

from hypothesis import given, settings, strategies as st

from harness.config.scenario import Gust
from harness.wind import WindState
from harness.wind.one_minus_cosine import GustField

from _reference_gusts import ReferenceGusts

ORIGIN = (0.0, 0.0, -150.0)  # a gust does not read the position

_gust = st.builds(
    lambda direction, amp, length, start, rev: Gust(
        direction=direction, amplitude_mps=amp, length_m=length, start_s=start,
        reverse_s=None if rev is None else start + rev),
    st.sampled_from(["lateral_from_left", "tailwind", "headwind", "updraft", "downdraft"]),
    st.floats(0.5, 8.0), st.floats(1.0, 60.0), st.floats(0.0, 6.0),
    st.one_of(st.none(), st.floats(0.5, 4.0)),
)


def _course(t):
    return 0.3 + 0.05 * t


@settings(max_examples=60, deadline=None)
@given(gusts=st.lists(_gust, min_size=1, max_size=3), speeds=st.lists(st.floats(-2.0, 25.0), min_size=1, max_size=7))
def test_advance_every_step_matches_the_reference(gusts, speeds):
    dt = 1.0 / 120.0
    fast, ref = GustField(gusts, _course), ReferenceGusts(gusts, _course)
    for k in range(1500):
        v = speeds[k % len(speeds)]
        assert fast.advance(WindState(k * dt, dt, ORIGIN, v)) == ref.advance(k * dt, dt, v), k


@settings(max_examples=60, deadline=None)
@given(gusts=st.lists(_gust, min_size=1, max_size=3), speed=st.floats(1.0, 25.0))
def test_skipping_calls_while_steady_matches_the_reference(gusts, speed):
    # the loop's use: no call at all while steady_until_s says the value cannot change
    dt = 1.0 / 120.0
    fast, ref = GustField(gusts, _course), ReferenceGusts(gusts, _course)
    last = (0.0, 0.0, 0.0)
    for k in range(1500):
        t = k * dt
        expected = ref.advance(t, dt, speed)
        if t + 1e-12 < fast.steady_until_s:
            got = last
        else:
            got = last = fast.advance(WindState(t, dt, ORIGIN, speed))
        assert got == expected, k


def test_steady_value_is_the_same_tuple_and_until_is_the_next_event():
    g = Gust(direction="lateral_from_left", amplitude_mps=5.0, length_m=30.0, start_s=1.0, reverse_s=4.0)
    field = GustField([g], lambda t: 0.0)
    assert field.steady_until_s == -math.inf
    assert field.advance(WindState(0.0, 0.01, ORIGIN, 15.0)) == (0.0, 0.0, 0.0)
    assert field.steady_until_s == 1.0  # calm until the gust starts
    for k in range(1, 350):
        w = field.advance(WindState(k * 0.01, 0.01, ORIGIN, 15.0))
    assert w == (0.0, 5.0, 0.0)
    assert field.steady_until_s == 4.0  # fully risen until the reversal
    assert field.advance(WindState(3.5, 0.01, ORIGIN, 15.0)) is w


def test_a_non_finite_airspeed_in_a_constant_phase_still_poisons_the_next_value():
    g = Gust(direction="tailwind", amplitude_mps=3.0, length_m=1.0, start_s=0.0)
    fast, ref = GustField([g], lambda t: 0.0), ReferenceGusts([g], lambda t: 0.0)
    for k in range(100):
        assert fast.advance(WindState(k * 0.01, 0.01, ORIGIN, 15.0)) == ref.advance(k * 0.01, 0.01, 15.0)
    a, b = fast.advance(WindState(1.0, 0.01, ORIGIN, math.nan)), ref.advance(1.0, 0.01, math.nan)
    assert a == b
    a, b = fast.advance(WindState(1.01, 0.01, ORIGIN, 15.0)), ref.advance(1.01, 0.01, 15.0)
    assert all(math.isnan(x) for x in a[:1]) and all(math.isnan(x) for x in b[:1])


def test_no_gusts_is_calm_and_steady_from_the_start():
    field = GustField([], lambda t: 0.0)
    assert not field.active and field.steady_until_s == math.inf
    assert field.advance(WindState(0.0, 0.01, ORIGIN, 15.0)) == (0.0, 0.0, 0.0)
