"""'Which controller to fly': the held-out comparison, from the evaluation CSVs.

For each aircraft and scenario family: every controller's mean, spread (standard
deviation), worst case and the 95 % confidence interval of the mean (Student's t over the
family's runs: seeds x cases) of each figure of merit, as a Markdown table and a box plot.
Every number is read from the CSVs written by ``aapf-tune --evaluate``; none is typed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from harness.outputs.owned import is_matplotlib_png, refuse_to_replace, savefig, starts_with, write_text

TITLE = "# Which controller to fly"

FIGURES = (
    ("rms_error_3d_m", "RMS 3-D error, m"),
    ("max_error_3d_m", "max 3-D error, m"),
    ("rms_heading_setpoint_rate_dps", "RMS heading-setpoint rate, deg/s"),
)
# Student's t, two-sided 95 %, by degrees of freedom (1..30); beyond, the normal 1.96.
_T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
         2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
         2.045, 2.042)


def t975(dof: int) -> float:
    if dof < 1:
        return math.nan
    return _T975[dof - 1] if dof <= len(_T975) else 1.96


def stats(values: Sequence[float]) -> dict[str, float]:
    """n, mean, sample standard deviation, worst (max) and the 95 % CI half-width of the mean."""
    v = [float(x) for x in values if x is not None and math.isfinite(float(x))]
    n = len(v)
    if n == 0:
        return {"n": 0, "mean": math.nan, "std": math.nan, "worst": math.nan, "ci95": math.nan}
    mean = sum(v) / n
    std = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1)) if n > 1 else math.nan
    ci = t975(n - 1) * std / math.sqrt(n) if n > 1 else math.nan
    return {"n": n, "mean": mean, "std": std, "worst": max(v), "ci95": ci}


def _fmt(x: float) -> str:
    return "n/a" if not math.isfinite(x) else f"{x:.3g}"


def frame(csv: Path, run_ids: set[str] | None = None) -> pd.DataFrame:
    from harness.tune.evaluate import parse_label

    df = pd.read_csv(csv)
    if run_ids is not None:
        df = df[df["run_id"].isin(run_ids)].reset_index(drop=True)
    parts = [parse_label(lab) for lab in df["label"]]
    df["family"] = [p[0] for p in parts]
    df["case"] = [p[1] for p in parts]
    df["seed_"] = [p[2] for p in parts]
    df["controller_label"] = [p[3] for p in parts]
    return df


def family_table(df: pd.DataFrame, order: Sequence[str]) -> list[dict[str, Any]]:
    """One row per controller: runs, lost runs, and the statistics of each figure over the
    runs that stayed ok (a lost run has no figures; it is counted, and makes the worst 'lost')."""
    rows = []
    for label in order:
        sub = df[df["controller_label"] == label]
        if sub.empty:
            continue
        ok = sub[sub["status"] == "ok"]
        row: dict[str, Any] = {"controller": label, "runs": len(sub), "lost": int((sub["status"] != "ok").sum())}
        for key, _ in FIGURES:
            row[key] = stats(ok[key].tolist() if key in ok else [])
        rows.append(row)
    return rows


def markdown_table(rows: list[dict[str, Any]], tuned: set[str]) -> str:
    head = ["controller", "runs", "lost"]
    for _, name in FIGURES[:2]:
        head += [f"{name}: mean ± 95% CI", "sd", "worst"]
    head += [f"{FIGURES[2][1]}: mean"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    means = [r["rms_error_3d_m"]["mean"] for r in rows if r["lost"] == 0]
    best = min((m for m in means if math.isfinite(m)), default=math.nan)
    for r in rows:
        name = f"{r['controller']} (tuned)" if r["controller"] in tuned else r["controller"]
        cells = [name, str(r["runs"]), str(r["lost"])]
        for key, _ in FIGURES[:2]:
            s = r[key]
            mean = f"{_fmt(s['mean'])} ± {_fmt(s['ci95'])}"
            if key == "rms_error_3d_m" and r["lost"] == 0 and s["mean"] == best:
                mean = f"**{mean}**"
            cells += [mean, _fmt(s["std"]), "lost" if r["lost"] else _fmt(s["worst"])]
        cells.append(_fmt(r[FIGURES[2][0]]["mean"]))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _name(label: str, tuned: frozenset[str] | set[str]) -> str:
    return f"{label} (tuned)" if label in tuned else label


def verdict(rows: list[dict[str, Any]], tuned: set[str]) -> str:
    """One generated sentence: the lowest mean and the lowest worst case among rows that lost nothing."""
    safe = [r for r in rows if r["lost"] == 0 and math.isfinite(r["rms_error_3d_m"]["mean"])]
    lost = [r["controller"] for r in rows if r["lost"]]
    if not safe:
        return "Every controller lost at least one run of this family."
    by_mean = min(safe, key=lambda r: r["rms_error_3d_m"]["mean"])
    by_worst = min(safe, key=lambda r: r["max_error_3d_m"]["worst"])
    text = (f"Lowest mean RMS 3-D error: {_name(by_mean['controller'], tuned)} "
            f"({_fmt(by_mean['rms_error_3d_m']['mean'])} m); lowest worst-case 3-D error: "
            f"{_name(by_worst['controller'], tuned)} ({_fmt(by_worst['max_error_3d_m']['worst'])} m).")
    if lost:
        text += f" Lost runs: {', '.join(_name(c, tuned) for c in lost)}."
    return text


def overall(verdicts: list[tuple[str, list[dict[str, Any]]]], tuned: set[str], aircraft: str) -> str:
    """The controller whose worst family mean is lowest, among those that lost no run anywhere."""
    worst: dict[str, float] = {}
    lost: set[str] = set()
    for _, rows in verdicts:
        for r in rows:
            if r["lost"]:
                lost.add(r["controller"])
            m = r["rms_error_3d_m"]["mean"]
            worst[r["controller"]] = max(worst.get(r["controller"], -math.inf), m if math.isfinite(m) else math.inf)
    ranked = sorted((v, k) for k, v in worst.items() if k not in lost)
    if not ranked:
        return f"**{aircraft}, overall:** every controller lost a run somewhere."
    top = ", ".join(f"{_name(k, tuned)} ({_fmt(v)} m)" for v, k in ranked[:3])
    return (f"**{aircraft}, overall** (ranked by the largest of its family means of the RMS 3-D error, among "
            f"controllers that lost no run): {top}.")


def box_plot(df: pd.DataFrame, order: Sequence[str], aircraft: str, path: Path,
             tuned: frozenset[str] | set[str] = frozenset()) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    families = list(dict.fromkeys(df["family"]))
    fig, axes = plt.subplots(1, len(families), figsize=(5.5 * len(families), 5.5), squeeze=False)
    for ax, fam in zip(axes[0], families, strict=True):
        sub = df[(df["family"] == fam) & (df["status"] == "ok")]
        data = [sub[sub["controller_label"] == lab]["rms_error_3d_m"].dropna().tolist() for lab in order]
        ax.boxplot([d if d else [math.nan] for d in data], orientation="horizontal")
        ax.set_yticks(range(1, len(order) + 1), labels=[_name(lab, tuned) for lab in order], fontsize=8)
        ax.invert_yaxis()
        ax.set_xscale("log")
        ax.set_xlabel("RMS 3-D error [m] (lost runs not drawn)")
        n_runs = len(df[(df["family"] == fam)]) // max(1, len(order))
        ax.set_title(f"{aircraft}: {fam} ({n_runs} runs each)")
        ax.grid(True, which="both", axis="x", alpha=0.3)
    fig.tight_layout()
    try:
        savefig(fig, path, dpi=90)  # under a temporary name, renamed: never half a PNG
    finally:
        plt.close(fig)
    return path


def _budget_rows(ev: Any) -> list[str]:
    """The tuning budget of each tuned row: trials, pruned, start and best objective (trials.csv)."""
    lines = []
    for label, src in ev.sources.items():
        if src is None or not (src.parent / "trials.csv").is_file():
            continue
        t = pd.read_csv(src.parent / "trials.csv")
        done = t[t["state"] == "COMPLETE"]
        start = t[t["number"] == 0]
        start_v = float(start["value"].iloc[0]) if len(start) and start["state"].iloc[0] == "COMPLETE" else math.nan
        wall = pd.to_timedelta(t["duration"]).dt.total_seconds().sum() if "duration" in t else math.nan
        best_n = int(done.loc[done["value"].idxmin(), "number"]) if len(done) else -1
        kept = " (the start: not improved)" if best_n == 0 else ""
        lines.append(f"| {label} | {len(t)} | {int((t['state'] == 'PRUNED').sum())} | {_fmt(start_v)} | "
                     f"{_fmt(float(done['value'].min()) if len(done) else math.nan)} | {best_n}{kept} | "
                     f"{wall / 60:.1f} |")
    return lines


def write_report(evals: Sequence[tuple[Any, Path, set[str] | None]], md: Path) -> Path:
    """Write the section (and one box-plot PNG per aircraft beside it) from the evaluation CSVs.

    Each file is written under a temporary name and renamed, and replaces only a file this
    function wrote (the section's title; a PNG matplotlib wrote): :class:`OutputRefused` else,
    checked before anything is written."""
    md.parent.mkdir(parents=True, exist_ok=True)
    refuse_to_replace(md, "--report", starts_with(TITLE.encode()), "aapf-tune --evaluate")
    for ev, _, _ in evals:
        refuse_to_replace(md.parent / f"which_controller_{ev.spec.aircraft}.png", "--report", is_matplotlib_png,
                          "aapf-tune --evaluate")
    files = " ".join(str(ev.path) for ev, _, _ in evals)
    folders = {str(csv.parent) for _, csv, _ in evals}
    if len(folders) == 1:
        files += f" --out {folders.pop()}"
    out = [TITLE,
           "",
           "Generated by `aapf-tune --evaluate " + files + "` from the evaluation CSVs "
           "(harness/report/paper/compare.py); "
           "every number below is computed from the runs, none is typed. How the tuned rows were tuned, the "
           "budget and how to rerun with a bigger one: docs/tuning.md, 'Automatic tuning'.",
           "",
           "Each controller is flown on cases none of the tunes saw (tunes/training.yaml is the training set). "
           "Per family: mean ± the 95 % confidence interval of the mean (Student's t over the family's runs: "
           "cases x seeds), the sample standard deviation (sd) and the worst run; 'lost' counts runs that "
           "diverged or failed (they have no figures and make the worst case 'lost'). Bold: the lowest mean RMS "
           "3-D error among the controllers that lost no run. '(tuned)': gains found by aapf-tune.",
           ""]
    for ev, csv, ids in evals:
        df = frame(csv, ids)
        order = list(ev.controllers)
        tuned = {c.label for c in ev.spec.controllers if c.tuned}
        out += [f"## {ev.spec.aircraft}", "", ev.spec.description, ""]
        verdicts: list[tuple[str, list[dict[str, Any]]]] = []
        budget = _budget_rows(ev)
        if budget:
            out += ["Tuning budget of the tuned rows (from each tune's trials.csv):", "",
                    "| row | trials | pruned | objective at the start (hand-tuned or stated gains) | best objective | "
                    "best trial | trial time summed over workers, min |", "|---|---|---|---|---|---|---|", *budget, ""]
        for fam in dict.fromkeys(df["family"]):
            fam_df = df[df["family"] == fam]
            cases = list(dict.fromkeys(fam_df["case"]))
            seeds = sorted(set(fam_df["seed_"]))
            rows = family_table(fam_df, order)
            out += [f"### {ev.spec.aircraft}: {fam}", "",
                    f"Cases: {'; '.join(cases)}. Seeds: {len(seeds)} ({seeds[0]}..{seeds[-1]}).", "",
                    markdown_table(rows, tuned), "", verdict(rows, tuned), ""]
            verdicts.append((fam, rows))
        out += [overall(verdicts, tuned, ev.spec.aircraft), ""]
        png = md.parent / f"which_controller_{ev.spec.aircraft}.png"
        box_plot(df, order, ev.spec.aircraft, png, tuned)
        out += [f"![RMS 3-D error per controller and family, {ev.spec.aircraft}]({png.name})", ""]
    write_text(md, "\n".join(out))
    return md
