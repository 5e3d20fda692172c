"""The validity guards: the ranges of a model's aerodynamic tables, read from its XML, and the
fraction of the metrics window a run spent outside them (docs/metrics.md, "Validity")."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from _point_mass_scenario import BASE

from harness import api
from harness.backends.model_ranges import table_ranges
from harness.config import apply_overrides, scenario_from_dict
from harness.metrics.compute import run_validity
from harness.metrics.keys import is_summary_key
from harness.metrics.validity import COLUMNS, FLAG_KEY, validity_figures, warning_line

ROOT = Path(__file__).resolve().parents[1]


def test_the_ultra_stick_tables_span_10_to_40_mps_and_20_deg_of_sideslip_and_no_alpha():
    r = table_ranges(ROOT / "aircraft" / "ultrastick25e" / "ultrastick25e.xml")
    # Read by hand from aircraft/ultrastick25e/ultrastick25e.xml: every table's rows are
    # aero/ultrastick/vt-mps = velocities/vt-fps x 0.3048 at 10 ... 40 m/s (e.g. CL-zero, the first
    # table); the five 2-D tables' columns are aero/beta-rad -0.34907 ... 0.34907 (CL-beta),
    # = +-20.0002 deg; no table looks alpha up (the model is linear in alpha, its note 4).
    assert r.airspeed_mps == pytest.approx((10.0, 40.0))
    assert r.beta_deg == pytest.approx((-0.34907 * 180 / math.pi, 0.34907 * 180 / math.pi))
    assert r.beta_deg[1] == pytest.approx(20.0002, abs=1e-4)
    assert r.alpha_deg is None


def test_the_zagi_has_no_aerodynamic_tables_so_no_ranges():
    # aircraft/zagi/zagi.xml: Beard's coefficients as sums and products, no <table> at all.
    r = table_ranges(ROOT / "aircraft" / "zagi" / "zagi.xml")
    assert (r.alpha_deg, r.beta_deg, r.airspeed_mps) == (None, None, None) and not r.any()


MODEL = """<fdm_config name="t"><aerodynamics>
  <function name="aero/t/vt-kts"><product> <property> velocities/vt-fps </property>
    <value> 0.5924838 </value> </product></function>
  <axis name="LIFT"><function name="aero/t/CL"><table>
    <independentVar lookup="row">aero/alpha-deg</independentVar>
    <tableData> -4 0.1
                 2 0.3
                12 0.9 </tableData></table></function></axis>
  <axis name="SIDE"><function name="aero/t/CY"><table>
    <independentVar lookup="row">aero/t/vt-kts</independentVar>
    <independentVar lookup="column">aero/beta-rad</independentVar>
    <independentVar lookup="table">aero/alpha-rad</independentVar>
    <tableData breakPoint="-0.1">      -0.1  0.1
                   20  0  0
                   40  0  0 </tableData>
    <tableData breakPoint="0.3">       -0.1  0.1
                   20  0  0
                   40  0  0 </tableData></table></function></axis>
</aerodynamics></fdm_config>"""


def test_rows_columns_breakpoints_and_a_scaled_airspeed_are_all_read(tmp_path):
    path = tmp_path / "t.xml"
    path.write_text(MODEL)
    r = table_ranges(path)
    # alpha: rows -4..12 deg and table breakpoints -0.1, 0.3 rad = -5.73, 17.19 deg -> -5.73..17.19
    assert r.alpha_deg == pytest.approx((math.degrees(-0.1), math.degrees(0.3)))
    assert r.beta_deg == pytest.approx((math.degrees(-0.1), math.degrees(0.1)))
    # 20 and 40 kt = vt-fps x 0.5924838: 20 / 0.5924838 x 0.3048 = 10.289 m/s, 40 kt 20.578 m/s
    assert r.airspeed_mps == pytest.approx((20 / 0.5924838 * 0.3048, 40 / 0.5924838 * 0.3048))


def _model(tmp_path):
    path = tmp_path / "t.xml"
    path.write_text(MODEL)
    return table_ranges(path)


def test_the_fraction_is_the_share_of_window_samples_outside_each_range(tmp_path):
    ranges = _model(tmp_path)  # alpha -5.73..17.19 deg, beta -5.73..5.73 deg, 10.29..20.58 m/s
    t = np.arange(10.0)
    cols = {"time_s": t,
            "alpha_deg": np.array([0, 18, 0, 0, -6, 0, 0, 0, 0, 30.0]),  # t=1, 4 in window, t=9 not
            "beta_deg": np.zeros(10),
            "airspeed_mps": np.array([15, 15, 15, 9, 15, 15, 21, 15, 15, 15.0])}  # t=3, 6
    out = run_validity(cols, 1.0, 8.0, ranges)  # window t=1..8: 8 samples
    # by hand: alpha outside at t=1 (18 > 17.19) and t=4 (-6 < -5.73): 2/8; airspeed at t=3, 6: 2/8
    assert out["alpha_outside_tables_fraction"] == 0.25
    assert out["airspeed_outside_tables_fraction"] == 0.25
    assert out["beta_outside_tables_fraction"] == 0.0
    assert out[FLAG_KEY] is True
    line = warning_line(out)
    assert line is not None and "alpha 25.0 %" in line and "airspeed 25.0 %" in line and "beta" not in line


def test_a_run_inside_every_range_is_zero_and_not_flagged(tmp_path):
    ranges = _model(tmp_path)
    n = 50
    cols = {"alpha_deg": np.linspace(-5.7, 17.1, n), "beta_deg": np.linspace(-5.7, 5.7, n),
            "airspeed_mps": np.linspace(10.3, 20.5, n)}
    out = validity_figures(cols.__getitem__, np.ones(n, bool), ranges)
    assert all(out[key] == 0.0 for _, key in COLUMNS.values())
    assert out[FLAG_KEY] is False and warning_line(out) is None


def test_every_validity_key_is_a_figure_of_merit():
    assert all(is_summary_key(key) for _, key in COLUMNS.values())


def test_a_point_mass_run_has_no_validity_figures_and_no_flag():
    sc = scenario_from_dict(apply_overrides(BASE, {"backend": {"type": "point_mass"}, "duration_s": 14}))
    summary = api.run(sc).summary
    assert not any(key in summary for _, key in COLUMNS.values())
    assert summary[FLAG_KEY] is None and warning_line(summary) is None
