"""The escapes' ablation: ``make ablation-report`` -> docs/reproduction/ablation.md.

``python -m harness.report.ablation [--out docs/reproduction] [--work runs/ablation]
[--workers 2] [--trials N] [--seeds N]`` flies, on every JSBSim aircraft as shipped:

1. the tunes: every controller of :func:`controllers` (the paper's law, each escape of
   :mod:`aapf_pid.escapes` alone, the escapes of ``scenarios/escape_combined.yaml`` together,
   and the linear PID baseline, plain and with the same air data) tuned by aapf-tune,
   ``--trials`` more trials each, on the common training set (``tunes/training.yaml``), each
   started from the committed tune of its law (``tunes/results/<aircraft>/...``, found without
   the row's escapes or air data); the shipped escape set is not tuned here, and the page
   states every row's budget as it was (:func:`row_budget`, :func:`goal_budget`);
2. Figure 11 (``scenarios/combined.yaml``) and Tables 2-3 (``sweeps/table2.yaml``,
   ``table3.yaml``) with the paper's gains and each escape set;
3. Figure 11 and the held-out families of ``tunes/<aircraft>/heldout.yaml`` (turbulence cut
   to ``--seeds`` seeds) with every tuned controller and the shipped escape set.

Every run goes through harness.sweep (one CSV per aircraft and section under ``--work``) and
every tune through an Optuna study there, so an interrupted report resumes where it stopped.
harness/report/ablation/render.py writes the page and its data (``ablation.csv``,
``ablation.json``) from the CSVs; every finding is a rule of harness/report/ablation/findings.py.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from harness.core.aircraft import project_root
from harness.outputs.owned import write_text
from harness.report.ablation.findings import NAV_NOISE_M  # the own-position noise family's level, m
from harness.report.ablation.render import LINEAR_WIND  # the baseline given the same wind information

TRIALS = 3  # the aapf-tune budget of every controller, per aircraft (trials after the start)
TURBULENCE_SEEDS = 3  # of the held-out turbulence family (the evaluation file has 20)
NAV_FAMILY = "own-position noise 1 m"
HEADING_LIMIT_DEG = 60.0  # the heading bound flown alone (docs/equations.md section 10)
LATERAL_LIMIT_MPS = 5.0  # the V_y bound flown alone
ESCAPE_KEYS = ("airspeed_command", "x_integral_reset", "lateral_speed_limit_mps", "heading_offset_limit_deg",
               "wind_correction", "wind_filter_s", "pitch_reference", "flight_path_filter_s", "climb_feed_forward")
GAIN_SCALES = (0.99, 0.997, 0.999, 1.0, 1.001, 1.003, 1.01)  # the shipped gains flown scaled (sensitivity)
GAIN_KEYS = ("alpha", "beta", "gamma", "epsilon", "delta_ix1", "delta_ix2", "delta_iy", "delta_iz", "delta_dx1",
             "delta_dx2", "delta_dy", "delta_dz")
SEP = " | "
GOAL_SCENARIO = "escape_combined"
LINEAR = "linear PID"
# The trials of the searches that led to the start of tunes/escape_combined.yaml, in order, as
# the header of that file states them (their trial files are not committed); the trials of its
# own search are read from the file (``trials:``).
GOAL_EARLIER_TRIALS = (240, 300, 300, 129, 250)


def goal_controller() -> dict[str, Any]:
    """The controller mapping of scenarios/escape_combined.yaml (gains and escapes)."""
    from harness.config import read_yaml

    return dict(read_yaml(project_root() / "scenarios" / f"{GOAL_SCENARIO}.yaml")["controller"])


def escape_sets() -> dict[str, dict[str, Any]]:
    """The AAPF-PID rows of the ablation: label -> the escape keys that row sets."""
    combined = {k: v for k, v in goal_controller().items() if k in ESCAPE_KEYS}
    return {
        "paper": {},
        "x_channel": {"airspeed_command": "x_channel"},
        "zone_change": {"x_integral_reset": "zone_change"},
        f"heading bound {HEADING_LIMIT_DEG:g} deg": {"heading_offset_limit_deg": HEADING_LIMIT_DEG},
        f"V_y bound {LATERAL_LIMIT_MPS:g} m/s": {"lateral_speed_limit_mps": LATERAL_LIMIT_MPS},
        "wind triangle": {"wind_correction": "triangle"},
        "flight-path pitch": {"pitch_reference": "flight_path"},
        "climb feed-forward": {"climb_feed_forward": True},
        "combined": combined,
    }


def fixed_keys(label: str) -> dict[str, Any]:
    """The controller keys a tuned row fixes: its escapes, or the linear PID's wind correction."""
    if label == LINEAR_WIND:
        return {"wind_correction": "triangle", "pitch_reference": "flight_path"}
    return dict(escape_sets().get(label, {}))


