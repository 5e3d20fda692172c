"""Held-out evaluation: fly every controller of an evaluation file on cases none was tuned on.

An evaluation file (tunes/<aircraft>/heldout.yaml) names a base scenario, scenario
``families`` (each a list of cases, times ``seeds``) and the ``controllers`` to compare,
each given inline (``controller:``) or taken from a scenario file (``scenario:``, e.g. a
tune's best.yaml or a hand-tuned scenarios/tuned_*.yaml). It becomes one sweep
(harness.sweep: the same runs, CSV and --resume), one row per family x case x seed x
controller, labelled ``family | case | seed | controller``; harness.report.paper.compare turns
the CSVs into the report section.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import Field, field_validator, model_validator

from harness.backends.seeds import SEED_MAX
from harness.core.paths import name_error
from harness.sweep.spec import MAX_RUNS, Case, SweepError, _check_paths, _Model, _Stated, read_spec, validate_spec

SEP = " | "
MAX_SEEDS = 10_000  # seeds of one family


class Family(_Model):
    cases: tuple[Case, ...] = Field(min_length=1)
    seeds: int | tuple[int, ...] = 1  # a count (seeds 0..n-1) or a list; at most MAX_SEEDS

    def seed_list(self) -> tuple[int, ...]:
        return tuple(range(self.seeds)) if isinstance(self.seeds, int) else self.seeds

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if isinstance(v, int) and not 1 <= v <= MAX_SEEDS:
            raise ValueError(f"a count must be within 1..{MAX_SEEDS}")
        if isinstance(v, tuple) and (not v or len(set(v)) != len(v) or min(v) < 0 or max(v) > SEED_MAX):
            raise ValueError(f"must be distinct integers within 0..{SEED_MAX}")
        if isinstance(v, tuple) and len(v) > MAX_SEEDS:
            raise ValueError(f"at most {MAX_SEEDS} seeds")
        return v


class EvalController(_Model):
    label: str = Field(min_length=1)
    controller: dict[str, Any] | None = None
    scenario: str | None = None  # take `controller` from this scenario file
    tuned: bool = False  # a row of aapf-tune (the report marks it)

    @model_validator(mode="after")
    def _one(self) -> EvalController:
        if (self.controller is None) == (self.scenario is None):
            raise _Stated(f"controllers ({self.label}): give exactly one of controller, scenario")
        if SEP.strip() in self.label:
            raise _Stated(f"controllers ({self.label}): a label must not contain {SEP.strip()!r}")
        return self


class EvalSpec(_Model):
    name: str | None = None
    description: str = ""
    aircraft: str
    base: str = Field(min_length=1)
    set_: dict[str, Any] = Field(default_factory=dict, alias="set")
    families: dict[str, Family] = Field(min_length=1)
    controllers: tuple[EvalController, ...] = Field(min_length=1)

    @field_validator("set_")
    @classmethod
    def _keys(cls, v):
        return _check_paths(v)

    @model_validator(mode="after")
    def _labels(self) -> EvalSpec:
        labels = [c.label for c in self.controllers]
        for lab in labels:
            if labels.count(lab) > 1:
                raise _Stated(f"controllers: label repeated, got {lab!r}")
        for fam in self.families.values():
            for c in fam.cases:
                if SEP.strip() in c.label:
                    raise _Stated(f"families: a case label must not contain {SEP.strip()!r}, got {c.label!r}")
        return self


@dataclass(frozen=True)
class Evaluation:
    spec: EvalSpec
    name: str
    path: Path
    controllers: dict[str, dict[str, Any]]  # label -> controller mapping
    sources: dict[str, Path | None]  # label -> the scenario file it came from


def load_evaluation(path: str | Path) -> Evaluation:
    path = Path(path)
    spec = validate_spec(EvalSpec, read_spec(path, "evaluation file"), "evaluation file", where=f"{path}: ")
    controllers: dict[str, dict[str, Any]] = {}
    sources: dict[str, Path | None] = {}
    for c in spec.controllers:
        if c.controller is not None:
            controllers[c.label], sources[c.label] = dict(c.controller), None
            continue
        src = Path(c.scenario).expanduser()  # type: ignore[arg-type]
        src = src if src.is_absolute() else path.parent / src
        try:
            raw = read_spec(src, "scenario")
        except SweepError as err:
            raise SweepError(f"{path}: controllers ({c.label}): scenario: {err}") from None
        if not isinstance(raw.get("controller"), dict):
            raise SweepError(f"{path}: controllers ({c.label}): scenario {c.scenario!r} has no controller mapping")
        controllers[c.label], sources[c.label] = dict(raw["controller"]), src
    name = spec.name or path.stem
    if (problem := name_error(name)) is not None:  # it becomes runs/heldout/<name>.csv
        raise SweepError(f"{path}: {problem}")
    return Evaluation(spec=spec, name=name, path=path, controllers=controllers, sources=sources)


def sweep_dict(ev: Evaluation) -> dict[str, Any]:
    """The evaluation as a sweep file's mapping (base relative to the evaluation file); its
    runs are counted first, and refused beyond the sweep's limit before any is made."""
    count = len(ev.controllers) * sum(len(f.cases) * len(f.seed_list()) for f in ev.spec.families.values())
    if count > MAX_RUNS:
        raise SweepError(f"{ev.path}: families x controllers make {count} runs, more than {MAX_RUNS}")
    cases = []
    for fam_name, fam in ev.spec.families.items():
        for case in fam.cases:
            for seed in fam.seed_list():
                for label, ctrl in ev.controllers.items():
                    cases.append({"label": SEP.join((fam_name, case.label, str(seed), label)),
                                  "set": {**case.set_, "seed": seed, "controller": ctrl}})
    return {"name": ev.name, "description": ev.spec.description, "base": ev.spec.base,
            "set": {"expect": {}, **ev.spec.set_, "aircraft": ev.spec.aircraft}, "cases": cases}


