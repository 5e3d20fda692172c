"""A Gymnasium step's cost against the plain loop's, measured side by side in one process.

    .venv/bin/python benchmarks/bench_gym.py                       # scenarios/lateral.yaml, 5 repeats
    .venv/bin/python benchmarks/bench_gym.py --repeat 7 --backend point_mass

Two pairs, each flown alternately ``--repeat`` times, the whole episode timed from the backend's
construction (``reset``/``run_scenario`` alike) to the last update:

- the same controller: ``run_scenario`` with the Zagi's tuned linear PID (the plain run of
  ``aapf-run``), against ``harness.gym``'s episode under that controller wrapped as a policy
  (examples/linear_pid_policy.py), driven through ``gymnasium.make``'s checked wrappers as a
  learning library would;
- the same policy: ``run_scenario`` with ``controller.type: policy`` flying the null policy
  (hold the point's course and speed), against the episode under that policy: what the
  environment adds to an update, the observation and the action being made in both.

Prints the machine, the microseconds per update of each (median and best) and the ratio of the
medians, env / plain, per pair.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import gymnasium

import harness.gym  # noqa: F401  (registers aapf/GustTrack-v0)
from harness.config import load_scenario
from harness.controllers.policy import hold_course
from harness.sim.loop import run_scenario

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "examples"))
from linear_pid_policy import make_policy, tuned_controller  # noqa: E402


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import jsbsim

    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    return (f"{cpu}, {os.cpu_count()} cores, load average {load}; Python {platform.python_version()}, "
            f"JSBSim {jsbsim.__version__}, gymnasium {gymnasium.__version__}")


def plain(scenario) -> float:
    t0 = time.perf_counter()
    run_scenario(scenario)
    return time.perf_counter() - t0


def episode(path: str, overrides: dict, make) -> float:
    env = gymnasium.make("aapf/GustTrack-v0", scenario=path, overrides=overrides)
    policy = make(env.unwrapped.policy_spec)
    t0 = time.perf_counter()
    obs, _ = env.reset(seed=0)
    if hasattr(policy, "reset"):
        policy.reset()
    step = env.step
    while True:
        obs, _, terminated, truncated, _ = step(policy(obs))
        if terminated or truncated:
            break
    wall = time.perf_counter() - t0
    env.close()
    return wall


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(ROOT / "scenarios" / "lateral.yaml"))
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--backend", default=None, help="backend.type (default: the scenario's, JSBSim)")
    args = p.parse_args(argv)
    base = {} if args.backend is None else {"backend.type": args.backend}
    pid = tuned_controller().model_dump()
    null = {"type": "policy", "module": "harness.controllers.policy:hold_course"}
    pairs = {
        "the tuned linear PID": (load_scenario(args.scenario, {**base, "controller": pid}), make_policy),
        "the null policy": (load_scenario(args.scenario, {**base, "controller": null}), hold_course),
    }
    n = next(iter(pairs.values()))[0].n_updates
    print(f"# {machine()}")
    print(f"# {Path(args.scenario).name}, {n} updates, backend {base.get('backend.type', 'as the scenario')}, "
          f"{args.repeat} interleaved repeats")
    for _, (sc, make) in pairs.items():  # one of each first: imports, caches, the model's files
        plain(sc)
        episode(args.scenario, base, make)
    for label, (sc, make) in pairs.items():
        runs: dict[str, list[float]] = {"plain": [], "env": []}
        for _ in range(args.repeat):
            runs["plain"].append(plain(sc))
            runs["env"].append(episode(args.scenario, base, make))
        med = {k: statistics.median(v) / n * 1e6 for k, v in runs.items()}
        best = {k: min(v) / n * 1e6 for k, v in runs.items()}
        print(f"{label}: plain run {med['plain']:.1f} us/update (best {best['plain']:.1f}), "
              f"env step {med['env']:.1f} us/update (best {best['env']:.1f}); "
              f"env / plain {med['env'] / med['plain']:.2f}x (medians)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
