"""Whole commands against bare JSBSim, as a user times them: each a fresh process.

    .venv/bin/python benchmarks/bench_command.py              # 5 alternated pairs per case
    .venv/bin/python benchmarks/bench_command.py --repeat 7 --json runs/bench_command.json

Cases (``scenarios/lateral.yaml``, the Zagi at 120 Hz):

- ``aapf-run`` with its three figures, 100 s simulated;
- ``aapf-run --no-plots``, 600 s simulated (``--set duration_s=600``), ``timeseries.csv`` written;
- the same with ``--format parquet``;
- ``--help`` of every ``aapf-*`` command, against ``python -c pass``.

The floor of each flight is a bare script in a fresh process: the Zagi loaded, spun up and
trimmed at the scenario's altitude and airspeed by ``JSBSimBackend`` (as
``bench_loop.py``'s floor; a model started without the propeller spin-up and the trim goes to
NaN in a few steps, and NaN steps cost three times a normal one), then ``fdm.run()`` in a
loop for the same simulated time (the steps the loop takes: 11,997 for 100 s). So the floor
pays ``import jsbsim`` and the imports of ``harness.backends.jsbsim`` (pydantic, numpy):
about 0.3 s of the 100 s floor.

Each case runs command and floor alternately, ``--repeat`` pairs, and prints the median wall
times and the ratio of the medians, and the median of the per-pair ratios (robust when the
machine's load drifts between pairs); CPU seconds (user + system of the process and its
children) are printed too: on a loaded machine wall time includes waiting for a core, CPU
time does not, but it counts the figures drawn in parallel twice. The machine is printed
first (CPU model, cores, load average, Python, JSBSim).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent

BARE = r"""
import os, sys
os.environ.setdefault("JSBSIM_DEBUG", "0")
sys.path.insert(0, sys.argv[1])
from harness.backends.jsbsim import JSBSimBackend
from harness.backends.base import InitialConditions, Limits
steps = int(sys.argv[2])
backend = JSBSimBackend(aircraft="zagi", sim_rate_hz=120.0)
backend.initialize(InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=150.0, heading_rad=0.0, airspeed_mps=15.0,
                                     north_m=0.0, east_m=0.0),
                   Limits(roll_limit_rad=0.5236, pitch_limit_rad=0.2618, airspeed_min_mps=10.0, airspeed_max_mps=20.0))
run = backend._fdm.run  # the raw binding: the floor
for _ in range(steps):
    run()
