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


# --- cause 6: --realtime ----------------------------------------------------------------------------


@pytest.mark.parametrize("factor", ["1e-300", "1e-9", "0.009", "1001", "1e308", "nan", "inf", "\u0661"])
def test_a_realtime_factor_outside_its_range_is_refused_before_the_flight(tmp_path, capsys, factor):
    """On main 1e-300 overflowed the sleep and was recorded as a diverged flight, and 1e-9 made a
    3 s flight take 95 years; the Arabic-Indic one was read as 1."""
    from harness.cli.run import main as run_main

    with pytest.raises(SystemExit) as exc:
        run_main(["scenarios/lateral.yaml", "--out", str(tmp_path / "x"), "--realtime", factor])
    assert exc.value.code == 2
    _one_line(capsys, f"argument --realtime: expected a factor within 0.01..1000, got {factor!r}", "aapf-run")
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("factor, value", [("0.01", 0.01), ("1000", 1000.0), (" 2 ", 2.0)])
def test_the_realtime_range_holds_its_ends(factor, value):
    from harness.cli.replay import _factor

    assert _factor(factor) == value


# --- cause 7: the log's size, known before the flight ----------------------------------------------


def test_a_day_at_a_thousand_hertz_is_refused_before_anything_is_allocated(tmp_path, capsys):
    """On main 86400 s at 1000 Hz (allow_long_run) was accepted: about 50 GB of log, and the
    memory refusal never came (Linux does not refuse the allocation)."""
    from harness.cli.run import main as run_main

    (tmp_path / "day.yaml").write_text(PM)
    code = run_main([str(tmp_path / "day.yaml"), "--out", str(tmp_path / "o"), "--set", "duration_s=86400",
                     "--set", "sim_rate_hz=1000", "--set", "controller_rate_hz=1000", "--no-plots", "--quiet"])
    assert code == 2
    _one_line(capsys, "duration_s: the log of duration_s x controller_rate_hz (1000 Hz) = 86400001 rows x 38+ "
              "values is 24.5 GiB, over the bound of 4 GiB (docs/limits.md)", "aapf-run")
    assert not (tmp_path / "o").exists()


def test_the_log_bound_counts_the_columns_the_loop_logs():
    from harness.backends import STATE_FIELDS
    from harness.config import checks, scenario_from_dict
    from harness.sim.log_table import LOOP_FIELDS

    assert checks.LOG_COLUMNS == len(STATE_FIELDS) + len(LOOP_FIELDS)
    rows = checks.MAX_LOG_BYTES // (checks.LOG_COLUMNS * 8)  # the most a single aircraft may log
    base = {"name": "x", "allow_long_run": True, "backend": {"type": "point_mass"}, "sim_rate_hz": 200,
            "controller_rate_hz": 200}
    scenario_from_dict({**base, "duration_s": (rows - 2) / 200})  # just inside
    with pytest.raises(ValueError, match="over the bound of 4 GiB"):
        scenario_from_dict({**base, "duration_s": (rows + 1) / 200})


# --- cause 11: the notebook finds the project from its package --------------------------------------


def test_the_notebook_finds_the_project_from_any_working_directory(tmp_path):
    import json

    nb = json.loads((ROOT / "examples" / "quickstart.ipynb").read_text(encoding="utf-8"))
    first = "".join(next(c["source"] for c in nb["cells"] if c["cell_type"] == "code"
                         and any("ROOT =" in line for line in c["source"])))
    code = "\n".join(line for line in first.splitlines() if not line.startswith("%"))
    code += "\nassert (ROOT / 'scenarios' / 'tuned_lateral.yaml').is_file(), ROOT\n"
    env = {k: v for k, v in _env().items() if k != "AAPF_ROOT"}
    done = subprocess.run([PY, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr


# --- cause 12: values without a bound ---------------------------------------------------------------


@pytest.mark.parametrize("change, needle", [
    ({"navigation": {"latency_s": 3}}, "navigation.latency_s: no fix would arrive during the flight (duration_s 3)"),
    ({"navigation": {"latency_s": 10}}, "navigation.latency_s: no fix would arrive"),
    ({"controller": {"type": "aapf_pid", "wind_filter_s": 1e308}}, "controller.wind_filter_s"),
    ({"controller": {"type": "aapf_pid", "flight_path_filter_s": 3601}}, "controller.flight_path_filter_s"),
    ({"controller": {"type": "linear_pid", "wind_filter_s": 1e308}}, "controller.wind_filter_s"),
])
def test_the_remaining_values_have_their_bound(change, needle):
    """On main these were accepted: a latency longer than the flight (the datalink refuses the
    same) and a wind filter whose estimate never moves."""
    from harness.config import ScenarioError, scenario_from_dict

    base = {"name": "x", "duration_s": 3, "backend": {"type": "point_mass"}, "metrics": {"window_start_s": 0}}
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict({**base, **change})
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_a_filter_of_an_hour_and_a_latency_inside_the_flight_are_kept():
    from harness.config import scenario_from_dict

    base = {"name": "x", "duration_s": 3, "backend": {"type": "point_mass"}, "metrics": {"window_start_s": 0}}
    s = scenario_from_dict({**base, "navigation": {"latency_s": 2.9},
                            "controller": {"type": "aapf_pid", "wind_filter_s": 3600}})
    assert s.navigation.latency_s == 2.9 and s.controller.wind_filter_s == 3600


def test_a_models_long_description_is_cut_to_one_line(tmp_path):
    from harness.airframes.adopt import DESCRIPTION_CHARS, _header

    model = tmp_path / "m.xml"
    model.write_text("<fdm_config><fileheader><description>" + "word " * 400_000
                     + "</description></fileheader></fdm_config>")
    desc, _ = _header(model)
    assert len(desc) == DESCRIPTION_CHARS and desc.endswith("...")
