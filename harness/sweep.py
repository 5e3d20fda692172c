"""Batch sweeps: many variants of one scenario, run in parallel, one CSV row per run.

A sweep file names a ``base`` scenario, optional ``set`` overrides for every run, and
variations (``cases``, ``grid``, ``random``) by the dotted paths of ``aapf-run --set``.
The format, ``run_id``, the CSV columns and the resume rules are in docs/sweeps.md.

    >>> from harness import sweep
    >>> runs = sweep.expand("sweeps/table2.yaml")          # validated, nothing flown yet
    >>> result = sweep.run_sweep("sweeps/table2.yaml", out="runs/table2.csv", workers=2)

Pipeline: :func:`load_sweep` (validate the file) -> :func:`expand` (every run validated as a
:class:`~harness.scenario.Scenario`, up front) -> :func:`run_sweep` (run what the CSV does not
hold yet, on a process pool, in this process, or on a Dask cluster; append and fsync each
row as it finishes).
"""

from __future__ import annotations

import csv
import hashlib
import io
import itertools
import json
import math
import os
import random as _random
import signal
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Literal, Mapping, Sequence, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from harness.scenario import Scenario, ScenarioError, apply_overrides, read_yaml, scenario_from_dict

__all__ = [
    "SweepError", "SweepSpec", "Sweep", "RunSpec", "SweepResult", "load_sweep", "sweep_from_dict", "expand",
    "columns_for", "run_sweep", "run_one", "read_csv_rows", "run_id_for", "fake_backend",
]

ID_COLUMNS = ("run_id", "label")
META_COLUMNS = ("diverged_at_s", "trim_ok", "scenario_hash")
TAIL_COLUMNS = ("status", "message", "wall_s")
STATUSES = ("ok", "diverged", "error")
# Figures shown first in a row, in this order; the other summary figures follow, sorted.
HEADLINE = (
    "rms_error_x_m", "rms_error_y_m", "rms_error_z_m", "rms_error_3d_m",
    "max_abs_error_x_m", "max_abs_error_y_m", "max_abs_error_z_m", "max_error_3d_m",
    "steady_error_x_m_end", "steady_error_y_m_end", "steady_error_z_m_end",
    "max_overshoot_x_m", "max_overshoot_y_m", "max_overshoot_z_m",
    "max_settling_time_x_s", "max_settling_time_y_s", "max_settling_time_z_s",
)
RUN_ID_CHARS = 16  # hex digits kept of the sha256 (64 bits)
SCHEDULER_TIMEOUT_S = 10.0  # to connect to a Dask scheduler


class SweepError(ValueError):
    """Bad sweep input; ``str()`` is one line naming the field (or the run) and the value."""


# --- the file format ---------------------------------------------------------------------


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False, populate_by_name=True)


class _Stated(ValueError):
    """A validator's message that already names the field and the value (shown as is)."""


def _check_path(key: str) -> str:
    if not isinstance(key, str) or not key or any(not p.strip() for p in key.split(".")):
        raise ValueError(f"bad dotted path {key!r}")
    return key


def _check_paths(d: Mapping[str, Any]) -> Mapping[str, Any]:
    for k in d:
        _check_path(k)
    return d


class Case(_Model):
    """One labelled row: its overrides by dotted path."""

    label: str = Field(min_length=1)
    set_: dict[str, Any] = Field(default_factory=dict, alias="set")

    @field_validator("label")
    @classmethod
    def _label(cls, v: str) -> str:
        if v != v.strip() or "\n" in v:
            raise ValueError("must have no leading/trailing blanks or newlines")
        return v

    @field_validator("set_")
    @classmethod
    def _keys(cls, v):
        return _check_paths(v)


