"""Configuration models of the outer-loop controllers (the ``controller`` key of a scenario).

One pydantic model per ``controller.type``; :data:`ControllerConfig` is what a scenario holds.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from aapf_pid import X_FORMS


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)


NonNegFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]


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


ControllerConfig = AapfPidConfig  # baselines join this union (harness.controllers)
