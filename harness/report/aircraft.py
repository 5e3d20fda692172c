"""The paper on every aircraft the harness has, side by side (docs/reproduction/aircraft.md).

    python -m harness.report.aircraft --out docs/reproduction [--workers N]

For each aircraft of ``aircraft/`` and each ``x_form`` reading: Tables 2 and 3 (Figures 9 and
10), the combined case (Figure 11) and every gain above 10,000 (Figure 12), the claims as
``tests/test_claims.py`` checks them, and the baselines on the same scenarios. Every number
in the page comes from these runs; the prose names mechanisms only.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Any

from harness.core.aircraft import project_root
from harness.metrics import claims as C
from harness.outputs.owned import write_text
from harness.report.paper import findings as F
from harness.report.paper.build import X_FORMS, baselines_table, run_table

FIGURES = (("fig9", "Figure 9: Table 2, lateral gust (E_y)"),
           ("fig10", "Figure 10: Table 3, longitudinal gust (E_x)"),
           ("fig11", "Figure 11: combined gusts, the Figure 11 gains"),
           ("fig12", "Figure 12: every gain above 10,000"))


def fly(aircraft: str, out: Path, work: Path, workers: int) -> dict[str, Any]:
    """Every claim and figure of the paper on ``aircraft``; figures written into ``out``."""
    from harness import api
    from harness.outputs.plots import errors_figure
    from harness.outputs.sweep_plots import errors_panels

    claims: dict[str, list[C.Claim]] = {}
    summaries: dict[tuple[str, str], dict[str, Any]] = {}
    regimes: dict[str, list[str]] = {}
    for xf in X_FORMS:
        items: list[C.Claim] = []
        for name, axis, scen, fig in (("table2", "y", "lateral", "fig9"), ("table3", "x", "longitudinal", "fig10")):
            df, ts_dir = run_table(name, xf, work, workers, aircraft=aircraft)
            errors_panels(df, ts_dir, out / f"{fig}_{aircraft}_{xf}.png", axis=axis)
            items += C.table_claims(df, axis, scen)
            regimes.setdefault(xf, []).extend(str(r) for r in df["regime"])
        for scen, fig in (("combined", "fig11"), ("high_gain", "fig12")):
            res = api.run(project_root() / "scenarios" / f"{scen}.yaml",
                          {"controller.x_form": xf, "aircraft": aircraft})
            errors_figure(res, out / f"{fig}_{aircraft}_{xf}.png")
            summaries[(scen, xf)] = dict(res.summary)
            regimes[xf].append(res.summary["regime"])
        items.append(C.bounded_claim(summaries[("combined", xf)], "5-combined",
                                     "combined gusts, Figure 11 gains: the error stays bounded"))
        items.append(C.fig11_under_1m(summaries[("combined", xf)]))
        items.append(C.bounded_claim(summaries[("high_gain", xf)], "6-high-gain",
                                     "every gain above 10,000: the error stays bounded"))
        claims[xf] = items
    return {"claims": claims, "summaries": summaries, "regimes": regimes,
            "baselines": baselines_table(work, workers, aircraft)}


def render(results: dict[str, dict[str, Any]]) -> str:
    names = list(results)
    cols = [(a, xf) for a in names for xf in X_FORMS]
    first = results[names[0]]["claims"][X_FORMS[0]]
    lines = ["# The paper on each aircraft, side by side", "",
             "Regenerate with `python -m harness.report.aircraft --out docs/reproduction`; every figure and "
             "number below comes from that command (the main report: [README.md](README.md); the plant "
             "study: [plant.md](plant.md)).", "",
             "## Claims", "",
             "Each cell: the verdict and the figures it compares (thresholds as in the main report; "
             "'not comparable': a compared run is not `tracking`, docs/metrics.md 'Regime').", "",
             "| claim | statement | " + " | ".join(f"{a}, `{xf}`" for a, xf in cols) + " |",
             "|---|---|" + "---|" * len(cols)]
    for i, claim in enumerate(first):
        cells = []
        for a, xf in cols:
            c = results[a]["claims"][xf][i]
            cells.append((c.verdict if c.holds or not c.comparable else f"**{c.verdict}**") + f": {c.figures}")
        lines.append(f"| {claim.key} | {claim.statement} | " + " | ".join(cells) + " |")
    lines += [""]
    for a in names:
        lines.append(f"- {a}: " + F.claims_sentence(results[a]["claims"]) + " "
                     + F.not_comparable_sentence(results[a]["claims"]))
    lines += ["", "## Regimes", "",
              "Each run's regime and its figures (docs/metrics.md, 'Regime'); the sentences are made by the rules "
              "of `harness/report/paper/findings.py` from the figures.", ""]
    for a in names:
        for xf in X_FORMS:
            lines.append(f"- {a}, `{xf}`, Tables 2-3 and Figures 11-12: {F.regime_counts(results[a]['regimes'][xf])}.")
        for (scen, xf), s in results[a]["summaries"].items():
            lim = s["scenario"]["limits"]
            fig = "Figure 11" if scen == "combined" else "Figure 12"
            lines.append("- " + F.run_finding(f"{a}, {fig}, `{xf}`", s, lim["airspeed_min_mps"],
                                              lim["airspeed_max_mps"]))
    if any("trapped" in r for a in names for r in results[a]["regimes"].values()):
        lines.append("- " + F.TRAP_MECHANISM)
    lines.append("")
    lines += ["## The combined case (Figure 11 gains) in numbers", "",
              "| aircraft | x_form | status | regime | RMS E_x [m] | RMS E_y [m] | RMS E_z [m] | max 3-D [m] |",
              "|---|---|---|---|---|---|---|---|"]
    for a, xf in cols:
        s = results[a]["summaries"][("combined", xf)]
        lines.append(f"| {a} | {xf} | {s['status']} | {s['regime']} | {s['rms_error_x_m']:.3g} | "
                     f"{s['rms_error_y_m']:.3g} | "
                     f"{s['rms_error_z_m']:.3g} | {s['max_error_3d_m']:.3g} |")
    lines += ["", "## Figures 9-12", ""]
    for fig, title in FIGURES:
        lines += [f"### {title}", "", "| x_form | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
        for xf in X_FORMS:
            lines.append(f"| `{xf}` | " + " | ".join(f"![{fig} {a} {xf}]({fig}_{a}_{xf}.png)" for a in names) + " |")
        lines.append("")
    start_s = results[names[0]]["summaries"][("combined", X_FORMS[0])]["scenario"]["metrics"]["window_start_s"]
    lines += ["## Baselines on the same scenarios", "",
              "`rms_error_3d_m` (x / y / z) in m, window from "
              f"{start_s:g} s "
              "(`sweeps/baselines.yaml` with `aircraft` set).", ""]
    for a in names:
        lines += [f"### {a}", "", results[a]["baselines"], ""]
    return "\n".join(lines)


def build(out: Path, workers: int, aircraft: list[str] | None = None) -> Path:
    from harness.core.aircraft import aircraft_names

    names = aircraft or list(aircraft_names())
    out.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="aapf-report-aircraft-"))
    try:
        results = {a: fly(a, out, work, workers) for a in names}
    finally:
        shutil.rmtree(work, ignore_errors=True)
    path = out / "aircraft.md"
    write_text(path, render(results))  # under a temporary name, renamed
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.report.aircraft", description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("docs/reproduction"))
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--aircraft", action="append", default=None, help="only these (repeatable; default: all)")
    args = p.parse_args(argv)
    print(f"wrote {build(args.out, args.workers, args.aircraft)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
