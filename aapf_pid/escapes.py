"""Escapes: opt-in departures from the paper's law (docs/equations.md, section 10).

The paper's law (:class:`aapf_pid.NonlinearPID`) is the default and stays untouched: an
:class:`Escapes` with every field at its default is the paper, and the harness then builds the
plain :class:`~aapf_pid.NonlinearPID`. Each escape answers one measured step of the "ahead
trap" (docs/tuning.md, docs/reproduction/ablation.md):

- ``airspeed_command``: ``"paper"`` is eq. 18, ``|V|``; ``"x_channel"`` commands the
  along-track channel alone, ``PID_x`` (eq. 12-13, before the turn rotation), so a lateral
  error can no longer raise the airspeed setpoint to its maximum while ``V_x`` is near 0.
- ``x_integral_reset``: ``"never"`` (the paper: one accumulator for the whole run);
  ``"zone_change"`` zeroes the x accumulator ``A_x`` when ``r = -e_x`` changes sign (the UAV
  crosses the point), so the integral measures the current excursion only, not every metre
  ever flown ahead of the point.
- ``lateral_speed_limit_mps``: ``None`` (the paper) or ``L > 0``: eq. 16-18 read
  ``V_y`` clipped to ``[-L, L]``.
- ``heading_offset_limit_rad``: ``None`` (the paper) or ``H`` in ``(0, pi]``: the eq. 16
  offset clipped to ``[-H, H]``.
- ``wind_correction``: ``"none"`` (the paper: eq. 16 is the heading, eq. 18 the airspeed),
  ``"triangle"``: eq. 16 is read as the ground track wanted and the airspeed command as the
  ground speed wanted along it; the wind, estimated from what the UAV measures (its ground
  velocity, true airspeed and heading: :class:`aapf_pid.air_data.WindEstimator`, a
  first-order filter of ``wind_filter_s`` [s]), turns them into the heading and airspeed that
  fly them (:func:`aapf_pid.air_data.wind_triangle`); ``"crab"``: the triangle's heading, the
  law's airspeed. The paper's heading loop has no crab angle: in a steady 5 m/s crosswind at
  15 m/s it can only hold the track with a standing lateral error that makes
  ``atan2(V_y, V_x)`` about 19 deg, which is what the measurements found (docs/equations.md
  section 10).
- ``pitch_reference``: ``"attitude"`` (the paper: eq. 17 is a pitch attitude, to which the
  harness adds the trimmed pitch) or ``"flight_path"``: eq. 17 is the flight path angle
  wanted, and the pitch setpoint is that angle plus the estimated angle of attack
  (:class:`aapf_pid.air_data.AlphaEstimator`: the pitch attitude less the air-relative flight
  path from the climb rate and true airspeed, filtered over ``flight_path_filter_s`` [s]).
  The trimmed pitch holds level flight at the trim speed only: once the airspeed command
  moves the UAV to 13 or 19 m/s the angle of attack moves by 2-3 deg, and eq. 17 can only
  supply it from a standing height error. The setpoint is then absolute (:attr:`EscapedPID.absolute_pitch`).
- ``climb_feed_forward``: ``False`` (the paper) or ``True``: the point's climb rate [m/s] is
  added to ``V_z`` before eq. 17-18, as ``n = alpha V_L`` (eq. 2) gives the x axis the point's
  speed: the field of eq. 1-15 is relative to the point, and only its x axis carries the
  point's own velocity, so a climbing point is followed only through a standing height error.

The logged ``velocity_mps`` stays the field's ``V``; only the setpoints (eq. 16-18) and the x
accumulator change.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any

from .air_data import (
    FLIGHT_PATH_FILTER_S,
    PITCH_REFERENCES,
    WIND_CORRECTIONS,
    WIND_FILTER_S,
    AirData,
    check_choice,
)
from .controller import ControllerOutput, NonlinearPID
from .gains import Gains

__all__ = [
    "AIRSPEED_COMMANDS",
    "X_INTEGRAL_RESETS",
    "Escapes",
    "EscapedPID",
    "escaped_setpoints",
    "make_pid",
]

AIRSPEED_COMMANDS = ("paper", "x_channel")
"""``paper``: eq. 18, ``|V|``; ``x_channel``: ``PID_x`` alone."""
X_INTEGRAL_RESETS = ("never", "zone_change")
"""``never``: the paper; ``zone_change``: ``A_x = 0`` when ``r`` changes sign."""
_PI = math.pi
_atan2 = math.atan2
_hypot = math.hypot


def _positive_or_none(name: str, value: Any, upper: float = math.inf) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"Escapes.{name} must be a number > 0 or None, got {value!r}")
    as_float = float(value)
    if not (0.0 < as_float <= upper and math.isfinite(as_float)):
        raise ValueError(f"Escapes.{name} must be in (0, {upper:g}], got {value!r}")
    return as_float


@dataclass(frozen=True, slots=True, kw_only=True)
class Escapes:
    """The opt-in escapes (module docstring); the defaults are the paper's law."""

    airspeed_command: str = "paper"
    x_integral_reset: str = "never"
    lateral_speed_limit_mps: float | None = None
    heading_offset_limit_rad: float | None = None
    wind_correction: str = "none"
    wind_filter_s: float = WIND_FILTER_S  # read only with a wind correction
    pitch_reference: str = "attitude"
    flight_path_filter_s: float = FLIGHT_PATH_FILTER_S  # read only with pitch_reference "flight_path"
    climb_feed_forward: bool = False

    def __post_init__(self) -> None:
        check_choice("airspeed_command", self.airspeed_command, AIRSPEED_COMMANDS)
        check_choice("x_integral_reset", self.x_integral_reset, X_INTEGRAL_RESETS)
        check_choice("wind_correction", self.wind_correction, WIND_CORRECTIONS)
        check_choice("pitch_reference", self.pitch_reference, PITCH_REFERENCES)
        object.__setattr__(self, "lateral_speed_limit_mps",
                           _positive_or_none("lateral_speed_limit_mps", self.lateral_speed_limit_mps))
        object.__setattr__(self, "heading_offset_limit_rad",
                           _positive_or_none("heading_offset_limit_rad", self.heading_offset_limit_rad, _PI))
        if not isinstance(self.climb_feed_forward, bool):
            raise ValueError(f"Escapes.climb_feed_forward must be true or false, got {self.climb_feed_forward!r}")
        for name in ("wind_filter_s", "flight_path_filter_s"):
            filter_s = getattr(self, name)
            if isinstance(filter_s, bool) or not isinstance(filter_s, (int, float)) or not (
                    0.0 <= float(filter_s) < math.inf):
                raise ValueError(f"Escapes.{name} must be a finite number >= 0 [s], got {filter_s!r}")
            object.__setattr__(self, name, float(filter_s))

    @property
    def is_paper(self) -> bool:
        """Nothing departs from the paper: the law is eq. 1-18 as the project reads them."""
        return not self.active()

    def active(self) -> tuple[str, ...]:
        """The names of the fields that depart from the paper, in declaration order (a filter
        only with its estimate in use: without it nothing reads it)."""
        paper = Escapes()
        unread = set()
        if self.wind_correction == "none":
            unread.add("wind_filter_s")
        if self.pitch_reference == "attitude":
            unread.add("flight_path_filter_s")
        return tuple(f.name for f in fields(self) if getattr(self, f.name) != getattr(paper, f.name)
                     and f.name not in unread)