FILTER_KEYS = ("wind_filter_s", "flight_path_filter_s")  # parameters of two escapes, not escapes


def one_off(controller: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The controller with each of its escapes (not the filters) set back to the paper's value
    in turn: escape key -> that controller mapping."""
    from harness.controllers.aapf_pid import AapfPidConfig

    out = {}
    for k in ESCAPE_KEYS:
        paper = AapfPidConfig.model_fields[k].default
        if k not in FILTER_KEYS and k in controller and controller[k] != paper:
            out[k] = {**controller, k: paper}
    return out


def controllers() -> list[str]:
    """Every tuned row: the AAPF-PID escape sets, then the linear PID, plain and with the wind triangle."""
    return [*escape_sets(), LINEAR, LINEAR_WIND]


def _slug(label: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in label).strip("_").lower()


def _law(label: str) -> str:
    return "linear_pid" if label in (LINEAR, LINEAR_WIND) else "aapf_pid_printed"


def _relative(path: Path) -> str:
    try:
        return path.resolve().relative_to(project_root()).as_posix()
    except ValueError:
        return str(path)


def row_budget(aircraft: str, label: str, tune: Any) -> dict[str, Any]:
    """What went into a tuned row's gains before this command: its law's committed tune
    (``tunes/results/<aircraft>/<law>/trials.csv``, every trial counted), the training set and
    how many cases it has, and the keys the row fixes on top of that tune."""
    committed = pd.read_csv(project_root() / "tunes" / "results" / aircraft / _law(label) / "trials.csv",
                            usecols=["number"])
    training = tune.spec.training if isinstance(tune.spec.training, str) else None
    where = _relative((tune.path.parent if tune.path is not None else project_root() / "tunes" / aircraft)
                      / training) if training else "its inline training set"
    return {"committed_trials": len(committed), "training": where, "cases": len(tune.cases),
            "keys": sorted(fixed_keys(label))}


def goal_budget(path: Path | None = None) -> dict[str, Any]:
    """What went into the shipped escape set's gains: the trials of every search that led to
    them (:data:`GOAL_EARLIER_TRIALS`, then the tune file's own ``trials``), and the training set
    of ``tunes/escape_combined.yaml`` and its cases."""
    from harness.tune.spec import load_tune

    tune = load_tune(path or project_root() / "tunes" / f"{GOAL_SCENARIO}.yaml")
    training = tune.spec.training
    where = _relative(tune.path.parent / training) if isinstance(training, str) and tune.path else "inline"
    return {"trials": [*GOAL_EARLIER_TRIALS, tune.spec.trials], "training": where, "cases": len(tune.cases),
            "source": "the earlier searches: the header of tunes/escape_combined.yaml; the last: its trials key"}


def flight_key(raw: Mapping[str, Any]) -> str:
    """The flight hash of a scenario (:func:`harness.bench.suite.flight_hash`: controller, names,
    metrics and bounds left out, and the seed where nothing in the flight draws from it)."""
    from harness.bench.suite import flight_hash

    return flight_hash(raw)


def training_flights(path: Path | None = None) -> set[str]:
    """The flight keys of the training cases of a tune file (default: the shipped escape set's)."""
    from harness.tune.spec import load_tune

    tune = load_tune(path or project_root() / "tunes" / f"{GOAL_SCENARIO}.yaml")
    return {flight_key(tune.raw_for(c, {})) for c in tune.cases}


IN_SAMPLE_SECTIONS = ("fig11", "fig11_sens", "fig11_loo", "fig11_nav")  # the escape set's Figure 11 runs


def in_sample(sweeps: Mapping[str, Mapping[str, Any]], training: set[str]) -> dict[str, bool]:
    """Per section of :data:`IN_SAMPLE_SECTIONS` that the plan holds: whether every run of it
    flies one of the ``training`` flights (:func:`training_flights`)."""
    from harness.sweep import expand, sweep_from_dict

    out = {}
    for section in IN_SAMPLE_SECTIONS:
        if section in sweeps:
            data = {k: v for k, v in sweeps[section].items() if k != "section"}
            runs = expand(sweep_from_dict(data, name=str(data["name"])))
            out[section] = bool(runs) and all(flight_key(r.scenario.canonical_dict()) in training for r in runs)
    return out


def make_tune(aircraft: str, label: str, trials: int) -> Any:
    """The aapf-tune of one row on one aircraft: the shipped tune file of its law with the
    row's escapes fixed, started from that law's committed 40-trial best, ``1 + trials`` trials."""
    from harness.config import read_yaml
    from harness.tune.spec import tune_from_dict

    law = _law(label)
    folder = project_root() / "tunes" / aircraft
    data = read_yaml(folder / f"{law}.yaml")
    best = read_yaml(project_root() / "tunes" / "results" / aircraft / law / "best.yaml")["controller"]
    # the fixed escapes in the study's name: a changed escape set starts a new study, never resumes the old one
    digest = hashlib.sha256(json.dumps(fixed_keys(label), sort_keys=True).encode()).hexdigest()[:6]
    data["name"] = f"ablation_{aircraft}_{_slug(label)}_{digest}"
    data["controller"] = {**data["controller"], **fixed_keys(label)}
    data["start"] = {k: best[k.split(".", 1)[1]] for k in data["space"]}
    data["trials"] = 1 + trials
    return tune_from_dict(data, root=folder, name=data["name"])


def tune_all(aircraft: str, work: Path, trials: int, workers: int) -> tuple[dict[str, dict[str, Any]], int]:
    """Tune every row on ``aircraft`` (resumable); label -> the tuned controller mapping and
    the study's figures, and the number of trials this call ran."""
    from harness.tune.study import run_tune

    out: dict[str, dict[str, Any]] = {}
    ran = 0
    for label in controllers():
        tune = make_tune(aircraft, label, trials)
        res = run_tune(tune, work / "tunes" / tune.name, workers=workers, resume=True, plots=False)
        ran += res.finished - res.resumed
        params = {k.split(".", 1)[1]: v for k, v in res.best_params.items()}
        out[label] = {"controller": {**tune.spec.controller, **params}, "objective": res.best_value,
                      "best_trial": res.best_trial, "finished": res.finished, **row_budget(aircraft, label, tune)}
    return out, ran


def _table_cases(table: str) -> list[tuple[str, dict[str, Any]]]:
    from harness.config import read_yaml

    data = read_yaml(project_root() / "sweeps" / f"{table}.yaml")
    common = dict(data.get("set") or {})
    return [(c["label"], {**common, **(c.get("set") or {})}) for c in data["cases"]]


def _heldout_cases(aircraft: str, seeds: int) -> tuple[Path, dict[str, Any], list[tuple[str, dict[str, Any]]]]:
    """The held-out evaluation's base, common set and (family | case | seed, set) cases."""
    from harness.tune.evaluate import load_evaluation

    ev = load_evaluation(project_root() / "tunes" / aircraft / "heldout.yaml")
    base = (ev.path.parent / ev.spec.base).resolve()
    cases = []
    for fam, spec in ev.spec.families.items():
        for case in spec.cases:
            for seed in spec.seed_list()[:seeds]:
                cases.append((SEP.join((fam, case.label, str(seed))), {**case.set_, "seed": seed}))
    return base, dict(ev.spec.set_), cases


def plan(aircraft: str, tuned: Mapping[str, Mapping[str, Any]], seeds: int) -> dict[str, dict[str, Any]]:
    """The sweeps of one aircraft: section -> a sweep mapping (labels ``case | controller``)."""
    scen = project_root() / "scenarios"
    fixed: dict[str, Any] = {"expect": {}, "expect_for": {}, "aircraft": aircraft}
    sets = escape_sets()
    paper_fig11 = {f"controller.{k}": v for k, v in _paper_controller().items()}
    fig11 = [(SEP.join(("paper gains", lab)), {**paper_fig11, **_dotted(esc)}) for lab, esc in sets.items()]
    fig11 += [(SEP.join(("tuned", lab)), {"controller": dict(t["controller"])}) for lab, t in tuned.items()]
    fig11.append((SEP.join(("shipped", GOAL_SCENARIO)), {"controller": goal_controller()}))
    out: dict[str, dict[str, Any]] = {"fig11": {
        "name": f"ablation_{aircraft}_fig11", "base": str(scen / "combined.yaml"), "set": fixed,
        "cases": [{"label": lab, "set": s} for lab, s in fig11]}}
    like = point_mass_like(aircraft)
    if like is not None:  # the same Figure 11 rows on the point mass like the aircraft
        out["fig11_pm"] = {**out["fig11"], "name": f"ablation_{aircraft}_fig11_pm", "set": {**fixed, **like}}
    for table, stem in (("table2", "lateral"), ("table3", "longitudinal")):
        cases = [{"label": SEP.join((row, lab)), "set": {**s, **_dotted(esc)}}
                 for row, s in _table_cases(table) for lab, esc in sets.items()]
        out[table] = {"name": f"ablation_{aircraft}_{table}", "base": str(scen / f"{stem}.yaml"), "set": fixed,
                      "cases": cases}
        if like is not None:  # and on the point mass like the aircraft (the cross-fidelity ratios)
            out[f"{table}_pm"] = {**out[table], "name": f"ablation_{aircraft}_{table}_pm", "set": {**fixed, **like}}
    goal = goal_controller()  # the shipped set with every gain scaled: how sensitive its Figure 11 is
    out["fig11_sens"] = {"name": f"ablation_{aircraft}_fig11_sens", "base": str(scen / "combined.yaml"), "set": fixed,
                         "cases": [{"label": SEP.join(("gains scaled", f"{f:g}")),
                                    "set": {"controller": {**goal, **{k: goal[k] * f for k in GAIN_KEYS if k in goal}}}}
                                   for f in GAIN_SCALES]}
    # the shipped set with one of its escapes off at a time (its gains held): what it owes to each
    out["fig11_loo"] = {"name": f"ablation_{aircraft}_fig11_loo", "base": str(scen / "combined.yaml"), "set": fixed,
                        "cases": [{"label": SEP.join(("without", k)), "set": {"controller": off}}
                                  for k, off in one_off(goal).items()]}
    # Figure 11 as the UAV would fly it with GNSS-grade position (the held-out noise family's level)
    out["fig11_nav"] = {"name": f"ablation_{aircraft}_fig11_nav", "base": str(scen / "combined.yaml"),
                        "set": {**fixed, "navigation": {"position_noise_m": NAV_NOISE_M, "seed": 1}},
                        "cases": [{"label": SEP.join(("own-position noise", c)), "set": {"controller": ctrl}}
                                  for c, ctrl in ((GOAL_SCENARIO, goal), *((lab, dict(t["controller"]))
                                                  for lab, t in tuned.items() if lab in (LINEAR, LINEAR_WIND)))]}
    held_base, common, held = _heldout_cases(aircraft, seeds)
    rows = {**{lab: dict(t["controller"]) for lab, t in tuned.items()}, GOAL_SCENARIO: goal_controller()}
    common_set: dict[str, Any] = {**common, **fixed}
    out["heldout"] = {"name": f"ablation_{aircraft}_heldout", "base": str(held_base), "set": common_set,
                      "cases": [{"label": SEP.join((lab, c)), "set": {**s, "controller": ctrl}}
                                for lab, s in held for c, ctrl in rows.items()]}
    # its own sweep (and CSV) so that an earlier held-out CSV resumes unchanged; its rows are
    # rendered as one more held-out family ("section" is read by fly, not by the sweep)
    out["heldout_nav"] = {"name": f"ablation_{aircraft}_heldout_nav", "base": str(held_base), "set": common_set,
                          "section": "heldout",
                          "cases": [{"label": SEP.join((lab, c)), "set": {**s, "controller": ctrl}}
                                    for lab, s in nav_cases(seeds) for c, ctrl in rows.items()]}
    if like is not None:  # every tuned row's held-out families on the point mass like the aircraft too
        for key in ("heldout", "heldout_nav"):
            out[f"{key}_pm"] = {**out[key], "name": f"ablation_{aircraft}_{key}_pm", "section": "heldout_pm",
                                "set": {**common_set, **like}}
    return out


def indicator_runs(aircraft: str, sweeps: Mapping[str, Mapping[str, Any]], work: Path) -> pd.DataFrame:
    """Figure 11 with the paper's gains and each escape set, and the shipped escape set, on JSBSim
    and on the point mass like the aircraft (the ``fig11`` and ``fig11_pm`` sweeps' rows): what
    each time series shows of the trap and of what the point mass lacks
    (:func:`harness.report.plant.fidelity.indicators`). Kept in ``work`` by run id, so a resumed
    report flies only the rows that changed."""
    import math

    from harness import api
    from harness.report.plant.fidelity import indicators
    from harness.sweep import expand, sweep_from_dict

    csv = work / f"ablation_{aircraft}_indicators.csv"
    old = pd.read_csv(csv) if csv.exists() else pd.DataFrame(columns=["run_id"])
    rows = []
    for section in ("fig11", "fig11_pm"):
        if section not in sweeps:
            continue
        data = dict(sweeps[section])
        data["cases"] = [c for c in data["cases"] if not str(c["label"]).startswith("tuned" + SEP)]
        for r in expand(sweep_from_dict(data, name=str(data["name"]))):
            hit = old[old["run_id"] == r.run_id]
            if not hit.empty:
                rows.append(hit.iloc[0].to_dict())
                continue
            sc = r.scenario
            res = api.run(sc)
            ts = {c: res.column(c) for c in ("time_s", "airspeed_setpoint_mps", "heading_offset_deg", "beta_deg",
                                             "alpha_deg", "throttle")}
            end = sc.metrics.window_end_s if sc.metrics.window_end_s is not None else math.inf
            rows.append({"run_id": r.run_id, "section": section, "label": r.label,
                         **indicators(ts, (sc.metrics.window_start_s, end), sc.limits.airspeed_max_mps)})
    df = pd.DataFrame(rows)
    write_text(csv, df.to_csv(index=False))
    df.insert(0, "aircraft", aircraft)
    return df


def nav_cases(seeds: int) -> list[tuple[str, dict[str, Any]]]:
    """The held-out base flown with :data:`NAV_NOISE_M` of own-position noise (``navigation:``,
    at the controller rate, no latency), one case per noise seed 1..``seeds``."""
    return [(SEP.join((NAV_FAMILY, f"{NAV_NOISE_M:g} m, seed {k}", str(k))),
             {"navigation": {"position_noise_m": NAV_NOISE_M, "seed": k}}) for k in range(1, seeds + 1)]


def point_mass_like(aircraft: str) -> dict[str, Any] | None:
    """``backend: {type: point_mass, like: <aircraft>}`` if this tree's point mass takes ``like``
    (the aircraft's measured inner loops), else None (the page says the rows are missing)."""
    from harness.config import ScenarioError, scenario_from_dict

    like = {"backend": {"type": "point_mass", "like": aircraft}}
    try:
        scenario_from_dict({**like, "aircraft": aircraft})
    except ScenarioError:
        return None
    return like


def _paper_controller() -> dict[str, Any]:
    from harness.config import read_yaml

    return dict(read_yaml(project_root() / "scenarios" / "combined.yaml")["controller"])


def _dotted(escapes: Mapping[str, Any]) -> dict[str, Any]:
    return {f"controller.{k}": v for k, v in escapes.items()}


def fly(aircraft: str, sweeps: Mapping[str, Mapping[str, Any]], work: Path, workers: int) -> tuple[pd.DataFrame, int]:
    """Run every sweep (resumable CSVs under ``work``); one frame with aircraft and section, and
    the number of runs this call flew."""
    from harness.sweep import expand, run_sweep, sweep_from_dict

    frames = []
    ran = 0
    for section, data in sweeps.items():
        data = dict(data)
        section = str(data.pop("section", section))
        sw = sweep_from_dict(data, name=str(data["name"]))
        runs = expand(sw)
        csv = work / f"{data['name']}.csv"
        ids = {r.run_id for r in runs}
        # a CSV that holds every run is not flown again (nor reopened: a newer tree may log more
        # columns, which would refuse the resume of a sweep that has nothing left to run)
        if not (csv.exists() and ids <= set(pd.read_csv(csv, usecols=["run_id"])["run_id"])):
            res = run_sweep(sw, csv, workers=workers, resume=csv.exists(), runs=runs)
            if res.interrupted or res.missing:
                raise KeyboardInterrupt
            ran += res.ran
        df = pd.read_csv(csv)
        df = df[df["run_id"].isin(ids)].copy()
        df.insert(0, "section", section)
        df.insert(0, "aircraft", aircraft)
        frames.append(df)
    return pd.concat(frames, ignore_index=True), ran


def build(out: Path, work: Path, workers: int, trials: int, seeds: int) -> Path:
    from harness.core.aircraft import aircraft_names
    from harness.report.ablation.render import write

    work.mkdir(parents=True, exist_ok=True)
    tuned: dict[str, dict[str, dict[str, Any]]] = {}
    frames = []
    indicator_frames = []
    # wall time per phase, summed over the invocations that flew something in it (a resumed
    # report adds the time of what it flew, a re-render nothing: the page states what the runs cost)
    timing_file = work / "timing.json"
    timing: dict[str, float] = json.loads(timing_file.read_text()) if timing_file.exists() else {}

    def record(phase: str, t: float, ran: int) -> None:
        if ran:
            timing[phase] = timing.get(phase, 0.0) + time.perf_counter() - t
            timing_file.write_text(json.dumps(timing, indent=1) + "\n")

    goal = goal_budget()
    goal["in_sample"] = {}
    training = training_flights()
    for aircraft in aircraft_names():
        t = time.perf_counter()
        tuned[aircraft], ran = tune_all(aircraft, work, trials, workers)
        record(f"{aircraft} tunes", t, ran)
        t = time.perf_counter()
        sweeps = plan(aircraft, tuned[aircraft], seeds)
        goal["in_sample"][aircraft] = in_sample(sweeps, training)
        df, ran = fly(aircraft, sweeps, work, workers)
        frames.append(df)
        record(f"{aircraft} runs", t, ran)
        indicator_frames.append(indicator_runs(aircraft, sweeps, work))
    budget = {"trials": trials, "turbulence_seeds": seeds, "workers": workers, "wall_s": sum(timing.values()),
              "phases_s": timing, "heading_limit_deg": HEADING_LIMIT_DEG, "lateral_limit_mps": LATERAL_LIMIT_MPS,
              "goal": goal}
    df = pd.concat(frames, ignore_index=True)
    df.attrs["leader_speed_mps"] = _leader_speed()
    df.attrs["indicators"] = pd.concat(indicator_frames, ignore_index=True)
    return write(df, tuned, budget, out, escape_sets(), goal_controller())


def _leader_speed() -> float:
    """The tracked point's final speed in the goal scenario [m/s] (the settling offset's V_L)."""
    from harness.config import load_scenario

    return load_scenario(project_root() / "scenarios" / f"{GOAL_SCENARIO}.yaml").leader.speed.final_mps


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.report.ablation", description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=project_root() / "docs" / "reproduction")
    p.add_argument("--work", type=Path, default=Path("runs") / "ablation")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--trials", type=int, default=TRIALS)
    p.add_argument("--seeds", type=int, default=TURBULENCE_SEEDS)
    args = p.parse_args(argv)
    try:
        md = build(args.out, args.work, args.workers, args.trials, args.seeds)
    except KeyboardInterrupt:
        print("interrupted: the finished runs and trials are kept under --work; run again to resume",
              file=sys.stderr)
        return 130
    print(f"wrote {md}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