class RandomParam(_Model):
    """A sampled parameter: ``min``/``max`` (``scale: log`` for gains, ``integer``) or ``choices``."""

    min: float | None = Field(default=None, allow_inf_nan=False)
    max: float | None = Field(default=None, allow_inf_nan=False)
    scale: Literal["linear", "log"] = "linear"
    integer: bool = False
    choices: tuple[Any, ...] | None = None

    @model_validator(mode="after")
    def _check(self) -> "RandomParam":
        if self.choices is not None:
            if self.min is not None or self.max is not None or self.scale != "linear" or self.integer:
                raise ValueError("give either choices or min/max (with scale, integer), not both")
            if not self.choices:
                raise ValueError("choices must not be empty")
            return self
        if self.min is None or self.max is None:
            raise ValueError("needs min and max (or choices)")
        if self.min > self.max:
            raise _Stated(f"min must not exceed max, got min={self.min:g} max={self.max:g}")
        if self.scale == "log" and self.min <= 0:
            raise _Stated(f"scale: log needs min > 0, got min={self.min:g}")
        if self.integer and (self.min != math.floor(self.min) or self.max != math.floor(self.max)):
            raise _Stated(f"integer needs whole min and max, got min={self.min:g} max={self.max:g}")
        return self


class RandomSpec(_Model):
    """``n`` samples of ``params``, seeded; ``method: lhs`` for a Latin hypercube."""

    n: int = Field(ge=1, le=1_000_000)
    seed: int = Field(default=0, ge=0)
    method: Literal["uniform", "lhs"] = "uniform"
    params: dict[str, RandomParam]

    @field_validator("params")
    @classmethod
    def _params(cls, v):
        if not v:
            raise ValueError("must name at least one parameter")
        return _check_paths(v)


class SweepSpec(_Model):
    """A sweep file, validated (nothing is read or expanded yet)."""

    name: str | None = None
    description: str = ""
    base: str = Field(min_length=1)
    set_: dict[str, Any] = Field(default_factory=dict, alias="set")
    cases: tuple[Case, ...] = ()
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    random: RandomSpec | None = None

    @field_validator("set_")
    @classmethod
    def _set_keys(cls, v):
        return _check_paths(v)

    @field_validator("grid")
    @classmethod
    def _grid(cls, v):
        _check_paths(v)
        for k, values in v.items():
            if not values:
                raise ValueError(f"{k}: needs at least one value")
        return v

    @model_validator(mode="after")
    def _blocks(self) -> "SweepSpec":
        seen: dict[str, int] = {}
        for i, c in enumerate(self.cases):
            if c.label in seen:
                raise _Stated(f"cases.{i}.label: repeats cases.{seen[c.label]}.label, got {c.label!r}")
            seen[c.label] = i
        blocks = {
            "cases": {k for c in self.cases for k in c.set_},
            "grid": set(self.grid),
            "random": set(self.random.params) if self.random else set(),
        }
        names = list(blocks)
        for a, b in itertools.combinations(names, 2):
            for ka in blocks[a]:
                for kb in blocks[b]:
                    if ka == kb or ka.startswith(kb + ".") or kb.startswith(ka + "."):
                        raise _Stated(f"{b}: {kb!r} is also varied in {a} ({ka!r}); vary a path in one block only")
        return self


# --- loading -----------------------------------------------------------------------------


