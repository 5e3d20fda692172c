"""A Ctrl-C or SIGTERM inside a storage write is raised once the write is done (harness.core.interrupts.held)."""

from __future__ import annotations

import os
import signal
import sqlite3

import pytest

from harness.core.interrupts import held, raise_interrupt


@pytest.fixture
def usr1_interrupts():
    previous = signal.signal(signal.SIGUSR1, lambda signum, frame: raise_interrupt(KeyboardInterrupt()))
    yield lambda: os.kill(os.getpid(), signal.SIGUSR1)
    signal.signal(signal.SIGUSR1, previous)


def test_an_interrupt_inside_the_block_is_raised_as_it_ends(usr1_interrupts):
    done = []
    with pytest.raises(KeyboardInterrupt):
        with held():
            usr1_interrupts()
            for k in range(3):  # bytecodes after the signal: each a chance for the handler
                done.append(k)
            with held():  # nested: only the outer end raises
                done.append("inner")
            done.append("end")
    assert done == [0, 1, 2, "inner", "end"]


def test_without_the_block_the_interrupt_is_raised_at_once(usr1_interrupts):
    done = []
    with pytest.raises(KeyboardInterrupt):
        usr1_interrupts()
        for k in range(3):
            done.append(k)
    assert done == []


def test_the_block_raises_nothing_without_a_signal_and_holds_only_the_first():
    with held():
        pass
    with pytest.raises(KeyboardInterrupt, match="first"):
        with held():
            raise_interrupt(KeyboardInterrupt("first"))
            raise_interrupt(KeyboardInterrupt("second"))
    with held():  # the second one is not left pending
        pass


def _attrs(db) -> list[str]:
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:  # another connection: committed rows only
        return [k for (k,) in con.execute("SELECT key FROM study_user_attributes")]


@pytest.mark.parametrize("storage", ["held", "optuna"])
def test_an_interrupt_in_a_commit_lands_after_the_commit_only_when_held(tmp_path, usr1_interrupts, storage):
    import optuna
    import sqlalchemy

    from harness.tune.storage import make_storage

    db = tmp_path / "s.db"
    url = f"sqlite:///{db}"
    store = make_storage(url) if storage == "held" else optuna.storages.RDBStorage(url)
    study = optuna.create_study(storage=store, study_name="s")
    fired: list[int] = []

    @sqlalchemy.event.listens_for(store.engine, "commit")
    def interrupt_the_commit(conn):  # the signal arrives as SQLAlchemy is about to commit
        if not fired:
            fired.append(1)
            usr1_interrupts()

    with pytest.raises(KeyboardInterrupt):
        study.set_user_attr("k", 1)
    assert fired
    # held: the write committed, then the interrupt; Optuna's own: the interrupt left it uncommitted
    assert _attrs(db) == (["k"] if storage == "held" else [])


class _Beat:
    """Optuna's heartbeat interface, counting the beats."""

    def __init__(self) -> None:
        self.beats = 0

    def get_heartbeat_interval(self) -> int:
        return 1

    def record_heartbeat(self, trial_id: int) -> None:
        self.beats += 1


def test_an_interrupt_as_a_trials_heartbeat_starts_leaves_no_thread_beating(usr1_interrupts, monkeypatch):
    """Optuna starts the heartbeat's thread (not a daemon) in ``__enter__``: an interrupt there
    skips ``__exit__``. Held, the thread is stopped before the interrupt goes on; Optuna's own
    ``__enter__`` (the base class's, unpatched) leaves it beating, so the process never exits."""
    from optuna.storages._heartbeat import BaseHeartbeatThread, HeartbeatThread

    from harness.tune.storage import _hold_heartbeat_threads, _stop_beating

    _hold_heartbeat_threads()
    start = HeartbeatThread.start

    def start_then_signal(self):
        start(self)
        usr1_interrupts()

    monkeypatch.setattr(HeartbeatThread, "start", start_then_signal)
    beat = HeartbeatThread(0, _Beat())
    with pytest.raises(KeyboardInterrupt):
        with beat:
            pytest.fail("the body runs after an interrupted start")
    assert not beat._thread.is_alive() and beat._stop_event.is_set()

    bare = HeartbeatThread(0, _Beat())
    with pytest.raises(KeyboardInterrupt):
        BaseHeartbeatThread.__enter__(bare)
        for _ in range(3):  # bytecodes after the signal: each a chance for the handler
            pass
    try:
        assert bare._thread.is_alive()
    finally:
        _stop_beating(bare)
    assert not bare._thread.is_alive()


class _Stops:
    def __set_name__(self, owner, name):  # where a signal that lands while a class is built is raised
        raise KeyboardInterrupt


def _class_built_as_the_signal_lands():
    class Built:  # noqa: F841
        field = _Stops()


def test_a_stop_that_python_turned_into_another_error_is_still_found():
    from harness.core.interrupts import interrupt_in

    with pytest.raises(RuntimeError, match="__set_name__") as caught:
        _class_built_as_the_signal_lands()
    assert isinstance(interrupt_in(caught.value), KeyboardInterrupt)
    stop = KeyboardInterrupt()
    assert interrupt_in(stop) is stop
    try:
        try:
            raise stop
        except KeyboardInterrupt:
            raise OSError("cleanup failed")  # noqa: B904  (its context is the stop)
    except OSError as err:
        assert interrupt_in(err) is stop
    plain = ValueError("no stop here")
    plain.__context__ = TypeError("nor here")
    assert interrupt_in(plain) is None and interrupt_in(None) is None
    looped = ValueError("a")
    looped.__context__ = ValueError("b")
    looped.__context__.__context__ = looped
    assert interrupt_in(looped) is None  # a cycle ends the walk