def parse_label(label: str) -> tuple[str, str, int, str]:
    family, case, seed, controller = label.split(SEP, 3)
    return family, case, int(seed), controller


@dataclass
class EvalResult:
    report: Path
    total: int
    failed: int
    interrupted: bool


def evaluate_files(files: Sequence[Path], *, out: Path | None = None, report: Path | None = None,
                   workers: int | None = None, scheduler: str | None = None, resume: bool = False,
                   backend: Any = None, progress: bool = False,
                   write_report: Callable[[list[tuple[Evaluation, Path, set[str]]], Path], Any] | None = None,
                   ) -> EvalResult:
    """Fly every evaluation file (a CSV each, resumable: a complete CSV is not flown again)
    and hand them all to ``write_report`` (the report section,
    :func:`harness.report.paper.compare.write_report`, passed in by the command line: the tuning
    package does not depend on the report)."""
    from harness.sweep import expand, run_sweep, sweep_from_dict

    evals = [load_evaluation(f) for f in files]
    csvs: list[tuple[Evaluation, Path, set[str]]] = []
    total = failed = 0
    interrupted = False
    for ev in evals:
        sw = sweep_from_dict(sweep_dict(ev), root=ev.path.parent, name=ev.name, path=ev.path)
        csv = (out if out is not None else Path("runs") / "heldout") / f"{ev.name}.csv"
        exists = csv.exists() and csv.stat().st_size > 0
        runs = expand(sw)
        # A complete CSV is reused (resume); rows of an earlier version of the file (a tune
        # rerun with a bigger budget changes its best gains, so its run ids) stay in the CSV
        # but are left out of the report, which reads only this evaluation's run ids.
        res = run_sweep(sw, csv, workers=None if scheduler else workers, scheduler=scheduler,
                        resume=resume or exists, backend=backend, progress=progress, runs=runs)
        total += res.total
        failed += res.failed
        if res.interrupted or res.missing:
            interrupted = True
            break
        csvs.append((ev, csv, {r.run_id for r in runs}))
    md = report if report is not None else Path("docs") / "reproduction" / "which_controller.md"
    if not interrupted and write_report is not None:
        write_report(csvs, md)
    return EvalResult(report=md, total=total, failed=failed, interrupted=interrupted)
