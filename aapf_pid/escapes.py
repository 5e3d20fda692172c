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
  velocity, true airspeed and heading: :class:`WindEstimator`, a first-order filter of
  ``wind_filter_s`` [s]), turns them into the heading and airspeed that fly them
  (:func:`wind_triangle`); ``"crab"``: the triangle's heading, the law's airspeed. The
  paper's heading loop has no crab angle: in a steady 5 m/s crosswind at 15 m/s it can only
  hold the track with a standing lateral error that makes ``atan2(V_y, V_x)`` about 19 deg,
  which is what the measurements found (docs/equations.md section 10).
- ``pitch_reference``: ``"attitude"`` (the paper: eq. 17 is a pitch attitude, to which the
  harness adds the trimmed pitch) or ``"flight_path"``: eq. 17 is the flight path angle
  wanted, and the pitch setpoint is that angle plus the estimated angle of attack
  (:class:`AlphaEstimator`: the pitch attitude less the air-relative flight path from the
  climb rate and true airspeed, filtered over ``flight_path_filter_s`` [s]). The trimmed
  pitch holds level flight at the trim speed only: once the airspeed command moves the UAV to
  13 or 19 m/s the angle of attack moves by 2-3 deg, and eq. 17 can only supply it from a
  standing height error. The setpoint is then absolute (:attr:`EscapedPID.absolute_pitch`).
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

from .controller import ControllerOutput, NonlinearPID
from .gains import Gains

__all__ = [
    "AIRSPEED_COMMANDS",
    "X_INTEGRAL_RESETS",
    "Escapes",
    "EscapedPID",
    "AlphaEstimator",
    "PITCH_REFERENCES",
    "WIND_CORRECTIONS",
    "WindEstimator",
    "escaped_setpoints",
    "make_pid",
    "wind_triangle",
]

AIRSPEED_COMMANDS = ("paper", "x_channel")
"""``paper``: eq. 18, ``|V|``; ``x_channel``: ``PID_x`` alone."""
X_INTEGRAL_RESETS = ("never", "zone_change")
"""``never``: the paper; ``zone_change``: ``A_x = 0`` when ``r`` changes sign."""
WIND_CORRECTIONS = ("none", "triangle", "crab")
"""``none``: the paper (eq. 16-18 are heading and airspeed); ``triangle``: ground track and
speed, through the wind triangle with the estimated wind; ``crab``: the track through the
triangle (the crab angle), the airspeed as the law commands it."""
PITCH_REFERENCES = ("attitude", "flight_path")
"""``attitude``: eq. 17 is a pitch attitude (the paper); ``flight_path``: a flight path angle,
the estimated angle of attack added."""
FLIGHT_PATH_FILTER_S = 0.3
"""The default time constant of the angle-of-attack estimate [s]."""
WIND_FILTER_S = 0.5
"""The default time constant of the wind estimate [s]: the raw estimate carries the
sideslip of every roll (about 1 m/s RMS on the Zagi), which fed back unfiltered drives a
lateral limit cycle (docs/equations.md section 10)."""

_PI = math.pi
_atan2 = math.atan2
_hypot = math.hypot
_asin = math.asin
_cos = math.cos
_sin = math.sin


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
        if self.airspeed_command not in AIRSPEED_COMMANDS:
            raise ValueError(f"Escapes.airspeed_command must be one of {AIRSPEED_COMMANDS}, "
                             f"got {self.airspeed_command!r}")
        if self.x_integral_reset not in X_INTEGRAL_RESETS:
            raise ValueError(f"Escapes.x_integral_reset must be one of {X_INTEGRAL_RESETS}, "
                             f"got {self.x_integral_reset!r}")
        object.__setattr__(self, "lateral_speed_limit_mps",
                           _positive_or_none("lateral_speed_limit_mps", self.lateral_speed_limit_mps))
        object.__setattr__(self, "heading_offset_limit_rad",
                           _positive_or_none("heading_offset_limit_rad", self.heading_offset_limit_rad, _PI))
        if self.wind_correction not in WIND_CORRECTIONS:
            raise ValueError(f"Escapes.wind_correction must be one of {WIND_CORRECTIONS}, "
                             f"got {self.wind_correction!r}")
        if self.pitch_reference not in PITCH_REFERENCES:
            raise ValueError(f"Escapes.pitch_reference must be one of {PITCH_REFERENCES}, "
                             f"got {self.pitch_reference!r}")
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


