"""Where the paper's claims hold: the plant as an experimental variable (issue 12).

``python -m harness.report.plant [--out docs/reproduction] [--workers 2]`` flies

- the ladder: every claim of :mod:`harness.metrics.claims` (Tables 2 and 3, Figure 11,
  the high gains) on each plant of ``sweeps/plant_ladder.yaml`` plus "JSBSim <name> as
  shipped" for every aircraft in ``aircraft/``, with both ``x_form`` readings and both starts;
- the boundaries: ``sweeps/plant_roll_tau.yaml``, ``plant_roll_rate.yaml``,
  ``plant_delay.yaml``, ``plant_airspeed_tau.yaml`` (Figure 11 on the near-ideal point mass,
  one inner-loop property varied) and ``plant_delay_zagi.yaml`` (the delay on the point mass
  with the Zagi's time constants),

and writes ``OUT/plant.md`` with the table and the figures ``OUT/plant_<name>.png``. Every
number in the text is computed from these runs.
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from harness.metrics import claims as C

X_FORMS = ("printed", "normalized")
# The two starts. "behind" is every paper scenario as written (20 m behind, 10 m left of a
# point ramping 10 -> 15 m/s in 2 s); "on the point" starts on it with both at 15 m/s, so no
# integral winds up during a catch-up (the start the paper's figures suggest: their errors
# begin near zero). The boundary sweeps (sweeps/plant_*.yaml) write the same keys.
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
_BASE = {"plant_delay_zagi": "point mass with the Zagi's time constants (issue 12's values) otherwise"}
SEP = " | "
FIG11_COLUMNS = ("plant", "x_form", "start", "rms_error_x_m", "rms_error_y_m", "rms_error_z_m", "rms_error_3d_m",
                 "max_error_3d_m")


def _root() -> Path:
    from harness.config.aircraft import project_root

    return project_root()


def _first_order_fit(u: list[float], y: list[float], dt_s: float) -> float:
    """The time constant [s] of ``y' = (u - y) / tau`` (explicit Euler at ``dt_s``, from
    ``y[0]``) that fits the samples ``y`` driven by ``u`` best (least squares on a log grid)."""
    import numpy as np

    ua, ya = np.asarray(u), np.asarray(y)
    best, best_tau = math.inf, math.nan
    for tau in np.geomspace(max(dt_s, 0.01), 10.0, 300):
        a = dt_s / tau
        yh = np.empty_like(ya)
        yh[0] = ya[0]
        for k in range(len(ya) - 1):
            yh[k + 1] = yh[k] + (ua[k] - yh[k]) * a
        err = float(np.sum((yh - ya) ** 2))
        if err < best:
            best, best_tau = err, float(tau)
    return best_tau


def measure_time_constants(aircraft: str, airspeed_mps: float = 15.0) -> dict[str, float]:
    """The aircraft's inner loops as first-order lags, measured on its JSBSim model from the
    trimmed state at ``airspeed_mps``: roll (attitude vs the roll hold's command, in a 15 deg
    heading step, the command after its rate limit), pitch (a 3 deg pitch step), airspeed
    (a 2 m/s step, the response vs the command after the limits); heading is the autopilot's
    own ``ap/heading-tau-s`` (the point mass's heading law is the same). Seconds."""
    from harness.backends import properties as jp
    from harness.backends.base import InitialConditions, Limits
    from harness.backends.jsbsim import JSBSimBackend

    b = JSBSimBackend(aircraft=aircraft, sim_rate_hz=120.0)
    lim = Limits(math.radians(30.0), math.radians(15.0), 10.0, 20.0)

    def step_response(setpoints: dict[str, float], cmd: jp.Prop, out: jp.Prop, scale: float, seconds: float):
        trim = b.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, airspeed_mps), lim)
        base = {"heading_rad": 0.0, "pitch_rad": trim.pitch_rad, "airspeed_mps": trim.airspeed_mps}
        b.set_setpoints(**base)
        b.step_many(120)
        b.set_setpoints(**{k: base[k] + setpoints.get(k, 0.0) for k in base})
        u, y = [], []
        for _ in range(int(seconds * 120)):
            u.append(b.get_property(cmd))
            y.append(b.get_property(out) * scale)
            b.step()
        return _first_order_fit(u, y, b.dt_s)

    ft = jp.M_PER_FT
    return {
        "roll_tau_s": step_response({"heading_rad": math.radians(15.0)}, jp.AP_ROLL_CMD, jp.PHI, 1.0, 3.0),
        "pitch_tau_s": step_response({"pitch_rad": math.radians(3.0)}, jp.AP_PITCH_CMD, jp.THETA, 1.0, 4.0),
        "airspeed_tau_s": step_response({"airspeed_mps": 2.0}, jp.AP_AIRSPEED_CMD, jp.VT, ft, 12.0),
        "heading_tau_s": b.get_property(jp.AP_HEADING_TAU),
    }


