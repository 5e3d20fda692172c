"""The Optuna study of a tune: stored in a database, shared by workers, resumable.

The study lives in an Optuna RDB storage (SQLite at ``OUT/study.db`` by default, any
SQLAlchemy URL with ``--storage``), so every finished trial is committed as it ends and
survives a ``kill -9``; ``--resume`` loads the study (``load_if_exists``) and runs trials
until it holds ``trials`` finished ones. Workers are separate processes (or Dask tasks),
each running ``study.optimize`` one trial at a time on the shared storage. Optuna is
imported here only, never by the CLI before its arguments are parsed.
"""

from __future__ import annotations

import contextlib
import datetime
import math
import os
import signal
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from harness.core.interrupts import interrupt_in, interrupt_on_sigint, raise_interrupt, reraise_swallowed_interrupt
from harness.sweep.executors import MAX_WORKERS
from harness.sweep.worker import BackendSpec, _worker_init, resolve_backend
from harness.tune.objective import evaluate_params
from harness.tune.spec import Tune, TuneError
from harness.tune.storage import (  # noqa: F401  (mask_password, storage_url: the study's API)
    WORKER_ATTR,
    fail_dead_trials,
    make_storage,
    mask_password,
    register_worker,
    storage_url,
    worker_name,
)

POLL_S = 1.0  # how often the progress bar reads the storage
QUEUE_WAIT_S = 120.0  # longest a worker > 0 waits for worker 0 to take the enqueued start trial
STOP_WAIT_S = 60.0  # a stopped worker's time to mark its trial failed, on a loaded machine


def make_sampler(tune: Tune, worker: int = 0) -> Any:
    import optuna

    s = tune.spec.sampler
    seed = s.seed + worker  # one stream per worker; a parallel study is not reproducible anyway
    if s.type == "tpe":
        return optuna.samplers.TPESampler(seed=seed, n_startup_trials=s.startup_trials, constant_liar=True)
    if s.type == "cmaes":
        try:
            import cmaes  # noqa: F401
        except ImportError:
            raise TuneError("sampler.type: cmaes needs the cmaes package (pip install cmaes)") from None
        return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)
    return optuna.samplers.RandomSampler(seed=seed)


def make_pruner(tune: Tune) -> Any:
    import optuna

    p = tune.spec.pruner
    if p.type == "none":
        return optuna.pruners.NopPruner()
    return optuna.pruners.MedianPruner(n_startup_trials=p.startup_trials, n_warmup_steps=max(0, p.warmup_cases - 1))


def suggest(trial: Any, tune: Tune) -> dict[str, Any]:
    params: dict[str, Any] = {}
    for k, p in tune.spec.space.items():
        if p.choices is not None:
            params[k] = trial.suggest_categorical(k, list(p.choices))
        elif p.integer:
            params[k] = trial.suggest_int(k, int(p.min), int(p.max), log=p.scale == "log")  # type: ignore[arg-type]
        else:
            params[k] = trial.suggest_float(k, p.min, p.max, log=p.scale == "log")
    return params


def make_objective(tune: Tune, backend: BackendSpec) -> Callable[[Any], float]:
    import optuna

    def objective(trial: Any) -> float:
        # who runs it: a --resume by another tune on the same storage fails it only once this pid is gone
        trial.study._storage.set_trial_system_attr(trial._trial_id, WORKER_ATTR, worker_name())
        params = suggest(trial, tune)

        def report(step: int, value: float) -> None:
            trial.report(value, step)
            if trial.should_prune():
                trial.set_user_attr("pruned_after_cases", step + 1)
                raise optuna.TrialPruned()

        value, results = evaluate_params(tune, params, backend, report)
        for r in results:
            trial.set_user_attr(f"case {r.label}", r.metric)
        failed = [r for r in results if r.status not in ("ok", "skipped")]
        trial.set_user_attr("failed_cases", len(failed))
        if failed:
            trial.set_user_attr("failure", f"{failed[0].label}: {failed[0].status}: {failed[0].message}"[:300])
        return value

    return objective


FINISHED = ("COMPLETE", "PRUNED")


def _count(study: Any, running: bool) -> int:
    import optuna

    states = [optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED]
    if running:
        states.append(optuna.trial.TrialState.RUNNING)
    return len(study.get_trials(deepcopy=False, states=tuple(states)))


