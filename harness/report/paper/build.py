"""``aapf-report [--out docs/reproduction]``: the reproduction report, regenerated in one command.

Flies the paper's experiments on JSBSim (Tables 2 and 3 with both ``x_form`` readings,
Figures 11 and 12, the baseline comparison), draws the figures in the paper's layouts and
writes ``OUT/README.md`` with the tables of figures of merit and the claims, each stated as
holding or not with the figures it compares (the same checks as tests/test_claims.py).
"""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from aapf_pid import X_FORMS  # the readings of the x numerator, declared once
from harness.core.aircraft import project_root
from harness.metrics import claims as C
from harness.report.paper import findings as F

if TYPE_CHECKING:
    from harness.sim.loop import RunResult


TABLE_FIGURES = {
    "y": ("rms_error_y_m", "max_abs_error_y_m", "steady_error_y_m_before_e2", "steady_error_y_m_end",
          "max_overshoot_y_m", "max_settling_time_y_s", "rms_error_x_m", "rms_error_z_m", "rms_roll_deg"),
    "x": ("rms_error_x_m", "max_abs_error_x_m", "steady_error_x_m_before_e2", "steady_error_x_m_end",
          "max_overshoot_x_m", "max_settling_time_x_s", "rms_error_y_m", "rms_error_z_m", "rms_roll_deg"),
}


def run_table(name: str, x_form: str, work: Path, workers: int,
              aircraft: str | None = None) -> tuple[pd.DataFrame, Path]:
    """Fly sweeps/<name>.yaml with ``controller.x_form`` (and ``aircraft``) set; keep the time series."""
    from harness.config import read_yaml
    from harness.sweep import run_sweep, sweep_from_dict

    path = project_root() / "sweeps" / f"{name}.yaml"
    data = read_yaml(path)
    extra = {"aircraft": aircraft} if aircraft else {}
    data["set"] = {**(data.get("set") or {}), "controller.x_form": x_form, **extra}
    tag = f"{name}_{x_form}" + (f"_{aircraft}" if aircraft else "")
    sweep = sweep_from_dict(data, root=path.parent, name=tag)
    ts_dir = work / tag
    out = work / f"{tag}.csv"
    run_sweep(sweep, out=out, workers=workers, force=True, keep_timeseries=ts_dir)
    return pd.read_csv(out), ts_dir


