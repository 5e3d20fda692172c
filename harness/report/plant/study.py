"""Where the paper's claims hold: the plant as an experimental variable.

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

from harness.core.aircraft import project_root
from harness.metrics import claims as C
from harness.metrics.regime import ACROSS_KEY
from harness.outputs.owned import write_text
from harness.report.plant import fidelity as F
from harness.report.plant.fidelity import fidelity_md
from harness.report.plant.render import BOUNDARIES, STARTS, X_FORMS, _plot, _render, boundary_value  # noqa: F401

_BASE = {"plant_delay_zagi":
         "point mass with the Zagi's time constants (roll 0.12 s, airspeed 1.6 s, heading 1.2 s) otherwise"}
SEP = " | "
FIG11_COLUMNS = ("plant", "x_form", "start", "rms_error_x_m", "rms_error_y_m", "rms_error_z_m", "rms_error_3d_m",
                 "max_error_3d_m", "mean_error_x_m", "airspeed_setpoint_at_max_fraction",
                 "airspeed_setpoint_at_min_fraction", ACROSS_KEY, "vy_exceeds_vx_fraction", "x_integral_end_m_s",
                 "along_track_speed_excess_mps")


def ladder_plants() -> list[tuple[str, dict[str, Any]]]:
    """(label, overrides): the point masses of sweeps/plant_ladder.yaml, then for every aircraft
    in aircraft/ the point mass like it (``backend.like``: its declared ``point_mass_model``) and
    its JSBSim model as shipped, then the ladder's other JSBSim rows."""
    from harness.config import read_yaml
    from harness.core.aircraft import aircraft_names, load_aircraft

    ladder = read_yaml(project_root() / "sweeps" / "plant_ladder.yaml")
    cases = [(c["label"], dict(c.get("set") or {})) for c in ladder["cases"]]
    point = [c for c in cases if c[1].get("backend.type") == "point_mass"]
    rest = [c for c in cases if c[1].get("backend.type") != "point_mass"]
    own = []
    for name in aircraft_names():
        if load_aircraft(name).point_mass_model is not None:
            own.append((F.like_label(name), {"backend.type": "point_mass", "backend.like": name}))
        own.append((F.jsbsim_label(name), {"aircraft": name}))
    return point + own + rest


def _fly(base: str, rows: Sequence[tuple[str, Mapping[str, Any]]], work: Path, workers: int | None,
         extra_set: Mapping[str, Any] | None = None) -> pd.DataFrame:
    """One sweep on scenarios/<base>.yaml with the given labelled cases; its results table."""
    from harness.sweep import run_sweep, sweep_from_dict

    data = {"name": base, "base": str(project_root() / "scenarios" / f"{base}.yaml"), "set": dict(extra_set or {}),
            "cases": [{"label": lab, "set": dict(s)} for lab, s in rows]}
    out = work / f"{base}.csv"
    run_sweep(sweep_from_dict(data), out=out, workers=workers, force=True)
    return pd.read_csv(out)


def _table_rows(name: str) -> list[tuple[str, dict[str, Any]]]:
    from harness.config import read_yaml

    data = read_yaml(project_root() / "sweeps" / f"{name}.yaml")
    common = dict(data.get("set") or {})
    return [(c["label"], {**common, **(c.get("set") or {})}) for c in data["cases"]]


def run_ladder(work: Path, workers: int | None,
               ) -> tuple[dict[tuple[str, str, str], list[C.Claim]], pd.DataFrame, pd.DataFrame]:
    """Every claim on every (plant, x_form, start); the Figure 11 rows (plant, x_form, start,
    the figures); and every run of Figure 11 and Tables 2-3 (plant, family, x_form, start,
    case, status, RMS 3-D: the cross-fidelity ratios)."""
    plants = ladder_plants()
    combos = [(p, xf, st) for p, _ in plants for xf in X_FORMS for st in STARTS]
    sets = {p: s for p, s in plants}

    def over(p: str, xf: str, st: str) -> dict[str, Any]:
        return {**sets[p], **STARTS[st], "controller.x_form": xf}

    out: dict[tuple[str, str, str], list[C.Claim]] = {c: [] for c in combos}
    runs: list[pd.DataFrame] = []
    for table, axis, scen in (("table2", "y", "lateral"), ("table3", "x", "longitudinal")):
        rows = _table_rows(table)
        cases = [(SEP.join((*c, lab)), {**s, **over(*c)}) for c in combos for lab, s in rows]
        df = _fly(scen, cases, work, workers)
        parts = df["label"].str.split(SEP, regex=False)
        runs.append(_runs(df, parts, "Table 2" if table == "table2" else "Table 3"))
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
            runs.append(_runs(df, parts, "Figure 11"))
        for c in combos:
            row = df[df["label"] == SEP.join(c)].iloc[0].to_dict()
            if scen == "combined":
                out[c].append(C.bounded_claim(row, "5-combined",
                                              "combined gusts, Figure 11 gains: the error stays bounded"))
                out[c].append(C.fig11_under_1m(row))
            else:
                out[c].append(C.bounded_claim(row, "6-high-gain", "every gain above 10,000: the error stays bounded"))
    return out, fig11, pd.concat(runs, ignore_index=True)


