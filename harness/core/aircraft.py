"""The aircraft the harness has: ``<root>/aircraft/<name>/`` holding ``<name>.xml`` (the JSBSim
model) and ``aircraft.yaml`` (this module's :class:`AircraftSpec`), validated on load.

The declaration holds everything aircraft-specific that the generic JSBSim adapter needs: how
to trim, how the propeller torque is trimmed out, which properties are the surfaces, the
autopilot file and which of its properties a scenario may tune (with units and ranges). A
new aircraft is a folder with these two files (docs/architecture.md).
"""

from __future__ import annotations

import functools
import math
import os
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import Field, ValidationError, model_validator

from harness.core.base import (
    ConfigError,
    ConfigModel,
    FieldError,
    FiniteFloat,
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
    file: str
    tunable: dict[PropName, Tunable] = {}


class AircraftSpec(ConfigModel):
    """The declaration ``aircraft/<name>/aircraft.yaml``."""

    name: str
    description: str = ""
    sources: tuple[str, ...] = ()
    trim: Trim = Trim()
    surfaces: Surfaces
    autopilot: Autopilot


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