def _md_table(df: pd.DataFrame, figures: tuple[str, ...]) -> str:
    head = "| row | status | regime | " + " | ".join(f"`{f}`" for f in figures) + " |"
    sep = "|---|---|---|" + "---|" * len(figures)
    lines = [head, sep]
    for _, r in df.iterrows():
        cells = []
        for f in figures:
            v = r.get(f)
            cells.append("n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{float(v):.3g}")
        lines.append(f"| {r['label']} | {r['status']} | {r.get('regime', 'n/a')} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _claims_md(items: list[C.Claim]) -> str:
    lines = ["| claim | statement | verdict | measured |", "|---|---|---|---|"]
    for c in items:
        verdict = c.verdict if c.holds or not c.comparable else f"**{c.verdict}**"
        lines.append(f"| {c.key} | {c.statement} | {verdict} | {c.figures} |")
    return "\n".join(lines)


STAGES = 10  # the steps of build() that take a while, for its progress bar


def _progress_bar(enabled: bool):
    from tqdm import tqdm

    return tqdm(total=STAGES, unit="step", desc="aapf-report", file=sys.stderr, disable=None if enabled else True,
                bar_format="{desc}: {n_fmt}/{total_fmt} steps [{elapsed}]{postfix}", leave=False)


def build(out: Path, workers: int, progress: bool = False) -> Path:
    """Fly everything and write ``out/README.md`` and its figures.

    The text depends on the results only (no timing, no date), so a rebuild on the same
    versions rewrites the committed report byte for byte. ``progress``: a tqdm bar of the steps.
    """
    from harness import api
    from harness.outputs.plots import errors_figure, field_figure, track_figure
    from harness.outputs.sweep_plots import errors_panels

    bar = _progress_bar(progress)

    def step(what: str) -> None:
        bar.set_postfix_str(what, refresh=False)
        bar.update(1)

    bar.set_postfix_str("Table 2, printed")
    out.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="aapf-report-"))
    sections: list[str] = []
    all_claims: dict[str, list[C.Claim]] = {}
    try:
        tables: dict[tuple[str, str], pd.DataFrame] = {}
        for x_form in X_FORMS:
            for name, axis, scen, fig in (("table2", "y", "lateral", "fig9"), ("table3", "x", "longitudinal", "fig10")):
                df, ts_dir = run_table(name, x_form, work, workers)
                step(f"{name} {x_form} flown")
                tables[(name, x_form)] = df
                errors_panels(df, ts_dir, out / f"{fig}_{x_form}.png", axis=axis)
                all_claims.setdefault(x_form, []).extend(C.table_claims(df, axis, scen))
        extra: dict[tuple[str, str], RunResult] = {}
        for x_form in X_FORMS:
            for scen, fig in (("combined", "fig11"), ("high_gain", "fig12")):
                res = api.run(project_root() / "scenarios" / f"{scen}.yaml", {"controller.x_form": x_form})
                extra[(scen, x_form)] = res
                errors_figure(res, out / f"{fig}_{x_form}.png")
                if scen == "combined":
                    track_figure(res, out / f"track_combined_{x_form}.png")
            all_claims[x_form].append(C.bounded_claim(extra[("combined", x_form)].summary, "5-combined",
                                                      "combined gusts, Figure 11 gains: the error stays bounded"))
            all_claims[x_form].append(C.fig11_under_1m(extra[("combined", x_form)].summary))
            all_claims[x_form].append(C.bounded_claim(extra[("high_gain", x_form)].summary, "6-high-gain",
                                                      "every gain above 10,000: the error stays bounded"))
            step(f"Figures 11-12 {x_form} flown")
        scen2 = api.load(project_root() / "scenarios" / "lateral.yaml")
        for x_form in X_FORMS:
            cfg = scen2.controller.model_copy(update={"x_form": x_form, "gamma": 1.0})
            field_figure(cfg, scen2.leader.speed.final_mps, out / f"field_{x_form}.png")
        tuned_md, tuned = _tuned_table()
        step("tuned scenarios flown")
        steps = _step_figure(out / "steps.png")
        step("step responses flown")
        baselines_md, baselines = baselines_table(work, workers, with_frame=True)
        step("baselines flown")
    finally:
        shutil.rmtree(work, ignore_errors=True)

    for x_form in X_FORMS:
        sections.append(f"### `x_form: {x_form}`\n\n" + _claims_md(all_claims[x_form]) + "\n")
    sections.append(_x_form_section(tables, tuned))
    step("x_form check flown")
    sections.append(_discussion(all_claims, tables, extra, baselines))
    bar.close()
    text = _render(tables, extra, sections, steps, baselines_md)
    text += "\n## AAPF-PID gains tuned for this aircraft\n\n" + tuned_md + "\n"
    from harness.report import leaderboard

    text = leaderboard.splice(text, leaderboard.section(out))  # the fair race's answer first
    (out / "README.md").write_text(text)
    return out / "README.md"


