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