def _format_error(err: ValidationError) -> str:
    first = err.errors()[0]
    loc = ".".join(str(p) for p in first["loc"])
    msg = first["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    if first["type"] == "extra_forbidden":
        return f"{loc}: unknown key"
    if first["type"] == "missing":
        return f"{loc}: required key missing"
    if isinstance(first.get("ctx", {}).get("error"), _Stated):
        return f"{loc}: {msg}" if loc else msg
    text = repr(first.get("input"))
    text = text if len(text) <= 60 else text[:57] + "..."
    return f"{loc or '(top level)'}: {msg}, got {text}"


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file: its spec and where its base scenario is."""

    spec: SweepSpec
    name: str
    base_path: Path
    path: Path | None = None  # the sweep file, if read from one


def sweep_from_dict(data: Mapping[str, Any], root: str | Path | None = None, name: str | None = None,
                    path: Path | None = None) -> Sweep:
    """Validate a sweep given as a mapping; a relative ``base`` is taken from ``root`` (default CWD)."""
    if not isinstance(data, Mapping):
        raise SweepError(f"(top level): a sweep must be a mapping, got {type(data).__name__}")
    try:
        spec = SweepSpec.model_validate(dict(data))
    except ValidationError as err:
        raise SweepError(_format_error(err)) from None
    root = Path.cwd() if root is None else Path(root)
    base = Path(spec.base).expanduser()
    base_path = base if base.is_absolute() else root / base
    if not base_path.is_file():
        raise SweepError(f"base: no such scenario file (relative to {root}), got {spec.base!r}")
    return Sweep(spec=spec, name=spec.name or name or "sweep", base_path=base_path, path=path)


def load_sweep(path: str | Path) -> Sweep:
    """Read and validate a sweep file; ``base`` is relative to the sweep file's folder."""
    path = Path(path)
    try:
        data = read_yaml(path)
    except ScenarioError as err:
        raise SweepError(str(err).replace("a scenario must", "a sweep must")) from None
    return sweep_from_dict(data, root=path.parent, name=path.stem, path=path)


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
    return {p: (s if last.count(s) == 1 else p) for p, s in zip(paths, last)}


def _grid_rows(grid: Mapping[str, list[Any]]) -> list[dict[str, Any]]:
    """Cartesian product in file order, the last key varying fastest."""
    keys = list(grid)
    return [dict(zip(keys, combo)) for combo in itertools.product(*(grid[k] for k in keys))]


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
    return [{k: _map_sample(spec.params[k], u) for k, u in zip(keys, row)} for row in _unit_samples(spec)]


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
    cases = [(c.label, dict(c.set_)) for c in spec.cases] or [(None, {})]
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
        try:
            scenario = scenario_from_dict(apply_overrides(raw, list(spec.set_.items()) + list(params.items())))
        except ScenarioError as err:
            errors.append(f"{where}: {err}")
            continue
        run_id = run_id_for(label, scenario)
        if run_id in ids:
            errors.append(f"{where}: the same run as {ids[run_id]} (same label and scenario)")
            continue
        ids[run_id] = where
        runs.append(RunSpec(index=index, run_id=run_id, label=label, params=params, scenario=scenario, where=where))
    if errors:
        total = len(runs) + len(errors)
        more = f" ({len(errors)} of {total} runs invalid)" if len(errors) > 1 else ""
        raise SweepError(errors[0] + more)
    return runs


def varied_paths(runs: Sequence[RunSpec]) -> list[str]:
    return list(dict.fromkeys(k for r in runs for k in r.params))


def columns_for(runs: Sequence[RunSpec]) -> list[str]:
    """The CSV header: fixed for the whole sweep, before anything runs."""
    from harness.metrics import summary_keys

    n_events = max((len(r.scenario.gust_event_times_s()) for r in runs), default=0)
    figures = summary_keys(n_events)
    ordered = [k for k in HEADLINE if k in figures] + sorted(figures - set(HEADLINE))
    params = varied_paths(runs)
    clash = set(params) & set(ID_COLUMNS + META_COLUMNS + TAIL_COLUMNS + tuple(ordered))
    if clash:
        raise SweepError(f"{sorted(clash)[0]}: a varied path cannot share a CSV column name")
    return list(ID_COLUMNS) + params + ordered + list(META_COLUMNS) + list(TAIL_COLUMNS)


# --- one run (in a worker) -----------------------------------------------------------------

BackendSpec = Union[None, str, Callable[[Scenario], Any]]


def fake_backend(scenario: Scenario, **kwargs: Any):
    """The point-mass :class:`~harness.fake_backend.FakeBackend` at the scenario's rate (``--backend fake``).

    ``fail_at_s`` (a keyword) makes the model produce NaN from then on, for tests.
    """
    from harness.fake_backend import FakeBackend

    fail_at_s = kwargs.pop("fail_at_s", None)
    b = FakeBackend(sim_rate_hz=scenario.sim_rate_hz, **kwargs)
    b.fail_at_s = fail_at_s
    return b


def resolve_backend(backend: BackendSpec) -> Callable[[Scenario], Any] | None:
    """``None``/``"jsbsim"`` -> None (the JSBSim backend), ``"fake"``, ``"module:callable"``, or a callable."""
    if backend is None or backend == "jsbsim":
        return None
    if backend == "fake":
        return fake_backend
    if isinstance(backend, str):
        mod, sep, attr = backend.partition(":")
        if not sep or not mod or not attr:
            raise SweepError(f"--backend: expected jsbsim, fake or module:callable, got {backend!r}")
        import importlib

        try:
            obj: Any = importlib.import_module(mod)
            for part in attr.split("."):
                obj = getattr(obj, part)
        except (ImportError, AttributeError) as err:
            raise SweepError(f"--backend: cannot import {backend!r} ({err})") from None
        if not callable(obj):
            raise SweepError(f"--backend: {backend!r} is not callable")
        return obj
    if callable(backend):
        return backend
    raise SweepError(f"--backend: expected a name or a callable, got {backend!r}")


def _one_line(text: str, limit: int = 400) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def run_one(scenario: Scenario, backend: BackendSpec = None, keep_timeseries: bool = False) -> dict[str, Any]:
    """Fly one scenario and return its outcome as plain data; never raises for a run's failure.

    Returns ``{"status", "message", "values": {summary scalars}, "wall_s", "timeseries"}``
    (``timeseries`` is the DataFrame when ``keep_timeseries``, else None).
    """
    from harness import api

    t0 = time.perf_counter()
    out: dict[str, Any] = {"status": "error", "message": "", "values": {}, "wall_s": math.nan, "timeseries": None}
    try:
        factory = resolve_backend(backend)
        result = api.run(scenario, backend=None if factory is None else factory(scenario))
        summary = result.summary
        values = {k: v for k, v in summary.items()
                  if isinstance(v, (int, float)) and not isinstance(v, bool) and k != "wall_s"}
        values["trim_ok"] = bool(result.trim.ok)
        values["scenario_hash"] = summary["scenario_hash"]  # summarize() always sets it
        notes = []
        if result.divergence is not None:
            notes.append(f"diverged at {result.divergence.time_s:.2f} s: {result.divergence.cause}")
        if not result.trim.ok:
            notes.append(f"trim: {result.trim.message}")
        if summary.get("expect_failures"):
            notes.append("expect: " + "; ".join(summary["expect_failures"]))
        out.update(status=result.status, message=_one_line("; ".join(notes)), values=values)
        if keep_timeseries:
            out["timeseries"] = result.timeseries
    except Exception as exc:  # noqa: BLE001  a failed run is a row, never a crash of the sweep
        out.update(status="error", message=_one_line(f"{type(exc).__name__}: {exc}"))
    out["wall_s"] = time.perf_counter() - t0
    return out


def _worker_init() -> None:
    # Ctrl-C goes to the whole process group; the parent alone decides what to do with it.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


# --- the CSV ---------------------------------------------------------------------------------


def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)  # repr: shortest text that reads back the same float
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return _one_line(v, 10_000)
    return json.dumps(v, separators=(",", ":"), sort_keys=True, default=str)


