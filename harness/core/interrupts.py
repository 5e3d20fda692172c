"""A Ctrl-C or SIGTERM that Python swallows: shared by every command and its worker processes."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def reraise_swallowed_interrupt(previous: Callable[[Any], object]) -> Callable[[Any], None]:
    """An ``sys.unraisablehook`` for a Ctrl-C or SIGTERM that landed in a weakref callback or a
    ``__del__`` (where Python prints "Exception ignored in" with a traceback and carries on, so
    the process would never stop): the signal is raised again in the main thread, where it can
    stop the process. A ``KeyboardInterrupt`` with a ``signum`` (the commands' SIGTERM) is raised
    as that signal, any other as SIGINT; every other unraisable goes to ``previous``."""
    import _thread
    import signal
    import threading

    def hook(unraisable: Any) -> None:
        exc = unraisable.exc_value
        if isinstance(exc, KeyboardInterrupt):
            signum = getattr(exc, "signum", None)
            sig = signal.Signals(signum) if isinstance(signum, int) else signal.SIGINT
            # from another thread, a moment later: raised inside this hook it would be swallowed too
            threading.Timer(0.01, _thread.interrupt_main, (sig,)).start()
            return
        previous(unraisable)

    return hook


def interrupt_in(exc: BaseException | None) -> KeyboardInterrupt | None:
    """The Ctrl-C or SIGTERM behind ``exc``: ``exc`` itself, or the first ``KeyboardInterrupt``
    in its chain of causes and contexts. A signal that lands where Python turns what is raised
    into another error (a class body's ``__set_name__`` makes it a ``RuntimeError``, e.g. while
    a module is imported mid-flight) or in code that handles it and fails is still the stop."""
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ if exc.__cause__ is not None else exc.__context__
    return None


def reraise_interrupt(exc: BaseException) -> None:
    """Raise the Ctrl-C or SIGTERM behind ``exc`` (:func:`interrupt_in`), if there is one. For
    the handlers that make any error a result (a failed run, a divergence, a default value):
    they must not swallow a stop that Python turned into another error."""
    stop = interrupt_in(exc)
    if stop is not None:
        raise stop from None


class _Hold:
    """The main thread's depth inside :func:`held` and the interrupt that arrived there."""

    depth = 0
    pending: BaseException | None = None


def raise_interrupt(exc: BaseException) -> None:
    """What a signal handler calls instead of ``raise exc``: raised at once, or, while the main
    thread is inside :func:`held`, kept and raised as that block ends (the first one only)."""
    if _Hold.depth:
        if _Hold.pending is None:
            _Hold.pending = exc
        return
    raise exc


def interrupt_on_sigint(signum: int, frame: Any) -> None:
    """A SIGINT handler: Python's own ``KeyboardInterrupt``, held off by :func:`held` too."""
    raise_interrupt(KeyboardInterrupt())


class held:
    """Ctrl-C and the commands' SIGTERM held off until the block ends, in the main thread.

    A signal is handled between two bytecodes wherever the main thread is; inside SQLAlchemy's
    commit it leaves the connection with its transaction open, so the same process's next write
    (Optuna marking the interrupted trial failed) waits for its own lock until the driver's timeout
    ("database is locked"), or finds the connection closed under it. Storage calls run inside
    this block; a handler that calls :func:`raise_interrupt` then raises as the call returns.
    Other threads pass through (their writes are not interrupted: handlers run in the main one).
    A reentrant context manager; a plain class, as it is entered on every storage call.
    """

    __slots__ = ("_main",)

    def __enter__(self) -> None:
        import threading

        self._main = threading.current_thread() is threading.main_thread()
        if self._main:
            _Hold.depth += 1

    def __exit__(self, *exc_info: object) -> None:
        if not self._main:
            return
        _Hold.depth -= 1
        if _Hold.depth == 0 and _Hold.pending is not None:
            pending, _Hold.pending = _Hold.pending, None
            raise pending
