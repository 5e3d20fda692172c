"""The suite file of ``aapf-bench``: entries, aircraft, one budget, training and test cases.

A suite is validated whole before anything flies, and refused (one line naming the field and
the value, :class:`SuiteError`) where the race it describes would not be fair:

- every tuned entry gets the suite's one ``budget`` (trials, sampler, pruner, objective); an
  entry has no budget key of its own, and brings fixed gains only as ``untuned: paper`` (the
  paper's gains, shown as such) or ``untuned: external`` (its author states its training);
- each entry declares its ``information`` (what the law is given beyond the tracking error:
  ``none`` or the air data of docs/equations.md section 10), and the declaration is checked
  against its controller's keys and search space;
- the ``test`` cases share no flight with the ``training`` cases: every case is hashed on
  every aircraft with the controller, the metrics window and the names taken out (the flight
  itself: start, path, wind, seeds, sensing), and a test case whose hash is a training
  case's is refused, naming both.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from harness.config import ScenarioError, apply_overrides, scenario_from_dict
from harness.core.paths import name_error
from harness.sweep.spec import Case, RandomParam, SpecError, _check_paths, _Model, _Stated, read_spec, validate_spec
from harness.tune.evaluate import Family
from harness.tune.spec import Objective, PrunerSpec, SamplerSpec, Training

SuiteError = SpecError  # bad suite input: the one error type of every study file

INFORMATION_LEVELS = ("none", "wind_triangle", "flight_path", "wind_triangle+flight_path")
"""What a law is given beyond the tracking error, its rate and the UAV's own state: the wind
estimate of the wind triangle, the flight-path pitch (an angle-of-attack estimate), both."""

UNTUNED = ("paper", "external")
SEP = " | "  # joins entry, aircraft, family, case, seed and condition in a run's label


class Entry(_Model):
    """One controller in the race: its type and fixed keys, its search (``space``/``start``,
    or a registered ``tuning`` of its type), its declared ``information``; ``untuned`` for gains
    it brings (``paper``: the paper's; ``external``: trained elsewhere, ``training_note`` says how)."""

    name: str = Field(min_length=1)
    label: str = ""
    controller: dict[str, Any]
    information: Literal[INFORMATION_LEVELS]  # type: ignore[valid-type]
    tuning: str | None = None  # a registered Tuning of the controller's type (its ranges and start)
    space: dict[str, RandomParam] = Field(default_factory=dict)  # dotted paths, added to the tuning's
    start: dict[str, Any] = Field(default_factory=dict)
    untuned: Literal[UNTUNED] | None = None  # type: ignore[valid-type]
    training_note: str = ""
    start_note: str = ""  # where a tuned entry's start comes from, when that is a head start to state

    @field_validator("name")
    @classmethod
    def _name(cls, v: str) -> str:
        if (problem := name_error(v)) is not None:  # it becomes entries/<name>.yaml and a study name
            raise ValueError(problem.split(": ", 1)[-1])
        return v

    @field_validator("space")
    @classmethod
    def _space(cls, v):
        return _check_paths(v)

    @model_validator(mode="after")
    def _tuned_or_not(self) -> Entry:
        if "type" not in self.controller:
            raise _Stated(f"entries ({self.name}): controller needs a type")
        searched = bool(self.space) or self.tuning is not None
        if self.untuned is not None and (searched or self.start):
            raise _Stated(f"entries ({self.name}): untuned: {self.untuned} brings its own gains; "
                          f"give no tuning, space or start")
        if self.untuned is None and not searched:
            raise _Stated(f"entries ({self.name}): a tuned entry needs a tuning or a space "
                          f"(fixed gains enter only as untuned: paper or untuned: external)")
        if self.untuned == "external" and not self.training_note.strip():
            raise _Stated(f"entries ({self.name}): untuned: external needs a training_note stating its training")
        if SEP.strip() in self.name or SEP.strip() in self.label:
            raise _Stated(f"entries ({self.name}): a name or label must not contain {SEP.strip()!r}")
        return self

    @property
    def title(self) -> str:
        return self.label or self.name


class Budget(_Model):
    """The one tuning budget of the race: every tuned entry gets exactly this."""

    trials: int = Field(ge=1, le=100_000)
    objective: Objective = Objective()
    sampler: SamplerSpec = SamplerSpec()
    pruner: PrunerSpec = PrunerSpec()


class Test(_Model):
    base: str = Field(min_length=1)
    set_: dict[str, Any] = Field(default_factory=dict, alias="set")
    families: dict[str, Family] = Field(min_length=1)
    bounds: dict[str, dict[str, float]] = Field(default_factory=dict)  # family -> figure -> max, over `bounds`

    @field_validator("set_")
    @classmethod
    def _keys(cls, v):
        return _check_paths(v)

    @model_validator(mode="after")
    def _labels(self) -> Test:
        for fam, f in self.families.items():
            if SEP.strip() in fam:
                raise _Stated(f"test.families: a family name must not contain {SEP.strip()!r}, got {fam!r}")
            labels = [c.label for c in f.cases]
            for c in f.cases:
                if SEP.strip() in c.label:
                    raise _Stated(f"test.families.{fam}: a case label must not contain {SEP.strip()!r}, "
                                  f"got {c.label!r}")
                if labels.count(c.label) > 1:
                    raise _Stated(f"test.families.{fam}: case label repeated, got {c.label!r}")
        for fam in self.bounds:
            if fam not in self.families:
                raise _Stated(f"test.bounds.{fam}: not a family of test.families ({', '.join(self.families)})")
        return self


class Robustness(_Model):
    """``samples`` gain sets per entry, each tuned number times its own factor from
    U[1 - spread, 1 + spread] (seeded), flown on the test ``cases`` named (family/label)."""

    samples: int = Field(default=20, ge=0, le=10_000)
    spread: float = Field(default=0.1, gt=0, lt=1, allow_inf_nan=False)
    seed: int = Field(default=0, ge=0, le=2**31 - 1)
    cases: tuple[str, ...] = ()


class Sensing(_Model):
    """Own-position noise (``navigation.position_noise_m``) at each of ``levels_m`` and
    ``seeds``, on the test ``cases`` named (family/label); level 0 is the nominal row."""

    levels_m: tuple[float, ...] = (0.5, 1.0)
    seeds: tuple[int, ...] = (1,)
    cases: tuple[str, ...] = ()

    @field_validator("levels_m")
    @classmethod
    def _levels(cls, v):
        if any(not 0 < x <= 50 for x in v) or len(set(v)) != len(v):
            raise ValueError("must be distinct levels within (0, 50] m (0 is the nominal row)")
        return v

    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if not v or len(set(v)) != len(v) or any(not 0 <= s < 2**31 for s in v):
            raise ValueError("must be distinct seeds within 0..2^31-1, at least one")
        return v


class SuiteSpec(_Model):
    name: str | None = None
    description: str = ""
    aircraft: tuple[str, ...] = Field(min_length=1)
    entries: tuple[Entry, ...] = Field(min_length=2)
    budget: Budget
    training: Training
    test: Test
    bounds: dict[str, float] = Field(default_factory=lambda: {"rms_error_3d_m": 1.0, "max_error_3d_m": 3.0})
    robustness: Robustness = Robustness()
    sensing: Sensing = Sensing()
    bootstrap: int = Field(default=2000, ge=100, le=100_000)
    seed: int = Field(default=0, ge=0, le=2**31 - 1)

    @model_validator(mode="after")
    def _names(self) -> SuiteSpec:
        names = [e.name for e in self.entries]
        for n in names:
            if names.count(n) > 1:
                raise _Stated(f"entries: name repeated, got {n!r}")
        if len(set(self.aircraft)) != len(self.aircraft):
            raise _Stated(f"aircraft: repeated, got {list(self.aircraft)!r}")
        cases = {f"{fam}/{c.label}" for fam, f in self.test.families.items() for c in f.cases}
        for where, named in (("robustness.cases", self.robustness.cases), ("sensing.cases", self.sensing.cases)):
            for c in named:
                if c not in cases:
                    raise _Stated(f"{where}: not a test case (family/label), got {c!r}")
        return self


@dataclass(frozen=True)
class FlightCase:
    """One case of a split on one aircraft: its labels and its raw scenario (no controller yet)."""

    split: Literal["train", "test"]
    family: str
    label: str
    seed: int
    aircraft: str
    raw: dict[str, Any]
    flight: str = ""  # its flight hash (:func:`flight_hash`)


@dataclass(frozen=True)
class Suite:
    spec: SuiteSpec
    name: str
    path: Path
    root: Path
    entries: tuple[Entry, ...]
    train: tuple[FlightCase, ...]
    test: tuple[FlightCase, ...]

    def entry(self, name: str) -> Entry:
        return next(e for e in self.entries if e.name == name)


FLIGHT_EXCLUDE = ("name", "description", "controller", "metrics", "expect", "expect_for")


def seed_is_drawn(scenario: Any) -> bool:
    """Whether anything in the flight draws from the scenario's ``seed``: its turbulence, its
    followers, or own-position noise without a seed of its own."""
    from harness.config.navigation import Navigation

    nav = scenario.navigation
    return scenario.turbulence.kind != "none" or bool(scenario.followers) or (nav != Navigation() and nav.seed is None)


def flight_hash(raw: Mapping[str, Any]) -> str:
    """sha256 of the validated scenario with what does not change the flight's air, path and
    start taken out (names, controller, metrics window, bounds, and the seed where nothing
    draws from it): two cases with one flight hash are the same case, whatever controller
    flies them and whatever seed a calm flight carries."""
    scenario = scenario_from_dict({**raw, "controller": {"type": "aapf_pid"}, "expect": {}, "expect_for": {}})
    d = scenario.canonical_dict()
    for k in FLIGHT_EXCLUDE:
        d.pop(k, None)
    if not seed_is_drawn(scenario):
        d.pop("seed", None)
    return hashlib.sha256(json.dumps(d, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _base(path_text: str, root: Path, where: str) -> dict[str, Any]:
    path = Path(path_text).expanduser()
    path = path if path.is_absolute() else root / path
    try:
        return read_spec(path, "scenario")
    except SpecError:
        raise SuiteError(f"{where}: no such scenario file (relative to {root}), got {path_text!r}") from None


def _expand(split: Literal["train", "test"], base: dict[str, Any], common: Mapping[str, Any],
            cases: list[tuple[str, Case, tuple[int, ...]]], aircraft: tuple[str, ...], where: str,
            ) -> list[FlightCase]:
    out = []
    for family, case, seeds in cases:
        for ac in aircraft:
            for seed in seeds:
                overrides = [*common.items(), ("expect", {}), ("expect_for", {}), ("aircraft", ac),
                             *case.set_.items(), ("seed", seed)]
                try:
                    raw = apply_overrides(base, overrides)
                    raw.setdefault("name", "bench")
                    flight = flight_hash(raw)  # validates the case as a scenario, too
                except ScenarioError as err:
                    raise SuiteError(f"{where} ({family + '/' if family else ''}{case.label}, {ac}): {err}") from None
                out.append(FlightCase(split, family, case.label, seed, ac, raw, flight))
    return out


def suite_from_dict(data: Any, root: Path, name: str, path: Path) -> Suite:
    spec = validate_spec(SuiteSpec, data, "suite file", where=f"{path}: ")
    final = spec.name or name
    if (problem := name_error(final)) is not None:
        raise SuiteError(f"{path}: {problem}")
    tr = spec.training
    train = _expand("train", _base(tr.base, root, "training.base"), tr.set_,
                    [("", c, tr.seeds) for c in tr.cases], spec.aircraft, "training.cases")
    te = spec.test
    test = _expand("test", _base(te.base, root, "test.base"), te.set_,
                   [(fam, c, f.seed_list()) for fam, f in te.families.items() for c in f.cases],
                   spec.aircraft, "test.families")
    suite = Suite(spec=spec, name=final, path=path, root=root, entries=spec.entries, train=tuple(train),
                  test=tuple(test))
    check_disjoint(suite)
    return suite


def check_disjoint(suite: Suite) -> None:
    """Refuse a test case that is a training case (the same flight hash on an aircraft)."""
    seen = {c.flight: c for c in suite.train}
    for c in suite.test:
        if c.flight in seen:
            t = seen[c.flight]
            raise SuiteError(f"{suite.path}: test.families.{c.family} ({c.label}, seed {c.seed}, {c.aircraft}) is "
                             f"the training case {t.label!r} (seed {t.seed}): the test split must hold no case "
                             f"any entry is tuned on")


def load_suite(path: str | Path) -> Suite:
    path = Path(path)
    data = read_spec(path, "suite file")
    return suite_from_dict(data, root=path.parent, name=path.stem, path=path)