def escaped_setpoints(
    v_x: float, v_y: float, v_z: float, pid_x: float, escapes: Escapes
) -> tuple[float, float, float]:
    """Eq. 16-18 with the escapes: ``(heading offset [rad], pitch [rad], airspeed [m/s])``.

    With ``Escapes()`` this is :func:`aapf_pid.setpoints` exactly (same operations).
    """
    limit_y = escapes.lateral_speed_limit_mps
    if limit_y is not None:
        v_y = -limit_y if v_y < -limit_y else (limit_y if v_y > limit_y else v_y)
    heading = _atan2(v_y, v_x)
    if heading == -_PI:  # keep (-pi, pi], as the paper's setpoints do
        heading = _PI
    limit_h = escapes.heading_offset_limit_rad
    if limit_h is not None:
        heading = -limit_h if heading < -limit_h else (limit_h if heading > limit_h else heading)
    pitch = _atan2(v_z, _hypot(v_x, v_y))
    airspeed = _hypot(v_x, v_y, v_z) if escapes.airspeed_command == "paper" else pid_x
    return heading, pitch, airspeed


class EscapedPID(NonlinearPID):
    """:class:`NonlinearPID` with :class:`Escapes`; the same ``update`` signature and output.

    The integral reset acts before the paper's update (so the new step's rectangle is the
    first of the new excursion); the setpoints are then recomputed from the output's ``V`` and
    ``PID_x`` by :func:`escaped_setpoints`.
    """

    __slots__ = ("_escapes", "_reset_on_cross", "_air")

    def __init__(self, gains: Gains, x_form: str = "printed", escapes: Escapes | None = None,
                 pitch_max_rad: float | None = None) -> None:
        esc = Escapes() if escapes is None else escapes
        if not isinstance(esc, Escapes):
            raise TypeError(f"escapes must be an Escapes, got {type(esc).__name__}")
        self._escapes = esc
        self._reset_on_cross = esc.x_integral_reset == "zone_change"
        self._air = AirData.of(esc, pitch_max_rad)
        super().__init__(gains, x_form)  # its reset() resets the estimates too

    def reset(self) -> None:
        super().reset()
        self._air.reset()

    @property
    def absolute_pitch(self) -> bool:
        """True when the pitch setpoint is the attitude itself (``pitch_reference:
        flight_path``): the harness must not add the trimmed pitch to it."""
        return self._air.absolute_pitch

    @property
    def reads_own_state(self) -> bool:
        """True when :meth:`update` reads the UAV's own measurements or the point's climb rate
        (the air-data escapes, the climb feed-forward): a caller passes them only then."""
        return self._air.active or self._escapes.climb_feed_forward

    @property
    def wind_mps(self) -> tuple[float, float] | None:
        """The last wind estimate in the point's axes [m/s] (with a ``wind_correction``), or None."""
        return None if self._air.wind is None else self._air.wind.wind_mps

    @property
    def escapes(self) -> Escapes:
        return self._escapes

    def __repr__(self) -> str:
        return f"EscapedPID({self._gains!r}, x_form={self._x_form!r}, escapes={self._escapes!r})"

    def update(
        self,
        error_m: tuple[float, float, float],
        error_rate_mps: tuple[float, float, float] | None = None,
        *,
        leader_speed_mps: float,
        leader_course_rate_radps: float = 0.0,
        dt_s: float,
        ground_velocity_mps: tuple[float, ...] | None = None,
        airspeed_mps: float | None = None,
        heading_rel_rad: float | None = None,
        pitch_attitude_rad: float | None = None,
        leader_climb_rate_mps: float = 0.0,
    ) -> ControllerOutput:
        """:meth:`NonlinearPID.update` with the escapes (module docstring).

        With a ``wind_correction`` the UAV's own measurements are required: its ground
        velocity in the point's axes [m/s], true airspeed [m/s] and heading relative to the
        point's course [rad] (:class:`aapf_pid.air_data.WindEstimator`); the output's heading offset (and, with
        ``triangle``, its airspeed) is then that of :func:`aapf_pid.air_data.wind_triangle`. With ``pitch_reference:
        flight_path`` its ground velocity (the climb rate, third), true airspeed and pitch
        attitude [rad] are (:class:`aapf_pid.air_data.AlphaEstimator`); the output's pitch is then eq. 17 plus the
        estimated angle of attack, an attitude, bounded by ``pitch_max_rad`` [rad]; in a step where
        the bound clips it and ``e_z`` pushes further into it the z accumulator keeps its
        previous value (conditional integration). With ``climb_feed_forward`` the point's
        ``leader_climb_rate_mps`` (up) is added to ``V_z`` before eq. 17-18.
        """
        air = self._air
        if air.active:
            needed = {"ground_velocity_mps": ground_velocity_mps, "airspeed_mps": airspeed_mps}
            if air.wind is not None:
                needed["heading_rel_rad"] = heading_rel_rad
            if air.alpha is not None:
                needed["pitch_attitude_rad"] = pitch_attitude_rad
            missing = [k for k, v in needed.items() if v is None]
            if missing:
                raise ValueError(f"the escapes {self._escapes.active()} need the UAV's {', '.join(missing)}")
            values = [*ground_velocity_mps, *(v for k, v in needed.items() if k != "ground_velocity_mps")]  # type: ignore[misc]
            if not math.isfinite(sum(values)):
                raise ValueError(f"the UAV's measurements must be finite, got {needed!r}")
        prev = self._prev
        saved = self._acc_x
        saved_z = self._acc_z
        # r = -e_x; a zone change is (r >= 0) flipping between the last update and this one
        if self._reset_on_cross and prev is not None and (prev[0] <= 0.0) != (error_m[0] <= 0.0):
            self._acc_x = 0.0
        try:
            out = super().update(error_m, error_rate_mps, leader_speed_mps=leader_speed_mps,
                                 leader_course_rate_radps=leader_course_rate_radps, dt_s=dt_s)
        except Exception:
            self._acc_x = saved  # bad input changes no state
            raise
        v_x, v_y, v_z = out[0]
        if self._escapes.climb_feed_forward:
            v_z += leader_climb_rate_mps
        heading, pitch, airspeed = escaped_setpoints(v_x, v_y, v_z, out.pid_x, self._escapes)
        if air.active:
            heading, pitch, airspeed = air.apply(heading, pitch, airspeed, ground_velocity_mps,  # type: ignore[arg-type]
                                                 airspeed_mps, heading_rel_rad, pitch_attitude_rad,  # type: ignore[arg-type]
                                                 leader_course_rate_radps, dt_s)
            sat = air.pitch_saturation
            if sat and (sat > 0) == (error_m[2] > 0.0) and error_m[2] != 0.0:
                self._acc_z = saved_z  # the bound holds the setpoint: no wind-up against it
                out = out._replace(acc_z=saved_z)
            if air.wind is not None:
                heading = math.remainder(heading, 2.0 * _PI)  # keep (-pi, pi], as the paper's setpoints do
                if heading == -_PI:
                    heading = _PI
        return out._replace(heading_offset_rad=heading, pitch_rad=pitch, airspeed_mps=airspeed)


def make_pid(gains: Gains, x_form: str = "printed", escapes: Escapes | None = None,
             pitch_max_rad: float | None = None) -> NonlinearPID:
    """The paper's :class:`NonlinearPID` when ``escapes`` is ``None`` or the paper's, else
    an :class:`EscapedPID` (``pitch_max_rad``: the flight-path pitch's bound): the default is
    the paper's code path itself, not a copy of it."""
    if escapes is None or escapes.is_paper:
        return NonlinearPID(gains, x_form)
    return EscapedPID(gains, x_form, escapes, pitch_max_rad)
