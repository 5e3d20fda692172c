"""The comparison table of docs/baselines.md: RMS tracking error per controller per scenario.

    .venv/bin/python benchmarks/compare_baselines.py                    # fly sweeps/baselines.yaml on JSBSim
    .venv/bin/python benchmarks/compare_baselines.py runs/baselines.csv # table of an aapf-sweep CSV
    .venv/bin/python benchmarks/compare_baselines.py --backend point_mass   # on the point mass
    .venv/bin/python benchmarks/compare_baselines.py --short 20         # every run squeezed into 20 s
    .venv/bin/python benchmarks/compare_baselines.py --figure max_error_3d_m
    .venv/bin/python benchmarks/compare_baselines.py --ahead 40         # the symmetric APF's failure
    .venv/bin/python benchmarks/compare_baselines.py --only symmetric_apf --set k=2   # other gains

Flying uses :func:`harness.sweep.run_sweep` on the sweep file (the same runs, seeds and figures
of merit as ``aapf-sweep sweeps/baselines.yaml``: every registered controller), writes the CSV
(``--out``, default ``runs/baselines.csv``, overwritten) and prints a Markdown table: one row
per controller (in the registry's order), one column per scenario; each cell is the figure for the whole 3-D error with its x / y / z parts
(``rms_error_3d_m (rms_error_x_m / rms_error_y_m / rms_error_z_m)``; the window is the
scenario's ``metrics.window_start_s``, 40 s), or the run's status when it did not finish.

``--ahead D`` flies instead every controller from ``D`` m ahead of a calm straight point (5 m
to its right, 60 s) and tabulates what the paper's objection to a symmetric field is about:
how often the heading setpoint points behind the point's course (``|offset| > 90 deg``), the
largest offset, the heading setpoint's total travel, and the largest 3-D error after 40 s.

``--short D`` compresses every run's time line into ``D`` seconds (durations, gust and wind
times, the point's segments, an orbit's turns and the metrics window scaled by
``D / duration``): the CI size of the sweep.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
SWEEP = ROOT / "sweeps" / "baselines.yaml"
SCENARIOS = ("lateral", "longitudinal", "combined", "turn")
DEFAULT_WINDOW_S = 40.0


def _scaled_times(entry: Mapping[str, Any], f: float, keys: tuple[str, ...]) -> dict:
    out = dict(entry)
    for key in keys:
        if out.get(key) is not None:
            out[key] = out[key] * f
    return out


def _scaled_gust(g: Mapping[str, Any], f: float) -> dict:
    return _scaled_times(g, f, ("start_s", "reverse_s"))


def _scaled_segment(seg: Mapping[str, Any], f: float) -> dict:
    """A segment flown in ``f`` of its time: its duration scaled, or an orbit by ``turns`` given
    ``f`` of its turns (the same radius and speed, so the same share of the flight)."""
    if seg.get("duration_s") is not None:
        return dict(seg, duration_s=seg["duration_s"] * f)
    return _scaled_times(seg, f, ("turns",))


def short_sweep(data: Mapping[str, Any], duration_s: float) -> dict:
    """A copy of the sweep mapping with each case's time line compressed into ``duration_s``.

    Builds new objects throughout (the file's YAML aliases share lists between cases).
    """
    cases = []
    for case in data["cases"]:
        s = dict(case["set"])
        f = duration_s / float(s["duration_s"])
        s["duration_s"] = duration_s
        s["gusts"] = [_scaled_gust(g, f) for g in s.get("gusts", [])]
        s["leader.segments"] = [_scaled_segment(seg, f) for seg in s.get("leader.segments", [])]
        if s.get("wind"):
            s["wind"] = [_scaled_times(w, f, ("start_s", "end_s")) for w in s["wind"]]
        s["metrics.window_start_s"] = DEFAULT_WINDOW_S * f
        cases.append({"label": case["label"], "set": s})
    return {**{k: v for k, v in data.items() if k != "cases"}, "name": f"{data.get('name', 'baselines')}_short",
            "cases": cases}


def only(data: Mapping[str, Any], ctype: str, gains: Mapping[str, Any]) -> dict:
    """The sweep for one controller type, with ``gains`` (its keys) set in every case."""
    from harness.controllers import controller_types

    if ctype not in controller_types():
        raise SystemExit(f"--only: not a registered controller.type (one of {', '.join(controller_types())}), "
                         f"got {ctype!r}")
    grid = {**(data.get("grid") or {}), "controller.type": [ctype]}
    return {**data, "grid": grid, "set": {**(data.get("set") or {}), **{f"controller.{k}": v for k, v in gains.items()}}}


def fly(sweep_path: Path, out: Path, backend: str, workers: int, short_s: float | None,
        ctype: str | None = None, gains: Mapping[str, Any] | None = None) -> Path:
    from harness import sweep as sw
    from harness.config import read_yaml

    data = read_yaml(sweep_path)
    if ctype is not None:
        data = only(data, ctype, gains or {})
    if short_s is not None:
        data = short_sweep(data, short_s)
    spec = sw.sweep_from_dict(data, root=sweep_path.parent, name=sweep_path.stem)
    result = sw.run_sweep(spec, out=out, force=True, workers=workers, backend=backend)
    if not result.complete:
        print(f"warning: {result.failed} run(s) did not finish", file=sys.stderr)
    return out


def _float(text: str) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_rows(path: Path) -> dict[tuple[str, str], dict[str, str]]:
    """``{(scenario, controller): row}`` from a CSV of the sweep: the label is the scenario, the
    ``controller.type`` column the controller (older CSVs: labels ``scenario / controller``)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    table = {}
    for row in rows:
        scenario, sep, controller = row["label"].partition(" / ")
        controller = row.get("controller.type") or controller
        if controller:
            table[(scenario.strip(), controller.strip())] = row
    return table


def cell(row: Mapping[str, str] | None, figure: str) -> str:
    if row is None:
        return "-"
    if row.get("status") != "ok":
        at = _float(row.get("diverged_at_s", ""))
        return f"{row.get('status')}" + (f" at {at:.0f} s" if math.isfinite(at) else "")
    stem = figure[: -len("_3d_m")] if figure.endswith("_3d_m") else None
    total = _float(row.get(figure, ""))
    if stem is None:
        return f"{total:.2f}"
    parts = [_float(row.get(f"{stem.replace('error', 'abs_error') if stem.startswith('max') else stem}_{a}_m", ""))
             for a in "xyz"]
    return f"{total:.2f} ({' / '.join(f'{p:.2f}' for p in parts)})"


def markdown(table: Mapping[tuple[str, str], Mapping[str, str]], figure: str) -> str:
    from harness.controllers import controller_types

    order = controller_types()
    scenarios = [s for s in SCENARIOS if any(k[0] == s for k in table)] + sorted(
        {k[0] for k in table} - set(SCENARIOS))
    controllers = [c for c in order if any(k[1] == c for k in table)] + sorted(
        {k[1] for k in table} - set(order))
    what = f"`{figure}`" + (" (x / y / z)" if figure.endswith("_3d_m") else "") + ", m"
    lines = [f"| controller | {' | '.join(scenarios)} |", "|---|" + "---|" * len(scenarios)]
    for c in controllers:
        lines.append(f"| {c} | " + " | ".join(cell(table.get((s, c)), figure) for s in scenarios) + " |")
    return f"{what}\n\n" + "\n".join(lines)


def controller_for(ctype: str, sweep_path: Path = SWEEP) -> dict:
    """The controller mapping ``ctype`` flies in the sweep: the base file's, switched to
    ``ctype`` (the AAPF-PID keeps the base's Figure 11 gains, another type its own defaults)."""
    from harness.config import apply_overrides, read_yaml

    base = (sweep_path.parent / read_yaml(sweep_path, what="sweep")["base"]).resolve()
    raw = {"controller": read_yaml(base).get("controller") or {}}
    return apply_overrides(raw, [("controller.type", ctype)])["controller"]


def ahead_table(ahead_m: float, backend: str) -> str:
    """Markdown: every registered controller started ``ahead_m`` ahead of a calm straight point."""
    import numpy as np

    from harness import api
    from harness.backends import make_backend
    from harness.config import scenario_from_dict
    from harness.controllers import controller_types

    base = {"name": f"ahead_{ahead_m:g}", "duration_s": 60,
            "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
            "uav": {"along_track_m": ahead_m, "cross_track_m": 5, "airspeed_mps": 15}}
    lines = ["| controller | backwards (share of samples) | max abs offset, deg | heading travel, deg | "
             "max 3-D error after 40 s, m |", "|---|---|---|---|---|"]
    for ctype in controller_types():
        scenario = scenario_from_dict(dict(base, controller=controller_for(ctype)))
        res = api.run(scenario, backend=make_backend(scenario, backend))
        df = res.timeseries
        off = df.heading_offset_deg.abs()
        dh = (np.diff(df.heading_setpoint_deg.to_numpy()) + 180.0) % 360.0 - 180.0
        tail = df[df.time_s > 40]
        err = float(np.sqrt(tail.error_x_m ** 2 + tail.error_y_m ** 2 + tail.error_z_m ** 2).max())
        lines.append(f"| {ctype} | {float((off > 90).mean()):.2f} | {off.max():.1f} | {np.abs(dh).sum():.0f} | "
                     f"{err:.2f} |")
    return f"Started {ahead_m:g} m ahead of the point, 5 m right, calm, 60 s ({backend})\n\n" + "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv", nargs="?", type=Path, help="an aapf-sweep CSV of sweeps/baselines.yaml (else: fly it)")
    p.add_argument("--sweep", type=Path, default=SWEEP, help="sweep file to fly (default sweeps/baselines.yaml)")
    p.add_argument("--out", type=Path, default=ROOT / "runs" / "baselines.csv", help="CSV written when flying")
    p.add_argument("--backend", default="jsbsim",
                   help="a registered backend (aapf-run --list backends; default jsbsim), or module:callable")
    p.add_argument("--workers", type=int, default=None, help="processes (default: the CPUs; 0: in this process)")
    p.add_argument("--short", type=float, default=None, metavar="D", help="compress each run into D seconds")
    p.add_argument("--figure", default="rms_error_3d_m", help="summary figure to tabulate (default rms_error_3d_m)")
    p.add_argument("--only", default=None, metavar="TYPE", help="fly only the cases of this controller.type")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="with --only: a controller key for those cases, e.g. k=2 (repeatable)")
    p.add_argument("--ahead", type=float, default=None, metavar="D",
                   help="instead: every controller started D m ahead of a calm point (the symmetric APF's failure)")
    a = p.parse_args(argv)
    if a.ahead is not None:
        print(ahead_table(a.ahead, a.backend))
        return 0
    if a.set and a.only is None:
        p.error("--set needs --only TYPE")
    from harness.config import parse_override

    gains = dict(parse_override(text) for text in a.set)
    path = a.csv if a.csv is not None else fly(a.sweep, a.out, a.backend, a.workers, a.short, a.only, gains)
    table = read_rows(path)
    if not table:
        print(f"{path}: no rows labelled 'scenario / controller'", file=sys.stderr)
        return 1
    print(markdown(table, a.figure))
    return 0


if __name__ == "__main__":
    sys.exit(main())
