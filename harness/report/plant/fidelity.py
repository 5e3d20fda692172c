"""Cross-fidelity: how well the point mass like an aircraft predicts its JSBSim runs.

The plant ladder (:mod:`harness.report.plant.study`) flies every case of Figure 11 and Tables 2-3
on "JSBSim <name> as shipped" and on "point mass like <name>" (``backend: {type: point_mass,
like: <name>}``, the point mass fitted to that aircraft, ``aapf-aircraft measure``). Here:

- :func:`ratio_table`: per aircraft and case family, the ratio of RMS 3-D errors (point mass /
  JSBSim) over every (x_form, start, case), and how many lie within :data:`GOAL_FACTOR`;
- :func:`indicators`: what one run shows of the dynamics the point mass has not (sideslip,
  angle-of-attack change, a saturated throttle) and of the trap (the airspeed setpoint at its
  maximum, the heading offset beyond 80 deg), from its time series;
- :func:`verdict`: the sentence for one aircraft, by rule from those numbers, with each
  threshold beside it (tests/test_fidelity.py feeds it opposite data).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from harness.report.paper.findings import PREDICTS_FACTOR, regime_counts

# the point mass is a useful stand-in where it predicts the JSBSim RMS 3-D within this factor
GOAL_FACTOR = PREDICTS_FACTOR
# What the point mass lacks, measured on the JSBSim run; named when the run shows more than:
SIDESLIP_RMS_DEG = 1.0  # the point mass flies with no sideslip
ALPHA_STD_DEG = 1.0  # its flight path is its pitch: no angle of attack that changes with the flight
THROTTLE_SATURATED = 0.10  # fraction of the window: it has no thrust limit (only a symmetric rate limit)
TRAP_GAP = 0.25  # the airspeed setpoint at its maximum this much more of the window on one plant than the other
OFFSET_TRAP_DEG = 80.0  # a heading offset (eq. 16) beyond this is the weave of the trap

FAMILIES = ("Figure 11", "Table 2", "Table 3")


def indicators(ts: Mapping[str, np.ndarray], window: tuple[float, float], airspeed_max_mps: float) -> dict[str, float]:
    """From a run's time series (columns of ``timeseries.csv``) over ``window`` [s]: the
    fraction of the window with the airspeed setpoint at ``airspeed_max_mps`` and with the
    heading offset beyond :data:`OFFSET_TRAP_DEG`, RMS sideslip [deg], the standard deviation
    of the angle of attack [deg], the fraction with the throttle at 0 or 1."""
    t = np.asarray(ts["time_s"])
    w = (t >= window[0]) & (t <= window[1])

    def frac(mask: np.ndarray) -> float:
        return float(np.mean(mask[w])) if w.any() else math.nan

    thr = np.asarray(ts["throttle"])
    return {
        "at_max_fraction": frac(np.asarray(ts["airspeed_setpoint_mps"]) >= airspeed_max_mps - 1e-9),
        "offset_beyond_fraction": frac(np.abs(np.asarray(ts["heading_offset_deg"])) > OFFSET_TRAP_DEG),
        "rms_beta_deg": float(np.sqrt(np.mean(np.square(np.asarray(ts["beta_deg"])[w])))),
        "std_alpha_deg": float(np.std(np.asarray(ts["alpha_deg"])[w])),
        "throttle_saturated_fraction": frac((thr <= 1e-3) | (thr >= 1.0 - 1e-3)),
    }


def ratio_rows(runs: pd.DataFrame, names: Sequence[str]) -> pd.DataFrame:
    """One row per (aircraft, family, x_form, start, case): the RMS 3-D of both plants and
    their ratio (point mass / JSBSim). ``runs``: the ladder's runs (plant, family, x_form,
    start, case, status, rms_error_3d_m)."""
    keys = ["family", "x_form", "start", "case"]
    out = []
    for name in names:
        js = runs[runs["plant"] == jsbsim_label(name)]
        pm = runs[runs["plant"] == like_label(name)]
        both = js.merge(pm, on=keys, suffixes=("_jsbsim", "_pm"), how="inner")
        both["aircraft"] = name
        both["ratio"] = both["rms_error_3d_m_pm"] / both["rms_error_3d_m_jsbsim"]
        regimes = ["regime_jsbsim", "regime_pm"] if "regime_jsbsim" in both else []
        out.append(both[["aircraft", *keys, "status_jsbsim", "status_pm", *regimes, "rms_error_3d_m_jsbsim",
                         "rms_error_3d_m_pm", "ratio"]])
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()


def jsbsim_label(name: str) -> str:
    return f"JSBSim {name} as shipped"


def like_label(name: str) -> str:
    return f"point mass like {name}"


def within(ratio: float, factor: float = GOAL_FACTOR) -> bool:
    return bool(math.isfinite(ratio) and 1.0 / factor <= ratio <= factor)


def summary(rows: pd.DataFrame) -> list[dict[str, Any]]:
    """Per (aircraft, family): the runs, how many within the goal, the median, smallest and
    largest ratio (runs that are not ``ok`` on either plant count as outside)."""
    out = []
    for (name, fam), g in rows.groupby(["aircraft", "family"], sort=False):
        ok = (g["status_jsbsim"] == "ok") & (g["status_pm"] == "ok")
        r = g["ratio"].where(ok)
        out.append({"aircraft": name, "family": fam, "n": len(g),
                    "within": int(sum(within(float(x)) for x in r)),
                    "median": float(r.median()), "min": float(r.min()), "max": float(r.max())})
    return out


def lacks(js: Mapping[str, float]) -> list[str]:
    """What the JSBSim run shows that the point mass has not, each above its threshold."""
    out = []
    if js["rms_beta_deg"] > SIDESLIP_RMS_DEG:
        out.append(f"sideslip (RMS {js['rms_beta_deg']:.1f} deg; the point mass has none)")
    if js["std_alpha_deg"] > ALPHA_STD_DEG:
        out.append(f"an angle of attack that moves with the flight (std {js['std_alpha_deg']:.1f} deg; "
                   "the point mass's flight path is its pitch)")
    if js["throttle_saturated_fraction"] > THROTTLE_SATURATED:
        out.append(f"a saturated throttle ({js['throttle_saturated_fraction']:.0%} of the window; the point "
                   "mass's airspeed has a symmetric rate limit only)")
    return out


def trap_sentence(js: Mapping[str, float], pm: Mapping[str, float]) -> str:
    """Whether one plant sits in the trap (airspeed setpoint at its maximum) where the other does not."""
    gap = js["at_max_fraction"] - pm["at_max_fraction"]
    if abs(gap) <= TRAP_GAP:
        return (f"both sit at the airspeed maximum alike ({js['at_max_fraction']:.0%} of the window on JSBSim, "
                f"{pm['at_max_fraction']:.0%} on the point mass)")
    more, less = ("JSBSim", "the point mass") if gap > 0 else ("the point mass", "JSBSim")
    return (f"{more} sits at the airspeed maximum much longer than {less} ({js['at_max_fraction']:.0%} of the "
            f"window on JSBSim, {pm['at_max_fraction']:.0%} on the point mass; heading offset beyond "
            f"{OFFSET_TRAP_DEG:g} deg {js['offset_beyond_fraction']:.0%} and {pm['offset_beyond_fraction']:.0%})")


def verdict(name: str, family_rows: Sequence[Mapping[str, Any]], js: Mapping[str, float] | None,
            pm: Mapping[str, float] | None, regimes: tuple[Sequence[str], Sequence[str]] | None = None) -> str:
    """The finding for one aircraft: whether the point mass like it predicts every family within
    :data:`GOAL_FACTOR`; if not, how (the median ratio) and, from Figure 11's indicators ``js``,
    ``pm`` (means over its cases), the trap and what the point mass lacks; ``regimes``: the
    regimes of every run on JSBSim and on the point mass (harness/metrics/regime.py)."""
    fams = [r for r in family_rows if r["aircraft"] == name]
    if all(r["within"] == r["n"] for r in fams):
        return (f"The point mass like {name} predicts its JSBSim runs within a factor of {GOAL_FACTOR:g} in every "
                "case (" + ", ".join(f"{r['family']}: median ratio {r['median']:.2g}" for r in fams) + ").")
    parts = []
    for r in fams:
        word = "under-predicts" if r["median"] < 1.0 else "over-predicts"
        parts.append(f"{r['family']}: {r['within']} of {r['n']} within, median ratio {r['median']:.2g} ({word})")
    text = f"The point mass like {name} does not predict its JSBSim runs within a factor of {GOAL_FACTOR:g}: " \
        + "; ".join(parts) + "."
    if regimes is not None:
        text += f" Regimes: JSBSim {regime_counts(regimes[0])}; the point mass {regime_counts(regimes[1])}."
    return text + figure11_difference(js, pm)


def figure11_difference(js: Mapping[str, float] | None, pm: Mapping[str, float] | None) -> str:
    """The sentences on Figure 11's indicators of the JSBSim run ``js`` and the point mass's ``pm``:
    the trap on each and what the JSBSim run shows that the point mass lacks ("" without both)."""
    if js is None or pm is None:
        return ""
    text = f" On Figure 11 {trap_sentence(js, pm)}."
    missing = lacks(js)
    if missing:
        return text + " What the JSBSim run shows and the point mass lacks: " + "; ".join(missing) + "."
    return text + (" The JSBSim run shows none of what the point mass lacks beyond its thresholds (sideslip, "
                   "angle of attack, throttle): the difference is in the lags and limits it has.")


def mean_indicators(rows: Sequence[Mapping[str, float]]) -> dict[str, float]:
    keys = rows[0].keys()
    return {k: float(np.mean([r[k] for r in rows])) for k in keys}


def fidelity_md(runs: pd.DataFrame, ind: Sequence[Mapping[str, Any]]) -> str:
    """The page's cross-fidelity section: the ratio table, Figure 11 case by case, the verdicts."""
    names = sorted({str(r["aircraft"]) for r in ind}) or sorted(
        {p.split()[3] for p in runs["plant"] if p.startswith("point mass like ")})
    rows = ratio_rows(runs, names)
    if rows.empty:
        return ""
    fams = summary(rows)
    out = ["## Cross-fidelity: does the point mass like each aircraft predict its JSBSim runs?", "",
           f"The ratio of RMS 3-D errors, point mass like the aircraft (`backend: {{type: point_mass, like: <name>}}`) "
           f"over its JSBSim model as shipped, over every case of each family (both `x_form` readings, both starts; "
           f"goal: within a factor of {GOAL_FACTOR:g}, i.e. {1 / GOAL_FACTOR:g}-{GOAL_FACTOR:g}; a run not `ok` on "
           "either plant counts as outside). Every run: `plant_ladder_runs.csv`.", "",
           "| aircraft | family | runs | within | median ratio | smallest | largest |", "|---|---|---|---|---|---|---|"]
    out += [f"| {r['aircraft']} | {r['family']} | {r['n']} | {r['within']} | {r['median']:.3g} | {r['min']:.3g} | "
            f"{r['max']:.3g} |" for r in fams]
    fig = rows[rows["family"] == "Figure 11"]
    out += ["", "Figure 11 case by case:", "",
            "| aircraft | x_form | start | JSBSim RMS 3-D [m] | point mass [m] | ratio |", "|---|---|---|---|---|---|"]
    out += [f"| {r['aircraft']} | {r['x_form']} | {r['start']} | {r['rms_error_3d_m_jsbsim']:.2f} | "
            f"{r['rms_error_3d_m_pm']:.2f} | {r['ratio']:.3g} |" for _, r in fig.iterrows()]
    keys = ("at_max_fraction", "offset_beyond_fraction", "rms_beta_deg", "std_alpha_deg",
            "throttle_saturated_fraction")
    out += ["", "What each plant does on Figure 11 (means over its four cases; `plant_fidelity_fig11.csv`): the "
            "fraction of the window with the airspeed setpoint at its maximum and with the heading offset beyond "
            f"{OFFSET_TRAP_DEG:g} deg, RMS sideslip, the angle of attack's standard deviation, the fraction with "
            "the throttle saturated:", "",
            "| plant | airspeed sp at max | offset beyond | RMS beta [deg] | std alpha [deg] | throttle saturated |",
            "|---|---|---|---|---|---|"]
    means: dict[str, dict[str, float]] = {}
    for plant in dict.fromkeys(str(r["plant"]) for r in ind):
        means[plant] = mean_indicators([{k: float(r[k]) for k in keys} for r in ind if r["plant"] == plant])
        m = means[plant]
        out.append(f"| {plant} | {m['at_max_fraction']:.0%} | {m['offset_beyond_fraction']:.0%} | "
                   f"{m['rms_beta_deg']:.2f} | {m['std_alpha_deg']:.2f} | {m['throttle_saturated_fraction']:.0%} |")
    out.append("")
    for name in names:
        sub = rows[rows["aircraft"] == name]
        regimes = ((list(sub["regime_jsbsim"].astype(str)), list(sub["regime_pm"].astype(str)))
                   if "regime_jsbsim" in sub else None)
        out.append("- " + verdict(name, fams, means.get(jsbsim_label(name)), means.get(like_label(name)), regimes))
    return "\n".join(out)
