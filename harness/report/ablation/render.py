"""docs/reproduction/ablation.md and its data (ablation.csv, ablation.json) from the runs of
harness/report/ablation/study.py. No number is typed here: the tables are the runs' figures, the
findings the rules of harness/report/ablation/findings.py."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from harness.outputs.owned import atomic_path, write_text
from harness.report.ablation import findings as F
from harness.report.paper.compare import stats

SEP = " | "
LINEAR_WIND = "linear PID + air data"  # the linear PID given the escapes' wind triangle and flight-path pitch
COLUMNS = ("aircraft", "section", "label", "status", "rms_error_3d_m", "max_error_3d_m", "rms_error_x_m",
           "rms_error_y_m", "rms_error_z_m", "max_abs_error_x_m", "max_abs_error_y_m", "message")
REGIME = ("regime", "airspeed_setpoint_at_max_fraction", "airspeed_setpoint_at_min_fraction")


def _m(x: float) -> str:
    return "n/a" if x is None or not math.isfinite(x) else (f"{x:.3g}" if abs(x) < 100 else f"{x:.0f}")


def _value(df: pd.DataFrame, label: str, key: str = "rms_error_3d_m") -> float:
    row = df[df["label"] == label]
    if row.empty or row.iloc[0]["status"] != "ok":
        return math.nan
    return float(row.iloc[0][key])


def _table(head: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head), *("| " + " | ".join(r) + " |" for r in rows)]


def _stat_cell(values: Sequence[float]) -> str:
    s = stats([v for v in values if math.isfinite(v)])
    if s["n"] == 0:
        return "n/a"
    ci = "" if not math.isfinite(s["ci95"]) else f" ± {_m(s['ci95'])}"
    return f"{_m(s['mean'])}{ci} ({_m(s['worst'])})"


def _fig11_section(df: pd.DataFrame, aircraft: Sequence[str], sets: Sequence[str], section: str = "fig11",
                   plant: str = "JSBSim") -> list[str]:
    lines = [f"## Figure 11 with the paper's gains: {plant}", "",
             "`scenarios/combined.yaml` as shipped (the paper's Figure 11 gains), each escape set switched on; "
             "RMS 3-D / maximum 3-D / RMS E_x / RMS E_y, m.", ""]
    extra = [k for k in REGIME[1:2] if k in df.columns]
    head = ["escapes", *(f"{a}: RMS 3-D / max / E_x / E_y" for a in aircraft)]
    head += [f"{a}: airspeed setpoint at max" for a in aircraft for _ in extra]
    rows = []
    for s in sets:
        cells = [s]
        for a in aircraft:
            sub = df[(df["aircraft"] == a) & (df["section"] == section)]
            lab = SEP.join(("paper gains", s))
            cells.append(" / ".join(_m(_value(sub, lab, k)) for k in
                                    ("rms_error_3d_m", "max_error_3d_m", "rms_error_x_m", "rms_error_y_m")))
        for a in aircraft:
            sub = df[(df["aircraft"] == a) & (df["section"] == section)]
            for k in extra:
                v = _value(sub, SEP.join(("paper gains", s)), k)
                cells.append("n/a" if not math.isfinite(v) else f"{v:.0%}")
        rows.append(cells)
    lines += _table(head, rows) + [""]
    for a in aircraft:
        sub = df[(df["aircraft"] == a) & (df["section"] == section)]
        paper = _value(sub, SEP.join(("paper gains", "paper")))
        for s in sets[1:]:
            lines.append("- " + F.effect(f"{s} on {a} ({plant}), Figure 11 with the paper's gains", paper,
                                         _value(sub, SEP.join(("paper gains", s)))))
    return lines + [""]


def _tables_section(df: pd.DataFrame, aircraft: Sequence[str], sets: Sequence[str]) -> list[str]:
    lines = ["## Tables 2 and 3 with the paper's gains", "",
             "The nine rows of each table (`sweeps/table2.yaml` on `scenarios/lateral.yaml`, `sweeps/table3.yaml` "
             "on `scenarios/longitudinal.yaml`), each escape set switched on: over the nine rows, the mean "
             "± the 95 % CI of the mean (worst row) of the table's axis (Table 2: RMS E_y, Table 3: RMS E_x) "
             "and of RMS 3-D, m.", ""]
    head = ["escapes"]
    for a in aircraft:
        head += [f"{a}: Table 2 E_y", f"{a}: Table 2 3-D", f"{a}: Table 3 E_x", f"{a}: Table 3 3-D"]
    rows = []
    for s in sets:
        cells = [s]
        for a in aircraft:
            for table, axis in (("table2", "rms_error_y_m"), ("table3", "rms_error_x_m")):
                sub = df[(df["aircraft"] == a) & (df["section"] == table)]
                mine = sub[sub["label"].str.endswith(SEP + s) & (sub["status"] == "ok")]
                cells += [_stat_cell(mine[axis].tolist()), _stat_cell(mine["rms_error_3d_m"].tolist())]
        rows.append(cells)
    lines += _table(head, rows) + [""]
    for a in aircraft:
        for table, name in (("table2", "Table 2"), ("table3", "Table 3")):
            sub = df[(df["aircraft"] == a) & (df["section"] == table) & (df["status"] == "ok")]

            def mean_of(s: str, sub: pd.DataFrame = sub) -> float:
                v = sub[sub["label"].str.endswith(SEP + s)]["rms_error_3d_m"]
                return float(v.mean()) if len(v) else math.nan

            for s in sets[1:]:
                lines.append("- " + F.effect(f"{s} on {a}, {name} (mean over its rows)", mean_of("paper"),
                                             mean_of(s)))
    return lines + [""]


def _ratio(js: pd.DataFrame, pm: pd.DataFrame, labels: Sequence[str]) -> tuple[float, int, int, float]:
    """Over ``labels`` (rows flown on both plants): the median ratio of RMS 3-D (point mass /
    JSBSim), how many within the factor (a run not ``ok`` on either plant counts as outside),
    how many runs, and the ratio furthest from 1 (NaN if a run failed)."""
    from harness.report.plant.fidelity import within

    ratios = [_value(pm, lab) / _value(js, lab) if _value(js, lab) > 0 else math.nan for lab in labels]
    finite = [r for r in ratios if math.isfinite(r) and r > 0]
    median = float(pd.Series(finite).median()) if finite else math.nan
    far = max(finite, key=lambda r: abs(math.log(r))) if finite and len(finite) == len(ratios) else math.nan
    return median, sum(within(r) for r in ratios), len(labels), far


def _fidelity_section(df: pd.DataFrame, aircraft: Sequence[str], sets: Sequence[str], goal: str) -> list[str]:
    from harness.report.plant.fidelity import GOAL_FACTOR

    lines = ["## Cross-fidelity: the point mass like each aircraft against JSBSim", "",
             f"Per escape set, the ratio of RMS 3-D errors, point mass like the aircraft over its JSBSim model as "
             f"shipped, on the runs above: Figure 11 (one run), Tables 2 and 3 (the median over the nine rows, and "
             f"how many rows lie within a factor of {GOAL_FACTOR:g}). `{goal}` is the shipped escape set on "
             "Figure 11.", ""]
    ind = df.attrs.get("indicators")
    head = ["escapes", *(f"{a}: {f}" for a in aircraft for f in ("Figure 11", "Table 2", "Table 3"))]
    rows, found = [], []
    for s in [*sets, goal]:
        cells = [s]
        for a in aircraft:
            here = df[df["aircraft"] == a]
            lab = SEP.join(("shipped", goal)) if s == goal else SEP.join(("paper gains", s))
            fams = {"Figure 11": _ratio(here[here["section"] == "fig11"], here[here["section"] == "fig11_pm"], [lab])}
            if s != goal:
                for table, name in (("table2", "Table 2"), ("table3", "Table 3")):
                    js = here[here["section"] == table]
                    fams[name] = _ratio(js, here[here["section"] == f"{table}_pm"],
                                        [x for x in js["label"] if x.endswith(SEP + s)])
            for name in ("Figure 11", "Table 2", "Table 3"):
                r = fams.get(name)
                cells.append("" if r is None else (f"{_m(r[0])}" if r[2] == 1 else f"{_m(r[0])} ({r[1]}/{r[2]})"))
            sides: list[dict[str, float] | None] = [None, None]
            if ind is not None and not ind.empty:
                for i, section in enumerate(("fig11", "fig11_pm")):
                    hit = ind[(ind["aircraft"] == a) & (ind["section"] == section) & (ind["label"] == lab)]
                    if not hit.empty:
                        sides[i] = {k: float(v) for k, v in hit.iloc[0].items() if k in _INDICATORS}
            found.append("- " + F.cross_fidelity(f"{s} on {a}", fams, sides[0], sides[1]))
        rows.append(cells)
    return lines + _table(head, rows) + ["", *found, ""]


_INDICATORS = ("at_max_fraction", "offset_beyond_fraction", "rms_beta_deg", "std_alpha_deg",
               "throttle_saturated_fraction")


def _tuned_section(df: pd.DataFrame, aircraft: Sequence[str], rows_order: Sequence[str],
                   suffix: str = "", plant: str = "JSBSim", baseline: str = "linear PID",
                   equal_budget: bool = True, figure11_in_sample: bool = False,
                   goal: str = "escape_combined") -> tuple[list[str], dict]:
    """The tuned rows' Figure 11 and held-out table per aircraft, on JSBSim or (``suffix``
    ``"_pm"``) on the point mass like it; the held-out ratios to the tuned linear PID."""
    lines = [f"## Tuned: Figure 11 and the held-out families ({plant})", "",
             F.tuned_intro(goal, equal_budget, figure11_in_sample) + " Per family: the mean ± the 95 % CI of the "
             "mean (worst run) of RMS 3-D, m; in brackets the mean over the tuned linear PID's.", ""]
    ratios: dict[tuple[str, str, str], float] = {}
    for a in aircraft:
        fig = df[(df["aircraft"] == a) & (df["section"] == "fig11" + suffix)]
        held = df[(df["aircraft"] == a) & (df["section"] == "heldout" + suffix)].copy()
        parts = held["label"].str.split(SEP, regex=False)
        held["family"], held["controller"] = parts.str[0], parts.str[3]
        families = list(dict.fromkeys(held["family"]))
        head = ["controller", "Figure 11 RMS 3-D / max", *families]
        rows = []
        base = {f: held[(held["family"] == f) & (held["controller"] == baseline) & (held["status"] == "ok")]
                ["rms_error_3d_m"].mean() for f in families}
        for c in rows_order:
            lab = SEP.join(("shipped" if c == "escape_combined" else "tuned", c))
            cells = [c, f"{_m(_value(fig, lab))} / {_m(_value(fig, lab, 'max_error_3d_m'))}"]
            for f in families:
                mine = held[(held["family"] == f) & (held["controller"] == c)]
                ok = mine[mine["status"] == "ok"]["rms_error_3d_m"].tolist()
                failed = len(mine) - len(ok)
                ratio = (sum(ok) / len(ok)) / base[f] if ok and failed == 0 and base[f] > 0 else math.nan
                ratios[(a, c, f)] = ratio
                note = f", {failed} failed" if failed else ""
                cells.append(f"{_stat_cell(ok)} [{_m(ratio)}x{note}]")
            rows.append(cells)
        lines += [f"### {a}", "", *_table(head, rows), ""]
        for f in families:  # a family whose seeds change nothing on this plant (the point mass's turbulence)
            fam = held[(held["family"] == f) & (held["status"] == "ok")]
            if fam["label"].str.split(SEP, regex=False).str[2].nunique() > 1:
                spread = {c: float(g["rms_error_3d_m"].max() - g["rms_error_3d_m"].min())
                          for c, g in fam.groupby("controller")}
                same = F.seeds_alike(f"{a} ({plant})", f, spread)
                if same:
                    lines += ["- " + same]
        means = {c: float(held[(held["controller"] == c) & (held["status"] == "ok")]["rms_error_3d_m"].mean())
                 for c in rows_order}
        lines += ["- " + F.best_of(means, f"held-out mean RMS 3-D on {a} ({plant}, all families)"), ""]
    return lines, ratios


def _sample(in_sample: Mapping[str, Mapping[str, bool]], a: str, section: str, goal: str) -> str:
    """The in-sample note of the goal set's ``section`` runs on aircraft ``a`` (F.in_sample)."""
    mine = in_sample.get(a, {})
    return F.in_sample(bool(mine.get(section)), bool(mine.get("fig11")), goal)


