"""Outer-loop controllers behind one small interface, built from the scenario.

The loop hands each controller a :class:`TrackingInput` and gets a :class:`Command`
(heading offset from the point's course, pitch, airspeed) plus the terms it wants logged.
The AAPF-PID of :mod:`aapf_pid` is the default; baselines plug in beside it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

from aapf_pid import TERM_NAMES, Gains, NonlinearPID


@dataclass(frozen=True, slots=True)
class TrackingInput:
    """What an outer loop may use, in the point's axes (x ahead, y right, z up), SI."""

    error_m: tuple[float, float, float]
    error_rate_mps: tuple[float, float, float] | None
    leader_speed_mps: float
    leader_course_rate_radps: float
    uav_velocity_mps: tuple[float, float, float]  # ground velocity of the UAV, point axes
    airspeed_mps: float
    dt_s: float


@dataclass(frozen=True, slots=True)
class Command:
    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    terms: tuple[float, ...]  # in the order of the controller's ``term_names``


class OuterLoop(Protocol):
    term_names: tuple[str, ...]

    def reset(self) -> None: ...

    def update(self, inp: TrackingInput) -> Command: ...


class AapfPidLoop:
    """The paper's nonlinear PID (eq. 1-18) as an outer loop."""

    def __init__(self, config) -> None:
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
        return Command(out.heading_offset_rad, out.pitch_rad, out.airspeed_mps, tuple(out.terms().values()))


_FACTORIES: dict[str, Callable[[object], OuterLoop]] = {"aapf_pid": AapfPidLoop}


def build_controller(config) -> OuterLoop:
    return _FACTORIES[config.type](config)
