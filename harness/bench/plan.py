"""What the race flies: each tuned entry's tune, and every evaluation run.

Pure planning, nothing flies here. :func:`entry_tune` turns an entry into an ``aapf-tune``
:class:`~harness.tune.spec.Tune` with the suite's one budget and training cases (flown on every
aircraft: one gain set per entry for all of them, as the paper states one set for its UAV).
:func:`evaluation_runs` lists the runs of the evaluation: every entry on every training case
(split ``train``, shown as such, never a result) and every test case (``nominal``), the
robustness samples and the sensing levels on their cases.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.bench.suite import SEP, Entry, FlightCase, Suite, SuiteError
from harness.config import ScenarioError, scenario_from_dict
from harness.sweep.expand import RunSpec, run_id_for
from harness.tune.spec import Tune, TuneError, tune_from_dict

CONTROLLER = "controller."
NOMINAL = "nominal"


def _registered_tuning(ctype: str, name: str, entry: str) -> Any:
    from harness.controllers import controller_tunings

    try:
        tunings = controller_tunings(ctype)
    except ValueError as err:
        raise SuiteError(f"entries ({entry}): controller.type: {err}") from None
    for t in tunings:
        if t.name == name:
            return t
    raise SuiteError(f"entries ({entry}): tuning: not a tuning of {ctype} ({', '.join(t.name for t in tunings)}), "
                     f"got {name!r}")


def entry_search(entry: Entry) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
    """``(fixed controller, space, start)`` of a tuned entry, dotted paths under ``controller.``:
    the registered ``tuning``'s (its fixed keys, ranges and start), then the entry's own."""
    fixed = dict(entry.controller)
    space: dict[str, Any] = {}
    start: dict[str, Any] = {}
    if entry.tuning is not None:
        t = _registered_tuning(str(entry.controller["type"]), entry.tuning, entry.name)
        fixed = {**dict(t.fixed), **fixed}
        space = {CONTROLLER + k: {"min": lo, "max": hi, "scale": sc} for k, (lo, hi, sc) in t.ranges.items()}
        start = {CONTROLLER + k: v for k, v in t.start.items()}
    space.update({k: v.model_dump(exclude_defaults=True) for k, v in entry.space.items()})
    start.update(entry.start)
    for k in space:
        if not k.startswith(CONTROLLER):
            raise SuiteError(f"entries ({entry.name}): space.{k}: an entry tunes its controller's keys only "
                             f"(paths under controller.)")
    return fixed, space, start


def entry_tune(suite: Suite, entry: Entry, trials: int | None = None) -> Tune:
    """The tune of a tuned entry: the suite's budget and training cases on every aircraft."""
    fixed, space, start = entry_search(entry)
    tr = suite.spec.training
    b = suite.spec.budget
    cases = [{"label": f"{c.label}, {ac}", "set": {**c.set_, "aircraft": ac}}
             for c in tr.cases for ac in suite.spec.aircraft]
    name = f"{suite.name}_{entry.name}"
    data: dict[str, Any] = {"name": name, "description": f"{entry.title} in the race {suite.name}",
            "controller": fixed, "space": space, "start": start,
            "training": {"base": tr.base, "set": {**tr.set_, "expect": {}, "expect_for": {}}, "cases": cases,
                         "seeds": list(tr.seeds)},
            "objective": b.objective.model_dump(), "sampler": b.sampler.model_dump(), "pruner": b.pruner.model_dump(),
            "trials": b.trials if trials is None else trials}
    try:
        return tune_from_dict(data, root=suite.root, name=name, path=suite.path)
    except TuneError as err:
        raise SuiteError(f"entries ({entry.name}): {err}") from None


def check_information(suite: Suite) -> None:
    """Each entry's declared ``information`` is what its controller is given: the wind
    estimate where its ``wind_correction`` is (or may be searched to) anything but ``none``
    or it reads the wind's crab (``crab_correction``), the flight-path pitch where its
    ``pitch_reference`` is ``flight_path``; a policy's is its ``information`` (the estimates in its
    observation: harness/controllers/policy.py)."""
    for e in suite.entries:
        fixed, space, _ = entry_search(e) if e.untuned is None else (dict(e.controller), {}, {})
        try:
            config = scenario_from_dict({**suite.train[0].raw, "controller": fixed}).controller
        except ScenarioError as err:
            raise SuiteError(f"entries ({e.name}): {err}") from None
        declared = getattr(config, "information", None)  # a policy: the estimates its observation holds
        if isinstance(declared, str):
            if declared != e.information:
                raise SuiteError(f"entries ({e.name}): information: its policy's observation holds {declared!r} "
                                 f"(wind_estimate, alpha_estimate), got {e.information!r}")
            continue
        wind = {getattr(config, "wind_correction", "none")}
        if getattr(config, "crab_correction", False) is True:  # the UAV's heading less its course: the wind's crab
            wind = {"crab"}
        if CONTROLLER + "wind_correction" in space:
            wind = set(space[CONTROLLER + "wind_correction"].get("choices", ()))
        pitch = {getattr(config, "pitch_reference", "attitude")}
        if CONTROLLER + "pitch_reference" in space:
            pitch = set(space[CONTROLLER + "pitch_reference"].get("choices", ()))
        if len(wind - {"none"}) not in (0, len(wind)) or len(pitch) > 1:
            raise SuiteError(f"entries ({e.name}): its space mixes information levels (searching "
                             f"wind_correction between none and an estimate, or pitch_reference); fix them")
        parts = (["wind_triangle"] if wind - {"none"} else []) + (["flight_path"] if "flight_path" in pitch else [])
        actual = "+".join(parts) or "none"
        if actual != e.information:
            raise SuiteError(f"entries ({e.name}): information: its controller is given {actual!r}, "
                             f"got {e.information!r}")


