"""Write tunes/<aircraft>/<tuning>.yaml for one aircraft: one file per tuning of every
registered controller (each declares its search space and start in its own module,
``Tuning`` in harness/controllers/registry.py), the same training set (tunes/training.yaml),
objective, sampler, seeds and trials; and the held-out evaluation of those whose result is
committed (tunes/results/<aircraft>/<tuning>/best.yaml): a new controller gets its tune file at
once and its held-out rows when its tune's result is committed, so the evaluation's committed
rows and report do not go stale in between.

    python tools/make_tunes.py zagi            # tunes/zagi/*.yaml
    python tools/make_tunes.py ultrastick25e   # another aircraft: the same files

Start points are the hand-tuned sets (docs/tuning.md, docs/baselines.md), so every tune
starts from its controller's best stated gains and has the same budget to improve them.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "tunes" / "results"  # <aircraft>/<tuning>/best.yaml: the committed tune results

COMMON = {
    "training": "../training.yaml",
    "objective": {"metric": "rms_error_3d_m", "worst_weight": 0.5,
                  "effort": {"rms_heading_setpoint_rate_dps": 0.002, "rms_pitch_setpoint_rate_dps": 0.002},
                  "failure_value": 100},
    "sampler": {"type": "tpe", "seed": 0, "startup_trials": 8},
    "pruner": {"type": "median", "startup_trials": 5, "warmup_cases": 1},
    "trials": 40,
}


def _tunings() -> list[tuple[str, Any]]:
    """(type, Tuning) of every registered controller, in the registry's order."""
    from harness.controllers import controller_tunings, controller_types

    return [(ctype, t) for ctype in controller_types() for t in controller_tunings(ctype)]


def tunes(aircraft: str) -> dict[str, dict]:
    out = {}
    for ctype, t in _tunings():
        out[t.name] = {
            "controller": {"type": ctype, **t.fixed},
            "space": {f"controller.{k}": {"min": lo, "max": hi, "scale": scale}
                      for k, (lo, hi, scale) in t.ranges.items()},
            "start": {f"controller.{k}": v for k, v in t.start.items()}}
    return {name: {"name": f"{aircraft}_{name}", "aircraft": aircraft,
                   "description": f"{name} on the {aircraft}: the common training set, objective and budget",
                   **body, **COMMON} for name, body in out.items()}


PAPER = {"type": "aapf_pid", "x_form": "printed", "alpha": 10, "beta": 10, "gamma": 10, "epsilon": 0.3,
         "delta_ix1": 1, "delta_ix2": 1, "delta_iy": 1, "delta_iz": 1,
         "delta_dx1": 10, "delta_dx2": 10, "delta_dy": 10, "delta_dz": 10}  # Figure 11
