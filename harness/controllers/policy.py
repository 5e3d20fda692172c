"""``controller.type: policy``: any callable from observation to action as the outer loop.

``controller: {type: policy, module: "pkg.mod:make_policy"}`` (or ``"path/to/file.py:make_policy"``,
a path relative to the working directory) names a factory. It is called once per run,
``make_policy(spec)`` with a :class:`PolicySpec` (the observation's names, the action's bounds, the
controller period, the config's ``options``), and returns the policy: ``policy(observation) ->
action``, a float64 vector of :func:`observation_names` in, three numbers out (:data:`ACTION_FIELDS`:
heading offset from the point's course [rad], pitch [rad], airspeed [m/s]), clipped into
:func:`action_bounds` (the scenario's limits). A policy with a ``reset()`` method has it called at
the start of every run. So a policy trained elsewhere (harness/gym, docs/gym.md) flies every
scenario, and ``controller_policy`` turns any registered controller into such a policy.

The observation is what an outer loop is given (:class:`harness.controllers.TrackingInput`), the
heading wrapped, plus the air-data estimates of :mod:`aapf_pid.air_data` where the config turns
them on (``wind_estimate``, ``alpha_estimate``; for another controller type, its
``wind_correction`` and ``pitch_reference``): that is also the policy's declared information in
the race (:attr:`PolicyConfig.information`, harness/bench/plan.py).
"""

from __future__ import annotations

import functools
import importlib
import importlib.util
import math
import sys
import zlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import field_validator

from aapf_pid.air_data import FLIGHT_PATH_FILTER_S, WIND_FILTER_S, AlphaEstimator, WindEstimator
from harness.controllers.base import Command, OuterLoop, TrackingInput
from harness.controllers.registry import ControllerConfig, ControllerSpec, build_controller, register_controller
from harness.core.base import NonNegFloat
from harness.core.interrupts import reraise_interrupt

_PI = math.pi
_TWO_PI = 2.0 * math.pi

OBSERVATION_FIELDS: tuple[tuple[str, str], ...] = (
    ("error_x_m", "tracking error along the point's course, the point ahead of the UAV positive [m]"),
    ("error_y_m", "tracking error across it, the point right of the UAV positive [m]"),
    ("error_z_m", "tracking error up, the point above the UAV positive [m]"),
    ("error_rate_x_mps", "rate of error_x_m, in the turning axes of the point [m/s]"),
    ("error_rate_y_mps", "rate of error_y_m [m/s]"),
    ("error_rate_z_mps", "rate of error_z_m [m/s]"),
    ("leader_speed_mps", "the point's horizontal speed [m/s]"),
    ("leader_course_rate_radps", "the point's course rate, positive right [rad/s]"),
    ("uav_velocity_x_mps", "the UAV's ground velocity along the point's course [m/s]"),
    ("uav_velocity_y_mps", "its ground velocity to the point's right [m/s]"),
    ("uav_velocity_z_mps", "its climb rate, up positive [m/s]"),
    ("airspeed_mps", "the UAV's true airspeed [m/s]"),
    ("heading_rel_rad", "the UAV's heading less the point's course, wrapped into [-pi, pi) [rad]"),
    ("pitch_rad", "the UAV's pitch attitude [rad]"),
    ("roll_rad", "the UAV's bank angle, right wing down positive [rad]"),
)
"""The observation's entries in order, each with its meaning and unit (SI, the point's axes:
x along its course, y to its right, z up). The error and the velocity are what the UAV knows
(its navigation: ``navigation:``), the attitude and airspeed its own sensors'."""