def format_line(columns: Sequence[str], row: Mapping[str, Any]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _parse_line(line: str) -> list[str] | None:
    try:
        rows = list(csv.reader(io.StringIO(line)))
    except csv.Error:
        return None
    return rows[0] if len(rows) == 1 else None


@dataclass
class CsvState:
    """What an existing sweep CSV holds: its header, raw lines by run_id, and what was dropped."""

    header: list[str]
    lines: dict[str, str]  # run_id -> the raw line (with its newline), in file order
    status: dict[str, str]
    dropped_torn: bool = False


def read_csv_rows(path: Path, columns: Sequence[str] | None = None, repair: bool = False) -> CsvState:
    """Read a sweep CSV. A last line without its newline (a kill mid-write) is torn: dropped,
    and with ``repair`` cut off the file. Any other malformed line is an error."""
    data = path.read_bytes()
    dropped = False
    if data and not data.endswith(b"\n"):
        cut = data.rfind(b"\n") + 1
        data = data[:cut]
        dropped = True
        if repair:
            with open(path, "r+b") as f:
                f.truncate(cut)
                f.flush()
                os.fsync(f.fileno())
    text = data.decode("utf-8", errors="replace")
    raw_lines = text.splitlines(keepends=True)
    if not raw_lines:
        return CsvState(header=list(columns or []), lines={}, status={}, dropped_torn=dropped)
    header = _parse_line(raw_lines[0])
    if header is None:
        raise SweepError(f"{path}: line 1: not a CSV header")
    if columns is not None and header != list(columns):
        raise SweepError(f"{path}: the CSV has other columns than this sweep (another sweep, or the sweep changed); "
                         "use --force to start again or another --out")
    i_id, i_status = header.index("run_id"), header.index("status")
    lines: dict[str, str] = {}
    status: dict[str, str] = {}
    for n, line in enumerate(raw_lines[1:], start=2):
        fields = _parse_line(line)
        if fields is None or len(fields) != len(header):
            raise SweepError(f"{path}: line {n}: malformed row ({len(fields or [])} fields, header has {len(header)})")
        rid = fields[i_id]
        if rid not in lines:  # the first row of a run id wins; there should be no second
            lines[rid] = line
            status[rid] = fields[i_status]
    return CsvState(header=header, lines=lines, status=status, dropped_torn=dropped)


class _Lock:
    """An exclusive advisory lock on the CSV while a sweep writes it (POSIX; no-op elsewhere)."""

    def __init__(self, path: Path):
        self.path = path
        self.fd: int | None = None

    def __enter__(self):
        try:
            import fcntl
        except ImportError:
            return self
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(self.fd)
            self.fd = None
            raise SweepError(f"{self.path}: another sweep is writing this CSV") from None
        return self

    def __exit__(self, *exc):
        if self.fd is not None:
            os.close(self.fd)  # closing releases the lock
            self.fd = None


class CsvAppender:
    """Append rows, one write + flush + fsync per row, so a kill leaves every finished row."""

    def __init__(self, path: Path, columns: Sequence[str]):
        self.path, self.columns = path, list(columns)
        self.f = open(path, "a", encoding="utf-8", newline="")

    def write_header(self) -> None:
        self._write(format_line(self.columns, {c: c for c in self.columns}))

    def append(self, row: Mapping[str, Any]) -> None:
        self._write(format_line(self.columns, row))

    def _write(self, line: str) -> None:
        self.f.write(line)
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def _write_timeseries(df, path: Path) -> None:
    from harness.output import timeseries_to_csv

    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    timeseries_to_csv(df, tmp)
    os.replace(tmp, path)


# --- execution ---------------------------------------------------------------------------------


@dataclass
class SweepResult:
    """What a sweep did. ``counts`` covers every run of the sweep in the CSV (resumed ones too)."""

    out: Path
    total: int  # runs in the sweep
    resumed: int  # already in the CSV, not run again
    ran: int  # finished in this call
    counts: dict[str, int]  # status -> rows of this sweep in the CSV
    missing: list[str]  # run ids with no row (interrupted, worker lost)
    wall_s: float
    stopped: str | None = None  # why the sweep stopped early, one line (None: it did not)
    interrupted: bool = False  # Ctrl-C
    failures: list[tuple[str, str, str]] = field(default_factory=list)  # (label, status, message) this call
    dropped_torn: bool = False
    foreign_rows: int = 0  # rows in the CSV whose run id is not in this sweep

    @property
    def failed(self) -> int:
        return sum(n for s, n in self.counts.items() if s != "ok")

    @property
    def complete(self) -> bool:
        return not self.missing

    @property
    def runs_per_min(self) -> float:
        return 60.0 * self.ran / self.wall_s if self.wall_s > 0 else math.nan


def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


Outcome = dict


def _serial(todo: Sequence[RunSpec], backend: BackendSpec, keep: bool) -> Iterator[tuple[RunSpec, Outcome]]:
    for spec in todo:
        yield spec, run_one(spec.scenario, backend, keep)


def _pool(todo: Sequence[RunSpec], backend: BackendSpec, keep: bool, workers: int,
          lost: list[str]) -> Iterator[tuple[RunSpec, Outcome]]:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    ex = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_worker_init)
    clean = False
    try:
        futures = {ex.submit(run_one, spec.scenario, backend, keep): spec for spec in todo}
        for fut in as_completed(futures):
            spec = futures.pop(fut)  # drop the reference: a kept time series is large
            try:
                outcome = fut.result()
            except BrokenProcessPool:
                lost.append("a worker process died (BrokenProcessPool)")
                continue
            yield spec, outcome
        clean = True
    finally:
        if clean:
            ex.shutdown(wait=True)
        else:  # interrupted or the consumer stopped: do not wait for runs in flight
            procs = list((getattr(ex, "_processes", None) or {}).values())
            ex.shutdown(wait=False, cancel_futures=True)
            for p in procs:
                if p.is_alive():
                    p.terminate()
            for p in procs:
                p.join(timeout=5)


