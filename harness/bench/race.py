"""``run_race``: tune every entry with the one budget, fly the evaluation, write the leaderboard.

``OUT/`` holds, as they finish (so an interrupted race loses nothing finished, and
``--resume`` goes on from there):

- ``tunes/<entry>/``: each tuned entry's aapf-tune study (``study.db``, every finished trial
  committed as it ends), ``best.yaml`` and ``trials.csv``;
- ``runs.csv``: the evaluation, one row per run, appended as each ends (an aapf-sweep CSV);
- then ``leaderboard.csv``, ``leaderboard.md``, ``entries/<entry>.yaml`` (what each entry
  flew, as a runnable scenario) and ``cost.json`` (this call's wall and CPU time: the one
  output that differs between two runs of the same race).

Tunes run one per worker process, each tune's trials in order (a study with one worker is
reproducible: the same seeds give the same trials), so the leaderboard is the same bytes on a
rerun with the same package versions.
"""

from __future__ import annotations

import contextlib
import csv
import math
import os
import resource
import sqlite3
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from harness.bench.plan import BenchRun, check_information, controller_for, entry_tune, evaluation_runs
from harness.bench.suite import Suite, SuiteError
from harness.sweep.executors import MAX_WORKERS

POLL_S = 1.0


@dataclass(frozen=True)
class Quick:
    """``--quick``: the same protocol at a smoke test's size."""

    trials: int = 2
    training_cases: int = 1
    families: int = 3
    cases_per_family: int = 1
    robustness_samples: int = 1
    duration_s: float | None = None


def quick_suite(suite: Suite, q: Quick = Quick()) -> Suite:
    """A smaller suite of the same shape: the first training case, the first case of the
    first families, one robustness sample, the first sensing level and seed, short flights."""
    spec = suite.spec
    fams = dict(list(spec.test.families.items())[: q.families])
    fams = {k: f.model_copy(update={"cases": f.cases[: q.cases_per_family], "seeds": f.seed_list()[:1]})
            for k, f in fams.items()}
    kept = {f"{k}/{c.label}" for k, f in fams.items() for c in f.cases}
    test = spec.test.model_copy(update={"families": fams,
                                        "bounds": {k: v for k, v in spec.test.bounds.items() if k in fams}})
    training = spec.training.model_copy(update={"cases": spec.training.cases[: q.training_cases],
                                                "seeds": spec.training.seeds[:1]})
    if q.duration_s is not None:
        short = {"duration_s": q.duration_s, "metrics.window_start_s": 0}
        training = training.model_copy(update={"set_": {**training.set_, **short}})
        test = test.model_copy(update={"set_": {**test.set_, **short}})
    first = sorted(kept)[:1]

    def keep(named: tuple[str, ...]) -> tuple[str, ...]:
        """The first of ``named`` the quick suite kept, else its first case (if ``named`` asked for any)."""
        return (tuple(c for c in named if c in kept) or tuple(first))[:1] if named else ()

    rob = spec.robustness.model_copy(update={"samples": min(spec.robustness.samples, q.robustness_samples),
                                             "cases": keep(spec.robustness.cases)})
    sen = spec.sensing.model_copy(update={"levels_m": spec.sensing.levels_m[:1], "seeds": spec.sensing.seeds[:1],
                                          "cases": keep(spec.sensing.cases)})
    budget = spec.budget.model_copy(update={"trials": min(spec.budget.trials, q.trials)})
    new = spec.model_copy(update={"test": test, "training": training, "robustness": rob, "sensing": sen,
                                  "budget": budget, "bootstrap": 200})
    from harness.bench.suite import suite_from_dict

    return suite_from_dict(new.model_dump(by_alias=True, exclude_unset=False), root=suite.root,
                           name=suite.name, path=suite.path)


@dataclass
class RaceResult:
    out: Path
    suite: Suite
    tuned: dict[str, dict[str, Any]] = field(default_factory=dict)  # entry -> {trials, objective, best_trial}
    runs: int = 0
    failed: int = 0
    wall_s: float = math.nan
    cpu_s: float = math.nan
    interrupted: bool = False
    paths: dict[str, Path] = field(default_factory=dict)


OUTPUT_NAMES = ("tunes", "runs.csv", "leaderboard.csv", "leaderboard.md", "entries", "cost.json")