def optimize_worker(tune: Tune, url: str, name: str, total: int, worker: int, backend: BackendSpec,
                    callback: Callable[[Any, Any], None] | None = None) -> int:
    """Run trials on the shared study until it holds ``total`` finished or running ones;
    returns how many this worker ran. Also the function a Dask task runs."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    _quiet_interrupted_trials()
    study = optuna.load_study(study_name=name, storage=make_storage(url), sampler=make_sampler(tune, worker),
                              pruner=make_pruner(tune))
    objective = make_objective(tune, backend)
    register_worker(study)
    if worker > 0:
        _wait_for_empty_queue(study)
    ran = 0
    # One trial per call: the count is read again before each, so N workers stop together.
    while _count(study, running=True) < total:
        study.optimize(objective, n_trials=1, callbacks=[callback] if callback else None, catch=())
        ran += 1
    return ran


def _wait_for_empty_queue(study: Any, timeout_s: float = QUEUE_WAIT_S) -> None:
    """Leave the enqueued trials (the start point) to worker 0. Optuna pops a WAITING trial by
    reading it and then setting it RUNNING; SQLite has no SELECT ... FOR UPDATE, so two workers
    starting together both pop the start trial, fly it twice, and the second's tell raises
    'Cannot tell a COMPLETE trial', killing that worker. The wait ends when the queue is empty
    (worker 0's RUNNING is committed) or, should worker 0 be gone, after ``timeout_s``."""
    import optuna

    deadline = time.monotonic() + timeout_s
    while (study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.WAITING,))
           and time.monotonic() < deadline):
        time.sleep(0.05)


def _interrupt_report(record: Any) -> bool:
    return interrupt_in(record.exc_info[1] if record.exc_info else None) is None


def _quiet_interrupted_trials() -> None:
    """Optuna logs a trial stopped by Ctrl-C or SIGTERM as a warning with its traceback; the
    trial is marked failed and the command says it was interrupted in one line, so drop it."""
    import logging

    for handler in logging.getLogger("optuna").handlers:  # the records come from its child loggers
        if _interrupt_report not in handler.filters:
            handler.addFilter(_interrupt_report)


def _stop(signum, frame):
    raise_interrupt(KeyboardInterrupt())  # in a trial, Optuna marks it FAIL and re-raises


def _process_main(tune: Tune, url: str, name: str, total: int, worker: int, backend: BackendSpec,
                  parent_pid: int | None = None) -> None:
    _worker_init(parent_pid)  # dies with this command (SIGTERM), as a sweep's workers
    signal.signal(signal.SIGTERM, _stop)  # stopped by the command: the trial in flight is marked failed
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:  # Ctrl-C reaches the whole group
        signal.signal(signal.SIGINT, interrupt_on_sigint)
    # a SIGTERM landing in a weakref callback would print a traceback and be swallowed: raise it again
    sys.unraisablehook = reraise_swallowed_interrupt(sys.unraisablehook)
    try:
        optimize_worker(tune, url, name, total, worker, backend)
    except BaseException as err:  # noqa: BLE001  the stop, whatever it became where it landed
        if interrupt_in(err) is None:
            raise


@dataclass
class TuneResult:
    out: Path
    url: str
    name: str
    finished: int
    resumed: int  # finished trials the study held before this call
    best_value: float
    best_params: dict[str, Any]
    best_trial: int
    wall_s: float
    paths: dict[str, Path] = field(default_factory=dict)
    interrupted: bool = False