def _dask(todo: Sequence[RunSpec], backend: BackendSpec, keep: bool, address: str,
          lost: list[str]) -> Iterator[tuple[RunSpec, Outcome]]:
    try:
        from dask.distributed import Client, as_completed
    except ImportError:
        raise SweepError("--scheduler: dask.distributed is not installed (pip install 'aapf-pid-harness[cluster]')") \
            from None
    try:
        client = Client(address, timeout=f"{SCHEDULER_TIMEOUT_S}s", set_as_default=False)
    except Exception as err:  # noqa: BLE001  an unreachable address is bad input
        raise SweepError(f"--scheduler: cannot connect to {address!r} ({_one_line(str(err), 200)})") from None
    clean = False
    pending: dict[str, Any] = {}
    token = uuid.uuid4().hex[:8]  # one per call: a key is never shared with another sweep's task
    try:
        futures = [client.submit(run_one, spec.scenario, backend, keep, key=f"aapf-run-{spec.run_id}-{token}",
                                 pure=False) for spec in todo]
        by_key = {f.key: spec for f, spec in zip(futures, todo)}
        pending = {f.key: f for f in futures}
        with client.as_current():  # as_completed needs a current client; do not change the default
            completed = as_completed(futures)
        del futures  # only `pending` holds futures now, so each result is released once written
        for fut in completed:
            spec = by_key[fut.key]
            pending.pop(fut.key, None)
            try:
                outcome = fut.result()
            except Exception as err:  # noqa: BLE001  KilledWorker: this run took down workers repeatedly
                name = type(err).__name__
                if name == "KilledWorker":
                    outcome = {"status": "error", "message": _one_line(f"{name}: {err}"), "values": {},
                               "wall_s": math.nan, "timeseries": None}
                else:
                    lost.append(f"the cluster lost the run ({name}: {_one_line(str(err), 120)})")
                    continue
            fut.release()
            del fut
            yield spec, outcome
        clean = True
    finally:
        if not clean and pending:
            try:
                client.cancel(list(pending.values()))
            except Exception:  # noqa: BLE001
                pass
        client.close()


