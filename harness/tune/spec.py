"""The tune file format: the validated model of a tune file and of its training set.

A tune file names the controller (its fixed keys), the search space (dotted paths as for
``aapf-run --set``, with ranges and log scales), the training cases (a base scenario, cases,
seeds) and the objective over them. Bad input is one line naming the field and the value
(:class:`TuneError`), checked before anything flies: every training case is validated as a
scenario with the start gains and with each end of every range.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from harness.backends.seeds import SEED_MAX
from harness.config import ScenarioError, apply_overrides, scenario_from_dict
from harness.config.scenario import Scenario
from harness.core.paths import name_error
from harness.metrics.keys import is_summary_key
from harness.sweep.spec import (
    Case,
    RandomParam,
    SpecError,
    _check_path,
    _check_paths,
    _Model,
    _Stated,
    read_spec,
    validate_spec,
)

SAMPLERS = ("tpe", "cmaes", "random")
PRUNERS = ("median", "none")


TuneError = SpecError  # bad tune input: the one error type of every study file (harness.sweep.spec)


class Training(_Model):
    """The training cases: ``base`` scenario x ``cases`` x ``seeds``, ``set`` applied to all."""

    base: str = Field(min_length=1)
    set_: dict[str, Any] = Field(default_factory=dict, alias="set")
    cases: tuple[Case, ...] = Field(min_length=1)
    seeds: tuple[int, ...] = (0,)

    @field_validator("set_")
    @classmethod
    def _keys(cls, v):
        return _check_paths(v)

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if not v:
            raise ValueError("needs at least one seed")
        if any(not 0 <= s <= SEED_MAX for s in v) or len(set(v)) != len(v):
            raise ValueError(f"must be distinct integers within 0..{SEED_MAX}")
        if len(v) > 1000:
            raise ValueError("at most 1000 seeds")
        return v

    @model_validator(mode="after")
    def _labels(self) -> Training:
        seen: set[str] = set()
        for i, c in enumerate(self.cases):
            if c.label in seen:
                raise _Stated(f"cases.{i}.label: repeats an earlier label, got {c.label!r}")
            seen.add(c.label)
        return self


class Objective(_Model):
    """``mean(m) + worst_weight * max(m) + sum_k effort[k] * mean(effort metric k)`` over the
    cases, ``m`` the ``metric`` of each case clipped at ``failure_value``; a diverged or failed
    case counts ``failure_value`` (and so does every case after it: it is not flown)."""

    metric: str = "rms_error_3d_m"
    worst_weight: float = Field(default=0.5, ge=0, le=1000, allow_inf_nan=False)
    effort: dict[str, float] = Field(default_factory=dict)
    failure_value: float = Field(default=100.0, gt=0, le=1e6, allow_inf_nan=False)

    @field_validator("metric")
    @classmethod
    def _metric(cls, v: str) -> str:
        if not is_summary_key(v):
            raise ValueError("not a summary figure (see docs/metrics.md)")
        return v

    @field_validator("effort")
    @classmethod
    def _effort(cls, v: dict[str, float]) -> dict[str, float]:
        for k, w in v.items():
            if not is_summary_key(k):
                raise _Stated(f"effort.{k}: not a summary figure (see docs/metrics.md)")
            if not 0 <= w <= 1000:
                raise _Stated(f"effort.{k}: weight must be within 0..1000, got {w!r}")
        return v


class SamplerSpec(_Model):
    type: Literal[SAMPLERS] = "tpe"  # type: ignore[valid-type]
    seed: int = Field(default=0, ge=0, le=2**31 - 1)  # numpy takes seed + worker below 2^32
    startup_trials: int = Field(default=10, ge=0, le=100_000)  # TPE's random start; ignored by the others


class PrunerSpec(_Model):
    """``median``: stop a trial whose running mean after ``warmup_cases`` cases is worse than
    the median of the earlier trials at the same case (after ``startup_trials`` trials)."""

    type: Literal[PRUNERS] = "median"  # type: ignore[valid-type]
    startup_trials: int = Field(default=5, ge=0, le=100_000)
    warmup_cases: int = Field(default=1, ge=0, le=100_000)


class TuneSpec(_Model):
    name: str | None = None
    description: str = ""
    aircraft: str | None = None  # set in every training case (None: the base scenario's)
    controller: dict[str, Any] = Field(default_factory=dict)  # fixed keys, e.g. type, x_form
    space: dict[str, RandomParam]
    start: dict[str, Any] = Field(default_factory=dict)  # the first trial, by space path
    training: Training | str
    objective: Objective = Objective()
    sampler: SamplerSpec = SamplerSpec()
    pruner: PrunerSpec = PrunerSpec()
    trials: int = Field(default=40, ge=1, le=100_000)

    @field_validator("space")
    @classmethod
    def _space(cls, v):
        if not v:
            raise ValueError("must name at least one parameter")
        return _check_paths(v)

    @model_validator(mode="after")
    def _start(self) -> TuneSpec:
        for k, value in self.start.items():
            _check_path(k)
            if k not in self.space:
                close = difflib.get_close_matches(k, list(self.space), n=1, cutoff=0.6)
                hint = f" (did you mean {close[0]}?)" if close else f" (one of {', '.join(self.space)})"
                raise _Stated(f"start.{k}: not a path of space{hint}")
            p = self.space[k]
            if p.choices is not None:
                if value not in p.choices:
                    raise _Stated(f"start.{k}: not one of the choices, got {value!r}")
            elif not (isinstance(value, (int, float)) and p.min <= value <= p.max):  # type: ignore[operator]
                raise _Stated(f"start.{k}: outside {p.min:g}..{p.max:g}, got {value!r}")
        return self


@dataclass(frozen=True)
class TrainCase:
    """One training case: its label and its raw scenario (before the trial's parameters)."""

    label: str
    raw: dict[str, Any]


@dataclass(frozen=True)
class Tune:
    spec: TuneSpec
    name: str
    cases: tuple[TrainCase, ...]
    path: Path | None = None
    notes: tuple[str, ...] = ()  # what the fixed keys did beyond setting values (a controller.type switch)

    def raw_for(self, case: TrainCase, params: Mapping[str, Any]) -> dict[str, Any]:
        """The raw scenario of ``case`` with the trial's ``params`` (dotted paths) applied."""
        return apply_overrides(case.raw, list(params.items()))

    def scenario_for(self, case: TrainCase, params: Mapping[str, Any]) -> Scenario:
        return scenario_from_dict(self.raw_for(case, params))

    def start_params(self) -> dict[str, Any]:
        """The start point (``start``), the middle of a range (geometric for log) or the first
        choice for a parameter it leaves out."""
        out: dict[str, Any] = {}
        for k, p in self.spec.space.items():
            if k in self.spec.start:
                out[k] = self.spec.start[k]
            elif p.choices is not None:
                out[k] = p.choices[0]
            else:
                mid = (p.min * p.max) ** 0.5 if p.scale == "log" else 0.5 * (p.min + p.max)  # type: ignore[operator]
                out[k] = round(mid) if p.integer else mid
        return out


def _training(spec: TuneSpec, root: Path) -> tuple[Training, Path]:
    if isinstance(spec.training, Training):
        return spec.training, root
    path = Path(spec.training).expanduser()
    path = path if path.is_absolute() else root / path
    try:
        data = read_spec(path, "training file")
    except SpecError as err:
        raise SpecError(f"training: {err}") from None
    return validate_spec(Training, data, "training file", where=f"training ({spec.training}): "), path.parent


def tune_from_dict(data: Any, root: str | Path | None = None, name: str | None = None,
                   path: Path | None = None) -> Tune:
    """Validate a tune file given as a mapping; relative paths are taken from ``root``."""
    spec = validate_spec(TuneSpec, data, "tune file")
    final = spec.name or name or "tune"
    if (problem := name_error(final)) is not None:  # it becomes runs/tune/<name> and the study's name
        raise TuneError(problem)
    root = Path.cwd() if root is None else Path(root)
    training, troot = _training(spec, root)
    base = Path(training.base).expanduser()
    base = base if base.is_absolute() else troot / base
    try:
        base_raw = read_spec(base, "scenario")
    except SpecError:
        raise TuneError(f"training.base: no such scenario file (relative to {troot}), got {training.base!r}") from None
    fixed: list[tuple[str, Any]] = list(training.set_.items())
    if spec.aircraft is not None:
        fixed.append(("aircraft", spec.aircraft))
    if spec.controller:
        fixed.append(("controller", dict(spec.controller)))
    cases = []
    notes: list[str] = []
    try:
        common = apply_overrides(base_raw, fixed, notes)
    except ScenarioError as err:
        raise TuneError(f"training.set: {err}") from None
    for case in training.cases:
        for seed in training.seeds:
            label = case.label if len(training.seeds) == 1 else f"{case.label} / seed {seed}"
            try:
                raw = apply_overrides(common, [*case.set_.items(), ("seed", seed)], notes)
            except ScenarioError as err:
                raise TuneError(f"training.cases ({case.label}): {err}") from None
            raw.setdefault("name", base.stem)
            cases.append(TrainCase(label=label, raw=raw))
    tune = Tune(spec=spec, name=final, cases=tuple(cases), path=path,
                notes=tuple(dict.fromkeys(notes)))
    _check_flyable(tune)
    return tune


def _check_flyable(tune: Tune) -> None:
    """Every case is a valid scenario at the start point and at each end of every range
    (a misspelt path is an unknown key of the scenario, caught here, not in trial 20)."""
    start = tune.start_params()
    probes = [("start", start)]
    for k, p in tune.spec.space.items():
        ends = p.choices if p.choices is not None else (p.min, p.max)
        probes += [(f"space.{k}", {**start, k: v}) for v in ends]
    for where, params in probes:
        for case in tune.cases:
            try:
                tune.scenario_for(case, params)
            except ScenarioError as err:
                raise TuneError(f"{_owner(tune, where, str(err))}: training case {case.label!r}: {err}") from None
            if where != "start":
                break  # the ranges: one case is enough to catch a bad path or value


def _owner(tune: Tune, where: str, message: str) -> str:
    """The key of the tune file that a scenario error is about: every probe sets every path of
    ``space``, so a misspelt path fails each probe, and is named by its own key (``space.<path>``,
    or ``start.<path>`` for a start value), not by the probe that met it first."""
    field = message.split(":", 1)[0]
    for k in tune.spec.space:
        if field == k or field.startswith(k + "."):
            return f"start.{k}" if where == "start" and k in tune.spec.start else f"space.{k}"
    return where


def load_tune(path: str | Path) -> Tune:
    """Read and validate a tune file; relative paths are taken from the tune file's folder."""
    path = Path(path)
    data = read_spec(path, "tune file")
    return tune_from_dict(data, root=path.parent, name=path.stem, path=path)
