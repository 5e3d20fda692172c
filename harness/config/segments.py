"""The pieces of the tracked point's route (``leader.segments``) and what each one flies.

``straight``, ``climb`` and ``turn`` last ``duration_s``. A turn gives its course rate
(``course_rate_deg_s``: the course grows with time, so the radius moves with the speed) or its
radius (``radius_m``: the course grows with the arc length, so the radius holds at any speed,
through the speed ramp too). An ``orbit`` is a loiter on a circle of ``radius_m`` entered
tangentially, where the point is (or about a given centre, joined by a turn and a tangent):
for ``duration_s`` or a number of ``turns``. The side is
the sign (positive: right, the course increasing) or ``direction: left|right`` with a positive
value. The ranges are in docs/limits.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Annotated, Any, ClassVar, Literal, get_args

from pydantic import Field, field_validator, model_validator

from harness.config import checks
from harness.core.base import ConfigModel as _Model, FieldError, FiniteFloat, Number, OmitAtDefault
from harness.core.path import Piece, SpeedRamp, course_at_rad, integrate, side_centre_m

MAX_COURSE_RATE_DEG_S = 30.0  # a turn, by rate or by radius at the point's fastest speed
MIN_RADIUS_M, MAX_RADIUS_M = 1.0, 1e5

_Duration = Annotated[float, Number, Field(gt=0, le=checks.LONG_DURATION_S, allow_inf_nan=False)]
_Position = Annotated[float, Number, Field(ge=-1e5, le=1e5, allow_inf_nan=False)]  # m, the local frame
Direction = Literal["left", "right"]


def _radius(v: float | None) -> float | None:
    if v is not None and not MIN_RADIUS_M <= abs(v) <= MAX_RADIUS_M:
        raise ValueError(f"must be within {MIN_RADIUS_M:g}-{MAX_RADIUS_M:g} m either way (the sign gives the side)")
    return v


def _signed(value: float, direction: Direction | None, name: str) -> float:
    """``value`` with the sign of ``direction`` (right: positive), or as given."""
    if direction is None:
        return value
    if value < 0.0:
        raise FieldError(name, value, f"negative with direction: {direction}; give the side once")
    return value if direction == "right" else -value


class StraightSegment(_Model):
    type: Literal["straight"]
    duration_s: _Duration

    def piece(self, t0_s: float, ramp: SpeedRamp) -> Piece:
        return Piece(t0_s, t0_s + self.duration_s, 0.0, 0.0)


class TurnSegment(OmitAtDefault, _Model):
    """A turn for ``duration_s`` (s): at ``course_rate_deg_s`` or on ``radius_m``, one of them;
    positive turns right, or ``direction`` gives the side."""

    type: Literal["turn"]
    duration_s: _Duration
    course_rate_deg_s: FiniteFloat | None = None
    radius_m: FiniteFloat | None = None
    direction: Direction | None = None

    omit_at_default: ClassVar[tuple[str, ...]] = ("course_rate_deg_s", "radius_m", "direction")

    @field_validator("course_rate_deg_s")
    @classmethod
    def _nonzero(cls, v: float | None) -> float | None:
        if v is not None and v == 0.0:
            raise ValueError("a turn needs a non-zero course rate")
        if v is not None and abs(v) > MAX_COURSE_RATE_DEG_S:
            raise ValueError(f"must be within +-{MAX_COURSE_RATE_DEG_S:g} deg/s")
        return v

    _radius_range = field_validator("radius_m")(_radius)

    @model_validator(mode="after")
    def _one_way(self) -> TurnSegment:
        if (self.course_rate_deg_s is None) == (self.radius_m is None):
            raise FieldError("radius_m", self.radius_m, "a turn takes one of course_rate_deg_s and radius_m")
        self.signed_value()
        return self

    def signed_value(self) -> float:
        """The course rate (deg/s) or the radius (m), signed: positive right."""
        if self.radius_m is not None:
            return _signed(self.radius_m, self.direction, "radius_m")
        assert self.course_rate_deg_s is not None
        return _signed(self.course_rate_deg_s, self.direction, "course_rate_deg_s")

    def piece(self, t0_s: float, ramp: SpeedRamp) -> Piece:
        t1_s = t0_s + self.duration_s
        if self.radius_m is not None:
            return Piece(t0_s, t1_s, 0.0, 0.0, 1.0 / self.signed_value())
        return Piece(t0_s, t1_s, math.radians(self.signed_value()), 0.0)


class ClimbSegment(_Model):
    """Constant vertical speed (positive up), straight course."""

    type: Literal["climb"]
    duration_s: _Duration
    vertical_speed_mps: FiniteFloat

    @field_validator("vertical_speed_mps")
    @classmethod
    def _bounded(cls, v: float) -> float:
        if abs(v) > 10.0:
            raise ValueError("must be within +-10 m/s")
        return v

    def piece(self, t0_s: float, ramp: SpeedRamp) -> Piece:
        return Piece(t0_s, t0_s + self.duration_s, 0.0, self.vertical_speed_mps)


class OrbitSegment(_Model):
    """A loiter on a circle of ``radius_m`` (m) for ``duration_s`` (s) or ``turns`` (full
    circles, by arc length, at any speed). By default it is entered where the point is, tangent
    to its course: the centre is ``radius_m`` to the side. ``centre_north_m`` and
    ``centre_east_m`` (m, the local frame) put the centre anywhere: the point joins the circle
    continuously, by a turn of the orbit's radius and side and then straight along the tangent
    (:func:`join_pieces`), and loiters from there."""

    type: Literal["orbit"]
    radius_m: FiniteFloat
    direction: Direction | None = None
    duration_s: _Duration | None = None
    turns: Annotated[float, Number, Field(gt=0, le=1000, allow_inf_nan=False)] | None = None
    centre_north_m: _Position | None = None
    centre_east_m: _Position | None = None

    _radius_range = field_validator("radius_m")(_radius)

    @model_validator(mode="after")
    def _complete(self) -> OrbitSegment:
        if (self.duration_s is None) == (self.turns is None):
            raise FieldError("turns", self.turns, "an orbit takes one of duration_s and turns")
        if (self.centre_north_m is None) != (self.centre_east_m is None):
            raise FieldError("centre_east_m", self.centre_east_m, "give centre_north_m and centre_east_m together")
        self.signed_radius_m()
        return self

    def signed_radius_m(self) -> float:
        return _signed(self.radius_m, self.direction, "radius_m")

    def piece(self, t0_s: float, ramp: SpeedRamp) -> Piece:
        radius_m = self.signed_radius_m()
        if self.duration_s is not None:
            t1_s = t0_s + self.duration_s
        else:
            assert self.turns is not None
            t1_s = ramp.time_at_arc_s(ramp.arc_m(t0_s) + 2.0 * math.pi * abs(radius_m) * self.turns)
        return Piece(t0_s, t1_s, 0.0, 0.0, 1.0 / radius_m)

    def join_pieces(self, t0_s: float, ramp: SpeedRamp, north_m: float, east_m: float,
                    course_rad: float) -> tuple[Piece, ...]:
        """The orbit about its given centre from the point at (``north_m``, ``east_m``) on
        ``course_rad`` at ``t0_s``: a turn on the circle of the same radius and side tangent to
        the course, straight along the two circles' common tangent (parallel to the line between
        their centres, as long as it), then the loiter; each piece ends where the next is tangent."""
        assert self.centre_north_m is not None and self.centre_east_m is not None
        radius_m = self.signed_radius_m()
        first_n, first_e = side_centre_m(north_m, east_m, course_rad, radius_m)
        d_n, d_e = self.centre_north_m - first_n, self.centre_east_m - first_e
        straight_m = math.hypot(d_n, d_e)
        pieces: list[Piece] = []
        t_s = t0_s
        if straight_m > 0.0:
            along = math.atan2(d_e, d_n)
            turn_rad = (along - course_rad if radius_m > 0.0 else course_rad - along) % (2.0 * math.pi)
            for length_m, curvature in ((abs(radius_m) * turn_rad, 1.0 / radius_m), (straight_m, 0.0)):
                if length_m > 0.0:
                    t1_s = ramp.time_at_arc_s(ramp.arc_m(t_s) + length_m)
                    pieces.append(Piece(t_s, t1_s, 0.0, 0.0, curvature))
                    t_s = t1_s
        return (*pieces, self.piece(t_s, ramp)) if math.isfinite(t_s) else (*pieces, Piece(t_s, t_s, 0.0, 0.0))


SEGMENT_MODELS = (StraightSegment, TurnSegment, ClimbSegment, OrbitSegment)
Segment = Annotated[StraightSegment | TurnSegment | ClimbSegment | OrbitSegment, Field(discriminator="type")]
SEGMENT_TYPES = frozenset(get_args(m.model_fields["type"].annotation)[0] for m in SEGMENT_MODELS)
"""The union's tags, which pydantic puts in an error's location (left out of the message)."""


def speed_ramp(leader: Any) -> SpeedRamp:
    sp = leader.speed
    return SpeedRamp(sp.initial_mps, sp.final_mps, sp.ramp_s)


Origin = tuple[float, float, float]
"""The route's start: north and east (m, the local frame) and course (rad)."""