def _sample_all(in_sample: Mapping[str, Mapping[str, bool]], aircraft: Sequence[str], section: str, goal: str) -> str:
    """The same note for a table of every aircraft: the aircraft named where it is not all of them."""
    notes = {a: _sample(in_sample, a, section, goal) for a in aircraft}
    said = [a for a in aircraft if notes[a]]
    if not said:
        return ""
    where = "" if len(said) == len(aircraft) else f" (on {', '.join(said)})"
    return notes[said[0]] + where


def _goal_section(df: pd.DataFrame, aircraft: Sequence[str], ratios: Mapping[tuple[str, str, str], float],
                  goal: str, goal_controller: Mapping[str, Any],
                  wind_ratios: Mapping[tuple[str, str, str], float] | None = None,
                  in_sample: Mapping[str, Mapping[str, bool]] | None = None, equal_budget: bool = True) -> list[str]:
    lines = ["## The goal: `scenarios/escape_combined.yaml`", ""]
    in_sample = in_sample or {}
    rows, fig_ok = [], {}
    for a in aircraft:
        fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
        lab = SEP.join(("shipped", goal))
        rms, mx = _value(fig, lab), _value(fig, lab, "max_error_3d_m")
        fig_ok[a] = rms < F.GOAL_RMS_M and mx < F.GOAL_MAX_M
        axes = {ax: _value(fig, lab, f"rms_error_{ax}_m") for ax in F.AXES}
        rows.append([a, _m(rms), _m(mx), *(_m(axes[ax]) for ax in F.AXES)])
        lines.append("- " + F.goal_on_figure11(a, rms, mx, _sample(in_sample, a, "fig11", goal))
                     + ("" if fig_ok[a] else " On it, " + F.dominant_axis(axes) + "."))
    from aapf_pid import Gains, equilibrium_error_x_m

    ctrl = goal_controller
    speed = float(df.attrs.get("leader_speed_mps", 15.0))
    gains = Gains(**{k: float(ctrl[k]) for k in Gains.field_names() if k in ctrl})
    lines.append("- " + F.built_in_offset(equilibrium_error_x_m(gains, speed, ctrl.get("x_form", "printed")),
                                          ctrl.get("x_form", "printed")))
    held_ok = {}
    for (a, c, f), r in ratios.items():
        if c == goal:
            held_ok[f"{a}: {f}"] = math.isfinite(r) and r <= F.GOAL_RATIO
            lines.append("- " + F.goal_on_heldout(a, f, r))
    if wind_ratios:  # the same comparison against the linear PID given the same wind information
        lines.append("")
        for (a, c, f), r in ratios.items():
            if c == goal and (a, c, f) in wind_ratios:
                lines.append("- " + F.against_same_air_data(a, f, r, wind_ratios[(a, c, f)]))
    fig_in = bool(aircraft) and all(in_sample.get(a, {}).get("fig11", False) for a in aircraft)
    lines += ["", "- " + F.goal_overall(fig_ok, held_ok, fig_in, equal_budget)]
    nav = df[df["section"] == "fig11_nav"]
    for a in aircraft:  # the same Figure 11 with the held-out family's own-position noise
        mine = nav[nav["aircraft"] == a]
        if not mine.empty:
            lab = SEP.join(("own-position noise", goal))
            lines.append("- " + F.goal_under_noise(
                a, F.NAV_NOISE_M, _value(mine, lab), _value(mine, lab, "max_error_3d_m"),
                _value(mine, SEP.join(("own-position noise", "linear PID"))),
                _sample(in_sample, a, "fig11_nav", goal)))
    for a in aircraft:  # how much of the shipped figure is margin, how much one draw
        sens = df[(df["aircraft"] == a) & (df["section"] == "fig11_sens")]
        if not sens.empty:
            lines.append("- " + F.sensitivity(a, {float(lab.rsplit(SEP, 1)[1]): (
                _value(sens, lab), _value(sens, lab, "max_error_3d_m")) for lab in sens["label"]},
                _sample(in_sample, a, "fig11_sens", goal)))
    if not all(fig_ok.values()):  # the closest row of the whole ablation, and what limits it
        rows_rms: dict[str, dict[str, float]] = {}
        for a in aircraft:
            fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
            for lab in fig["label"]:
                if not lab.endswith((SEP + "linear PID", SEP + LINEAR_WIND)):
                    rows_rms.setdefault(lab, {})[a] = _value(fig, lab)
        best, sentence = F.closest(rows_rms)
        lines.append("- " + sentence)
        for a in aircraft:
            fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
            if best and rows_rms[best].get(a, 0.0) >= F.GOAL_RMS_M:
                axes = {ax: _value(fig, best, f"rms_error_{ax}_m") for ax in F.AXES}
                lines.append(f"- On {a}, {best}: " + F.dominant_axis(axes) + ".")
        for a in aircraft:  # does any controller of the ablation reach the bounds on this airframe?
            fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
            lines.append("- " + F.any_row_meets(a, {lab: (_value(fig, lab), _value(fig, lab, "max_error_3d_m"))
                                                    for lab in fig["label"]}))
    note = _sample_all(in_sample, aircraft, "fig11", goal)
    lines += ["", f"Figure 11 (`scenarios/combined.yaml`) flown by `{goal}`{f' ({note})' if note else ''}: RMS 3-D, "
              "maximum 3-D and RMS per axis, m.", ""]
    lines += _table(["aircraft", "Figure 11 RMS 3-D", "max 3-D", "RMS E_x", "RMS E_y", "RMS E_z"], rows)
    loo = df[df["section"] == "fig11_loo"]
    if not loo.empty:  # the shipped set with one escape off at a time
        offs = list(dict.fromkeys(loo["label"]))
        note = _sample_all(in_sample, aircraft, "fig11_loo", goal)
        lines += ["", f"Figure 11 with one of `{goal}`'s escapes set back to the paper's at a time, its gains held"
                  f"{f' ({note})' if note else ''}: RMS 3-D / maximum 3-D, m.", ""]
        table_rows = []
        for a in aircraft:
            fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
            mine = loo[loo["aircraft"] == a]
            lab = SEP.join(("shipped", goal))
            table_rows.append([a, f"{_m(_value(fig, lab))} / {_m(_value(fig, lab, 'max_error_3d_m'))}",
                               *(f"{_m(_value(mine, o))} / {_m(_value(mine, o, 'max_error_3d_m'))}" for o in offs)])
        lines += _table(["aircraft", "all on", *(o.replace(SEP, " ") for o in offs)], table_rows)
        lines.append("")
        for a in aircraft:
            fig = df[(df["aircraft"] == a) & (df["section"] == "fig11")]
            mine = loo[loo["aircraft"] == a]
            lines.append("- " + F.owes_most(a, _value(fig, SEP.join(("shipped", goal))),
                                            {o.split(SEP, 1)[1]: _value(mine, o) for o in offs}))
    return lines + [""]