def check_out(out: Path, resume: bool) -> None:
    """An ``--out`` that holds a race is continued only with ``--resume``; one that holds
    anything else is refused (the race would write beside, or over, someone's files)."""
    from harness.outputs.owned import kind

    k = kind(out)
    if k == "link":
        raise SuiteError(f"--out: {str(out)!r} is a link; a race folder is never written through one")
    if k not in ("dir", "missing"):
        raise SuiteError(f"--out: is a file, not a folder, got {str(out)!r}")
    if k == "missing":
        return
    present = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
    foreign = [n for n in present if n not in OUTPUT_NAMES]
    if foreign:
        raise SuiteError(f"--out: {str(out)!r} holds {foreign[0]!r}, which aapf-bench did not write; "
                         f"choose an empty or new folder")
    if present and not resume:
        raise SuiteError(f"--out: {str(out)!r} holds a race already; use --resume to continue it")


def _count_finished(db: Path) -> int:
    if not db.exists():
        return 0
    try:
        with contextlib.closing(sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1.0)) as con:
            row = con.execute("SELECT count(*) FROM trials WHERE state IN ('COMPLETE', 'PRUNED')").fetchone()
            return int(row[0])
    except sqlite3.Error:
        return 0


def _tune_job(args: tuple[Any, Path, bool, int, str | None], pool_worker: bool = True) -> dict[str, Any]:
    """One entry's tune in this process, its study one trial at a time: a local pool's worker
    process (``pool_worker``: it ignores Ctrl-C and dies with the command), or the command itself
    or a Dask task (``pool_worker=False``: a task runs in a worker's thread, where no signal
    handler can be set, on a host where the command's pid means nothing)."""
    from harness.sweep.worker import _worker_init
    from harness.tune.study import run_tune

    tune, out, resume, parent, backend = args
    if pool_worker:  # the command itself is not its own child: it would end itself at once
        _worker_init(parent)
    res = run_tune(tune, out, workers=1, resume=resume or (out / "study.db").exists(), backend=backend,
                   plots=False)
    return {"finished": res.finished, "objective": res.best_value, "best_trial": res.best_trial,
            "params": res.best_params, "interrupted": res.interrupted}


def _tune_all(jobs: list[tuple[str, Any, Path]], workers: int, resume: bool, backend: str | None,
              scheduler: str | None, progress: bool, total_trials: int) -> dict[str, dict[str, Any]]:
    args = {name: (tune, out, resume, os.getpid(), backend) for name, tune, out in jobs}
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total_trials, unit="trial", desc="tuning", file=sys.stderr, dynamic_ncols=True,
                   disable=None)

    def show() -> None:
        if bar is not None:
            n = sum(min(_count_finished(out / "study.db"), tune.spec.trials) for _, tune, out in jobs)
            bar.update(max(0, n - bar.n))

    results: dict[str, dict[str, Any]] = {}
    try:
        if scheduler is not None:
            from harness.sweep.executors import connect_scheduler

            client = connect_scheduler(scheduler)
            try:
                futures = {name: client.submit(_tune_job, a, False, pure=False) for name, a in args.items()}
                while not all(f.done() for f in futures.values()):
                    time.sleep(POLL_S)
                    show()
                results = {name: f.result() for name, f in futures.items()}
            finally:
                client.close()
        elif workers <= 1:
            for name, a in args.items():
                results[name] = _tune_job(a, pool_worker=False)
                show()
        else:
            import multiprocessing

            ctx = multiprocessing.get_context("spawn")
            with ctx.Pool(min(workers, len(args))) as pool:
                pending = {name: pool.apply_async(_tune_job, (a,)) for name, a in args.items()}
                while pending:
                    for name in [n for n, r in pending.items() if r.ready()]:
                        results[name] = pending.pop(name).get()
                    show()
                    time.sleep(POLL_S)
    finally:
        if bar is not None:
            show()
            bar.close()
    return results


