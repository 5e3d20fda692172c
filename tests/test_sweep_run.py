"""Sweeps end to end: serial, process pool and Dask give the same rows; failures are rows;
a killed sweep resumes with every row exactly once; kept time series; figures; real JSBSim.
"""

import csv
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from harness import api, sweep
from harness.backends.point_mass import FakeBackend
from harness.cli.sweep import main as sweep_main
from harness.sweep import executors as sweep_executors, expand, run_sweep

BASE = {
    "name": "base",
    "duration_s": 20,
    "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -10, "cross_track_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1,
                   "delta_dz": 1, "x_form": "normalized"},
    "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 3, "length_m": 30, "start_s": 8,
               "reverse_s": 14}],
    "metrics": {"window_start_s": 5},
}


def _write_sweep(tmp_path, body, base=None, name="s"):
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(base or BASE))
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump({"name": name, "base": "base.yaml", **body}, sort_keys=False))
    return p


GRID = {"grid": {"controller.gamma": [0.3, 1, 3], "controller.delta_dy": [0.5, 2]}}


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# Backend factories: module level, so a spawned worker (or a Dask worker) can unpickle them.
def raising_backend(scenario):
    if scenario.controller.gamma == 3:
        raise RuntimeError("no model for\nthis one")
    return FakeBackend(sim_rate_hz=scenario.sim_rate_hz)


def crashing_backend(scenario):
    if scenario.controller.gamma == 3:
        os._exit(13)  # the worker process dies, as a segfaulting flight model would
    return FakeBackend(sim_rate_hz=scenario.sim_rate_hz)


# --- one sweep, three executors ----------------------------------------------------------------


def test_serial_rows_hold_the_figures_of_each_run(tmp_path):
    p = _write_sweep(tmp_path, GRID)
    out = tmp_path / "r.csv"
    res = run_sweep(p, out, workers=0, backend="fake")
    assert (res.total, res.ran, res.resumed, res.counts["ok"], res.missing, res.stopped) == (6, 6, 0, 6, [], None)
    rows = _rows(out)
    runs = expand(p)
    assert [r["run_id"] for r in rows] == [r.run_id for r in runs]  # complete: sorted in expansion order
    assert list(rows[0])[:4] == ["run_id", "label", "controller.gamma", "controller.delta_dy"]
    for row, spec in zip(rows, runs):
        # Oracle: the same scenario flown directly through the API.
        direct = api.run(spec.scenario, backend=FakeBackend(sim_rate_hz=spec.scenario.sim_rate_hz)).summary
        for key in ("rms_error_y_m", "overshoot_y_m_e1", "settling_time_y_s_e2", "mean_throttle"):
            got = float(row[key]) if row[key] else math.nan
            assert got == direct[key] or (math.isnan(got) and math.isnan(direct[key])), key
        assert row["scenario_hash"] == spec.scenario.hash()
        assert row["status"] == "ok" and row["message"] == "" and float(row["wall_s"]) > 0
        assert float(row["controller.gamma"]) == spec.params["controller.gamma"]
    assert rows[0]["label"] == "gamma=0.3 delta_dy=0.5"


FIGURE_COLS = ["rms_error_x_m", "rms_error_y_m", "rms_error_z_m", "max_abs_error_y_m", "overshoot_y_m_e1",
               "settling_time_y_s_e2", "steady_error_y_m_end", "rms_roll_deg", "mean_throttle"]


def _figures_by_id(path):
    header = _rows(path)[0].keys()
    figs = [c for c in header if c not in ("run_id", "wall_s", "message")]
    return {r["run_id"]: {c: r[c] for c in figs} for r in _rows(path)}


def test_process_pool_and_dask_give_the_same_rows_as_serial(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    p = _write_sweep(tmp_path, GRID)
    run_sweep(p, tmp_path / "serial.csv", workers=0, backend="fake")
    res = run_sweep(p, tmp_path / "pool.csv", workers=2, backend="fake")
    assert res.counts["ok"] == 6
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=":0") as cl:
        res = run_sweep(p, tmp_path / "dask.csv", scheduler=cl.scheduler_address, backend="fake")
    assert res.counts["ok"] == 6 and res.complete
    serial, pool, dask_ = (_figures_by_id(tmp_path / f"{n}.csv") for n in ("serial", "pool", "dask"))
    assert len(serial) == 6
    assert serial == pool == dask_  # every figure column, compared as written: exactly
    assert set(FIGURE_COLS) <= set(next(iter(serial.values())))
    assert all(v["rms_error_y_m"] not in ("", "nan") for v in serial.values())