RUN_COLUMNS = ("plant", "family", "x_form", "start", "case", "status", "regime", "rms_error_3d_m")


def _runs(df: pd.DataFrame, parts: pd.Series, family: str) -> pd.DataFrame:
    out = pd.DataFrame({"plant": parts.str[0], "family": family, "x_form": parts.str[1], "start": parts.str[2],
                        "case": parts.str[3] if family != "Figure 11" else "combined",
                        "status": df["status"], "regime": df["regime"], "rms_error_3d_m": df["rms_error_3d_m"]})
    return out[list(RUN_COLUMNS)]


def run_indicators(names: Sequence[str]) -> list[dict[str, Any]]:
    """Figure 11 on JSBSim and on the point mass like each aircraft, every (x_form, start): the
    trap and what-the-point-mass-lacks indicators of :func:`harness.report.plant.fidelity.indicators`."""
    from harness import api
    from harness.config import load_scenario

    out = []
    for name in names:
        for label, sets in ((F.jsbsim_label(name), {"aircraft": name}),
                            (F.like_label(name), {"backend.type": "point_mass", "backend.like": name})):
            for xf in X_FORMS:
                for st in STARTS:
                    sc = load_scenario(project_root() / "scenarios" / "combined.yaml",
                                       {**sets, **STARTS[st], "controller.x_form": xf})
                    r = api.run(sc)
                    ts = {c: r.column(c) for c in ("time_s", "airspeed_setpoint_mps", "heading_offset_deg",
                                                   "beta_deg", "alpha_deg", "throttle")}
                    end = sc.metrics.window_end_s if sc.metrics.window_end_s is not None else math.inf
                    out.append({"plant": label, "aircraft": name, "x_form": xf, "start": st,
                                **F.indicators(ts, (sc.metrics.window_start_s, end), sc.limits.airspeed_max_mps)})
    return out


def run_boundaries(work: Path, workers: int | None) -> dict[str, pd.DataFrame]:
    from harness.sweep import load_sweep, run_sweep

    out = {}
    for stem, key, _, _ in BOUNDARIES:
        path = project_root() / "sweeps" / f"{stem}.yaml"
        csv = work / f"{stem}.csv"
        run_sweep(load_sweep(path), out=csv, workers=workers, force=True)
        df = pd.read_csv(csv)
        df["value"] = df[key]  # the varied path is a column of its own (harness/sweep/expand.py)
        df["case"] = df["label"]
        out[stem] = df
    return out










def build(out: Path, workers: int | None) -> Path:
    """Fly the study, keep its data next to the report (``plant_*.csv``, ``plant_data.json``),
    draw the figures and write ``plant.md``."""
    import json

    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="plant-work-"))
    try:
        from harness.core.aircraft import aircraft_names, load_aircraft

        measured = {n: load_aircraft(n).point_mass_model.model_dump() for n in aircraft_names()  # type: ignore[union-attr]
                    if load_aircraft(n).point_mass_model is not None}
        indicators = pd.DataFrame(run_indicators(list(measured)))  # the shortest part first
        bounds = run_boundaries(work, workers)
        claims, fig11, runs = run_ladder(work, workers)
        write_text(out / "plant_ladder_runs.csv", runs.to_csv(index=False, float_format="%.6g"))
        write_text(out / "plant_fidelity_fig11.csv", indicators.to_csv(index=False, float_format="%.6g"))
        write_text(out / "plant_ladder_fig11.csv", fig11.to_csv(
            index=False, float_format="%.6g", columns=[*FIG11_COLUMNS[:3], "status", "regime", *FIG11_COLUMNS[3:]]))
        for stem, _, _, _ in BOUNDARIES:
            write_text(out / f"{stem}.csv", bounds[stem].to_csv(
                index=False, float_format="%.6g", columns=["case", "value", "status", "regime", "rms_error_3d_m",
                                                           "max_error_3d_m", "rms_error_x_m", "rms_error_y_m",
                                                           "rms_error_z_m"]))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    data = {"wall_s": time.perf_counter() - t0, "measured": measured,
            "claims": [{"plant": p, "x_form": xf, "start": st,
                        "claims": [{"key": c.key, "statement": c.statement, "holds": c.holds, "figures": c.figures,
                                    "not_comparable": c.not_comparable}
                                   for c in cl]} for (p, xf, st), cl in claims.items()]}
    write_text(out / "plant_data.json", json.dumps(data, indent=1) + "\n")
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
    runs = pd.read_csv(out / "plant_ladder_runs.csv")
    ind = pd.read_csv(out / "plant_fidelity_fig11.csv").to_dict("records")
    path = out / "plant.md"
    write_text(path, _render(claims, bounds, data["measured"], fig11, data["wall_s"], fidelity_md(runs, ind)))
    return path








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
