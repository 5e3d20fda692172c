"""The aircraft the harness has: ``<root>/aircraft/<name>/`` holding ``<name>.xml`` (the JSBSim
model) and ``aircraft.yaml`` (this module's :class:`AircraftSpec`), validated on load.

The declaration holds everything aircraft-specific that the generic JSBSim adapter needs: how
to trim, how the propeller torque is trimmed out, which properties are the surfaces, the
autopilot file and which of its properties a scenario may tune (with units and ranges), its
engines and how they start, and its level-flight envelope. A new aircraft is a folder with
these two files (docs/architecture.md).
"""

from __future__ import annotations

import functools
import math
import os
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import Field, ValidationError, model_validator

from harness.core.atomic import write_text
from harness.core.autopilot_design import AutopilotDesign
from harness.core.base import (
    ConfigError,
    ConfigModel,
    FieldError,
    FiniteFloat,
    NonNegFloat,
    Number,
    PositiveFloat,
    format_validation_error,
)

DECLARATION = "aircraft.yaml"


def project_root() -> Path:
    """The JSBSim root folder: ``$AAPF_ROOT`` if set, else the folder above ``harness``."""
    env = os.environ.get("AAPF_ROOT")
    return Path(env) if env else Path(__file__).resolve().parents[2]


def aircraft_file(name: str, root: Path | None = None) -> Path:
    root = project_root() if root is None else root
    return root / "aircraft" / name / f"{name}.xml"


def aircraft_exists(name: str, root: Path | None = None) -> bool:
    return bool(name) and "/" not in name and aircraft_file(name, root).is_file()


def aircraft_names(root: Path | None = None) -> tuple[str, ...]:
    """Every aircraft folder with its model, sorted."""
    base = (project_root() if root is None else root) / "aircraft"
    if not base.is_dir():
        return ()
    return tuple(sorted(p.name for p in base.iterdir() if aircraft_exists(p.name, root)))


class Trim(ConfigModel):
    mode: Literal["longitudinal", "full"] = "longitudinal"
    # jsbsim: JSBSim's trim; flown: the model flown level until settled (harness/backends/flown_trim.py),
    # where JSBSim's trim stops the engines or diverges
    method: Literal["jsbsim", "flown"] = "jsbsim"
    propeller_torque: Literal["aileron", "none"] = "none"
    cl_da_per_rad: PositiveFloat | None = None  # roll moment coefficient per rad of aileron
    aileron_full_rad: PositiveFloat = math.radians(30.0)  # fcs/aileron-cmd-norm = 1
    elevator_full_rad: PositiveFloat = math.radians(45.0)  # fcs/elevator-cmd-norm = 1

    @model_validator(mode="after")
    def _torque_needs_cl_da(self) -> Trim:
        if self.propeller_torque == "aileron" and self.cl_da_per_rad is None:
            raise FieldError("cl_da_per_rad", None, "needed for propeller_torque: aileron")
        return self


PropName = Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_\-/\[\].]+$")]


class Surfaces(ConfigModel):
    aileron_pos: PropName
    elevator_pos: PropName
    rudder_pos: PropName | None = None


class Tunable(ConfigModel):
    """An autopilot property a scenario may set after the trim: unit, range and meaning."""

    unit: str
    min: FiniteFloat
    max: FiniteFloat
    doc: str = ""

    @model_validator(mode="after")
    def _ordered(self) -> Tunable:
        if not self.min <= self.max:
            raise FieldError("min", self.min, f"must not exceed max ({self.max:g})")
        return self


class Autopilot(ConfigModel):
    """The autopilot file, the properties a scenario may tune after the trim (``tunable``), and
    ``settings``: property -> value written right after the model loads, before the trim (the
    gains and limits of the generic autopilot, docs/aircraft_design.md "The generic autopilot")."""

    file: str
    tunable: dict[PropName, Tunable] = {}
    settings: dict[PropName, FiniteFloat] = {}
    design: AutopilotDesign = AutopilotDesign()  # what `aapf-aircraft tune` designs the gains for


RateLimit = Annotated[float, Number, Field(gt=0, allow_inf_nan=False)] | None


