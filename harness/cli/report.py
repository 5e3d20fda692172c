"""``aapf-report``: regenerate the reproduction report (docs/reproduction/).

The report is built in a staging folder beside ``--out`` and moved into it when complete
(figures first, ``README.md`` last), each file renamed over the old one: a Ctrl-C, SIGTERM or
error leaves the old report whole. ``--out`` is locked for one aapf-report, and a file there is
replaced only if aapf-report wrote it (``README.md`` starts with the report's title; a figure is
a PNG matplotlib wrote): the folder also holds other pages (aircraft.md, plant.md...).
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, OneLineParser, interruptible

PROG = "aapf-report"
TITLE = b"# Reproduction report:"
"""The first bytes of the README.md aapf-report writes (harness/report/paper/build.py's _render): its mark."""


def main(argv: list[str] | None = None) -> int:
    p = OneLineParser(prog=PROG, description="Regenerate the reproduction report (about 90 s on 2 cores); "
                      "its text holds results only, so a rebuild on the same versions rewrites it byte for byte.")
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"),
                   help="output folder (default docs/reproduction)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--workers", type=int, default=None, help="sweep worker processes (default: CPU count)")
    args = p.parse_args(argv)
    # Bad input is refused before anything flies (the sweeps would refuse --workers only later).
    if args.workers is not None and args.workers < 0:
        p.error(f"--workers: must be >= 0, got {args.workers}")
    return interruptible(PROG, lambda: _main(args))


def _ours(path: Path) -> bool:
    from harness.outputs.owned import is_matplotlib_png, starts_with

    return starts_with(TITLE)(path) if path.name == "README.md" else is_matplotlib_png(path)


def _err(message: str) -> int:
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def _main(args) -> int:
    from harness.outputs.owned import OutputRefused, clean_stale, kind, output_lock, refuse_to_replace

    out: Path = args.out
    if kind(out) == "link":
        return _err(f"--out: {str(out)!r} is a link; the report is never written through one")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        return _err(f"--out: cannot create {str(out)!r} ({err.strerror})")
    try:
        with output_lock(out, "--out", PROG):
            clean_stale(out)
            refuse_to_replace(out / "README.md", "--out", _ours, PROG)  # before 90 s of flying, not after
            stage = out.parent / f".{out.name}.partial-{os.getpid()}"
            shutil.rmtree(stage, ignore_errors=True)
            try:
                from harness.report.paper.build import build

                build(stage, args.workers, progress=not args.quiet)
                names = sorted(os.listdir(stage), key=lambda n: n == "README.md")  # README.md last
                for name in names:
                    refuse_to_replace(out / name, "--out", _ours, PROG)
                for name in names:
                    os.replace(stage / name, out / name)
            finally:
                shutil.rmtree(stage, ignore_errors=True)
    except OutputRefused as err:
        return _err(str(err))
    except OSError as err:
        return _err(f"--out: cannot write in {str(out)!r} ({err.strerror or err})")
    print(f"wrote {out / 'README.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
