"""Plug-in figures of merit (harness/metrics/extra/): one module each, computed after the
built-in figures, in the summary, the sweep CSV and ``expect``; a key that a built-in figure
(or another plug-in) can produce is refused when the module registers.

The last tests check every metric discovered (the package's and the installed plugins'), so
a new module is held to them with nothing else added.
"""

from __future__ import annotations

import csv
import math
import os
import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pytest
import yaml

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.config import scenario_from_dict
from harness.core.base import ConfigError
from harness.metrics.extra import MetricSpec, metric_specs, registered_metric
from harness.metrics.keys import all_figures, console_keys, is_summary_key, summary_keys, unit_of
from harness.metrics.names import FIGURES, Figure
from harness.sweep import columns_for, expand, run_sweep

ROOT = Path(__file__).resolve().parent.parent
BASE = {
    "name": "extra",
    "duration_s": 12,
    "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -20, "cross_track_m": -10, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1,
                   "delta_dz": 1, "x_form": "normalized"},
    "gusts": [],
    "metrics": {"window_start_s": 2},
}


@pytest.fixture(autouse=True)
def _discovered():
    """Discovery first, as a run's summary does: a metric registered by a test comes last."""
    metric_specs()


def _time_above_10m(columns: Mapping[str, np.ndarray]) -> dict[str, float]:
    """Seconds with the 3-D error above 10 m: each row's interval to the next one, if its error is."""
    t = columns["time_s"]
    e = np.sqrt(columns["error_x_m"] ** 2 + columns["error_y_m"] ** 2 + columns["error_z_m"] ** 2)
    return {"time_above_10m_s": float(np.sum(np.diff(t)[e[:-1] > 10.0]))}


ABOVE = MetricSpec(name="time_above_10m", figures=(Figure("time_above_10m_s", "s", "time above 10 m", console=True),),
                   columns=("time_s", "error_x_m", "error_y_m", "error_z_m"), compute=_time_above_10m)


def test_a_plugin_figure_on_a_hand_built_window():
    t = np.arange(7.0)  # rows 0..6 s; the window is rows 1..5
    cols = {"time_s": t, "error_x_m": np.array([50, 0, 12, 0, 3, 8, 50.0]),
            "error_y_m": np.array([50, 0, 0, 9, 4, 6, 50.0]), "error_z_m": np.array([50, 0, 0, 6, 0, 0, 50.0])}
    window = (t >= 1) & (t <= 5)
    # 3-D errors in the window: 0, 12, sqrt(117) = 10.8, 5, 10: above 10 m at 2 s and 3 s, one second each
    assert ABOVE.evaluate(cols.__getitem__, window) == {"time_above_10m_s": 2.0}
    assert math.isnan(ABOVE.evaluate(cols.__getitem__, np.zeros(7, bool))["time_above_10m_s"])


def test_a_plugin_figure_follows_the_built_in_ones_in_the_summary_and_the_tables():
    with registered_metric(ABOVE):
        summary = api.run(scenario_from_dict(BASE), backend=FakeBackend()).summary
        keys = list(summary)
        builtin = max(keys.index(k) for k in summary_keys(0, plugins=False) if k in summary)
        assert builtin < keys.index("time_above_10m_s") < keys.index("scenario_name")
        assert summary["time_above_10m_s"] >= 0.0
        assert all_figures()[:len(FIGURES)] == FIGURES and all_figures()[-1] is ABOVE.figures[0]
        assert console_keys()[-1] == "time_above_10m_s" and "time_above_10m_s" in summary_keys(0)
        assert is_summary_key("time_above_10m_s") and unit_of("time_above_10m_s") == "s"
    assert not is_summary_key("time_above_10m_s") and "time_above_10m_s" not in console_keys()


