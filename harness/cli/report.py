"""``aapf-report``: regenerate the reproduction report (docs/reproduction/)."""

from __future__ import annotations

import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, OneLineParser


def main(argv: list[str] | None = None) -> int:
    p = OneLineParser(prog="aapf-report", description="Regenerate the reproduction report.")
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"))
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
    from harness.report.build import build

    path = build(args.out, args.workers)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