WIND_FIELDS: tuple[tuple[str, str], ...] = (
    ("wind_x_mps", "estimated wind along the point's course (aapf_pid.air_data.WindEstimator) [m/s]"),
    ("wind_y_mps", "estimated wind to the point's right [m/s]"),
)
ALPHA_FIELDS: tuple[tuple[str, str], ...] = (
    ("alpha_rad", "estimated angle of attack (aapf_pid.air_data.AlphaEstimator) [rad]"),
)
ACTION_FIELDS: tuple[tuple[str, str], ...] = (
    ("heading_offset_rad", "heading setpoint less the point's course [rad], within [-pi, pi]"),
    ("pitch_rad", "pitch setpoint [rad] (the trimmed pitch is added where autopilot.pitch_offset is trim), "
                  "within +-limits.pitch_deg"),
    ("airspeed_mps", "airspeed setpoint [m/s], within limits.airspeed_min_mps..airspeed_max_mps"),
)

_BOUNDS = {"heading_rel_rad": (-_PI, _PI), "pitch_rad": (-0.5 * _PI, 0.5 * _PI), "roll_rad": (-_PI, _PI),
           "airspeed_mps": (0.0, math.inf), "leader_speed_mps": (0.0, math.inf), "alpha_rad": (-_PI, _PI)}


class PolicyError(ValueError):
    """A policy that cannot fly: one line naming the ``controller.module`` and what is wrong."""


def observation_names(wind: bool = False, alpha: bool = False) -> tuple[str, ...]:
    """The observation's entries: :data:`OBSERVATION_FIELDS`, then the estimates turned on."""
    fields = OBSERVATION_FIELDS + (WIND_FIELDS if wind else ()) + (ALPHA_FIELDS if alpha else ())
    return tuple(name for name, _ in fields)


def observation_bounds(names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """``(low, high)`` of each entry: the angles' ranges, speeds >= 0, the rest unbounded."""
    pairs = [_BOUNDS.get(n, (-math.inf, math.inf)) for n in names]
    return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])


def action_bounds(limits: Any = None) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """``(low, high)`` of the action from a :class:`harness.backends.base.Limits` (None: the paper's
    pitch +-15 deg, airspeed 10-20 m/s): any heading offset, the pitch and airspeed inside the limits."""
    pitch = math.radians(15.0) if limits is None else limits.pitch_limit_rad
    lo_v, hi_v = (10.0, 20.0) if limits is None else (limits.airspeed_min_mps, limits.airspeed_max_mps)
    return (-_PI, -pitch, lo_v), (_PI, pitch, hi_v)


class Observer:
    """:class:`TrackingInput` -> the observation vector (float64), the estimates stepped once per call.

    ``wind_filter_s`` / ``alpha_filter_s``: the time constants of the estimates in the observation
    (None: not in it)."""

    __slots__ = ("names", "_wind", "_alpha")

    def __init__(self, wind_filter_s: float | None = None, alpha_filter_s: float | None = None) -> None:
        self._wind = None if wind_filter_s is None else WindEstimator(wind_filter_s)
        self._alpha = None if alpha_filter_s is None else AlphaEstimator(alpha_filter_s)
        self.names = observation_names(self._wind is not None, self._alpha is not None)

    def reset(self) -> None:
        if self._wind is not None:
            self._wind.reset()
        if self._alpha is not None:
            self._alpha.reset()

    def __call__(self, inp: TrackingInput) -> np.ndarray:
        (ex, ey, ez), rate, speed, course_rate, vel, airspeed, dt, heading_rel, pitch, roll = inp
        rx, ry, rz = (0.0, 0.0, 0.0) if rate is None else rate
        values = [ex, ey, ez, rx, ry, rz, speed, course_rate, vel[0], vel[1], vel[2], airspeed,
                  (heading_rel + _PI) % _TWO_PI - _PI, pitch, roll]
        if self._wind is not None:
            values += self._wind.update(vel, airspeed, heading_rel, course_rate, dt)
        if self._alpha is not None:
            values.append(self._alpha.update(pitch, vel[2], airspeed, dt))
        return np.array(values, dtype=np.float64)


def observer_for(config: Any) -> Observer:
    """The observer a controller config turns on: a policy's ``wind_estimate`` / ``alpha_estimate``;
    another type's ``wind_correction`` (not ``none``) and ``pitch_reference: flight_path``."""
    if isinstance(config, PolicyConfig):
        wind, alpha = config.wind_estimate, config.alpha_estimate
    else:
        wind = getattr(config, "wind_correction", "none") != "none"
        alpha = getattr(config, "pitch_reference", "attitude") == "flight_path"
    return Observer(config.wind_filter_s if wind else None, config.flight_path_filter_s if alpha else None)


