"""Expansion: a sweep into its runs (cases, grid, Latin-hypercube random), each validated up front; the CSV columns."""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import random as _random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.config import (
    Scenario,
    ScenarioError,
    apply_overrides,
    read_yaml,
    scenario_from_dict,
)
from harness.sweep.spec import (
    HEADLINE,
    ID_COLUMNS,
    META_COLUMNS,
    RUN_ID_CHARS,
    TAIL_COLUMNS,
    RandomParam,
    RandomSpec,
    Sweep,
    SweepError,
    SweepSpec,
    load_sweep,
    sweep_from_dict,
)

# --- expansion ---------------------------------------------------------------------------


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep, validated: what varies, and the scenario it gives."""

    index: int  # position in the expansion (the CSV is sorted by it once complete)
    run_id: str
    label: str
    params: Mapping[str, Any]  # the varied parameters of this run, dotted path -> value
    scenario: Scenario
    where: str  # how to name this run in a message: "case 'P 1a'", "run 3 (gamma=1)"
    notes: tuple[str, ...] = ()  # what its overrides did beyond setting values (a controller.type switch)


def run_id_for(label: str, scenario: Scenario) -> str:
    """``sha256({"label": label, "scenario": scenario.hash()})``, first 16 hex digits.

    The scenario hash covers the whole validated scenario (defaults filled in), so the id
    changes when anything that changes the flight changes, and only then (plus the label).
    """
    text = json.dumps({"label": label, "scenario": scenario.hash()}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:RUN_ID_CHARS]


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, (int, str)):
        return str(v)
    return json.dumps(v, separators=(",", ":"), sort_keys=True, default=str)


def _short_names(paths: Sequence[str]) -> dict[str, str]:
    """The last component of each path, or the whole path where last components collide."""
    last = [p.rsplit(".", 1)[-1] for p in paths]
    return {p: (s if last.count(s) == 1 else p) for p, s in zip(paths, last, strict=False)}


def _grid_rows(grid: Mapping[str, list[Any]]) -> list[dict[str, Any]]:
    """Cartesian product in file order, the last key varying fastest."""
    keys = list(grid)
    return [dict(zip(keys, combo, strict=False)) for combo in itertools.product(*(grid[k] for k in keys))]


def _permutation(rng: _random.Random, n: int) -> list[int]:
    # Fisher-Yates on rng.random() alone: Python guarantees random() per seed across versions,
    # not shuffle() or randrange(), so the samples (and run ids) are the same everywhere.
    perm = list(range(n))
    for i in range(n - 1, 0, -1):
        j = min(int(rng.random() * (i + 1)), i)
        perm[i], perm[j] = perm[j], perm[i]
    return perm


def _unit_samples(spec: RandomSpec) -> list[list[float]]:
    """``n`` rows of uniform [0, 1) numbers, one per parameter (file order)."""
    rng = _random.Random(spec.seed)
    d = len(spec.params)
    if spec.method == "uniform":
        return [[rng.random() for _ in range(d)] for _ in range(spec.n)]
    cols = []
    for _ in range(d):  # Latin hypercube: one sample in each of n strata per parameter
        perm = _permutation(rng, spec.n)
        cols.append([(perm[i] + rng.random()) / spec.n for i in range(spec.n)])
    return [[cols[j][i] for j in range(d)] for i in range(spec.n)]


def _map_sample(p: RandomParam, u: float) -> Any:
    if p.choices is not None:
        return p.choices[min(int(u * len(p.choices)), len(p.choices) - 1)]
    assert p.min is not None and p.max is not None  # the model requires both without choices
    lo, hi = float(p.min), float(p.max)
    if p.integer:
        if p.scale == "log":
            v = math.exp(math.log(lo) + u * (math.log(hi + 1) - math.log(lo)))
        else:
            v = lo + u * (hi - lo + 1)
        return int(min(max(math.floor(v), lo), hi))
    if p.scale == "log":
        return math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo))) if hi > lo else lo
    return lo + u * (hi - lo)


def _random_rows(spec: RandomSpec | None) -> list[dict[str, Any]]:
    if spec is None:
        return [{}]
    keys = list(spec.params)
    return [{k: _map_sample(spec.params[k], u) for k, u in zip(keys, row, strict=False)} for row in _unit_samples(spec)]


def _as_sweep(sweep: Sweep | SweepSpec | Mapping | str | Path) -> Sweep:
    if isinstance(sweep, Sweep):
        return sweep
    if isinstance(sweep, (str, Path)):
        return load_sweep(sweep)
    if isinstance(sweep, SweepSpec):
        return sweep_from_dict(sweep.model_dump(by_alias=True))
    return sweep_from_dict(sweep)


def expand(sweep: Sweep | Mapping | str | Path) -> list[RunSpec]:
    """Every run of the sweep, each validated as a scenario; raises :class:`SweepError` on the first bad one.

    Combination rule: runs = cases x grid x random (cartesian product; an absent block counts
    as one empty row), in that nesting order (cases outermost, random samples innermost).
    Overrides apply in order base file < ``set`` < the case < the grid point < the sample.
    """
    sw = _as_sweep(sweep)
    spec = sw.spec
    try:
        raw = read_yaml(sw.base_path)
    except ScenarioError as err:
        raise SweepError(f"base: {err}") from None
    raw.setdefault("name", sw.base_path.stem)
    cases: list[tuple[str | None, dict[str, Any]]] = [(c.label, dict(c.set_)) for c in spec.cases] or [(None, {})]
    grid_rows = _grid_rows(spec.grid) if spec.grid else [{}]
    random_rows = _random_rows(spec.random)
    varied = list(dict.fromkeys([k for c in spec.cases for k in c.set_] + list(spec.grid)
                                + (list(spec.random.params) if spec.random else [])))
    short = _short_names(varied)
    runs: list[RunSpec] = []
    errors: list[str] = []
    ids: dict[str, str] = {}
    for index, ((label, cset), g, r) in enumerate(itertools.product(cases, grid_rows, random_rows)):
        params = {**cset, **g, **r}
        auto = " ".join(f"{short[k]}={_fmt(v)}" for k, v in {**g, **r}.items())
        where = (f"case {label!r}" if label is not None else f"run {index}") + (f" ({auto})" if auto else "")
        if label is None:
            label = " ".join(f"{short[k]}={_fmt(v)}" for k, v in params.items()) or sw.name
        notes: list[str] = []
        try:
            scenario = scenario_from_dict(apply_overrides(raw, list(spec.set_.items()) + list(params.items()), notes))
        except ScenarioError as err:
            errors.append(f"{where}: {err}")
            continue
        run_id = run_id_for(label, scenario)
        if run_id in ids:
            errors.append(f"{where}: the same run as {ids[run_id]} (same label and scenario)")
            continue
        ids[run_id] = where
        runs.append(RunSpec(index=index, run_id=run_id, label=label, params=params, scenario=scenario, where=where,
                            notes=tuple(notes)))
    if errors:
        total = len(runs) + len(errors)
        more = f" ({len(errors)} of {total} runs invalid)" if len(errors) > 1 else ""
        raise SweepError(errors[0] + more)
    return runs


def run_notes(runs: Sequence[RunSpec]) -> list[str]:
    """The runs' notes, each once (a ``controller.type`` grid switches the type in many runs)."""
    return list(dict.fromkeys(n for r in runs for n in r.notes))


def varied_paths(runs: Sequence[RunSpec]) -> list[str]:
    return list(dict.fromkeys(k for r in runs for k in r.params))


def columns_for(runs: Sequence[RunSpec]) -> list[str]:
    """The CSV header: fixed for the whole sweep, before anything runs."""
    from harness.metrics.keys import summary_keys

    n_events = max((len(r.scenario.gust_event_times_s()) for r in runs), default=0)
    figures = summary_keys(n_events)
    ordered = [k for k in HEADLINE if k in figures] + sorted(figures - set(HEADLINE))
    params = varied_paths(runs)
    clash = set(params) & set(ID_COLUMNS + META_COLUMNS + TAIL_COLUMNS + tuple(ordered))
    if clash:
        raise SweepError(f"{sorted(clash)[0]}: a varied path cannot share a CSV column name")
    return list(ID_COLUMNS) + params + ordered + list(META_COLUMNS) + list(TAIL_COLUMNS)