def test_expect_accepts_a_plugin_figure_and_still_refuses_an_unknown_key():
    with registered_metric(ABOVE):
        sc = scenario_from_dict({**BASE, "expect": {"time_above_10m_s": {"max": 1e6}}})
        summary = api.run(sc, backend=FakeBackend()).summary
        assert summary["expect_failures"] == []
        with pytest.raises(ConfigError) as err:
            scenario_from_dict({**BASE, "expect": {"time_above_11m_s": {"max": 1}}})
        assert "time_above_11m_s" in str(err.value) and len(str(err.value).splitlines()) == 1
    with pytest.raises(ConfigError, match="time_above_10m_s"):
        scenario_from_dict({**BASE, "expect": {"time_above_10m_s": {"max": 1e6}}})


def test_a_plugin_figure_is_a_sweep_column(tmp_path):
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(BASE))
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump({"name": "s", "base": "base.yaml", "grid": {"controller.gamma": [0.5, 2]}}))
    with registered_metric(ABOVE):
        assert "time_above_10m_s" in columns_for(expand(p))
        run_sweep(p, tmp_path / "r.csv", workers=0, backend="fake")
    with open(tmp_path / "r.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2 and all(float(r["time_above_10m_s"]) >= 0.0 for r in rows)


@pytest.mark.parametrize(("key", "other"), [("rms_error_y_m", "rms_error_{a}_m"),
                                            ("overshoot_x_m_e3", "overshoot_{a}_m_e{i}"),
                                            ("{a}_integral_end_m_s", "x_integral_end_m_s"),
                                            ("time_above_10m_s", "time_above_10m_s"), ("status", "status")])
def test_a_key_another_figure_can_produce_is_refused_naming_both(key, other):
    clash = MetricSpec(name="clash", figures=(Figure(key, "m", "clash"),), columns=("time_s",), compute=dict)
    with registered_metric(ABOVE):
        with pytest.raises(ValueError) as err:
            with registered_metric(clash):
                pass
    message = str(err.value)
    assert key in message and other in message and len(message.splitlines()) == 1, message


def test_a_colliding_plugin_is_refused_at_discovery(tmp_path):
    (tmp_path / "clashing_metric.py").write_text(
        "from harness.metrics.extra import MetricSpec, register_metric\n"
        "from harness.metrics.names import Figure\n"
        "register_metric(MetricSpec(name='clashing_metric', figures=(Figure('mean_throttle', '0..1', 'x'),),\n"
        "                           columns=('throttle',), compute=dict))\n")
    info = tmp_path / "clashing_metric-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: clashing-metric\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[aapf_harness.metrics]\nclashing_metric = clashing_metric\n")
    path = os.pathsep.join(p for p in (str(tmp_path), os.environ.get("PYTHONPATH", "")) if p)
    env = dict(os.environ, PYTHONPATH=path)
    probe = ("import harness.metrics.names\n"  # importing the table discovers nothing
             "assert 'clashing_metric' not in sys.modules\n"
             "from harness.metrics.extra import metric_specs\n"
             "try:\n    metric_specs()\nexcept ValueError as err:\n    print(err)\n")
    done = subprocess.run([sys.executable, "-c", "import sys\n" + probe], capture_output=True, text=True, cwd=ROOT,
                          env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == ("metric 'clashing_metric': figure 'mean_throttle' collides with the built-in "
                                   "figure 'mean_throttle'")


# --- every discovered metric -------------------------------------------------------------------


def test_every_discovered_metric_is_in_a_summary_after_the_built_in_figures():
    specs = metric_specs()
    summary = api.run(scenario_from_dict(BASE), backend=FakeBackend()).summary
    keys = list(summary)
    plugin = [k for spec in specs for k in spec.keys()]
    assert [k for k in keys if k in plugin] == plugin
    builtin = [keys.index(k) for k in summary_keys(0, plugins=False) if k in summary]
    assert all(keys.index(k) > max(builtin) for k in plugin)
    assert all(isinstance(summary[k], float) for k in plugin)