class PointMassModel(ConfigModel):
    """The point mass fitted to the aircraft's JSBSim model (``aapf-aircraft measure``,
    :mod:`harness.autopilot.identify`): the keys of ``backend.type: point_mass`` that
    ``backend.like: <name>`` takes (s, deg/s, m/s^2; a rate limit null is none), the trimmed
    airspeed they were measured at [m/s], and the RMS residual of each fitted signal (deg, m/s)."""

    measured_at_mps: PositiveFloat
    roll_tau_s: PositiveFloat
    pitch_tau_s: PositiveFloat
    airspeed_tau_s: PositiveFloat
    heading_tau_s: PositiveFloat
    roll_rate_limit_deg_s: RateLimit = None
    airspeed_rate_limit_mps2: RateLimit = None
    residual: dict[str, NonNegFloat] = {}

    def backend_keys(self) -> dict[str, float | None]:
        """The ``point_mass`` keys (everything but the airspeed and the residuals)."""
        return self.model_dump(exclude={"measured_at_mps", "residual"})


EngineKind = Literal["electric", "piston", "turbine", "turboprop", "rocket"]  # the engine file's root element


class Start(ConfigModel):
    """How the engines are started before the trim, with the airframe frozen (the Propagate
    integrators off) at ``airspeed_mps`` of relative wind: ``spin_up`` runs every engine at
    ``throttle`` for ``duration_s`` (an electric motor needs nothing else); ``set_running``
    first starts every engine through JSBSim's ``propulsion/set-running`` (a piston's magnetos
    and mixture, a turbine's spool), then the same run. Then each engine with a propeller must
    turn at ``min_rpm`` or more (None: 1000 for ``spin_up``; for ``set_running`` JSBSim's
    running flag is the check). The defaults are the adapter's start before this key existed."""

    method: Literal["spin_up", "set_running"] = "spin_up"
    throttle: Annotated[float, Number, Field(ge=0.0, le=1.0, allow_inf_nan=False)] = 0.5
    duration_s: Annotated[float, Number, Field(ge=0.0, le=60.0, allow_inf_nan=False)] = 3.0
    min_rpm: Annotated[float, Number, Field(ge=0.0, le=1e5, allow_inf_nan=False)] | None = None
    airspeed_mps: Annotated[float, Number, Field(gt=0.0, le=100.0, allow_inf_nan=False)] = 15.0

    @property
    def rpm_floor(self) -> float | None:
        """The rpm every propeller must reach (None: no rpm check)."""
        if self.min_rpm is not None:
            return self.min_rpm
        return SPIN_UP_MIN_RPM if self.method == "spin_up" else None


SPIN_UP_MIN_RPM = 1000.0  # a running electric propeller; its trim marches the rpm in 0.5 s steps


class Levers(ConfigModel):
    """The engine, propeller and gear levers, set on every engine before each start (null or
    false: the model's own). ``mixture``: ``fcs/mixture-cmd-norm[i]``. ``propeller_blade_deg``:
    each variable-pitch propeller's blade held at this angle (its constant-speed mode off), for
    JSBSim's trim cannot hold a governed propeller (its engine steady state marches in 0.5 s
    steps, between which the governor swings the blade from stop to stop until the engine
    stops; at the governor's minimum, ``fcs/advance-cmd-norm`` 0, the blade sits at the coarse
    stop). ``gear_up``: a retractable gear up (``gear/gear-cmd-norm`` and ``-pos-norm`` 0)."""

    mixture: Annotated[float, Number, Field(ge=0.0, le=1.0, allow_inf_nan=False)] | None = None
    propeller_blade_deg: Annotated[float, Number, Field(ge=-30.0, le=90.0, allow_inf_nan=False)] | None = None
    gear_up: bool = False


class Propulsion(ConfigModel):
    """The model's engines (the kind of each, in the order of its ``<engine>`` elements; the
    throttle ``fcs/throttle-cmd-norm[i]`` of each is written in the start and the trim), how
    they are started, and their levers. The default is one electric motor spun up, no lever set
    (both shipped aircraft)."""

    engines: Annotated[tuple[EngineKind, ...], Field(min_length=1, max_length=16)] = ("electric",)
    start: Start = Start()
    levers: Levers = Levers()

    @model_validator(mode="after")
    def _startable(self) -> Propulsion:
        if self.start.method == "spin_up" and set(self.engines) - {"electric"}:
            kind = next(k for k in self.engines if k != "electric")
            raise FieldError("start.method", "spin_up",
                             f"spins up electric motors only; a {kind} engine needs method: set_running")
        return self

    @property
    def count(self) -> int:
        return len(self.engines)


