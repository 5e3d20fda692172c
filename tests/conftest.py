"""Shared pytest fixtures. Append new fixtures; keep each one documented."""

from __future__ import annotations

import math

import pytest

from harness.backends.base import InitialConditions, Limits


@pytest.fixture
def paper_limits() -> Limits:
    """The paper's inner-loop limits: roll 30 deg, pitch 15 deg, airspeed 10..20 m/s."""
    return Limits(
        roll_limit_rad=math.radians(30.0),
        pitch_limit_rad=math.radians(15.0),
        airspeed_min_mps=10.0,
        airspeed_max_mps=20.0,
    )


@pytest.fixture
def cruise_ic() -> InitialConditions:
    """Level flight at 15 m/s, 300 m MSL, heading north, at 52 N 21 E."""
    return InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=300.0, heading_rad=0.0, airspeed_mps=15.0)


@pytest.fixture
def zagi():
    """A fresh JSBSim backend on the project's Zagi model (loading takes a few ms)."""
    from harness.backends.jsbsim import JSBSimBackend

    return JSBSimBackend(aircraft="zagi")


@pytest.fixture
def short_yaml(tmp_path):
    """tests/_short_scenario.py's 20 s scenario as a file in the test's folder."""
    from _short_scenario import SHORT

    p = tmp_path / "short.yaml"
    p.write_text(SHORT)
    return p
