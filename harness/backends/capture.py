"""Capture what a C++ library prints on the process's standard output (JSBSim's trim
messages), so that it ends up in a report instead of in the harness's own output."""

from __future__ import annotations

import contextlib
import ctypes
import io
import os
import sys
import tempfile
from typing import Any


class _Captured:
    text = ""


@contextlib.contextmanager
def _captured_stdout() -> Any:
    """Capture what JSBSim prints during the trim ("Sorry, ... doesn't appear to be
    trimmable", whatever the debug level), so that it ends up in the TrimReport message
    instead of in the harness's own output. The binding may write through Python's
    ``sys.stdout`` or straight to file descriptor 1: both are captured."""
    captured = _Captured()
    py_buf = io.StringIO()
    try:
        libc = ctypes.CDLL(None)
        sys.stdout.flush()
        libc.fflush(None)
        saved = os.dup(1)
    except (OSError, AttributeError, ValueError, io.UnsupportedOperation):  # no fd 1 / libc
        with contextlib.redirect_stdout(py_buf):
            yield captured
        captured.text = py_buf.getvalue()
        return
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 1)
        try:
            with contextlib.redirect_stdout(py_buf):
                yield captured
        finally:
            libc.fflush(None)
            os.dup2(saved, 1)
            os.close(saved)
            tmp.seek(0)
            captured.text = tmp.read().decode("utf-8", "replace") + py_buf.getvalue()