_Speed = Annotated[float, Number, Field(gt=0.0, le=100.0, allow_inf_nan=False)]


def adapt_speed(speed_mps: float, factor: float, low_mps: float, high_mps: float) -> float:
    """One speed of ``speeds: adapt``: ``speed_mps x factor`` clamped into ``low_mps..high_mps``, to 1 mm/s."""
    return round(min(high_mps, max(low_mps, speed_mps * factor)), 3)


class Envelope(ConfigModel):
    """The aircraft's level-flight speeds at ``altitude_m`` [m/s]: the lowest and highest true
    airspeed at which the model trims level within its throttle and elevator ranges, and the
    cruise (:mod:`harness.airframes.envelope`: the midpoint of the two), with how they were found
    (``found_by``) and the trim axis that ends the range at each side. Scenario speeds outside
    it are refused, or adapted with ``speeds: adapt`` (docs/limits.md)."""

    min_level_mps: _Speed
    max_level_mps: _Speed
    cruise_mps: _Speed
    altitude_m: Annotated[float, Number, Field(ge=0.0, le=10000.0, allow_inf_nan=False)] = 150.0
    found_by: str = "declared"
    min_limited_by: str = ""
    max_limited_by: str = ""

    @model_validator(mode="after")
    def _ordered(self) -> Envelope:
        if not self.min_level_mps < self.max_level_mps:
            raise FieldError("min_level_mps", self.min_level_mps,
                             f"must be below max_level_mps ({self.max_level_mps:g})")
        if not self.min_level_mps <= self.cruise_mps <= self.max_level_mps:
            raise FieldError("cruise_mps", self.cruise_mps,
                             f"outside min_level_mps-max_level_mps ({self.min_level_mps:g}-{self.max_level_mps:g})")
        return self

    def holds(self, speed_mps: float) -> bool:
        return self.min_level_mps <= speed_mps <= self.max_level_mps

    def adapted(self, speeds_mps: tuple[float, ...], reference_mps: float) -> tuple[float, ...]:
        """``speeds: adapt``'s rule (harness/config/speeds.py) on this envelope alone: the speeds
        as they are when all lie inside, else each x ``cruise_mps / reference_mps``, clamped in."""
        if all(self.holds(v) for v in speeds_mps):
            return speeds_mps
        k = self.cruise_mps / reference_mps
        return tuple(adapt_speed(v, k, self.min_level_mps, self.max_level_mps) for v in speeds_mps)

    def describe(self, name: str) -> str:
        return (f"{self.min_level_mps:g}-{self.max_level_mps:g} m/s at {self.altitude_m:g} m, "
                f"aircraft/{name}/aircraft.yaml")


class LinearPidOuter(ConfigModel):
    """The linear PID's lateral velocity gain ``kd_y`` [-] measured on the model by the same
    crosswind experiment, and the time scale of its lateral gains (``kp_y``, ``ki_y``) measured
    with it (flown by ``linear_pid`` only; its other axes fly ``time_scale``); ``kd_x`` [-], its
    along-track speed feedback, where measured behind a slow airspeed loop (else its default)."""

    kd_y: Annotated[float, Number, Field(ge=0.0, le=20.0, allow_inf_nan=False)]
    time_scale_y: Annotated[float, Number, Field(ge=1.0, le=100.0, allow_inf_nan=False)]
    kd_x: Annotated[float, Number, Field(ge=0.0, le=50.0, allow_inf_nan=False)] | None = None
    found_by: str = "declared"


class OuterLoop(ConfigModel):
    """The outer loop's time scale measured on the model (``aapf-aircraft tune``,
    :mod:`harness.autopilot.outer_tune`): the controllers' gains are flown at ``time_scale``
    (rule 1 of harness/config/outer_scaling.py) while the heading hold is the ``heading_tau_s``
    [s] it was measured with; ``found_by`` lists the flights."""

    time_scale: Annotated[float, Number, Field(ge=1.0, le=100.0, allow_inf_nan=False)]
    heading_tau_s: PositiveFloat
    found_by: str = "declared"
    linear_pid: LinearPidOuter | None = None


