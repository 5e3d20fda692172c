"""Hostile input to ``aapf-export``: a run folder whose files are not what ``aapf-run`` wrote
(a time series cut mid-row, empty, with times that are not finite or do not increase, a column
missing, a summary that is not a JSON object or has no valid scenario, a Parquet file that is
not Parquet) is refused in one line naming the file and what is wrong, exit 2, and nothing is
written; an output beside devices, a device, a pipe or a folder is refused without creating a
file."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

from harness.cli.export import main as export_main
from harness.cli.run import main as run_main

PY = sys.executable
ROOT = Path(__file__).resolve().parent.parent
PM = "name: pm\nduration_s: 3\nmetrics: {window_start_s: 0}\nbackend: {type: point_mass}\n"
FORMATION = {
    "name": "duo", "duration_s": 3, "backend": {"type": "point_mass"},
    "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
    "controller": {"type": "linear_pid"}, "metrics": {"window_start_s": 0},
    "formation": {"datalink": {"rate_hz": 10, "latency_s": 0.1}},
    "followers": [{"name": "left", "controller": {"type": "linear_pid"},
                   "start": {"along_track_m": -20, "cross_track_m": -20}, "slot": {"along_m": -15, "cross_m": -15}}],
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Path]:
    base = tmp_path_factory.mktemp("runs")
    (base / "pm.yaml").write_text(PM)
    (base / "duo.yaml").write_text(json.dumps(FORMATION))
    out = {}
    for name, extra in (("csv", []), ("parquet", ["--format", "parquet"])):
        out[name] = base / name
        assert run_main([str(base / "pm.yaml"), "--out", str(out[name]), "--no-plots", "--quiet", *extra]) == 0
    out["formation"] = base / "formation"
    assert run_main([str(base / "duo.yaml"), "--out", str(out["formation"]), "--no-plots", "--quiet"]) in (0, 1)
    return out


def _lines(path: Path) -> list[str]:
    return path.read_text().split("\n")


def _set(path: Path, line: int, column: int, value: str) -> None:
    """Line ``line`` (1: the header) of a CSV with its ``column``-th value replaced."""
    lines = _lines(path)
    parts = lines[line - 1].split(",")
    parts[column] = value
    lines[line - 1] = ",".join(parts)
    path.write_text("\n".join(lines))


def _drop(path: Path, line: int, n: int) -> None:
    """Line ``line`` of a CSV without its last ``n`` values."""
    lines = _lines(path)
    lines[line - 1] = lines[line - 1].rsplit(",", n)[0]
    path.write_text("\n".join(lines))


def _col(path: Path, name: str) -> int:
    return _lines(path)[0].split(",").index(name)


def _summary(edit: Callable[[dict], object]) -> Callable[[Path], None]:
    def change(run: Path) -> None:
        data = json.loads((run / "summary.json").read_text())
        (run / "summary.json").write_text(json.dumps(edit(data)))
    return change


def _without(key: str) -> Callable[[dict], dict]:
    def edit(d: dict) -> dict:
        d.pop(key)
        return d
    return edit


def _scenario(**kw) -> Callable[[dict], dict]:
    def edit(d: dict) -> dict:
        d["scenario"].update(kw)
        return d
    return edit


TS = "timeseries.csv"
CASES: dict[str, tuple[Callable[[Path], None], str]] = {
    # the time series
    "cut mid-row": (lambda r: (r / TS).write_bytes((r / TS).read_bytes()[:-100]),
                    "line 122 is cut (47 of 70 values): the file ends mid-row, without a line end"),
    "header only": (lambda r: (r / TS).write_text(_lines(r / TS)[0] + "\n"), "no rows after the header"),
    "empty": (lambda r: (r / TS).write_text(""), "empty (no header line)"),
    "header cut": (lambda r: (r / TS).write_text(_lines(r / TS)[0][:50]), "line 1 is cut"),
    "a row short": (lambda r: _drop(r / TS, 8, 3), "line 8 has 67 values, the header 70"),
    "a row long": (lambda r: _set(r / TS, 9, 4, "1,2"), "line 9 has 71 values, the header 70"),
    "a blank line": (lambda r: _set(r / TS, 9, 0, "\n0.2"), "line 9 has 1 values, the header 70"),
    "rows missing at a line end": (lambda r: (r / TS).write_text("\n".join(_lines(r / TS)[:50]) + "\n"),
                                   "49 rows of the flight's 121 (3 s at 40 Hz, 121 updates)"),
    "time 1e308": (lambda r: _set(r / TS, 5, 0, "1e308"),
                   "line 5, time_s: past the flight's end (duration_s 3), got 1e+308"),
    "time inf": (lambda r: _set(r / TS, 5, 0, "inf"), "line 5, time_s: not a finite number, got inf"),
    "time empty (NaN)": (lambda r: _set(r / TS, 5, 0, ""), "line 5, time_s: not a finite number, got nan"),
    "time going back": (lambda r: _set(r / TS, 5, 0, "0.0"), "line 5, time_s: does not increase (0.0 after 0.05)"),
    "time repeated": (lambda r: _set(r / TS, 5, 0, "0.05"), "line 5, time_s: does not increase (0.05 after 0.05)"),
    "time negative": (lambda r: _set(r / TS, 2, 0, "-1"), "line 2, time_s: before the flight's start (0 s), got -1.0"),
    "a word for a number": (lambda r: _set(r / TS, 6, _col(r / TS, "uav_alt_m"), "abc"),
                            "line 6, column 'uav_alt_m': not a number, got 'abc'"),
    "a quoted value": (lambda r: _set(r / TS, 6, 3, '"1"'), "line 6: a quoted value"),
    "a position off the globe": (lambda r: _set(r / TS, 6, _col(r / TS, "uav_north_m"), "1e300"),
                                 "line 6, column 'uav_north_m': 1e+300 m is off the globe"),
    "a column missing": (lambda r: _set(r / TS, 1, _col(r / TS, "uav_alt_m"), "uav_alt"),
                         "no column 'uav_alt_m' (aapf-run writes it)"),
    "a column twice": (lambda r: _set(r / TS, 1, _col(r / TS, "throttle"), "time_s"),
                       "column 'time_s' appears twice in the header"),
    # the summary
    "summary a list": (_summary(lambda d: [d]), "summary.json': expected a JSON object, got a list"),
    "summary a number": (_summary(lambda d: 5), "summary.json': expected a JSON object, got a number"),
    "summary null": (_summary(lambda d: None), "summary.json': expected a JSON object, got null"),
    "summary not JSON": (lambda r: (r / "summary.json").write_text('{"status": '), "summary.json': not JSON"),
    "summary nested deep": (lambda r: (r / "summary.json").write_text("[" * 100000),
                            "summary.json': not JSON aapf-run wrote (nested too deeply)"),
    "summary not UTF-8": (lambda r: (r / "summary.json").write_bytes(b'{"a": "\xff"}'),
                          "summary.json': not UTF-8 text (byte 8)"),
    "scenario missing": (_summary(_without("scenario")), "summary.json': no scenario"),
    "scenario a list": (_summary(lambda d: {**d, "scenario": []}), "scenario: expected the scenario's object"),
    "scenario empty": (_summary(lambda d: {**d, "scenario": {}}),
                       "scenario: expected the scenario's object with its name"),
    "scenario invalid": (_summary(_scenario(duration_s=-1)),
                         "summary.json': scenario: duration_s: Input should be greater than 0, got -1"),
    "versions a list": (_summary(lambda d: {**d, "versions": [1]}), "versions: expected an object of version strings"),
    "status a number": (_summary(lambda d: {**d, "status": 3}), "status: expected a string, got a number"),
    "diverged at a word": (_summary(lambda d: {**d, "status": "diverged", "diverged_at_s": "soon"}),
                           "diverged_at_s: expected a finite number or null, got 'soon'"),
}


def _export_refused(capsys, run: Path, out: Path, needle: str) -> str:
    capsys.readouterr()
    assert export_main([str(run), "--acmi", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("aapf-export: error: "), err
    assert "Traceback" not in err and needle in err, err
    assert sorted(os.listdir(out.parent)) == [], os.listdir(out.parent)  # no recording, no temporary file
    return err.strip()


@pytest.mark.parametrize("case", list(CASES))
def test_a_corrupt_run_is_refused_in_one_line_and_nothing_is_written(runs, tmp_path, capsys, case):
    change, needle = CASES[case]
    run = tmp_path / "run"
    shutil.copytree(runs["csv"], run)
    change(run)
    (tmp_path / "out").mkdir()
    err = _export_refused(capsys, run, tmp_path / "out" / "flight.acmi", needle)
    culprit = "summary.json" if "summary" in case or "scenario" in case or "versions" in case or \
        "status" in case or "diverged" in case else TS
    assert repr(str(run / culprit)) in err, err  # the file, named in full


def test_a_corrupt_run_from_the_command_line_has_no_traceback(runs, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(runs["csv"], run)
    (run / "summary.json").write_text("[]")
    proc = subprocess.run([PY, "-m", "harness.cli.export", str(run), "--acmi"], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "expected a JSON object, got a list" in proc.stderr and not (run / "flight.acmi").exists()


PARQUET_CASES = {
    "not Parquet": (lambda p: p.write_text("hello"), "timeseries.parquet': not a Parquet file aapf-run wrote"),
    "a CSV named Parquet": (lambda p: p.write_text("time_s,x\n0,1\n"),
                            "timeseries.parquet': not a Parquet file aapf-run wrote"),
    "empty": (lambda p: p.write_bytes(b""), "timeseries.parquet': not a Parquet file aapf-run wrote"),
}


@pytest.mark.parametrize("case", list(PARQUET_CASES))
def test_a_parquet_file_that_is_not_parquet_is_refused(runs, tmp_path, capsys, case):
    change, needle = PARQUET_CASES[case]
    run = tmp_path / "run"
    shutil.copytree(runs["parquet"], run)
    change(run / "timeseries.parquet")
    (tmp_path / "out").mkdir()
    _export_refused(capsys, run, tmp_path / "out" / "f.acmi", needle)


def test_a_parquet_column_of_words_names_its_row(runs, tmp_path, capsys):
    import pandas as pd

    run = tmp_path / "run"
    shutil.copytree(runs["parquet"], run)
    frame = pd.read_parquet(run / "timeseries.parquet")
    frame["uav_alt_m"] = frame["uav_alt_m"].astype(str)
    frame.loc[3, "uav_alt_m"] = "high"
    frame.to_parquet(run / "timeseries.parquet")
    (tmp_path / "out").mkdir()
    _export_refused(capsys, run, tmp_path / "out" / "f.acmi", "row 4, column 'uav_alt_m': not a number, got 'high'")


FORMATION_CASES = {
    "leader cut": (lambda r: (r / "leader.csv").write_bytes((r / "leader.csv").read_bytes()[:-7]),
                   "leader.csv': line 122 is cut"),
    "leader without its course": (lambda r: _set(r / "leader.csv", 1, _col(r / "leader.csv", "course_deg"), "c"),
                                  "leader.csv': no column 'course_deg'"),
    "a follower's time series cut": (lambda r: (r / "follower_1" / TS).write_bytes(
        (r / "follower_1" / TS).read_bytes()[:-3]), "follower_1/timeseries.csv': line 122 is cut"),
    "a follower's summary a list": (lambda r: (r / "follower_1" / "summary.json").write_text("[]"),
                                    "follower_1/summary.json': expected a JSON object, got a list"),
    "followers a number": (_summary(lambda d: {**d, "followers": 2}), "followers: expected a list of the scenario's 1"),
    "a follower folder outside": (_summary(lambda d: {**d, "followers": [{**d["followers"][0], "folder": "../x"}]}),
                                  "followers.0.folder: expected follower_<i>, got '../x'"),
    "a follower too many": (_summary(lambda d: {**d, "followers": d["followers"] * 2}),
                            "followers: expected a list of the scenario's 1 followers, got 2 entries"),
}


def test_a_whole_formation_exports(runs, tmp_path, capsys):
    assert export_main([str(runs["formation"]), "--acmi", str(tmp_path / "f.acmi")]) == 0
    assert (tmp_path / "f.acmi").read_text().startswith("FileType=text/acmi/tacview")


@pytest.mark.parametrize("case", list(FORMATION_CASES))
def test_a_corrupt_formation_is_refused_in_one_line(runs, tmp_path, capsys, case):
    change, needle = FORMATION_CASES[case]
    run = tmp_path / "run"
    shutil.copytree(runs["formation"], run)
    change(run)
    (tmp_path / "out").mkdir()
    _export_refused(capsys, run, tmp_path / "out" / "f.acmi", needle)


# --- where the recording goes ------------------------------------------------------------------


def test_a_recording_is_never_created_beside_devices(runs, tmp_path, capsys):
    for out, needle in (("/dev/null.acmi", "'/dev/null.acmi' is in /dev, a folder of devices and kernel files"),
                        ("/proc/self/x.acmi", "is in /proc, a folder of devices and kernel files"),
                        ("/sys/x.acmi", "is in /sys")):
        capsys.readouterr()
        assert export_main([str(runs["csv"]), "--acmi", out, "--force"]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and needle in err and "Traceback" not in err, err
        assert not os.path.lexists(out)
    link = tmp_path / "devlink"
    link.symlink_to("/dev")
    assert export_main([str(runs["csv"]), "--acmi", str(link / "null.acmi")]) == 2  # through a link, too
    assert "is in /dev" in capsys.readouterr().err and not os.path.lexists("/dev/null.acmi")


def test_a_device_a_pipe_or_a_folder_as_the_recording_is_refused(runs, tmp_path, capsys):
    fifo = tmp_path / "pipe.acmi"
    os.mkfifo(fifo)
    folder = tmp_path / "dir.acmi"
    folder.mkdir()
    beside_a_file = tmp_path / "notes.txt"
    beside_a_file.write_text("notes")
    for out, needle in ((fifo, "is not a regular file (a device or a pipe); it is not written"),
                        (folder, "is a folder, not a file"),
                        (beside_a_file / "x.acmi", "notes.txt' is not a folder")):
        for force in ([], ["--force"]):
            capsys.readouterr()
            assert export_main([str(runs["csv"]), "--acmi", str(out), *force]) == 2
            err = capsys.readouterr().err
            assert err.count("\n") == 1 and needle in err and "Traceback" not in err, err
    assert sorted(os.listdir(tmp_path)) == ["dir.acmi", "notes.txt", "pipe.acmi"]
    assert os.listdir(folder) == []
