"""Sweep throughput on the real JSBSim backend: runs per minute with 1 worker and with all.

    .venv/bin/python benchmarks/bench_sweep.py                # 8 runs of scenarios/lateral.yaml
    .venv/bin/python benchmarks/bench_sweep.py --runs 16 --workers 2 --backend fake
    .venv/bin/python benchmarks/bench_sweep.py --keep-timeseries csv   # the same, every time series written

The runs are seeds of the lateral scenario (identical flights, distinct run ids), so every
run costs the same. Wall time is the whole ``run_sweep`` call as a user sees it: starting the
worker processes, flying, writing the CSV. Numbers depend on what else the machine runs.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def measure(n_runs: int, workers: int, backend: str, duration_s: float | None, keep: str | None = None
            ) -> tuple[float, float, int]:
    from harness.sweep import run_sweep

    sweep = {"name": "bench", "base": str(ROOT / "scenarios" / "lateral.yaml"), "grid": {"seed": list(range(n_runs))}}
    if duration_s is not None:
        sweep["set"] = {"duration_s": duration_s}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        res = run_sweep(sweep, Path(tmp) / "bench.csv", workers=workers, backend=backend,
                        keep_timeseries=None if keep is None else Path(tmp) / "ts", timeseries_format=keep or "csv")
        wall = time.perf_counter() - t0
    if not res.complete or res.counts.get("ok", 0) != n_runs:
        raise SystemExit(f"bench_sweep: runs failed: {res.counts} {res.stopped or ''}")
    return wall, 60.0 * n_runs / wall, res.counts["ok"]


def main(argv: list[str] | None = None) -> int:
    from harness.sweep.executors import default_workers

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=8)
    p.add_argument("--workers", type=int, default=default_workers(), help="the 'all' case (default: CPUs available)")
    p.add_argument("--backend", default="jsbsim", help="jsbsim (default) or fake")
    p.add_argument("--duration", type=float, default=None, help="override duration_s (default: the scenario's)")
    p.add_argument("--keep-timeseries", choices=("csv", "parquet"), default=None,
                   help="also write every run's time series in this format (aapf-sweep --keep-timeseries --format)")
    args = p.parse_args(argv)
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_command import machine

    print("machine: " + ", ".join(f"{k} {v}" for k, v in machine().items()))
    print(f"sweep throughput: {args.runs} runs of scenarios/lateral.yaml"
          f"{f' ({args.duration:g} s)' if args.duration else ''}, backend {args.backend}, "
          f"{f'time series kept as {args.keep_timeseries}, ' if args.keep_timeseries else ''}"
          f"{default_workers()} CPUs available")
    results = {}
    for w in sorted({1, args.workers}):
        wall, rpm, _ = measure(args.runs, w, args.backend, args.duration, args.keep_timeseries)
        results[w] = rpm
        print(f"  workers={w}: {wall:6.2f} s wall, {rpm:7.1f} runs/min")
    if len(results) > 1:
        print(f"  speed-up {args.workers} vs 1 worker: {results[args.workers] / results[1]:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