def _row_budgets(tuned: Mapping[str, Mapping[str, Mapping[str, Any]]], controllers: Sequence[str],
                 goal_info: Mapping[str, Any], goal: str) -> dict[str, tuple[int, int, str, int]]:
    """Row label -> (trials that went into its gains, searches, training set, its cases), for
    F.budgets: a tuned row's committed tune and this command's trials (one label per aircraft
    where the aircraft differ), the goal set's searches. Empty where the data do not say."""
    out: dict[str, tuple[int, int, str, int]] = {}
    for c in controllers:
        each = {}
        for a, rows in tuned.items():
            t = rows.get(c, {})
            if "committed_trials" not in t or "finished" not in t:
                return {}
            committed = int(t["committed_trials"])
            each[a] = (committed + int(t["finished"]), 2 if committed else 1, str(t["training"]), int(t["cases"]))
        if len(set(each.values())) == 1:
            out[c] = next(iter(each.values()))
        else:
            out.update({f"{c} on {a}": b for a, b in each.items()})
    if goal_info.get("trials"):
        trials = [int(x) for x in goal_info["trials"]]
        out[goal] = (sum(trials), len(trials), str(goal_info["training"]), int(goal_info["cases"]))
    return out


def _budget_lines(tuned: Mapping[str, Mapping[str, Mapping[str, Any]]], controllers: Sequence[str],
                  goal_info: Mapping[str, Any], goal: str, trials: int,
                  row_budgets: Mapping[str, tuple[int, int, str, int]]) -> list[str]:
    """The budget paragraph: how the rows were tuned, each row's budget as it was, and the rules
    on them (F.budgets, F.tuned_with_keys)."""
    aircraft = list(tuned)
    committed = sorted({int(t["committed_trials"]) for rows in tuned.values() for t in rows.values()
                        if "committed_trials" in t})
    of = (f"{committed[0]}-trial " if len(committed) == 1 else
          f"{committed[0]}-{committed[-1]}-trial " if committed else "")
    text = (f"Every tuned row (each escape set of the AAPF-PID, printed form, and the linear PID, plain and with the "
            f"escapes' wind triangle and flight-path pitch) is tuned on each aircraft by this command with aapf-tune: "
            f"its law's committed {of}tune (`tunes/results/`, found without the row's escapes or air data) as the "
            f"start, then {trials} more trials with the row's keys (TPE, the training set and objective of "
            f"`tunes/training.yaml`).")
    if goal_info.get("trials"):
        g = [int(x) for x in goal_info["trials"]]
        held = (", which holds Figure 11" if aircraft and all(
            (goal_info.get("in_sample") or {}).get(a, {}).get("fig11", False) for a in aircraft) else "")
        text += (f" `{goal}` (`scenarios/{goal}.yaml`) is not tuned by this command: its gains, one set for every "
                 f"aircraft, come from {sum(g)} trials over {len(g)} searches of `tunes/{goal}.yaml` on its own "
                 f"{goal_info['cases']}-case training set (`{goal_info['training']}`{held}).")
    lines = [text, ""]
    if not row_budgets:
        return lines
    head = ["row", "keys on its law's tune", "trials", "training set", *(f"{a}: best trial" for a in aircraft)]
    rows = []
    for c in controllers:
        first = tuned[aircraft[0]][c]
        counts = {f"{int(t[c]['committed_trials'])} + {int(t[c]['finished'])}" for t in tuned.values()}
        best = []
        for a in aircraft:
            b = tuned[a][c].get("best_trial")
            best.append("n/a" if b is None else ("0 (the start)" if int(b) == 0 else str(int(b))))
        rows.append([c, ", ".join(first.get("keys") or []) or "none", " / ".join(sorted(counts)),
                     f"`{first['training']}` ({int(first['cases'])} cases)", *best])
    if goal_info.get("trials"):
        g = [int(x) for x in goal_info["trials"]]
        rows.append([goal, "its escapes", " + ".join(map(str, g)) + f" = {sum(g)}",
                     f"`{goal_info['training']}` ({int(goal_info['cases'])} cases)", *("n/a" for _ in aircraft)])
    lines += _table(head, rows)
    of_goal = (f"; for `{goal}`, each search's ({goal_info['source']})" if goal_info.get("trials") and
               goal_info.get("source") else "")
    lines += ["", f"Trials: the committed tune's + this command's (its start included){of_goal}.", ""]
    lines.append("- " + F.budgets(row_budgets))
    keyed = {c: (tuple(tuned[aircraft[0]][c].get("keys") or ()),
                 {a: int(tuned[a][c].get("best_trial", -1)) for a in aircraft},
                 int(tuned[aircraft[0]][c]["finished"])) for c in controllers}
    lines += ["- " + F.tuned_with_keys(keyed), ""]
    return lines


