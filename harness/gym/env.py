"""``aapf/GustTrack-v0``: a scenario as a Gymnasium environment, one step per controller update.

The episode is the plain run (:func:`harness.sim.loop.run_scenario`) with the outer loop outside:
the same :class:`harness.sim.pipeline.UavLoop`, its two halves called around the agent. ``reset``
sets the aircraft up and senses update 0; ``step(action)`` writes the action's setpoints, logs
the row, advances one controller period and senses the next update. docs/gym.md has the
spaces, the reward and the ends of an episode.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from harness.backends import Backend, make_backend
from harness.config import Scenario, apply_overrides, load_scenario, scenario_from_dict
from harness.controllers import Command, TrackingInput
from harness.controllers.policy import (
    ACTION_FIELDS,
    PolicyConfig,
    PolicySpec,
    action_bounds,
    command,
    observation_bounds,
    observer_for,
)
from harness.sim.log_table import BASE_COLUMNS, timeseries_array
from harness.sim.loop import RunResult, backend_limits, initial_conditions, leader_trajectory
from harness.sim.navigation import navigation_seed, own_state
from harness.sim.pipeline import UavLoop

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_SCENARIO = ROOT / "scenarios" / "lateral.yaml"

START_KEYS = ("uav.along_track_m", "uav.cross_track_m", "uav.vertical_m", "uav.heading_offset_deg",
              "uav.airspeed_mps")
"""The start's keys that ``start_spread`` may spread (uniformly, +- the value given)."""

SEED_LIMIT = 2**31
EXTERNAL = "external"
"""The ``controller.module`` of an episode's result: its actions came from outside the harness."""


class _External:
    """The outer loop of an episode as the pipeline sees it: its commands are the agent's."""

    term_names: tuple[str, ...] = ()

    def reset(self) -> None:
        pass

    def update(self, inp: TrackingInput) -> Command:
        raise RuntimeError("an episode's commands come from step()")


