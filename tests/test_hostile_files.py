"""Hostile files and faults: every command against hostile paths, concurrent runs, signals,
a closed stdout and a full disk. Each test is one cause; each says what the tool answers.

Runs fly the point mass (a few seconds of flight, well under a second of work) wherever the
behaviour does not depend on the flight model.
"""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from harness.cli.run import main as run_main

PY = sys.executable
ROOT = Path(__file__).resolve().parent.parent
PM = "name: pm\nduration_s: 3\nallow_long_run: true\nmetrics: {window_start_s: 0}\nbackend: {type: point_mass}\n"
LONG_PM = "name: pm\nduration_s: 80000\nallow_long_run: true\nbackend: {type: point_mass}\n"


@pytest.fixture
def pm_yaml(tmp_path):
    p = tmp_path / "pm.yaml"
    p.write_text(PM)
    return p


def _one_line(capsys, needle: str, prog: str = "aapf-run") -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"{prog}: "), err
    assert "Traceback" not in err and needle in err, err
    return err.strip()


def _no_temporaries(folder: Path) -> None:
    left = [p.name for p in folder.rglob(".*") if ".partial-" in p.name or ".tmp-" in p.name or p.suffix == ".lock"]
    assert not left, left


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT)}


# --- names that become paths ---------------------------------------------------------------------


@pytest.mark.parametrize("name, needle", [
    ("../../precious", "name: must be one file name, without /, got '../../precious'"),
    ("", "name: must not be empty"),
    ("..", "name: must be a file name, not '.' or '..'"),
    (".hidden", "name: must not start with '.'"),
    ("a\\\\b", "without \\"),
    ("tab\\there", "without \\t"),
])
def test_a_scenario_name_is_one_path_component(tmp_path, capsys, monkeypatch, name, needle):
    precious = tmp_path / "precious"
    precious.mkdir()
    (precious / "keep.txt").write_text("mine")
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    monkeypatch.chdir(work)
    (work / "e.yaml").write_text(f'name: "{name}"\nduration_s: 3\nbackend: {{type: point_mass}}\n')
    assert run_main(["e.yaml", "--force", "--no-plots", "--quiet"]) == 2
    _one_line(capsys, needle)
    assert (precious / "keep.txt").read_text() == "mine" and not (work / "runs").exists()