class WindEstimator:
    """The horizontal wind in the tracked point's axes [m/s], from what the UAV measures.

    The raw estimate is the ground velocity minus the air velocity, the air velocity taken as
    the true airspeed along the heading (no sideslip, level flight):
    ``w = v_ground - V_a (cos psi_rel, sin psi_rel)``, ``psi_rel`` the heading relative to the
    point's course. It is filtered to first order with time constant ``filter_s`` [s]
    (0: the raw estimate), in the point's axes, the previous estimate first rotated by the
    point's turn over the step (the wind is fixed in the earth's axes, the point's axes turn).
    The first update after :meth:`reset` takes the raw estimate.
    """

    __slots__ = ("_filter_s", "_w")

    def __init__(self, filter_s: float = WIND_FILTER_S) -> None:
        if not 0.0 <= filter_s < math.inf:
            raise ValueError(f"filter_s must be finite and >= 0, got {filter_s!r}")
        self._filter_s = float(filter_s)
        self._w: tuple[float, float] | None = None

    @property
    def wind_mps(self) -> tuple[float, float] | None:
        """The last estimate ``(w_x, w_y)`` [m/s] (along the point's course, to its right), or None."""
        return self._w

    def reset(self) -> None:
        self._w = None

    def update(self, ground_velocity_mps: tuple[float, ...], airspeed_mps: float, heading_rel_rad: float,
               course_rate_radps: float, dt_s: float) -> tuple[float, float]:
        """One step of ``dt_s`` [s]; returns the filtered ``(w_x, w_y)`` [m/s].

        ``ground_velocity_mps``: the UAV's ground velocity in the point's axes (x, y first);
        ``airspeed_mps``: true airspeed; ``heading_rel_rad``: the UAV's heading minus the
        point's course; ``course_rate_radps``: the point's course rate (positive right).
        """
        raw_x = ground_velocity_mps[0] - airspeed_mps * _cos(heading_rel_rad)
        raw_y = ground_velocity_mps[1] - airspeed_mps * _sin(heading_rel_rad)
        w = self._w
        if w is None or self._filter_s == 0.0:
            new = (raw_x, raw_y)
        else:
            px, py = w
            turn = course_rate_radps * dt_s
            if turn != 0.0:  # the point's axes turned right by `turn`: the fixed wind turns left in them
                c, s = _cos(turn), _sin(turn)
                px, py = px * c + py * s, -px * s + py * c
            a = dt_s / (self._filter_s + dt_s)
            new = (px + a * (raw_x - px), py + a * (raw_y - py))
        if not math.isfinite(new[0] + new[1]):
            raise ValueError(f"non-finite wind estimate from ground velocity {tuple(ground_velocity_mps)!r}, "
                             f"airspeed {airspeed_mps!r}, heading {heading_rel_rad!r}")
        self._w = new
        return new


class AlphaEstimator:
    """The angle of attack [rad] from what the UAV measures: its pitch attitude less the
    air-relative flight path angle ``asin(climb rate / V_a)`` (wings level, no vertical wind,
    the climb rate from its navigation), filtered to first order over ``filter_s`` [s] from
    the first raw value after :meth:`reset`."""

    __slots__ = ("_filter_s", "_alpha")

    def __init__(self, filter_s: float = FLIGHT_PATH_FILTER_S) -> None:
        if not 0.0 <= filter_s < math.inf:
            raise ValueError(f"filter_s must be finite and >= 0, got {filter_s!r}")
        self._filter_s = float(filter_s)
        self._alpha: float | None = None

    @property
    def alpha_rad(self) -> float | None:
        return self._alpha

    def reset(self) -> None:
        self._alpha = None

    def update(self, pitch_rad: float, climb_rate_mps: float, airspeed_mps: float, dt_s: float) -> float:
        """One step of ``dt_s`` [s]: pitch attitude [rad], climb rate (up) [m/s], true airspeed
        [m/s] in; the filtered estimate [rad] out."""
        q = climb_rate_mps / airspeed_mps if airspeed_mps > 0.0 else 0.0
        raw = pitch_rad - _asin(-1.0 if q < -1.0 else (1.0 if q > 1.0 else q))
        old = self._alpha
        new = raw if old is None or self._filter_s == 0.0 else old + dt_s / (self._filter_s + dt_s) * (raw - old)
        if not math.isfinite(new):
            raise ValueError(f"non-finite angle-of-attack estimate from pitch {pitch_rad!r}, "
                             f"climb rate {climb_rate_mps!r}, airspeed {airspeed_mps!r}")
        self._alpha = new
        return new


