"""Whole commands against bare JSBSim, as a user times them: each a fresh process.

    .venv/bin/python benchmarks/bench_command.py              # 5 alternated pairs per case
    .venv/bin/python benchmarks/bench_command.py --repeat 7 --json runs/bench_command.json
    .venv/bin/python benchmarks/bench_command.py --only plots --repeat 15 --against ../old   # A/B in one run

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

``--against OTHER`` times another checkout's harness in the same rounds: each round runs this
code, the other and the floor in a rotated order, so the two are compared under the same
drift of the machine (two separate runs of this script on this 2-core machine differ by 10 to
30 %). Bytecode: as :mod:`bench_instructions`, the project's modules are compiled first
(``compileall``, into the ``__pycache__`` folders git ignores), as an installed package's
are, and the commands run with ``PYTHONDONTWRITEBYTECODE`` unset; in an environment that sets
it and has no caches, every command compiles every module of the project it imports
(0.1 to 0.15 s of CPU for ``aapf-run``): ``--no-bytecode`` times that case.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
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


PACKAGES = ("aapf_pid", "baselines", "harness")


def bytecode(root: Path, cached: bool, env: dict[str, str]) -> None:
    """Compile the project's modules of ``root`` into their caches (and let the commands of
    ``env`` read them), or remove the caches and have the commands run without writing any."""
    if cached:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        subprocess.run([sys.executable, "-m", "compileall", "-q", *(str(root / p) for p in PACKAGES)],
                       check=True, env=env, stdout=subprocess.DEVNULL)
    else:
        env["PYTHONDONTWRITEBYTECODE"] = "1"
        for p in PACKAGES:
            for cache in (root / p).rglob("__pycache__"):
                shutil.rmtree(cache)


def timed(cmd: list[str], cwd: Path, env: dict[str, str] | None = None) -> tuple[float, float]:
    """(wall s, CPU s of the process and its children) of one run of ``cmd``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                          env=ENV if env is None else env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"bench_command: {' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def rounds(runs: dict[str, tuple[list[str], dict[str, str]]], repeat: int, cwd: Path, floor: str = "floor"
           ) -> dict[str, dict[str, float]]:
    """Each of ``runs`` (name: command, environment) once per round, ``repeat`` rounds, the
    order rotated from round to round (one warm-up round first, not counted); for each run but
    ``floor``, its medians against the floor's: the ratio of the medians, and the median of
    the rounds' ratios (robust when the machine's load drifts between rounds)."""
    names = list(runs)
    for name in names:
        timed(runs[name][0], cwd, runs[name][1])
    walls: dict[str, list[float]] = {n: [] for n in names}
    cpus: dict[str, list[float]] = {n: [] for n in names}
    for i in range(repeat):
        order = names[i % len(names):] + names[:i % len(names)]
        if (i // len(names)) % 2:
            order.reverse()
        for name in order:
            w, c = timed(runs[name][0], cwd, runs[name][1])
            walls[name].append(w)
            cpus[name].append(c)
    med = statistics.median
    out = {}
    for name in names:
        if name == floor:
            continue
        ws, cs, fws, fcs = walls[name], cpus[name], walls[floor], cpus[floor]
        out[name] = {"wall_s": med(ws), "floor_wall_s": med(fws), "ratio": med(ws) / med(fws),
                     "ratio_of_pairs": med(a / b for a, b in zip(ws, fws, strict=True)),
                     "cpu_s": med(cs), "floor_cpu_s": med(fcs), "cpu_ratio": med(cs) / med(fcs),
                     "cpu_ratio_of_pairs": med(a / b for a, b in zip(cs, fcs, strict=True))}
    return out


def pairs(a: list[str], b: list[str], repeat: int, cwd: Path) -> dict[str, float]:
    """``a`` against ``b``, alternated ``repeat`` times (:func:`rounds`)."""
    return rounds({"a": (a, ENV), "floor": (b, ENV)}, repeat, cwd)["a"]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=5, help="alternated pairs per case (median)")
    p.add_argument("--only", choices=("plots", "noplots", "parquet", "help"), action="append", default=None,
                   help="run only these cases (repeatable)")
    p.add_argument("--json", type=Path, default=None, help="also write the figures here")
    p.add_argument("--code", type=Path, default=ROOT,
                   help="time the harness of another checkout (e.g. a git worktree of an older commit) with "
                        "this environment's packages; its scenarios/lateral.yaml is flown")
    p.add_argument("--against", type=Path, default=None,
                   help="also time the harness of this other checkout, in the same rounds (the flights only)")
    p.add_argument("--no-bytecode", action="store_true",
                   help="time without the project's bytecode caches (removed first, not written)")
    args = p.parse_args(argv)
    code = args.code.resolve()
    ENV["PYTHONPATH"] = str(code)  # before site-packages, so before this checkout's editable install
    other = None if args.against is None else args.against.resolve()
    other_env = {**ENV, "PYTHONPATH": str(other)}
    for root, env in ((code, ENV), *(() if other is None else ((other, other_env),))):
        bytecode(root, cached=not args.no_bytecode, env=env)
    info = machine()
    print("machine: " + ", ".join(f"{k} {v}" for k, v in info.items()))
    scenario = code / "scenarios" / "lateral.yaml"
    print(f"{args.repeat} alternated rounds per case, medians; scenario scenarios/lateral.yaml of {code}; "
          f"the project's bytecode {'not cached' if args.no_bytecode else 'cached'}")
    if other is not None:
        print(f"against: the harness of {other} (its lines marked 'against'), in the same rounds")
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
              f"{'bare':>6} {'ratio':>6} {'pairs':>6}")
        for key, (label, cmd, floor) in cases.items():
            if key not in chosen:
                continue
            runs = {"this": (cmd, ENV), "floor": (floor, ENV)}
            if other is not None:
                runs["against"] = ([*cmd[:1], str(other / "scenarios" / "lateral.yaml"), *cmd[2:]], other_env)
            got = rounds(runs, args.repeat, code)
            for name, r in got.items():
                results[key if name == "this" else f"{key} against"] = r
                shown = label if name == "this" else "  against: the same"
                print(f"{shown:<58} {r['wall_s']:7.2f} {r['floor_wall_s']:7.2f} {r['ratio']:5.2f}x "
                      f"{r['ratio_of_pairs']:5.2f}x   {r['cpu_s']:6.2f} {r['floor_cpu_s']:6.2f} {r['cpu_ratio']:5.2f}x "
                      f"{r['cpu_ratio_of_pairs']:5.2f}x")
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
