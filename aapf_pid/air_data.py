"""The air-data escapes' pieces (docs/equations.md section 10): what a small UAV can estimate of
the air it flies in, from its own measurements, and how a law's setpoints are flown through it.

- :class:`WindEstimator`: the horizontal wind in the tracked point's axes, ground velocity less
  true airspeed along the heading, filtered;
- :func:`wind_triangle`: the heading and airspeed that fly a ground track and speed in a wind;
- :class:`AlphaEstimator`: the angle of attack, pitch attitude less the air-relative flight path;
- :class:`AirData`: both applied to any law's ``(heading offset, pitch, airspeed)``, used by
  :class:`aapf_pid.EscapedPID` and by the harness's linear PID alike.

Pure: plain floats and :mod:`math`, no I/O.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = [
    "FLIGHT_PATH_FILTER_S",
    "PITCH_REFERENCES",
    "WIND_CORRECTIONS",
    "WIND_FILTER_S",
    "AirData",
    "AlphaEstimator",
    "WindEstimator",
    "check_choice",
    "wind_triangle",
]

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
"""The default time constant of the wind estimate [s]: the raw estimate carries the sideslip
and the bank-tilted angle of attack of every turn, which the crab feeds back into the heading
loop (docs/equations.md section 10)."""

_hypot = math.hypot
_asin = math.asin
_cos = math.cos
_sin = math.sin


def check_choice(name: str, value: Any, choices: tuple[str, ...]) -> None:
    """Raise ``ValueError`` naming the escape (``Escapes.<name>``) unless ``value`` is one of ``choices``."""
    if value not in choices:
        raise ValueError(f"Escapes.{name} must be one of {choices}, got {value!r}")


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


class AirData:
    """The two air-data escapes on any law's setpoints, for the AAPF-PID (:class:`EscapedPID`)
    and the linear PID alike: the wind triangle (``wind_correction``, with its
    :class:`WindEstimator`) and the flight-path pitch (``pitch_reference``, with its
    :class:`AlphaEstimator`). At ``"none"`` and ``"attitude"`` it holds no estimator and
    :meth:`apply` is not to be called (:attr:`active` is False).

    ``pitch_max_rad`` (> 0, or None: unbounded) bounds the flight-path pitch setpoint (eq. 17
    plus the angle of attack, an attitude) to ``+-pitch_max_rad``; :attr:`pitch_saturation` is
    then +1 or -1 after an :meth:`apply` that clamped it up or down, else 0, so that the law
    can stop its vertical integral from winding up against the bound."""

    __slots__ = ("wind", "alpha", "_crab_only", "pitch_max_rad", "pitch_saturation")

    def __init__(self, wind_correction: str = "none", wind_filter_s: float = WIND_FILTER_S,
                 pitch_reference: str = "attitude", flight_path_filter_s: float = FLIGHT_PATH_FILTER_S,
                 pitch_max_rad: float | None = None) -> None:
        check_choice("wind_correction", wind_correction, WIND_CORRECTIONS)
        check_choice("pitch_reference", pitch_reference, PITCH_REFERENCES)
        if pitch_max_rad is not None and not 0.0 < pitch_max_rad < 0.5 * math.pi:
            raise ValueError(f"pitch_max_rad must be in (0, pi/2) or None, got {pitch_max_rad!r}")
        self.wind = WindEstimator(wind_filter_s) if wind_correction != "none" else None
        self.alpha = AlphaEstimator(flight_path_filter_s) if pitch_reference == "flight_path" else None
        self._crab_only = wind_correction == "crab"
        self.pitch_max_rad = pitch_max_rad
        self.pitch_saturation = 0

    @classmethod
    def of(cls, escapes: Any, pitch_max_rad: float | None = None) -> AirData:
        """From an :class:`aapf_pid.Escapes` (or any object with the four fields)."""
        return cls(escapes.wind_correction, escapes.wind_filter_s, escapes.pitch_reference,
                   escapes.flight_path_filter_s, pitch_max_rad)

    @property
    def active(self) -> bool:
        return self.wind is not None or self.alpha is not None

    @property
    def absolute_pitch(self) -> bool:
        """True with the flight-path pitch: the pitch setpoint is then the attitude itself, to
        which the harness must not add the trimmed pitch."""
        return self.alpha is not None

    def reset(self) -> None:
        if self.wind is not None:
            self.wind.reset()
        if self.alpha is not None:
            self.alpha.reset()
        self.pitch_saturation = 0

    def apply(self, heading_rad: float, pitch_rad: float, airspeed_mps: float,
              ground_velocity_mps: tuple[float, ...], true_airspeed_mps: float, heading_rel_rad: float,
              pitch_attitude_rad: float, course_rate_radps: float, dt_s: float) -> tuple[float, float, float]:
        """A law's ``(heading offset, pitch, airspeed)`` setpoints through the active escapes:
        the heading offset read as a track and the airspeed as a ground speed (the wind
        triangle; with ``crab`` the airspeed kept), the pitch as a flight path angle with the
        estimated angle of attack added and bounded by ``pitch_max_rad``
        (:attr:`pitch_saturation`). The UAV's measurements as :class:`WindEstimator` and
        :class:`AlphaEstimator` take them; one step of ``dt_s`` [s] of each estimate."""
        if self.wind is not None:
            w_x, w_y = self.wind.update(ground_velocity_mps, true_airspeed_mps, heading_rel_rad,
                                        course_rate_radps, dt_s)
            heading_rad, air = wind_triangle(heading_rad, airspeed_mps, w_x, w_y, true_airspeed_mps)
            if not self._crab_only:
                airspeed_mps = air
        if self.alpha is not None:
            pitch_rad += self.alpha.update(pitch_attitude_rad, ground_velocity_mps[2], true_airspeed_mps, dt_s)
            bound = self.pitch_max_rad
            self.pitch_saturation = 0
            if bound is not None:
                if pitch_rad > bound:
                    pitch_rad, self.pitch_saturation = bound, 1
                elif pitch_rad < -bound:
                    pitch_rad, self.pitch_saturation = -bound, -1
        return heading_rad, pitch_rad, airspeed_mps