def ladder_plants(measured: Mapping[str, Mapping[str, float]] | None = None) -> list[tuple[str, dict[str, Any]]]:
    """(label, overrides): the point masses of sweeps/plant_ladder.yaml, then for every aircraft
    in aircraft/ a point mass with its measured time constants (``measured``, by aircraft) and
    its JSBSim model as shipped, then the ladder's other JSBSim rows."""
    from harness.config import read_yaml
    from harness.config.aircraft import aircraft_names

    ladder = read_yaml(_root() / "sweeps" / "plant_ladder.yaml")
    cases = [(c["label"], dict(c.get("set") or {})) for c in ladder["cases"]]
    point = [c for c in cases if c[1].get("backend.type") == "point_mass"]
    rest = [c for c in cases if c[1].get("backend.type") != "point_mass"]
    own = []
    for name in aircraft_names():
        if measured and name in measured:
            tc = measured[name]
            own.append((f"point mass, {name} time constants",
                        {"backend.type": "point_mass", **{f"backend.{k}": round(v, 3) for k, v in tc.items()}}))
        own.append((f"JSBSim {name} as shipped", {"aircraft": name}))
    return point + own + rest


def _fly(base: str, rows: Sequence[tuple[str, Mapping[str, Any]]], work: Path, workers: int | None,
         extra_set: Mapping[str, Any] | None = None) -> pd.DataFrame:
    """One sweep on scenarios/<base>.yaml with the given labelled cases; its results table."""
    from harness.sweep import run_sweep, sweep_from_dict

    data = {"name": base, "base": str(_root() / "scenarios" / f"{base}.yaml"), "set": dict(extra_set or {}),
            "cases": [{"label": lab, "set": dict(s)} for lab, s in rows]}
    out = work / f"{base}.csv"
    run_sweep(sweep_from_dict(data), out=out, workers=workers, force=True)
    return pd.read_csv(out)


def _table_rows(name: str) -> list[tuple[str, dict[str, Any]]]:
    from harness.config import read_yaml

    data = read_yaml(_root() / "sweeps" / f"{name}.yaml")
    common = dict(data.get("set") or {})
    return [(c["label"], {**common, **(c.get("set") or {})}) for c in data["cases"]]


