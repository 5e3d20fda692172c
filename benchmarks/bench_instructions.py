"""Whole commands against bare JSBSim in instructions executed: figures a loaded machine cannot move.

    .venv/bin/python benchmarks/bench_instructions.py               # every case (about 20 min under load)
    .venv/bin/python benchmarks/bench_instructions.py --only noplots --only help --jobs 2
    .venv/bin/python benchmarks/bench_instructions.py --json runs/bench_instructions.json

Every case is a fresh process under valgrind's callgrind (``valgrind`` on the PATH; about 50
times slower than native) with ``PYTHONHASHSEED=0``, so its count is the same on a quiet
machine and on a loaded one. The floor is a bare script that loads the Zagi, spins it up and
trims it at the scenario's altitude and airspeed through ``JSBSimBackend`` (as
``bench_command.py``'s floor), then calls ``fdm.run()`` for the steps the loop takes
(``3 * 40 * duration_s - 3``, 1/120 s each).

Children: ``aapf-run`` forks a CSV writer and, with figures, a plotting process that draws
the three figures; a sweep's workers are spawned. A forked process would inherit callgrind's
counters at the fork, so the counters are dumped and zeroed just before every fork
(``--dump-before=_Fork``): each process's files hold its own instructions only, a spawned one
(``--trace-children=yes``) starts from zero anyway, and the processes add up without counting
anything twice. The table gives the command's main process, its children, and all of them.

Bytecode: the project's modules are compiled first (``compileall``, into the ``__pycache__``
folders git ignores), as an installed package's are, and the counts run with
``PYTHONDONTWRITEBYTECODE`` unset; ``--no-bytecode`` counts with the caches removed and not
written, as in an environment that sets that variable (every module compiled on every start).

Derived rows:

- the loop per simulated second: the main process of the 600 s run less that of the 100 s run,
  over 500 s (the floor's the same way);
- start-up: the 100 s run's main process less 100 s of that loop (what does not grow with the
  flight: imports, the scenario read, the model loaded, the files written);
- a sweep's per run: ``aapf-sweep --workers 0`` (in one process) of ``N + k`` runs less ``N``
  runs, over ``k``, against the same difference for a floor script that loads and flies the
  model ``N`` and ``N + k`` times in one process.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_command  # noqa: E402  (its bytecode() and machine(): one way of setting up and describing a run)

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
SCENARIO = ROOT / "scenarios" / "lateral.yaml"

FLOOR = r"""
import os, sys
os.environ.setdefault("JSBSIM_DEBUG", "0")
sys.path.insert(0, sys.argv[1])
from harness.backends.jsbsim import JSBSimBackend
from harness.backends.base import InitialConditions, Limits
steps, runs = int(sys.argv[2]), int(sys.argv[3])
for _ in range(runs):
    backend = JSBSimBackend(aircraft="zagi", sim_rate_hz=120.0)
    backend.initialize(InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=150.0, heading_rad=0.0,
                                         airspeed_mps=15.0, north_m=0.0, east_m=0.0),
                       Limits(roll_limit_rad=0.5236, pitch_limit_rad=0.2618, airspeed_min_mps=10.0,
                              airspeed_max_mps=20.0))
    run = backend._fdm.run  # the raw binding: the floor
    for _ in range(steps):
        run()
    del run, backend
"""

SWEEP = """name: bench_instructions
base: {base}
grid:
  seed: [{seeds}]
"""


@dataclass(frozen=True)
class Count:
    """Instructions of one command: its main process and the sum of its children's own."""

    main: int
    children: int
    n_children: int

    @property
    def total(self) -> int:
        return self.main + self.children


def floor_steps(duration_s: float) -> int:
    return int(round(duration_s * 40)) * 3 - 3  # 3 steps per update, none after the last


ENV: dict[str, str] = {**os.environ, "PYTHONHASHSEED": "0", "JSBSIM_DEBUG": "0", "MPLBACKEND": "Agg"}