def run_sweep(
    sweep: Sweep | Mapping | str | Path,
    out: str | Path | None = None,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    force: bool = False,
    keep_timeseries: str | Path | None = None,
    backend: BackendSpec = None,
    progress: bool = False,
    runs: Sequence[RunSpec] | None = None,
    on_row: Callable[[RunSpec, Mapping[str, Any]], None] | None = None,
    on_start: Callable[[int, int], None] | None = None,
) -> SweepResult:
    """Run the sweep's runs that ``out`` does not hold yet and append one row per finished run.

    ``workers``: processes of the local pool (default: the CPUs available; 0 runs in this
    process). ``scheduler``: a Dask scheduler address instead of the pool. ``backend``: None
    or ``"jsbsim"`` for JSBSim, ``"fake"``, ``"module:callable"`` or a picklable callable
    ``scenario -> Backend``, built in the worker for each run. Raises :class:`SweepError` for
    bad input (before anything runs); a run's failure is a row, never an exception.
    ``on_start(to_run, resumed)`` is called once the CSV is open, ``on_row(spec, row)`` per row.
    """
    t0 = time.perf_counter()
    sw = _as_sweep(sweep)
    runs = list(expand(sw) if runs is None else runs)
    columns = columns_for(runs)
    out = Path(out) if out is not None else Path("runs") / f"{sw.name}.csv"
    if workers is not None and workers < 0:
        raise SweepError(f"--workers: must be >= 0, got {workers}")
    if scheduler is not None and workers is not None:
        raise SweepError("--workers: not with --scheduler (the cluster has its own workers)")
    resolve_backend(backend)  # fail early on a bad name, in this process
    ts_dir = Path(keep_timeseries) if keep_timeseries is not None else None
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SweepError(f"--out: cannot create a folder for {str(out)!r} ({err.strerror})") from None
    if ts_dir is not None:
        try:
            ts_dir.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise SweepError(f"--keep-timeseries: cannot create {str(ts_dir)!r} ({err.strerror})") from None
    if out.exists() and out.is_dir():
        raise SweepError(f"--out: is a folder, got {str(out)!r}")

    existing = out.exists() and out.stat().st_size > 0
    if existing and not resume and not force:
        raise SweepError(f"--out: {str(out)!r} exists; use --resume to finish it or --force to overwrite it")
    with _Lock(out):
        state = CsvState(header=columns, lines={}, status={})
        if existing and resume:
            state = read_csv_rows(out, columns, repair=True)  # drops a torn last line
        else:
            out.write_bytes(b"")  # new, or --force
        ids = {r.run_id for r in runs}
        todo = [r for r in runs if r.run_id not in state.lines]
        resumed = len(runs) - len(todo)
        writer = CsvAppender(out, columns)
        if out.stat().st_size == 0:  # new, forced, or only a torn header was there
            writer.write_header()
            _fsync_dir(out.parent)

        if on_start is not None:
            on_start(len(todo), resumed)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(todo), unit="run", desc=sw.name, file=sys.stderr, dynamic_ncols=True,
                       disable=None, leave=True)
        lost: list[str] = []
        statuses = {rid: s for rid, s in state.status.items() if rid in ids}
        failed_before = sum(1 for s in statuses.values() if s != "ok")  # resumed rows; new ones are `failures`
        failures: list[tuple[str, str, str]] = []
        done_ids: set[str] = set(state.lines)
        ran = 0
        interrupted = False
        keep = ts_dir is not None
        if scheduler is not None:
            stream = _dask(todo, backend, keep, scheduler, lost)
        else:
            n = default_workers() if workers is None else workers
            stream = _serial(todo, backend, keep) if n == 0 or not todo else _pool(todo, backend, keep,
                                                                                     min(n, len(todo)), lost)
        try:
            for spec, outcome in stream:
                if spec.run_id in done_ids:
                    continue  # never write a run twice
                if ts_dir is not None and outcome.get("timeseries") is not None:
                    _write_timeseries(outcome["timeseries"], ts_dir / f"{spec.run_id}.csv")
                row = {"run_id": spec.run_id, "label": spec.label, **spec.params, **outcome["values"],
                       "status": outcome["status"], "message": outcome["message"], "wall_s": outcome["wall_s"]}
                writer.append(row)
                done_ids.add(spec.run_id)
                statuses[spec.run_id] = outcome["status"]
                ran += 1
                if outcome["status"] != "ok":
                    failures.append((spec.label, outcome["status"], outcome["message"]))
                if on_row is not None:
                    on_row(spec, row)
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix_str(f"failed {failed_before + len(failures)}", refresh=False)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            close = getattr(stream, "close", None)
            if close is not None:
                close()  # stops the pool or cancels the cluster's futures
            writer.close()
            if bar is not None:
                bar.close()
        missing = [r.run_id for r in runs if r.run_id not in done_ids]
        foreign = len(set(state.lines) - ids)
        if not missing and (ran or state.dropped_torn or resumed):
            _sort_csv(out, columns, runs)
    counts = {s: 0 for s in STATUSES}
    for s in statuses.values():
        counts[s] = counts.get(s, 0) + 1
    stopped = None
    if interrupted:
        stopped = "interrupted"
    elif lost:
        stopped = f"{lost[0]}: {len(missing)} of {len(runs)} runs have no row; rerun with --resume"
        if ran == 0 and scheduler is None:
            stopped += (" (no run finished: a script that starts a sweep needs `if __name__ == \"__main__\":`"
                        " for the spawned workers, or use workers=0)")
    elif missing:
        stopped = f"{len(missing)} of {len(runs)} runs have no row; rerun with --resume"
    return SweepResult(out=out, total=len(runs), resumed=resumed, ran=ran, counts=counts, missing=missing,
                       wall_s=time.perf_counter() - t0, stopped=stopped, interrupted=interrupted,
                       failures=failures, dropped_torn=state.dropped_torn, foreign_rows=foreign)


def _sort_csv(out: Path, columns: Sequence[str], runs: Sequence[RunSpec]) -> None:
    """Rewrite a complete CSV in expansion order (rows of other sweeps last), atomically."""
    state = read_csv_rows(out, columns)
    order = [r.run_id for r in runs]
    lines = [state.lines[rid] for rid in order if rid in state.lines]
    in_sweep = set(order)
    rest = [line for rid, line in state.lines.items() if rid not in in_sweep]
    header = format_line(columns, {c: c for c in columns})
    text = header + "".join(lines + rest)
    if text.encode() != out.read_bytes():
        _atomic_write(out, text)