def segment_pieces(segments: Sequence[Any], ramp: SpeedRamp, origin: Origin | None = None) -> list[tuple[Piece, ...]]:
    """Each segment's pieces, in order: one, or an orbit's join and loiter about a given centre
    (which needs the route's ``origin`` to find where the point is)."""
    groups: list[tuple[Piece, ...]] = []
    flown: list[Piece] = []
    t = 0.0
    for seg in segments:
        if getattr(seg, "centre_north_m", None) is not None and math.isfinite(t):
            if origin is None:
                raise ValueError("an orbit about a given centre needs the route's origin")
            north_m, east_m, course_rad = pose_at(flown, ramp, origin, t)
            group = seg.join_pieces(t, ramp, north_m, east_m, course_rad)
        else:
            group = (seg.piece(t, ramp),)
        groups.append(group)
        flown.extend(group)
        t = group[-1].t1_s
    return groups


def path_pieces(segments: Sequence[Any], ramp: SpeedRamp, origin: Origin | None = None) -> list[Piece]:
    """The route's pieces in order, then straight on for ever."""
    pieces = [p for group in segment_pieces(segments, ramp, origin) for p in group]
    t = pieces[-1].t1_s if pieces else 0.0
    pieces.append(Piece(t, math.inf, 0.0, 0.0))
    return pieces


