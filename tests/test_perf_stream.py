"""``aapf-run`` writes ``timeseries.csv`` while the run flies (harness/outputs/stream.py): the
same bytes as writing it after the run, for whole runs, diverged runs and runs whose rows end
between two notifications; a writer that fails leaves the file to the parent; an interrupted
run leaves no writer behind."""

import os
from pathlib import Path

import pytest
from _point_mass_scenario import BASE as _POINT_MASS_BASE

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.config import scenario_from_dict
from harness.outputs import stream
from harness.outputs.files import timeseries_to_csv

pytestmark = pytest.mark.skipif(not stream.available(), reason="the stream writer forks (POSIX)")

ROOT = Path(__file__).resolve().parent.parent

# 30 s: 1201 updates, a notification every 6 rows (the diverged case relies on it)
BASE = {**_POINT_MASS_BASE, "duration_s": 30}


def _streamed(scenario, path: Path, progress=None):
    sink = stream.CsvStream(path)
    result = api.run(scenario, backend=FakeBackend(sim_rate_hz=scenario.sim_rate_hz), log_sink=sink,
                     progress=progress)
    assert sink.finished and sink.wait()
    return result


@pytest.mark.parametrize("changes", [
    {},  # every row, notified 200 times
    {"duration_s": 0.05, "gusts": []},  # two rows: notified once, then the final count
    # stops at 7.3 s (airspeed under 25 m/s for 7.3 s), between two notifications, the last row half NaN
    {"divergence": {"stall_airspeed_mps": 25, "stall_time_s": 7.3}},
    {"controller": {"type": "linear_pid"}},  # another controller, other term columns
], ids=["whole", "two-rows", "diverged", "baseline"])
@pytest.mark.parametrize("min_rows", [1, 100, stream._MIN_ROWS], ids=["per-notice", "blocks", "default"])
def test_the_streamed_csv_is_the_csv_written_after_the_run(tmp_path, monkeypatch, changes, min_rows):
    monkeypatch.setattr(stream, "_MIN_ROWS", min_rows)  # the forked writer inherits it
    spec = {**BASE, **changes}
    if "controller" in changes:
        spec["controller"] = changes["controller"]
    sc = scenario_from_dict(spec)
    result = _streamed(sc, tmp_path / "streamed.csv")
    timeseries_to_csv(result.data, tmp_path / "after.csv", result.columns)
    assert (tmp_path / "streamed.csv").read_bytes() == (tmp_path / "after.csv").read_bytes()
    if "divergence" in changes:
        assert result.divergence is not None and 0 < result.divergence.time_s < sc.duration_s
        assert len(result.data) % 6 not in (0, 1)  # not on a notification (every 1201 // 200 = 6 rows)
    # the run itself is the run without the stream, bit for bit
    plain = api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz))
    assert plain.data.tobytes() == result.data.tobytes() and plain.columns == result.columns


def test_the_cli_streams_the_jsbsim_csv_it_would_write_after_the_run(tmp_path):
    from harness.cli.run import main

    scenario = ROOT / "scenarios" / "combined.yaml"
    sets = {"duration_s": 75, "expect": {}}  # both gusts start (50 s) and reverse (70 s)
    assert main([str(scenario), "--out", str(tmp_path / "cli"), "--quiet", "--no-plots",
                 *[a for k, v in sets.items() for a in ("--set", f"{k}={v}")]]) == 0
    res = api.run(api.load(scenario, sets))
    api.write(res, tmp_path / "ref", plots=False)
    for name in ("timeseries.csv", "summary.json"):
        assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "ref" / name).read_bytes(), name


def test_a_failing_writer_leaves_the_file_to_the_parent(tmp_path, monkeypatch, capsys):
    from harness.cli.run import main
    from harness.outputs import files

    parent = os.getpid()
    real = files.csv_rows

    def broken_in_the_writer(values):
        if os.getpid() != parent:
            raise OSError(28, "No space left on device")
        return real(values)

    monkeypatch.setattr(files, "csv_rows", broken_in_the_writer)
    sc = scenario_from_dict(BASE)
    sink = stream.CsvStream(tmp_path / "x.csv")
    api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz), log_sink=sink)
    assert not sink.wait()  # the writer said it failed
    # the CLI then writes the file itself: complete and the same bytes
    short = ROOT / "scenarios" / "lateral.yaml"
    sets = ["--set", "duration_s=3", "--set", "gusts=[]", "--set", "expect={}"]
    assert main([str(short), "--out", str(tmp_path / "cli"), "--quiet", "--no-plots", *sets]) == 0
    res = api.run(api.load(short, {"duration_s": 3, "gusts": [], "expect": {}}))
    timeseries_to_csv(res.data, tmp_path / "ref.csv", res.columns)
    assert (tmp_path / "cli" / "timeseries.csv").read_bytes() == (tmp_path / "ref.csv").read_bytes()


def test_an_interrupted_run_stops_its_writer(tmp_path):
    sc = scenario_from_dict(BASE)
    sink = stream.CsvStream(tmp_path / "x.csv")

    def interrupt(done, total):
        if done > total // 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz), log_sink=sink, progress=interrupt)
    assert not sink.finished
    pid = sink._pid
    sink.cancel()
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)  # killed and reaped
    assert not sink.wait()
    sink.cancel()  # idempotent


def test_a_log_too_large_for_memory_is_a_memory_error_and_forks_nothing(tmp_path):
    sink = stream.CsvStream(tmp_path / "x.csv")
    with pytest.raises(MemoryError):  # as bytearray() raises it: aapf-run reports duration_s in one line
        sink.open(1 << 50, 72, ("time_s",) * 72, lambda rows, start: rows)
    assert sink._pid is None and not (tmp_path / "x.csv").exists()
