"""A trial left RUNNING before its worker was recorded: failed on resume once its process is gone.

A tune killed between Optuna's creation of a trial and the objective's first line leaves a
RUNNING trial with no worker recorded; each worker process registers itself in the study
before its first trial, so a resume tells that orphan from a live tune's new trial.
"""

from __future__ import annotations

import subprocess
import sys

import optuna

from harness.tune.storage import WORKER_ATTR, fail_dead_trials, register_worker, worker_name


def _study_with_orphan(tmp_path, worker: str):
    storage = optuna.storages.RDBStorage(f"sqlite:///{tmp_path / 'study.db'}")
    study = optuna.create_study(study_name="s", storage=storage)
    storage.set_study_system_attr(study._study_id, f"{WORKER_ATTR}:{worker}", True)
    trial = study.ask()  # RUNNING, no worker recorded: the killed window
    return study, trial


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_an_orphan_of_a_dead_registered_worker_is_failed(tmp_path):
    host = worker_name().rpartition(":")[0]
    study, trial = _study_with_orphan(tmp_path, f"{host}:{_dead_pid()}")
    assert fail_dead_trials(study) == 1
    assert study.trials[trial.number].state == optuna.trial.TrialState.FAIL


def test_an_orphan_while_a_registered_worker_lives_is_kept(tmp_path):
    study, trial = _study_with_orphan(tmp_path, worker_name())  # this process: alive
    assert fail_dead_trials(study) == 0
    assert study.trials[trial.number].state == optuna.trial.TrialState.RUNNING


def test_another_hosts_worker_leaves_the_grace_to_decide(tmp_path):
    study, trial = _study_with_orphan(tmp_path, "elsewhere.example:1")
    assert fail_dead_trials(study) == 0


def test_register_worker_records_this_process(tmp_path):
    storage = optuna.storages.RDBStorage(f"sqlite:///{tmp_path / 'study.db'}")
    study = optuna.create_study(study_name="s", storage=storage)
    register_worker(study)
    assert f"{WORKER_ATTR}:{worker_name()}" in storage.get_study_system_attrs(study._study_id)