def test_a_command_stopped_inside_a_class_body_is_one_line_and_130(capsys):
    from harness.cli.common import interruptible

    def main() -> int:
        _class_built_as_the_signal_lands()
        return 0

    assert interruptible("aapf-x", main) == 130
    assert capsys.readouterr().err == "aapf-x: interrupted; nothing half-written was left behind\n"

    def broken() -> int:
        raise RuntimeError("a real defect")

    with pytest.raises(RuntimeError, match="a real defect"):  # not an interrupt: not hidden as one
        interruptible("aapf-x", broken)


def test_optunas_report_of_a_trial_stopped_so_is_dropped():
    import logging
    import sys

    from harness.tune.study import _interrupt_report

    def record(exc):
        try:
            raise exc
        except BaseException:  # noqa: BLE001
            info = sys.exc_info()
        return logging.LogRecord("optuna", logging.WARNING, __file__, 1, "Trial 0 failed", None, info)

    try:
        _class_built_as_the_signal_lands()
    except RuntimeError as err:
        wrapped = err
    assert not _interrupt_report(record(wrapped)) and not _interrupt_report(record(KeyboardInterrupt()))
    assert _interrupt_report(record(ValueError("a real failure")))
    assert _interrupt_report(logging.LogRecord("optuna", logging.WARNING, __file__, 1, "no error", None, None))


@pytest.mark.parametrize("storage", ["held", "optuna"])
def test_an_interrupt_in_a_read_of_optunas_cache_leaves_no_lock(tmp_path, usr1_interrupts, storage):
    """``study.get_trials`` reads through Optuna's cache, which calls the storage's private
    ``_get_trials``. Held, the signal that arrives inside the read is raised once the read is
    done, and a writer on another connection commits at once while the interrupt (and its
    traceback) still lives."""
    import optuna
    import sqlalchemy

    from harness.tune.storage import make_storage

    db = tmp_path / "s.db"
    url = f"sqlite:///{db}"
    store = make_storage(url) if storage == "held" else optuna.storages.RDBStorage(url)
    study = optuna.create_study(storage=store, study_name="s")
    for x in range(3):
        study.enqueue_trial({"x": x})
    fired: list[str] = []

    @sqlalchemy.event.listens_for(store.engine, "after_cursor_execute")
    def interrupt_the_read(conn, cursor, statement, *args):  # the rows are not fetched yet
        if not fired and statement.lstrip().upper().startswith("SELECT") and "trials" in statement:
            fired.append(statement)
            usr1_interrupts()

    with pytest.raises(KeyboardInterrupt) as caught:
        study.get_trials(deepcopy=False)
    assert fired
    frames = [f.f_code.co_filename for f, _ in __import__("traceback").walk_tb(caught.value.__traceback__)]
    in_sqlalchemy = any("sqlalchemy" in f for f in frames)
    assert in_sqlalchemy == (storage == "optuna"), frames  # held: raised as the storage call returned
    try:
        with sqlite3.connect(db, timeout=0.5) as other:  # a writer, while the interrupt still lives
            other.execute("UPDATE studies SET study_name = study_name")
        locked = False
    except sqlite3.OperationalError as err:
        locked = "locked" in str(err)
    # Optuna's own: the interrupted read's cursor, alive in the traceback, holds the shared lock
    assert locked == (storage == "optuna") and caught.value is not None


class _Failing:
    """The point mass, whose flight model raises ``error()`` from its third update on."""

    def __init__(self, inner, error):
        self._inner, self._error, self._calls = inner, error, 0

    def __getattr__(self, name):
        return getattr(self._inner, name)

    def _maybe(self):
        self._calls += 1
        if self._calls > 2:
            raise self._error()

    def step_many(self, n):
        self._maybe()
        self._inner.step_many(n)

    def fly(self, heading_rad, pitch_rad, airspeed_mps, n):
        self._maybe()
        self._inner.fly(heading_rad, pitch_rad, airspeed_mps, n)

    def step(self):
        self._maybe()
        self._inner.step()


def _converted_stop():
    try:
        _class_built_as_the_signal_lands()
    except RuntimeError as err:
        return err
    raise AssertionError("not converted")


def test_a_run_never_makes_a_row_or_a_divergence_of_a_stop(tmp_path):
    """run_one turns any error of a run into a row, the loop a flight model's error into a
    divergence; a stop, even one Python turned into a RuntimeError, goes through both."""
    from harness.config import load_scenario
    from harness.sweep.worker import fake_backend, run_one

    p = tmp_path / "pm.yaml"
    p.write_text("name: pm\nduration_s: 3\nbackend: {type: point_mass}\n")
    scenario = load_scenario(p)
    failing = run_one(scenario, lambda s: _Failing(fake_backend(s), lambda: RuntimeError("model gave up")))
    assert failing["status"] == "diverged" and "flight model error: model gave up" in failing["message"]
    with pytest.raises(KeyboardInterrupt):
        run_one(scenario, lambda s: _Failing(fake_backend(s), _converted_stop))
    with pytest.raises(KeyboardInterrupt):  # in building the backend, outside the flight
        run_one(scenario, lambda s: _class_built_as_the_signal_lands())
    built = run_one(scenario, lambda s: (_ for _ in ()).throw(RuntimeError("no backend")))
    assert built["status"] == "error" and built["message"] == "RuntimeError: no backend"
