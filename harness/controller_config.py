"""Configuration models of the outer-loop controllers (the ``controller`` key of a scenario).

One pydantic model per ``controller.type``; :data:`ControllerConfig` is what a scenario holds:
a union told apart by ``type``, where a mapping without ``type`` means ``aapf_pid`` (so
``controller: {alpha: 10, gamma: 1}`` keeps meaning the paper's controller). An unknown type
is refused in one line naming ``controller.type`` and the value. The defaults of the
baselines are those of their gains dataclasses in :mod:`baselines` (one source of truth);
docs/baselines.md states how they were tuned.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Mapping, Union

from pydantic import BeforeValidator, Discriminator, Field, Tag, field_validator

from aapf_pid import X_FORMS
from baselines import LinearPidGains, PursuitGains, SymmetricApfGains
from harness.config_types import ConfigModel as _Model
from harness.config_types import NonNegFloat, PositiveFloat

AngleDeg = Annotated[float, Field(gt=0, le=90, allow_inf_nan=False)]

CONTROLLER_TYPES = ("aapf_pid", "linear_pid", "symmetric_apf", "pursuit")
"""The values of ``controller.type``; ``aapf_pid`` when the key is absent."""


class AapfPidConfig(_Model):
    """The paper's controller; field names are those of :class:`aapf_pid.Gains`."""

    type: Literal["aapf_pid"] = "aapf_pid"
    x_form: str = "printed"
    alpha: NonNegFloat = 10.0
    beta: NonNegFloat = 10.0
    gamma: NonNegFloat = 1.0
    epsilon: NonNegFloat = 0.3
    delta_ix1: NonNegFloat = 0.0
    delta_ix2: NonNegFloat = 0.0
    delta_iy: NonNegFloat = 0.0
    delta_iz: NonNegFloat = 0.0
    delta_dx1: NonNegFloat = 0.0
    delta_dx2: NonNegFloat = 0.0
    delta_dy: NonNegFloat = 0.0
    delta_dz: NonNegFloat = 0.0
    error_rate: Literal["velocity", "difference"] = "velocity"

    @field_validator("x_form")
    @classmethod
    def _x_form(cls, v: str) -> str:
        if v not in X_FORMS:
            raise ValueError(f"must be one of {', '.join(X_FORMS)}")
        return v

    def gains_dict(self) -> dict[str, float]:
        return self.model_dump(exclude={"type", "x_form", "error_rate"})


_LP = LinearPidGains()
_SA = SymmetricApfGains()
_PU = PursuitGains()


class LinearPidConfig(_Model):
    """A linear PID per axis (:mod:`baselines.linear_pid`); keys as :class:`baselines.LinearPidGains`,
    with the heading limit in degrees."""

    type: Literal["linear_pid"]
    kp_x: NonNegFloat = _LP.kp_x
    ki_x: NonNegFloat = _LP.ki_x
    kd_x: NonNegFloat = _LP.kd_x
    kp_y: NonNegFloat = _LP.kp_y
    ki_y: NonNegFloat = _LP.ki_y
    kd_y: NonNegFloat = _LP.kd_y
    kp_z: NonNegFloat = _LP.kp_z
    ki_z: NonNegFloat = _LP.ki_z
    kd_z: NonNegFloat = _LP.kd_z
    i_max_x_mps: PositiveFloat = _LP.i_max_x_mps
    i_max_y_mps: PositiveFloat = _LP.i_max_y_mps
    i_max_z_mps: PositiveFloat = _LP.i_max_z_mps
    heading_offset_max_deg: AngleDeg = round(math.degrees(_LP.heading_offset_max_rad), 9)
    error_rate: Literal["velocity", "difference"] = "velocity"

    def gains(self) -> LinearPidGains:
        d = self.model_dump(exclude={"type", "error_rate", "heading_offset_max_deg"})
        return LinearPidGains(**d, heading_offset_max_rad=math.radians(self.heading_offset_max_deg))


class SymmetricApfConfig(_Model):
    """The classic quadratic potential with feed-forward (:mod:`baselines.symmetric_apf`)."""

    type: Literal["symmetric_apf"]
    k: PositiveFloat = _SA.k

    def gains(self) -> SymmetricApfGains:
        return SymmetricApfGains(k=self.k)


class PursuitConfig(_Model):
    """L1 pursuit + speed PI + pitch PI (:mod:`baselines.pursuit`); angles in degrees here."""

    type: Literal["pursuit"]
    l1_period_s: PositiveFloat = _PU.l1_period_s
    l1_damping: PositiveFloat = _PU.l1_damping
    l1_min_m: PositiveFloat = _PU.l1_min_m
    kp_x: NonNegFloat = _PU.kp_x
    ki_x: NonNegFloat = _PU.ki_x
    i_max_x_mps: PositiveFloat = _PU.i_max_x_mps
    kp_z: NonNegFloat = _PU.kp_z
    ki_z: NonNegFloat = _PU.ki_z
    i_max_z_deg: AngleDeg = round(math.degrees(_PU.i_max_z_rad), 9)
    heading_lead_max_deg: AngleDeg = round(math.degrees(_PU.heading_lead_max_rad), 9)
    turn_lead_s: NonNegFloat = _PU.turn_lead_s
    turn_feed_forward: bool = _PU.turn_feed_forward

    def gains(self) -> PursuitGains:
        d = self.model_dump(exclude={"type", "i_max_z_deg", "heading_lead_max_deg"})
        return PursuitGains(**d, i_max_z_rad=math.radians(self.i_max_z_deg),
                            heading_lead_max_rad=math.radians(self.heading_lead_max_deg))


def _type_of(value: Any) -> Any:
    if isinstance(value, Mapping):
        return value.get("type", "aapf_pid")
    return getattr(value, "type", "aapf_pid")


def _check_type(value: Any) -> Any:
    """Refuse an unknown ``controller.type`` in one line (the scenario formatter shows it as is)."""
    if isinstance(value, Mapping) and "type" in value:
        t = value["type"]
        if not isinstance(t, str) or t not in CONTROLLER_TYPES:
            from harness.scenario import _FieldError  # lazy: harness.scenario imports this module

            raise _FieldError("type", t, f"must be one of {', '.join(CONTROLLER_TYPES)}")
    return value


ControllerConfig = Annotated[
    Union[
        Annotated[AapfPidConfig, Tag("aapf_pid")],
        Annotated[LinearPidConfig, Tag("linear_pid")],
        Annotated[SymmetricApfConfig, Tag("symmetric_apf")],
        Annotated[PursuitConfig, Tag("pursuit")],
    ],
    Discriminator(_type_of),
    BeforeValidator(_check_type),
]
"""What ``Scenario.controller`` holds; the tags are ``CONTROLLER_TYPES`` (no ``type``: aapf_pid)."""
