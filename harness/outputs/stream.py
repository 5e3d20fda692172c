"""``timeseries.csv`` written while the run flies, by a forked process (POSIX, ``aapf-run``).

Formatting the CSV is the correctly rounded decimal conversion of every value (about 0.3 us
each, 1.7 million values for 600 s): a fifth of a long ``--no-plots`` run when done after the
flight. None of it has to wait for the end, so :class:`CsvStream` is the loop's
:class:`harness.sim.loop.LogSink`: :meth:`CsvStream.open` puts the raw log in shared memory
and forks a writer; the loop packs its rows there and says now and then how many are
complete (a few bytes on a pipe: it never waits for the writer); the writer turns the
complete rows into time-series rows (the loop's own ``table``), formats them with
:func:`harness.outputs.files.csv_rows` and appends them to the file, a thousand rows or more
at a time (the conversion's numpy calls cost the same for a few rows as for many). At the end the file
is complete a moment after the last row, and the parent only waits for that moment.

The bytes are those of :func:`harness.outputs.files.timeseries_to_csv` on ``RunResult.data``:
rows are converted and formatted independently, so the blocks concatenate to the whole
(a test compares them). A writer that fails leaves :meth:`CsvStream.wait` false, and the
caller writes the file itself, so its error is reported as without the stream. Without
``os.fork`` there is no stream (:func:`available`).
"""

from __future__ import annotations

import mmap
import os
import struct
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from harness.outputs import files  # imported here, before any fork: the writer imports nothing

_COUNT = struct.Struct("q")  # rows complete; negative: the final count, the run is over
_MIN_ROWS = 1024  # rows per write but the last: each write converts and formats its rows anew


def available() -> bool:
    return hasattr(os, "fork")


class CsvStream:
    """The loop's log sink that writes ``path`` as the rows come (see the module)."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._pid: int | None = None
        self._fd: int | None = None
        self._ok: bool | None = None
        self.finished = False  # close() was called: the loop gave its final count

    # --- the LogSink side (called by harness.sim.loop) -----------------------------------------

    def open(self, nbytes: int, width: int, columns: Sequence[str],
             table: Callable[[np.ndarray, int], np.ndarray]) -> mmap.mmap:
        """The log's buffer, shared with the writer forked here."""
        try:  # anonymous and shared: the writer sees the rows as they are packed
            buf = mmap.mmap(-1, max(nbytes, 1))
        except OSError as err:  # ENOMEM here is what bytearray() would raise as MemoryError
            raise MemoryError(f"the log of {nbytes} bytes: {err.strerror}") from None
        r, w = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        pid = os.fork()
        if pid == 0:
            code = 1
            try:
                os.close(w)
                code = _writer(r, buf, width, columns, table, self.path)
            except BaseException:  # noqa: BLE001  (a disk error, Ctrl-C): the parent writes the file itself
                code = 1
            finally:
                os._exit(code)
        os.close(r)
        self._pid, self._fd = pid, w
        return buf

    def rows_done(self, rows: int) -> None:
        self._send(rows)

    def close(self, rows: int) -> None:
        """The run is over with ``rows`` rows: the writer finishes them and closes the file."""
        self._send(-rows)
        self.finished = True
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    # --- the caller's side ---------------------------------------------------------------------

    def wait(self) -> bool:
        """Whether the file is complete (the writer finished without error); waits for it."""
        if self._ok is None:
            self._ok = self._reap() == 0
        return self._ok

    def cancel(self) -> None:
        """No file after all (Ctrl-C, an error in the run): the writer is stopped. Idempotent;
        nothing once :meth:`wait` has answered."""
        if self._ok is not None:
            return
        if self._pid is not None:
            import signal

            os.kill(self._pid, signal.SIGKILL)
        self._reap()
        self._ok = False

    def _send(self, value: int) -> None:
        if self._fd is None:
            return
        try:
            os.write(self._fd, _COUNT.pack(value))  # 8 bytes: the pipe holds thousands; never blocks in practice
        except OSError:  # the writer is gone: wait() says so, and the caller writes the file
            os.close(self._fd)
            self._fd = None

    def _reap(self) -> int:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        if self._pid is None:
            return 1
        _, status = os.waitpid(self._pid, 0)
        self._pid = None
        return os.waitstatus_to_exitcode(status)


def _writer(fd: int, buf: mmap.mmap, width: int, columns: Sequence[str],
            table: Callable[[np.ndarray, int], np.ndarray], path: Path) -> int:
    """The forked writer: append the rows as they complete; 0 once the final count is written."""
    import gc  # built in: no import machinery in the forked process

    gc.disable()  # it allocates no cycles; a collection would copy the parent's heap page by page
    log = np.frombuffer(buf, dtype=np.float64).reshape(-1, width)
    done = 0
    pending = b""
    with open(path, "wb") as f:
        f.write(files.csv_header(columns).encode("utf-8"))
        while True:
            chunk = os.read(fd, 65536)
            if not chunk:  # the parent stopped without a final count: no complete file
                return 1
            pending += chunk
            n = len(pending) // _COUNT.size
            counts = [c for (c,) in _COUNT.iter_unpack(pending[:n * _COUNT.size])]
            pending = pending[n * _COUNT.size:]
            if not counts:
                continue
            last = counts[-1]
            ready = -last if last < 0 else last
            if ready - done >= _MIN_ROWS or (last < 0 and ready > done):
                f.write(files.csv_rows(table(log[done:ready], done)))
                done = ready
            if last < 0:
                return 0