def test_a_name_set_on_the_command_line_is_checked_too(pm_yaml, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run_main([str(pm_yaml), "--set", "name=../x", "--no-plots", "--quiet"]) == 2
    _one_line(capsys, "name: must be one file name, without /, got '../x'")


def test_sweep_and_tune_names_are_one_path_component(tmp_path):
    from harness.sweep import SweepError, sweep_from_dict
    from harness.tune.spec import TuneError, tune_from_dict

    (tmp_path / "b.yaml").write_text(PM)
    with pytest.raises(SweepError, match=r"^name: must be one file name, without /, got '\.\./\.\./s'$"):
        sweep_from_dict({"name": "../../s", "base": "b.yaml", "grid": {"seed": [0]}}, root=tmp_path)
    tune = {"name": "../t", "space": {"controller.gamma": {"min": 0.5, "max": 2}},
            "training": {"base": "b.yaml", "cases": [{"label": "a"}]}}
    with pytest.raises(TuneError, match=r"^name: must be one file name, without /, got '\.\./t'$"):
        tune_from_dict(tune, root=tmp_path)


# --- --force replaces only what the tool wrote ---------------------------------------------------


def test_force_refuses_a_folder_holding_a_file_the_tool_did_not_write(pm_yaml, tmp_path, capsys):
    out = tmp_path / "o"
    assert run_main([str(pm_yaml), "--out", str(out), "--quiet", "--no-plots"]) == 0
    (out / "mine.txt").write_text("a file of the user's")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert run_main([str(pm_yaml), "--out", str(out), "--quiet", "--no-plots", "--force"]) == 2
    _one_line(capsys, "--force replaces only a folder aapf-run wrote, and")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before


def test_force_refuses_a_folder_the_tool_did_not_make(pm_yaml, tmp_path, capsys):
    precious = tmp_path / "precious"
    precious.mkdir()
    (precious / "thesis.tex").write_text("years of work")
    assert run_main([str(pm_yaml), "--out", str(precious), "--quiet", "--no-plots", "--force"]) == 2
    _one_line(capsys, "holds 'summary.json (missing)'")
    assert (precious / "thesis.tex").read_text() == "years of work"


def test_force_never_follows_a_link(pm_yaml, tmp_path, capsys):
    target = tmp_path / "target"
    assert run_main([str(pm_yaml), "--out", str(target), "--quiet", "--no-plots"]) == 0  # a run folder, even
    link = tmp_path / "link"
    link.symlink_to(target)
    before = sorted(p.name for p in target.iterdir())
    assert run_main([str(pm_yaml), "--out", str(link), "--quiet", "--no-plots", "--force"]) == 2
    _one_line(capsys, "is a link; a run folder is never written through one")
    assert link.is_symlink() and sorted(p.name for p in target.iterdir()) == before


# --- the output folder is claimed at the start ---------------------------------------------------


def test_a_second_run_into_the_same_folder_is_refused_while_the_first_flies(pm_yaml, tmp_path, capsys, monkeypatch):
    from harness import api

    out = tmp_path / "o"
    real_run = api.run
    second: list[int] = []

    def run_with_a_rival(*args, **kwargs):  # the second command starts while the first flies
        second.append(run_main([str(pm_yaml), "--out", str(out), "--quiet", "--no-plots", "--force"]))
        return real_run(*args, **kwargs)

    monkeypatch.setattr(api, "run", run_with_a_rival)
    assert run_main([str(pm_yaml), "--out", str(out), "--quiet", "--no-plots"]) == 0
    assert second == [2]
    _one_line(capsys, f"--out: another aapf-run is writing {str(out)!r} (pid {os.getpid()})")
    assert json.loads((out / "summary.json").read_text())["status"] == "ok"
    _no_temporaries(tmp_path)


def test_stale_partial_folders_of_dead_processes_are_removed(pm_yaml, tmp_path):
    dead = subprocess.run([PY, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    pid = int(dead.stdout)
    stale = tmp_path / f".o.partial-{pid}"
    stale.mkdir()
    (stale / "timeseries.csv").write_text("time_s\n0")  # what a kill -9 mid-run leaves
    alive = tmp_path / f".o.partial-{os.getppid()}"  # a live process's: not touched
    alive.mkdir()
    assert run_main([str(pm_yaml), "--out", str(tmp_path / "o"), "--quiet", "--no-plots"]) == 0
    assert not stale.exists() and alive.exists()


# --- signals, pipes ----------------------------------------------------------------------------------


def _wait_for(predicate, timeout_s: float, proc) -> None:
    deadline = time.monotonic() + timeout_s
    while not predicate():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def test_sigterm_mid_flight_is_one_line_exit_143_and_no_folder(tmp_path):
    (tmp_path / "long.yaml").write_text(LONG_PM)
    out = tmp_path / "o"
    proc = subprocess.Popen([PY, "-m", "harness.cli.run", str(tmp_path / "long.yaml"), "--out", str(out),
                             "--no-plots", "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=_env())
    _wait_for(lambda: any(".partial-" in p.name for p in tmp_path.iterdir()), 60, proc)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    assert stderr.splitlines() == ["aapf-run: interrupted; nothing half-written was left behind"]
    assert not out.exists()
    _no_temporaries(tmp_path)


def test_a_reader_that_goes_away_is_a_quiet_exit(pm_yaml, tmp_path):
    proc = subprocess.Popen([PY, "-m", "harness.cli.run", str(pm_yaml), "--out", str(tmp_path / "o"), "--no-plots"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=_env())
    proc.stdout.close()  # `| head -0`: the reader is gone before the table is printed
    stderr = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 141, stderr
    assert stderr == ""
    assert json.loads((tmp_path / "o" / "summary.json").read_text())["status"] == "ok"  # the run itself is whole


def test_a_closed_stdout_is_not_reused_for_a_file(pm_yaml, tmp_path):
    proc = subprocess.run([PY, "-m", "harness.cli.run", str(pm_yaml), "--out", str(tmp_path / "o"), "--no-plots"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=_env(),
                          preexec_fn=lambda: os.close(1))
    assert proc.returncode == 0 and proc.stderr == ""
    assert (tmp_path / "o" / "timeseries.csv").read_text().startswith("time_s,")


# --- aapf-sweep's --out ------------------------------------------------------------------------------


def _sweep(tmp_path: Path, seeds: int = 2, duration_s: float = 3) -> Path:
    (tmp_path / "pm.yaml").write_text(PM.replace("duration_s: 3", f"duration_s: {duration_s}"))
    p = tmp_path / "sw.yaml"
    p.write_text(f"name: sw\nbase: pm.yaml\ngrid: {{seed: {list(range(seeds))}}}\n")
    return p


def _enospc(*args, **kwargs):
    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))


def test_sweep_never_removes_an_out_it_did_not_create(tmp_path, capsys, monkeypatch):
    from harness.cli.sweep import main as sweep_main
    from harness.sweep import store

    out = tmp_path / "mine.csv"
    out.write_bytes(b"")  # the user's (empty) file
    monkeypatch.setattr(store.CsvAppender, "append", _enospc)  # the disk fills at the first row
    assert sweep_main([str(_sweep(tmp_path)), "--out", str(out), "--backend", "fake", "--workers", "0",
                       "--quiet"]) == 3
    _one_line(capsys, f"--out: cannot write {str(out)!r} (No space left on device); 2 of 2 runs have no row",
              "aapf-sweep")
    assert out.exists() and out.read_bytes() == b""


def test_sweep_force_replaces_only_a_csv_it_wrote(tmp_path, capsys):
    from harness.cli.sweep import main as sweep_main

    out = tmp_path / "thesis.csv"
    out.write_text("chapter,pages\n1,30\n")
    assert sweep_main([str(_sweep(tmp_path)), "--out", str(out), "--backend", "fake", "--workers", "0", "--quiet",
                       "--force"]) == 2
    _one_line(capsys, "is not a CSV aapf-sweep wrote; --force replaces only such a file", "aapf-sweep")
    assert out.read_text() == "chapter,pages\n1,30\n"


def test_sweep_force_keeps_the_old_csv_until_its_first_row(tmp_path, monkeypatch):
    from harness.sweep import run_sweep, worker

    sw = _sweep(tmp_path)
    out = tmp_path / "r.csv"
    run_sweep(sw, out, workers=0, backend="fake")
    before = out.read_bytes()

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("harness.sweep.executors.run_one", interrupt)
    res = run_sweep(sw, out, workers=0, backend="fake", force=True)
    assert res.interrupted and out.read_bytes() == before
    monkeypatch.setattr("harness.sweep.executors.run_one", worker.run_one)


def test_sweep_refuses_a_fifo_or_device_as_out(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    proc = subprocess.run([PY, "-m", "harness.cli.sweep", str(_sweep(tmp_path)), "--out", str(fifo), "--backend",
                           "fake", "--workers", "0", "--quiet"], capture_output=True, text=True, env=_env(), timeout=60)
    assert proc.returncode == 2
    assert proc.stderr == (f"aapf-sweep: error: --out: {str(fifo)!r} is not a regular file (a device?); "
                           "it is not written\n")
    assert fifo.exists()


def test_a_sweep_finished_between_the_check_and_the_lock_is_not_truncated(tmp_path, capsys, monkeypatch):
    from harness.cli.sweep import main as sweep_main
    from harness.sweep import run as sweep_run

    sw = _sweep(tmp_path)
    out = tmp_path / "r.csv"
    real = sweep_run.check_csv_out
    calls = []

    def then_a_rival_finishes(path, resume, force):
        answer = real(path, resume, force)
        calls.append(path)
        if len(calls) == 1:  # another aapf-sweep writes the whole CSV now
            monkeypatch.setattr(sweep_run, "check_csv_out", real)
            assert sweep_run.run_sweep(sw, out, workers=0, backend="fake").complete
            monkeypatch.setattr(sweep_run, "check_csv_out", then_a_rival_finishes)
        return answer

    monkeypatch.setattr(sweep_run, "check_csv_out", then_a_rival_finishes)
    assert sweep_main([str(sw), "--out", str(out), "--backend", "fake", "--workers", "0", "--quiet"]) == 2
    _one_line(capsys, "exists; use --resume to finish it or --force to overwrite it", "aapf-sweep")
    assert out.read_text().count("\n") == 3  # the rival's header and two rows


def test_kept_time_series_on_a_full_disk_are_one_line_and_whole_files(tmp_path, capsys, monkeypatch):
    from harness.cli.sweep import main as sweep_main
    from harness.outputs import files

    real = files.write_timeseries_file
    calls = []

    def half_then_full(df, path, *args, **kwargs):
        calls.append(path)
        if len(calls) == 2:
            Path(path).write_text("time_s,err")  # what a full disk leaves
            _enospc()
        return real(df, path, *args, **kwargs)

    monkeypatch.setattr(files, "write_timeseries_file", half_then_full)
    ts, out = tmp_path / "ts", tmp_path / "r.csv"
    assert sweep_main([str(_sweep(tmp_path)), "--out", str(out), "--backend", "fake", "--workers", "0",
                       "--keep-timeseries", str(ts), "--quiet"]) == 3
    _one_line(capsys, "--keep-timeseries: cannot write", "aapf-sweep")
    assert len(list(ts.iterdir())) == 1 and out.read_text().count("\n") == 2  # header + the whole run
    _no_temporaries(tmp_path)


def _children(pid: int) -> set[int]:
    kids: set[int] = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        kids |= {int(k) for k in (task / "children").read_text().split()}
    return kids


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="reads /proc (Linux)")
def test_the_workers_of_a_killed_sweep_die_with_it(tmp_path):
    sw = _sweep(tmp_path, seeds=4, duration_s=80000)
    proc = subprocess.Popen([PY, "-m", "harness.cli.sweep", str(sw), "--out", str(tmp_path / "r.csv"), "--backend",
                             "fake", "--workers", "2", "--quiet"], stderr=subprocess.PIPE, env=_env())

    def workers() -> set[int]:
        return {k for k in _children(proc.pid)
                if b"spawn_main" in Path(f"/proc/{k}/cmdline").read_bytes() and
                b"resource_tracker" not in Path(f"/proc/{k}/cmdline").read_bytes()}

    _wait_for(lambda: len(workers()) == 2, 60, proc)
    pids = workers()
    time.sleep(1.0)  # the runs are under way (or the workers still starting: they check their parent then)
    proc.kill()
    proc.wait(timeout=10)

    def running(p: int) -> bool:  # a zombie has died (its new parent may not reap it at once)
        try:
            return Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
        except (FileNotFoundError, ProcessLookupError, IndexError):
            return False

    deadline = time.monotonic() + 60
    while any(running(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    alive = [p for p in pids if running(p)]
    for p in alive:
        os.kill(p, signal.SIGKILL)  # do not leave them behind whatever the result
    assert not alive, "workers outlived the killed sweep"


# --- aapf-tune ---------------------------------------------------------------------------------------

TUNE = """\
name: tn
controller: {type: symmetric_apf}
space: {controller.k: {min: 0.2, max: 2.0, scale: log}}
training:
  base: pm.yaml
  set: {duration_s: DURATION, allow_long_run: true, metrics.window_start_s: 0, expect: {}}
  cases: [{label: a}]
sampler: {type: random, seed: 3}
pruner: {type: none}
trials: 2
"""


def _tune(tmp_path: Path, duration_s: float = 3) -> Path:
    (tmp_path / "pm.yaml").write_text(PM)
    p = tmp_path / "tn.yaml"
    p.write_text(TUNE.replace("DURATION", str(duration_s)))
    return p


def test_a_bad_scheduler_fails_at_once_and_leaves_nothing(tmp_path, capsys):
    from harness.cli.tune import main as tune_main

    out = tmp_path / "t"
    assert tune_main([str(_tune(tmp_path)), "--backend", "fake", "--scheduler", "nowhere", "--out", str(out),
                      "--quiet"]) == 2
    _one_line(capsys, "--scheduler: not a scheduler address (expected tcp://HOST:PORT", "aapf-tune")
    assert not out.exists()  # no study.db, so nothing that blocks the rerun


def test_a_bad_storage_is_one_line_without_its_password(tmp_path, capsys):
    from harness.cli.tune import main as tune_main

    out = tmp_path / "t"
    url = "postgresql+nodriver://bob:s3cret-pw@localhost:1/db"
    assert tune_main([str(_tune(tmp_path)), "--backend", "fake", "--storage", url, "--out", str(out), "--quiet"]) == 2
    err = _one_line(capsys, "--storage: cannot open 'postgresql+nodriver://bob:***@localhost:1/db'", "aapf-tune")
    assert "s3cret" not in err
    assert not out.exists()


def test_mask_password_hides_every_copy_of_it():
    from harness.tune.study import mask_password

    url = "mysql://u:p%40ss@db:3306/x"
    assert mask_password(f"cannot open {url!r}: driver said p%40ss denied", url) == \
        "cannot open 'mysql://u:***@db:3306/x': driver said *** denied"
    assert mask_password("sqlite:////tmp/study.db") == "sqlite:////tmp/study.db"


def test_a_study_that_never_ran_a_trial_does_not_block_the_rerun(tmp_path, capsys, monkeypatch):
    from harness.cli.tune import main as tune_main
    from harness.tune import study

    def interrupted(*args, **kwargs):  # Ctrl-C between the study's creation and its first trial
        raise KeyboardInterrupt

    monkeypatch.setattr(study, "optimize_worker", interrupted)
    args = [str(_tune(tmp_path)), "--backend", "fake", "--out", str(tmp_path / "t"), "--quiet"]
    assert tune_main(args) == 130
    monkeypatch.undo()
    capsys.readouterr()
    assert tune_main(args) == 0
    assert (tmp_path / "t" / "best.yaml").read_text().startswith("# Written by aapf-tune")


def test_tune_outputs_on_a_full_disk_are_one_line_and_whole(tmp_path, capsys, monkeypatch):
    import pandas as pd

    from harness.cli.tune import main as tune_main

    t = _tune(tmp_path)
    out = tmp_path / "t"
    assert tune_main([str(t), "--backend", "fake", "--out", str(out), "--quiet"]) == 0
    before = (out / "trials.csv").read_bytes()

    def half_then_full(self, path, *args, **kwargs):
        Path(path).write_text("number,va")  # what a full disk leaves
        _enospc()

    monkeypatch.setattr(pd.DataFrame, "to_csv", half_then_full)
    assert tune_main([str(t), "--backend", "fake", "--out", str(out), "--quiet", "--resume", "--trials", "3"]) == 2
    _one_line(capsys, "(No space left on device)", "aapf-tune")
    assert (out / "trials.csv").read_bytes() == before
    assert (out / "best.yaml").read_text().startswith("# Written by aapf-tune")
    _no_temporaries(tmp_path)


def test_a_foreign_file_in_the_tune_folder_is_never_replaced(tmp_path, capsys):
    from harness.cli.tune import main as tune_main

    out = tmp_path / "t"
    out.mkdir()
    (out / "trials.csv").write_text("my own trials\n")
    assert tune_main([str(_tune(tmp_path)), "--backend", "fake", "--out", str(out), "--quiet"]) == 2
    _one_line(capsys, "trials.csv' was not written by aapf-tune; it is not replaced", "aapf-tune")
    assert (out / "trials.csv").read_text() == "my own trials\n" and sorted(os.listdir(out)) == ["trials.csv"]


@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigterm_marks_the_trial_in_flight_failed(tmp_path, workers):
    import optuna

    out = tmp_path / "t"
    proc = subprocess.Popen([PY, "-m", "harness.cli.tune", str(_tune(tmp_path, duration_s=80000)), "--backend", "fake",
                             "--out", str(out), "--quiet", "--workers", workers], stderr=subprocess.PIPE, text=True,
                            env=_env())

    def running() -> bool:  # read-only: a reader that opened the study would race its creation
        import sqlite3

        try:
            with sqlite3.connect(f"file:{out / 'study.db'}?mode=ro", uri=True) as db:
                return db.execute("SELECT count(*) FROM trials WHERE state = 'RUNNING'").fetchone()[0] > 0
        except sqlite3.Error:
            return False

    _wait_for(running, 90, proc)
    proc.send_signal(signal.SIGTERM)
    err = proc.communicate(timeout=180)[1]  # a loaded machine: the outcome is asserted, not the time
    assert proc.returncode == 143, err
    assert "Traceback" not in err and err.strip().splitlines()[-1].startswith("aapf-tune: ")
    s = optuna.load_study(study_name="tn", storage=f"sqlite:///{out / 'study.db'}")
    states = {t.state for t in s.get_trials(deepcopy=False)}
    assert optuna.trial.TrialState.RUNNING not in states and optuna.trial.TrialState.FAIL in states


# --- aapf-plot ---------------------------------------------------------------------------------------


@pytest.fixture
def swept(tmp_path):
    from harness.sweep import run_sweep

    out, ts = tmp_path / "r.csv", tmp_path / "ts"
    assert run_sweep(_sweep(tmp_path), out, workers=0, backend="fake", keep_timeseries=ts).complete
    return out, ts


def test_aapf_plot_refuses_to_overwrite_figures_without_force(swept, tmp_path, capsys):
    from harness.cli.plot import main as plot_main

    csv, _ = swept
    figs = tmp_path / "figs"
    assert plot_main([str(csv), "--out", str(figs)]) == 0
    chart = figs / "r_rms_error_y_m.png"
    before = chart.read_bytes()
    capsys.readouterr()
    assert plot_main([str(csv), "--out", str(figs)]) == 2
    _one_line(capsys, f"--out: {str(chart)!r} exists; use --force to replace it", "aapf-plot")
    assert plot_main([str(csv), "--out", str(figs), "--force"]) == 0 and chart.read_bytes() == before
    chart.write_text("my notes")  # not a figure: never replaced, even with --force
    capsys.readouterr()
    assert plot_main([str(csv), "--out", str(figs), "--force"]) == 2
    _one_line(capsys, "was not written by aapf-plot (a figure); it is not replaced", "aapf-plot")
    assert chart.read_text() == "my notes"


def test_ctrl_c_in_aapf_plot_is_one_line_and_leaves_no_half_figure(swept, tmp_path, capsys, monkeypatch):
    import matplotlib.figure

    from harness.cli.plot import main as plot_main

    def half_then_interrupt(self, fname, *args, **kwargs):
        Path(fname).write_bytes(b"\x89PNG half")
        raise KeyboardInterrupt

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", half_then_interrupt)
    csv, _ = swept
    assert plot_main([str(csv), "--out", str(tmp_path / "figs")]) == 130
    assert capsys.readouterr().err == "aapf-plot: interrupted; nothing half-written was left behind\n"
    assert list((tmp_path / "figs").iterdir()) == []


def test_a_full_disk_while_plotting_is_one_line_and_keeps_the_old_figure(swept, tmp_path, capsys, monkeypatch):
    import matplotlib.figure

    from harness.cli.plot import main as plot_main

    csv, _ = swept
    figs = tmp_path / "figs"
    assert plot_main([str(csv), "--out", str(figs)]) == 0
    before = (figs / "r_rms_error_y_m.png").read_bytes()

    def half_then_full(self, fname, *args, **kwargs):
        Path(fname).write_bytes(b"\x89PNG half")
        _enospc()

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", half_then_full)
    capsys.readouterr()
    assert plot_main([str(csv), "--out", str(figs), "--force"]) == 2
    _one_line(capsys, "r_rms_error_y_m.png' (No space left on device)", "aapf-plot")
    assert (figs / "r_rms_error_y_m.png").read_bytes() == before
    _no_temporaries(tmp_path)


@pytest.mark.parametrize("garbage", [b"\x00\xff\xfe PAR1 \x00\x00\x01", b"run_id,label,status\n\"unclosed,x\n"])
def test_a_corrupt_results_csv_is_one_line(tmp_path, capsys, garbage):
    from harness.cli.plot import main as plot_main

    bad = tmp_path / "bad.csv"
    bad.write_bytes(garbage)
    assert plot_main([str(bad), "--out", str(tmp_path / "figs")]) == 2
    _one_line(capsys, f"aapf-plot: error: {bad}: ", "aapf-plot")


@pytest.mark.parametrize("suffix, garbage", [(".parquet", b"PAR1 not really a parquet file PAR1"),
                                             (".csv", b"\xff\xfe\x00garbage\x00\n\x01")])
def test_a_corrupt_kept_time_series_is_one_line(swept, tmp_path, capsys, suffix, garbage):
    from harness.cli.plot import main as plot_main

    csv, ts = swept
    for f in ts.iterdir():
        f.unlink()
        f.with_suffix(suffix).write_bytes(garbage)
    assert plot_main([str(csv), "--timeseries", str(ts), "--out", str(tmp_path / "figs")]) == 2
    _one_line(capsys, "not a time series (", "aapf-plot")


def test_a_non_utf8_out_with_plots_works(swept, tmp_path):
    csv, _ = swept
    figs = bytes(tmp_path) + b"/figs-\xff"
    proc = subprocess.run([os.fsencode(PY), b"-m", b"harness.cli.plot", bytes(csv), b"--out", figs],
                          capture_output=True, env=_env(), timeout=300)
    assert proc.returncode == 0, proc.stderr.decode(errors="replace")
    assert proc.stdout == figs + b"/r_rms_error_y_m.png\n"  # the path as it is on disk
    assert (Path(os.fsdecode(figs)) / "r_rms_error_y_m.png").read_bytes().startswith(b"\x89PNG")


def test_a_non_utf8_out_of_aapf_run_with_plots_works(pm_yaml, tmp_path):
    out = bytes(tmp_path) + b"/run-\xfe"
    proc = subprocess.run([os.fsencode(PY), b"-m", b"harness.cli.run", bytes(pm_yaml), b"--out", out],
                          capture_output=True, env=_env(), timeout=300)
    assert proc.returncode == 0, proc.stderr.decode(errors="replace")
    assert b"wrote " + out + b"/" in proc.stdout and b"Traceback" not in proc.stderr
    assert sorted(os.listdir(out)) == [b"errors.png", b"summary.json", b"timeseries.csv", b"track.png"] or \
        sorted(os.listdir(out)) == [b"errors.png", b"field.png", b"summary.json", b"timeseries.csv", b"track.png"]


def test_aapf_export_force_replaces_only_a_recording(pm_yaml, tmp_path, capsys):
    from harness.cli.export import main as export_main

    run = tmp_path / "o"
    assert run_main([str(pm_yaml), "--out", str(run), "--quiet", "--no-plots"]) == 0
    notes = tmp_path / "notes.acmi"
    notes.write_text("my notes, not a recording")
    assert export_main([str(run), "--acmi", str(notes), "--force"]) == 2
    _one_line(capsys, "was not written by aapf-export (a recording); it is not replaced", "aapf-export")
    assert notes.read_text() == "my notes, not a recording"
    assert export_main([str(run), "--acmi", str(tmp_path / "f.acmi")]) == 0
    assert export_main([str(run), "--acmi", str(tmp_path / "f.acmi"), "--force"]) == 0


# --- aapf-report -------------------------------------------------------------------------------------


def _fake_build(figure_bytes: bytes = b"new figure"):
    def build(out, workers, progress=False):  # what harness.report.paper.build.build writes, without flying
        out.mkdir(parents=True, exist_ok=True)
        (out / "fig9_printed.png").write_bytes(figure_bytes)
        (out / "README.md").write_text("# Reproduction report: a test\n")
        return out / "README.md"
    return build


def test_aapf_report_never_overwrites_a_readme_it_did_not_write(tmp_path, capsys, monkeypatch):
    from harness.cli.report import main as report_main
    from harness.report.paper import build

    called = []
    monkeypatch.setattr(build, "build", lambda *a, **k: called.append(1))
    out = tmp_path / "r"
    out.mkdir()
    (out / "README.md").write_text("# My project\n")
    assert report_main(["--out", str(out), "--quiet"]) == 2
    _one_line(capsys, "README.md' was not written by aapf-report; it is not replaced", "aapf-report")
    assert (out / "README.md").read_text() == "# My project\n" and not called  # refused before flying


def test_aapf_report_replaces_its_own_files_and_keeps_the_others(tmp_path, capsys, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from harness.cli.report import main as report_main
    from harness.report.paper import build

    out = tmp_path / "r"
    out.mkdir()
    fig = plt.figure()
    fig.savefig(out / "fig9_printed.png")  # an earlier report's figure
    plt.close(fig)
    (out / "README.md").write_text("# Reproduction report: the old one\n")
    (out / "plant.md").write_text("another page")
    monkeypatch.setattr(build, "build", _fake_build(b"\x89PNG\r\n\x1a\nnew"))
    assert report_main(["--out", str(out), "--quiet"]) == 0
    assert (out / "README.md").read_text() == "# Reproduction report: a test\n"
    assert (out / "plant.md").read_text() == "another page"
    assert (out / "fig9_printed.png").read_bytes() == b"\x89PNG\r\n\x1a\nnew"
    (out / "fig9_printed.png").write_text("a user's picture")  # not matplotlib's: refused, nothing moved
    (out / "README.md").write_text("# Reproduction report: kept\n")
    assert report_main(["--out", str(out), "--quiet"]) == 2
    assert (out / "README.md").read_text() == "# Reproduction report: kept\n"
    _no_temporaries(tmp_path)


def test_sigterm_while_the_report_builds_leaves_the_old_report_whole(tmp_path, capsys, monkeypatch):
    from harness.cli.common import Terminated
    from harness.cli.report import main as report_main
    from harness.report.paper import build

    out = tmp_path / "r"
    out.mkdir()
    (out / "README.md").write_text("# Reproduction report: the old one\n")

    def half_then_terminated(stage, workers, progress=False):
        stage.mkdir(parents=True, exist_ok=True)
        (stage / "fig9_printed.png").write_bytes(b"half")
        raise Terminated(signal.SIGTERM)

    monkeypatch.setattr(build, "build", half_then_terminated)
    assert report_main(["--out", str(out), "--quiet"]) == 143
    assert capsys.readouterr().err == "aapf-report: interrupted; nothing half-written was left behind\n"
    assert sorted(os.listdir(out)) == ["README.md"]
    assert (out / "README.md").read_text() == "# Reproduction report: the old one\n"
    _no_temporaries(tmp_path)


def test_sigterm_stops_a_sweep_in_one_line_exit_143_keeping_its_rows(tmp_path):
    sw = _sweep(tmp_path, seeds=40, duration_s=20)
    out = tmp_path / "r.csv"
    proc = subprocess.Popen([PY, "-m", "harness.cli.sweep", str(sw), "--out", str(out), "--backend", "fake",
                             "--workers", "0", "--quiet"], stderr=subprocess.PIPE, text=True, env=_env())
    _wait_for(lambda: out.exists() and out.read_bytes().count(b"\n") >= 2, 90, proc)
    proc.send_signal(signal.SIGTERM)
    err = proc.communicate(timeout=60)[1]
    assert proc.returncode == 143, err
    assert len(err.splitlines()) == 1 and err.startswith("aapf-sweep: error: interrupted: "), err
    assert out.read_bytes().endswith(b"\n")


def test_a_sigterm_swallowed_in_a_weakref_callback_still_stops_the_command():
    """A signal raised while Python runs a weakref callback is "ignored" by the interpreter;
    the command's hook raises it again in the main thread (seen: aapf-tune hung after SIGTERM)."""
    import signal
    import weakref

    from harness.cli.common import interruptible

    class Thing:
        pass

    def main() -> int:
        obj = Thing()
        weakref.finalize(obj, lambda: signal.raise_signal(signal.SIGTERM))  # lands in the callback
        del obj
        import time

        deadline = time.monotonic() + 20  # the command would go on here if the signal stayed swallowed
        while time.monotonic() < deadline:
            time.sleep(0.01)
        return 0

    assert interruptible("aapf-test", main) == 143
