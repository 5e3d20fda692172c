"""harness.gym: the scenarios as a Gymnasium environment, driving the plain run's own pipeline.

The environment is the plain run with its outer loop outside (harness/sim/pipeline.py's sense
and act), so the tuned linear PID flown as a policy through ``step`` must give the time series
of ``aapf-run`` with that controller, bit for bit; gymnasium's own checker must pass on the
paper's three cases on both aircraft; a seed must give one episode.
"""

from __future__ import annotations

import csv
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from harness import api  # noqa: E402
from harness.cli import run as run_cli  # noqa: E402
from harness.config import load_scenario  # noqa: E402
from harness.controllers.policy import (  # noqa: E402
    OBSERVATION_FIELDS,
    PolicyError,
    controller_policy,
    observation_names,
)
from harness.gym import ENV_ID, GustTrackEnv  # noqa: E402  (registers aapf/GustTrack-v0)
from harness.sim.log_table import BASE_COLUMNS  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TUNED = ROOT / "tunes" / "results" / "zagi" / "linear_pid" / "best.yaml"
EXAMPLE = "examples/linear_pid_policy.py:make_policy"  # relative to the repository's root, the cwd below

# What check_env says of any Box with an unbounded entry or an action in physical units: the
# observation's errors and rates have no honest bound, and the action is the autopilot's own
# units so that a controller's command passes bit for bit (docs/gym.md: RescaleAction for [-1, 1]).
EXPECTED_WARNINGS = ("A Box observation space minimum value is -infinity",
                     "A Box observation space maximum value is infinity",
                     "For Box action spaces, we recommend using a symmetric and normalized space")


def _tuned():
    return load_scenario(TUNED).controller


def _episode(env, policy, seed=0):
    """Fly one episode; returns (observations, rewards, the last step's flags and info)."""
    obs, _ = env.reset(seed=seed)
    if hasattr(policy, "reset"):
        policy.reset()
    observations, rewards = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        rewards.append(reward)
        if terminated or truncated:
            return np.array(observations), np.array(rewards), (terminated, truncated), info
        observations.append(obs)


@pytest.mark.parametrize("aircraft", ["zagi", "ultrastick25e"])
@pytest.mark.parametrize("case", ["lateral", "longitudinal", "combined"])
def test_check_env_passes_on_the_papers_cases(case, aircraft):
    env = gymnasium.make("aapf/GustTrack-v0", scenario=str(ROOT / "scenarios" / f"{case}.yaml"), aircraft=aircraft)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    said = {str(w.message) for w in caught}
    assert all(any(e in s for e in EXPECTED_WARNINGS) for s in said), said
    assert env.unwrapped.scenario.aircraft == aircraft
    env.close()


def test_an_episode_under_the_tuned_linear_pid_is_aapf_runs_time_series_bit_for_bit(tmp_path, monkeypatch):
    scenario = ROOT / "scenarios" / "lateral.yaml"
    env = gymnasium.make("aapf/GustTrack-v0", scenario=str(scenario))
    policy = controller_policy(_tuned(), env.unwrapped.policy_spec)
    observations, rewards, (terminated, truncated), info = _episode(env, policy)
    episode = env.unwrapped.result()
    n = load_scenario(scenario).n_updates
    assert (terminated, truncated) == (False, True) and len(rewards) == n and info["divergence"] is None
    # aapf-run with the controller itself, and with the same policy named as a controller
    monkeypatch.chdir(ROOT)
    assert run_cli.main([str(scenario), "--set", f"controller={_tuned().model_dump()}", "--out",
                         str(tmp_path / "pid"), "--no-plots", "--quiet"]) == 0
    assert run_cli.main([str(scenario), "--set", f"controller={{type: policy, module: '{EXAMPLE}'}}", "--out",
                         str(tmp_path / "policy"), "--no-plots", "--quiet"]) == 0
    pid = list(csv.reader((tmp_path / "pid" / "timeseries.csv").open()))
    as_policy = list(csv.reader((tmp_path / "policy" / "timeseries.csv").open()))
    width = len(BASE_COLUMNS)
    assert pid[0][:width] == as_policy[0] == list(BASE_COLUMNS)
    assert [r[:width] for r in pid] == as_policy  # the CSVs' text: every value in every row
    # the episode's floats against the run's, and its file as aapf-run writes one
    flown = api.run(load_scenario(scenario, {"controller": _tuned().model_dump()}))
    assert episode.data.shape == (n, width)
    assert episode.data.tobytes() == np.ascontiguousarray(flown.data[:, :width]).tobytes()
    api.write(episode, tmp_path / "episode", plots=False)
    assert list(csv.reader((tmp_path / "episode" / "timeseries.csv").open())) == as_policy
    # the observations are the controller's inputs: the error columns, row by row
    assert observations[:, :3].tobytes() == np.ascontiguousarray(episode.data[:, 1:4]).tobytes()
    # the reward: minus the next update's 3-D error; the last step, where nothing is flown, 0
    e3 = np.sqrt((episode.data[:, 1:4] ** 2).sum(axis=1))
    assert rewards[-1] == 0.0
    np.testing.assert_allclose(rewards[:-1], -e3[1:], rtol=1e-12)
    assert episode.summary["rms_error_3d_m"] == flown.summary["rms_error_3d_m"]


def _noisy_env(**kw):
    return GustTrackEnv(ROOT / "scenarios" / "combined.yaml", overrides={
        "duration_s": 8, "gusts": [], "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 7.5, "severity": 4},
        "navigation.position_noise_m": 1.0}, **kw)