def run_ladder(work: Path, workers: int | None,
               measured: Mapping[str, Mapping[str, float]] | None = None,
               ) -> tuple[dict[tuple[str, str, str], list[C.Claim]], pd.DataFrame]:
    """Every claim on every (plant, x_form, start); and the Figure 11 rows (plant, x_form,
    start, the figures)."""
    plants = ladder_plants(measured)
    combos = [(p, xf, st) for p, _ in plants for xf in X_FORMS for st in STARTS]
    sets = {p: s for p, s in plants}

    def over(p: str, xf: str, st: str) -> dict[str, Any]:
        return {**sets[p], **STARTS[st], "controller.x_form": xf}

    out: dict[tuple[str, str, str], list[C.Claim]] = {c: [] for c in combos}
    for table, axis, scen in (("table2", "y", "lateral"), ("table3", "x", "longitudinal")):
        rows = _table_rows(table)
        cases = [(SEP.join((*c, lab)), {**s, **over(*c)}) for c in combos for lab, s in rows]
        df = _fly(scen, cases, work, workers)
        parts = df["label"].str.split(SEP, regex=False)
        for c in combos:
            mask = parts.str[:3].apply(tuple) == c
            sub = df[mask].copy()
            sub["label"] = parts[mask].str[3]
            out[c].extend(C.table_claims(sub, axis, scen))
    fig11 = pd.DataFrame()
    for scen in ("combined", "high_gain"):
        df = _fly(scen, [(SEP.join(c), over(*c)) for c in combos], work, workers)
        if scen == "combined":
            fig11 = df.copy()
            parts = fig11["label"].str.split(SEP, regex=False)
            fig11["plant"], fig11["x_form"], fig11["start"] = parts.str[0], parts.str[1], parts.str[2]
        for c in combos:
            row = df[df["label"] == SEP.join(c)].iloc[0].to_dict()
            if scen == "combined":
                out[c].append(C.bounded_claim(row, "5-combined",
                                              "combined gusts, Figure 11 gains: the error stays bounded"))
                out[c].append(C.fig11_under_1m(row))
            else:
                out[c].append(C.bounded_claim(row, "6-high-gain", "every gain above 10,000: the error stays bounded"))
    return out, fig11


def run_boundaries(work: Path, workers: int | None) -> dict[str, pd.DataFrame]:
    from harness.sweep import load_sweep, run_sweep

    out = {}
    for stem, key, _, _ in BOUNDARIES:
        path = _root() / "sweeps" / f"{stem}.yaml"
        csv = work / f"{stem}.csv"
        run_sweep(load_sweep(path), out=csv, workers=workers, force=True)
        df = pd.read_csv(csv)
        df["value"] = df[key]  # the varied path is a column of its own (harness/sweep/expand.py)
        df["case"] = df["label"]
        out[stem] = df
    return out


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
    fig.savefig(path, dpi=110)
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
                cells.append(f"{'**holds**' if c.holds else 'no'}: {c.figures}")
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
            marks = "".join("Y" if claims[(p, xf, st)][i].holds else "n" for xf, st in cols)
            cells.append(marks)
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def build(out: Path, workers: int | None) -> Path:
    """Fly the study, keep its data next to the report (``plant_*.csv``, ``plant_data.json``),
    draw the figures and write ``plant.md``."""
    import json

    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="plant-work-"))
    try:
        from harness.config.aircraft import aircraft_names

        measured = {name: measure_time_constants(name) for name in aircraft_names()}
        bounds = run_boundaries(work, workers)
        claims, fig11 = run_ladder(work, workers, measured)
        fig11.to_csv(out / "plant_ladder_fig11.csv", index=False, float_format="%.6g",
                     columns=[*FIG11_COLUMNS[:3], "status", *FIG11_COLUMNS[3:]])
        for stem, _, _, _ in BOUNDARIES:
            bounds[stem].to_csv(out / f"{stem}.csv", index=False, float_format="%.6g",
                                columns=["case", "value", "status", "rms_error_3d_m", "max_error_3d_m",
                                         "rms_error_x_m", "rms_error_y_m", "rms_error_z_m"])
    finally:
        shutil.rmtree(work, ignore_errors=True)
    data = {"wall_s": time.perf_counter() - t0, "measured": measured,
            "claims": [{"plant": p, "x_form": xf, "start": st,
                        "claims": [{"key": c.key, "statement": c.statement, "holds": c.holds, "figures": c.figures}
                                   for c in cl]} for (p, xf, st), cl in claims.items()]}
    (out / "plant_data.json").write_text(json.dumps(data, indent=1) + "\n")
    return render(out)


def render(out: Path) -> Path:
    """``plant.md`` and the boundary figures from the data :func:`build` kept in ``out``."""
    import json

    data = json.loads((out / "plant_data.json").read_text())
    claims = {(d["plant"], d["x_form"], d["start"]): [C.Claim(**c) for c in d["claims"]] for d in data["claims"]}
    bounds = {stem: pd.read_csv(out / f"{stem}.csv") for stem, _, _, _ in BOUNDARIES}
    for stem, _, label, _ in BOUNDARIES:
        _plot(bounds[stem], label, stem in ("plant_roll_tau", "plant_roll_rate", "plant_airspeed_tau"),
              out / f"{stem}.png", _BASE.get(stem, "near-ideal point mass otherwise"))
    fig11 = pd.read_csv(out / "plant_ladder_fig11.csv")
    path = out / "plant.md"
    path.write_text(_render(claims, bounds, data["measured"], fig11, data["wall_s"]))
    return path


def _fig11_md(fig11: pd.DataFrame) -> str:
    lines = ["| plant | x_form | start | status | RMS x / y / z [m] | RMS 3-D [m] | max 3-D [m] |",
             "|---|---|---|---|---|---|---|"]
    for _, r in fig11.iterrows():
        lines.append(f"| {r['plant']} | {r['x_form']} | {r['start']} | {r['status']} | "
                     f"{r['rms_error_x_m']:.2f} / {r['rms_error_y_m']:.2f} / {r['rms_error_z_m']:.2f} | "
                     f"{r['rms_error_3d_m']:.2f} | {r['max_error_3d_m']:.2f} |")
    return "\n".join(lines)


def _findings_md(claims, fig11: pd.DataFrame, bounds) -> str:
    """The mechanisms, each with the measured figures that support it."""
    cols = [(xf, st) for xf in X_FORMS for st in STARTS]

    def row(plant: str, xf: str, st: str):
        r = fig11[(fig11["plant"] == plant) & (fig11["x_form"] == xf) & (fig11["start"] == st)]
        return r.iloc[0] if len(r) else None

    plants = list(dict.fromkeys(fig11["plant"]))
    out = ["## What the measurements say", ""]
    for p in plants:
        if p.startswith("point mass"):
            vals = [row(p, xf, st) for xf, st in cols]
            out.append(f"- *{p}*, Figure 11: RMS 3-D " + ", ".join(
                f"{r['rms_error_3d_m']:.2f} m (max {r['max_error_3d_m']:.2f} m, {xf}, {st})"
                for r, (xf, st) in zip(vals, cols, strict=True) if r is not None) + ".")
    for p in plants:
        if "opened" not in p:
            continue
        shipped = f"JSBSim {p.split()[1].rstrip(',')} as shipped"
        if shipped not in plants:
            continue
        parts = []
        for xf, st in cols:
            a, b = row(shipped, xf, st), row(p, xf, st)
            parts.append(f"{xf}, {st}: RMS E_y {a['rms_error_y_m']:.1f} -> {b['rms_error_y_m']:.1f} m, "
                         f"RMS E_x {a['rms_error_x_m']:.1f} -> {b['rms_error_x_m']:.1f} m")
        out.append(f"- The roll path: *{shipped}* -> *{p}*, Figure 11: " + "; ".join(parts) + ". What the "
                   "opened roll path leaves in E_x is the ahead trap of eq. 16-18: once the UAV is ahead, the "
                   "deceleration branch drives V_x towards 0, the heading offset atan2(V_y, V_x) towards "
                   "+-90 deg and |V| (eq. 18), now mostly V_y, holds the airspeed at its limit: a property "
                   "of the law, not of the aircraft.")
    df = bounds["plant_airspeed_tau"]
    per_value = []
    for v in sorted(set(df["value"])):
        sub = df[df["value"] == v]["rms_error_3d_m"]
        per_value.append(f"{v:g} s: {sub.min():.2f}-{sub.max():.2f} m")
    out.append("- The airspeed loop is not the cause: Figure 11's RMS 3-D error over the four cases against the "
               "airspeed time constant, the rest near-ideal: " + "; ".join(per_value) + ". The bank-command rate "
               "limit, the roll lag and the setpoint delay move it by orders of magnitude (table above).")
    out.append("- Why the roll path: a UAV heading change d psi changes de_y/dt by -V d psi, so eq. 14's "
               "delta_Dy term changes V_y by -delta_Dy V d psi and eq. 16's heading setpoint by "
               "-delta_Dy V d psi / V_x. The D term feeds the UAV's own heading back with a gain of "
               "delta_Dy V / V_x, on top of the heading hold's own unit feedback: the heading loop's gain is "
               "about 1 + delta_Dy V / V_x, 11 for delta_Dy = 10 and V close to V_x. That puts the "
               "crossover where only a fast, unlimited roll response can follow.")
    for p in plants:
        parts = []
        for xf, st in cols:
            c = next(c for c in claims[(p, xf, st)] if c.key == "2-longitudinal")
            parts.append(f"{xf}, {st}: {'holds' if c.holds else 'no'} ({c.figures.split(': ', 1)[-1]})")
        out.append(f"- Claim 2-longitudinal (delta_I lowers the steady E_x) on *{p}*: " + "; ".join(parts) + ".")
    out.append("  From behind, the catch-up winds the x integral's accumulator negative before the gusts; its "
               "sign gate (eq. 8) then holds I_x at zero while the steady tailwind holds the UAV ahead, so "
               "delta_I has nothing to act on (the logged `term_i_x`, `term_acc_x` of any such run show it). "
               "Started on the point there is no catch-up to wind it.")
    return "\n".join(out)


def _render(claims, bounds, measured, fig11, wall_s: float) -> str:
    cases = list(dict.fromkeys(bounds[BOUNDARIES[0][0]]["case"]))
    bl = ["| boundary | " + " | ".join(cases) + " |", "|---|" + "---|" * len(cases)]
    for stem, _, label, better in BOUNDARIES:
        df = bounds[stem]
        word = "at least" if better else "at most"
        cells = []
        for case in cases:
            v = boundary_value(df, case, better)
            cells.append("none tested" if math.isnan(v) else f"{word} {v:g}")
        bl.append(f"| {label} | " + " | ".join(cells) + " |")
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
        "loops (roll and pitch 0.02 s, airspeed and heading 0.05 s), one property varied at a time "
        f"(`sweeps/plant_roll_tau.yaml`, `plant_roll_rate.yaml`, `plant_delay.yaml`, `plant_airspeed_tau.yaml`; "
        f"{n_runs} runs in the five boundary sweeps with the one below). "
        f"Near-ideal, no delay: {ref_txt}. "
        "The setpoint delay once more on the point mass with the Zagi's time constants "
        "(issue 12's values: roll 0.12 s, pitch 0.4 s, "
        "airspeed 1.6 s, heading 1.2 s; `sweeps/plant_delay_zagi.yaml`), whose slower heading loop "
        "tolerates more delay.",
        "",
        "The worst value of each property for which the RMS 3-D error stays under 1 m "
        "(every better value tested too):",
        "",
        *bl,
        "",
        *[f"![{label}]({stem}.png)\n" for stem, _, label, _ in BOUNDARIES],
        "The values behind the figures: `plant_*.csv` next to this file.",
        "",
        "## The ladder of plants",
        "",
        "Each aircraft's inner loops as first-order lags, measured on its JSBSim model "
        "(`measure_time_constants` in `harness/report/plant.py`: step responses from the trim at 15 m/s; "
        "the roll lag excludes the bank-command rate limit, which the point mass of that row does not have):",
        "",
        "| aircraft | roll [s] | pitch [s] | airspeed [s] | heading (ap/heading-tau-s) [s] |",
        "|---|---|---|---|---|",
        *[f"| {n} | {tc['roll_tau_s']:.3g} | {tc['pitch_tau_s']:.3g} | {tc['airspeed_tau_s']:.3g} | "
          f"{tc['heading_tau_s']:.3g} |" for n, tc in measured.items()],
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
        "normalized on the point): Y holds, n does not.",
        "",
        _summary_md(claims),
        "",
        _findings_md(claims, fig11, bounds),
        "",
        "## Every claim in full, with the figures it compares",
        "",
        _ladder_md(claims),
        "",
    ])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.report.plant", description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"))
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--render-only", action="store_true",
                   help="redraw plant.md and its figures from the data a previous run kept in --out")
    args = p.parse_args(argv)
    print(f"wrote {render(args.out) if args.render_only else build(args.out, args.workers)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
