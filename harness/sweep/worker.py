"""One run of a sweep, in a worker process: the backend resolved, the outcome as plain data (never raises)."""

from __future__ import annotations

import math
import signal
import time
from collections.abc import Callable
from typing import Any, TypedDict

from harness.backends import backend_types, canonical_backend, make_backend
from harness.config import (
    Scenario,
)
from harness.core.interrupts import reraise_interrupt
from harness.sweep.spec import SweepError

# --- one run (in a worker) -----------------------------------------------------------------

BackendSpec = None | str | Callable[[Scenario], Any]


def fake_backend(scenario: Scenario, **kwargs: Any) -> Any:
    """The point mass at the scenario's rate (``--backend fake``); ``fail_at_s`` (a keyword)
    makes the model produce NaN from then on, for tests."""
    from harness.backends.point_mass import PointMassConfig, build

    return build(scenario, PointMassConfig(), **kwargs)


def resolve_backend(backend: BackendSpec) -> Callable[[Scenario], Any] | None:
    """``None``/``"jsbsim"`` -> None (the scenario's own backend), a registered backend's name
    (``point_mass``, alias ``fake``), ``"module:callable"``, or a callable."""
    if backend is None or backend == "jsbsim":
        return None
    if isinstance(backend, str) and canonical_backend(backend) is not None:
        name = canonical_backend(backend)
        if name == "point_mass":
            return fake_backend
        return lambda scenario: make_backend(scenario, name)
    if isinstance(backend, str):
        mod, sep, attr = backend.partition(":")
        if not sep or not mod or not attr:
            raise SweepError(f"--backend: expected one of {', '.join(backend_types())} or module:callable, "
                             f"got {backend!r}")
        import importlib

        try:
            obj: Any = importlib.import_module(mod)
            for part in attr.split("."):
                obj = getattr(obj, part)
        except (ImportError, AttributeError) as err:
            raise SweepError(f"--backend: cannot import {backend!r} ({err})") from None
        if not callable(obj):
            raise SweepError(f"--backend: {backend!r} is not callable")
        return obj
    if callable(backend):
        return backend
    raise SweepError(f"--backend: expected a name or a callable, got {backend!r}")


def _one_line(text: str, limit: int = 400) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


class Outcome(TypedDict):
    """What one run of a sweep gives back (plain data: it crosses process boundaries)."""

    status: str  # ok, diverged or error
    message: str  # one line; empty when there is nothing to say
    values: dict[str, Any]  # the summary's scalars, trim_ok and scenario_hash
    wall_s: float
    timeseries: Any  # the DataFrame when kept, else None


def run_one(scenario: Scenario, backend: BackendSpec = None, keep_timeseries: bool = False) -> Outcome:
    """Fly one scenario and return its outcome as plain data; never raises for a run's failure.

    Returns ``{"status", "message", "values": {summary scalars}, "wall_s", "timeseries"}``
    (``timeseries`` is the DataFrame when ``keep_timeseries``, else None).
    """
    from harness import api

    t0 = time.perf_counter()
    out = Outcome(status="error", message="", values={}, wall_s=math.nan, timeseries=None)
    try:
        factory = resolve_backend(backend)
        result = api.run(scenario, backend=None if factory is None else factory(scenario))
        summary = result.summary
        values = {k: v for k, v in summary.items()
                  if isinstance(v, (int, float)) and not isinstance(v, bool) and k != "wall_s"}
        values["trim_ok"] = bool(result.trim.ok)
        values["scenario_hash"] = summary["scenario_hash"]  # summarize() always sets it
        values["regime"] = summary["regime"]
        notes = []
        if result.divergence is not None:
            notes.append(f"diverged at {result.divergence.time_s:.2f} s: {result.divergence.cause}")
        notes.extend(summary.get("warnings", ()))
        if summary.get("expect_failures"):
            notes.append("expect: " + "; ".join(summary["expect_failures"]))
        out["status"], out["message"], out["values"] = result.status, _one_line("; ".join(notes)), values
        if keep_timeseries:
            out["timeseries"] = result.timeseries
    except Exception as exc:  # noqa: BLE001  a failed run is a row, never a crash of the sweep
        reraise_interrupt(exc)
        out["status"], out["message"] = "error", _one_line(f"{type(exc).__name__}: {exc}")
    out["wall_s"] = time.perf_counter() - t0
    return out


def die_with_parent(parent_pid: int | None = None) -> None:
    """End this worker process when its parent dies, even by ``kill -9``: Linux's
    ``PR_SET_PDEATHSIG`` sends it SIGTERM then; elsewhere (or should the parent already be
    gone) a daemon thread that sees the parent pid change exits the process. A killed sweep
    or tune so leaves no orphan flying runs (or writing trials) forever."""
    import os
    import threading

    parent = os.getppid() if parent_pid is None else parent_pid
    try:
        import ctypes

        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):  # not Linux: the watchdog alone
        pass
    if os.getppid() != parent:  # died before the prctl
        os._exit(1)

    def watch() -> None:
        while True:
            time.sleep(1.0)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="die-with-parent", daemon=True).start()


def _worker_init(parent_pid: int | None = None) -> None:
    """In each worker process: Ctrl-C ignored (it goes to the whole process group; the parent
    alone decides what to do with it), and the worker dies with ``parent_pid``, the command
    (passed in: the worker may start only after the command was killed)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent_pid)


