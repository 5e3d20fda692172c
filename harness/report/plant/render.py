"""The plant study's page: its tables, findings and plots from the measured data
(harness.report.plant.study flies them)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pandas as pd

from aapf_pid import X_FORMS  # the readings of the x numerator, declared once
from harness.core.aircraft import project_root
from harness.metrics import claims as C
from harness.outputs.owned import savefig
from harness.report.paper import findings as F

# The two starts. "behind" is every paper scenario as written (20 m behind, 10 m left of a
# point ramping 10 -> 15 m/s in 2 s); "on the point" starts on it with both at 15 m/s, so no
# integral winds up during a catch-up (the start the paper's figures suggest: their errors
# begin near zero). The boundary sweeps (sweeps/plant_*.yaml) write the same keys.
STARTS_FIRST = "behind"
STARTS: dict[str, dict[str, Any]] = {
    "behind": {},
    "on the point": {"uav.along_track_m": 0, "uav.cross_track_m": 0,
                     "leader.speed.initial_mps": 15, "leader.speed.ramp_s": 0},
}


BOUNDARIES = (  # sweep file stem, varied key, axis label, True if a larger value is the better plant
    ("plant_roll_tau", "backend.roll_tau_s", "roll time constant [s]", False),
    ("plant_roll_rate", "backend.roll_rate_limit_deg_s", "bank-command rate limit [deg/s]", True),
    ("plant_delay", "backend.setpoint_delay_s", "setpoint delay [s]", False),
    ("plant_airspeed_tau", "backend.airspeed_tau_s", "airspeed time constant [s]", False),
    ("plant_delay_zagi", "backend.setpoint_delay_s", "setpoint delay [s], Zagi time constants", False),
)


def boundary_value(df: pd.DataFrame, case: str, larger_is_better: bool, bound_m: float = C.PAPER_FIG11_M) -> float:
    """The worst plant value still flying Figure 11 under ``bound_m`` RMS 3-D, every better
    value too; NaN if even the best value tested does not."""
    sub = df[df["case"] == case].sort_values("value", ascending=not larger_is_better)
    best = math.nan
    for _, r in sub.iterrows():  # from the best plant towards the worst
        if r["status"] == "ok" and float(r["rms_error_3d_m"]) < bound_m:
            best = float(r["value"])
        else:
            break
    return best


def boundary_cell(df: pd.DataFrame, case: str, larger_is_better: bool, bound_m: float = C.PAPER_FIG11_M) -> str:
    """What one boundary sweep found for one case: the values tested and where Figure 11's RMS
    3-D error crossed ``bound_m`` (findings.boundary_cell: non-monotonic data said as such)."""
    sub = df[df["case"] == case]
    values = [float(v) for v in sub["value"]]
    passes = [r["status"] == "ok" and float(r["rms_error_3d_m"]) < bound_m for _, r in sub.iterrows()]
    return F.boundary_cell(values, passes, larger_is_better)


def _plot(df: pd.DataFrame, label: str, log_x: bool, path: Path, base: str = "near-ideal point mass otherwise") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, fig_key, title in zip(axes, ("rms_error_3d_m", "max_error_3d_m"),
                                  ("RMS 3-D error (window from 40 s)", "max 3-D error"), strict=True):
        for case in dict.fromkeys(df["case"]):
            sub = df[df["case"] == case].sort_values("value")
            ax.plot(sub["value"], sub[fig_key], marker="o", label=case)
        ax.axhline(C.PAPER_FIG11_M, color="k", ls="--", lw=1, label="1 m (the paper)")
        ax.set_yscale("log")
        if log_x:
            ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("m")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Figure 11 gains, combined gusts, {base}")
    savefig(fig, path, dpi=110)  # under a temporary name, renamed
    plt.close(fig)


def _ladder_md(claims: dict[tuple[str, str, str], list[C.Claim]]) -> str:
    cols = [(xf, st) for xf in X_FORMS for st in STARTS]
    plants = list(dict.fromkeys(p for p, _, _ in claims))
    keys = [c.key for c in claims[next(iter(claims))]]
    head = "| claim | plant | " + " | ".join(f"{xf}, {st}" for xf, st in cols) + " |"
    lines = [head, "|---|---|" + "---|" * len(cols)]
    for i, key in enumerate(keys):
        for p in plants:
            cells = []
            for xf, st in cols:
                c = claims[(p, xf, st)][i]
                cells.append(f"{'**holds**' if c.holds else c.verdict}: {c.figures}")
            lines.append(f"| {key} | {p} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _summary_md(claims: dict[tuple[str, str, str], list[C.Claim]]) -> str:
    cols = [(xf, st) for xf in X_FORMS for st in STARTS]
    plants = list(dict.fromkeys(p for p, _, _ in claims))
    keys = [c.key for c in claims[next(iter(claims))]]
    lines = ["| plant | " + " | ".join(keys) + " |", "|---|" + "---|" * len(keys)]
    for p in plants:
        cells = []
        for i in range(len(keys)):
            marks = "".join(_mark(claims[(p, xf, st)][i]) for xf, st in cols)
            cells.append(marks)
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _mark(c: C.Claim) -> str:
    return "-" if not c.comparable else "Y" if c.holds else "n"


def _fig11_md(fig11: pd.DataFrame) -> str:
    lines = ["| plant | x_form | start | status | regime | RMS x / y / z [m] | RMS 3-D [m] | max 3-D [m] |",
             "|---|---|---|---|---|---|---|---|"]
    for _, r in fig11.iterrows():
        lines.append(f"| {r['plant']} | {r['x_form']} | {r['start']} | {r['status']} | {r.get('regime', 'n/a')} | "
                     f"{r['rms_error_x_m']:.2f} / {r['rms_error_y_m']:.2f} / {r['rms_error_z_m']:.2f} | "
                     f"{r['rms_error_3d_m']:.2f} | {r['max_error_3d_m']:.2f} |")
    return "\n".join(lines)


def _findings_md(claims, fig11: pd.DataFrame, bounds) -> str:
    """What the measurements say: each sentence from a rule of harness/report/paper/findings.py."""
    from harness import api

    cols = [(xf, st) for xf in X_FORMS for st in STARTS]
    comb = api.load(project_root() / "scenarios" / "combined.yaml")
    lim = comb.limits

    def row(plant: str, xf: str, st: str):
        r = fig11[(fig11["plant"] == plant) & (fig11["x_form"] == xf) & (fig11["start"] == st)]
        return r.iloc[0] if len(r) else None

    plants = list(dict.fromkeys(fig11["plant"]))
    out = ["## What the measurements say", ""]
    for p in plants:
        if p.startswith("point mass"):
            vals = [row(p, xf, st) for xf, st in cols]
            out.append(f"- *{p}*, Figure 11: RMS 3-D " + ", ".join(
                f"{r['rms_error_3d_m']:.2f} m (max {r['max_error_3d_m']:.2f} m, {xf}, {st}, {r.get('regime', 'n/a')})"
                for r, (xf, st) in zip(vals, cols, strict=True) if r is not None) + ".")
    if "regime" in fig11:
        jsb = fig11[fig11["plant"].str.startswith("JSBSim")]
        pm = fig11[~fig11["plant"].str.startswith("JSBSim")]
        out.append(f"- Figure 11's regimes: on the JSBSim plants {F.regime_counts(list(jsb['regime']))}; on the "
                   f"point masses {F.regime_counts(list(pm['regime']))}.")
        for _, r in jsb[jsb["start"] == STARTS_FIRST].iterrows():
            out.append("- " + F.run_finding(f"*{r['plant']}*, Figure 11, {r['x_form']}", r.to_dict(),
                                           lim.airspeed_min_mps, lim.airspeed_max_mps))
        if (fig11["regime"] == "trapped").any():
            out.append("- " + F.TRAP_MECHANISM)
    for p in plants:
        if "opened" not in p:
            continue
        shipped = f"JSBSim {p.split()[1].rstrip(',')} as shipped"
        if shipped not in plants:
            continue
        parts = []
        for xf, st in cols:
            a, b = row(shipped, xf, st), row(p, xf, st)
            if a is None or b is None:
                continue
            parts.append(f"{xf}, {st}: " + F.ratio_phrase(a["rms_error_y_m"], b["rms_error_y_m"], "RMS E_y") + ", "
                         + F.ratio_phrase(a["rms_error_x_m"], b["rms_error_x_m"], "RMS E_x")
                         + f", regime {a.get('regime', 'n/a')} -> {b.get('regime', 'n/a')}")
        out.append(f"- The roll path: *{shipped}* -> *{p}*, Figure 11: " + "; ".join(parts) + ".")
    factors = {}
    for stem, _, label, _ in BOUNDARIES:
        if stem not in bounds or "Zagi" in label:
            continue
        df = bounds[stem]
        per_value = df.groupby("value")["rms_error_3d_m"].median()
        factors[label.split(" [")[0]] = F.spread_factor(list(per_value))
    out.append("- " + F.moves_sentence(factors, "Figure 11's RMS 3-D error on the near-ideal point mass, the "
                                                "median over the four cases at each value tested, one property "
                                                "varied at a time"))
    g: Any = comb.controller
    if hasattr(g, "delta_dy"):
        out.append("- The derivative term's feedback of the UAV's own heading, analytically: a heading change "
                   "d psi changes de_y/dt by -V d psi, so eq. 14's delta_Dy term changes V_y by -delta_Dy V d psi "
                   "and eq. 16's heading setpoint by -delta_Dy V d psi / V_x: on top of the heading hold's own "
                   "unit feedback, the heading loop's gain is about 1 + delta_Dy V / V_x, "
                   f"{1.0 + g.delta_dy:g} for Figure 11's delta_Dy = {g.delta_dy:g} with V close to V_x.")
    for p in plants:
        parts = []
        for xf, st in cols:
            c = next((c for c in claims.get((p, xf, st), []) if c.key == "2-longitudinal"), None)
            if c is not None:
                parts.append(f"{xf}, {st}: {c.verdict} ({c.figures.split(': ', 1)[-1]})")
        if parts:
            out.append(f"- Claim 2-longitudinal (delta_I lowers the steady E_x) on *{p}*: " + "; ".join(parts) + ".")
    return "\n".join(out)


def _num(x: float | None) -> str:
    return "none" if x is None else f"{x:.3g}"


def _taus(stem: str) -> str:
    """The inner-loop time constants a boundary sweep sets for every case, in words."""
    from harness.config import read_yaml

    common = read_yaml(project_root() / "sweeps" / f"{stem}.yaml").get("set") or {}
    return ", ".join(f"{k.split('.')[-1].removesuffix('_tau_s')} {v:g} s" for k, v in common.items()
                     if k.startswith("backend.") and k.endswith("_tau_s"))


def _render(claims, bounds, measured, fig11, wall_s: float, fidelity: str = "") -> str:
    cases = list(dict.fromkeys(bounds[BOUNDARIES[0][0]]["case"]))
    bl = ["| boundary | " + " | ".join(cases) + " |", "|---|" + "---|" * len(cases)]
    for stem, _, label, better in BOUNDARIES:
        df = bounds[stem]
        bl.append(f"| {label} | " + " | ".join(boundary_cell(df, case, better) for case in cases) + " |")
    ref = bounds["plant_delay"]
    ref0 = ref[ref["value"] == 0]
    ref_txt = ", ".join(f"{r['case']}: RMS {r['rms_error_3d_m']:.2f} m, max {r['max_error_3d_m']:.2f} m"
                        for _, r in ref0.iterrows())
    n_runs = sum(len(v) for v in bounds.values())
    n_ladder = len(claims)
    plants = list(dict.fromkeys(p for p, _, _ in claims))
    return "\n".join([
        "# Where the paper's claims hold: the plant as an experimental variable",
        "",
        "Generated by `make plant-report` (`.venv/bin/python -m harness.report.plant --out docs/reproduction "
        f"--workers 2`; {wall_s / 60:.1f} min here, on 2 cores shared with other work). Every number below "
        "comes from these runs; `--render-only` redraws this page and its figures from the data kept next to "
        "it (`plant_data.json`, `plant_*.csv`). One boundary alone: `.venv/bin/aapf-sweep "
        "sweeps/plant_delay.yaml --workers 2`; Figure 11 on each plant of the ladder: `.venv/bin/aapf-sweep "
        "sweeps/plant_ladder.yaml`.",
        "",
        "## The boundaries of Figure 11",
        "",
        "Figure 11's gains and gusts (`scenarios/combined.yaml`) on the point mass with near-ideal inner "
        f"loops ({_taus('plant_roll_rate')}), one property varied at a time "
        f"(`sweeps/plant_roll_tau.yaml`, `plant_roll_rate.yaml`, `plant_delay.yaml`, `plant_airspeed_tau.yaml`; "
        f"{n_runs} runs in the five boundary sweeps with the one below). "
        f"Near-ideal, no delay: {ref_txt}. "
        "The setpoint delay once more on the point mass with the Zagi's time constants "
        f"(the values measured on the JSBSim Zagi: {_taus('plant_delay_zagi')}; `sweeps/plant_delay_zagi.yaml`).",
        "",
        f"Each cell: whether Figure 11's RMS 3-D error stays under {C.PAPER_FIG11_M:g} m (passes) at the "
        "values tested, from the best plant to the worst, and where that line was crossed; a line crossed "
        "more than once is reported as non-monotonic, with the values that pass:",
        "",
        *bl,
        "",
        *[f"![{label}]({stem}.png)\n" for stem, _, label, _ in BOUNDARIES],
        "The values behind the figures: `plant_*.csv` next to this file.",
        "",
        "## The ladder of plants",
        "",
        "The point mass like each aircraft (`backend: {type: point_mass, like: <name>}`): the point mass fitted "
        "to the aircraft's JSBSim step responses by `aapf-aircraft measure <name>` and declared in "
        "`aircraft/<name>/aircraft.yaml` (`point_mass_model`; docs/aircraft.md), lags and rate limits:",
        "",
        "| aircraft | roll [s] | bank-command rate limit [deg/s] | heading [s] | pitch [s] | airspeed [s] | "
        "airspeed rate limit [m/s^2] |",
        "|---|---|---|---|---|---|---|",
        *[f"| {n} | {tc['roll_tau_s']:.3g} | {_num(tc['roll_rate_limit_deg_s'])} | {tc['heading_tau_s']:.3g} | "
          f"{tc['pitch_tau_s']:.3g} | {tc['airspeed_tau_s']:.3g} | {_num(tc['airspeed_rate_limit_mps2'])} |"
          for n, tc in measured.items()],
        "",
        "Every claim of `harness/metrics/claims.py` on each plant (`sweeps/plant_ladder.yaml`; plus "
        "each aircraft in `aircraft/` as shipped): "
        + ", ".join(f"*{p}*" for p in plants)
        + f"; both `x_form` readings, both starts ({n_ladder} combinations, "
        "Tables 2 and 3 nine runs each, Figure 11 and the high gains one each).",
        "",
        "Figure 11 (`scenarios/combined.yaml`, the paper's gains) on each plant "
        "(also in `plant_ladder_fig11.csv`):",
        "",
        _fig11_md(fig11),
        "",
        "Summary: one letter per column (printed behind, printed on the point, normalized behind, "
        "normalized on the point): Y holds, n does not, - not comparable (a compared run not tracking).",
        "",
        _summary_md(claims),
        "",
        *([fidelity, ""] if fidelity else []),
        _findings_md(claims, fig11, bounds),
        "",
        "## Every claim in full, with the figures it compares",
        "",
        _ladder_md(claims),
        "",
    ])

