"""aapf-bench end to end: the shipped suite's --quick race, a rerun's bytes, --resume, refusals."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from harness.bench import load_suite, quick_suite, run_race
from harness.bench.suite import SuiteError, suite_from_dict

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "suites" / "gusttrack.yaml"
OUTPUTS = ("leaderboard.csv", "leaderboard.md")

pytestmark = pytest.mark.xdist_group("bench")


def _tiny(tmp_path: Path):
    """Three entries, one aircraft, two families of two cases: a race in seconds on the point mass."""
    data = yaml.safe_load(SHIPPED.read_text())
    data["aircraft"] = ["zagi"]
    data["entries"] = [e for e in data["entries"] if e["name"] in ("aapf_paper", "linear_pid", "symmetric_apf")]
    data["budget"]["trials"] = 3
    data["training"]["cases"] = data["training"]["cases"][:2]
    fams = data["test"]["families"]
    data["test"]["families"] = {"gust_amplitude": fams["gust_amplitude"], "gust_direction": fams["gust_direction"]}
    data["test"]["bounds"] = {}
    for f in data["test"]["families"].values():
        f["cases"] = f["cases"][:3]
    data["robustness"] = {"samples": 2, "cases": ["gust_amplitude/lateral 4 m/s"]}
    data["sensing"] = {"levels_m": [1.0], "seeds": [1], "cases": ["gust_direction/headwind 4 m/s"]}
    data["bootstrap"] = 200
    return suite_from_dict(data, root=SHIPPED.parent, name="tiny", path=SHIPPED)


def test_the_shipped_suites_quick_race_runs_end_to_end(tmp_path):
    out = tmp_path / "race"
    p = subprocess.run([sys.executable, "-m", "harness.cli.bench", str(SHIPPED), "--out", str(out), "--quick",
                        "--backend", "point_mass", "--workers", "2", "--quiet"], capture_output=True, text=True,
                       cwd=ROOT, timeout=600)
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((out / "leaderboard.csv").open()))
    suite = quick_suite(load_suite(SHIPPED))
    assert len(rows) == len(suite.entries) * (len(suite.train) + len(suite.test) + 2 + 2)  # + gains, noise
    assert {r["split"] for r in rows} == {"train", "test"}
    tuned = {r["entry"]: int(r["tune_trials"]) for r in rows}
    assert tuned["aapf_paper"] == 0 and {v for k, v in tuned.items() if k != "aapf_paper"} == {2}
    md = (out / "leaderboard.md").read_text()
    assert "## The question" in md and "## Budget: equal by construction" in md
    for e in suite.entries:
        scenario = yaml.safe_load((out / "entries" / f"{e.name}.yaml").read_text())
        assert scenario["controller"]["type"] == e.controller["type"]


def test_a_rerun_writes_the_same_bytes_and_resume_flies_nothing_twice(tmp_path):
    suite = _tiny(tmp_path)
    a = run_race(suite, tmp_path / "a", workers=2, backend="point_mass")
    b = run_race(suite, tmp_path / "b", workers=0, backend="point_mass")
    for name in OUTPUTS:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    for e in suite.entries:
        assert (tmp_path / "a" / "entries" / f"{e.name}.yaml").read_bytes() == (
            tmp_path / "b" / "entries" / f"{e.name}.yaml").read_bytes()
    assert a.runs == b.runs and a.failed == 0
    before = (tmp_path / "a" / "runs.csv").read_bytes()
    with pytest.raises(SuiteError, match="holds a race already; use --resume"):
        run_race(suite, tmp_path / "a", workers=0, backend="point_mass")
    c = run_race(suite, tmp_path / "a", workers=0, backend="point_mass", resume=True)
    assert (tmp_path / "a" / "runs.csv").read_bytes() == before  # every run was there: none flown again
    assert c.tuned == a.tuned


def test_an_interrupted_race_resumes_from_what_finished(tmp_path, monkeypatch):
    suite = _tiny(tmp_path)
    out = tmp_path / "r"
    import harness.bench.race as race

    real = race._evaluate

    def stop(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(race, "_evaluate", stop)
    res = run_race(suite, out, workers=0, backend="point_mass")
    assert res.interrupted and not (out / "leaderboard.csv").exists()
    done = {p.name for p in (out / "tunes").iterdir()}
    assert done == {"linear_pid", "symmetric_apf"}  # the tunes finished before the stop are kept
    monkeypatch.setattr(race, "_evaluate", real)
    res = run_race(suite, out, workers=0, backend="point_mass", resume=True)
    assert not res.interrupted and (out / "leaderboard.csv").exists()
    assert all(t["finished"] == 3 for t in res.tuned.values())


def test_an_out_holding_foreign_files_is_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(SuiteError, match="holds 'notes.txt', which aapf-bench did not write"):
        run_race(_tiny(tmp_path), tmp_path, workers=0, backend="point_mass", resume=True)
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_the_reproduction_report_opens_with_the_committed_leaderboards_answer():
    from harness.report.leaderboard import CLOSE, OPEN, answer_lines, section

    folder = ROOT / "docs" / "reproduction"
    board = (folder / "leaderboard" / "leaderboard.md").read_text()
    report = (folder / "README.md").read_text()
    lines = answer_lines(board)
    assert lines and lines[0].startswith("**")  # the rule's verdict opens the answer
    assert section(folder).rstrip("\n") in report  # quoted as it is: make leaderboard keeps it so
    assert report.index(OPEN) < report.index("## Claims, as measured") and CLOSE in report


def test_the_report_block_is_spliced_once_and_replaced_in_place(tmp_path):
    from harness.report.leaderboard import OPEN, section, splice

    report = "# Title\n\nintro\n\n## Claims, as measured\n\ntext\n"
    once = splice(report, section(tmp_path))  # no leaderboard here: the block says how to make one
    assert "make leaderboard" in once and once.index(OPEN) < once.index("## Claims")
    (tmp_path / "leaderboard").mkdir()
    (tmp_path / "leaderboard" / "leaderboard.md").write_text("x\n<!-- answer -->\n**No.** because.\n<!-- /answer -->\n")
    twice = splice(once, section(tmp_path))
    assert twice.count(OPEN) == 1 and "**No.** because." in twice and "make leaderboard" not in twice
    assert twice.endswith("## Claims, as measured\n\ntext\n")


def test_cost_json_adds_each_call_of_a_resumed_race(tmp_path):
    import json

    from harness.bench.render import cost_text

    path = tmp_path / "cost.json"
    path.write_text(cost_text(path, 100.0, 180.0, 2, 10, 5))
    path.write_text(cost_text(path, 10.0, 9.0, 1, 10, 5))
    cost = json.loads(path.read_text())
    assert (cost["total_wall_s"], cost["total_cpu_s"]) == (110.0, 189.0)
    assert [c["workers"] for c in cost["calls"]] == [2, 1]
    path.write_text("[1, 2]")  # not ours, or broken: this call alone
    assert json.loads(cost_text(path, 1.0, 1.0, 1, 1, 1))["total_wall_s"] == 1.0


@pytest.mark.parametrize("entry", ["linear_pid_air", "aapf_escapes_air", "aapf_paper"])
def test_a_committed_entry_flies_its_leaderboard_row_again(entry):
    """The committed leaderboard is what the race flew: an entry's scenario file (its controller
    on the first test case, first aircraft) gives that row's figures to the CSV's 6 digits."""
    from harness import api

    board = ROOT / "docs" / "reproduction" / "leaderboard"
    rows = list(csv.DictReader((board / "leaderboard.csv").open()))
    suite = load_suite(SHIPPED)
    first = suite.test[0]
    row = next(r for r in rows if r["entry"] == entry and r["aircraft"] == first.aircraft and r["split"] == "test"
               and r["case"] == first.label and r["condition"] == "nominal" and int(r["seed"]) == first.seed)
    summary = api.run(board / "entries" / f"{entry}.yaml").summary
    for key in ("rms_error_3d_m", "max_error_3d_m"):
        assert f"{summary[key]:.6g}" == row[key], key
    assert summary["regime"] == row["regime"]


def test_a_race_on_a_dask_cluster_writes_the_local_races_bytes(tmp_path):
    """--scheduler: the tunes and flights as tasks on a cluster's worker processes (a task runs
    in a worker's thread: no signal handler may be set there, and the command's pid is not the
    worker's parent); the leaderboard is the local race's, byte for byte."""
    distributed = pytest.importorskip("distributed")
    suite = _tiny(tmp_path)
    local = run_race(suite, tmp_path / "local", workers=0, backend="point_mass")
    with distributed.LocalCluster(n_workers=1, processes=True, threads_per_worker=1, dashboard_address=":0") as cl:
        on_dask = run_race(suite, tmp_path / "dask", scheduler=cl.scheduler_address, backend="point_mass")
        with distributed.Client(cl) as client:
            assert len(client.scheduler_info()["workers"]) == 1  # the worker lived through it
    for name in OUTPUTS:
        assert (tmp_path / "local" / name).read_bytes() == (tmp_path / "dask" / name).read_bytes(), name
    assert on_dask.runs == local.runs and on_dask.failed == 0 and on_dask.tuned == local.tuned
