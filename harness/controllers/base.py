"""What every outer loop shares: its input, its output, its interface.

The loop hands each controller a :class:`TrackingInput` and gets a :class:`Command`
(heading offset from the point's course, pitch, airspeed) plus the terms it wants logged.
Concrete controllers are one module each beside this one, declared to
:mod:`harness.controllers.registry` (``aapf-run --list controllers`` lists them).

``output_limits(limits)`` takes the scenario's saturations (a
:class:`harness.backends.base.Limits`) so that a baseline clamps its outputs, and stops
integrating, where the aircraft's autopilot will saturate anyway; without them it uses the
paper's (airspeed 10-20 m/s, pitch +-15 deg, roll +-30 deg).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NamedTuple, Protocol

from baselines._common import OutputLimits

if TYPE_CHECKING:
    from harness.backends.base import Limits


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
    airspeed_mps: float  # true airspeed
    dt_s: float
    uav_heading_rel_rad: float  # the UAV's heading minus the point's course (not wrapped)
    uav_pitch_rad: float  # the UAV's pitch attitude
    uav_roll_rad: float = 0.0  # the UAV's bank angle (positive right wing down)


class Command(NamedTuple):
    """The outer loop's setpoints (offset from the point's course) and its logged terms."""

    heading_offset_rad: float
    pitch_rad: float
    airspeed_mps: float
    terms: tuple[float, ...]  # in the order of the controller's ``term_names``; a flag may be a bool (logged 1.0/0.0)


ErrorLaw = Callable[[float, float, float, float, float, float, float, float, float], tuple[Any, ...]]
"""``law(ex, ey, ez, rx, ry, rz, leader_speed_mps, leader_course_rate_radps, dt_s) -> terms``: an
outer loop's command from the error [m] and its rate [m/s] (point axes), the point's speed
[m/s] and course rate [rad/s] and the period [s] alone (:meth:`aapf_pid.NonlinearPID.step`):
its logged terms as a plain tuple in ``term_names`` order, ``terms[3:6]`` the heading offset
[rad], pitch [rad] and airspeed [m/s]. The loop calls it instead of ``update``; it must give
the command and terms ``update`` gives."""


class OuterLoop(Protocol):
    """``term_names``: the logged terms; an outer loop whose pitch setpoint is the attitude
    itself (not eq. 17's angle, to which the harness adds the trimmed pitch) has a true
    ``absolute_pitch`` attribute (read once, when its loop is built). One whose command is an
    :data:`ErrorLaw` may name it in an ``error_law`` attribute (read once; None: ``update``)."""

    term_names: tuple[str, ...]

    def reset(self) -> None: ...

    def update(self, inp: TrackingInput) -> Command: ...


def output_limits(limits: Limits | None = None) -> OutputLimits:
    """:class:`baselines.OutputLimits` from a :class:`harness.backends.base.Limits` (None: the paper's)."""
    if limits is None:
        return OutputLimits()
    return OutputLimits(airspeed_min_mps=limits.airspeed_min_mps, airspeed_max_mps=limits.airspeed_max_mps,
                        pitch_max_rad=limits.pitch_limit_rad, roll_max_rad=limits.roll_limit_rad)


class BaselineLoop:
    """A law of :mod:`baselines` as an outer loop: built from ``config.gains()`` and the
    limits, its output tuple ``(heading offset, pitch, airspeed, *terms)`` made a Command."""

    _law_class: type
    term_names: tuple[str, ...]

    def __init__(self, config: Any, limits: Limits | None = None) -> None:
        self._law = self._law_class(config.gains(), output_limits(limits))

    def reset(self) -> None:
        self._law.reset()

    @staticmethod
    def _command(out: Any) -> Command:
        return Command(out[0], out[1], out[2], tuple(float(v) for v in out[3:]))
