"""``aapf-run SCENARIO.yaml``: fly one scenario, write its data, figures and summary.

Exit codes: 0 ok; 1 the run diverged or an ``expect`` bound failed; 2 bad input.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, OneLineParser  # noqa: F401
from harness.metrics.names import console_keys

TABLE_KEYS = console_keys()
"""The figures printed after a run (harness.metrics.names marks them)."""


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="aapf-run", description="Fly an AAPF-PID position-tracking scenario on JSBSim.")
    p.add_argument("scenario", type=Path, help="scenario YAML file")
    p.add_argument("--out", type=Path, default=None, help="output folder (default runs/<scenario name>)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario value by dotted path, e.g. controller.gamma=10 (repeatable)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary table")
    return p


def format_table(summary: dict) -> str:
    rows = [(k, summary[k]) for k in TABLE_KEYS if k in summary]
    width = max(len(k) for k, _ in rows) if rows else 10
    lines = [f"{'figure':<{width}}  value", f"{'-' * width}  ---------"]
    for k, v in rows:
        text = "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.4g}"
        lines.append(f"{k:<{width}}  {text}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from harness.config import ScenarioError, load_scenario, parse_override

    try:
        overrides = [parse_override(text) for text in args.overrides]
        scenario = load_scenario(args.scenario, overrides)
    except ScenarioError as err:
        print(f"aapf-run: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    out_dir = args.out if args.out is not None else Path("runs") / scenario.name
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        print(f"aapf-run: error: --out: cannot create {str(out_dir)!r} ({err.strerror})", file=sys.stderr)
        return EXIT_BAD_INPUT
    if scenario.followers:  # a formation: its own runner and outputs (harness/cli/formation.py)
        from harness.cli.formation import run_formation_cli

        return run_formation_cli(scenario, out_dir, plots=not args.no_plots, quiet=args.quiet)

    from tqdm import tqdm

    from harness import api

    bar = tqdm(total=scenario.n_updates, unit="upd", desc=scenario.name, disable=True if args.quiet else None,
               delay=0.5, leave=False, file=sys.stderr)

    def progress(done: int, total: int) -> None:
        bar.update(done - bar.n)

    from harness.sim.loop import make_backend

    try:
        backend = make_backend(scenario)  # only loading the model here: its errors are bad input
    except (FileNotFoundError, ValueError, RuntimeError) as err:
        bar.close()
        reason = " ".join(str(err).split())  # JSBSim's messages span lines; ours is one
        print(f"aapf-run: error: aircraft: cannot load {scenario.aircraft!r}: {reason}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        result = api.run(scenario, backend=backend, progress=progress)
    except MemoryError:  # the log and the point's samples are allocated up front, for every update
        bar.close()
        print(f"aapf-run: error: duration_s: {scenario.n_updates} updates at {scenario.controller_rate_hz:g} Hz "
              f"need more memory than there is, got {scenario.duration_s!r}", file=sys.stderr)
        return EXIT_BAD_INPUT
    bar.close()
    api.write(result, out_dir, plots=not args.no_plots)
    summary = result.summary
    if not args.quiet:
        print(format_table(summary))
        print(f"wrote {out_dir}/ ({result.wall_s:.1f} s wall, "
              f"{scenario.duration_s / max(result.wall_s, 1e-9):.0f}x real time)")
    if not result.trim.ok:
        print(f"aapf-run: warning: trim: {result.trim.message}", file=sys.stderr)
    if result.divergence is not None:
        print(f"aapf-run: diverged at {result.divergence.time_s:.2f} s: {result.divergence.cause}",
              file=sys.stderr)
        return EXIT_FAILED
    if summary["expect_failures"]:
        print("aapf-run: expect failed: " + "; ".join(summary["expect_failures"]), file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