def _x_form_section(tables, tuned: dict[str, dict[str, Any]]) -> str:
    """Where each reading settles with no wind: measured vs the analytic equilibrium.

    The paper's own gains never settle on this aircraft (their rows limit-cycle), so the
    check flies the tuned longitudinal scenarios in calm air with the x integrals off (an x
    integral moves the equilibrium): E_x then settles where P_x = V_L.
    """
    from aapf_pid import Gains, equilibrium_error_x_m
    from harness import api

    lines = ["### Which `x_form` behaves as the paper describes",
             "",
             "With no wind and no x integral the UAV settles where the field's forward speed equals the "
             "point's (`aapf_pid.equilibrium_error_x_m`). Measured: `steady_error_x_m_end` (mean E_x over "
             f"the last {api.load(project_root() / 'scenarios' / 'longitudinal.yaml').metrics.steady_window_s:g} s) "
             "of `scenarios/tuned_longitudinal*.yaml` flown with `gusts: []` and "
             "`delta_ix1 = delta_ix2 = 0`.",
             "",
             "| scenario | x_form | alpha | beta | analytic E_x [m] | measured E_x [m] |",
             "|---|---|---|---|---|---|"]
    for name in ("tuned_longitudinal", "tuned_longitudinal_normalized"):
        path = project_root() / "scenarios" / f"{name}.yaml"
        if not path.is_file():
            continue
        res = api.run(path, {"gusts": [], "controller.delta_ix1": 0.0, "controller.delta_ix2": 0.0, "expect": {}})
        cfg: Any = res.scenario.controller  # an aapf_pid config (the tuned scenarios)
        eq = equilibrium_error_x_m(Gains(**cfg.gains_dict()), res.scenario.leader.speed.final_mps, cfg.x_form)
        lines.append(f"| {name} | {cfg.x_form} | {cfg.alpha:g} | {cfg.beta:g} | {eq:.3f} | "
                     f"{res.summary['steady_error_x_m_end']:.3f} |")
    paper = api.load(project_root() / "scenarios" / "longitudinal.yaml")
    v_l, v_max = paper.leader.speed.final_mps, paper.limits.airspeed_max_mps
    df = tables[("table3", "printed")]
    p1a = df[df["label"] == "P 1a"].iloc[0]
    a_1a, b_1a = float(p1a["controller.alpha"]), float(p1a["controller.beta"])  # Table 3's P 1a, as flown
    t2_p1a = tables[("table2", "printed")]
    alpha_hi = float(t2_p1a[t2_p1a["label"] == "P 1a"].iloc[0]["controller.alpha"])  # Table 2's
    ahead = -equilibrium_error_x_m(Gains(alpha=alpha_hi, beta=alpha_hi), v_l, "printed")
    behind_p1a = equilibrium_error_x_m(Gains(alpha=a_1a, beta=b_1a), v_l, "printed")
    lines += ["",
              "The `normalized` reading is the one the paper's text describes (Section 4: the UAV's speed "
              "limit equals the point's speed, so with P alone it settles on the point whatever alpha is). "
              "The `printed` reading commands alpha * V_L at zero error: for alpha > 1 the UAV settles "
              f"sqrt((alpha - 1)/alpha) ahead of the point ({ahead:.2f} m for alpha = {alpha_hi:g}) and for alpha "
              f"< 1 behind it ({behind_p1a:.1f} m for Table 3's P 1a, alpha = {a_1a:g}, beta = {b_1a:g}; that row "
              f"measures a mean E_x of {float(p1a['steady_error_x_m_before_e1']):.3g} m before the gust, "
              f"regime {p1a['regime']}). " + F.relay_sentence(alpha_hi, v_l, v_max)
              + " For alpha = 1 (Table 3's PI and PID rows) the two readings are the same law.",
              "", _tuned_readings(tuned), ""]
    return "\n".join(lines)


def _tuned_readings(tuned: dict[str, dict[str, Any]]) -> str:
    """Which reading the tuned longitudinal gains fly closer (a rule of findings.py)."""
    pair = {k: v for k, v in tuned.items() if k.startswith("tuned_longitudinal")}
    if len(pair) < 2:
        return ""
    aircraft = {v["scenario"]["aircraft"] for v in pair.values()}
    values = {f"`{v['scenario']['controller'].get('x_form', '-')}`": float(v["rms_error_3d_m"]) for v in pair.values()}
    return F.lower_sentence(values, f"With gains tuned for the {', '.join(sorted(aircraft))} "
                                    "(`scenarios/tuned_longitudinal*.yaml`), the RMS 3-D error")


