"""The fast writers and the background figures give what the plain ones give (docs/performance.md).

The CSV writer is held to pandas' ``to_csv(float_format="%.9g")`` byte for byte over any
float table (hypothesis: NaN, infinities, signed zeros, subnormals, every magnitude, one or
many columns, odd column names); Parquet round-trips every value and is the same bytes run to
run; ``aapf-run`` with its figures drawn in forked processes writes the PNGs the in-process
drawing writes; ``aapf-run --no-plots`` never imports pandas or matplotlib.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from _point_mass_scenario import BASE as _POINT_MASS_BASE
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.config import scenario_from_dict
from harness.outputs.files import csv_text, timeseries_to_csv, write_timeseries_file

ROOT = Path(__file__).resolve().parent.parent

BASE = _POINT_MASS_BASE


def _pandas_csv(columns, values) -> str:
    return pd.DataFrame(values, columns=list(columns)).to_csv(index=False, float_format="%.9g", lineterminator="\n")


floats = st.floats(allow_nan=True, allow_infinity=True, width=64)
tables = st.integers(1, 6).flatmap(
    lambda width: hnp.arrays(np.float64, st.tuples(st.integers(0, 30), st.just(width)), elements=floats))


@settings(max_examples=300, deadline=None)
@given(values=tables)
def test_csv_text_is_the_bytes_pandas_writes(values):
    columns = [f"c{i}" for i in range(values.shape[1])]
    assert csv_text(columns, values) == _pandas_csv(columns, values)


@pytest.mark.parametrize("values", [
    np.array([[np.nan], [1.0], [np.nan], [-0.0]]),  # a lone empty field is quoted by the csv module
    np.array([[5e-324, -1.7976931348623157e308, 999999999.5, 1e-5, 0.0001, 123456789012.0]]),
    np.zeros((0, 3)),
])
def test_csv_text_edge_cases(values):
    columns = ["a b", "x,y", 'q"r', "n", "e", "f"][: values.shape[1]]
    assert csv_text(columns, values) == _pandas_csv(columns, values)


def test_csv_of_a_run_is_the_bytes_pandas_writes_and_blocks_do_not_matter(tmp_path, monkeypatch):
    res = api.run(scenario_from_dict(BASE), backend=FakeBackend())
    ref = res.timeseries.to_csv(index=False, float_format="%.9g", lineterminator="\n").encode()
    api.write(res, tmp_path / "a", plots=False)
    assert (tmp_path / "a" / "timeseries.csv").read_bytes() == ref
    import harness.outputs.files as files

    monkeypatch.setattr(files, "_BLOCK_ROWS", 7)  # rows split over many % operations
    timeseries_to_csv(res.timeseries, tmp_path / "b.csv")  # the DataFrame path
    assert (tmp_path / "b.csv").read_bytes() == ref
    monkeypatch.setattr(files, "_csvrows", None)  # the pure writer, whether or not the C one is built
    timeseries_to_csv(res.timeseries, tmp_path / "c.csv")
    assert (tmp_path / "c.csv").read_bytes() == ref


def test_a_frame_that_is_not_all_float_goes_through_pandas(tmp_path):
    df = pd.DataFrame({"n": [1, 2], "x": [0.5, np.nan]})
    timeseries_to_csv(df, tmp_path / "m.csv")
    assert (tmp_path / "m.csv").read_text() == "n,x\n1,0.5\n2,\n"


def test_parquet_round_trips_every_value_and_is_deterministic(tmp_path):
    res = api.run(scenario_from_dict(BASE), backend=FakeBackend())
    api.write(res, tmp_path / "a", plots=False, fmt="parquet")
    api.write(res, tmp_path / "b", plots=False, fmt="parquet")
    a, b = tmp_path / "a" / "timeseries.parquet", tmp_path / "b" / "timeseries.parquet"
    assert a.read_bytes() == b.read_bytes()
    back = pd.read_parquet(a)
    assert list(back.columns) == list(res.columns)
    assert np.array_equal(back.to_numpy(), res.data, equal_nan=True)
    write_timeseries_file(res.timeseries, tmp_path / "c.parquet", "parquet")  # from the frame: same values
    assert np.array_equal(pd.read_parquet(tmp_path / "c.parquet").to_numpy(), res.data, equal_nan=True)
    with pytest.raises(ValueError, match="format"):
        write_timeseries_file(res.data, tmp_path / "d", "feather", columns=res.columns)


def test_summary_from_the_array_is_the_summary_from_the_frame():
    from harness.metrics.compute import figures

    res = api.run(scenario_from_dict(BASE), backend=FakeBackend())
    sc = res.scenario
    m = sc.metrics
    args = (sc.gust_event_times_s(), m.window_start_s, m.window_end_s, m.steady_window_s, m.settling_band_m)
    from_frame = figures(res.timeseries, *args)
    from_array = {k: v for k, v in res.summary.items() if k in from_frame}
    assert from_frame.keys() == from_array.keys()
    for k, v in from_frame.items():
        assert v == from_array[k] or (np.isnan(v) and np.isnan(from_array[k])), k


@pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="figures drawn in forked processes on POSIX")
def test_background_figures_are_the_png_bytes_of_in_process_drawing(tmp_path):
    from harness.cli.run import main
    from harness.outputs.plots import write_plots

    scenario = ROOT / "scenarios" / "lateral.yaml"
    sets = ["--set", "duration_s=8", "--set", "gusts=[]", "--set", "expect={}"]
    assert main([str(scenario), "--out", str(tmp_path / "cli"), "--quiet", *sets]) == 0
    res = api.run(api.load(scenario, {"duration_s": 8, "gusts": [], "expect": {}}))
    paths = write_plots(res, tmp_path / "ref")
    assert sorted(paths) == ["errors", "field", "track"]
    for name, path in paths.items():
        assert (tmp_path / "cli" / f"{name}.png").read_bytes() == path.read_bytes(), name
    assert not list((tmp_path / "cli").glob(".*"))  # the hand-over file is gone


def test_the_plotting_process_lean_import_draws_the_bytes_of_the_full_one(tmp_path):
    """The plotting process's import (no generated ``set()`` signatures and docstrings, no 3-D
    axes, no fontTools, no Pillow, no docstring substitutions; ticks copied from the first, the
    text's font metrics, font files and each glyph's size set once, the font scores
    remembered: harness/outputs/mpl_ticks.py,
    mpl_text.py and mpl_fonts.py), in a fresh interpreter, draws the PNGs a full import draws in another
    fresh interpreter (not in this test process, whose matplotlib state earlier tests of the
    same worker may have moved)."""
    scenario = ROOT / "scenarios" / "lateral.yaml"

    def draw(lean: bool, folder: str) -> str:
        code = (
            "from pathlib import Path\n"
            + ("from harness.outputs.background import _import_plots\nplots = _import_plots()\n" if lean else
               "from harness.outputs import plots\n")
            + "from matplotlib.lines import Line2D\n"
            "from harness import api\n"
            "from harness.backends.point_mass import FakeBackend\n"
            f"sc = api.load({str(scenario)!r}, {{'duration_s': 80, 'expect': {{}}}})\n"
            "res = api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz))\n"
            f"print(sorted(plots.write_plots(res, Path({str(tmp_path / folder)!r}))))\n"
            "import sys\n"
            "print(hasattr(Line2D.set, '__signature__'), 'mpl_toolkits.mplot3d' in sys.modules,"
            " 'fontTools.agl' in sys.modules, 'PIL.Image' in sys.modules)\n"
            "from matplotlib.dviread import fontTools\n"  # the stand-in imports the real module when read
            "print(fontTools.agl.toUnicode('A'), 'fontTools.agl' in sys.modules)\n"
            "import matplotlib.colors, matplotlib.image\n"  # and Pillow's, when read or called
            "print(matplotlib.image.PIL.Image.fromarray(__import__('numpy').zeros((2, 2), 'uint8')).size,"
            " type(matplotlib.colors.PngInfo()).__name__, 'PIL.Image' in sys.modules)\n"
        )
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
        return out.stdout

    figures = "['errors', 'field', 'track']"
    pil = "(2, 2) PngInfo True"
    assert draw(True, "lean").strip().splitlines()[-4:] == [figures, "False False False False", "A True", pil]
    assert draw(False, "full").strip().splitlines()[-4:] == [figures, "True True True True", "A True", pil]
    for name in ("errors", "field", "track"):
        lean, full = (tmp_path / "lean" / f"{name}.png"), (tmp_path / "full" / f"{name}.png")
        assert lean.read_bytes() == full.read_bytes(), name


def test_no_plots_run_imports_neither_pandas_nor_matplotlib(tmp_path):
    code = (
        "import sys\n"
        "from harness.cli.run import main\n"
        f"rc = main(['{ROOT / 'scenarios' / 'lateral.yaml'}', '--out', '{tmp_path}', '--quiet', '--no-plots',"
        " '--set', 'duration_s=2', '--set', 'gusts=[]', '--set', 'expect={}'])\n"
        "heavy = sorted(m for m in ('pandas', 'matplotlib', 'pyarrow') if m in sys.modules)\n"
        "print(rc, heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip().splitlines()[-1] == "0 []"
    assert (tmp_path / "timeseries.csv").read_bytes().startswith(b"time_s,error_x_m,")


def test_sweep_keeps_parquet_time_series_that_equal_the_csv_ones(tmp_path):
    from harness.sweep import run_sweep

    sweep = {"name": "pq", "base": str(ROOT / "scenarios" / "lateral.yaml"), "set": {"duration_s": 80},
             "grid": {"seed": [1]}}
    for fmt in ("csv", "parquet"):
        res = run_sweep(sweep, tmp_path / f"{fmt}.csv", workers=0, backend="fake", keep_timeseries=tmp_path / fmt,
                        timeseries_format=fmt)
        assert res.counts.get("ok") == 1
    (csv_file,) = (tmp_path / "csv").glob("*.csv")
    (pq_file,) = (tmp_path / "parquet").glob("*.parquet")
    assert csv_file.stem == pq_file.stem
    from_pq = pd.read_parquet(pq_file)
    assert csv_text(list(from_pq.columns), from_pq.to_numpy()) == csv_file.read_text()


@pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="figures drawn in forked processes on POSIX")
def test_bad_input_stops_the_plotting_process_and_leaves_nothing(tmp_path, capsys):
    import os

    from harness.cli.run import main
    from harness.outputs import background

    plotter = background.start()
    pid = plotter._pid
    plotter.cancel()  # before begin(): killed while it imports, and reaped
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)
    plotter.cancel()  # idempotent
    out = tmp_path / "bad"
    assert main([str(ROOT / "scenarios" / "lateral.yaml"), "--out", str(out), "--set", "duration_s=-1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "duration_s" in err[0] and "-1" in err[0]
    assert not out.exists()


@pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="figures drawn in forked processes on POSIX")
def test_a_figure_whose_process_failed_is_drawn_again_by_the_command(tmp_path, monkeypatch):
    import os

    from harness.cli.run import main
    from harness.outputs import plots

    parent = os.getpid()
    real = plots.track_figure

    def fails_in_a_child(result, path):
        if os.getpid() != parent:
            raise RuntimeError("no room for a figure")
        return real(result, path)

    monkeypatch.setattr(plots, "track_figure", fails_in_a_child)
    sets = ["--set", "duration_s=4", "--set", "gusts=[]", "--set", "expect={}"]
    assert main([str(ROOT / "scenarios" / "lateral.yaml"), "--out", str(tmp_path / "cli"), "--quiet", *sets]) == 0
    res = api.run(api.load(ROOT / "scenarios" / "lateral.yaml", {"duration_s": 4, "gusts": [], "expect": {}}))
    ref = real(res, tmp_path / "track.png")
    assert (tmp_path / "cli" / "track.png").read_bytes() == ref.read_bytes()
    assert sorted(p.name for p in (tmp_path / "cli").glob("*.png")) == ["errors.png", "field.png", "track.png"]