def test_a_seed_gives_one_episode_bit_for_bit_and_another_seed_another():
    env = _noisy_env(start_spread={"uav.cross_track_m": 5.0, "uav.airspeed_mps": 1.0})
    policy = controller_policy(_tuned(), env.policy_spec)
    runs = {}
    for seed in (3, 4, 3):
        obs, _, _, _ = _episode(env, policy, seed)
        runs.setdefault(seed, []).append((obs.tobytes(), env.result().data.tobytes(), env.result().scenario.uav))
    assert runs[3][0] == runs[3][1]
    assert runs[3][0][0] != runs[4][0][0]
    assert runs[3][0][2] != runs[4][0][2]  # the start was drawn from the seed
    assert abs(runs[3][0][2].cross_track_m - (-10.0)) <= 5.0
    # turbulence and navigation noise follow the seed too: the same start, another seed, another flight
    fixed = _noisy_env()
    a = _episode(fixed, policy, 11)[0]
    b = _episode(fixed, policy, 12)[0]
    assert fixed.result().scenario.uav == load_scenario(ROOT / "scenarios" / "combined.yaml").uav
    assert a.shape == b.shape and not np.array_equal(a, b)


def test_reset_with_a_seed_flies_the_scenario_with_that_seed():
    env = _noisy_env()
    policy = controller_policy(_tuned(), env.policy_spec)
    _episode(env, policy, 5)
    flown = api.run(env.scenario.model_copy(update={"seed": 5, "controller": _tuned()}))
    width = len(BASE_COLUMNS)
    assert env.result().data.tobytes() == np.ascontiguousarray(flown.data[:, :width]).tobytes()


def test_a_divergence_terminates_with_the_penalty_for_every_update_left():
    env = GustTrackEnv(ROOT / "scenarios" / "lateral.yaml", overrides={"divergence.max_error_m": 40.0})
    away = lambda obs: np.array([math.pi / 2, 0.0, 20.0])  # noqa: E731  (fly at right angles to the point)
    _, rewards, (terminated, truncated), info = _episode(env, away)
    result = env.result()
    n, steps = env.n_updates, len(rewards)
    assert (terminated, truncated) == (True, False)
    assert info["divergence"].startswith("tracking error") and result.divergence is not None
    assert info["error_3d_m"] > 40.0 and (rewards[:-1] > -40.0).all()
    assert rewards[-1] == -40.0 * (n - steps)  # update `steps` was lost: it and every one after it
    assert len(result.data) == steps + 1 and math.isnan(result.data[-1, BASE_COLUMNS.index("heading_setpoint_deg")])
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(3))


def test_an_action_outside_the_box_is_flown_clipped_and_a_bad_one_refused():
    env = GustTrackEnv(ROOT / "scenarios" / "lateral.yaml", overrides={"duration_s": 3, "gusts": []})
    low, high = env.action_space.low, env.action_space.high
    assert high[1] == pytest.approx(math.radians(15)) and (low[2], high[2]) == (10.0, 20.0)
    outside = _episode(env, lambda obs: np.array([4.0, -1.0, 35.0]))[0]
    bounds = _episode(env, lambda obs: np.array([math.pi, low[1], 20.0]))[0]
    assert outside.tobytes() == bounds.tobytes()
    env.reset(seed=0)
    with pytest.raises(PolicyError, match=r"action: must have shape \(3,\).*got shape \(2,\)"):
        env.step(np.zeros(2))


def test_the_observation_holds_the_air_data_estimates_where_the_scenario_turns_them_on():
    plain = GustTrackEnv(ROOT / "scenarios" / "combined.yaml")
    assert plain.observation_names == tuple(name for name, _ in OBSERVATION_FIELDS)
    env = GustTrackEnv(ROOT / "scenarios" / "escape_combined.yaml",
                       overrides={"duration_s": 68, "gusts.0.reverse_s": 66, "gusts.1.reverse_s": 66})
    assert env.observation_names == observation_names(wind=True, alpha=True)
    assert env.observation_names[-3:] == ("wind_x_mps", "wind_y_mps", "alpha_rad")
    hold = lambda obs: np.array([0.0, 0.0, obs[6]])  # noqa: E731  (the point's course and speed)
    obs = _episode(env, hold)[0]
    t = np.arange(len(obs)) * env.dt_s
    wy = obs[:, env.observation_names.index("wind_y_mps")]
    # the 5 m/s gust from the left blows to the right (+y) from 50 s, at full strength 30 m in
    assert abs(wy[t < 49].mean()) < 0.3 and 4.0 < wy[t > 55].max() < 6.0
    alpha = obs[:, -1]
    assert 0.0 < np.median(alpha[t > 10]) < math.radians(10)  # trimmed flight: a few degrees


def test_the_env_refuses_what_is_not_one_uav_s_episode():
    with pytest.raises(ValueError, match="a formation"):
        GustTrackEnv(ROOT / "scenarios" / "formation_v.yaml")
    with pytest.raises(ValueError, match=r"start_spread.uav.alt_m: not a key of the start"):
        GustTrackEnv(start_spread={"uav.alt_m": 3})
    with pytest.raises(ValueError, match="render_mode"):
        GustTrackEnv(render_mode="human")


def test_gymnasium_is_imported_by_harness_gym_only():
    import ast

    offenders = []
    for path in (ROOT / "harness").rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        names += [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
        if any(name.split(".")[0] == "gymnasium" for name in names) and "gym" not in path.relative_to(ROOT).parts:
            offenders.append(str(path.relative_to(ROOT)))
    assert offenders == []


def test_made_by_id_with_the_module_prefix_and_the_default_scenario():
    env = gymnasium.make("harness.gym:aapf/GustTrack-v0")
    assert env.unwrapped.scenario.name == "lateral" and env.spec.id == ENV_ID
    assert env.unwrapped.observation_names == observation_names()
    env.close()
