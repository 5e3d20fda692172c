"""Sweep files: validation, expansion (cases, grid, random, LHS), run_id, the CSV format.

Nothing here flies; see test_sweep_run.py for execution.
"""

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from harness import sweep
from harness.cli.sweep import main as sweep_main
from harness.metrics.keys import summary_keys
from harness.sweep import SweepError, expand

ROOT = Path(__file__).resolve().parent.parent
GAINS = ("alpha", "beta", "gamma", "epsilon", "delta_ix1", "delta_ix2", "delta_iy", "delta_iz",
         "delta_dx1", "delta_dx2", "delta_dy", "delta_dz")

BASE = {
    "name": "base",
    "duration_s": 20,
    "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -10, "cross_track_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 10, "beta": 10, "gamma": 1, "delta_iy": 1, "delta_iz": 1, "delta_dy": 10, "delta_dz": 10},
    "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 3, "length_m": 30, "start_s": 10}],
    "metrics": {"window_start_s": 5},
}


@pytest.fixture
def base(tmp_path):
    p = tmp_path / "scen" / "base.yaml"
    p.parent.mkdir()
    p.write_text(yaml.safe_dump(BASE))
    return p


def _sweep(tmp_path, body: dict, name="s") -> Path:
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump({"base": "scen/base.yaml", **body}, sort_keys=False))
    return p


# --- expansion ------------------------------------------------------------------------------


def test_grid_is_the_cartesian_product_last_key_fastest(tmp_path, base):
    p = _sweep(tmp_path, {"grid": {"controller.gamma": [0.1, 1, 10], "seed": [0, 1]}})
    runs = expand(p)
    assert len(runs) == 6
    assert [(r.params["controller.gamma"], r.params["seed"]) for r in runs] == [
        (0.1, 0), (0.1, 1), (1, 0), (1, 1), (10, 0), (10, 1)]
    for r in runs:  # the value reached the validated scenario
        assert r.scenario.controller.gamma == r.params["controller.gamma"]
        assert r.scenario.seed == r.params["seed"]
    assert [r.index for r in runs] == list(range(6))
    assert len({r.run_id for r in runs}) == 6
    assert runs[0].label == "gamma=0.1 seed=0"


def test_set_applies_to_every_run_and_a_case_overrides_it(tmp_path, base):
    p = _sweep(tmp_path, {"set": {"controller.gamma": 5, "duration_s": 15},
                          "cases": [{"label": "A", "set": {"controller.delta_iy": 0.5}},
                                    {"label": "B", "set": {"controller.gamma": 2}}]})
    a, b = expand(p)
    assert (a.label, b.label) == ("A", "B")
    assert a.scenario.controller.gamma == 5 and a.scenario.controller.delta_iy == 0.5
    assert b.scenario.controller.gamma == 2 and b.scenario.controller.delta_iy == 1  # base value kept
    assert a.scenario.duration_s == b.scenario.duration_s == 15
    # Only what varies is a parameter (a column); `set` is not.
    assert a.params == {"controller.delta_iy": 0.5} and b.params == {"controller.gamma": 2}


def test_cases_times_grid_times_random_nest_in_that_order(tmp_path, base):
    p = _sweep(tmp_path, {
        "cases": [{"label": "A", "set": {"controller.gamma": 1}}, {"label": "B", "set": {"controller.gamma": 10}}],
        "grid": {"seed": [0, 1, 2]},
        "random": {"n": 2, "seed": 3, "params": {"controller.delta_dy": {"min": 0, "max": 5}}},
    })
    runs = expand(p)
    assert len(runs) == 2 * 3 * 2
    assert [r.label for r in runs] == ["A"] * 6 + ["B"] * 6  # the case label, whatever else varies
    assert [r.params["seed"] for r in runs[:6]] == [0, 0, 1, 1, 2, 2]
    draws = [r.params["controller.delta_dy"] for r in runs]
    assert draws[:2] == draws[2:4] == draws[6:8]  # the same samples under every case and grid point
    assert draws[0] != draws[1]
    assert len({r.run_id for r in runs}) == 12


