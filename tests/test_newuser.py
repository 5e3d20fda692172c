"""The new user's first hour: bad input refused in one line, runs written whole or not at
all, Ctrl-C as one line and exit 130, a console that says what happened, plots a person reads.
"""

import json
import signal
import subprocess
import sys
import textwrap
import time
import types
import typing
from pathlib import Path

import pytest
from pydantic import BaseModel

from harness.cli.run import main as run_main
from harness.config import Scenario, ScenarioError, load_scenario
from harness.config.loading import read_yaml

from _short_scenario import SHORT

ROOT = Path(__file__).resolve().parent.parent
PY = sys.executable


def _one_line_error(capsys, needle=None, prog="aapf-run"):
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"{prog}: error: "), err
    assert "Traceback" not in err
    if needle is not None:
        assert needle in err, err
    return err.strip()


def _bad(tmp_path, text, name="bad.yaml"):
    p = tmp_path / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    return p


# --- files that are not a scenario ---------------------------------------------------------------


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n# and another\n", "---\n"])
def test_an_empty_or_comment_only_file_is_refused(tmp_path, capsys, text):
    p = _bad(tmp_path, text)
    assert run_main([str(p), "--quiet", "--out", str(tmp_path / "o")]) == 2
    _one_line_error(capsys, f"{p}: empty scenario file")
    assert not (tmp_path / "o").exists()


def test_a_scenario_of_one_key_still_takes_the_defaults(tmp_path):
    assert load_scenario(_bad(tmp_path, "name: mine\n")).duration_s == 100.0


def test_an_empty_sweep_file_says_sweep(tmp_path, capsys):
    from harness.cli.sweep import main as sweep_main

    p = _bad(tmp_path, "# nothing yet\n", "s.yaml")
    assert sweep_main([str(p), "--quiet"]) == 2
    _one_line_error(capsys, "empty sweep file", prog="aapf-sweep")


@pytest.mark.parametrize("text, key, lines", [
    ("controller:\n  gamma: 1\n  alpha: 2\n  gamma: 10\n", "controller.gamma", (2, 4)),
    ("duration_s: 10\nname: a\nduration_s: 20\n", "duration_s", (1, 3)),
    ("gusts:\n  - {direction: tailwind, amplitude_mps: 1, start_s: 1, start_s: 2}\n", "gusts.0.start_s", (2, 2)),
])
def test_a_duplicate_key_is_refused_with_both_lines(tmp_path, text, key, lines):
    with pytest.raises(ScenarioError) as exc:
        read_yaml(_bad(tmp_path, text))
    assert f"duplicate key {key} at lines {lines[0]} and {lines[1]}" in str(exc.value)


def test_a_merge_key_may_still_be_overridden(tmp_path):
    data = read_yaml(_bad(tmp_path, "a: &x {b: 1, c: 2}\nd:\n  <<: *x\n  b: 3\n"))
    assert data["d"] == {"b": 3, "c": 2}


def test_duplicate_keys_in_a_set_value_and_a_sweep_file(tmp_path, capsys):
    from harness.cli.sweep import main as sweep_main

    p = _bad(tmp_path, SHORT, "short.yaml")
    assert run_main([str(p), "--quiet", "--set", "controller={gamma: 1, gamma: 2}"]) == 2
    _one_line_error(capsys, "duplicate key gamma")
    s = _bad(tmp_path, "base: short.yaml\ngrid: {seed: [0]}\nbase: other.yaml\n", "s.yaml")
    assert sweep_main([str(s), "--quiet"]) == 2
    _one_line_error(capsys, "duplicate key base at lines 1 and 3", prog="aapf-sweep")