def wind_triangle(track_rad: float, ground_speed_mps: float, wind_x_mps: float, wind_y_mps: float,
                  airspeed_mps: float) -> tuple[float, float]:
    """The heading and airspeed that fly a ground track and speed in a wind (the wind triangle).

    ``track_rad``: the ground track wanted, relative to the point's course (eq. 16 read as a
    track); ``ground_speed_mps``: the ground speed wanted along it (the law's airspeed command
    read as a ground speed); ``wind_*``: the wind in the point's axes; ``airspeed_mps``: the
    true airspeed flown, which the crab is computed for (the command may be out of the
    autopilot's limits; the crab has to be right for the speed the UAV has).

    Returns ``(heading_rad, airspeed_mps)``, the heading relative to the point's course:
    ``heading = track - asin(w_perp / V_a)`` (clipped to +-90 deg when the wind across the
    track is faster than the UAV) and ``airspeed = hypot(max(S - w_along, 0), w_perp)``,
    ``w_along`` and ``w_perp`` the wind along and to the right of the track. In calm air
    both are the inputs unchanged.
    """
    c, s = _cos(track_rad), _sin(track_rad)
    w_along = wind_x_mps * c + wind_y_mps * s
    w_perp = -wind_x_mps * s + wind_y_mps * c
    q = w_perp / airspeed_mps if airspeed_mps > 0.0 else (0.0 if w_perp == 0.0 else math.copysign(1.0, w_perp))
    q = -1.0 if q < -1.0 else (1.0 if q > 1.0 else q)
    air_along = ground_speed_mps - w_along
    if air_along < 0.0:  # the wind along the track is faster than wanted: no tailward airspeed
        air_along = 0.0
    return track_rad - _asin(q), _hypot(air_along, w_perp)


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

    __slots__ = ("_escapes", "_reset_on_cross", "_wind", "_crab_only", "_alpha")

    def __init__(self, gains: Gains, x_form: str = "printed", escapes: Escapes | None = None) -> None:
        esc = Escapes() if escapes is None else escapes
        if not isinstance(esc, Escapes):
            raise TypeError(f"escapes must be an Escapes, got {type(esc).__name__}")
        self._escapes = esc
        self._reset_on_cross = esc.x_integral_reset == "zone_change"
        self._wind = WindEstimator(esc.wind_filter_s) if esc.wind_correction != "none" else None
        self._crab_only = esc.wind_correction == "crab"
        self._alpha = AlphaEstimator(esc.flight_path_filter_s) if esc.pitch_reference == "flight_path" else None
        super().__init__(gains, x_form)  # its reset() resets the estimates too

    def reset(self) -> None:
        super().reset()
        if self._wind is not None:
            self._wind.reset()
        if self._alpha is not None:
            self._alpha.reset()

    @property
    def absolute_pitch(self) -> bool:
        """True when the pitch setpoint is the attitude itself (``pitch_reference:
        flight_path``): the harness must not add the trimmed pitch to it."""
        return self._alpha is not None

    @property
    def wind_mps(self) -> tuple[float, float] | None:
        """The last wind estimate in the point's axes [m/s] (with a ``wind_correction``), or None."""
        return None if self._wind is None else self._wind.wind_mps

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
        point's course [rad] (:class:`WindEstimator`); the output's heading offset (and, with
        ``triangle``, its airspeed) is then that of :func:`wind_triangle`. With ``pitch_reference:
        flight_path`` its ground velocity (the climb rate, third), true airspeed and pitch
        attitude [rad] are (:class:`AlphaEstimator`); the output's pitch is then eq. 17 plus the
        estimated angle of attack, an attitude. With ``climb_feed_forward`` the point's
        ``leader_climb_rate_mps`` (up) is added to ``V_z`` before eq. 17-18.
        """
        wind, alpha = self._wind, self._alpha
        if wind is not None or alpha is not None:
            needed = {"ground_velocity_mps": ground_velocity_mps, "airspeed_mps": airspeed_mps}
            if wind is not None:
                needed["heading_rel_rad"] = heading_rel_rad
            if alpha is not None:
                needed["pitch_attitude_rad"] = pitch_attitude_rad
            missing = [k for k, v in needed.items() if v is None]
            if missing:
                raise ValueError(f"the escapes {self._escapes.active()} need the UAV's {', '.join(missing)}")
            values = [*ground_velocity_mps, *(v for k, v in needed.items() if k != "ground_velocity_mps")]  # type: ignore[misc]
            if not math.isfinite(sum(values)):
                raise ValueError(f"the UAV's measurements must be finite, got {needed!r}")
        prev = self._prev
        saved = self._acc_x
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
        if wind is not None:
            w_x, w_y = wind.update(ground_velocity_mps, airspeed_mps, heading_rel_rad,  # type: ignore[arg-type]
                                   leader_course_rate_radps, dt_s)
            heading, air = wind_triangle(heading, airspeed, w_x, w_y, airspeed_mps)  # type: ignore[arg-type]
            if not self._crab_only:
                airspeed = air
            heading = math.remainder(heading, 2.0 * _PI)  # keep (-pi, pi], as the paper's setpoints do
            if heading == -_PI:
                heading = _PI
        if alpha is not None:
            pitch += alpha.update(pitch_attitude_rad, ground_velocity_mps[2], airspeed_mps, dt_s)  # type: ignore[arg-type,index]
        return out._replace(heading_offset_rad=heading, pitch_rad=pitch, airspeed_mps=airspeed)


def make_pid(gains: Gains, x_form: str = "printed", escapes: Escapes | None = None) -> NonlinearPID:
    """The paper's :class:`NonlinearPID` when ``escapes`` is ``None`` or the paper's, else
    an :class:`EscapedPID`: the default is the paper's code path itself, not a copy of it."""
    if escapes is None or escapes.is_paper:
        return NonlinearPID(gains, x_form)
    return EscapedPID(gains, x_form, escapes)
