"""aapf-tune: the tune file, the study (resume after kill -9), the outputs, the held-out report.

Trials fly the point mass (``backend="fake"``) on short scenarios, so the whole file stays
within seconds; only the written best scenario is flown on JSBSim, by aapf-run, as a user would.
"""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from harness.config import load_scenario
from harness.tune.spec import TuneError, load_tune, tune_from_dict

ROOT = Path(__file__).resolve().parent.parent
PY = sys.executable


def _tune_dict(**over):
    d = {
        "name": "tiny",
        "aircraft": "zagi",
        "controller": {"type": "symmetric_apf"},
        # The symmetric field's steady error falls as 1/k (docs/baselines.md): a start at the
        # bottom of the range is far from the best, which any sampler finds in a few trials.
        "space": {"controller.k": {"min": 0.2, "max": 2.0, "scale": "log"}},
        "start": {"controller.k": 0.2},
        "training": {
            "base": str(ROOT / "scenarios" / "lateral.yaml"),
            # 40 Hz: the point mass is stable there, and the trials cost a third.
            "set": {"duration_s": 12, "sim_rate_hz": 40, "controller_rate_hz": 20, "expect": {},
                    "metrics.window_start_s": 3},
            "cases": [
                {"label": "lateral", "set": {"gusts": [{"direction": "lateral_from_left", "amplitude_mps": 4,
                                                        "length_m": 30, "start_s": 4, "reverse_s": 8}]}},
                {"label": "tailwind", "set": {"gusts": [{"direction": "tailwind", "amplitude_mps": 3,
                                                         "length_m": 30, "start_s": 4}]}},
            ],
        },
        "objective": {"worst_weight": 0.5, "effort": {"rms_heading_setpoint_rate_dps": 0.001}},
        "sampler": {"type": "random", "seed": 3},
        "pruner": {"type": "none"},
        "trials": 6,
    }
    d.update(over)
    return d