def write(df: pd.DataFrame, tuned: Mapping[str, Mapping[str, Mapping[str, Any]]], budget: Mapping[str, Any],
          out: Path, escape_sets: Mapping[str, Mapping[str, Any]], goal_controller: Mapping[str, Any] | None = None,
          goal: str = "escape_combined") -> Path:
    """The page and its data; ``escape_sets``: label -> escape keys (harness.report.ablation.study),
    the tuned rows are ``tuned[aircraft]``'s keys in order."""
    if goal_controller is None:  # the goal scenario's own controller
        from harness.config import read_yaml
        from harness.core.aircraft import project_root

        goal_controller = dict(read_yaml(project_root() / "scenarios" / f"{goal}.yaml")["controller"])
    out.mkdir(parents=True, exist_ok=True)
    aircraft = list(dict.fromkeys(df["aircraft"]))
    sets = list(escape_sets)
    controllers = list(next(iter(tuned.values())))
    cols = [c for c in (*COLUMNS, *REGIME) if c in df.columns]
    with atomic_path(out / "ablation.csv") as tmp:  # renamed when whole
        df[cols].to_csv(tmp, index=False)
    data = {"budget": dict(budget), "escape_sets": {k: dict(v) for k, v in escape_sets.items()},
            "tuned": {a: {c: dict(v) for c, v in t.items()} for a, t in tuned.items()}}
    write_text(out / "ablation.json", json.dumps(data, indent=1, sort_keys=True, default=str) + "\n")
    phases = ", ".join(f"{k} {v / 60:.1f} min" for k, v in budget["phases_s"].items())
    goal_info = budget.get("goal") or {}
    in_sample: Mapping[str, Mapping[str, bool]] = goal_info.get("in_sample") or {}
    row_budgets = _row_budgets(tuned, controllers, goal_info, goal)
    equal_budget = len(set(row_budgets.values())) <= 1
    lines = [
        "# The escapes: an ablation", "",
        "Generated by `make ablation-report` (`python -m harness.report.ablation --out docs/reproduction "
        "--workers 2`) from its runs; every number and every finding below comes from them "
        "(harness/report/ablation/findings.py states the rules and their thresholds). The escapes are "
        "docs/equations.md section 10; the data are `ablation.csv` (every run) and `ablation.json` (the budget "
        "and every tuned gain set) beside this page.", "",
        "## Budget", "",
        *_budget_lines(tuned, controllers, goal_info, goal, budget["trials"], row_budgets),
        f"The held-out turbulence family is cut to {budget['turbulence_seeds']} seeds. "
        f"{budget['workers']} worker process{'es' if budget['workers'] != 1 else ''}; "
        f"this run took {budget['wall_s'] / 60:.1f} min of wall time "
        f"({phases}). The heading bound flown alone is {budget['heading_limit_deg']:g} deg, the V_y bound "
        f"{budget['lateral_limit_mps']:g} m/s.", "",
    ]
    has_pm = bool((df["section"] == "fig11_pm").any())
    missing = [] if has_pm else ["the point mass like each aircraft (`backend: {type: point_mass, like: ...}`)"]
    held_labels = df.loc[df["section"] == "heldout", "label"].astype(str)
    if not held_labels.str.contains("own-position noise").any():
        missing.append("the held-out family with own-position noise (`navigation:`)")
    if missing:
        lines += ["Not flown by this command yet: " + "; ".join(missing) + ".", ""]
    _, ratios = _tuned_section(df, aircraft, [*controllers, goal])
    wind_ratios = None
    if LINEAR_WIND in controllers:
        _, wind_ratios = _tuned_section(df, aircraft, [*controllers, goal], baseline=LINEAR_WIND)
    lines += _goal_section(df, aircraft, ratios, goal, goal_controller, wind_ratios, in_sample, equal_budget)
    lines += _fig11_section(df, aircraft, sets)
    if has_pm:
        lines += _fig11_section(df, aircraft, sets, "fig11_pm", "the point mass like each aircraft")
    lines += _tables_section(df, aircraft, sets)
    if has_pm and (df["section"] == "table2_pm").any():
        lines += _fidelity_section(df, aircraft, sets, goal)
    fig_in = bool(aircraft) and all(in_sample.get(a, {}).get("fig11", False) for a in aircraft)
    tuned_lines, _ = _tuned_section(df, aircraft, [*controllers, goal], equal_budget=equal_budget,
                                    figure11_in_sample=fig_in, goal=goal)
    lines += tuned_lines
    if (df["section"] == "heldout_pm").any():  # the point mass's Figure 11 is not a training flight
        lines += _tuned_section(df, aircraft, [*controllers, goal], "_pm", "the point mass like each aircraft",
                                equal_budget=equal_budget, goal=goal)[0]
    md = out / "ablation.md"
    write_text(md, "\n".join(lines).rstrip() + "\n")
    return md
