"""``controller.type: aapf_pid``: the paper's nonlinear PID (eq. 1-18) as an outer loop.

The defaults are those of :class:`aapf_pid.Gains` (one source of truth): the paper's constant
parameters of Figure 9 with every ``delta`` 0, i.e. the plain AAPF.
"""

from __future__ import annotations

from typing import Literal

from pydantic import field_validator

from aapf_pid import TERM_NAMES, X_FORMS, Gains, NonlinearPID
from harness.controllers.base import Command, TrackingInput
from harness.controllers.registry import ControllerConfig, ControllerSpec, register_controller
from harness.core.base import NonNegFloat

_G = Gains()


class AapfPidConfig(ControllerConfig):
    """The paper's controller; gain names are those of :class:`aapf_pid.Gains`."""

    type: Literal["aapf_pid"] = "aapf_pid"
    x_form: str = "printed"
    alpha: NonNegFloat = _G.alpha
    beta: NonNegFloat = _G.beta
    gamma: NonNegFloat = _G.gamma
    epsilon: NonNegFloat = _G.epsilon
    delta_ix1: NonNegFloat = _G.delta_ix1
    delta_ix2: NonNegFloat = _G.delta_ix2
    delta_iy: NonNegFloat = _G.delta_iy
    delta_iz: NonNegFloat = _G.delta_iz
    delta_dx1: NonNegFloat = _G.delta_dx1
    delta_dx2: NonNegFloat = _G.delta_dx2
    delta_dy: NonNegFloat = _G.delta_dy
    delta_dz: NonNegFloat = _G.delta_dz
    error_rate: Literal["velocity", "difference"] = "velocity"

    @field_validator("x_form")
    @classmethod
    def _x_form(cls, v: str) -> str:
        if v not in X_FORMS:
            raise ValueError(f"must be one of {', '.join(X_FORMS)}")
        return v

    def gains_dict(self) -> dict[str, float]:
        return self.model_dump(exclude={"type", "x_form", "error_rate"})


assert set(AapfPidConfig.model_fields) == {"type", "x_form", "error_rate", *Gains.field_names()}


class AapfPidLoop:
    """The paper's nonlinear PID (eq. 1-18) as an outer loop.

    The limits are not used: the paper feeds eq. 16-18 to the inner loops unclamped, and the
    AAPF's integrals are gated, not clamped (docs/equations.md).
    """

    def __init__(self, config: AapfPidConfig, limits: object = None) -> None:
        self._pid = NonlinearPID(Gains(**config.gains_dict()), x_form=config.x_form)
        self._use_rate = config.error_rate == "velocity"
        self.term_names = TERM_NAMES

    def reset(self) -> None:
        self._pid.reset()

    def update(self, inp: TrackingInput) -> Command:
        out = self._pid.update(
            error_m=inp.error_m,
            error_rate_mps=inp.error_rate_mps if self._use_rate else None,
            leader_speed_mps=inp.leader_speed_mps,
            leader_course_rate_radps=inp.leader_course_rate_radps,
            dt_s=inp.dt_s,
        )
        # The terms in TERM_NAMES order without building the dict of out.terms() (a third of
        # the adapter's cost), and without converting every value to float (another quarter):
        # the two flags stay bools, which the loop's log packs as 1.0/0.0, the bits float() gives.
        return Command(out.heading_offset_rad, out.pitch_rad, out.airspeed_mps, out[0] + out[1:])


SPEC = register_controller(ControllerSpec(
    type="aapf_pid", config=AapfPidConfig, build=AapfPidLoop,
    summary="the paper's AAPF nonlinear PID (eq. 1-18), unclamped"))