def _write(tmp_path: Path, data: dict, name: str = "tiny.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def test_tiny_tune_beats_its_start_and_writes_outputs(tmp_path):
    from harness.tune.study import run_tune

    tune = tune_from_dict(_tune_dict(), root=tmp_path)
    assert len(tune.cases) == 2
    res = run_tune(tune, tmp_path / "out", backend="fake")
    assert res.finished == 6
    import pandas as pd

    trials = pd.read_csv(res.paths["trials"])
    start = trials[trials["number"] == 0]
    assert start["params_controller.k"].iloc[0] == pytest.approx(0.2)  # the start is trial 0
    assert res.best_value < 0.8 * float(start["value"].iloc[0])
    assert res.best_params["controller.k"] > 0.4
    for key in ("best", "trials", "history"):
        assert res.paths[key].is_file() and res.paths[key].stat().st_size > 0
    # The best scenario is the first training case with the best gains.
    sc = load_scenario(res.paths["best"])
    assert sc.controller.type == "symmetric_apf"
    assert sc.controller.k == pytest.approx(res.best_params["controller.k"])
    assert sc.duration_s == 12 and sc.gusts[0].direction == "lateral_from_left"


def test_objective_is_mean_plus_worst_plus_effort_and_failure_is_a_penalty(tmp_path):
    from harness.tune.objective import evaluate_params

    tune = tune_from_dict(_tune_dict(), root=tmp_path)
    value, cases = evaluate_params(tune, {"controller.k": 1.0}, backend="fake")
    m = [c.metric for c in cases]
    eff = [c.effort["rms_heading_setpoint_rate_dps"] for c in cases]
    assert value == pytest.approx(sum(m) / 2 + 0.5 * max(m) + 0.001 * sum(eff) / 2)
    # A backend that produces NaN from 1 s on: the first case diverges, the rest are not flown.
    import functools

    from harness.sweep.worker import fake_backend

    failing = functools.partial(fake_backend, fail_at_s=1.0)
    value, cases = evaluate_params(tune, {"controller.k": 1.0}, backend=failing)
    assert [c.status for c in cases] == ["diverged", "skipped"]
    assert value == pytest.approx(100 + 0.5 * 100)


def _finished(db: Path) -> dict[int, float]:
    con = sqlite3.connect(db, timeout=30)
    try:
        rows = con.execute("SELECT t.number, v.value FROM trials t JOIN trial_values v ON v.trial_id = t.trial_id "
                           "WHERE t.state = 'COMPLETE'").fetchall()
    except sqlite3.OperationalError:  # the tables are not there yet
        rows = []
    finally:
        con.close()
    return dict(rows)


def test_killed_study_resumes_with_every_finished_trial_kept(tmp_path):
    data = _tune_dict(trials=200)
    path = _write(tmp_path, data)
    out = tmp_path / "out"
    cmd = [PY, "-m", "harness.cli.tune", str(path), "--backend", "fake", "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    db = out / "study.db"
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline:
            if db.exists() and len(_finished(db)) >= 3:
                break
            assert proc.poll() is None, proc.stderr.read().decode()
            time.sleep(0.2)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    before = _finished(db)
    assert 3 <= len(before) < 200
    # Resume in this process (the CLI's --resume is this call): two more trials.
    from harness.cli.tune import main
    from harness.tune.study import run_tune

    target = len(before) + 2
    res = run_tune(load_tune(path), out, trials=target, resume=True, backend="fake", plots=False)
    assert res.finished == target and res.resumed == len(before)
    after = _finished(db)
    assert len(after) == target
    assert all(after[n] == v for n, v in before.items())  # every finished trial kept, unchanged
    # Without --resume the study is not silently extended or overwritten: one line, exit 2.
    assert main([str(path), "--backend", "fake", "--out", str(out), "--quiet"]) == 2


@pytest.mark.parametrize("change, expect", [
    ({"bogus": 1}, "bogus: unknown key"),
    ({"space": {"controller.k": {"min": 3, "max": 1}}}, "space.controller.k: min must not exceed max"),
    ({"space": {"controller.kk": {"min": 0.5, "max": 1}}, "start": {}}, "controller.kk: unknown key"),
    ({"start": {"controller.k": 9.0}}, "start.controller.k: outside 0.2..2"),
    ({"objective": {"metric": "rms_error_w_m"}}, "objective.metric: not a summary figure"),
    ({"sampler": {"type": "grid"}}, "sampler.type"),
])
def test_bad_tune_file_is_one_line_and_exit_2(tmp_path, change, expect):
    from harness.cli.tune import main

    path = _write(tmp_path, _tune_dict(**change))
    with pytest.raises(TuneError) as info:
        load_tune(path)
    assert expect in str(info.value) and "\n" not in str(info.value)
    assert main([str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert not (tmp_path / "o").exists()  # nothing ran


def test_bad_tune_file_on_the_command_line(tmp_path):
    path = _write(tmp_path, _tune_dict(trials=0))
    run = subprocess.run([PY, "-m", "harness.cli.tune", str(path), "--out", str(tmp_path / "o")], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr == "aapf-tune: error: trials: Input should be greater than or equal to 1, got 0\n"
    run = subprocess.run([PY, "-m", "harness.cli.tune", str(tmp_path / "missing.yaml")], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and "no such file" in run.stderr


def test_help_does_not_import_optuna():
    code = "import sys; from harness.cli.tune import build_parser; build_parser(); print('optuna' in sys.modules)"
    assert subprocess.run([PY, "-c", code], cwd=ROOT, capture_output=True, text=True).stdout.strip() == "False"


def test_best_scenario_runs_with_aapf_run(tmp_path):
    from harness.tune.study import run_tune

    data = _tune_dict(trials=2)
    data["training"]["set"].update(sim_rate_hz=120, controller_rate_hz=40)  # the rates JSBSim flies at
    tune = tune_from_dict(data, root=tmp_path)
    res = run_tune(tune, tmp_path / "out", backend="fake", plots=False)
    aapf_run = Path(PY).parent / "aapf-run"
    run = subprocess.run([str(aapf_run), str(res.paths["best"]), "--out", str(tmp_path / "run"), "--no-plots",
                          "--quiet"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "run" / "summary.json").is_file()


def test_heldout_evaluation_writes_the_comparison(tmp_path):
    from harness.tune.evaluate import evaluate_files

    ev = {
        "aircraft": "zagi", "description": "smoke", "base": str(ROOT / "scenarios" / "lateral.yaml"),
        "set": {"duration_s": 12, "metrics.window_start_s": 4, "gusts": []},
        "families": {
            "gusts": {"cases": [{"label": "lat", "set": {"gusts": [
                {"direction": "lateral_from_left", "amplitude_mps": 3, "length_m": 30, "start_s": 5}]}}]},
            "turbulence": {"seeds": 3, "cases": [{"label": "light", "set": {
                "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 3, "severity": 2}}}]},
        },
        "controllers": [{"label": "soft", "controller": {"type": "symmetric_apf", "k": 0.5}},
                        {"label": "stiff", "controller": {"type": "symmetric_apf", "k": 1.5}, "tuned": True}],
    }
    path = _write(tmp_path, ev, "ev.yaml")
    md = tmp_path / "which.md"
    from harness.report.paper.compare import write_report

    res = evaluate_files([path], out=tmp_path / "csv", report=md, workers=0, backend="fake",
                         write_report=write_report)
    assert res.total == 2 * (1 + 3) and res.failed == 0
    text = md.read_text()
    assert "### zagi: turbulence" in text and "| stiff (tuned) | 3 | 0 |" in text
    assert (tmp_path / "which_controller_zagi.png").is_file()
    from harness.report.paper.compare import stats

    s = stats([1.0, 2.0, 3.0])
    assert s["mean"] == 2.0 and s["std"] == 1.0 and s["ci95"] == pytest.approx(4.303 / 3 ** 0.5)


def test_cmaes_and_tpe_samplers_drive_the_same_study_code(tmp_path):
    import optuna

    from harness.tune.study import make_sampler, run_tune

    for kind, cls in (("cmaes", optuna.samplers.CmaEsSampler), ("tpe", optuna.samplers.TPESampler)):
        tune = tune_from_dict(_tune_dict(trials=3, sampler={"type": kind, "seed": 1}), root=tmp_path)
        assert isinstance(make_sampler(tune), cls)
        res = run_tune(tune, tmp_path / kind, backend="fake", plots=False)
        assert res.finished == 3 and 0.2 <= res.best_params["controller.k"] <= 2.0


def test_worker_processes_and_a_dask_cluster_share_one_study(tmp_path):
    from harness.tune.study import run_tune

    tune = tune_from_dict(_tune_dict(trials=4), root=tmp_path)
    res = run_tune(tune, tmp_path / "procs", workers=2, backend="fake", plots=False)
    # Each worker reads the count before each trial; two may start the last one together.
    assert 4 <= res.finished <= 5
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, processes=False, threads_per_worker=1, dashboard_address=None) as cluster:
        res = run_tune(tune, tmp_path / "dask", scheduler=cluster.scheduler_address, backend="fake", plots=False)
    assert 4 <= res.finished <= 5 and res.best_trial >= 0


def test_shipped_tunes_are_valid_and_written_by_make_tunes(tmp_path):
    """Every tunes/<aircraft>/ file loads (its cases validated at the start and range ends), the
    tunings share one training set, objective, sampler and budget, and the files are what
    tools/make_tunes.py writes (so an aircraft added by it gets exactly the same setup, and a
    controller added to the registry a tune file of its own). A tune is shipped for every
    committed result; a registered controller with neither (one just added) is in no file."""
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import make_tunes
    finally:
        sys.path.remove(str(ROOT / "tools"))
    from harness.tune.evaluate import load_evaluation

    for folder in sorted(p for p in (ROOT / "tunes").iterdir() if p.is_dir() and p.name != "results"):
        tunes = {p.stem: load_tune(p) for p in sorted(folder.glob("*.yaml")) if p.stem != "heldout"}
        assert set(tunes) <= set(make_tunes.tunes(folder.name))
        assert {t.name for _, t in make_tunes.tuned(folder.name)} <= set(tunes)
        results = ROOT / "tunes" / "results" / folder.name
        assert {p.parent.name for p in results.glob("*/best.yaml")} <= set(tunes)  # none without its tune
        specs = [t.spec for t in tunes.values()]
        assert len({(s.objective.model_dump_json(), s.sampler, s.pruner, s.trials) for s in specs}) == 1
        # The same training cases for every controller: equal but for the controller mapping.
        cases = {tuple((c.label, yaml.safe_dump({k: v for k, v in c.raw.items() if k != "controller"}))
                       for c in t.cases) for t in tunes.values()}
        assert len(cases) == 1 and len(next(iter(cases))) >= 4
        for name, body in make_tunes.tunes(folder.name).items():
            if name in tunes:
                assert yaml.safe_load((folder / f"{name}.yaml").read_text()) == body
        assert yaml.safe_load((folder / "heldout.yaml").read_text()) == make_tunes.heldout(folder.name)
        ev = load_evaluation(folder / "heldout.yaml")
        assert ev.spec.aircraft == folder.name and len(ev.spec.families["turbulence"].seed_list()) >= 20


def test_only_worker_0_takes_the_enqueued_start_trial(tmp_path):
    """SQLite cannot lock the row, so two workers popping the queue together both flew the start
    trial and the second died on 'Cannot tell a COMPLETE trial' (seen with 2 workers on the
    Ultra Stick). Worker 1 must leave the WAITING start trial to worker 0."""
    import threading

    import optuna

    from harness.tune.study import open_study, optimize_worker, storage_url

    tune = tune_from_dict(_tune_dict(trials=3), root=tmp_path)
    url = storage_url(tmp_path, None)
    study, _ = open_study(tune, url, resume=False)
    errors: list[BaseException] = []

    def late() -> None:
        try:
            optimize_worker(tune, url, tune.name, 3, 1, "fake")
        except BaseException as err:  # noqa: BLE001  reported by the assertion below
            errors.append(err)

    t = threading.Thread(target=late)
    t.start()
    time.sleep(0.5)
    assert [s.state for s in study.get_trials(deepcopy=False)] == [optuna.trial.TrialState.WAITING]
    optimize_worker(tune, url, tune.name, 3, 0, "fake")
    t.join(timeout=60)
    assert not t.is_alive() and not errors
    trials = study.get_trials(deepcopy=False)
    assert all(s.state == optuna.trial.TrialState.COMPLETE for s in trials) and 3 <= len(trials) <= 4
    assert [s.params["controller.k"] for s in trials].count(0.2) == 1 and trials[0].params["controller.k"] == 0.2