def open_study(tune: Tune, url: str, resume: bool) -> tuple[Any, int]:
    """Create the study (the start point enqueued as its first trial) or, with ``resume``,
    load it; trials left RUNNING by a killed tune are marked FAIL (so they are run again), those
    of a live one are not (:func:`fail_dead_trials`)."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = make_storage(url)
    names = [s.study_name for s in optuna.study.get_all_study_summaries(storage, include_best_trial=False)]
    if tune.name in names and not resume:
        old = optuna.load_study(study_name=tune.name, storage=storage)
        if any(t.state != optuna.trial.TrialState.WAITING for t in old.get_trials(deepcopy=False)):
            raise TuneError(f"--out: the storage already holds a study {tune.name!r}; use --resume to continue it")
        optuna.delete_study(study_name=tune.name, storage=storage)  # never ran a trial: nothing to keep
        names.remove(tune.name)
    study = optuna.create_study(study_name=tune.name, storage=storage, direction="minimize",
                                sampler=make_sampler(tune), pruner=make_pruner(tune), load_if_exists=True)
    if tune.name not in names:
        study.set_user_attr("tune_file", str(tune.path) if tune.path else "")
        study.enqueue_trial(tune.start_params())
    else:
        fail_dead_trials(study)
    return study, _count(study, running=False)


def run_tune(tune: Tune, out: Path, *, trials: int | None = None, workers: int = 1, scheduler: str | None = None,
             storage: str | None = None, resume: bool = False, backend: BackendSpec = None,
             progress: bool = False, plots: bool = True) -> TuneResult:
    """Run the tune until its study holds ``trials`` (default: the file's) finished trials,
    then write the outputs (:func:`write_outputs`; ``plots=False``: no PNGs)."""
    t0 = time.perf_counter()
    total = tune.spec.trials if trials is None else trials
    if total < 1:
        raise TuneError(f"--trials: must be >= 1, got {total}")
    if not 0 <= workers <= MAX_WORKERS:
        raise TuneError(f"--workers: must be within 0..{MAX_WORKERS} local processes, got {workers}")
    resolve_backend(backend)
    client = None
    if scheduler is not None:  # at once, before anything is created (sweep's checks: one line, no wait)
        from harness.sweep.executors import connect_scheduler

        client = connect_scheduler(scheduler)
    try:
        with _claimed(out):
            url = storage_url(out, storage)
            study, resumed = open_study(tune, url, resume)
            return _run(tune, out, url, study, resumed, t0, total, workers, client, backend, progress, plots)
    finally:
        if client is not None:
            client.close()


@contextlib.contextmanager
def _claimed(out: Path) -> Iterator[None]:
    """``out`` for this tune alone while it runs (a second aapf-tune into it is refused), its
    outputs checked before any trial; a folder this call made is removed again if it stays empty."""
    from harness.outputs.owned import OutputRefused, output_lock
    from harness.tune.outputs import check_outputs

    made = [p for p in (out, *out.parents) if not p.exists()]
    try:
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise TuneError(f"--out: cannot create {str(out)!r} ({err.strerror})") from None
        with output_lock(out, "--out", "aapf-tune"):
            check_outputs(out)
            yield
    except OutputRefused as err:
        raise TuneError(str(err)) from None
    finally:
        for folder in made:  # deepest first; only if still empty
            with contextlib.suppress(OSError):
                folder.rmdir()


def _run(tune: Tune, out: Path, url: str, study: Any, resumed: int, t0: float, total: int, workers: int,
         client: Any, backend: BackendSpec, progress: bool, plots: bool) -> TuneResult:
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, initial=min(resumed, total), unit="trial", desc=tune.name, file=sys.stderr,
                   dynamic_ncols=True, disable=None)

    def show() -> None:
        if bar is None:
            return
        n = _count(study, running=False)
        bar.update(max(0, min(n, total) - bar.n))
        try:
            bar.set_postfix_str(f"best {study.best_value:.4g}", refresh=True)
        except ValueError:
            pass

    interrupted = False
    started = datetime.datetime.now()  # Optuna's clock for datetime_start
    try:
        if client is not None:
            _run_dask(tune, url, total, backend, client, show)
        elif workers <= 1:
            optimize_worker(tune, url, tune.name, total, 0, backend, callback=lambda s, t: show())
        else:
            _run_processes(tune, url, total, workers, backend, show)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if bar is not None:
            show()
            bar.close()
    import optuna

    study = optuna.load_study(study_name=tune.name, storage=make_storage(url))
    if interrupted and client is None:
        fail_dead_trials(study, started)  # ours: our workers have stopped; another tune's stay
    finished = _count(study, running=False)
    try:
        best = study.best_trial
        value = best.value
        best_value = float(value) if value is not None else math.nan
        best_params, best_number = dict(best.params), best.number
    except ValueError:  # no complete trial
        best_value, best_params, best_number = math.nan, {}, -1
    result = TuneResult(out=out, url=url, name=tune.name, finished=finished, resumed=resumed,
                        best_value=best_value, best_params=best_params, best_trial=best_number,
                        wall_s=time.perf_counter() - t0, interrupted=interrupted)
    if best_number >= 0:
        from harness.tune.outputs import write_outputs

        result.paths = write_outputs(tune, study, out, plots=plots)
    return result


def _run_processes(tune: Tune, url: str, total: int, workers: int, backend: BackendSpec,
                   show: Callable[[], None]) -> None:
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_process_main, args=(tune, url, tune.name, total, w, backend, os.getpid()),
                         daemon=True)
             for w in range(workers)]
    for p in procs:
        p.start()
    try:
        while any(p.is_alive() for p in procs):
            show()
            for p in procs:
                p.join(timeout=POLL_S / len(procs))
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
        for p in procs:  # each records its trial in flight as failed and logs it before the command's last line
            p.join(timeout=STOP_WAIT_S)


def _run_dask(tune: Tune, url: str, total: int, backend: BackendSpec, client: Any,
              show: Callable[[], None]) -> None:
    """The workers as tasks on the cluster of ``client`` (connected before the study was made)."""
    n = max(1, len(client.scheduler_info().get("workers", {})))
    futures = [client.submit(optimize_worker, tune, url, tune.name, total, w, backend, pure=False)
               for w in range(n)]
    try:
        while not all(f.done() for f in futures):
            time.sleep(POLL_S)
            show()
        for f in futures:
            f.result()  # a worker's exception (e.g. the storage unreachable from it) is raised here
    finally:
        client.cancel([f for f in futures if not f.done()])
