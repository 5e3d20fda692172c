"""What `aapf-aircraft new` costs on every model of the jsbsim package, and what it found.

    .venv/bin/python benchmarks/adopt_new_time.py            # every model
    .venv/bin/python benchmarks/adopt_new_time.py c310 B17   # some

Each model is adopted by a fresh process, ``aapf-aircraft new mN --from jsbsim:MODEL``, in a
temporary copy of the project's ``aircraft/`` (``AAPF_ROOT``), one after the other. Prints one
row per model: the exit status, the wall and CPU time of the process, the envelope's trims, and
the envelope or the first words of the one-line reason; then the machine and how many of the
adopted models took under 60 s of wall and of CPU time. Wall time depends on the machine's other
load; CPU time is the figure to compare between runs.
"""

from __future__ import annotations

import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_command  # noqa: E402  (machine(): the description of the machine)

from harness.backends.jsbsim import package_root  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
BUDGET_S = 60.0


def _run(cmd: list[str], env: dict[str, str]) -> tuple[int, float, float, str, str]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return proc.returncode, wall, cpu, proc.stdout, proc.stderr


def _found(code: int, out: str, err: str) -> tuple[str, str]:
    trims = re.search(r"found by trimming, (\d+) trims", out)
    env = re.search(r"envelope level flight (\S+ m/s)", out)
    if code == 0 and env:
        return (trims.group(1) if trims else "?"), env.group(1)
    reason = " ".join(err.split()).removeprefix("aapf-aircraft: error: ")
    reason = reason.split("adopt it again): ", 1)[-1]  # the envelope's own reason, not the folder's note
    count = trims or re.search(r"; (\d+) trims in ", reason)
    return (count.group(1) if count else "-"), reason[:110]


def main(argv: list[str]) -> int:
    pkg = package_root() / "aircraft"
    models = argv or sorted(p.name for p in pkg.iterdir() if (p / f"{p.name}.xml").is_file())
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copytree(ROOT / "aircraft", Path(tmp) / "aircraft")
        env = {**os.environ, "AAPF_ROOT": tmp, "JSBSIM_DEBUG": "0"}
        for i, model in enumerate(models):
            code, wall, cpu, out, err = _run([str(BIN / "aapf-aircraft"), "new", f"m{i}", "--from",
                                              f"jsbsim:{model}"], env)
            trims, what = _found(code, out, err)
            rows.append((model, code, wall, cpu, trims, what))
            print(f"{model:<18} exit {code}  {wall:6.1f} s wall  {cpu:6.1f} s CPU  {trims:>4} trims  {what}",
                  flush=True)
            shutil.rmtree(Path(tmp) / "aircraft" / f"m{i}", ignore_errors=True)
    adopted = [r for r in rows if "cannot " not in r[5] and "--from" not in r[5]]  # refused: exit 2, nothing made
    print("machine: " + ", ".join(f"{k} {v}" for k, v in bench_command.machine().items()))
    print(f"{len(rows)} models, {len(adopted)} adopted (not refused); of those, under {BUDGET_S:g} s: "
          f"{sum(r[2] < BUDGET_S for r in adopted)} by wall time, {sum(r[3] < BUDGET_S for r in adopted)} by CPU "
          f"time; the longest: {max((r[2] for r in adopted), default=0):.1f} s wall, "
          f"{max((r[3] for r in adopted), default=0):.1f} s CPU")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