def _discussion(all_claims, tables, extra, baselines: pd.DataFrame) -> str:
    """What the runs show, each sentence made by a rule of harness/report/paper/findings.py."""
    lim = next(iter(extra.values())).scenario.limits
    lo, hi = lim.airspeed_min_mps, lim.airspeed_max_mps
    regimes = [str(r) for df in tables.values() for r in df["regime"]] + [r.summary["regime"] for r in extra.values()]
    out = ["### Comparison with the paper, from the runs",
           "",
           F.claims_sentence(all_claims),
           "",
           f"- Regimes of the paper-gain runs above (Tables 2-3 and Figures 11-12, both readings): "
           f"{F.regime_counts(regimes)}. " + F.not_comparable_sentence(all_claims),
           "- " + F.holding_sentence(all_claims)]
    for (scen, xf), res in extra.items():
        fig = "Figure 11" if scen == "combined" else "Figure 12"
        out.append("- " + F.run_finding(f"{fig}, `{xf}`", res.summary, lo, hi))
    if "trapped" in regimes:
        out.append("- " + F.TRAP_MECHANISM)
    aapf, best = _baseline_rows(baselines)
    out += ["- " + F.baselines_sentence(aapf, best),
            "",
            "The paper's simulation model [26] and its inner loops are not published; [plant.md](plant.md) "
            "makes the plant an experimental variable (`backend:` and `autopilot.tuning` in a scenario) and "
            "measures where each claim holds; [aircraft.md](aircraft.md) flies the same on every aircraft; "
            "[formation.md](formation.md) flies the AAPF-PID in a formation behind a real leader over a datalink.",
            ""]
    return "\n".join(out)


def _baseline_rows(df: pd.DataFrame) -> tuple[dict[str, float], dict[str, tuple[str, float]]]:
    """Per scenario of sweeps/baselines.yaml: the AAPF-PID's RMS 3-D (the paper's Figure 11
    gains there), and the other controller with the lowest RMS 3-D among the rows that stayed ok."""
    aapf: dict[str, float] = {}
    best: dict[str, tuple[str, float]] = {}
    if df is None or df.empty:
        return aapf, best
    ok = df[df["status"] == "ok"]
    for scen, sub in ok.groupby("scenario", sort=False):
        mine = sub[sub["controller"] == "aapf_pid"]
        others = sub[sub["controller"] != "aapf_pid"]
        if len(mine):
            aapf[str(scen)] = float(mine["rms_error_3d_m"].iloc[0])
        if len(others):
            r = others.loc[others["rms_error_3d_m"].idxmin()]
            best[str(scen)] = (str(r["controller"]), float(r["rms_error_3d_m"]))
    return aapf, best


def _tuned_table() -> tuple[str, dict[str, dict[str, Any]]]:
    """The tuned scenarios (docs/tuning.md): the same four scenarios with gains found for the
    Zagi; the table and each scenario's summary by file stem."""
    from harness import api

    files = sorted((project_root() / "scenarios").glob("tuned_*.yaml"))
    if not files:
        return "(no scenarios/tuned_*.yaml)", {}
    first = api.load(files[0])
    u = first.uav
    lines = [f"`scenarios/tuned_*.yaml` (start {-u.along_track_m:g} m behind, {-u.cross_track_m:g} m left; "
             f"window from {first.metrics.window_start_s:g} s):", "",
             "| scenario | x_form | status | regime | RMS 3-D [m] | RMS x / y / z [m] | max 3-D [m] |",
             "|---|---|---|---|---|---|---|"]
    summaries = {}
    for f in files:
        res = api.run(f)
        s = res.summary
        summaries[f.stem] = dict(s)
        xf = getattr(res.scenario.controller, "x_form", "-")
        lines.append(f"| {f.stem} | {xf} | {res.status} | {s['regime']} | {s['rms_error_3d_m']:.2f} | "
                     f"{s['rms_error_x_m']:.2f} / {s['rms_error_y_m']:.2f} / {s['rms_error_z_m']:.2f} | "
                     f"{s['max_error_3d_m']:.2f} |")
    return "\n".join(lines), summaries