class AircraftSpec(ConfigModel):
    """The declaration ``aircraft/<name>/aircraft.yaml``."""

    name: str
    description: str = ""
    sources: tuple[str, ...] = ()
    trim: Trim = Trim()
    surfaces: Surfaces
    autopilot: Autopilot
    propulsion: Propulsion = Propulsion()
    envelope: Envelope | None = None
    point_mass_model: PointMassModel | None = None
    outer_loop: OuterLoop | None = None


class AircraftError(ConfigError):
    """A missing or bad aircraft declaration; one line naming the file and the field."""


def load_aircraft(name: str, root: Path | None = None) -> AircraftSpec:
    """The validated declaration of aircraft ``name`` (cached per root)."""
    return _load(name, str(project_root() if root is None else root))


@functools.lru_cache(maxsize=32)
def _load(name: str, root: str) -> AircraftSpec:
    folder = Path(root) / "aircraft" / name
    path = folder / DECLARATION
    if not aircraft_exists(name, Path(root)):
        raise AircraftError(f"aircraft: no such aircraft in aircraft/, got {name!r}")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise AircraftError(f"{path}: no such file (every aircraft needs its {DECLARATION})") from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise AircraftError(f"{path}: cannot read ({type(err).__name__})") from None
    try:
        spec = AircraftSpec.model_validate(data)
    except ValidationError as err:
        raise AircraftError(f"{path}: {format_validation_error(err, model=AircraftSpec)}") from None
    if spec.name != name:
        raise AircraftError(f"{path}: name: must be the folder's name {name!r}, got {spec.name!r}")
    if not (folder / spec.autopilot.file).is_file():
        raise AircraftError(f"{path}: autopilot.file: no such file, got {spec.autopilot.file!r}")
    return spec


def replace_section(name: str, key: str, block: str, root: Path | None = None) -> Path:
    """Write ``block`` (YAML text starting ``<key>:``) into ``aircraft/<name>/aircraft.yaml`` in
    place of its top-level section ``key`` (up to the next top-level key), or at its end; the
    rest of the file, comments included, stays as it is. A dotted ``key`` (``autopilot.settings``)
    is a section of the top-level one: ``block`` is indented by two spaces and replaces it, or
    goes after the parent's last indented line. The result must still validate."""
    path = (project_root() if root is None else root) / "aircraft" / name / DECLARATION
    old = path.read_text(encoding="utf-8")
    lines = old.splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines[-1] += "\n"
    parent, _, child = key.partition(".")
    lo, hi = _section(lines, parent, 0, 0)
    if child:
        if lo is None:
            raise AircraftError(f"{path}: {parent}: no such section (needed for {key})")
        p_lo, p_hi = lo, hi
        lo, hi = _section(lines[:p_hi], child, 2, p_lo + 1)
        if lo is None:
            lo = hi = 1 + max(i for i in range(p_lo, p_hi) if i == p_lo or lines[i][:1] == " " and lines[i].strip())
    if lo is None:
        lo = hi = len(lines)
    text = "".join(lines[:lo]) + block.rstrip("\n") + "\n" + "".join(lines[hi:])
    try:
        write_text(path, text)  # whole or not at all: a full disk leaves the old declaration
    except OSError as err:
        raise AircraftError(f"{path}: cannot write ({err.strerror or err}); the declaration is as it was") from None
    _load.cache_clear()
    try:
        load_aircraft(name, root)
    except AircraftError:
        write_text(path, old)
        _load.cache_clear()
        raise
    return path


def _section(lines: list[str], key: str, indent: int, start: int) -> tuple[int | None, int]:
    """The lines ``[lo, hi)`` of the section ``key`` written at ``indent`` spaces, searched from
    ``start``: from its key line to the next non-blank line indented ``indent`` or less (at the top
    level, comment lines in column 0 belong to the section, as they always have)."""
    head = " " * indent + f"{key}:"
    lo = next((i for i in range(start, len(lines)) if lines[i].startswith(head)), None)
    if lo is None:
        return None, len(lines)
    for i in range(lo + 1, len(lines)):
        text = lines[i]
        body = text.lstrip(" ")
        if not body.strip() or len(text) - len(body) > indent:
            continue
        if indent == 0 and body[:1] in ("#", "\t"):
            continue
        return lo, i
    return lo, len(lines)
