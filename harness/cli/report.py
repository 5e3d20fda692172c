"""``aapf-report``: regenerate the reproduction report (docs/reproduction/)."""

from __future__ import annotations

import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, OneLineParser, interruptible


def main(argv: list[str] | None = None) -> int:
    p = OneLineParser(prog="aapf-report", description="Regenerate the reproduction report (about 90 s on 2 cores); "
                      "its text holds results only, so a rebuild on the same versions rewrites it byte for byte.")
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"),
                   help="output folder (default docs/reproduction)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--workers", type=int, default=None, help="sweep worker processes (default: CPU count)")
    args = p.parse_args(argv)
    # Bad input is refused before anything flies (the sweeps would refuse --workers only later).
    if args.workers is not None and args.workers < 0:
        p.error(f"--workers: must be >= 0, got {args.workers}")
    try:
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        print(f"aapf-report: error: --out: cannot create {str(args.out)!r} ({err.strerror})", file=sys.stderr)
        return EXIT_BAD_INPUT

    def run() -> int:
        from harness.report.build import build

        path = build(args.out, args.workers, progress=not args.quiet)
        print(f"wrote {path}")
        return 0

    # The report's figures are written one by one into --out: say so rather than claim a clean stop.
    return interruptible("aapf-report", run, note=f"{args.out} may hold some new figures beside the old "
                         "README.md; run aapf-report again to finish it")


if __name__ == "__main__":
    sys.exit(main())
