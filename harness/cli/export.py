"""``aapf-export RUN_DIR --acmi [OUT]``: a finished run's Tacview recording, from its files.

Reads what ``aapf-run`` wrote (``summary.json`` with the validated scenario, and
``timeseries.csv`` or ``timeseries.parquet``; a formation's ``leader.csv`` and ``follower_<i>/``)
and writes ``OUT`` (default ``RUN_DIR/flight.acmi``; a name ending in ``.zip.acmi`` is zipped).
From a Parquet time series the recording is the one ``aapf-run --acmi`` writes, byte for
byte; from a CSV, the CSV's nine significant digits. Exit codes: 0 written; 2 bad input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, EXIT_OK, OneLineParser, interruptible

PROG = "aapf-export"


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog=PROG, description="Export a finished aapf-run folder for other tools.")
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="a folder aapf-run wrote")
    p.add_argument("--acmi", nargs="?", const="", default=None, metavar="OUT",
                   help="write a Tacview ACMI 2.2 recording to OUT (default RUN_DIR/flight.acmi; *.zip.acmi: zipped)")
    p.add_argument("--force", action="store_true", help="replace OUT if it exists")
    return p


def _err(message: str) -> int:
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


SYSTEM_FOLDERS = ("/dev", "/proc", "/sys")
"""Folders of devices and kernel files: a recording is never created there (``/dev/null.acmi``;
``/dev/shm``, a memory file system of files, is not one of them)."""


def _not_a_folder_of_files(out: Path) -> str | None:
    """Why ``out`` cannot be created as a file where it is, or None: its folder is a device's
    (or kernel's) folder, or not a folder at all."""
    import os

    from harness.outputs.owned import shown

    parent = Path(os.path.realpath(out.parent if str(out.parent) else "."))
    for system in SYSTEM_FOLDERS:
        if (parent == Path(system) or parent.is_relative_to(system)) and not parent.is_relative_to("/dev/shm"):
            return (f"--acmi: {shown(out)} is in {system}, a folder of devices and kernel files, not of "
                    "recordings; give a path in a folder of your own")
    if parent.exists() and not parent.is_dir():
        return f"--acmi: {shown(out)}: {shown(out.parent)} is not a folder"
    return None


def _main(args: argparse.Namespace) -> int:
    if args.acmi is None:
        return _err("nothing to export: give --acmi [OUT]")
    from harness.outputs.acmi import write_acmi
    from harness.outputs.acmi_run import RunFilesError, folder_recording

    out = Path(args.acmi) if args.acmi else args.run_dir / "flight.acmi"
    if not out.name.endswith(".acmi"):
        return _err(f"--acmi: the name must end in .acmi or .zip.acmi, got {str(out)!r}")
    from harness.outputs.owned import OutputRefused, is_acmi, kind, refuse_to_replace, shown

    k = kind(out)
    if k == "dir":
        return _err(f"--acmi: {shown(out)} is a folder, not a file")
    if k == "other":
        return _err(f"--acmi: {shown(out)} is not a regular file (a device or a pipe); it is not written")
    if (problem := _not_a_folder_of_files(out)) is not None:
        return _err(problem)
    if k != "missing" and not args.force:
        return _err(f"--acmi: {shown(out)} exists; use --force to replace it")
    try:  # --force replaces a recording, never a link, a device or another file
        refuse_to_replace(out, "--acmi", is_acmi, "aapf-export (a recording)")
    except OutputRefused as err:
        return _err(str(err))
    if not args.run_dir.is_dir():
        return _err(f"RUN_DIR: not a folder, got {str(args.run_dir)!r}")
    try:  # every file checked before anything is written: a corrupt run is never half a recording
        text = folder_recording(args.run_dir)
    except FileNotFoundError as err:
        return _err(f"RUN_DIR: {err}")
    except RunFilesError as err:
        return _err(str(err))
    except (KeyError, ValueError, TypeError) as err:
        return _err(f"RUN_DIR: unreadable run files ({' '.join(str(err).split())})")
    try:
        write_acmi(text, out)
    except OSError as err:
        return _err(f"--acmi: cannot write {str(out)!r} ({err.strerror})")
    print(f"wrote {out}")
    return EXIT_OK


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return interruptible(PROG, lambda: _main(args))


if __name__ == "__main__":
    sys.exit(main())