HAND_SCENARIOS = {  # hand-tuned AAPF-PID sets by aircraft (docs/tuning.md)
    "zagi": {"AAPF-PID printed, hand-tuned": "../../scenarios/tuned_combined.yaml",
             "AAPF-PID normalized, hand-tuned": "../../scenarios/tuned_combined_normalized.yaml"},
}
GUST = {"length_m": 30, "start_s": 50, "reverse_s": 70}
HELDOUT_FAMILIES = {
    "gusts": {"cases": [
        {"label": "lateral 3 m/s, 60 m", "set": {"gusts": [
            {"direction": "lateral_from_left", "amplitude_mps": 3, **GUST, "length_m": 60}]}},
        {"label": "lateral 7 m/s from the right, 15 m", "set": {"gusts": [
            {"direction": "lateral_from_right", "amplitude_mps": 7, **GUST, "length_m": 15}]}},
        {"label": "headwind 4 m/s, 60 m", "set": {"gusts": [
            {"direction": "headwind", "amplitude_mps": 4, **GUST, "length_m": 60}]}},
        {"label": "right 4 m/s + headwind 2 m/s, 100 m", "set": {"gusts": [
            {"direction": "lateral_from_right", "amplitude_mps": 4, **GUST, "length_m": 100},
            {"direction": "headwind", "amplitude_mps": 2, **GUST, "length_m": 100}]}},
    ]},
    "paths": {"cases": [
        {"label": "right turn 6 deg/s, 4 m/s crosswind", "set": {
            "duration_s": 120, "leader.segments": [{"type": "straight", "duration_s": 30},
                                                   {"type": "turn", "duration_s": 60, "course_rate_deg_s": 6}],
            "gusts": [{"direction_ned": [0, 1, 0], "amplitude_mps": 4, "length_m": 30, "start_s": 5}]}},
        {"label": "left turn 8 deg/s, calm", "set": {
            "duration_s": 120, "leader.segments": [{"type": "straight", "duration_s": 30},
                                                   {"type": "turn", "duration_s": 45, "course_rate_deg_s": -8}],
            "gusts": []}},
        {"label": "climb 1.5 m/s then descent 1 m/s", "set": {
            "duration_s": 120, "leader.segments": [{"type": "straight", "duration_s": 30},
                                                   {"type": "climb", "duration_s": 30, "vertical_speed_mps": 1.5},
                                                   {"type": "straight", "duration_s": 15},
                                                   {"type": "climb", "duration_s": 30, "vertical_speed_mps": -1}],
            "gusts": []}},
    ]},
    "turbulence": {"seeds": 20, "cases": [
        {"label": "milspec 7.5 m/s, severity 4", "set": {
            "gusts": [], "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 7.5, "severity": 4}}}]},
}


def tuned(aircraft: str, results: Path = RESULTS) -> list[tuple[str, Any]]:
    """(type, Tuning) of every tuning whose result is committed (``results/<aircraft>/<name>/best.yaml``):
    the tunes that joined the held-out comparison. A controller added since joins it when its
    tune's result is committed, so until then the evaluation and its report stay as they are."""
    return [(ctype, t) for ctype, t in _tunings() if (results / aircraft / t.name / "best.yaml").is_file()]


def heldout(aircraft: str, results: Path = RESULTS) -> dict:
    """The evaluation of every controller with a committed tune result: the paper's controller
    with the paper's gains (and the hand-tuned sets), every other such controller with its
    stated defaults, and each of those tunes' results."""
    from harness.controllers import DEFAULT_CONTROLLER

    done = tuned(aircraft, results)
    stated = [c for c in dict.fromkeys(ctype for ctype, _ in done) if c != DEFAULT_CONTROLLER]
    controllers = [{"label": "AAPF-PID, paper Fig. 11 gains", "controller": PAPER}]
    controllers += [{"label": k, "scenario": v} for k, v in HAND_SCENARIOS.get(aircraft, {}).items()]
    controllers += [{"label": f"{c}, stated defaults", "controller": {"type": c}} for c in stated]
    controllers += [{"label": t.label or t.name, "scenario": f"../results/{aircraft}/{t.name}/best.yaml", "tuned": True}
                    for _, t in done]
    return {"name": f"{aircraft}_heldout", "aircraft": aircraft,
            "description": (f"The {aircraft}: the paper's gains, the hand-tuned and stated sets and every "
                            "aapf-tune result, on gusts, paths and turbulence seeds no tune was trained on."),
            "base": "../../scenarios/lateral.yaml",
            "set": {"name": "heldout", "duration_s": 100, "leader.segments": [], "metrics.window_start_s": 40},
            "families": HELDOUT_FAMILIES, "controllers": controllers}


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python tools/make_tunes.py AIRCRAFT", file=sys.stderr)
        return 2
    aircraft = argv[0]
    from harness.core.aircraft import aircraft_names

    if aircraft not in aircraft_names():
        print(f"make_tunes: no such aircraft in aircraft/ (one of {', '.join(aircraft_names())}), got {aircraft!r}",
              file=sys.stderr)
        return 2
    folder = ROOT / "tunes" / aircraft
    folder.mkdir(parents=True, exist_ok=True)
    for name, body in tunes(aircraft).items():
        text = (f"# Written by tools/make_tunes.py {aircraft} (edit there, not here): aapf-tune {folder.name}/"
                f"{name}.yaml\n" + yaml.safe_dump(body, sort_keys=False, default_flow_style=None, width=110))
        (folder / f"{name}.yaml").write_text(text)
        print(folder / f"{name}.yaml")
    text = (f"# Written by tools/make_tunes.py {aircraft} (edit there, not here): the held-out evaluation,\n"
            f"#   aapf-tune --evaluate tunes/{aircraft}/heldout.yaml\n"
            + yaml.safe_dump(heldout(aircraft), sort_keys=False, default_flow_style=None,
                             width=110))
    (folder / "heldout.yaml").write_text(text)
    print(folder / "heldout.yaml")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
