"""Write tunes/<aircraft>/<controller>.yaml for one aircraft: the five controllers' search
spaces, the same training set (tunes/training.yaml), objective, sampler, seeds and trials.

    python tools/make_tunes.py zagi            # tunes/zagi/*.yaml
    python tools/make_tunes.py ultrastick25e   # another aircraft: the same five files

Start points are the hand-tuned sets (docs/tuning.md, docs/baselines.md), so every tune
starts from its controller's best stated gains and has the same budget to improve them.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent

LOG = "log"
AAPF_SPACE = {
    "alpha": (0.1, 30), "beta": (0.03, 30), "gamma": (0.01, 10), "epsilon": (0.003, 10),
    "delta_ix1": (0.0003, 3), "delta_ix2": (0.0003, 3), "delta_iy": (0.0003, 3), "delta_iz": (0.0003, 3),
    "delta_dx1": (0.03, 100), "delta_dx2": (0.03, 100), "delta_dy": (0.03, 100), "delta_dz": (0.03, 100),
}
HAND = {  # scenarios/tuned_combined*.yaml (docs/tuning.md)
    "printed": dict(alpha=2.592, beta=3.2, gamma=0.3617, epsilon=0.01954, delta_ix1=0.009692, delta_ix2=0.01307,
                    delta_iy=0.008849, delta_iz=0.6179, delta_dx1=3.294, delta_dx2=61.47, delta_dy=2.341,
                    delta_dz=5.253),
    "normalized": dict(alpha=2.089, beta=0.1936, gamma=0.2171, epsilon=2.513, delta_ix1=0.3834, delta_ix2=0.002648,
                       delta_iy=0.1284, delta_iz=0.00387, delta_dx1=0.5158, delta_dx2=0.3114, delta_dy=1.998,
                       delta_dz=2.905),
}
LINEAR = {f"kp_{a}": (0.1, 6) for a in "xyz"} | {f"ki_{a}": (0.01, 3) for a in "xyz"} | {
    f"kd_{a}": (0.1, 20) for a in "xyz"}
LINEAR_START = dict(kp_x=2, ki_x=0.5, kd_x=4, kp_y=2, ki_y=0.5, kd_y=1, kp_z=2, ki_z=0.5, kd_z=1)
PURSUIT = {"l1_period_s": (3, 25), "l1_damping": (0.5, 1.2), "kp_x": (0.05, 3), "ki_x": (0.005, 1),
           "kp_z": (0.005, 0.5), "ki_z": (0.0005, 0.2), "turn_lead_s": (0.05, 4)}
PURSUIT_START = dict(l1_period_s=8, l1_damping=0.75, kp_x=0.5, ki_x=0.1, kp_z=0.06, ki_z=0.01, turn_lead_s=1)
SYMMETRIC = {"k": (0.2, 4)}

COMMON = {
    "training": "../training.yaml",
    "objective": {"metric": "rms_error_3d_m", "worst_weight": 0.5,
                  "effort": {"rms_heading_setpoint_rate_dps": 0.002, "rms_pitch_setpoint_rate_dps": 0.002},
                  "failure_value": 100},
    "sampler": {"type": "tpe", "seed": 0, "startup_trials": 8},
    "pruner": {"type": "median", "startup_trials": 5, "warmup_cases": 1},
    "trials": 40,
}


def _space(ranges: dict[str, tuple[float, float]], scale: str = LOG) -> dict:
    return {f"controller.{k}": {"min": lo, "max": hi, "scale": scale} for k, (lo, hi) in ranges.items()}


def tunes(aircraft: str) -> dict[str, dict]:
    out = {}
    for form in ("printed", "normalized"):
        out[f"aapf_pid_{form}"] = {
            "controller": {"type": "aapf_pid", "x_form": form}, "space": _space(AAPF_SPACE),
            "start": {f"controller.{k}": v for k, v in HAND[form].items()}}
    out["linear_pid"] = {"controller": {"type": "linear_pid"}, "space": _space(LINEAR),
                         "start": {f"controller.{k}": v for k, v in LINEAR_START.items()}}
    pursuit_space = _space(PURSUIT)
    pursuit_space["controller.l1_damping"]["scale"] = "linear"
    out["pursuit"] = {"controller": {"type": "pursuit"}, "space": pursuit_space,
                      "start": {f"controller.{k}": v for k, v in PURSUIT_START.items()}}
    out["symmetric_apf"] = {"controller": {"type": "symmetric_apf"}, "space": _space(SYMMETRIC),
                            "start": {"controller.k": 1.0}}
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


def heldout(aircraft: str, names: list[str]) -> dict:
    controllers = [{"label": "AAPF-PID, paper Fig. 11 gains", "controller": PAPER}]
    controllers += [{"label": k, "scenario": v} for k, v in HAND_SCENARIOS.get(aircraft, {}).items()]
    controllers += [{"label": f"{c}, stated defaults", "controller": {"type": c}}
                    for c in ("linear_pid", "pursuit", "symmetric_apf")]
    pretty = {"aapf_pid_printed": "AAPF-PID printed", "aapf_pid_normalized": "AAPF-PID normalized"}
    controllers += [{"label": pretty.get(n, n), "scenario": f"../results/{aircraft}/{n}/best.yaml", "tuned": True}
                    for n in names]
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
    if not (ROOT / "aircraft" / aircraft).is_dir():
        print(f"make_tunes: no such aircraft in aircraft/, got {aircraft!r}", file=sys.stderr)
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
            + yaml.safe_dump(heldout(aircraft, list(tunes(aircraft))), sort_keys=False, default_flow_style=None,
                             width=110))
    (folder / "heldout.yaml").write_text(text)
    print(folder / "heldout.yaml")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