def _step_figure(path: Path) -> str:
    """The autopilot's step responses (harness.cli.demo): heading 90 deg, airspeed, pitch."""
    from harness.sim import demo_flight as demo

    trim, rows, _ = demo.fly()
    from harness.outputs.demo import write_png

    write_png(path, rows)
    return (f"{demo.describe().capitalize()} (`python -m harness.cli.demo`; figures in docs/aircraft.md). "
            f"Trim at {trim.airspeed_mps:.3g} m/s: alpha {math.degrees(trim.alpha_rad):.2f} deg, pitch "
            f"{math.degrees(trim.pitch_rad):.2f} deg, throttle {trim.throttle:.3f}.")


def baselines_table(work: Path, workers: int, aircraft: str | None = None, *, backend: str | None = None,
                    data: dict[str, Any] | None = None, with_frame: bool = False) -> Any:
    """Markdown: sweeps/baselines.yaml (or ``data``, a sweep mapping whose ``base`` is relative to
    sweeps/) flown, a row per controller in the registry's order (every registered controller:
    the sweep's grid is ``controller.type: all``), a column per scenario (the label); with
    ``with_frame``, also the results (``scenario`` and ``controller`` columns added)."""
    from harness.controllers import controller_types

    path = project_root() / "sweeps" / "baselines.yaml"
    if data is None and not path.is_file():
        return ("(no sweeps/baselines.yaml)", pd.DataFrame()) if with_frame else "(no sweeps/baselines.yaml)"
    from harness.config import read_yaml
    from harness.sweep import run_sweep, sweep_from_dict

    data = dict(read_yaml(path, what="sweep") if data is None else data)
    if aircraft:
        data["set"] = {**(data.get("set") or {}), "aircraft": aircraft}
    out = work / f"baselines{'_' + aircraft if aircraft else ''}.csv"
    run_sweep(sweep_from_dict(data, root=path.parent, name=out.stem), out=out, workers=workers, force=True,
              backend=backend)
    df = pd.read_csv(out)
    df["scenario"] = df["label"]
    df["controller"] = df["controller.type"]
    scen = list(dict.fromkeys(df["scenario"]))
    flown = list(dict.fromkeys(df["controller"]))
    lines = ["| controller | " + " | ".join(scen) + " |", "|---|" + "---|" * len(scen)]
    for ctl in [c for c in controller_types() if c in flown] + sorted(set(flown) - set(controller_types())):
        cells = []
        for s in scen:
            r = df[(df.controller == ctl) & (df.scenario == s)]
            if r.empty:
                cells.append("")
                continue
            r = r.iloc[0]
            cells.append(f"{r['rms_error_3d_m']:.2f} ({r['rms_error_x_m']:.2f} / {r['rms_error_y_m']:.2f} / "
                         f"{r['rms_error_z_m']:.2f})" if r["status"] == "ok" else str(r["status"]))
        lines.append(f"| {ctl} | " + " | ".join(cells) + " |")
    return ("\n".join(lines), df) if with_frame else "\n".join(lines)


