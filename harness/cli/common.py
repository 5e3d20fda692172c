"""What every ``aapf-*`` command shares: exit codes, a parser whose errors are one line,
``--version``, Ctrl-C as one line, and output folders written whole or not at all.

Nothing heavy is imported here (no pandas, matplotlib, jsbsim): ``--help`` and ``--version``
of every command must answer at once.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import shutil
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import NoReturn

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, what a shell reports for a command stopped by Ctrl-C

PACKAGE = "aapf-pid-harness"


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit 2, as for any bad input
    (argparse's own print the usage too), with ``--version``; every ``aapf-*`` command uses it."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.add_argument("--version", action=_VersionAction, help="print the package and JSBSim versions and exit")

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _dist_version(name: str) -> str:
    from importlib import metadata

    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def version_line(prog: str) -> str:
    """``aapf-run 0.1.0 (aapf-pid-harness), JSBSim 1.2.1``, read from the installed metadata
    (importing jsbsim itself takes a while)."""
    return f"{prog} {_dist_version(PACKAGE)} ({PACKAGE}), JSBSim {_dist_version('jsbsim')}"


class _VersionAction(argparse.Action):
    def __init__(self, option_strings, dest, **kwargs):
        kwargs.setdefault("nargs", 0)
        kwargs.setdefault("default", argparse.SUPPRESS)
        super().__init__(option_strings, dest, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_line(parser.prog))  # stdout, as argparse's own version action
        parser.exit(0)


def interruptible(prog: str, main: Callable[[], int],
                  note: str = "nothing half-written was left behind") -> int:
    """Run ``main``; Ctrl-C (and SIGTERM) is one line on stderr and exit 130, not a traceback.

    Whatever ``main`` was writing is cleaned up by its own ``finally``/context managers
    (see :func:`staged_folder`) as the exception passes through them.
    """
    import signal
    import threading

    def _terminate(signum, frame):  # a batch scheduler's stop ends the command as Ctrl-C does
        raise KeyboardInterrupt

    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        return main()
    except KeyboardInterrupt:
        try:
            print(f"{prog}: interrupted; {note}", file=sys.stderr)
        except (KeyboardInterrupt, OSError):
            pass
        return EXIT_INTERRUPTED
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


class OutputExists(ValueError):
    """The output folder holds files already and ``--force`` was not given."""


def check_output_folder(path: Path, force: bool, flag: str = "--out") -> None:
    """Refuse, before anything runs, an output that would mix two runs' files.

    An existing non-empty folder is refused unless ``force`` (then it is replaced whole when
    the new run is complete); a file in its place is refused always. The same rule as
    ``aapf-sweep`` for its CSV.
    """
    if path.exists() and not path.is_dir():
        raise OutputExists(f"{flag}: is a file, not a folder, got {str(path)!r}")
    if path.is_dir() and any(path.iterdir()) and not force:
        raise OutputExists(f"{flag}: {str(path)!r} holds files already; use --force to replace it "
                           f"or --out for another folder")


@contextlib.contextmanager
def staged_folder(final: Path) -> Iterator[Path]:
    """Yield a temporary sibling of ``final`` to write into; on success it is renamed to
    ``final`` (an old ``final`` is moved aside first and removed after), on any exception,
    Ctrl-C included, it is removed. So ``final`` always holds one whole run, or none.
    """
    final.parent.mkdir(parents=True, exist_ok=True)
    tag = f"{os.getpid()}"
    tmp = final.parent / f".{final.name}.partial-{tag}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        yield tmp
        old = final.parent / f".{final.name}.old-{tag}"
        if final.exists():
            os.rename(final, old)
        os.rename(tmp, final)
        shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