# --- failures are rows ---------------------------------------------------------------------------


def test_a_diverging_case_is_a_row_and_the_sweep_goes_on(tmp_path, capsys):
    p = _write_sweep(tmp_path, {"cases": [
        {"label": "fine", "set": {"controller.gamma": 1}},
        {"label": "lost", "set": {"controller.gamma": 1, "divergence.max_error_m": 1}},  # 11 m off at t = 0
        {"label": "fine too", "set": {"controller.gamma": 2}}]})
    out = tmp_path / "r.csv"
    assert sweep_main([str(p), "--out", str(out), "--backend", "fake", "--workers", "2"]) == 1
    err = capsys.readouterr().err
    assert "3 ran, 0 already done; 2 ok, 1 diverged, 0 errors" in err and "runs/min" in err
    assert "  diverged: lost: diverged at 0.00 s: tracking error" in err
    rows = {r["label"]: r for r in _rows(out)}
    assert [r["status"] for r in rows.values()] == ["ok", "diverged", "ok"]
    assert "tracking error" in rows["lost"]["message"] and rows["lost"]["diverged_at_s"] == "0.0"
    assert rows["fine"]["diverged_at_s"] == ""


def test_a_run_that_raises_is_an_error_row_in_the_pool_and_in_process(tmp_path):
    p = _write_sweep(tmp_path, GRID)
    for workers in (0, 2):
        out = tmp_path / f"r{workers}.csv"
        res = run_sweep(p, out, workers=workers, backend=raising_backend)
        assert res.complete and res.counts == {"ok": 4, "diverged": 0, "error": 2}
        bad = [r for r in _rows(out) if r["status"] == "error"]
        assert {r["controller.gamma"] for r in bad} == {"3"}
        assert all(r["message"] == "RuntimeError: no model for this one" for r in bad)
        assert all(r["rms_error_y_m"] == "" for r in bad)


def test_a_dead_worker_keeps_finished_rows_reports_the_rest_and_resume_completes(tmp_path):
    p = _write_sweep(tmp_path, GRID)  # gamma = 3 are the last two runs: one worker reaches them last
    out = tmp_path / "r.csv"
    res = run_sweep(p, out, workers=1, backend=crashing_backend)
    assert not res.complete and "worker process died" in res.stopped and "--resume" in res.stopped
    runs = expand(p)
    done = [r["run_id"] for r in _rows(out)]
    assert done == [r.run_id for r in runs[:4]]
    assert sorted(res.missing) == sorted(r.run_id for r in runs[4:])
    res = run_sweep(p, out, workers=1, backend="fake", resume=True)
    assert (res.resumed, res.ran, res.complete) == (4, 2, True)
    ids = [r["run_id"] for r in _rows(out)]
    assert ids == [r.run_id for r in runs]