def run_race(suite: Suite, out: Path, *, workers: int = 2, scheduler: str | None = None, resume: bool = False,
             backend: str | None = None, progress: bool = False,
             on_phase: Callable[[str], None] | None = None) -> RaceResult:
    """The whole protocol (module docstring). Raises :class:`SuiteError` for bad input before
    anything flies; a failed run is a row, never a crash."""
    from harness.outputs.owned import OutputRefused, output_lock

    t0 = time.perf_counter()
    cpu0 = _cpu_s()
    if not 0 <= workers <= MAX_WORKERS:
        raise SuiteError(f"--workers: must be within 0..{MAX_WORKERS} local processes, got {workers}")
    if scheduler is not None:
        from harness.sweep.executors import check_scheduler_address

        check_scheduler_address(scheduler)
    from harness.sweep.worker import resolve_backend

    resolve_backend(backend)
    check_information(suite)
    tunes = {e.name: entry_tune(suite, e) for e in suite.entries if e.untuned is None}
    check_out(out, resume)
    result = RaceResult(out=out, suite=suite)
    say = on_phase or (lambda text: None)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SuiteError(f"--out: cannot create {str(out)!r} ({err.strerror})") from None
    try:
        with output_lock(out, "--out", "aapf-bench"):
            try:
                return _race(suite, out, tunes, result, workers, scheduler, resume, backend, progress, say, t0, cpu0)
            except KeyboardInterrupt:
                result.interrupted = True
                return result
    except OutputRefused as err:
        raise SuiteError(str(err)) from None


def _race(suite: Suite, out: Path, tunes: Mapping[str, Any], result: RaceResult, workers: int,
          scheduler: str | None, resume: bool, backend: str | None, progress: bool, say: Callable[[str], None],
          t0: float, cpu0: float) -> RaceResult:
    from harness.bench.render import write_outputs

    budget = suite.spec.budget
    jobs = [(name, tune, out / "tunes" / name) for name, tune in tunes.items()]
    for _, _, folder in jobs:
        folder.mkdir(parents=True, exist_ok=True)
    say(f"tuning {len(jobs)} entries, {budget.trials} trials each on {len(jobs[0][1].cases) if jobs else 0} "
        f"training flights ({budget.sampler.type} sampler, {budget.pruner.type} pruner)")
    tuned = _tune_all(jobs, workers, resume, backend, scheduler, progress, budget.trials * len(jobs))
    if any(t["interrupted"] for t in tuned.values()):
        result.interrupted = True
        return result
    result.tuned = tuned
    controllers = {}
    for e in suite.entries:
        if e.untuned is None:
            if tuned[e.name]["best_trial"] < 0:
                raise SuiteError(f"entries ({e.name}): no trial of its tune finished (every training flight "
                                 f"failed); see {out / 'tunes' / e.name / 'trials.csv'}")
            controllers[e.name] = controller_for(e, tuned[e.name]["params"])
        else:
            controllers[e.name] = dict(e.controller)
    runs = evaluation_runs(suite, controllers)
    say(f"flying the evaluation: {len(runs)} runs")
    rows = _evaluate(suite, runs, out, workers, scheduler, backend, progress)
    if rows is None:
        result.interrupted = True
        return result
    result.runs = len(runs)
    result.failed = sum(1 for r in rows.values() if r.get("status") != "ok")
    result.wall_s = time.perf_counter() - t0
    result.cpu_s = _cpu_s() - cpu0
    result.paths = write_outputs(suite, out, runs, rows, controllers, tuned, result.wall_s, result.cpu_s, workers)
    return result


def _evaluate(suite: Suite, runs: list[BenchRun], out: Path, workers: int, scheduler: str | None,
              backend: str | None, progress: bool) -> dict[str, dict[str, str]] | None:
    from harness.sweep import run_sweep

    csv_path = out / "runs.csv"
    # run_sweep takes the runs as they are; the stub names the CSV's sweep and a base it checks
    stub = {"name": f"{suite.name}_evaluation", "base": _test_base(suite), "cases": [{"label": "-"}]}
    res = run_sweep(stub, csv_path, workers=None if scheduler else workers, scheduler=scheduler,
                    resume=csv_path.exists(), backend=backend, progress=progress, runs=[r.spec for r in runs])
    if res.interrupted or res.missing:
        return None
    with csv_path.open(newline="", encoding="utf-8") as fh:
        return {row["run_id"]: row for row in csv.DictReader(fh)}


def _test_base(suite: Suite) -> str:
    base = Path(suite.spec.test.base).expanduser()
    return str(base if base.is_absolute() else suite.root / base)


def _cpu_s() -> float:
    """CPU time [s] of this process and its finished children (the workers), user + system."""
    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime

