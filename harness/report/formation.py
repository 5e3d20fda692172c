"""The datalink study: a formation sweep, its long CSV, its plots and report section.

    python -m harness.report.formation sweeps/formation_datalink.yaml \\
        --csv runs/formation_datalink.csv --out docs/reproduction

The sweep file is the ordinary format (harness/sweep/spec.py), expanded by
``harness.sweep.expand`` (dotted paths such as ``formation.datalink.rate_hz``); each run is
a formation flown by ``harness.sim.formation``. ``aapf-sweep``'s CSV has one fixed header of
single-UAV figures, so this driver writes its own, in the LONG format: one row per run and
follower. Why long: the number and the names of the followers differ from one formation to
the next, a long table keeps one header for all of them, and a controller's curve is a
plain filter of it (one column ``controller``), where a wide row would need a column per
follower and figure (4 x 40 here) and a new header for every formation. The formation's own
figures (``min_separation_m``, ...) repeat on each of its followers' rows.

Every number in the generated Markdown comes from the CSV; none is typed in.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from harness.outputs.owned import atomic_path, savefig, write_text

FIGURES = ("rms_error_x_m", "rms_error_y_m", "rms_error_z_m", "rms_error_3d_m", "max_error_3d_m",
           "rms_heading_setpoint_rate_dps", "rms_pitch_setpoint_rate_dps", "rms_airspeed_setpoint_rate_mps2",
           "rms_roll_deg", "rms_aileron_deg", "rms_elevator_deg")
LINK = ("rate_hz", "latency_s", "position_noise_m", "velocity_noise_mps", "dropout_probability", "estimator",
        "course_rate")
COLUMNS = (("label", "case", "follower", "controller") + LINK + ("status",) + FIGURES
           + ("rms_d_term_mps", "messages_sent", "messages_dropped", "min_separation_m", "loss_of_separation",
              "wall_s"))
REFERENCE = "exact"


def _d_term_rms(df: pd.DataFrame, window_start_s: float) -> float:
    """RMS over the window of the AAPF-PID's derivative contribution (3-D, m/s); NaN for a
    controller without one (the baselines log theirs under other names)."""
    cols = [f"term_d_contrib_{a}" for a in "xyz"]
    if not all(c in df.columns for c in cols):
        return math.nan
    w = df[df["time_s"] >= window_start_s - 1e-9]
    d = np.sqrt(sum(w[c].to_numpy() ** 2 for c in cols))
    return float(np.sqrt(np.mean(d ** 2))) if len(d) else math.nan


def run_rows(label: str, case: str, scenario) -> list[dict[str, Any]]:
    """Fly one formation; one row per follower."""
    from harness.sim.formation import run_formation

    t0 = time.perf_counter()
    res = run_formation(scenario)
    wall = time.perf_counter() - t0
    rows = []
    for i, (name, r) in enumerate(zip(res.names, res.followers, strict=True)):
        f = scenario.followers[i]
        dl = f.datalink or scenario.formation.datalink
        s = r.summary
        row: dict[str, Any] = {"label": label, "case": case, "follower": name, "controller": f.controller.type,
                               "status": s["status"]}
        row.update({k: getattr(dl, k) for k in LINK})
        row.update({k: s.get(k, math.nan) for k in FIGURES})
        row["rms_d_term_mps"] = _d_term_rms(r.timeseries, scenario.metrics.window_start_s)
        row["messages_sent"] = res.links[i]["sent"]
        row["messages_dropped"] = res.links[i]["dropped"]
        row["min_separation_m"] = res.separation.min_m
        row["loss_of_separation"] = res.separation.loss
        row["wall_s"] = wall
        rows.append(row)
    return rows


def _job(args: tuple[str, str, Any]) -> list[dict[str, Any]]:
    return run_rows(*args)


def run_study(sweep_path: Path, csv_path: Path, workers: int = 2) -> pd.DataFrame:
    from harness.config import load_scenario
    from harness.sweep.expand import _as_sweep, expand

    runs = expand(sweep_path)
    sw = _as_sweep(sweep_path)
    base = load_scenario(sw.base_path)
    jobs = [(REFERENCE, REFERENCE, base)]  # the exact link: the reference of every ratio
    for r in runs:  # a case's label is its grid points' too: the link's values make each run's
        dl = r.scenario.formation.datalink
        jobs.append((f"{r.label} / {dl.rate_hz:g} Hz / {dl.latency_s:g} s", r.label, r.scenario))
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        for out in pool.map(_job, jobs):
            rows.extend(out)
    wall = time.perf_counter() - t0
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(csv_path) as tmp, open(tmp, "w", newline="") as fh:  # renamed when whole
        w = csv.DictWriter(fh, fieldnames=list(COLUMNS), lineterminator="\n")
        w.writeheader()
        for row in rows:
            w.writerow({k: ("" if v is None else repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    print(f"{len(jobs)} formation runs, {len(rows)} rows in {wall:.0f} s -> {csv_path}", file=sys.stderr)
    return pd.read_csv(csv_path)


# --- the report ------------------------------------------------------------------------------

def controllers_in(df: pd.DataFrame) -> list[str]:
    """The controllers the runs flew, in the registry's order (then any other, sorted): the
    study's rows and curves follow its data, so a new controller needs no edit here."""
    from harness.controllers import controller_types

    flown = set(df["controller"].dropna())
    return [c for c in controller_types() if c in flown] + sorted(flown - set(controller_types()))


def _g(v: float) -> str:
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.3g}"


def _pick(df: pd.DataFrame, case: str, rate: float, latency: float) -> pd.DataFrame:
    return df[(df["case"] == case) & (df["rate_hz"] == rate) & (df["latency_s"] == latency)]


def _value(df: pd.DataFrame, controller: str, key: str) -> float:
    v = df[df["controller"] == controller][key]
    return float(v.iloc[0]) if len(v) else math.nan


def table(df: pd.DataFrame, key: str, conditions: list[tuple[str, str, float, float]]) -> str:
    """Markdown: a row per controller, a column per condition (title, case, rate, latency)."""
    ref = df[df["case"] == REFERENCE]
    head = "| controller | exact link | " + " | ".join(c[0] for c in conditions) + " |"
    lines = [head, "|" + "---|" * (len(conditions) + 2)]
    for ctl in controllers_in(df):
        cells = [_g(_value(ref, ctl, key))]
        for _, case, rate, lat in conditions:
            sel = _pick(df, case, rate, lat)
            v = _value(sel, ctl, key)
            bad = (sel[sel["controller"] == ctl]["status"] != "ok").any()
            cells.append(_g(v) + (" (diverged)" if bad else ""))
        lines.append(f"| {ctl} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _plot_vs(df: pd.DataFrame, x: str, fixed: dict[str, float], cases: list[str], key: str, ylabel: str,
             path: Path, logy: bool = False) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.6), sharey=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    ref = df[df["case"] == REFERENCE]
    for ax, case in zip(axes, cases, strict=True):
        sel = df[df["case"] == case]
        for k, v in fixed.items():
            sel = sel[sel[k] == v]
        for ctl in controllers_in(df):
            s = sel[sel["controller"] == ctl].sort_values(x)
            line, = ax.plot(s[x], s[key], "o-", lw=1.2, ms=4, label=ctl)
            r = _value(ref, ctl, key)
            if math.isfinite(r):
                ax.axhline(r, color=line.get_color(), lw=0.7, ls=":")
        ax.set_title(f"{case} ({', '.join(f'{k} {v:g}' for k, v in fixed.items())})", fontsize=9)
        ax.set_xlabel(x.replace("_", " "))
        if logy:
            ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel(ylabel)
    axes[0].legend(fontsize=8, title="dotted: exact link", title_fontsize=7)
    savefig(fig, path, dpi=100)  # under a temporary name, renamed
    plt.close(fig)
    return path


_Plot = tuple[str, dict[str, float], list[str], str, str, str, bool]
_Cond = tuple[str, str, float, float]  # title, case, rate_hz, latency_s


def build_report(df: pd.DataFrame, out_dir: Path, command: str, wall_s: float | None = None) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    cases = [c for c in dict.fromkeys(df["case"]) if c != REFERENCE]
    noise_cases = [c for c in ("no noise", "noise 1 m", "noise 3 m") if c in cases]
    variants = [c for c in ("noise 1 m", "noise 1 m, hold", "noise 1 m, differenced rate", "noise 1 m, dropouts")
                if c in cases]
    # the plots, written beside formation.md: (x, fixed, panels, figure, label, file, log y)
    plots: tuple[_Plot, ...] = (("rate_hz", {"latency_s": 0.2}, noise_cases, "rms_error_3d_m", "RMS 3-D error [m]",
              "formation_rate.png", False),
             ("latency_s", {"rate_hz": 10.0}, noise_cases, "rms_error_3d_m", "RMS 3-D error [m]",
              "formation_latency.png", False),
             ("rate_hz", {"latency_s": 0.2}, noise_cases, "rms_heading_setpoint_rate_dps",
              "RMS heading setpoint rate [deg/s]", "formation_effort.png", True),
             ("rate_hz", {"latency_s": 0.2}, variants, "rms_error_3d_m", "RMS 3-D error [m]",
              "formation_estimators.png", False))
    for x, fixed, panels, key, label, name, logy in plots:
        _plot_vs(df, x, fixed, panels, key, label, out_dir / name, logy=logy)
    conds: list[_Cond] = [
             ("10 Hz, 0.2 s, no noise", "no noise", 10, 0.2), ("2 Hz, 0.5 s, no noise", "no noise", 2, 0.5),
             ("10 Hz, 0.2 s, 1 m", "noise 1 m", 10, 0.2), ("10 Hz, 0.2 s, 3 m", "noise 3 m", 10, 0.2),
             ("20 Hz, 0 s, 3 m", "noise 3 m", 20, 0.0), ("10 Hz, 0.2 s, 1 m, dropouts", "noise 1 m, dropouts", 10, 0.2)]
    conds = [c for c in conds if c[1] in cases]
    est: list[_Cond] = [("extrapolate", "noise 1 m", 10, 0.2), ("hold", "noise 1 m, hold", 10, 0.2),
           ("differenced rate", "noise 1 m, differenced rate", 10, 0.2)]
    est = [c for c in est if c[1] in cases]

    # Where the derivative terms amplify the noise: the AAPF-PID's D contribution against the
    # noise, at each rate (latency 0.2 s): its growth from no noise to 1 m and to 3 m.
    amp_lines = ["| rate [Hz] | D term, no noise [m/s] | D term, 1 m [m/s] | D term, 3 m [m/s] "
                 "| heading setpoint rate, no noise / 1 m / 3 m [deg/s] |", "|---|---|---|---|---|"]
    for rate in sorted(df[df["case"] == "no noise"]["rate_hz"].dropna().unique()):
        d = [_value(_pick(df, c, rate, 0.2), "aapf_pid", "rms_d_term_mps") for c in noise_cases]
        h = [_value(_pick(df, c, rate, 0.2), "aapf_pid", "rms_heading_setpoint_rate_dps") for c in noise_cases]
        amp_lines.append(f"| {rate:g} | " + " | ".join(_g(v) for v in d) + " | " + " / ".join(_g(v) for v in h) + " |")

    # the worst degradation of each controller (ratio to its exact-link RMS), over the whole grid
    ref = df[df["case"] == REFERENCE]
    worst_lines = ["| controller | exact RMS 3-D [m] | worst RMS 3-D [m] | at | ratio | runs diverged |",
                   "|---|---|---|---|---|---|"]
    for ctl in controllers_in(df):
        sel = df[(df["controller"] == ctl) & (df["case"] != REFERENCE)]
        r0 = _value(ref, ctl, "rms_error_3d_m")
        if not len(sel):
            continue
        w = sel.loc[sel["rms_error_3d_m"].idxmax()]
        worst_lines.append(f"| {ctl} | {_g(r0)} | {_g(w['rms_error_3d_m'])} | {w['case']}, {w['rate_hz']:g} Hz, "
                           f"{w['latency_s']:g} s | {_g(w['rms_error_3d_m'] / r0)} | "
                           f"{int((sel['status'] != 'ok').sum())} of {len(sel)} |")
    n_runs = df["label"].nunique()
    findings = _findings(df)
    took = f", {wall_s:.0f} s wall on 2 workers" if wall_s else ""
    text = f"""# Formation flight: the datalink study

Generated by `{command}` from {n_runs} formation runs ({len(df)} follower rows{took}); every number
below is read from that CSV (long format, one row per run and follower: harness/report/formation.py
says why).

The formation: scenarios/formation_study.yaml. Four followers of the virtual point, one per
controller (the AAPF-PID with the gains tuned for the Zagi, docs/tuning.md; the linear PID,
symmetric APF and L1 pursuit baselines with their defaults, docs/baselines.md), all in the same
horizontal slot 20 m behind the point, 25 m apart in height, so that each meets the same
problem. The link's seed is fixed: the four receive the same messages. Route: 20 s north, a 90
deg left turn at 3 deg/s, straight; a 2 m/s lateral gust at 15 s; figures over 20-80 s.
The link (harness/sim/datalink.py): messages at `rate_hz`, `latency_s` late, white GNSS-like
noise per axis ("1 m": 1 m horizontal, 1.5 m vertical, 0.1 m/s; "3 m": three times that),
dead-reckoned along the arc between messages (`extrapolate`) unless the case says `hold`; the
course rate sent by the leader unless `differenced` from the received courses. The sweep:
sweeps/formation_datalink.yaml; the exact link (the plain run's) is the reference.

## What the runs say

{findings}

## RMS 3-D tracking error [m]

{table(df, "rms_error_3d_m", conds)}

## Control effort: RMS heading setpoint rate [deg/s]

{table(df, "rms_heading_setpoint_rate_dps", conds)}

## The estimator (1 m noise, 10 Hz, 0.2 s): RMS 3-D error [m]

{table(df, "rms_error_3d_m", est)}

## Worst case over the grid

{chr(10).join(worst_lines)}

## Where the AAPF-PID's derivative terms amplify the noise (latency 0.2 s)

RMS over the window of the derivative contribution (3-D, `term_d_contrib_*`), and the RMS rate
of the heading setpoint it drives, per message rate and noise level:

{chr(10).join(amp_lines)}

## Plots

![RMS error against message rate](formation_rate.png)

![RMS error against latency](formation_latency.png)

![Heading setpoint activity against message rate](formation_effort.png)

![Estimators and dropouts](formation_estimators.png)
"""
    path = out_dir / "formation.md"
    write_text(path, text)
    return path


def _findings(df: pd.DataFrame) -> str:
    """Statements computed from the CSV, each by a rule of harness/report/paper/findings.py."""
    from harness.report.paper import findings as F

    ref = df[df["case"] == REFERENCE]
    out = []
    controllers = controllers_in(df)
    clean = df[df["case"] == "no noise"]
    if len(clean):
        worst = {c: float(clean[clean["controller"] == c]["rms_error_3d_m"].max()) / _value(ref, c, "rms_error_3d_m")
                 for c in controllers}
        out.append("- " + F.link_matters_sentence(worst, "Without noise (the follower dead-reckons the messages "
                                                          "along their arc), rate and latency"))
    for case in ("noise 1 m", "noise 3 m"):
        sel = df[df["case"] == case]
        if not len(sel):
            continue
        ratios = {c: float(np.median(sel[sel["controller"] == c]["rms_error_3d_m"])) / _value(ref, c, "rms_error_3d_m")
                  for c in controllers}
        n = len(sel[sel["controller"] == controllers[0]])
        spread = {c: F.spread_sentence(int((sel[sel["controller"] == c]["rms_error_3d_m"] > F.FAR_OFF_M).sum()), n,
                                       ratios[c]) for c in controllers}
        out.append(f"- {case.capitalize()} (dead reckoning): " + F.reaches_sentence(ratios, "RMS 3-D error")
                   + "; over the grid: " + "; ".join(f"{c} {v}" for c, v in spread.items()) + ".")
    sel = df[df["case"] == "noise 1 m"]
    if len(sel):
        eff = {c: float(np.median(sel[sel["controller"] == c]["rms_heading_setpoint_rate_dps"]))
               / _value(ref, c, "rms_heading_setpoint_rate_dps") for c in controllers}
        out.append("- With 1 m noise " + F.reaches_sentence(eff, "RMS heading setpoint rate")
                   + "; the table below shows the AAPF-PID's D contribution against noise and rate.")
    d0 = df[(df["case"] == "no noise") & (df["controller"] == "aapf_pid")]["rms_d_term_mps"]
    d1 = df[(df["case"] == "noise 1 m") & (df["controller"] == "aapf_pid")]["rms_d_term_mps"]
    if len(d0) and len(d1):
        out.append("- " + F.amplification_sentence(float(d0.median()), float(d1.min()), float(d1.max())))
    hold = df[df["case"] == "noise 1 m, hold"]
    ext = df[df["case"] == "noise 1 m"]
    if len(hold) and len(ext):
        rows = []
        for c in controllers:
            h = float(np.median(hold[hold["controller"] == c]["rms_error_3d_m"]))
            e = float(np.median(ext[ext["controller"] == c]["rms_error_3d_m"]))
            rows.append(F.lower_sentence({"hold": h, "extrapolate": e}, f"{c}'s error"))
        out.append("- Holding the last message instead of dead-reckoning it (1 m noise, median RMS 3-D over the "
                   "grid; holding delays the point by the age of the message, extrapolating carries the noisy "
                   "velocity forward): " + " ".join(rows))
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.report.formation", description=__doc__.splitlines()[0])
    p.add_argument("sweep", type=Path)
    p.add_argument("--csv", type=Path, default=Path("runs/formation_datalink.csv"))
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--report-only", action="store_true", help="rebuild the Markdown and plots from --csv")
    args = p.parse_args(argv)
    t0 = time.perf_counter()
    df = pd.read_csv(args.csv) if args.report_only else run_study(args.sweep, args.csv, args.workers)
    wall = None if args.report_only else time.perf_counter() - t0
    command = f"python -m harness.report.formation {args.sweep} --csv {args.csv} --out {args.out}"
    print(build_report(df, args.out, command, wall))
    return 0


if __name__ == "__main__":
    sys.exit(main())
