"""Outer-loop controllers behind one small interface, built from the scenario.

The loop hands each controller a :class:`TrackingInput` and gets a :class:`Command`
(heading offset from the point's course, pitch, airspeed) plus the terms it wants logged.
The AAPF-PID of :mod:`aapf_pid` is the default; the baselines of :mod:`baselines` plug in
beside it by ``controller.type`` (docs/baselines.md):

- ``aapf_pid``: :class:`AapfPidLoop`, the paper's nonlinear PID (eq. 1-18), unclamped;
- ``linear_pid``: :class:`LinearPidLoop`, a linear PID per axis;
- ``symmetric_apf``: :class:`SymmetricApfLoop`, the quadratic potential with feed-forward;
- ``pursuit``: :class:`PursuitLoop`, L1 guidance + speed PI + pitch PI.

``build_controller(config, limits)`` takes the scenario's saturations (a
:class:`harness.backend.Limits`) so that a baseline clamps its outputs, and stops
integrating, where the aircraft's autopilot will saturate anyway; without them it uses the
paper's (airspeed 10-20 m/s, pitch +-15 deg, roll +-30 deg).
"""

from __future__ import annotations

from typing import Callable, NamedTuple, Protocol

from aapf_pid import TERM_NAMES, Gains, NonlinearPID
from baselines import (
    LINEAR_PID_TERM_NAMES,
    PURSUIT_TERM_NAMES,
    SYMMETRIC_APF_TERM_NAMES,
    LinearPID,
    OutputLimits,
    PursuitL1,
    SymmetricAPF,
)


class TrackingInput(NamedTuple):
    """What an outer loop may use, in the point's axes (x ahead, y right, z up), SI.

    A NamedTuple, not a frozen dataclass: one is built every update and the dataclass's
    ``__init__`` cost more than the AAPF law itself (docs/performance.md).
    """

    error_m: tuple[float, float, float]
    error_rate_mps: tuple[float, float, float] | None
    leader_speed_mps: float
    leader_course_rate_radps: float
    uav_velocity_mps: tuple[float, float, float]  # ground velocity of the UAV, point axes
    airspeed_mps: float
    dt_s: float


class Command(NamedTuple):
    """The outer loop's setpoints (offset from the point's course) and its logged terms."""

    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    terms: tuple[float, ...]  # in the order of the controller's ``term_names``


class OuterLoop(Protocol):
    term_names: tuple[str, ...]

    def reset(self) -> None: ...

    def update(self, inp: TrackingInput) -> Command: ...


def output_limits(limits=None) -> OutputLimits:
    """:class:`baselines.OutputLimits` from a :class:`harness.backend.Limits` (None: the paper's)."""
    if limits is None:
        return OutputLimits()
    return OutputLimits(airspeed_min_mps=limits.airspeed_min_mps, airspeed_max_mps=limits.airspeed_max_mps,
                        pitch_max_rad=limits.pitch_limit_rad, roll_max_rad=limits.roll_limit_rad)


class AapfPidLoop:
    """The paper's nonlinear PID (eq. 1-18) as an outer loop.

    The limits are not used: the paper feeds eq. 16-18 to the inner loops unclamped, and the
    AAPF's integrals are gated, not clamped (equations.md).
    """

    def __init__(self, config, limits=None) -> None:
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
        # the adapter's cost); the two flags become 0.0/1.0 as in terms().
        return Command(out.heading_offset_rad, out.pitch_rad, out.airspeed_mps, out[0] + tuple(map(float, out[1:])))


class _BaselineLoop:
    """A law of :mod:`baselines` as an outer loop: built from ``config.gains()`` and the
    limits, its output tuple ``(heading offset, pitch, airspeed, *terms)`` made a Command."""

    _law_class: type
    term_names: tuple[str, ...]

    def __init__(self, config, limits=None) -> None:
        self._law = self._law_class(config.gains(), output_limits(limits))

    def reset(self) -> None:
        self._law.reset()

    @staticmethod
    def _command(out) -> Command:
        return Command(out[0], out[1], out[2], tuple(float(v) for v in out[3:]))


class LinearPidLoop(_BaselineLoop):
    """``controller.type: linear_pid`` (:class:`baselines.LinearPID`)."""

    _law_class = LinearPID
    term_names = LINEAR_PID_TERM_NAMES

    def __init__(self, config, limits=None) -> None:
        super().__init__(config, limits)
        self._use_rate = config.error_rate == "velocity"

    def update(self, inp: TrackingInput) -> Command:
        return self._command(self._law.update(inp.error_m, inp.error_rate_mps if self._use_rate else None,
                                              leader_speed_mps=inp.leader_speed_mps, dt_s=inp.dt_s))


class SymmetricApfLoop(_BaselineLoop):
    """``controller.type: symmetric_apf`` (:class:`baselines.SymmetricAPF`)."""

    _law_class = SymmetricAPF
    term_names = SYMMETRIC_APF_TERM_NAMES

    def update(self, inp: TrackingInput) -> Command:
        return self._command(self._law.update(inp.error_m, leader_speed_mps=inp.leader_speed_mps, dt_s=inp.dt_s))


class PursuitLoop(_BaselineLoop):
    """``controller.type: pursuit`` (:class:`baselines.PursuitL1`)."""

    _law_class = PursuitL1
    term_names = PURSUIT_TERM_NAMES

    def update(self, inp: TrackingInput) -> Command:
        return self._command(self._law.update(
            inp.error_m, inp.uav_velocity_mps, leader_speed_mps=inp.leader_speed_mps,
            leader_course_rate_radps=inp.leader_course_rate_radps, dt_s=inp.dt_s))


_FACTORIES: dict[str, Callable[..., OuterLoop]] = {
    "aapf_pid": AapfPidLoop,
    "linear_pid": LinearPidLoop,
    "symmetric_apf": SymmetricApfLoop,
    "pursuit": PursuitLoop,
}


def build_controller(config, limits=None) -> OuterLoop:
    """The outer loop for a ``controller`` config; ``limits``: a :class:`harness.backend.Limits`
    (the scenario's saturations) or None for the paper's."""
    return _FACTORIES[config.type](config, limits)