def test_random_uniform_is_seeded_bounded_and_typed(tmp_path, base):
    body = {"random": {"n": 300, "seed": 11, "params": {
        "controller.gamma": {"min": 0.01, "max": 100, "scale": "log"},
        "controller.delta_iy": {"min": 2, "max": 4},
        "seed": {"min": 0, "max": 9, "integer": True},
        "controller.x_form": {"choices": ["printed", "normalized"]},
    }}}
    runs = expand(_sweep(tmp_path, body))
    again = expand(_sweep(tmp_path, body, name="again"))
    other = expand(_sweep(tmp_path, {"random": dict(body["random"], seed=12)}, name="other"))
    vals = [r.params for r in runs]
    assert vals == [r.params for r in again]
    assert vals != [r.params for r in other]
    g = [v["controller.gamma"] for v in vals]
    assert all(0.01 <= x <= 100 for x in g)
    # Log-uniform: log10(gamma) is uniform on [-2, 2]; a quarter of the samples in each decade pair.
    assert abs(sum(x < 1 for x in g) / len(g) - 0.5) < 0.1
    assert abs(sum(x < 0.1 for x in g) / len(g) - 0.25) < 0.08
    assert all(2 <= v["controller.delta_iy"] <= 4 for v in vals)
    seeds = [v["seed"] for v in vals]
    assert all(isinstance(s, int) for s in seeds) and set(seeds) == set(range(10))
    assert {v["controller.x_form"] for v in vals} == {"printed", "normalized"}


def test_latin_hypercube_puts_one_sample_in_each_stratum(tmp_path, base):
    n = 16
    runs = expand(_sweep(tmp_path, {"random": {"n": n, "seed": 5, "method": "lhs", "params": {
        "controller.delta_iy": {"min": 0, "max": 1}, "controller.delta_dy": {"min": 0, "max": 1},
        "controller.gamma": {"min": 0.1, "max": 10, "scale": "log"}}}}))
    for key in ("controller.delta_iy", "controller.delta_dy"):
        strata = sorted(int(r.params[key] * n) for r in runs)
        assert strata == list(range(n)), key
    strata = sorted(int((math.log10(r.params["controller.gamma"]) + 1) / 2 * n) for r in runs)
    assert strata == list(range(n))
    # ... and the strata of two parameters are not paired in the same order.
    assert [int(r.params["controller.delta_iy"] * n) for r in runs] != \
        [int(r.params["controller.delta_dy"] * n) for r in runs]


def test_base_is_relative_to_the_sweep_file_folder_not_the_cwd(tmp_path, base, monkeypatch):
    p = _sweep(tmp_path, {"grid": {"seed": [0]}})
    monkeypatch.chdir(base.parent)  # from here "scen/base.yaml" does not exist
    assert expand(p)[0].scenario.name == "base"
    # A dict sweep (Python API) takes a relative base from root, by default the CWD.
    monkeypatch.chdir(tmp_path)
    assert len(expand({"base": "scen/base.yaml", "grid": {"seed": [0, 1]}})) == 2


# --- the paper's tables -------------------------------------------------------------------

# Transcribed from docs/equations.md ("Gains used in the paper"), order alpha, beta, gamma,
# epsilon, then the table's four deltas; the other channel's gains as the table's caption says.
TABLE2 = {  # dIy, dIz, dDy, dDz; all delta_x = 0
    "P 1a": (10, 10, 0.01, 0.3, 0, 0, 0, 0), "P 1b": (10, 10, 1, 0.3, 0, 0, 0, 0),
    "P 1c": (10, 10, 10, 0.3, 0, 0, 0, 0), "PI 2a": (10, 10, 1, 0.3, 0.1, 0.1, 0, 0),
    "PI 2b": (10, 10, 1, 0.3, 1, 1, 0, 0), "PI 2c": (10, 10, 1, 0.3, 10, 10, 0, 0),
    "PID 3a": (10, 10, 1, 0.3, 1, 1, 0.1, 0.1), "PID 3b": (10, 10, 1, 0.3, 1, 1, 1, 1),
    "PID 3c": (10, 10, 1, 0.3, 1, 1, 10, 10),
}
TABLE3 = {  # dIx1, dIx2, dDx1, dDx2; lateral I and D as in 9(3c): dIy = dIz = 1, dDy = dDz = 10
    "P 1a": (0.1, 0.1, 10, 0.3, 0, 0, 0, 0), "P 1b": (1, 1, 10, 0.3, 0, 0, 0, 0),
    "P 1c": (10, 10, 10, 0.3, 0, 0, 0, 0), "PI 2a": (1, 1, 10, 0.3, 0.1, 0.1, 0, 0),
    "PI 2b": (1, 1, 10, 0.3, 1, 1, 0, 0), "PI 2c": (1, 1, 10, 0.3, 10, 10, 0, 0),
    "PID 3a": (1, 1, 10, 0.3, 1, 1, 0.1, 0.1), "PID 3b": (1, 1, 10, 0.3, 1, 1, 1, 1),
    "PID 3c": (1, 1, 10, 0.3, 1, 1, 10, 10),
}


