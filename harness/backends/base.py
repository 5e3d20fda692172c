"""The boundary between the outer loop and a flight model.

Everything the loop needs from a simulator is here, as plain SI data. The real
implementation is :mod:`harness.backends.jsbsim` (the only module that imports
``jsbsim``); :mod:`harness.backends.point_mass` is a point-mass plant. Both are declared to
:mod:`harness.backends.registry`; a new backend subclasses :class:`BackendBase` (which gives
the optional fast paths a plain fallback) and registers itself.

Frames: positions are in a local north-east frame in metres around the initial
position (``north_m``, ``east_m``) with altitude above mean sea level (``alt_m``,
positive up). Velocities are north-east-down (``vel_down_mps`` positive down).
Angles in radians; heading is true heading in [0, 2*pi).
"""

from __future__ import annotations

import dataclasses
import operator
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol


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
    axis: str = ""  # a failed trim: the axis that would not trim and its control ("udot/throttle"), if named
    engines_stopped: tuple[int, ...] = ()  # a failed trim: the engines JSBSim's trim left stopped
    diverged: bool = False  # a failed trim: JSBSim's trim left NaN accelerations (its own iteration diverged)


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
    """A flight model driven by heading/pitch/airspeed setpoints.

    ``step_many``, ``fly``, ``state_values`` and ``versions`` are the fast paths the loop uses; a
    backend that does not need its own gets them from :class:`BackendBase`.
    """

    dt_s: float

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        """Reset to ``ic``, apply ``limits``, trim; setpoints start at the trimmed state."""
        ...

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        """Command the autopilot channels (heading any value: wrap handled inside)."""
        ...

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        """Set the user gust (added to steady wind and turbulence), air-mass velocity NED."""
        ...

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        """Configure JSBSim-style turbulence: kind in {"none", "milspec", "tustin"}."""
        ...

    def step(self) -> None:
        """Advance the model by ``dt_s``."""
        ...

    def step_many(self, n: int) -> None:
        """Advance the model by ``n * dt_s``."""
        ...

    def fly(self, heading_rad: float, pitch_rad: float, airspeed_mps: float, n: int) -> None:
        """:meth:`set_setpoints`, then :meth:`step_many` ``(n)``: one call, positional."""
        ...

    def state(self) -> AircraftState:
        """The current state in SI units."""
        ...

    def state_values(self) -> tuple[float, ...]:
        """:meth:`state` as a plain tuple in :class:`AircraftState` field order."""
        ...

    def versions(self) -> dict[str, str]:
        """Versions of the flight model's software, for the summary (may be empty)."""
        ...

    def apply_tuning(self, values: Mapping[str, float]) -> None:
        """Write autopilot properties (``autopilot.tuning``: name -> value in the declared
        unit) after :meth:`initialize`, before the first step."""
        ...


STATE_FIELDS: tuple[str, ...] = tuple(f.name for f in dataclasses.fields(AircraftState))
"""The field names of :class:`AircraftState`, in order (the order of ``state_values``)."""

_STATE_GETTER = operator.attrgetter(*STATE_FIELDS)


class BackendBase:
    """The plain fallbacks of :class:`Backend`'s fast paths, for a backend to inherit."""

    def step(self) -> None:
        raise NotImplementedError

    def state(self) -> AircraftState:
        raise NotImplementedError

    def step_many(self, n: int) -> None:
        step = self.step
        for _ in range(int(n)):
            step()

    def fly(self, heading_rad: float, pitch_rad: float, airspeed_mps: float, n: int) -> None:
        self.set_setpoints(heading_rad=heading_rad, pitch_rad=pitch_rad, airspeed_mps=airspeed_mps)  # type: ignore[attr-defined]
        self.step_many(n)

    def state_values(self) -> tuple[float, ...]:
        return _STATE_GETTER(self.state())

    def versions(self) -> dict[str, str]:
        return {}

    def apply_tuning(self, values: Mapping[str, float]) -> None:
        # A backend without autopilot properties: the scenario validator refuses a non-empty
        # tuning for it already; this is the guard for a direct caller.
        if values:
            raise ValueError(f"{type(self).__name__} has no autopilot properties to tune, got {sorted(values)}")


class BackendWrapper:
    """A backend that is ``inner`` in every method but those a subclass overrides (the
    setpoint delay, the real-time pacing); ``step_many`` goes through the subclass's ``step``.
    Other attributes of the wrapped model (``get_property``, ``fail_at_s``, ...) pass through."""

    def __init__(self, backend: Backend) -> None:
        self.inner = backend
        self.dt_s = backend.dt_s

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        return self.inner.initialize(ic, limits)

    def apply_tuning(self, values: Mapping[str, float]) -> None:
        self.inner.apply_tuning(values)

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        self.inner.set_setpoints(heading_rad=heading_rad, pitch_rad=pitch_rad, airspeed_mps=airspeed_mps)

    def step(self) -> None:
        self.inner.step()

    def step_many(self, n: int) -> None:
        step = self.step
        for _ in range(int(n)):
            step()

    def fly(self, heading_rad: float, pitch_rad: float, airspeed_mps: float, n: int) -> None:
        # the subclass's set_setpoints and step, not the inner model's fast path
        self.set_setpoints(heading_rad=heading_rad, pitch_rad=pitch_rad, airspeed_mps=airspeed_mps)
        self.step_many(n)

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        self.inner.set_gust_ned_mps(north_mps, east_mps, down_mps)

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        self.inner.set_turbulence(kind=kind, windspeed_20ft_mps=windspeed_20ft_mps, severity=severity, seed=seed)

    def state(self) -> AircraftState:
        return self.inner.state()

    def state_values(self) -> tuple[float, ...]:
        return self.inner.state_values()

    def versions(self) -> dict[str, str]:
        return self.inner.versions()
