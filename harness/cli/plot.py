"""``aapf-plot RESULTS.csv``: figures of an aapf-sweep CSV (docs/sweeps.md).

matplotlib and pandas are imported only when a figure is drawn, so ``--help`` is instant.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from harness.cli.common import OneLineParser


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="aapf-plot", description="Figures of an aapf-sweep CSV (docs/sweeps.md).")
    p.add_argument("csv", type=Path, help="results CSV written by aapf-sweep")
    p.add_argument("--timeseries", type=Path, default=None, metavar="DIR",
                   help="the folder given to aapf-sweep --keep-timeseries (for the error panels)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="output folder (default: the CSV's)")
    p.add_argument("--axis", choices=("x", "y", "z"), default="y",
                   help="error axis of the panels: y for Table 2 (default), x for Table 3")
    p.add_argument("--metric", default=None, help="figure of merit of the summary chart (default rms_error_<axis>_m)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from harness.outputs.sweep_plots import PlotError, plot_sweep

    try:
        paths = plot_sweep(args.csv, args.timeseries, args.out, args.axis, args.metric)
    except PlotError as err:
        print(f"aapf-plot: error: {err}", file=sys.stderr)
        return 2
    for p in paths:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
