"""Frame conversions: the tracking error in the point's axes and its rate."""

import math

import pytest
from hypothesis import given, strategies as st

from harness.sim.frames import tracking_error, tracking_error_rate, wrap_deg_360


@pytest.mark.parametrize("course_deg", range(0, 360, 15))
def test_point_due_east_of_the_uav(course_deg):
    """A point 100 m due east: e_y = +100 cos(course), e_x = 100 sin(course), for every course."""
    c = math.radians(course_deg)
    ex, ey, ez = tracking_error(0.0, 100.0, 0.0, c)
    assert ex == pytest.approx(100.0 * math.sin(c), abs=1e-9)
    assert ey == pytest.approx(100.0 * math.cos(c), abs=1e-9)
    assert ez == 0.0


def test_cardinal_cases():
    # Flying north, a point to the east is to the right; flying east, it is ahead.
    assert tracking_error(0, 10, 0, 0.0)[1] == pytest.approx(10)
    assert tracking_error(0, 10, 0, math.pi / 2)[0] == pytest.approx(10)
    # Flying south, a point to the east is to the left.
    assert tracking_error(0, 10, 0, math.pi)[1] == pytest.approx(-10)
    # Above: e_z positive.
    assert tracking_error(0, 0, 5, 1.0)[2] == 5


@given(n=st.floats(-1e3, 1e3), e=st.floats(-1e3, 1e3), c=st.floats(-10, 10))
def test_rotation_preserves_range(n, e, c):
    ex, ey, _ = tracking_error(n, e, 0.0, c)
    assert math.hypot(ex, ey) == pytest.approx(math.hypot(n, e), rel=1e-9, abs=1e-9)


@given(
    dn=st.floats(-50, 50), de=st.floats(-50, 50), vn=st.floats(-20, 20), ve=st.floats(-20, 20),
    c0=st.floats(-4, 4), w=st.floats(-0.5, 0.5),
)
def test_error_rate_is_the_time_derivative(dn, de, vn, ve, c0, w):
    """de/dt from velocities equals a central difference of e(t) along the same motion."""
    h = 1e-5

    def err(t):
        return tracking_error(dn + vn * t, de + ve * t, 0.0, c0 + w * t)

    ex, ey, _ = err(0.0)
    rate = tracking_error_rate(vn, ve, 0.0, c0, w, ex, ey)
    fd = [(a - b) / (2 * h) for a, b in zip(err(h), err(-h))]
    assert rate[0] == pytest.approx(fd[0], abs=1e-4)
    assert rate[1] == pytest.approx(fd[1], abs=1e-4)


def test_wrap():
    assert wrap_deg_360(-10.0) == 350.0
    assert wrap_deg_360(720.0) == 0.0
    assert wrap_deg_360(359.5) == 359.5