def _expected(table: str, row: tuple) -> dict:
    a, b, g, e, d1, d2, d3, d4 = row
    out = dict(alpha=a, beta=b, gamma=g, epsilon=e)
    if table == "table2":
        out.update(delta_iy=d1, delta_iz=d2, delta_dy=d3, delta_dz=d4, delta_ix1=0, delta_ix2=0, delta_dx1=0,
                   delta_dx2=0)
    else:
        out.update(delta_ix1=d1, delta_ix2=d2, delta_dx1=d3, delta_dx2=d4, delta_iy=1, delta_iz=1, delta_dy=10,
                   delta_dz=10)
    return out


@pytest.mark.parametrize("table,expected,base_name", [("table2", TABLE2, "lateral"),
                                                       ("table3", TABLE3, "longitudinal")])
def test_table_sweeps_hold_the_decoded_rows_independent_of_the_base_gains(tmp_path, table, expected, base_name):
    src = ROOT / "sweeps" / f"{table}.yaml"
    base_file = ROOT / "scenarios" / f"{base_name}.yaml"
    if not base_file.is_file():
        pytest.skip(f"{base_file} not there yet")
    runs = expand(src)
    assert [r.label for r in runs] == list(expected)
    for r in runs:
        got = r.scenario.controller.gains_dict()
        assert got == _expected(table, expected[r.label]), r.label
        assert set(r.params) == {f"controller.{k}" for k in GAINS}  # every gain set by the row itself
    assert runs[0].scenario.name == base_name
    # The same table on a base file whose gains are all different gives the same controllers.
    raw = yaml.safe_load(base_file.read_text())
    raw["controller"] = {"type": "aapf_pid", **{k: 7.0 for k in GAINS}}
    (tmp_path / "scenarios").mkdir()
    (tmp_path / "scenarios" / base_file.name).write_text(yaml.safe_dump(raw))
    (tmp_path / "sweeps").mkdir()
    (tmp_path / "sweeps" / src.name).write_text(src.read_text())
    moved = expand(tmp_path / "sweeps" / src.name)
    assert [m.scenario.controller for m in moved] == [r.scenario.controller for r in runs]


def test_grid_lateral_is_a_64_run_grid():
    runs = expand(ROOT / "sweeps" / "grid_lateral.yaml")
    assert len(runs) == 64 and len({r.run_id for r in runs}) == 64
    assert set(runs[0].params) == {"controller.gamma", "controller.delta_iy", "controller.delta_dy"}


# --- run_id ---------------------------------------------------------------------------------

_IDS_SCRIPT = textwrap.dedent("""
    import json, sys
    from harness.sweep import expand
    print(json.dumps({p: [r.run_id for r in expand(p)] for p in sys.argv[1:]}))
""")


def test_run_id_is_stable_across_fresh_interpreters(tmp_path, base):
    rnd = _sweep(tmp_path, {"random": {"n": 5, "seed": 2, "method": "lhs", "params": {
        "controller.gamma": {"min": 0.01, "max": 10, "scale": "log"}}}}, name="rnd")
    paths = [str(ROOT / "sweeps" / "table2.yaml"), str(rnd)]
    outs = []
    for hashseed in ("1", "2"):  # different str hashing: nothing may depend on set/dict hash order
        proc = subprocess.run([sys.executable, "-c", _IDS_SCRIPT, *paths], capture_output=True, text=True,
                              cwd=tmp_path, env={"PYTHONHASHSEED": hashseed, "PATH": "/usr/bin:/bin"})
        assert proc.returncode == 0, proc.stderr
        outs.append(json.loads(proc.stdout))
    here = {p: [r.run_id for r in expand(p)] for p in paths}
    assert outs[0] == outs[1] == here
    assert all(len(i) == 16 and int(i, 16) >= 0 for ids in here.values() for i in ids)