def leader_origin(leader: Any) -> Origin:
    return (leader.north_m, leader.east_m, math.radians(leader.course_deg))


def pose_at(pieces: Sequence[Piece], ramp: SpeedRamp, origin: Origin, t0_s: float) -> Origin:
    """Where the point is (north, east; m, the local frame) and its course (rad) at ``t0_s``, the
    end of ``pieces``: the sampler's integration (harness/core/path.py) on their ends."""
    course0_rad = origin[2]
    # The chord rule is exact but for a turn by rate while the speed changes: substeps there.
    grid = {p.t1_s for p in pieces} | {t0_s} | ({ramp.ramp_s} if 0.0 < ramp.ramp_s < t0_s else set())
    if any(p.course_rate_radps != 0.0 and p.t0_s < ramp.ramp_s for p in pieces):
        end_s = min(ramp.ramp_s, t0_s)
        grid |= {end_s * k / 2000 for k in range(1, 2000)}
    tail = [*pieces, Piece(t0_s, math.inf, 0.0, 0.0)]
    pos, _ = integrate(tail, ramp, course0_rad, 0.0, sorted(t for t in grid if 0.0 < t <= t0_s))
    n_m, e_m, _ = pos[t0_s] if t0_s > 0.0 else (0.0, 0.0, 0.0)
    return n_m + origin[0], e_m + origin[1], course_at_rad(tail, ramp, course0_rad, t0_s)


def check_path(leader: Any) -> None:
    """What a segment alone cannot say: a radius flown at the point's speeds, an orbit that
    ends and that reaches its given centre. Fields relative to ``leader``."""
    ramp = speed_ramp(leader)
    fastest_mps = ramp.fastest_mps()
    groups = segment_pieces(leader.segments, ramp, leader_origin(leader))
    for i, seg in enumerate(leader.segments):
        radius_m = getattr(seg, "radius_m", None)
        if radius_m is not None:
            rate_deg_s = math.degrees(fastest_mps / abs(radius_m))
            if rate_deg_s > MAX_COURSE_RATE_DEG_S:
                raise FieldError(f"segments.{i}.radius_m", radius_m,
                                 f"turns at {rate_deg_s:.3g} deg/s at the point's fastest speed {fastest_mps:g} m/s, "
                                 f"beyond {MAX_COURSE_RATE_DEG_S:g} deg/s")
        group = groups[i]
        if len(group) > 1 and not math.isfinite(group[-2].t1_s):
            raise FieldError(f"segments.{i}.centre_north_m", (seg.centre_north_m, seg.centre_east_m),
                             "never reached: the point stops (speed.final_mps 0) on its way to the circle")
        if not math.isfinite(group[-1].t1_s):
            raise FieldError(f"segments.{i}.turns", getattr(seg, "turns", None),
                             "never completes: the point stops (speed.final_mps 0) before")
