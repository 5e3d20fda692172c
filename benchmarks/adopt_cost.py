"""What adopting a model costs, as a user times it: each command of docs/aircraft.md's J3Cub
walk-through a fresh process, against one flight of the lateral case on the adopted aircraft.

    .venv/bin/python benchmarks/adopt_cost.py              # 3 rounds
    .venv/bin/python benchmarks/adopt_cost.py --repeat 5

In a temporary copy of the project's ``aircraft/`` and ``scenarios/`` (``AAPF_ROOT``), each
round runs ``aapf-aircraft new cub --from jsbsim:J3Cub``, ``aapf-aircraft tune cub``,
``aapf-aircraft check cub`` and ``aapf-run scenarios/lateral.yaml --set aircraft=cub --set
controller.type=linear_pid --set speeds=adapt --no-plots`` one after the other (the folder
removed before each ``new``), so the four are timed side by side under the same load. Prints
the machine, the median wall and CPU time of each command, and each command's median wall and
CPU time over the flight's: the figures to quote (the machine's speed drifts between sessions).
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_command  # noqa: E402  (its timed() and machine(): one way of timing a process)

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent

COMMANDS = (
    ("new", [str(BIN / "aapf-aircraft"), "new", "cub", "--from", "jsbsim:J3Cub"]),
    ("tune", [str(BIN / "aapf-aircraft"), "tune", "cub"]),
    ("check", [str(BIN / "aapf-aircraft"), "check", "cub"]),
    ("fly", [str(BIN / "aapf-run"), "scenarios/lateral.yaml", "--set", "aircraft=cub", "--set",
             "controller.type=linear_pid", "--set", "speeds=adapt", "--no-plots", "--quiet",
             "--force", "--out", "runs/cub-lateral"]),
)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=3, help="rounds of the four commands (default 3)")
    args = p.parse_args(argv)
    print("machine: " + ", ".join(f"{k} {v}" for k, v in bench_command.machine().items()))
    walls: dict[str, list[float]] = {name: [] for name, _ in COMMANDS}
    cpus: dict[str, list[float]] = {name: [] for name, _ in COMMANDS}
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        shutil.copytree(ROOT / "aircraft", root / "aircraft")
        shutil.copytree(ROOT / "scenarios", root / "scenarios")
        bench_command.ENV["AAPF_ROOT"] = str(root)
        os.environ["AAPF_ROOT"] = str(root)
        for _ in range(max(1, args.repeat)):
            shutil.rmtree(root / "aircraft" / "cub", ignore_errors=True)
            for name, cmd in COMMANDS:
                wall, cpu = bench_command.timed(cmd, root)
                walls[name].append(wall)
                cpus[name].append(cpu)
    med = statistics.median
    fly_wall, fly_cpu = med(walls["fly"]), med(cpus["fly"])
    print(f"{'command':<8} {'wall s':>8} {'CPU s':>8} {'wall / fly':>11} {'CPU / fly':>10}")
    for name, _ in COMMANDS:
        w, c = med(walls[name]), med(cpus[name])
        print(f"{name:<8} {w:8.2f} {c:8.2f} {w / fly_wall:11.2f} {c / fly_cpu:10.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
