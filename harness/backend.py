"""The boundary between the outer loop and a flight model.

Everything the loop needs from a simulator is here, as plain SI data. The real
implementation is :mod:`harness.jsbsim_backend` (the only module that imports
``jsbsim``); :mod:`harness.fake_backend` is a point-mass stand-in for fast tests.

Frames: positions are in a local north-east frame in metres around the initial
position (``north_m``, ``east_m``) with altitude above mean sea level (``alt_m``,
positive up). Velocities are north-east-down (``vel_down_mps`` positive down).
Angles in radians; heading is true heading in [0, 2*pi).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol


@dataclass(frozen=True, slots=True)
class InitialConditions:
    """Where and how the aircraft starts. ``lat_deg``/``lon_deg`` define the local origin."""

    lat_deg: float
    lon_deg: float
    alt_m: float
    heading_rad: float
    airspeed_mps: float
    north_m: float = 0.0  # offset from the origin, so the origin can stay the leader's start
    east_m: float = 0.0


@dataclass(frozen=True, slots=True)
class TrimReport:
    """Outcome of trimming at the initial conditions (wings level, steady, straight)."""

    ok: bool
    airspeed_mps: float
    alpha_rad: float
    pitch_rad: float
    throttle: float
    elevator_norm: float
    message: str = ""


@dataclass(frozen=True, slots=True)
class AircraftState:
    """One sample of the aircraft state, SI units."""

    time_s: float
    north_m: float
    east_m: float
    alt_m: float
    alt_agl_m: float
    vel_north_mps: float
    vel_east_mps: float
    vel_down_mps: float
    airspeed_mps: float  # true airspeed
    groundspeed_mps: float
    roll_rad: float
    pitch_rad: float
    heading_rad: float
    alpha_rad: float
    beta_rad: float
    p_radps: float
    q_radps: float
    r_radps: float
    throttle: float  # commanded throttle, 0..1
    aileron_rad: float  # surface positions (for a flying wing: the elevon mix components)
    elevator_rad: float
    rudder_rad: float
    wind_north_mps: float  # total wind actually applied (steady + gust + turbulence), NED
    wind_east_mps: float
    wind_down_mps: float


@dataclass(frozen=True, slots=True)
class Limits:
    """Inner-loop saturations (paper, Section 5)."""

    roll_limit_rad: float
    pitch_limit_rad: float
    airspeed_min_mps: float
    airspeed_max_mps: float


class Backend(Protocol):
    """A flight model driven by heading/pitch/airspeed setpoints."""

    dt_s: float

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        """Reset to ``ic``, apply ``limits``, trim; setpoints start at the trimmed state."""

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        """Command the autopilot channels (heading any value: wrap handled inside)."""

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        """Set the user gust (added to steady wind and turbulence), air-mass velocity NED."""

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        """Configure JSBSim-style turbulence: kind in {"none", "milspec", "tustin"}."""

    def step(self) -> None:
        """Advance the model by ``dt_s``."""

    def state(self) -> AircraftState:
        """The current state in SI units."""
