"""Where a tune's Optuna study is stored, and which of its running trials are dead.

An RDB storage (SQLite at ``OUT/study.db`` by default, any SQLAlchemy URL with ``--storage``)
with Optuna's heartbeat on, so that two tunes may share one storage: ``--resume`` fails a
trial left RUNNING only once its process is gone (:func:`fail_dead_trials`), and two first
runs racing to create the tables retry instead of one failing with the raw SQL error.
"""

from __future__ import annotations

import contextlib
import datetime
import functools
import inspect
import os
import re
import time
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

from harness.core.interrupts import held
from harness.tune.spec import TuneError

SQLITE_TIMEOUT_S = 60.0  # a worker waits this long for another's write lock
# Optuna's heartbeat: a running trial's process writes the time every HEARTBEAT_S; a trial silent
# for GRACE_S is failed by the next trial start of any process (generous: SQLite writers queue).
HEARTBEAT_S = 5
GRACE_S = 60
WORKER_ATTR = "aapf_worker"  # "host:pid" of the process running the trial (a system attr, not in trials.csv)
STORAGE_TRIES = 5  # two first runs on a new storage race to create its tables: the loser tries again


def storage_url(out: Path, storage: str | None) -> str:
    if storage:
        return storage
    return f"sqlite:///{(out / 'study.db').resolve()}"


_PASSWORD = re.compile(r"(?P<head>[A-Za-z][A-Za-z0-9+.-]*://[^/@:\s]*:)(?P<password>[^@\s]*)@")


def mask_password(text: str, url: str | None = None) -> str:
    """``text`` with the password of every ``scheme://user:password@host`` in it (and of
    ``url``, wherever it is repeated, e.g. quoted by the database driver) shown as ``***``."""
    secrets = {m.group("password") for m in _PASSWORD.finditer(url or "") if m.group("password")}
    text = _PASSWORD.sub(lambda m: f"{m.group('head')}***@", text)
    for secret in secrets:
        text = text.replace(secret, "***")
    return text


def make_storage(url: str) -> Any:
    import optuna
    import sqlalchemy.exc

    kwargs: dict[str, Any] = {"heartbeat_interval": HEARTBEAT_S, "grace_period": GRACE_S}
    if url.startswith("sqlite"):
        # Workers share one file: wait for the lock instead of failing with "database is locked".
        kwargs["engine_kwargs"] = {"connect_args": {"timeout": SQLITE_TIMEOUT_S}}
    for attempt in range(STORAGE_TRIES):
        try:
            with warnings.catch_warnings():  # the heartbeat arguments are "experimental" since Optuna 2
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                with held():
                    _hold_heartbeat_threads()
                    return _held(optuna.storages.RDBStorage(url, **kwargs))
        except (sqlalchemy.exc.IntegrityError, sqlalchemy.exc.OperationalError) as err:
            if attempt + 1 < STORAGE_TRIES and _creation_race(err):
                time.sleep(0.1 * (attempt + 1))  # the other creator has finished the tables by then
                continue
            raise TuneError(mask_password(f"--storage: cannot open {url!r} ({_reason(err)})", url)) from None
        except Exception as err:  # noqa: BLE001  a bad URL or an unreachable server is bad input
            raise TuneError(mask_password(f"--storage: cannot open {url!r} ({_reason(err)})", url)) from None
    raise AssertionError("unreachable")


def _held(storage: Any) -> Any:
    """``storage`` (Optuna's RDB storage) with every method but the dunders run inside
    :class:`held`: a Ctrl-C or SIGTERM arriving mid-transaction is raised as the call returns,
    with the transaction committed or rolled back. The private ones too: Optuna's cache calls
    ``_get_trials``, ``_create_new_trial``, ``_set_trial_param`` and others directly, and a
    signal inside one of those left a cursor holding SQLite's shared lock, alive in the
    interrupt's traceback, so the heartbeat's commit and then the trial's FAIL waited for it
    until the driver's timeout ("database is locked"). The methods are wrapped on the instance,
    which stays an ``RDBStorage`` (Optuna wraps one in its cache and checks the type for the
    heartbeat)."""

    def holding(method: Callable[..., Any]) -> Callable[..., Any]:
        @functools.wraps(method)
        def call(*args: Any, **kwargs: Any) -> Any:
            with held():
                return method(*args, **kwargs)

        return call

    for name in dir(type(storage)):
        if not name.startswith("__") and inspect.isfunction(getattr(type(storage), name)):
            setattr(storage, name, holding(getattr(storage, name)))
    return storage