def controller_for(entry: Entry, params: Mapping[str, Any]) -> dict[str, Any]:
    """The controller mapping an entry flies with a tune's ``params`` (dotted paths)."""
    fixed = entry_search(entry)[0] if entry.untuned is None else dict(entry.controller)
    out = dict(fixed)
    for k, v in params.items():
        out[k.removeprefix(CONTROLLER)] = v
    return out


def perturbed(controller: Mapping[str, Any], keys: Sequence[str], spread: float, seed: int, sample: int,
              ) -> dict[str, Any]:
    """``controller`` with each numeric value of ``keys`` times its own factor from
    U[1 - spread, 1 + spread]; the draw of a key depends on (seed, sample, key name) alone,
    so every entry's gain of one name gets the same factor in one sample (a paired design)."""
    out = dict(controller)
    for k in keys:
        v = out.get(k)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        rng = np.random.default_rng([seed, sample, zlib.crc32(k.encode())])
        factor = float(rng.uniform(1.0 - spread, 1.0 + spread))
        out[k] = round(v * factor) if isinstance(v, int) else float(v) * factor
    return out


def gain_keys(entry: Entry) -> tuple[str, ...]:
    """The numbers an entry's robustness samples scale: its searched keys (a tuned entry) or
    its registered tuning's keys present in its controller (an untuned one)."""
    if entry.untuned is None:
        _, space, _ = entry_search(entry)
        return tuple(k.removeprefix(CONTROLLER) for k, p in space.items() if "choices" not in p)
    from harness.controllers import controller_tunings

    keys: list[str] = []
    for t in controller_tunings(str(entry.controller["type"])):
        keys += [k for k in t.ranges if k in entry.controller and k not in keys]
    return tuple(keys)


@dataclass(frozen=True)
class BenchRun:
    """One evaluation run's labels (the leaderboard's row keys) and its run spec."""

    entry: str
    aircraft: str
    split: str
    family: str
    case: str
    seed: int
    condition: str
    spec: RunSpec


def _label(*parts: Any) -> str:
    return SEP.join(str(p) for p in parts)


def evaluation_runs(suite: Suite, controllers: Mapping[str, Mapping[str, Any]]) -> list[BenchRun]:
    """Every run of the evaluation, in a fixed order: entry, then case, then condition.
    ``controllers``: the controller mapping each entry flies (tuned or brought)."""
    spec = suite.spec
    robust = set(spec.robustness.cases)
    sensing = set(spec.sensing.cases)
    runs: list[BenchRun] = []

    def add(e: Entry, c: FlightCase, condition: str, ctrl: Mapping[str, Any], extra: Mapping[str, Any]) -> None:
        label = _label(e.name, c.aircraft, c.split, c.family or "-", c.label, c.seed, condition)
        raw = {**c.raw, **extra, "controller": dict(ctrl)}
        try:
            scenario = scenario_from_dict(raw)
        except ScenarioError as err:
            raise SuiteError(f"entries ({e.name}): {c.label} ({c.aircraft}, {condition}): {err}") from None
        rs = RunSpec(index=len(runs), run_id=run_id_for(label, scenario), label=label, params={},
                     scenario=scenario, where=f"run {label!r}")
        runs.append(BenchRun(e.name, c.aircraft, c.split, c.family or "-", c.label, c.seed, condition, rs))

    for e in suite.entries:
        ctrl = controllers[e.name]
        keys = gain_keys(e)
        for c in suite.train:
            add(e, c, NOMINAL, ctrl, {})
        for c in suite.test:
            add(e, c, NOMINAL, ctrl, {})
            key = f"{c.family}/{c.label}"
            if key in robust:
                for k in range(spec.robustness.samples):
                    add(e, c, f"gains {k}", perturbed(ctrl, keys, spec.robustness.spread, spec.robustness.seed, k),
                        {})
            if key in sensing:
                for level in spec.sensing.levels_m:
                    for s in spec.sensing.seeds:
                        nav = {**dict(c.raw.get("navigation") or {}), "position_noise_m": level, "seed": s}
                        add(e, c, f"noise {level:g} m, seed {s}", ctrl, {"navigation": nav})
    return runs


def penalised(value: float, failure_value: float) -> float:
    """A run's figure for ranking: clipped at the objective's ``failure_value``, which a
    failed or non-finite run counts (as in the tuning objective)."""
    return failure_value if not math.isfinite(value) else min(value, failure_value)