def _render(tables, extra, claim_sections, steps_note, baselines_md) -> str:
    def summ(scen, xf, key):
        v = extra[(scen, xf)].summary.get(key)
        if isinstance(v, str):
            return v
        return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.3g}"

    from harness import api

    comb = extra[("combined", X_FORMS[0])].scenario
    lateral = api.load(project_root() / "scenarios" / "lateral.yaml")
    m = comb.metrics
    parts = [
        f"# Reproduction report: AAPF nonlinear PID on the JSBSim {comb.aircraft}",
        "",
        "Regenerate with `aapf-report --out docs/reproduction` (or `make report`); every figure and "
        "number below comes from that one command, and rebuilding it on the same versions rewrites "
        "this file byte for byte.",
        "The claims are the same checks as `tests/test_claims.py` (`harness/metrics/claims.py`).",
        "",
        "## Claims, as measured",
        "",
        "Thresholds: 'clearly' = RMS at least "
        f"{C.CLEARLY_FACTOR:g}x lower; 'bounded' = no divergence and the 3-D error under {C.BOUNDED_M:g} m "
        f"from {m.window_start_s:g} s on; steady-state error = mean over the {m.steady_window_s:g} s before "
        "the gust reversal; overshoot = largest peak deviation from the settled value after a gust change "
        "(docs/metrics.md). Claims 1-4 compare runs and are judged only where every compared run is "
        "`tracking`; otherwise 'not comparable' names the first that is not and its regime "
        "(docs/metrics.md, 'Regime'). Claims 5-6 bound one run each and are judged in any regime.",
        "",
        *claim_sections,
        "",
        "## Figure 9: Table 2 under the lateral gust (E_y)",
        "",
    ]
    for xf in X_FORMS:
        parts += [f"`x_form: {xf}`", "", f"![Figure 9, {xf}](fig9_{xf}.png)", "",
                  _md_table(tables[("table2", xf)], TABLE_FIGURES["y"]), ""]
    parts += ["## Figure 10: Table 3 under the longitudinal gust (E_x)", ""]
    for xf in X_FORMS:
        parts += [f"`x_form: {xf}`", "", f"![Figure 10, {xf}](fig10_{xf}.png)", "",
                  _md_table(tables[("table3", xf)], TABLE_FIGURES["x"]), ""]
    parts += [f"## Figure 11: combined gusts, {_gains_words(comb.controller)}", ""]
    for xf in X_FORMS:
        parts += [f"`x_form: {xf}`: max 3-D error {summ('combined', xf, 'max_error_3d_m')} m "
                  f"(paper: under {C.PAPER_FIG11_M:g} m), RMS 3-D {summ('combined', xf, 'rms_error_3d_m')} m, "
                  f"status {extra[('combined', xf)].status}, regime {summ('combined', xf, 'regime')}.", "",
                  f"![Figure 11, {xf}](fig11_{xf}.png) ![track, {xf}](track_combined_{xf}.png)", ""]
    parts += ["## Figure 12: every gain above 10,000 (20,000), combined gusts", ""]
    for xf in X_FORMS:
        parts += [f"`x_form: {xf}`: status {extra[('high_gain', xf)].status}, regime "
                  f"{summ('high_gain', xf, 'regime')}, max 3-D error "
                  f"{summ('high_gain', xf, 'max_error_3d_m')} m, RMS roll {summ('high_gain', xf, 'rms_roll_deg')} deg.",
                  "", f"![Figure 12, {xf}](fig12_{xf}.png)", ""]
    lc: Any = lateral.controller
    parts += [f"## Figures 1-2: the AAPF velocity field (alpha = {lc.alpha:g}, beta = {lc.beta:g}, gamma = 1, "
              f"V_L = {lateral.leader.speed.final_mps:g} m/s)", "",
              "![field, printed](field_printed.png) ![field, normalized](field_normalized.png)", "",
              "## The aircraft's inner loops", "",
              steps_note, "",
              "![step responses](steps.png)", "",
              "## Baselines on the same scenarios", "",
              f"`rms_error_3d_m` (x / y / z) in m, window from {m.window_start_s:g} s "
              "(`aapf-sweep sweeps/baselines.yaml`):", "",
              baselines_md, ""]
    return "\n".join(parts)


def _gains_words(cfg: Any) -> str:
    """The Figure 11 gains in words, from the scenario's controller (equal gains grouped)."""
    if not hasattr(cfg, "alpha"):
        return f"controller {cfg.type}"
    return (f"alpha = {cfg.alpha:g}, beta = {cfg.beta:g}, gamma = {cfg.gamma:g}, delta_I = "
            f"{cfg.delta_iy:g} (x: {cfg.delta_ix1:g}, {cfg.delta_ix2:g}), delta_D = {cfg.delta_dy:g} "
            f"(x: {cfg.delta_dx1:g}, {cfg.delta_dx2:g})")
