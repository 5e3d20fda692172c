"""The three figures of ``aapf-run`` in instructions, phase by phase: what a plotting process spends.

    .venv/bin/python benchmarks/bench_figures.py                 # the plotting process's import
    .venv/bin/python benchmarks/bench_figures.py --full-import   # matplotlib imported as usual

The run (``scenarios/lateral.yaml``, 100 s) is flown first, natively, and its time series
saved; then one process under valgrind's callgrind (``valgrind`` on the PATH) loads it and
goes through the phases of the background plotter (harness/outputs/background.py): importing
:mod:`harness.outputs.plots`, the warm-up (fonts, mathtext), then the field, the track and the
errors figures. Between two phases the process forks and the parent waits and exits, so with
``--dump-before=_Fork`` each process's counters hold one phase: deterministic counts, which a
loaded machine cannot move. The PNGs are written to a temporary folder and dropped.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "lateral.yaml"

SAVE = r"""
import pickle, sys
import numpy as np
from harness import api
res = api.run(sys.argv[1])
np.save(sys.argv[2] + "/data.npy", res.data)
with open(sys.argv[2] + "/meta.pickle", "wb") as f:
    pickle.dump((res.scenario, res.columns, res.divergence, res.trim, res.wall_s, res.versions), f)
"""

PHASES = r"""
import os, pickle, sys
from pathlib import Path

def phase(name):
    sys.stdout.flush()
    pid = os.fork()
    if pid:
        os.waitpid(pid, 0)
        os._exit(0)
    print(name, os.getpid(), flush=True)  # this process counts what follows, up to the next phase

work, full = Path(sys.argv[1]), sys.argv[2] == "full"
phase("loading the run (numpy, harness.sim.loop, the saved series)")
import numpy as np
from harness.sim.loop import RunResult
scenario, columns, divergence, trim, wall_s, versions = pickle.loads((work / "meta.pickle").read_bytes())
res = RunResult(scenario=scenario, columns=columns, data=np.load(work / "data.npy"), trim=trim,
                divergence=divergence, wall_s=wall_s, versions=versions)
phase("importing harness.outputs.plots (matplotlib)")
if full:
    from harness.outputs import plots
else:
    from harness.outputs.background import _import_plots
    plots = _import_plots()
phase("warm-up (font, mathtext parser)")
plots.warm_up()
phase("field.png")
plots.field_figure(res.scenario.controller, res.scenario.leader.speed.final_mps, work / "field.png")
phase("track.png")
plots.track_figure(res, work / "track.png")
phase("errors.png")
plots.errors_figure(res, work / "errors.png")
phase("exit")
"""


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--full-import", action="store_true",
                   help="import harness.outputs.plots as the command's own process does (not the plotting process's way)")
    args = p.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("bench_figures: valgrind is not on the PATH (apt install valgrind)", file=sys.stderr)
        return 2
    env = {**os.environ, "PYTHONHASHSEED": "0", "JSBSIM_DEBUG": "0", "MPLBACKEND": "Agg"}
    with tempfile.TemporaryDirectory(prefix="bench-figures-") as tmp:
        work = Path(tmp)
        subprocess.run([sys.executable, "-c", SAVE, str(SCENARIO), str(work)], check=True, env=env, cwd=ROOT)
        (work / "phases.py").write_text(PHASES)
        out = work / "cg"
        out.mkdir()
        proc = subprocess.run(
            ["valgrind", "--tool=callgrind", "--dump-before=_Fork", "--dump-instr=no", "--dump-line=no",
             f"--callgrind-out-file={out}/cg.%p", sys.executable, str(work / "phases.py"), str(work),
             "full" if args.full_import else "lean"],
            env=env, cwd=ROOT, capture_output=True, text=True)
        if proc.returncode != 0:
            raise SystemExit(f"bench_figures: the counted process failed ({proc.returncode}): {proc.stderr[-600:]}")
        per_pid: dict[int, int] = {}
        for f in out.iterdir():
            pid = int(f.name.split(".")[1])
            found = re.search(r"^summary:\s*(\d+)", f.read_text(errors="replace"), re.MULTILINE)
            per_pid[pid] = per_pid.get(pid, 0) + (int(found.group(1)) if found else 0)
    phases = [line.rsplit(" ", 1) for line in proc.stdout.splitlines() if line.strip()]
    rows = [(name, per_pid.get(int(pid), 0)) for name, pid in phases]
    print(f"plotting process's phases, scenarios/lateral.yaml (100 s); matplotlib imported "
          f"{'as usual' if args.full_import else 'as the plotting process does'}")
    width = max(len(name) for name, _ in rows)
    for name, count in rows:
        print(f"  {name:<{width}}  {count / 1e6:8,.0f} M")
    figures = sum(c for name, c in rows if name.endswith(".png"))
    print(f"  {'the three figures':<{width}}  {figures / 1e6:8,.0f} M")
    return 0


if __name__ == "__main__":
    sys.exit(main())