def counted(cmd: list[str], work: Path, tag: str) -> Count:
    """Run ``cmd`` under callgrind (children traced, counters zeroed before every fork)."""
    out = work / f"cg-{tag}"
    out.mkdir()
    env = ENV
    proc = subprocess.Popen(
        ["valgrind", "--tool=callgrind", "--trace-children=yes", "--dump-before=_Fork", "--dump-instr=no",
         "--dump-line=no", f"--callgrind-out-file={out}/cg.%p", *cmd],
        cwd=work, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    _, err = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"bench_instructions: {' '.join(cmd)} failed ({proc.returncode}): {err.strip()[-600:]}")
    per_pid: dict[int, int] = {}
    for f in out.iterdir():
        pid = int(f.name.split(".")[1])
        found = re.search(r"^summary:\s*(\d+)", f.read_text(errors="replace"), re.MULTILINE)
        if found is None:
            raise SystemExit(f"bench_instructions: no summary in {f}")
        per_pid[pid] = per_pid.get(pid, 0) + int(found.group(1))
    shutil.rmtree(out)
    main = per_pid.pop(proc.pid)
    return Count(main=main, children=sum(per_pid.values()), n_children=len(per_pid))


def cases(work: Path, sweep_runs: tuple[int, int]) -> dict[str, list[str]]:
    py, run = sys.executable, str(BIN / "aapf-run")
    floor = work / "floor.py"
    floor.write_text(FLOOR)

    def aapf_run(tag: str, *extra: str) -> list[str]:
        return [py, run, str(SCENARIO), "--quiet", "--force", "--out", str(work / f"out-{tag}"), *extra]

    def sweep(n: int) -> list[str]:
        path = work / f"sweep{n}.yaml"
        path.write_text(SWEEP.format(base=SCENARIO, seeds=", ".join(str(i) for i in range(n))))
        return [py, str(BIN / "aapf-sweep"), str(path), "--workers", "0", "--quiet", "--force", "--out",
                str(work / f"sweep{n}.csv")]

    n, m = sweep_runs
    return {
        "floor100": [py, str(floor), str(ROOT), str(floor_steps(100)), "1"],
        "floor600": [py, str(floor), str(ROOT), str(floor_steps(600)), "1"],
        f"floor100x{m}": [py, str(floor), str(ROOT), str(floor_steps(100)), str(m)],
        **({} if n == 1 else {f"floor100x{n}": [py, str(floor), str(ROOT), str(floor_steps(100)), str(n)]}),
        "noplots100": aapf_run("noplots100", "--no-plots"),
        "noplots600": aapf_run("noplots600", "--no-plots", "--set", "duration_s=600"),
        "plots100": aapf_run("plots100"),
        "plots600": aapf_run("plots600", "--set", "duration_s=600"),
        "help": [py, run, "--help"],
        "python": [py, "-c", "pass"],
        f"sweep{n}": sweep(n),
        f"sweep{m}": sweep(m),
    }


GROUPS = ("noplots", "plots", "help", "sweep")


def group_cases(group: str, sweep_runs: tuple[int, int]) -> tuple[str, ...]:
    n, m = sweep_runs
    return {"noplots": ("floor100", "floor600", "noplots100", "noplots600"),
            "plots": ("floor100", "floor600", "plots100", "plots600"),
            "help": ("help", "python"),
            "sweep": ("floor100" if n == 1 else f"floor100x{n}", f"floor100x{m}", f"sweep{n}", f"sweep{m}")}[group]