class GustTrackEnv(gym.Env[np.ndarray, np.ndarray]):
    """One UAV tracking the scenario's point through its gusts, an agent as its outer loop.

    ``scenario``: a path (default the shipped ``scenarios/lateral.yaml``), a mapping or a
    :class:`Scenario`; ``aircraft``, ``overrides``: as ``aapf-run``'s ``--set``;
    ``start_spread``: ``{key: half-width}`` of :data:`START_KEYS`, each start drawn uniformly
    around the scenario's per episode (default none: the scenario's start);
    ``divergence_penalty``: the reward of a lost step per update left (default the
    scenario's ``divergence.max_error_m``, so that a crash never pays better than flying on).
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, scenario: str | Path | Mapping[str, Any] | Scenario = DEFAULT_SCENARIO,
                 aircraft: str | None = None, overrides: Mapping[str, Any] | None = None,
                 start_spread: Mapping[str, float] | None = None, divergence_penalty: float | None = None,
                 render_mode: str | None = None) -> None:
        if render_mode is not None:
            raise ValueError(f"render_mode: this environment renders nothing, got {render_mode!r}")
        given = dict(overrides or {})
        if aircraft is not None:
            given["aircraft"] = aircraft
        if isinstance(scenario, Scenario):
            base = scenario_from_dict(apply_overrides(scenario.canonical_dict(), given)) if given else scenario
        elif isinstance(scenario, Mapping):
            base = scenario_from_dict(apply_overrides(dict(scenario), given))
        else:
            base = load_scenario(scenario, given)
        if base.followers:
            raise ValueError("scenario: a formation (followers:) is not one UAV's episode; give a plain scenario")
        self.scenario = base
        spread = dict(start_spread or {})
        for key, width in spread.items():
            if key not in START_KEYS:
                raise ValueError(f"start_spread.{key}: not a key of the start (one of {', '.join(START_KEYS)})")
            if not (isinstance(width, (int, float)) and math.isfinite(width) and width >= 0):
                raise ValueError(f"start_spread.{key}: must be a number >= 0, got {width!r}")
        self.start_spread = spread
        self.limits = backend_limits(base)
        self.dt_s = 1.0 / base.controller_rate_hz
        self.n_updates = base.n_updates
        self.divergence_penalty = (base.divergence.max_error_m if divergence_penalty is None
                                   else float(divergence_penalty))
        self._observer = observer_for(base.controller)
        self.observation_names = self._observer.names
        low, high = observation_bounds(self.observation_names)
        self.observation_space = spaces.Box(low, high, dtype=np.float64)
        self._low, self._high = action_bounds(self.limits)
        self.action_space = spaces.Box(np.array(self._low), np.array(self._high), dtype=np.float64)
        self.action_names = tuple(name for name, _ in ACTION_FIELDS)
        self._path, self._traj = leader_trajectory(base)
        t = self._traj
        self._points = list(zip(t.north_m.tolist(), t.east_m.tolist(), t.alt_m.tolist(), t.course_rad.tolist(),
                                t.speed_mps.tolist(), t.course_rate_radps.tolist(), t.vertical_speed_mps.tolist()))
        self._backend: Backend | None = None
        self._uav: UavLoop | None = None
        self._episode: Scenario = base
        self._k = 0
        self._rows = 0
        self._done = True
        self._obs = np.zeros(len(self.observation_names))

    @property
    def policy_spec(self) -> PolicySpec:
        """What a policy factory of ``controller: {type: policy}`` is told for this scenario."""
        return PolicySpec(self.observation_names, self._low, self._high, self.dt_s, self.limits)

    def _episode_scenario(self, seed: int) -> Scenario:
        if not self.start_spread:
            return self.scenario.model_copy(update={"seed": seed})
        rng = np.random.default_rng([seed, 1])  # the start's own stream of the episode's seed
        sets: dict[str, Any] = {"seed": seed}
        uav = self.scenario.uav
        for key in START_KEYS:  # drawn in a fixed order, whatever the order of start_spread
            if key in self.start_spread:
                w = self.start_spread[key]
                sets[key] = float(getattr(uav, key.removeprefix("uav."))) + float(rng.uniform(-w, w))
        return scenario_from_dict(apply_overrides(self.scenario.canonical_dict(), sets))

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None,
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """A new episode. ``seed``: the scenario's ``seed`` (its turbulence, its navigation
        noise) and the start's draw, so one seed gives one episode bit for bit, and
        ``reset(seed=s)`` flies the same aircraft as ``aapf-run --set seed=s``; without one, a
        seed drawn from the environment's generator."""
        super().reset(seed=seed)
        episode_seed = seed if seed is not None else int(self.np_random.integers(SEED_LIMIT))
        sc = self._episode = self._episode_scenario(episode_seed)
        if self._backend is None:
            self._backend = make_backend(sc)
        nav = sc.navigation
        uav = self._uav = UavLoop(sc, self._backend, _External(), initial_conditions(sc, self._traj), self.limits,
                                  self._path.course_rad,
                                  own_state=own_state(nav, navigation_seed(nav, sc.seed), self.dt_s))
        self._observer.reset()
        self._k, self._rows = 0, 0
        inp = self._sense(uav, 0)
        if inp is None:
            raise RuntimeError(f"scenario: the episode is lost at its start: {uav.cause}")
        self._done = False
        self._obs = self._observer(inp)
        return self._obs, self._info(uav.error_3d_m, None)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Fly ``action`` (clipped into the action space) for one controller period."""
        uav = self._uav
        if uav is None or self._done:
            raise RuntimeError("step: the episode has ended (or not begun); call reset()")
        k = self._k
        cause = uav.act(k, command(action, self._low, self._high))
        self._rows = k + 1
        if cause is None and k == self.n_updates - 1:  # the scenario's duration: nothing more is flown
            self._done = True
            return self._obs.copy(), 0.0, False, True, self._info(uav.error_3d_m, None)
        if cause is None:
            self._k = k = k + 1
            inp = self._sense(uav, k)
            if inp is not None:
                self._obs = obs = self._observer(inp)  # a new array every step: never changed after
                return obs, -uav.error_3d_m, False, False, self._info(uav.error_3d_m, None)
            self._rows = k + 1  # the lost update's row is logged
            cause = uav.cause
        self._done = True
        penalty = self.divergence_penalty * (self.n_updates - k)
        return self._obs.copy(), -penalty, True, False, self._info(uav.error_3d_m, cause)

    def _sense(self, uav: UavLoop, k: int) -> TrackingInput | None:
        north, east, alt, course, speed, rate, vz = self._points[k]  # the route's point: its own truth
        return uav.sense(k, k * self.dt_s, north, east, alt, course, speed, rate, vz, None)

    def _info(self, error_3d_m: float, cause: str | None) -> dict[str, Any]:
        return {"time_s": self._k * self.dt_s, "error_3d_m": error_3d_m, "divergence": cause}

    def result(self) -> RunResult:
        """The episode so far as a run's result (time series, summary, trim): the columns of
        ``aapf-run``'s time series without controller terms; its scenario's controller a policy
        of module ``external``."""
        uav = self._uav
        if uav is None:
            raise RuntimeError("result: no episode yet; call reset()")
        sc = self._episode
        controller = PolicyConfig.model_construct(type="policy", module=EXTERNAL)
        data = timeseries_array(uav.log(self._rows), self._traj, sc.controller_rate_hz, BASE_COLUMNS)
        return RunResult(scenario=sc.model_copy(update={"controller": controller}), columns=BASE_COLUMNS, data=data,
                         trim=uav.trim, divergence=uav.divergence, wall_s=math.nan,
                         versions=self._backend.versions() if self._backend is not None else {})

    def close(self) -> None:
        self._uav = None
        self._backend = None
        self._done = True
