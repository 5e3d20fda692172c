"""What every ``aapf-*`` command shares: exit codes, a parser whose errors are one line,
``--version``, and how a command ends on a signal or a closed stdout (one line, or quietly).
Output files and folders are harness/outputs/owned.py's.

Nothing heavy is imported here (no pandas, matplotlib, jsbsim): ``--help`` and ``--version``
of every command must answer at once.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from typing import NoReturn

from harness.core.interrupts import interrupt_in, interrupt_on_sigint, raise_interrupt, reraise_swallowed_interrupt

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, what a shell reports for a command stopped by Ctrl-C

PACKAGE = "aapf-pid-harness"


def error_text(err: BaseException) -> str:
    """An exception as one line: a pydantic validation error as ``field: reason, got value``
    (not its multi-line dump), anything else its text with the whitespace folded."""
    from pydantic import ValidationError

    from harness.core.base import format_validation_error

    text = format_validation_error(err) if isinstance(err, ValidationError) else str(err)
    return " ".join(text.split())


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


class Terminated(KeyboardInterrupt):
    """SIGTERM (or SIGHUP), raised where Ctrl-C would be: every clean-up that handles Ctrl-C
    handles it too; the command then exits 128 + the signal's number."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


EXIT_TERMINATED = 143  # 128 + SIGTERM
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE, what a shell reports for a writer whose reader went away


def _escape_surrogates(err: UnicodeError) -> tuple[str | bytes, int]:
    """A path's undecodable bytes (surrogates) written back as those bytes, so a printed path
    is the path on disk; any other character the stream cannot encode as a backslash escape."""
    if not isinstance(err, UnicodeEncodeError):
        raise err
    part = err.object[err.start:err.end]
    if all(0xDC80 <= ord(c) <= 0xDCFF for c in part):
        return bytes(ord(c) - 0xDC00 for c in part), err.end
    return part.encode("ascii", "backslashreplace").decode("ascii"), err.end


def standard_streams() -> None:
    """Make printing safe for any command: a closed fd 0, 1 or 2 is opened on /dev/null (so no
    file the command opens, nor JSBSim's console output, lands on it), and stdout and stderr
    print a path of undecodable bytes (a non-UTF-8 ``--out``) instead of raising."""
    import codecs

    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
        except OSError:
            opened = os.open(os.devnull, os.O_RDWR)
            if opened != fd:  # a lower one was free too: it is being filled in order
                os.dup2(opened, fd)
                os.close(opened)
    if sys.stdout is None:  # Python found fd 1 closed at start-up
        sys.stdout = open(1, "w", closefd=False)  # noqa: SIM115  lives as long as the process
    if sys.stderr is None:
        sys.stderr = open(2, "w", closefd=False)  # noqa: SIM115
    try:
        codecs.lookup_error("aapf-escape")
    except LookupError:
        codecs.register_error("aapf-escape", _escape_surrogates)
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors="aapf-escape")
            except (ValueError, OSError):
                pass


def _silence_stdout() -> None:
    """The reader of stdout has gone: whatever is still buffered is dropped, and the
    interpreter's last flush writes to /dev/null instead of reporting a BrokenPipeError."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, AttributeError, ValueError):
        pass


def interruptible(prog: str, main: Callable[[], int],
                  note: str = "nothing half-written was left behind") -> int:
    """Run ``main`` as every ``aapf-*`` command runs: Ctrl-C is one line on stderr and exit
    130, SIGTERM and SIGHUP the same line and 128 + the signal (143 for SIGTERM), a reader of
    stdout that goes away (``| head -1``) a quiet exit 141, never a traceback.

    Whatever ``main`` was writing is cleaned up by its own ``finally``/context managers
    (see :func:`harness.outputs.owned.claim_folder`) as the exception passes through them.
    """
    import signal
    import threading

    standard_streams()
    received: list[int] = []

    def _terminate(signum, frame):  # a batch scheduler's stop ends the command as Ctrl-C does
        received.append(signum)
        raise_interrupt(Terminated(signum))

    previous = {}
    previous_hook = sys.unraisablehook
    on_main = threading.current_thread() is threading.main_thread()
    if on_main:
        for sig in (signal.SIGTERM, getattr(signal, "SIGHUP", None)):
            if sig is not None:
                previous[sig] = signal.signal(sig, _terminate)
        if signal.getsignal(signal.SIGINT) is signal.default_int_handler:  # not where Ctrl-C is ignored
            previous[signal.SIGINT] = signal.signal(signal.SIGINT, interrupt_on_sigint)
        sys.unraisablehook = reraise_swallowed_interrupt(previous_hook)
    try:
        try:
            code = main()
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
            if on_main:
                sys.unraisablehook = previous_hook
        if code == EXIT_INTERRUPTED and received:  # the command stopped itself cleanly on SIGTERM
            code = 128 + received[0]
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except (KeyboardInterrupt, Exception) as caught:
        err = interrupt_in(caught)  # a stop, whatever it became where it landed
        if err is None:
            raise
        signum = err.signum if isinstance(err, Terminated) else (received[0] if received else signal.SIGINT)
        try:
            print(f"{prog}: interrupted; {note}", file=sys.stderr)
        except (KeyboardInterrupt, OSError):
            pass
        return 128 + int(signum)
