"""Hostile input, round three, beyond ``aapf-aircraft`` (tests/test_hostile_aircraft.py): two
tunes on one storage, ``--realtime``, a scenario's log size, ``aapf-export`` on corrupt runs,
``--flightgear`` targets, the notebook's project, and the bounds of docs/limits.md."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

PY = sys.executable
ROOT = Path(__file__).resolve().parent.parent
PM = "name: pm\nduration_s: 3\nallow_long_run: true\nmetrics: {window_start_s: 0}\nbackend: {type: point_mass}\n"
TUNE = """\
name: tn
controller: {type: symmetric_apf}
space: {controller.k: {min: 0.2, max: 2.0, scale: log}}
training:
  base: pm.yaml
  set: {duration_s: 80000, allow_long_run: true, metrics.window_start_s: 0, expect: {}}
  cases: [{label: a}]
sampler: {type: random, seed: 3}
pruner: {type: none}
trials: 2
"""


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _one_line(capsys, needle: str, prog: str) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"{prog}: "), err
    assert "Traceback" not in err and needle in err, err
    return err.strip()


# --- cause 5: two aapf-tune on one storage ---------------------------------------------------------


def _worker_recorded(db: Path) -> bool:
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
            return con.execute("SELECT count(*) FROM trial_system_attributes a JOIN trials t ON t.trial_id = "
                               "a.trial_id WHERE a.key = 'aapf_worker' AND t.state = 'RUNNING'").fetchone()[0] > 0
    except sqlite3.Error:
        return False


def test_resume_fails_a_running_trial_only_once_its_process_is_gone(tmp_path):
    """On main `--resume` marked FAIL every RUNNING trial, also the one another live tune on the
    same --storage was flying (which then crashed with "Cannot tell a FAIL trial"). Now the
    live one stays RUNNING; once its process is killed (-9) the next resume fails it."""
    import optuna

    from harness.tune.spec import load_tune
    from harness.tune.study import open_study

    (tmp_path / "pm.yaml").write_text(PM)
    path = tmp_path / "tn.yaml"
    path.write_text(TUNE)
    db = tmp_path / "shared.db"
    url = f"sqlite:///{db}"
    proc = subprocess.Popen([PY, "-m", "harness.cli.tune", str(path), "--backend", "fake", "--out",
                             str(tmp_path / "a"), "--storage", url, "--quiet"], stderr=subprocess.PIPE, text=True,
                            env=_env())
    try:
        deadline = time.monotonic() + 90
        while not _worker_recorded(db):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "timed out"
            time.sleep(0.05)
        study, _ = open_study(load_tune(path), url, resume=True)  # a second tune on the storage
        states = [t.state for t in study.get_trials(deepcopy=False)]
        assert states == [optuna.trial.TrialState.RUNNING], states
        assert proc.poll() is None
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.communicate()
    study, _ = open_study(load_tune(path), url, resume=True)
    assert [t.state for t in study.get_trials(deepcopy=False)] == [optuna.trial.TrialState.FAIL]


def test_a_race_to_create_the_tables_is_retried(tmp_path, monkeypatch):
    """Two first runs on a new storage: the loser of the table creation got SQLite's raw
    "UNIQUE constraint failed ... [SQL: ...]" as "cannot open"; it now tries again."""
    import optuna
    import sqlalchemy.exc

    from harness.tune.study import make_storage

    real, calls = optuna.storages.RDBStorage, []

    def lose_once(*args, **kwargs):
        calls.append(1)
        if len(calls) == 1:
            lost = sqlite3.IntegrityError("UNIQUE constraint failed: version_info.version_info_id")
            raise sqlalchemy.exc.IntegrityError("INSERT INTO version_info ...", {}, lost)
        return real(*args, **kwargs)

    monkeypatch.setattr(optuna.storages, "RDBStorage", lose_once)
    assert make_storage(f"sqlite:///{tmp_path / 's.db'}") is not None and len(calls) == 2


def test_a_storage_that_stays_broken_is_one_line_without_the_sql(tmp_path, monkeypatch):
    import optuna
    import sqlalchemy.exc

    from harness.tune.spec import TuneError
    from harness.tune.study import make_storage

    def always(*args, **kwargs):
        raise sqlalchemy.exc.IntegrityError("INSERT INTO studies ...", {},
                                            sqlite3.IntegrityError("UNIQUE constraint failed: studies.study_name"))

    monkeypatch.setattr(optuna.storages, "RDBStorage", always)
    with pytest.raises(TuneError) as err:
        make_storage(f"sqlite:///{tmp_path / 's.db'}")
    text = str(err.value)
    assert text.startswith("--storage: cannot open") and "UNIQUE constraint failed: studies.study_name" in text
    assert "[SQL" not in text and "\n" not in text


def test_first_runs_racing_on_a_new_storage_all_open_it(tmp_path):
    """The real race: three processes create one new SQLite storage at the same moment."""
    url = f"sqlite:///{tmp_path / 'new.db'}"
    code = ("import sys, time; from harness.tune.study import make_storage; t = float(sys.argv[1]);\n"
            "time.sleep(max(0.0, t - time.time())); make_storage(sys.argv[2])")
    start = time.time() + 4.0
    procs = [subprocess.Popen([PY, "-c", code, str(start), url], stderr=subprocess.PIPE, text=True, env=_env())
             for _ in range(3)]
    results = [(p.wait(timeout=60), p.stderr.read()) for p in procs]
    assert all(rc == 0 for rc, _ in results), results
