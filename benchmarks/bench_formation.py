"""The cost of N followers in one process against N plain runs, measured side by side.

    .venv/bin/python benchmarks/bench_formation.py                  # 1, 2, 4, 8 followers, 5 repeats
    .venv/bin/python benchmarks/bench_formation.py --followers 1 3 --repeat 3 --link noisy

For each N: ``harness.sim.formation.run_formation`` on scenarios/tuned_turn.yaml (the virtual
point, 60 s, the JSBSim Zagi) with N AAPF-PID followers in slots 30 m apart across, against
``harness.sim.loop.run_scenario`` of the plain scenario; prints the best and median wall
time of each, the formation's cost per follower in units of one plain run, and the real-time
factor. ``--link noisy`` gives every follower a 10 Hz link with latency, noise and dropouts
(the estimator's cost). Plain and formation alternate, ``--repeat`` times each.
"""

from __future__ import annotations

import argparse
import statistics
import time

from harness.config import load_scenario, scenario_from_dict
from harness.sim.formation import run_formation
from harness.sim.loop import run_scenario

NOISY = {"rate_hz": 10, "latency_s": 0.1, "position_noise_m": 0.5, "vertical_noise_m": 0.8,
         "velocity_noise_mps": 0.1, "dropout_probability": 0.02}


def formation(base, n: int, link: str):
    raw = base.canonical_dict()
    raw["followers"] = [{"controller": raw["controller"], "start": {**raw["uav"], "cross_track_m": 30.0 * i},
                         "slot": {"cross_m": 30.0 * i}} for i in range(n)]
    if link == "noisy":
        raw["formation"] = {"datalink": NOISY}
    return scenario_from_dict(raw)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--followers", type=int, nargs="+", default=[1, 2, 4, 8])
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--link", choices=("exact", "noisy"), default="exact")
    args = p.parse_args()
    base = load_scenario("scenarios/tuned_turn.yaml", {"duration_s": args.duration, "expect": {}})
    print(f"scenario tuned_turn, {args.duration:g} s, link {args.link}, best / median of {args.repeat}")
    print(f"{'N':>3}  {'plain [s]':>10}  {'formation [s]':>14}  {'per follower / plain':>21}  {'x real time':>11}")
    for n in args.followers:
        sc = formation(base, n, args.link)
        plain, form = [], []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            run_scenario(base)
            plain.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            res = run_formation(sc)
            form.append(time.perf_counter() - t0)
            assert res.status == "ok", res.divergence
        bp, bf = min(plain), min(form)
        print(f"{n:>3}  {bp:>5.3f} / {statistics.median(plain):.3f}  {bf:>6.3f} / {statistics.median(form):.3f}"
              f"  {bf / n / bp:>21.2f}  {args.duration / bf:>11.1f}")


if __name__ == "__main__":
    main()