def test_run_id_follows_the_scenario_and_the_label(tmp_path, base):
    runs = expand(_sweep(tmp_path, {"cases": [
        {"label": "A", "set": {"controller.gamma": 1}},
        {"label": "B", "set": {"controller.gamma": 1}},  # same scenario, another label: another run
        {"label": "C", "set": {"controller.gamma": 1.5}}]}))
    a, b, c = runs
    assert a.scenario.hash() == b.scenario.hash() != c.scenario.hash()
    assert len({a.run_id, b.run_id, c.run_id}) == 3
    assert a.run_id == sweep.run_id_for("A", a.scenario)
    # A default written out explicitly is the same scenario, hence the same run id.
    explicit = expand(_sweep(tmp_path, {"cases": [{"label": "A", "set": {"controller.gamma": 1,
                                                                           "controller.epsilon": 0.3}}]}, "e"))
    assert explicit[0].run_id == a.run_id


# --- validation -----------------------------------------------------------------------------


@pytest.mark.parametrize("body,needle", [
    ({"bogus": 1}, "bogus: unknown key"),
    ({"grid": {"controller.gamma": 1}}, "grid.controller.gamma: Input should be a valid list, got 1"),
    ({"grid": {"controller.gamma": []}}, "controller.gamma: needs at least one value"),
    ({"grid": {"controller.gamma": [1, 2], "controller.gama": [1]}},
     "run 0 (gamma=1 gama=1): controller.gama: unknown key"),
    ({"grid": {"controller.gamma": [1, -2]}}, "run 1 (gamma=-2): controller.gamma"),
    ({"cases": [{"label": "ok", "set": {}}, {"label": "bad", "set": {"duration_s": -1}}]}, "case 'bad': duration_s"),
    ({"cases": [{"label": "A"}, {"label": "A"}]}, "cases.1.label: repeats cases.0.label"),
    ({"cases": [{"label": "A", "set": {"seed": 1}}], "grid": {"seed": [1, 2]}}, "also varied in cases"),
    ({"grid": {"controller": [{}]}, "random": {"n": 2, "params": {"controller.gamma": {"min": 1, "max": 2}}}},
     "also varied in grid"),
    ({"random": {"n": 2, "params": {"controller.gamma": {"min": 0, "max": 2, "scale": "log"}}}}, "log needs min > 0"),
    ({"random": {"n": 0, "params": {"seed": {"min": 0, "max": 2}}}}, "random.n"),
    ({"random": {"n": 2, "params": {"seed": {"min": 3, "max": 2}}}}, "min must not exceed max"),
    ({"grid": {"seed": [1, 1]}}, "the same run as run 0"),
    ({"grid": {"controller..gamma": [1]}}, "bad dotted path"),
    ({"base": "nowhere.yaml"}, "base: no such scenario file"),
])
def test_bad_sweeps_fail_up_front_with_one_line_naming_the_field(tmp_path, base, capsys, body, needle):
    p = _sweep(tmp_path, body)
    with pytest.raises(SweepError) as err:
        expand(p)
    assert needle in str(err.value)
    assert "\n" not in str(err.value)
    # The CLI: exit 2, the same line, nothing written.
    assert sweep_main([str(p), "--backend", "fake", "--out", str(tmp_path / "o.csv"), "--quiet"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and lines[0].startswith("aapf-sweep: error: ")
    assert not (tmp_path / "o.csv").exists()



@pytest.mark.parametrize("body,message", [
    ({"cases": [{"label": "A"}, {"label": "A"}]}, "cases.1.label: repeats cases.0.label, got 'A'"),
    ({"random": {"n": 2, "params": {"seed": {"min": 3, "max": 2}}}},
     "random.params.seed: min must not exceed max, got min=3 max=2"),
    ({"cases": [{"label": "A", "set": {"seed": 1}}], "grid": {"seed": [1, 2]}},
     "grid: 'seed' is also varied in cases ('seed'); vary a path in one block only"),
])
def test_a_message_that_names_its_value_is_not_followed_by_the_whole_input(tmp_path, base, body, message):
    with pytest.raises(SweepError) as err:
        expand(_sweep(tmp_path, body))
    assert str(err.value) == message

def test_all_invalid_runs_are_counted_in_the_message(tmp_path, base):
    p = _sweep(tmp_path, {"grid": {"controller.gamma": [-1, -2, 1]}})
    with pytest.raises(SweepError, match=r"\(2 of 3 runs invalid\)"):
        expand(p)


def test_cli_bad_input_has_no_traceback(tmp_path, base):
    p = tmp_path / "broken.yaml"
    p.write_text("base: scen/base.yaml\ngrid: {seed: [1, 2\n")
    for args in ([str(p)], [str(tmp_path / "missing.yaml")], [str(p), "--workers", "x"]):
        proc = subprocess.run([sys.executable, "-m", "harness.cli.sweep", *args], capture_output=True, text=True)
        assert proc.returncode == 2, proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr, proc.stderr


def test_dry_run_lists_every_run(tmp_path, base, capsys):
    p = _sweep(tmp_path, {"grid": {"controller.gamma": [1, 2], "seed": [0, 1]}})
    assert sweep_main([str(p), "--dry-run"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].split("\t") == ["run_id", "label", "controller.gamma", "seed"]
    assert [ln.split("\t")[0] for ln in lines[1:]] == [r.run_id for r in expand(p)]


# --- columns and the CSV ----------------------------------------------------------------------


def test_columns_are_fixed_up_front_from_the_largest_gust_event_count(tmp_path, base):
    p = _sweep(tmp_path, {"grid": {"gusts.0.reverse_s": [None, 15]}})
    runs = expand(p)
    assert [len(r.scenario.gust_event_times_s()) for r in runs] == [1, 2]
    cols = sweep.columns_for(runs)
    assert cols[:3] == ["run_id", "label", "gusts.0.reverse_s"]
    assert cols[-4:] == ["status", "regime", "message", "wall_s"]
    assert summary_keys(2) <= set(cols)
    assert len(cols) == len(set(cols))


def test_torn_last_line_is_dropped_and_a_bad_middle_line_is_an_error(tmp_path):
    cols = ["run_id", "label", "x", "status", "message", "wall_s"]
    p = tmp_path / "r.csv"
    good = [sweep.format_line(cols, {c: c for c in cols}),
            sweep.format_line(cols, {"run_id": "a", "label": "A, with comma", "x": 1.5, "status": "ok",
                                     "message": 'say "hi"\nthere', "wall_s": 0.1})]
    assert good[1].count("\n") == 1  # a message never spans lines
    p.write_text("".join(good) + "b,B,2.0,ok,,0.")  # killed mid-write: no newline
    st = sweep.read_csv_rows(p, cols, repair=True)
    assert st.dropped_torn and list(st.lines) == ["a"] and st.status == {"a": "ok"}
    assert p.read_text() == "".join(good)
    p.write_text(good[0] + "a,A,1\n" + good[1])
    with pytest.raises(SweepError, match="line 2: malformed row"):
        sweep.read_csv_rows(p, cols)
    with pytest.raises(SweepError, match="other columns"):
        sweep.read_csv_rows(tmp_path / "r.csv", cols[:-1])


def test_cells_read_back_as_the_same_values():
    import io

    import pandas as pd

    cols = ["run_id", "f", "n", "b", "s", "nan"]
    row = {"run_id": "x", "f": 0.1 + 0.2, "n": 3, "b": True, "s": "a,b", "nan": math.nan}
    df = pd.read_csv(io.StringIO(sweep.format_line(cols, {c: c for c in cols}) + sweep.format_line(cols, row)))
    assert df.f[0] == 0.1 + 0.2 and df.n[0] == 3 and df.s[0] == "a,b" and math.isnan(df["nan"][0])
    assert str(df.b[0]).lower() == "true"
