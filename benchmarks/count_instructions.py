"""The loop against bare JSBSim stepping in instructions executed: a ratio that load cannot move.

    .venv/bin/python benchmarks/count_instructions.py                  # scenarios/lateral.yaml, 100 s
    .venv/bin/python benchmarks/count_instructions.py --scenario scenarios/turn.yaml

``bench_loop.py`` times the loop and bare stepping side by side, but on a shared machine the
two times move by tens of percent between repeats (another process's cache use, the CPU's
clock). The instructions a run executes do not: this script runs three fresh processes under
valgrind's callgrind (``valgrind`` on the PATH; about 50 times slower than native, a few
minutes in all) with ``PYTHONHASHSEED=0``:

- ``setup``: the imports, the backend made and initialised (ICs, trim) as ``bench_loop.py``'s floor;
- ``bare``: the same, then ``fdm.run()`` in a loop for the steps the scenario's loop takes;
- ``loop``: the imports, the backend made, then ``run_scenario`` (which initialises it).

and prints ``(loop - setup) / (bare - setup)``: the loop's instructions (the leader's samples,
the controller, the log, the frame and the steps) per instruction of bare stepping. An
instruction is not a nanosecond (the loop's Python is branchier than JSBSim's arithmetic), so
this ratio and the timed one differ by a few percent; a change that removes instructions from
the loop shows here whatever the machine is doing.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

STAGE = r"""
import os, sys
os.environ.setdefault("JSBSIM_DEBUG", "0")
sys.path.insert(0, sys.argv[1])
mode, path = sys.argv[2], sys.argv[3]
from harness.config import load_scenario
from harness.sim.loop import backend_limits, initial_conditions, leader_trajectory, make_backend, run_scenario
scenario = load_scenario(path)
backend = make_backend(scenario)
if mode == "loop":
    run_scenario(scenario, backend=backend)
else:
    from harness.sim.leader import LeaderPath
    import numpy as np
    traj = LeaderPath(scenario.leader).sample(np.arange(1) / scenario.controller_rate_hz)
    backend.initialize(initial_conditions(scenario, traj), backend_limits(scenario))
    if mode == "bare":
        run = backend._fdm.run  # the raw binding: the floor
        for _ in range((scenario.n_updates - 1) * scenario.steps_per_update):
            run()
"""


def instructions(mode: str, scenario: Path, script: Path) -> int:
    """Instructions executed by one fresh process of ``mode`` (callgrind's total)."""
    env = {**os.environ, "PYTHONHASHSEED": "0", "JSBSIM_DEBUG": "0"}
    proc = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable, str(script), str(ROOT),
         mode, str(scenario)], capture_output=True, text=True, env=env, cwd=ROOT)
    found = re.search(r"Collected\s*:\s*(\d+)", proc.stderr)
    if proc.returncode != 0 or found is None:
        raise SystemExit(f"count_instructions: the {mode} run failed ({proc.returncode}): {proc.stderr.strip()[-400:]}")
    return int(found.group(1))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", type=Path, default=ROOT / "scenarios" / "lateral.yaml")
    args = p.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("count_instructions: valgrind is not on the PATH (apt install valgrind)", file=sys.stderr)
        return 2
    import tempfile

    with tempfile.TemporaryDirectory(prefix="count-instructions-") as tmp:
        script = Path(tmp) / "stage.py"
        script.write_text(STAGE)
        counts = {mode: instructions(mode, args.scenario.resolve(), script) for mode in ("setup", "bare", "loop")}
    steps = counts["bare"] - counts["setup"]
    flight = counts["loop"] - counts["setup"]
    print(f"instructions, {args.scenario.name}: setup {counts['setup'] / 1e6:,.0f} M, bare stepping "
          f"{steps / 1e6:,.0f} M, loop {flight / 1e6:,.0f} M")
    print(f"ratio loop / bare stepping: {flight / steps:.3f} (instructions; deterministic)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