def _clip(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else (hi if v > hi else v)  # NaN stays NaN: a divergence of the run


def command(action: Any, low: tuple[float, ...], high: tuple[float, ...], what: str = "action") -> Command:
    """A policy's action as a :class:`Command`, clipped into ``[low, high]`` (an action inside is
    passed bit for bit); raises :class:`PolicyError` unless it holds three numbers."""
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        raise PolicyError(f"{what}: must be three numbers (heading_offset_rad, pitch_rad, airspeed_mps), "
                          f"got {type(action).__name__}") from None
    if a.shape != (3,):
        raise PolicyError(f"{what}: must have shape (3,) (heading_offset_rad, pitch_rad, airspeed_mps), "
                          f"got shape {a.shape}")
    h, p, v = a.tolist()
    return Command(_clip(h, low[0], high[0]), _clip(p, low[1], high[1]), _clip(v, low[2], high[2]), ())


@dataclass(frozen=True)
class PolicySpec:
    """What a policy factory is told: the observation's entries (``observation_names``), the
    action's bounds (``action_low``/``action_high``: heading offset [rad], pitch [rad], airspeed
    [m/s]), the controller period ``dt_s`` [s], the scenario's ``limits`` (a
    :class:`harness.backends.base.Limits`, or None for the paper's) and the config's ``options``."""

    observation_names: tuple[str, ...]
    action_low: tuple[float, float, float]
    action_high: tuple[float, float, float]
    dt_s: float
    limits: Any = None
    options: Mapping[str, Any] = field(default_factory=dict)


def tracking_input(observation: Any, dt_s: float) -> TrackingInput:
    """The :class:`TrackingInput` an observation was made from (its first 15 entries; the heading
    as wrapped)."""
    o = np.asarray(observation, dtype=np.float64).tolist()
    return TrackingInput((o[0], o[1], o[2]), (o[3], o[4], o[5]), o[6], o[7], (o[8], o[9], o[10]), o[11], dt_s,
                         o[12], o[13], o[14])


class ControllerPolicy:
    """A registered controller as a policy: the observation made a :class:`TrackingInput`, its
    command the action (heading offset, pitch, airspeed). ``reset()`` resets the controller."""

    def __init__(self, loop: OuterLoop, dt_s: float) -> None:
        self.loop, self.dt_s = loop, dt_s

    def reset(self) -> None:
        self.loop.reset()

    def __call__(self, observation: Any) -> np.ndarray:
        cmd = self.loop.update(tracking_input(observation, self.dt_s))
        return np.array((cmd.heading_offset_rad, cmd.pitch_rad, cmd.airspeed_mps), dtype=np.float64)


def controller_policy(config: ControllerConfig, spec: PolicySpec) -> ControllerPolicy:
    """Any controller config (e.g. a scenario's ``controller``) as a policy for ``spec``; refused
    for a controller whose pitch is the attitude (``pitch_reference: flight_path``): an action's
    pitch has the trimmed pitch added. The heading enters wrapped: a controller that reads it
    (the air-data escapes) may differ from its plain run in the last bits."""
    loop = build_controller(config, spec.limits)
    if getattr(loop, "absolute_pitch", False):
        raise PolicyError(f"controller {config.type!r}: its pitch setpoint is the attitude (pitch_reference: "
                          f"flight_path); a policy's pitch is relative to the trim")
    return ControllerPolicy(loop, spec.dt_s)


def hold_course(spec: PolicySpec) -> Callable[[np.ndarray], np.ndarray]:
    """The null policy: the point's course, level, at the point's speed (within the limits)."""
    speed = spec.observation_names.index("leader_speed_mps")

    def policy(observation: np.ndarray) -> np.ndarray:
        return np.array((0.0, 0.0, observation[speed]))

    return policy


def _load(text: str) -> Callable[..., Any]:
    """The factory ``text`` names, ``"pkg.mod:attr"`` or ``"path/file.py:attr"``; ValueError with
    the reason otherwise (pydantic's message then names the field and the value)."""
    module_name, sep, attr = text.rpartition(":")
    if not sep or not module_name or not attr.isidentifier():
        raise ValueError("must be 'package.module:factory' or 'path/to/file.py:factory'")
    try:
        module = _import(module_name)
    except Exception as exc:
        reraise_interrupt(exc)  # a stop while the module is imported is not bad input
        raise ValueError(f"not importable ({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    factory = getattr(module, attr, None)
    if factory is None:
        raise ValueError(f"{module_name} has no attribute {attr!r}")
    if not callable(factory):
        raise ValueError(f"{module_name}:{attr} is not callable ({type(factory).__name__})")
    return factory


@functools.lru_cache(maxsize=64)
def _import(module_name: str) -> Any:
    if not module_name.endswith(".py"):
        return importlib.import_module(module_name)
    path = Path(module_name).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"no such file {module_name}")
    name = f"_aapf_policy_{path.stem}_{zlib.crc32(str(path).encode()):08x}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module


class PolicyConfig(ControllerConfig):
    """``module``: the factory (see the module's docstring); ``options``: keyword data handed to it
    as ``spec.options`` (a weights file, a device); ``wind_estimate`` / ``alpha_estimate``: the
    air-data estimates in the observation, with their filters [s]."""

    type: Literal["policy"]
    module: str
    options: dict[str, Any] = {}
    wind_estimate: bool = False
    wind_filter_s: NonNegFloat = WIND_FILTER_S
    alpha_estimate: bool = False
    flight_path_filter_s: NonNegFloat = FLIGHT_PATH_FILTER_S

    @field_validator("module")
    @classmethod
    def _importable(cls, v: str) -> str:
        _load(v)
        return v

    @property
    def information(self) -> str:
        """Its level in the race (harness/bench): the estimates its observation holds."""
        parts = (["wind_triangle"] if self.wind_estimate else []) + (["flight_path"] if self.alpha_estimate else [])
        return "+".join(parts) or "none"


class PolicyLoop:
    """The policy of a :class:`PolicyConfig` as an outer loop (no logged terms). The factory is
    called at the first update, whose :class:`TrackingInput` gives the controller period."""

    term_names: tuple[str, ...] = ()

    def __init__(self, config: PolicyConfig, limits: Any = None) -> None:
        self.config, self.limits = config, limits
        self.observer = observer_for(config)
        self.low, self.high = action_bounds(limits)
        self.policy: Callable[[np.ndarray], Any] | None = None
        self._what = f"controller.module: the action of {config.module}"

    def spec(self, dt_s: float) -> PolicySpec:
        return PolicySpec(self.observer.names, self.low, self.high, dt_s, self.limits, dict(self.config.options))

    def _make(self, dt_s: float) -> Callable[[np.ndarray], Any]:
        from harness.core.base import short

        policy = _load(self.config.module)(self.spec(dt_s))
        if not callable(policy):
            raise PolicyError(f"controller.module: {self.config.module} returned {short(policy)}, "
                              f"not a callable policy")
        self.policy = policy
        self.reset()  # made at the run's first update: reset as a policy is at every run's start
        return policy

    def reset(self) -> None:
        self.observer.reset()
        reset = getattr(self.policy, "reset", None)
        if callable(reset):
            reset()

    def update(self, inp: TrackingInput) -> Command:
        policy = self.policy if self.policy is not None else self._make(inp.dt_s)
        return command(policy(self.observer(inp)), self.low, self.high, self._what)


SPEC = register_controller(ControllerSpec(
    type="policy", config=PolicyConfig, build=PolicyLoop, adapter=True,
    example={"module": "harness.controllers.policy:hold_course"},
    summary="any callable from observation to action (controller.module: pkg.mod:make_policy)"))
