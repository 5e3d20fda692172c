"""``aapf-tune TUNE.yaml``: tune a controller's gains with Optuna (docs/tuning.md).

``aapf-tune --evaluate EVAL.yaml``: fly tuned and stated controllers on held-out cases and
write the comparison ('Which controller to fly', docs/reproduction/which_controller.md).

Exit codes: 0 done; 1 no trial finished, or an evaluation run failed (its row is kept);
2 bad input (nothing ran); 130 Ctrl-C (the study keeps every finished trial: --resume).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, OneLineParser, interruptible

EXIT_INTERRUPTED = 130
PROG = "aapf-tune"


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog=PROG, description="Tune a controller with Optuna, or compare tuned controllers on "
                                             "held-out cases (docs/tuning.md).")
    p.add_argument("files", type=Path, nargs="+", metavar="FILE",
                   help="a tune YAML file (or, with --evaluate, one or more evaluation files)")
    p.add_argument("--trials", type=int, default=None, metavar="N",
                   help="finished trials the study should hold (default: the file's `trials`)")
    p.add_argument("--workers", type=int, default=1, metavar="N",
                   help="worker processes sharing the study (default 1: this process)")
    p.add_argument("--scheduler", default=None, metavar="ADDR",
                   help="run the workers as tasks on a Dask cluster (they must reach --storage)")
    p.add_argument("--storage", default=None, metavar="URL",
                   help="Optuna storage URL (default sqlite:///OUT/study.db)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output folder (default runs/tune/<name>; with --evaluate runs/heldout/<name>)")
    p.add_argument("--resume", action="store_true", help="continue the study (or evaluation CSV) found there")
    p.add_argument("--backend", default="jsbsim", metavar="NAME",
                   help="flight model: a registered backend (aapf-run --list backends; the default, jsbsim, flies "
                        "each scenario's own backend key) or module:callable")
    p.add_argument("--evaluate", action="store_true",
                   help="FILE(s) are evaluation files: fly them (resumable) and write the report section")
    p.add_argument("--report", type=Path, default=None, metavar="MD",
                   help="with --evaluate: the Markdown to write (default docs/reproduction/which_controller.md)")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    return p


def _err(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    # Ctrl-C and SIGTERM: the trial in flight is marked failed, the outputs of the finished
    # ones written (exit 130 / 143); a signal while they are written leaves the old ones whole.
    return interruptible(PROG, lambda: _main(args), note="every finished trial is in the study; rerun with --resume")


def _main(args: argparse.Namespace) -> int:
    if args.evaluate:
        return _evaluate(args)
    if len(args.files) != 1:
        _err(f"expected one tune file, got {len(args.files)}")
        return EXIT_BAD_INPUT
    from harness.tune.spec import TuneError, load_tune

    out: Path | None = args.out
    try:
        tune = load_tune(args.files[0])
        for note in tune.notes:  # e.g. the keys a controller.type switch dropped
            print(f"{PROG}: note: {note}", file=sys.stderr)
        from harness.tune.study import run_tune

        out = args.out if args.out is not None else Path("runs") / "tune" / tune.name
        if not args.quiet:
            print(f"{tune.name}: {len(tune.cases)} training cases, {len(tune.spec.space)} parameters, "
                  f"sampler {tune.spec.sampler.type}, pruner {tune.spec.pruner.type} -> {out}", file=sys.stderr)
        result = run_tune(tune, out, trials=args.trials, workers=args.workers, scheduler=args.scheduler,
                          storage=args.storage, resume=args.resume, backend=args.backend, progress=not args.quiet)
    except TuneError as err:  # the one error type of study files and options (a bad --backend too)
        _err(str(err))
        return EXIT_BAD_INPUT
    except OSError as err:  # a full disk while the outputs are written (each is whole or the old one)
        _err(f"--out: cannot write in {str(out)!r} ({err.strerror or err})")
        return EXIT_BAD_INPUT
    if not args.quiet:
        print(f"{tune.name}: {result.finished} finished trials ({result.resumed} before this call), "
              f"best {result.best_value:.6g} (trial {result.best_trial}); {result.wall_s:.1f} s wall", file=sys.stderr)
        for k, v in result.best_params.items():
            print(f"  {k} = {v:.6g}" if isinstance(v, float) else f"  {k} = {v}", file=sys.stderr)
        for k, p in result.paths.items():
            print(f"  {k}: {p}", file=sys.stderr)
    if result.interrupted:
        _err("interrupted: every finished trial is in the study; rerun with --resume")
        return EXIT_INTERRUPTED
    return EXIT_OK if result.best_trial >= 0 else EXIT_FAILED


def _evaluate(args: argparse.Namespace) -> int:
    from harness.outputs.owned import OutputRefused
    from harness.report.paper.compare import write_report
    from harness.sweep.spec import SweepError
    from harness.tune.evaluate import evaluate_files

    try:
        res = evaluate_files(args.files, out=args.out, report=args.report, workers=args.workers,
                             scheduler=args.scheduler, resume=args.resume, backend=args.backend,
                             progress=not args.quiet, write_report=write_report)
    except SweepError as err:
        _err(str(err))
        return EXIT_BAD_INPUT
    except OutputRefused as err:  # a --report (or its figure) aapf-tune did not write
        _err(str(err))
        return EXIT_BAD_INPUT
    except OSError as err:  # a full disk: each file is whole or the old one
        _err(f"--report: cannot write ({err.strerror or err})")
        return EXIT_BAD_INPUT
    if not args.quiet:
        print(f"report: {res.report}; {res.failed} failed runs of {res.total}", file=sys.stderr)
    if res.interrupted:
        return EXIT_INTERRUPTED
    return EXIT_OK if res.failed == 0 else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