def table(c: dict[str, Count], sweep_runs: tuple[int, int]) -> list[tuple[str, str, str, str]]:
    """(what, this project, floor, ratio) rows for the cases counted."""
    rows: list[tuple[str, str, str, str]] = []

    def g(v: float) -> str:
        return f"{v / 1e9:.3f} G"

    def m(v: float) -> str:
        return f"{v / 1e6:.2f} M"

    def add(what: str, ours: float, floor: float | None, fmt=g) -> None:
        rows.append((what, fmt(ours), "" if floor is None else fmt(floor),
                     "" if floor is None or floor == 0 else f"{ours / floor:.2f}x"))

    f100, f600 = c.get("floor100"), c.get("floor600")
    for d, f in ((600, f600), (100, f100)):
        if f"noplots{d}" in c:
            r = c[f"noplots{d}"]
            base = None if f is None else f.total
            add(f"`aapf-run lateral.yaml --no-plots`, {d} s: main process", r.main, base)
            add(f"  its children ({r.n_children}: the CSV writer), their own", r.children, None)
            add("  all processes", r.total, base)
    if "noplots100" in c and "noplots600" in c and f100 and f600:
        loop = (c["noplots600"].main - c["noplots100"].main) / 500.0
        floor_loop = (f600.total - f100.total) / 500.0
        add("the loop per simulated second (600 s less 100 s, main process)", loop, floor_loop, m)
        add("start-up: the 100 s run less 100 s of loop (main process)", c["noplots100"].main - 100 * loop,
            f100.total - 100 * floor_loop)
    for d, f in ((100, f100), (600, f600)):
        if f"plots{d}" in c:
            r = c[f"plots{d}"]
            base = None if f is None else f.total
            add(f"`aapf-run lateral.yaml` (three figures), {d} s: main process", r.main, base)
            add(f"  its children ({r.n_children}: the CSV writer, the plotting process), their own", r.children, None)
            add("  all processes", r.total, base)
    if "help" in c:
        py = c.get("python")
        add("`aapf-run --help` (against `python -c pass`)", c["help"].total, None if py is None else py.total)
    n, k = sweep_runs
    if f"sweep{n}" in c and f"sweep{k}" in c:
        per = (c[f"sweep{k}"].total - c[f"sweep{n}"].total) / (k - n)
        fn = c["floor100"] if n == 1 else c.get(f"floor100x{n}")
        fk = c.get(f"floor100x{k}")
        floor_per = None if fn is None or fk is None else (fk.total - fn.total) / (k - n)
        add(f"a sweep's per run (`aapf-sweep --workers 0`, {k} runs less {n}, 100 s each)", per, floor_per)
    return rows


def machine() -> str:
    return ", ".join(f"{k} {v}" for k, v in bench_command.machine().items())


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--only", choices=tuple(GROUPS), action="append", default=None,
                   help="count only these groups of cases (repeatable; default all)")
    p.add_argument("--jobs", type=int, default=1, help="valgrind processes at a time (default 1)")
    p.add_argument("--sweep-runs", type=int, nargs=2, default=(1, 3), metavar=("N", "N_PLUS_K"),
                   help="the two sweeps' sizes (default 1 3)")
    p.add_argument("--json", type=Path, default=None, help="also write the counts here")
    p.add_argument("--no-bytecode", action="store_true",
                   help="count without the project's bytecode caches (removed first, not written)")
    p.add_argument("--code", type=Path, default=None,
                   help="count the harness of another checkout (e.g. a git worktree of an older commit) with "
                        "this environment's packages")
    args = p.parse_args(argv)
    if args.code is not None:
        global ROOT, SCENARIO
        ROOT = args.code.resolve()
        SCENARIO = ROOT / "scenarios" / "lateral.yaml"
        ENV["PYTHONPATH"] = str(ROOT)  # before site-packages, so before this checkout's editable install
    if shutil.which("valgrind") is None:
        print("bench_instructions: valgrind is not on the PATH (apt install valgrind)", file=sys.stderr)
        return 2
    sweep_runs = (args.sweep_runs[0], args.sweep_runs[1])
    if not 1 <= sweep_runs[0] < sweep_runs[1]:
        p.error("--sweep-runs: N must be at least 1 and less than N_PLUS_K")
    print(f"machine: {machine()}")
    bench_command.bytecode(ROOT, cached=not args.no_bytecode, env=ENV)
    print(f"harness of {ROOT}; scenario scenarios/lateral.yaml; the project's bytecode "
          f"{'not cached' if args.no_bytecode else 'cached'}")
    groups = args.only or list(GROUPS)
    with tempfile.TemporaryDirectory(prefix="bench-instructions-") as tmp:
        work = Path(tmp)
        every = cases(work, sweep_runs)
        wanted = {key for g in groups for key in group_cases(g, sweep_runs)}
        chosen = [key for key in every if key in wanted]
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            counts = dict(zip(chosen, pool.map(lambda key: counted(every[key], work, key), chosen)))
    rows = table(counts, sweep_runs)
    head = ("what", "this project", "bare JSBSim", "ratio")
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(4)]
    print()
    for r in [head, tuple("-" * w for w in widths), *rows]:
        print("| " + " | ".join(f"{v:<{w}}" if i == 0 else f"{v:>{w}}" for i, (v, w) in enumerate(zip(r, widths)))
              + " |")
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({key: {"main": v.main, "children": v.children, "n_children": v.n_children}
                                         for key, v in counts.items()}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