def test_a_file_that_is_not_utf8_is_bad_input_not_a_traceback(tmp_path):
    p = _bad(tmp_path, "name: caf\xe9\nduration_s: 10\n".encode("latin-1"))
    proc = subprocess.run([PY, "-m", "harness.cli.run", str(p), "--quiet", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr == f"aapf-run: error: {p}: not UTF-8 text (byte 0xe9 at line 1); save the file as UTF-8\n"


def test_a_utf8_byte_order_mark_is_fine(tmp_path):
    assert load_scenario(_bad(tmp_path, b"\xef\xbb\xbfname: bom\n")).name == "bom"


# --- booleans are not numbers ------------------------------------------------------------------


def _models(root: type[BaseModel]) -> list[type[BaseModel]]:
    from harness.controllers import registry
    from harness.core.base import _models_in

    seen: list[type[BaseModel]] = []
    todo = [root, *(registry.controller_spec(t).config for t in registry.controller_types())]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.append(m)
        for f in m.model_fields.values():
            todo.extend(_models_in(f.annotation))
    return seen


def _numeric(annotation) -> str | None:
    """'scalar' for a float/int (or Optional of one), 'tuple' for a tuple of them, else None."""
    if annotation in (float, int):
        return "scalar"
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Annotated:
        return _numeric(args[0])
    if origin in (typing.Union, types.UnionType):
        kinds = {_numeric(a) for a in args if a is not type(None)}
        return kinds.pop() if len(kinds) == 1 else None
    if origin is tuple and args and all(_numeric(a) == "scalar" for a in args if a is not Ellipsis):
        return "tuple"
    return None


def _numeric_fields():
    from harness.sweep.spec import SweepSpec

    out = []
    for root in (Scenario, SweepSpec):
        for m in _models(root):
            for name, f in m.model_fields.items():
                kind = _numeric(f.annotation)
                if kind is not None:
                    out.append((m, f.alias or name, kind))
    return out


NUMERIC_FIELDS = _numeric_fields()


def test_the_walk_finds_the_numbers():
    names = {(m.__name__, n) for m, n, _ in NUMERIC_FIELDS}
    for expected in [("Scenario", "duration_s"), ("Scenario", "seed"), ("AapfPidConfig", "alpha"),
                     ("Gust", "direction_ned"), ("Leader", "alt_m"), ("Turbulence", "severity"),
                     ("LinearPidConfig", "kp_x"), ("RandomSpec", "n"), ("RandomParam", "min")]:
        assert expected in names
    assert len(NUMERIC_FIELDS) > 60


@pytest.mark.parametrize("model, name, kind", NUMERIC_FIELDS,
                         ids=[f"{m.__name__}.{n}" for m, n, _ in NUMERIC_FIELDS])
@pytest.mark.parametrize("value", [True, False])
def test_every_number_of_a_scenario_or_sweep_refuses_a_boolean(model, name, kind, value):
    from pydantic import ValidationError

    data = {name: value if kind == "scalar" else (value, 0.0, 1.0)}
    if "type" in model.model_fields and typing.get_args(model.model_fields["type"].annotation):
        data["type"] = typing.get_args(model.model_fields["type"].annotation)[0]
    with pytest.raises(ValidationError) as exc:
        model.model_validate(data)
    mine = [e for e in exc.value.errors() if e["loc"][0] == name]
    assert mine and "must be a number, not a boolean" in mine[0]["msg"], exc.value.errors()


@pytest.mark.parametrize("args", [["--set", "controller.alpha=true"], ["--set", "seed=false"],
                                  ["--set", "gusts.0.amplitude_mps=yes"]])
def test_a_boolean_from_the_command_line_is_refused(tmp_path, capsys, args):
    p = _bad(tmp_path, SHORT, "short.yaml")
    assert run_main([str(p), "--quiet", "--out", str(tmp_path / "o"), *args]) == 2
    _one_line_error(capsys, "must be a number, not a boolean, got")


def test_ints_and_quoted_numbers_stay_numbers(tmp_path):
    s = load_scenario(_bad(tmp_path, SHORT, "short.yaml"), [("controller.alpha", 3), ("controller.beta", "2.5")])
    assert s.controller.alpha == 3.0 and s.controller.beta == 2.5


def test_a_boolean_in_a_sweep_grid_is_refused_before_anything_runs(tmp_path, capsys):
    from harness.cli.sweep import main as sweep_main

    _bad(tmp_path, SHORT, "short.yaml")
    s = _bad(tmp_path, "base: short.yaml\ngrid: {controller.gamma: [1, true]}\n", "s.yaml")
    assert sweep_main([str(s), "--quiet", "--out", str(tmp_path / "o.csv")]) == 2
    _one_line_error(capsys, "controller.gamma: must be a number, not a boolean", prog="aapf-sweep")
    assert not (tmp_path / "o.csv").exists()


# --- unknown keys say what was meant --------------------------------------------------------------


@pytest.mark.parametrize("override, message", [
    ("controller.gama=1", "controller.gama: unknown key (did you mean gamma?)"),
    ("leader.spede={}", "leader.spede: unknown key (did you mean speed?)"),
    ("gusts.0.amplitude=3", "gusts.0.amplitude: unknown key (did you mean amplitude_mps?)"),
    ("duraton_s=3", "duraton_s: unknown key (did you mean duration_s?)"),
    ("leader.speed.final=3", "leader.speed.final: unknown key (did you mean final_mps?)"),
    ("leader.segments=[{type: turn, duration_s: 5, course_rate_deg: 3}]",
     "leader.segments.0.course_rate_deg: unknown key (did you mean course_rate_deg_s?)"),
    ("controller={type: linear_pid, kp_xx: 1}", "controller.kp_xx: unknown key (did you mean kp_x?)"),
    ("limits.zzz=1", "limits.zzz: unknown key (valid keys: roll_deg, pitch_deg, airspeed_min_mps, airspeed_max_mps)"),
])
def test_an_unknown_key_names_the_closest_or_lists_the_valid_ones(tmp_path, capsys, override, message):
    p = _bad(tmp_path, SHORT, "short.yaml")
    assert run_main([str(p), "--quiet", "--set", override]) == 2
    assert _one_line_error(capsys) == f"aapf-run: error: {message}"


@pytest.mark.parametrize("override", ["leader=5", "gusts=[5]", "expect.rms_error_y_m=5", "controller=5",
                                      "uav=[1, 2]", "metrics=text"])
def test_no_pydantic_class_name_reaches_the_user(tmp_path, capsys, override):
    p = _bad(tmp_path, SHORT, "short.yaml")
    assert run_main([str(p), "--quiet", "--set", override]) == 2
    err = _one_line_error(capsys, "must be a mapping, got")
    assert "instance of" not in err and "Config" not in err


def test_an_unknown_sweep_key_names_the_closest(tmp_path, capsys):
    from harness.cli.sweep import main as sweep_main

    _bad(tmp_path, SHORT, "short.yaml")
    s = _bad(tmp_path, "base: short.yaml\ncase: []\n", "s.yaml")
    assert sweep_main([str(s), "--quiet"]) == 2
    _one_line_error(capsys, "case: unknown key (did you mean cases?)", prog="aapf-sweep")
    s = _bad(tmp_path, "base: short.yaml\nrandom: {n: 2, params: {seed: {min: 0, mx: 3}}}\n", "s.yaml")
    assert sweep_main([str(s), "--quiet"]) == 2
    _one_line_error(capsys, "random.params.seed.mx: unknown key (did you mean max?)", prog="aapf-sweep")


# --- the scheduler address, and a sweep that ran nothing ------------------------------------------


def _sweep_file(tmp_path):
    _bad(tmp_path, SHORT.replace("duration_s: 20", "duration_s: 12"), "short.yaml")
    return _bad(tmp_path, "name: s\nbase: short.yaml\ngrid: {controller.gamma: [0.5, 1]}\n", "s.yaml")


@pytest.mark.parametrize("address", ["notaurl", "http://x:1", "tcp://host", "tcp://a b:8786", ""])
def test_a_bad_scheduler_address_is_refused_at_once_and_leaves_nothing(tmp_path, capsys, address):
    from harness.cli.sweep import main as sweep_main

    s = _sweep_file(tmp_path)
    out = tmp_path / "res" / "o.csv"
    t0 = time.perf_counter()
    assert sweep_main([str(s), "--scheduler", address, "--out", str(out), "--quiet"]) == 2
    assert time.perf_counter() - t0 < 5  # it was a 20 s timeout; here nothing is tried
    _one_line_error(capsys, "--scheduler: not a scheduler address (expected tcp://HOST:PORT", prog="aapf-sweep")
    assert not out.exists() and not out.parent.exists()


def test_an_unreachable_scheduler_is_one_line_and_leaves_no_csv(tmp_path, capsys, monkeypatch):
    pytest.importorskip("dask.distributed")
    from harness.cli.sweep import main as sweep_main
    from harness.sweep import executors

    monkeypatch.setattr(executors, "SCHEDULER_TIMEOUT_S", 1.0)
    s = _sweep_file(tmp_path)
    out = tmp_path / "o.csv"
    assert sweep_main([str(s), "--scheduler", "tcp://127.0.0.1:9", "--out", str(out), "--quiet"]) == 2
    _one_line_error(capsys, "--scheduler: cannot connect to 'tcp://127.0.0.1:9' within 1 s", prog="aapf-sweep")
    assert not out.exists()
    # and the rerun is not blocked by a header-only CSV
    assert sweep_main([str(s), "--backend", "fake", "--workers", "0", "--out", str(out), "--quiet"]) == 0


def test_a_sweep_interrupted_before_its_first_row_leaves_nothing(tmp_path, capsys):
    from harness.sweep import run_sweep

    s = _sweep_file(tmp_path)
    out = tmp_path / "new" / "o.csv"
    ts = tmp_path / "ts"

    def stop(to_run, resumed):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(s, out, workers=0, backend="fake", keep_timeseries=ts, on_start=stop)
    assert not out.exists() and not out.parent.exists() and not ts.exists()


def test_a_resumed_csv_is_never_removed(tmp_path):
    from harness.sweep import run_sweep

    s = _sweep_file(tmp_path)
    out = tmp_path / "o.csv"
    run_sweep(s, out, workers=0, backend="fake")
    before = out.read_bytes()

    def stop(to_run, resumed):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(s, out, workers=0, backend="fake", resume=True, on_start=stop)
    assert out.read_bytes() == before


def test_kept_time_series_are_whole_files_or_none(tmp_path, capsys, monkeypatch):
    from harness.cli.sweep import main as sweep_main
    from harness.outputs import files

    real = files.write_timeseries_file
    calls = []

    def half_then_interrupt(df, path, *args, **kwargs):
        calls.append(path)
        if len(calls) == 2:
            Path(path).write_text("time_s,err")  # a half-written file, then Ctrl-C
            raise KeyboardInterrupt
        return real(df, path, *args, **kwargs)

    monkeypatch.setattr(files, "write_timeseries_file", half_then_interrupt)
    s = _sweep_file(tmp_path)
    ts = tmp_path / "ts"
    code = sweep_main([str(s), "--backend", "fake", "--workers", "0", "--out", str(tmp_path / "o.csv"),
                       "--keep-timeseries", str(ts), "--quiet"])
    assert code == 130
    names = sorted(p.name for p in ts.iterdir())
    assert len(names) == 1 and names[0].endswith(".csv") and not names[0].startswith(".")
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "interrupted: 1 of 2 runs have no row; rerun with --resume" in err[0]


def test_a_sweep_interrupted_before_its_first_row_says_nothing_was_written(tmp_path, capsys, monkeypatch):
    from harness.cli.sweep import main as sweep_main
    from harness.sweep import worker

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(worker, "run_one", interrupt)
    monkeypatch.setattr("harness.sweep.executors.run_one", interrupt)
    s = _sweep_file(tmp_path)
    out = tmp_path / "o.csv"
    assert sweep_main([str(s), "--backend", "fake", "--workers", "0", "--out", str(out), "--quiet"]) == 130
    assert capsys.readouterr().err == ("aapf-sweep: error: interrupted before any run finished; "
                                       f"nothing was written ({out} not made)\n")
    assert not out.exists()


# --- output folders: one whole run or none ---------------------------------------------------------




def test_an_existing_output_folder_is_refused_without_force(short_yaml, tmp_path, capsys):
    out = tmp_path / "o"
    assert run_main([str(short_yaml), "--out", str(out), "--quiet", "--no-plots"]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert run_main([str(short_yaml), "--out", str(out), "--quiet", "--no-plots"]) == 2
    _one_line_error(capsys, "holds files already; use --force")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before


def test_force_replaces_the_folder_whole_no_stale_plots(short_yaml, tmp_path):
    out = tmp_path / "o"
    assert run_main([str(short_yaml), "--out", str(out), "--quiet", "--no-plots"]) == 0
    (out / "errors.png").write_bytes(b"a figure of an earlier run")  # as a run with plots leaves it
    # (a file aapf-run did not write makes --force refuse: tests/test_hostile_files.py)
    assert run_main([str(short_yaml), "--out", str(out), "--quiet", "--no-plots", "--force"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["summary.json", "timeseries.csv"]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".o.")]  # no temporary left


def test_an_empty_existing_folder_is_fine(short_yaml, tmp_path):
    (tmp_path / "o").mkdir()
    assert run_main([str(short_yaml), "--out", str(tmp_path / "o"), "--quiet", "--no-plots"]) == 0


def test_set_variants_get_their_own_default_folder(short_yaml, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert run_main([str(short_yaml), "--no-plots"]) == 0
    assert run_main([str(short_yaml), "--no-plots", "--set", "controller.gamma=2"]) == 0
    assert run_main([str(short_yaml), "--no-plots", "--set", "controller.gamma=3"]) == 0
    folders = sorted(p.name for p in (tmp_path / "runs").iterdir())
    assert len(folders) == 3 and folders[0] == "short" and all(f.startswith("short-") for f in folders[1:])
    gammas = {json.loads((tmp_path / "runs" / f / "summary.json").read_text())["scenario"]["controller"]["gamma"]
              for f in folders}
    assert gammas == {1.0, 2.0, 3.0}
    assert "wrote runs/short-" in capsys.readouterr().out


@pytest.mark.parametrize("writer, fmt", [
    ("write_summary", "csv"),  # the CSV is streamed by another process: the command writes the summary
    ("write_timeseries", "parquet"),  # written by the command after the run
])
def test_an_interrupted_write_leaves_no_folder_and_keeps_the_old_one(short_yaml, tmp_path, monkeypatch, capsys,
                                                                     writer, fmt):
    from harness.outputs import files

    def interrupted(result, path, *args):
        Path(path).write_text("time_s,error_x_m\n0,")  # truncated, as a Ctrl-C mid-write leaves it
        raise KeyboardInterrupt

    args = [str(short_yaml), "--quiet", "--no-plots", "--format", fmt]
    monkeypatch.setattr(files, writer, interrupted)
    out = tmp_path / "o"
    assert run_main([*args, "--out", str(out)]) == 130
    assert not out.exists() and list(tmp_path.iterdir()) == [short_yaml]
    err = capsys.readouterr().err
    assert err == "aapf-run: interrupted; nothing half-written was left behind\n"
    monkeypatch.undo()
    assert run_main([*args, "--out", str(out)]) == 0
    series = out / f"timeseries.{fmt}"
    before = series.read_bytes()
    monkeypatch.setattr(files, writer, interrupted)
    assert run_main([*args, "--out", str(out), "--force"]) == 130
    assert series.read_bytes() == before and (out / "summary.json").exists()


def test_ctrl_c_mid_flight_is_one_line_exit_130_and_no_folder(tmp_path):
    # a long flight that tracks (the paper's gains diverge within a few hundred seconds, which an
    # idle machine flies in about a second: before the interrupt)
    out = tmp_path / "o"
    # SIGINT back to its default in the child (a background shell may have set it to ignored).
    proc = subprocess.Popen([PY, "-m", "harness.cli.run", "scenarios/tuned_lateral.yaml", "--set", "duration_s=3000",
                             "--out", str(out), "--no-plots"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # Wait until the flight is under way: JSBSim loaded means the process is past its imports.
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        maps = Path(f"/proc/{proc.pid}/maps")
        if maps.exists() and "_jsbsim" in maps.read_text():
            break
        time.sleep(0.2)
    time.sleep(1.5)
    assert proc.poll() is None, "the flight ended before the interrupt"
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert stderr.strip().splitlines() == ["aapf-run: interrupted; nothing half-written was left behind"]
    assert "Traceback" not in stderr and stdout == ""
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".o.")]


# --- the console ------------------------------------------------------------------------------------

CLIS = ["harness.cli.run", "harness.cli.sweep", "harness.cli.plot", "harness.cli.report"]


@pytest.mark.parametrize("module", CLIS)
def test_version_on_every_cli(module):
    from importlib import metadata

    proc = subprocess.run([PY, "-m", module, "--version"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    prog = "aapf-" + module.rsplit(".", 1)[1]
    assert proc.stdout == (f"{prog} {metadata.version('aapf-pid-harness')} (aapf-pid-harness), "
                           f"JSBSim {metadata.version('jsbsim')}\n")


HEAVY = ("pandas", "numpy", "matplotlib", "jsbsim", "pydantic", "tqdm", "scipy", "dask", "yaml")


@pytest.mark.parametrize("module", CLIS)
def test_help_imports_nothing_heavy(module):
    code = textwrap.dedent(f"""
        import sys, importlib
        m = importlib.import_module({module!r})
        try:
            m.main(["--help"])
        except SystemExit:
            pass
        print("HEAVY:" + ",".join(sorted(h for h in {HEAVY!r} if h in sys.modules)))
    """)
    proc = subprocess.run([PY, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "usage:" in proc.stdout
    assert proc.stdout.splitlines()[-1] == "HEAVY:", f"--help of {module} imported {proc.stdout.splitlines()[-1]}"


def test_after_a_run_status_files_and_times(short_yaml, tmp_path, capsys):
    out = tmp_path / "o"
    t0 = time.perf_counter()
    assert run_main([str(short_yaml), "--out", str(out)]) == 0
    whole = time.perf_counter() - t0
    lines = capsys.readouterr().out.splitlines()
    assert "status: ok" in lines
    assert f"wrote {out}/: timeseries.csv, summary.json, errors.png, track.png, field.png" in lines
    (timing,) = [x for x in lines if x.startswith("flew ")]
    flown, of, run_s, wall_s = _numbers(timing)
    assert flown == 20.0 and of == 20.0 and wall_s >= run_s and wall_s <= whole + 0.1
    assert not any(x.startswith("note:") for x in lines)  # not a paper scenario


def _numbers(line):
    import re

    # 'flew 20.0 s of 20 s in 0.4 s (50x real time); 1.2 s wall for the whole command'
    m = re.match(r"flew ([\d.]+) s of ([\d.]+) s in ([\d.]+) s \(\d+x real time\); ([\d.]+) s wall", line)
    assert m, line
    return tuple(float(g) for g in m.groups())


def test_a_diverged_run_says_so_and_counts_the_time_flown(short_yaml, tmp_path, capsys):
    code = run_main([str(short_yaml), "--out", str(tmp_path / "d"), "--no-plots",
                     "--set", "divergence.max_error_m=12"])
    assert code == 1
    cap = capsys.readouterr()
    (status,) = [x for x in cap.out.splitlines() if x.startswith("status: ")]
    assert status.startswith("status: diverged at ") and "tracking error" in status
    at = float(status.split("diverged at ")[1].split(" s")[0])
    (timing,) = [x for x in cap.out.splitlines() if x.startswith("flew ")]
    assert 0 < at < 20 and _numbers(timing)[0] == pytest.approx(at, abs=0.05)
    assert cap.err.strip() == f"aapf-run: {status[len('status: '):]}"


def test_expect_failed_in_words(short_yaml, tmp_path, capsys):
    assert run_main([str(short_yaml), "--out", str(tmp_path / "e"), "--no-plots",
                     "--set", "expect.rms_error_y_m.max=0.000001"]) == 1
    out = capsys.readouterr().out
    assert "status: expect failed: rms_error_y_m" in out


def test_na_is_explained_once(short_yaml, tmp_path, capsys):
    assert run_main([str(short_yaml), "--out", str(tmp_path / "o"), "--no-plots", "--set", "gusts=[]"]) == 0
    out = capsys.readouterr().out
    assert "n/a" in out.split("n/a:")[0]  # some figure is n/a (no gust change: no overshoot)
    assert out.count("n/a: ") == 1 and "not settled" in out.replace("never settled", "not settled")


def test_no_na_note_when_nothing_is_na():
    from harness.cli.run import NA_NOTE, format_table

    assert NA_NOTE not in format_table({"rms_error_x_m": 1.0})
    assert format_table({"rms_error_x_m": float("nan")}).count(NA_NOTE) == 1


def test_a_paper_scenario_says_what_its_tens_of_metres_are(tmp_path, capsys, monkeypatch):
    # A 2 s run tracks (its regime is held by its own tests): the run's regime is taken as the
    # paper scenario's limit cycle here, so that what is checked is the note the command prints
    # and its rule on the scenario that flies (the file's own gains, or other gains).
    import harness.cli.run as run_cli

    note = run_cli.paper_note
    monkeypatch.setattr(run_cli, "paper_note", lambda path, scenario, regime: note(path, scenario, "limit_cycle"))
    assert run_main([str(ROOT / "scenarios" / "lateral.yaml"), "--out", str(tmp_path / "o"), "--no-plots",
                     "--set", "duration_s=2", "--set", "gusts=[]", "--set", "expect={}"]) == 0
    notes = [x for x in capsys.readouterr().out.splitlines() if x.startswith("note:")]
    assert len(notes) == 1 and "paper's gains on this aircraft" in notes[0]
    assert "docs/reproduction/README.md" in notes[0] and (ROOT / "docs/reproduction/README.md").exists()
    assert "scenarios/tuned_lateral.yaml" in notes[0] and (ROOT / "scenarios/tuned_lateral.yaml").exists()
    assert run_main([str(ROOT / "scenarios" / "lateral.yaml"), "--out", str(tmp_path / "p"), "--no-plots",
                     "--set", "duration_s=2", "--set", "gusts=[]", "--set", "expect={}",
                     "--set", "controller.gamma=0.3"]) == 0
    assert "note:" not in capsys.readouterr().out  # other gains: not the paper's result


def test_the_makefile_run_target_can_run_twice():
    make = (ROOT / "Makefile").read_text()
    (line,) = [x for x in make.splitlines() if "aapf-run scenarios/lateral.yaml" in x]
    assert "--out runs/lateral" in line and "--force" in line


# --- aapf-report -----------------------------------------------------------------------------------


def test_the_report_text_holds_no_timing():
    import inspect

    from harness.report.paper import build

    src = inspect.getsource(build)
    for clock in ("perf_counter", "time.time", "monotonic", "datetime", "took"):
        assert clock not in src, clock
    committed = (ROOT / "docs" / "reproduction" / "README.md").read_text()
    assert "this build took" not in committed


def test_the_report_shows_progress(monkeypatch, capsys):
    from harness.report.paper import build

    bar = build._progress_bar(True)
    assert bar.total == build.STAGES
    bar.close()
    assert build._progress_bar(False).disable


# --- plots a person reads ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fake_result():
    from harness import api
    from harness.backends.point_mass import FakeBackend

    sc = load_scenario(ROOT / "scenarios" / "lateral.yaml", [("duration_s", 80)])
    return api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz))


def _texts(fig):
    from matplotlib.text import Text

    return [t.get_text() for t in fig.findobj(Text) if t.get_text()]


def test_the_error_plot_names_quantities_units_and_gust_changes(fake_result, tmp_path):
    from harness.outputs import plots

    fig = plots.errors_axes(fake_result)
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert ylabels == ["along-track error E$_x$ [m]", "cross-track error E$_y$ [m]", "vertical error E$_z$ [m]"]
    assert fig.axes[-1].get_xlabel() == "time t [s]"
    texts = _texts(fig)
    assert "gust starts" in texts and "gust reverses" in texts
    assert not any("_m" in t for t in texts)  # no column names
    path = tmp_path / "e.png"
    fig.savefig(path)
    assert path.stat().st_size > 10_000


def test_the_track_plot_has_start_end_wind_scale_and_a_close_view(fake_result):
    from matplotlib.quiver import QuiverKey

    from harness.outputs import plots

    fig = plots.track_axes(fake_result)
    top, rel = fig.axes
    assert (top.get_xlabel(), top.get_ylabel()) == ("east position [m]", "north position [m]")
    assert "relative to the point" in rel.get_title() and "[m]" in rel.get_xlabel() and "[m]" in rel.get_ylabel()
    keys = [a for a in top.get_children() if isinstance(a, QuiverKey)]
    assert len(keys) == 1 and "m/s" in keys[0].text.get_text()
    (legend,) = fig.legends  # one legend, on the figure, clear of both panels' data
    labels = [t.get_text() for t in legend.get_texts()]
    for want in ("start", "end", "UAV", "tracked point"):
        assert want in labels
    assert top.get_legend() is None and rel.get_legend() is None
    # The close view spans the tracking error, not the path: metres, not a kilometre.
    df = fake_result.timeseries
    span = max(abs(df["error_x_m"]).max(), abs(df["error_y_m"]).max())
    x0, x1 = rel.get_xlim()
    assert x1 - x0 < 6 * span + 10 and (top.get_ylim()[1] - top.get_ylim()[0]) > 500
    fig.canvas.draw()
    lb = legend.get_window_extent()
    for ax in (top, rel):
        assert not lb.overlaps(ax.get_window_extent())


def test_ctrl_c_in_aapf_report_is_one_line_and_honest(tmp_path, capsys, monkeypatch):
    from harness.cli.report import main as report_main
    from harness.report.paper import build

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(build, "build", interrupted)
    assert report_main(["--out", str(tmp_path / "r"), "--quiet"]) == 130
    err = capsys.readouterr().err
    assert err == "aapf-report: interrupted; nothing half-written was left behind\n"  # built in a staging folder