def _hold_heartbeat_threads() -> None:
    """Optuna beats a running trial's heartbeat from a thread that is not a daemon, started in
    a with-block's ``__enter__`` and stopped in its ``__exit__``. A Ctrl-C or SIGTERM landing
    while the thread starts (long on a loaded machine) raised out of ``__enter__``, so no
    ``__exit__`` stopped it and the interpreter waited for it at exit for ever, after the
    command's last line. Both ends now run inside :class:`held`, and a thread whose start the
    interrupt followed is stopped before the interrupt goes on. Patched on Optuna's class once
    per process (it has no hook for this); pinned by tests/test_interrupt_hold.py."""
    from optuna.storages._heartbeat import HeartbeatThread

    if getattr(HeartbeatThread, "_held_ends", False):
        return
    enter, leave = HeartbeatThread.__enter__, HeartbeatThread.__exit__

    def __enter__(self: Any) -> None:
        try:
            with held():
                enter(self)
        except BaseException:
            _stop_beating(self)
            raise

    def __exit__(self: Any, *exc_info: Any) -> None:
        with held():
            leave(self, *exc_info)

    HeartbeatThread.__enter__ = __enter__  # type: ignore[method-assign]
    HeartbeatThread.__exit__ = __exit__  # type: ignore[method-assign]
    HeartbeatThread._held_ends = True  # type: ignore[attr-defined]


def _stop_beating(beat: Any) -> None:
    if beat._stop_event is not None:
        beat._stop_event.set()
    if beat._thread is not None and beat._thread.is_alive():
        beat._thread.join()


def _reason(err: BaseException) -> str:
    orig = getattr(err, "orig", None)  # the driver's message, without SQLAlchemy's [SQL: ...] tail
    return " ".join(str(orig if orig is not None else err).split())[:160]


def _creation_race(err: BaseException) -> bool:
    text = str(getattr(err, "orig", err)).lower()
    return any(k in text for k in ("unique constraint", "already exists", "database is locked"))


def worker_name() -> str:
    """``host:pid`` of this process, as the study records its workers and their trials."""
    import socket

    return f"{socket.gethostname()}:{os.getpid()}"


def register_worker(study: Any) -> None:
    """Record in the study, before this process creates a trial, that it works on it. A kill
    between a trial's creation and the recording of its worker leaves a RUNNING trial with no
    worker; it is known dead once every registered worker of this host is gone and none of
    another host's is registered (there the heartbeat's grace decides)."""
    study._storage.set_study_system_attr(study._study_id, f"{WORKER_ATTR}:{worker_name()}", True)


def _a_worker_may_live(study: Any, host: str, pid_alive: Callable[[int], bool]) -> bool:
    """Whether a registered worker of ``study`` may still be running (unknown: True)."""
    prefix = f"{WORKER_ATTR}:"
    workers = [k[len(prefix):] for k in study._storage.get_study_system_attrs(study._study_id) if k.startswith(prefix)]
    if not workers:
        return True  # a study from before workers were registered
    for w in workers:
        where, _, pid = w.rpartition(":")
        if where != host or not pid.isdigit() or pid_alive(int(pid)):
            return True
    return False


def fail_dead_trials(study: Any, started: datetime.datetime | None = None) -> int:
    """Mark FAIL the RUNNING trials whose process is gone, so they are run again; a trial another
    live process is running is left alone (two tunes may share a ``--storage``). Gone: its
    heartbeat is older than ``GRACE_S`` (Optuna's ``fail_stale_trials``), or its recorded worker
    is on this host and that pid is dead, or it never got as far as recording one (``started``
    given: since then, by this call; else ``GRACE_S`` ago). Returns how many were failed."""
    import socket

    import optuna

    from harness.outputs.owned import pid_alive

    running = optuna.trial.TrialState.RUNNING
    before = len(study.get_trials(deepcopy=False, states=(running,)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        optuna.storages.fail_stale_trials(study)
    host, now = socket.gethostname(), datetime.datetime.now()
    for t in study.get_trials(deepcopy=False, states=(running,)):
        if started is not None and (t.datetime_start is None or t.datetime_start < started):
            continue
        worker = str(t.system_attrs.get(WORKER_ATTR, ""))
        if worker:
            where, _, pid = worker.rpartition(":")
            dead = where == host and pid.isdigit() and not pid_alive(int(pid))
        else:
            dead = (started is not None or t.datetime_start is None
                    or (now - t.datetime_start).total_seconds() > GRACE_S
                    or not _a_worker_may_live(study, host, pid_alive))
        if dead:
            with contextlib.suppress(optuna.exceptions.UpdateFinishedTrialError):
                study._storage.set_trial_state_values(t._trial_id, optuna.trial.TrialState.FAIL)
    return before - len(study.get_trials(deepcopy=False, states=(running,)))
