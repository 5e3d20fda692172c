"""``aapf-bench SUITE.yaml --out DIR``: the fair race between controllers (docs/benchmark.md).

Tunes every entry with the suite's one budget, flies the held-out test split with gain and
sensing perturbations, and writes ``leaderboard.csv``, ``leaderboard.md``, ``entries/`` and
``cost.json`` into DIR. Resumable: every finished trial and run is kept as it ends.

Exit codes: 0 done; 1 done, but some evaluation runs failed (each is a row); 2 bad input
(nothing ran); 130 Ctrl-C / 143 SIGTERM (rerun with --resume).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_INTERRUPTED, EXIT_OK, OneLineParser, interruptible

PROG = "aapf-bench"


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog=PROG, description="The fair race: tune every controller entry with one budget, fly the "
                                             "held-out test cases, write the leaderboard (docs/benchmark.md).")
    p.add_argument("suite", type=Path, metavar="SUITE", help="the suite YAML file (e.g. suites/gusttrack.yaml)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="the race's folder")
    p.add_argument("--resume", action="store_true", help="continue the race found in DIR (finished work is kept)")
    p.add_argument("--workers", type=int, default=2, metavar="N",
                   help="local worker processes (default 2; 0 flies in this process)")
    p.add_argument("--scheduler", default=None, metavar="ADDR",
                   help="run the tunes and flights as tasks on a Dask cluster instead (it must reach DIR)")
    p.add_argument("--backend", default="jsbsim", metavar="NAME",
                   help="flight model (default jsbsim: each scenario's own; point_mass for a fast dry run)")
    p.add_argument("--quick", action="store_true",
                   help="the same protocol at a smoke test's size: 2 trials, a few short cases")
    p.add_argument("--quiet", action="store_true", help="no progress bars and no summary")
    return p


def _err(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return interruptible(PROG, lambda: _main(args), note="every finished trial and run is kept; rerun with --resume")


def _main(args: argparse.Namespace) -> int:
    from harness.bench import SuiteError, load_suite, quick_suite, run_race

    def say(text: str) -> None:
        if not args.quiet:
            print(f"{PROG}: {text}", file=sys.stderr)

    try:
        suite = load_suite(args.suite)
        if args.quick:
            suite = quick_suite(suite)
        say(f"{suite.name}: {len(suite.entries)} entries on {', '.join(suite.spec.aircraft)}; "
            f"{len(suite.train)} training flights, {len(suite.test)} test flights per entry -> {args.out}")
        res = run_race(suite, args.out, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                       backend=args.backend, progress=not args.quiet, on_phase=say)
    except SuiteError as err:
        _err(str(err))
        return EXIT_BAD_INPUT
    except OSError as err:  # a full disk while the outputs are written (each is whole or the old one)
        _err(f"--out: cannot write in {str(args.out)!r} ({err.strerror or err})")
        return EXIT_BAD_INPUT
    if res.interrupted:
        _err("interrupted: every finished trial and run is kept; rerun with --resume")
        return EXIT_INTERRUPTED
    if not args.quiet:
        for key in ("md", "csv"):
            print(f"  {res.paths[key]}", file=sys.stderr)
        print(f"{PROG}: {res.runs} evaluation runs ({res.failed} failed), "
              f"{sum(int(t['finished']) for t in res.tuned.values())} tuning trials; "
              f"{res.wall_s:.0f} s wall, {res.cpu_s:.0f} s CPU (this process and its workers) "
              f"with --workers {args.workers}", file=sys.stderr)
    return EXIT_OK if res.failed == 0 else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
