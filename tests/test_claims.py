"""The paper's six claims (equations.md) as tests on the real closed loop (JSBSim Zagi).

Each test runs the rows the claim compares (Table 2 / Table 3 sweeps, the Figure 11 and
Figure 12 scenarios) for one ``x_form`` reading and asserts the claim's measured verdict
(``holds``, ``does not hold``, ``not comparable``), with the figures in the message, so the
reproduction report (docs/reproduction) and this list never silently disagree.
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

# Measured verdicts (aapf-report; docs/reproduction/README.md explains each) on the JSBSim Zagi
# with the paper's gains: every compared run of claims 1-4 is trapped or limit-cycling there
# (harness/metrics/regime.py), so those claims are not comparable; claims 5 and 6 bound one
# run each and do not hold. Each test asserts its verdict: it fails the day the verdict
# changes either way (a run starts tracking, a bound starts holding).
KEYS = ("1-lateral", "2-lateral", "3-lateral", "4-lateral", "1-longitudinal", "2-longitudinal",
        "3-longitudinal", "4-longitudinal", "5-combined", "5-paper", "6-high-gain")
EXPECTED = {(x_form, key): ("does not hold" if key[0] in "56" else "not comparable")
            for x_form in ("printed", "normalized") for key in KEYS}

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


@pytest.mark.parametrize("x_form,key", [pytest.param(x, k, id=f"{x}-{k}") for x in ("printed", "normalized")
                                         for k in KEYS])
def test_claim(x_form, key, tmp_path_factory):
    claim = _claims_for(x_form, tmp_path_factory)[key]
    assert claim.verdict.split(" (")[0] == EXPECTED[(x_form, key)], claim.line()


def test_high_gain_run_does_not_lose_the_aircraft(tmp_path_factory):
    """Claim 6's first half holds in both readings: gains of 20,000 fly 100 s without divergence."""
    for x_form in ("printed", "normalized"):
        res = api.run(ROOT / "scenarios" / "high_gain.yaml", {"controller.x_form": x_form})
        df = res.timeseries
        assert res.status == "ok", (x_form, res.divergence)
        lowest = (x_form, df.uav_alt_m.min(), df.airspeed_mps.min())
        assert df.uav_alt_m.min() > 100.0 and df.airspeed_mps.min() > 8.0, lowest


def _paper_like_rows(regime: str = "tracking") -> list[dict]:
    rows = []
    for lab, rms, ss, ov in [("P 1a", 9, 3, 9), ("P 1b", 6, 3, 8), ("P 1c", 3, 3, 7),
                             ("PI 2a", 5, 2, 8), ("PI 2b", 5, 1, 9), ("PI 2c", 5, 0.5, 10),
                             ("PID 3a", 4, 0.5, 6), ("PID 3b", 3, 0.4, 4), ("PID 3c", 2, 0.3, 2)]:
        rows.append({"label": lab, "status": "ok", "regime": regime, "rms_error_y_m": rms,
                     "steady_error_y_m_before_e2": -ss, "max_overshoot_y_m": ov})
    return rows


def test_claims_checker_on_a_table_that_follows_the_paper():
    """The checker itself: a synthetic table with the paper's trends passes every claim."""
    rows = _paper_like_rows()
    got = claims.table_claims(pd.DataFrame(rows), "y", "lateral")
    assert all(c.holds and c.verdict == "holds" for c in got), [c.line() for c in got if not c.holds]
    rows[8]["rms_error_y_m"] = 5.0  # PID 3c no longer 2x better than P 1a (9 m)
    c4 = claims.table_claims(pd.DataFrame(rows), "y", "lateral")[3]
    assert not c4.holds and c4.verdict == "does not hold"


def test_a_claim_over_a_run_that_is_not_tracking_is_not_comparable():
    """The same paper-like table with one compared run trapped: the claims that compare it are
    not judged, whichever way the numbers point; the others still are."""
    rows = _paper_like_rows()
    rows[8]["regime"] = "trapped"  # PID 3c
    got = {c.key: c for c in claims.table_claims(pd.DataFrame(rows), "y", "lateral")}
    for key in ("3-lateral", "4-lateral"):
        assert got[key].verdict == "not comparable (trapped in PID 3c)" and not got[key].holds
    assert got["1-lateral"].verdict == "holds" and got["2-lateral"].verdict == "holds"
    rows[0]["regime"], rows[0]["status"] = "", "diverged"  # a run stopped before its regime was known
    assert claims.table_claims(pd.DataFrame(rows), "y", "lateral")[0].verdict == "not comparable (diverged in P 1a)"


def test_a_bound_on_one_run_is_judged_in_any_regime_and_names_it():
    trapped = {"status": "ok", "regime": "trapped", "max_error_3d_m": 300.0, "rms_error_3d_m": 250.0}
    c = claims.bounded_claim(trapped, "5-combined", "bounded")
    assert c.verdict == "does not hold" and "regime trapped" in c.figures
    small = {**trapped, "max_error_3d_m": 5.0}
    assert claims.bounded_claim(small, "5-combined", "bounded").verdict == "holds"


def test_the_ultra_sticks_runaway_is_not_comparable(tmp_path):
    """On the Ultra Stick 25e with the paper's gains, Table 3's PI rows run
    away trapped ahead (E_x 316 -> 302 -> 285 m), which must not read as claim 2 "holding"."""
    path = ROOT / "sweeps" / "table3.yaml"
    data = read_yaml(path)
    data["set"] = {**(data.get("set") or {}), "aircraft": "ultrastick25e"}
    out = tmp_path / "t3.csv"
    run_sweep(sweep_from_dict(data, root=path.parent, name="t3_us"), out=out, workers=0, force=True)
    c2 = {c.key: c for c in claims.table_claims(pd.read_csv(out), "x", "longitudinal")}["2-longitudinal"]
    assert c2.verdict == "not comparable (trapped in PI 2a)", c2.line()