def test_dask_reports_raising_runs_as_rows(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    p = _write_sweep(tmp_path, {"grid": {"controller.gamma": [1, 3]}})
    with distributed.LocalCluster(n_workers=1, processes=True, threads_per_worker=1, dashboard_address=":0") as cl:
        res = run_sweep(p, tmp_path / "d.csv", scheduler=cl.scheduler_address, backend=raising_backend)
    assert res.counts == {"ok": 1, "diverged": 0, "error": 1}


def test_unreachable_scheduler_is_bad_input(tmp_path, capsys, monkeypatch):
    pytest.importorskip("dask.distributed")
    monkeypatch.setattr(sweep_executors, "SCHEDULER_TIMEOUT_S", 1.0)
    p = _write_sweep(tmp_path, GRID)
    code = sweep_main([str(p), "--out", str(tmp_path / "r.csv"), "--scheduler", "tcp://127.0.0.1:9", "--quiet",
                       "--backend", "fake"])
    assert code == 2
    assert "--scheduler: cannot connect" in capsys.readouterr().err


# --- kill -9 and resume ----------------------------------------------------------------------------


def test_killed_sweep_leaves_a_valid_csv_and_resume_gives_every_row_once(tmp_path):
    base = dict(BASE, duration_s=60)
    p = _write_sweep(tmp_path, {"grid": {"controller.gamma": [0.5, 1, 2, 4], "seed": list(range(6))}}, base=base)
    out = tmp_path / "r.csv"
    cmd = [sys.executable, "-m", "harness.cli.sweep", str(p), "--out", str(out), "--backend", "fake",
           "--workers", "1", "--quiet"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 90
    try:
        while time.monotonic() < deadline:
            if out.exists() and out.read_bytes().count(b"\n") >= 3:  # header + 2 rows
                break
            if proc.poll() is not None:
                pytest.fail(f"the sweep ended before it could be killed: {proc.stderr.read()!r}")
            time.sleep(0.02)
        else:
            pytest.fail("no rows within 90 s")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its worker: its own process group
        proc.wait()
        proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    runs = expand(p)
    before = out.read_text()
    assert before.endswith("\n")
    kept = _rows(out)
    assert 2 <= len(kept) < len(runs)
    # A kill in the middle of a write leaves a torn last line: simulate one and check resume drops it.
    with open(out, "a") as f:
        f.write(kept[0]["run_id"][:8] + "ffffffff,torn,0.")
    proc = subprocess.run(cmd + ["--resume"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    rows = _rows(out)
    ids = [r["run_id"] for r in rows]
    assert sorted(ids) == sorted(r.run_id for r in runs) and len(ids) == len(set(ids))
    old = {r["run_id"]: r for r in kept}
    for r in rows:  # rows written before the kill are kept as they were, not run again
        if r["run_id"] in old:
            assert r == old[r["run_id"]]
    assert all(r["status"] == "ok" for r in rows)


def test_resume_of_a_complete_sweep_runs_nothing_and_force_starts_again(tmp_path, capsys):
    p = _write_sweep(tmp_path, GRID)
    out = tmp_path / "r.csv"
    run_sweep(p, out, workers=0, backend="fake")
    text = out.read_text()
    res = run_sweep(p, out, workers=0, backend="fake", resume=True)
    assert (res.ran, res.resumed, res.counts["ok"]) == (0, 6, 6)
    assert out.read_text() == text
    with pytest.raises(sweep.SweepError, match="exists; use --resume"):
        run_sweep(p, out, workers=0, backend="fake")
    res = run_sweep(p, out, workers=0, backend="fake", force=True)
    assert res.ran == 6 and len(_rows(out)) == 6
    # A CSV of another sweep is not resumed into.
    other = _write_sweep(tmp_path, {"grid": {"seed": [0, 1]}}, name="other")
    assert sweep_main([str(other), "--out", str(out), "--resume", "--backend", "fake", "--quiet"]) == 2
    assert "other columns" in capsys.readouterr().err


# --- kept time series and figures --------------------------------------------------------------------


def test_kept_time_series_match_their_rows_and_plot(tmp_path):
    p = _write_sweep(tmp_path, {"cases": [{"label": f"C{i}", "set": {"controller.gamma": g}}
                                          for i, g in enumerate([0.3, 1, 3, 10])]})
    out, ts, figs = tmp_path / "r.csv", tmp_path / "ts", tmp_path / "figs"
    code = sweep_main([str(p), "--out", str(out), "--backend", "fake", "--workers", "2", "--quiet",
                       "--keep-timeseries", str(ts), "--plot", str(figs)])
    assert code == 0
    for row in _rows(out):
        df = pd.read_csv(ts / f"{row['run_id']}.csv")
        w = df[df.time_s >= 5 - 1e-9]
        rms = math.sqrt((w.error_y_m ** 2).mean())
        assert rms == pytest.approx(float(row["rms_error_y_m"]), rel=1e-6)  # %.9g in the file
    pngs = sorted(f.name for f in figs.iterdir())
    assert pngs == ["r_error_y.png", "r_rms_error_y_m.png"]
    assert all((figs / n).read_bytes()[:4] == b"\x89PNG" for n in pngs)
    # aapf-plot on its own: another axis and metric; bad input exits 2.
    from harness.cli.plot import main as plot_main

    assert plot_main([str(out), "--timeseries", str(ts), "--out", str(figs), "--axis", "x"]) == 0
    assert (figs / "r_error_x.png").is_file() and (figs / "r_rms_error_x_m.png").is_file()
    assert plot_main([str(out), "--metric", "nope"]) == 2
    assert plot_main([str(out), "--timeseries", str(tmp_path)]) == 2  # no time series there
    assert plot_main([str(tmp_path / "missing.csv")]) == 2


def test_param_columns_are_recognised_for_the_summary_chart(tmp_path):
    from harness.outputs.sweep_plots import param_columns, read_results

    p = _write_sweep(tmp_path, {"grid": {"controller.gamma": [1, 2], "seed": [0, 1]}})
    run_sweep(p, tmp_path / "r.csv", workers=0, backend="fake")
    assert param_columns(read_results(tmp_path / "r.csv")) == ["controller.gamma", "seed"]


# --- the real flight model ------------------------------------------------------------------------


def test_tiny_sweep_on_jsbsim(tmp_path):
    pytest.importorskip("jsbsim")
    try:
        import harness.backends.jsbsim  # noqa: F401
    except ImportError as err:
        pytest.skip(f"JSBSim backend not available: {err}")
    base = yaml.safe_load((Path(__file__).resolve().parent.parent / "scenarios" / "lateral.yaml").read_text())
    base.update(duration_s=20)
    base["gusts"] = [dict(base["gusts"][0], start_s=10, reverse_s=15)]
    base["metrics"] = dict(base["metrics"], window_start_s=5)
    cases = [{"label": "P 1b", "set": {"controller.delta_dy": 0, "controller.delta_iy": 0}},
             {"label": "PID 3c", "set": {"controller.delta_dy": 10, "controller.delta_iy": 1}}]
    p = _write_sweep(tmp_path, {"cases": cases}, base=base)
    out = tmp_path / "r.csv"
    res = run_sweep(p, out, workers=2)  # backend None: each worker builds its own JSBSim
    assert res.complete, res.stopped
    rows = _rows(out)
    assert [r["label"] for r in rows] == ["P 1b", "PID 3c"]
    assert all(r["status"] in ("ok", "diverged") for r in rows), [r["message"] for r in rows]
    ok = [r for r in rows if r["status"] == "ok"]
    assert ok and all(math.isfinite(float(r["rms_error_y_m"])) for r in ok)
    assert all(r["trim_ok"] in ("true", "false") for r in rows)


def test_ctrl_c_stops_at_once_keeps_the_rows_and_exits_130(tmp_path):
    base = dict(BASE, duration_s=60)
    p = _write_sweep(tmp_path, {"grid": {"seed": list(range(40))}}, base=base)
    out = tmp_path / "r.csv"
    cmd = [sys.executable, "-m", "harness.cli.sweep", str(p), "--out", str(out), "--backend", "fake",
           "--workers", "2", "--quiet"]
    # SIGINT back to its default in the child (a background shell may have set it to ignored).
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 90
    while not (out.exists() and out.read_bytes().count(b"\n") >= 3) and time.monotonic() < deadline:
        assert proc.poll() is None, proc.stderr.read()
        time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    err = proc.communicate(timeout=30)[1]
    assert proc.returncode == 130, err
    assert "interrupted" in err and "--resume" in err and len(err.strip().splitlines()) == 1
    n = len(_rows(out))
    assert 2 <= n < 40 and out.read_text().endswith("\n")
    assert sweep_main([str(p), "--out", str(out), "--backend", "fake", "--workers", "0", "--resume", "--quiet"]) == 0
    assert sorted(r["run_id"] for r in _rows(out)) == sorted(r.run_id for r in expand(p))


def test_dask_run_that_kills_its_worker_becomes_an_error_row(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    import dask

    # One run only: Dask also suspects the tasks queued on a worker that dies, so with no
    # retries a second run could share the verdict by timing (with the default 3 retries
    # an innocent run is rerun elsewhere).
    p = _write_sweep(tmp_path, {"grid": {"controller.gamma": [3]}})
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        with distributed.LocalCluster(n_workers=1, processes=True, threads_per_worker=1,
                                      dashboard_address=":0") as cl:
            res = run_sweep(p, tmp_path / "d.csv", scheduler=cl.scheduler_address, backend=crashing_backend)
    assert res.complete and res.counts == {"ok": 0, "diverged": 0, "error": 1}
    (row,) = _rows(tmp_path / "d.csv")
    assert row["status"] == "error" and row["message"].startswith("KilledWorker") and row["controller.gamma"] == "3"


def test_aapf_plot_on_a_folder_says_so_in_one_line(tmp_path, capsys):
    from harness.cli.plot import main as plot_main

    assert plot_main([str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err == f"aapf-plot: error: {tmp_path}: is a folder, not a sweep CSV\n"


@pytest.mark.parametrize("option, message", [
    ("--keep-timeseries", "--keep-timeseries: cannot create '{path}' (Not a directory)"),
    ("--plot", "--plot: cannot create '{path}' (Not a directory)"),
])
def test_an_output_folder_that_cannot_be_made_is_named_and_nothing_runs(tmp_path, capsys, option, message):
    p = _write_sweep(tmp_path, {"grid": {"seed": [0, 1]}})
    afile = tmp_path / "afile"
    afile.write_text("")
    path = afile / "sub"
    out = tmp_path / "o.csv"
    assert sweep_main([str(p), "--backend", "fake", "--workers", "0", "--quiet", "--out", str(out),
                       option, str(path)]) == 2
    assert capsys.readouterr().err == f"aapf-sweep: error: {message.format(path=path)}\n"
    assert not out.exists()