"""


def machine() -> dict[str, str]:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    jsbsim_version = subprocess.run([sys.executable, "-c", "import jsbsim; print(jsbsim.__version__)"],
                                    capture_output=True, text=True, env={**os.environ, "JSBSIM_DEBUG": "0"}
                                    ).stdout.strip().splitlines()[-1:]
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {"cpu": cpu, "cores": str(os.cpu_count()), "load_average": " ".join(f"{x:.1f}" for x in load),
            "python": platform.python_version(), "jsbsim": jsbsim_version[0] if jsbsim_version else "?",
            "system": f"{platform.system()} {platform.release()}"}


ENV: dict[str, str] = dict(os.environ)  # --code sets PYTHONPATH here


def timed(cmd: list[str], cwd: Path) -> tuple[float, float]:
    """(wall s, CPU s of the process and its children) of one run of ``cmd``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=ENV)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"bench_command: {' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def pairs(a: list[str], b: list[str], repeat: int, cwd: Path) -> dict[str, float]:
    """Alternate ``a`` and ``b`` ``repeat`` times (one warm-up pair first, not counted)."""
    timed(a, cwd)
    timed(b, cwd)
    wa, wb, ca, cb, ratios = [], [], [], [], []
    for i in range(repeat):
        order = ((a, wa, ca), (b, wb, cb)) if i % 2 == 0 else ((b, wb, cb), (a, wa, ca))
        for cmd, walls, cpus in order:
            w, c = timed(cmd, cwd)
            walls.append(w)
            cpus.append(c)
        ratios.append(wa[-1] / wb[-1])
    med = statistics.median
    return {"wall_s": med(wa), "floor_wall_s": med(wb), "ratio": med(wa) / med(wb), "ratio_of_pairs": med(ratios),
            "cpu_s": med(ca), "floor_cpu_s": med(cb), "cpu_ratio": med(ca) / med(cb)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=5, help="alternated pairs per case (median)")
    p.add_argument("--only", choices=("plots", "noplots", "parquet", "help"), action="append", default=None,
                   help="run only these cases (repeatable)")
    p.add_argument("--json", type=Path, default=None, help="also write the figures here")
    p.add_argument("--code", type=Path, default=ROOT,
                   help="time the harness of another checkout (e.g. a git worktree of an older commit) with "
                        "this environment's packages; its scenarios/lateral.yaml is flown")
    args = p.parse_args(argv)
    code = args.code.resolve()
    ENV["PYTHONPATH"] = str(code)  # before site-packages, so before this checkout's editable install
    info = machine()
    print("machine: " + ", ".join(f"{k} {v}" for k, v in info.items()))
    scenario = code / "scenarios" / "lateral.yaml"
    print(f"{args.repeat} alternated pairs per case, medians; scenario scenarios/lateral.yaml of {code}")
    py = sys.executable
    run = str(BIN / "aapf-run")
    results: dict[str, dict[str, float]] = {}
    with tempfile.TemporaryDirectory(prefix="bench-command-") as tmp:
        out = Path(tmp)
        bare_script = out / "bare_jsbsim.py"
        bare_script.write_text(BARE)

        def bare(duration_s: float) -> list[str]:
            steps = int(round(duration_s * 40)) * 3 - 3  # the loop's steps: 3 per update, none after the last
            return [py, str(bare_script), str(code), str(steps)]

        cases = {
            "plots": ("aapf-run lateral.yaml (100 s, three plots)",
                      [run, str(scenario), "--quiet", "--force", "--out", str(out / "plots")], bare(100.0)),
            "noplots": ("aapf-run lateral.yaml --set duration_s=600 --no-plots",
                        [run, str(scenario), "--quiet", "--force", "--no-plots", "--set", "duration_s=600", "--out",
                         str(out / "noplots")], bare(600.0)),
            "parquet": ("  the same, --format parquet",
                        [run, str(scenario), "--quiet", "--force", "--no-plots", "--format", "parquet", "--set",
                         "duration_s=600", "--out", str(out / "parquet")], bare(600.0)),
        }
        chosen = args.only or ["plots", "noplots", "parquet", "help"]
        print(f"\n{'command':<58} {'wall s':>7} {'bare s':>7} {'ratio':>6} {'pairs':>6}   {'CPU s':>6} "
              f"{'bare':>6} {'ratio':>6}")
        for key, (label, cmd, floor) in cases.items():
            if key not in chosen:
                continue
            r = pairs(cmd, floor, args.repeat, code)
            results[key] = r
            print(f"{label:<58} {r['wall_s']:7.2f} {r['floor_wall_s']:7.2f} {r['ratio']:5.2f}x {r['ratio_of_pairs']:5.2f}x"
                  f"   {r['cpu_s']:6.2f} {r['floor_cpu_s']:6.2f} {r['cpu_ratio']:5.2f}x")
        if "help" in chosen:
            print(f"\n{'--help (against python -c pass)':<58} {'wall s':>7} {'python':>7} {'extra':>6}")
            for name in ("aapf-run", "aapf-sweep", "aapf-plot", "aapf-report"):
                r = pairs([str(BIN / name), "--help"], [py, "-c", "pass"], args.repeat, ROOT)
                results[f"help {name}"] = r
                print(f"{name + ' --help':<58} {r['wall_s']:7.3f} {r['floor_wall_s']:7.3f} "
                      f"{r['wall_s'] - r['floor_wall_s']:6.3f}")
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"machine": info, "repeat": args.repeat, "results": results}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
