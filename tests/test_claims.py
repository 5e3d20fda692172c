"""The paper's six claims (equations.md) as tests on the real closed loop (JSBSim Zagi).

Each test runs the rows the claim compares (Table 2 / Table 3 sweeps, the Figure 11 and
Figure 12 scenarios) for one ``x_form`` reading and asserts the claim, with the figures
in the message. Claims that do not hold on this aircraft are strict xfails: the test
still runs and still checks, and it fails the suite the day the claim starts to hold, so
the reproduction report (docs/reproduction) and this list never silently disagree.
"""

from pathlib import Path

import pandas as pd
import pytest

from harness import api
from harness.config import read_yaml
from harness.metrics import claims
from harness.sweep import run_sweep, sweep_from_dict

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.xdist_group("claims")  # one worker computes the shared runs

# Measured verdicts (aapf-report; docs/reproduction/README.md explains each): the claims
# that do NOT hold on the JSBSim Zagi with the paper's gains.
NOT_HOLDING = {
    ("printed", "1-lateral"), ("printed", "2-lateral"), ("printed", "3-lateral"), ("printed", "4-lateral"),
    ("printed", "2-longitudinal"), ("printed", "4-longitudinal"),
    ("printed", "5-combined"), ("printed", "5-paper"), ("printed", "6-high-gain"),
    ("normalized", "1-lateral"), ("normalized", "2-lateral"), ("normalized", "3-lateral"),
    ("normalized", "4-lateral"), ("normalized", "2-longitudinal"), ("normalized", "4-longitudinal"),
    ("normalized", "5-combined"), ("normalized", "5-paper"), ("normalized", "6-high-gain"),
}
KEYS = ("1-lateral", "2-lateral", "3-lateral", "4-lateral", "1-longitudinal", "2-longitudinal",
        "3-longitudinal", "4-longitudinal", "5-combined", "5-paper", "6-high-gain")

_cache: dict[str, dict[str, claims.Claim]] = {}


def _table(name: str, x_form: str, tmp: Path) -> pd.DataFrame:
    path = ROOT / "sweeps" / f"{name}.yaml"
    data = read_yaml(path)
    data["set"] = {**(data.get("set") or {}), "controller.x_form": x_form}
    out = tmp / f"{name}_{x_form}.csv"
    run_sweep(sweep_from_dict(data, root=path.parent, name=f"{name}_{x_form}"), out=out, workers=0, force=True)
    return pd.read_csv(out)


def _claims_for(x_form: str, tmp_path_factory) -> dict[str, claims.Claim]:
    if x_form not in _cache:
        tmp = tmp_path_factory.mktemp(f"claims_{x_form}")
        found = claims.table_claims(_table("table2", x_form, tmp), "y", "lateral")
        found += claims.table_claims(_table("table3", x_form, tmp), "x", "longitudinal")
        comb = api.run(ROOT / "scenarios" / "combined.yaml", {"controller.x_form": x_form}).summary
        high = api.run(ROOT / "scenarios" / "high_gain.yaml", {"controller.x_form": x_form}).summary
        found.append(claims.bounded_claim(comb, "5-combined", "combined gusts: bounded"))
        found.append(claims.fig11_under_1m(comb))
        found.append(claims.bounded_claim(high, "6-high-gain", "every gain above 10,000: the error stays bounded"))
        _cache[x_form] = {c.key: c for c in found}
    return _cache[x_form]


def _param(x_form, key):
    marks = [pytest.mark.xfail(strict=True, reason="does not hold on the JSBSim Zagi (docs/reproduction)")] \
        if (x_form, key) in NOT_HOLDING else []
    return pytest.param(x_form, key, marks=marks, id=f"{x_form}-{key}")


@pytest.mark.parametrize("x_form,key", [_param(x, k) for x in ("printed", "normalized") for k in KEYS])
def test_claim(x_form, key, tmp_path_factory):
    claim = _claims_for(x_form, tmp_path_factory)[key]
    assert claim.holds, claim.line()


def test_high_gain_run_does_not_lose_the_aircraft(tmp_path_factory):
    """Claim 6's first half holds in both readings: gains of 20,000 fly 100 s without divergence."""
    for x_form in ("printed", "normalized"):
        res = api.run(ROOT / "scenarios" / "high_gain.yaml", {"controller.x_form": x_form})
        df = res.timeseries
        assert res.status == "ok", (x_form, res.divergence)
        lowest = (x_form, df.uav_alt_m.min(), df.airspeed_mps.min())
        assert df.uav_alt_m.min() > 100.0 and df.airspeed_mps.min() > 8.0, lowest


def test_claims_checker_on_a_table_that_follows_the_paper():
    """The checker itself: a synthetic table with the paper's trends passes every claim."""
    rows = []
    for lab, rms, ss, ov in [("P 1a", 9, 3, 9), ("P 1b", 6, 3, 8), ("P 1c", 3, 3, 7),
                             ("PI 2a", 5, 2, 8), ("PI 2b", 5, 1, 9), ("PI 2c", 5, 0.5, 10),
                             ("PID 3a", 4, 0.5, 6), ("PID 3b", 3, 0.4, 4), ("PID 3c", 2, 0.3, 2)]:
        rows.append({"label": lab, "status": "ok", "rms_error_y_m": rms, "steady_error_y_m_before_e2": -ss,
                     "max_overshoot_y_m": ov})
    got = claims.table_claims(pd.DataFrame(rows), "y", "lateral")
    assert all(c.holds for c in got), [c.line() for c in got if not c.holds]
    rows[8]["rms_error_y_m"] = 5.0  # PID 3c no longer 2x better than P 1a (9 m)
    assert not claims.table_claims(pd.DataFrame(rows), "y", "lateral")[3].holds
