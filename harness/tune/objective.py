"""The objective of a tune: fly a trial's gains on every training case, one number back.

Pure of Optuna: :func:`evaluate_params` flies the cases in order and calls ``report(step,
running_value)`` after each, which is where a pruner may stop the trial (it raises). A run
that diverges, errors or cannot be built (a sampled combination a scenario refuses) is a
penalty, never a crash.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from harness.config import ScenarioError
from harness.sweep.worker import BackendSpec, run_one
from harness.tune.spec import Objective, Tune


@dataclass
class CaseResult:
    label: str
    status: str  # ok, diverged, error, skipped (not flown after a failure)
    metric: float  # clipped at failure_value; failure_value when not ok
    effort: dict[str, float] = field(default_factory=dict)
    message: str = ""


def combine(objective: Objective, results: Sequence[CaseResult]) -> float:
    """``mean(m) + worst_weight * max(m) + sum_k w_k * mean(effort_k)``; the effort of a
    failed case is not known and counts nothing (its metric is already the penalty)."""
    m = [r.metric for r in results]
    value = sum(m) / len(m) + objective.worst_weight * max(m)
    for key, w in objective.effort.items():
        vals = [r.effort[key] for r in results if key in r.effort]
        if vals and w:
            value += w * sum(vals) / len(vals)
    return value


def fly_case(tune: Tune, index: int, params: Mapping[str, Any], backend: BackendSpec = None) -> CaseResult:
    obj = tune.spec.objective
    case = tune.cases[index]
    try:
        scenario = tune.scenario_for(case, params)
    except ScenarioError as err:
        return CaseResult(case.label, "error", obj.failure_value, message=str(err))
    out = run_one(scenario, backend)
    value = out["values"].get(obj.metric, math.nan)
    if out["status"] != "ok" or not math.isfinite(value):
        return CaseResult(case.label, out["status"] if out["status"] != "ok" else "error", obj.failure_value,
                          message=out["message"] or f"{obj.metric} is not finite")
    effort = {k: float(out["values"][k]) for k in obj.effort if math.isfinite(out["values"].get(k, math.nan))}
    return CaseResult(case.label, "ok", min(float(value), obj.failure_value), effort)


def evaluate_params(tune: Tune, params: Mapping[str, Any], backend: BackendSpec = None,
                    report: Callable[[int, float], None] | None = None) -> tuple[float, list[CaseResult]]:
    """Fly ``params`` on every training case in order; return the objective and the cases.

    After case ``i`` (from 0), ``report(i, value)`` gets the running objective of the cases
    flown so far, the same formula as the final one. After a failed case the rest are not
    flown and count ``failure_value``: a controller that loses the point once is not one to fly.
    """
    obj = tune.spec.objective
    results: list[CaseResult] = []
    for i in range(len(tune.cases)):
        r = fly_case(tune, i, params, backend)
        results.append(r)
        if r.status != "ok":
            results += [CaseResult(c.label, "skipped", obj.failure_value) for c in tune.cases[i + 1:]]
            break
        if report is not None and i + 1 < len(tune.cases):
            report(i, combine(obj, results))
    return combine(obj, results), results
