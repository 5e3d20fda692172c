"""Whether the scenario's wind can be flown against: the gusts' and the ``wind:`` models'.

Each check raises :class:`~harness.core.base.FieldError` naming the dotted field (the gust or
model blowing hardest) and its value. The gusts: one sort and one pass over their starts and
reversals. The models: each one's ``held_wind_ned`` at each event and each boundary of the
route's pieces (harness/config/segments.py).
"""

from __future__ import annotations

import math
from typing import Any

from harness.config.segments import leader_origin, path_pieces, speed_ramp
from harness.core.base import FieldError
from harness.core.path import course_at_rad
from harness.wind.one_minus_cosine import gust_unit_vector_ned

Scenario = Any  # harness.config.scenario.Scenario, which imports this module


def check_gusts_flyable(s: Scenario) -> None:
    """Refuse gusts that the airspeed range or the pitch limit cannot fly against.

    A gust, once started, blows at ``+Vm`` until its reversal and at ``-Vm`` after it: the
    wind the scenario can hold is the sum of the gusts started by then, each at its current
    sign, fully risen. After each start and reversal (in time order) the airspeed needed to
    hold the point's final ground velocity, ``|v_L - w|``, must stay inside the airspeed
    limits. The wind is updated by each event's change, so this is one sort and one pass
    (the 2^n subsets of gusts checked before grew past any wait at 30 gusts). The wind's
    vertical component is checked at the same events (:func:`_check_vertical_wind`).
    """
    if not s.gusts:
        return
    course = math.radians(s.leader.course_deg)
    v_final = s.leader.speed.final_mps
    v_l = (v_final * math.cos(course), v_final * math.sin(course), 0.0)
    lim = s.limits
    events: list[tuple[float, int, float]] = []  # (time, gust, change of its factor)
    for i, g in enumerate(s.gusts):
        events.append((g.start_s, i, 1.0))
        if g.reverse_s is not None:
            events.append((g.reverse_s, i, -2.0))
    events.sort()
    vectors = [tuple(g.amplitude_mps * c for c in gust_unit_vector_ned(g.direction, g.direction_ned, course))
               for g in s.gusts]
    w = [0.0, 0.0, 0.0]
    k = 0
    while k < len(events):
        t = events[k][0]
        changed = []
        while k < len(events) and events[k][0] == t:  # every event at this time, then the check
            _, i, factor = events[k]
            w = [w[a] + factor * vectors[i][a] for a in range(3)]
            changed.append(i)
            k += 1
        need = math.sqrt(sum((v_l[a] - w[a]) ** 2 for a in range(3)))
        if need > lim.airspeed_max_mps or (need < lim.airspeed_min_mps and v_final > 0):
            idx = max(changed, key=lambda i: s.gusts[i].amplitude_mps)
            raise FieldError(
                f"gusts.{idx}.amplitude_mps", s.gusts[idx].amplitude_mps,
                f"needs an airspeed of {need:.1f} m/s at {t:g} s to hold the point's {v_final:g} m/s, outside "
                f"{lim.airspeed_min_mps:g}-{lim.airspeed_max_mps:g} m/s",
            )
        _check_vertical_wind(s, w[2], changed, vectors, t)


def _check_vertical_wind(s: Scenario, w_down_mps: float, changed: list[int], vectors: list[tuple[float, ...]],
                         t_s: float) -> None:
    """Refuse a vertical wind ``w`` [m/s] that the pitch limit cannot hold height against: the
    climb angle relative to the air needed to keep the ground track level, at the scenario's
    highest airspeed, ``asin(|w| / airspeed_max)``, beyond ``limits.pitch_deg``."""
    lim = s.limits
    if w_down_mps == 0.0:
        return
    ratio = abs(w_down_mps) / lim.airspeed_max_mps
    need_deg = 90.0 if ratio >= 1.0 else math.degrees(math.asin(ratio))
    if need_deg <= lim.pitch_deg:
        return
    idx = max(changed, key=lambda i: abs(vectors[i][2]))
    side, act = ("down", "climb") if w_down_mps > 0.0 else ("up", "descent")
    raise FieldError(
        f"gusts.{idx}.amplitude_mps", s.gusts[idx].amplitude_mps,
        f"{abs(w_down_mps):.3g} m/s {side} at {t_s:g} s needs a {need_deg:.1f} deg {act} at "
        f"{lim.airspeed_max_mps:g} m/s, beyond limits.pitch_deg {lim.pitch_deg:g}",
    )


class _Route:
    """The point's course and height at a time, for the wind models' checks (exact: the
    route's pieces, harness/core/path.py)."""

    def __init__(self, leader: Any) -> None:
        self._ramp = speed_ramp(leader)
        self.pieces = path_pieces(leader.segments, self._ramp, leader_origin(leader))
        self._course0_rad = math.radians(leader.course_deg)
        self._alt0_m = leader.alt_m

    def course_at_s(self, t_s: float) -> float:
        return course_at_rad(self.pieces, self._ramp, self._course0_rad, t_s)

    def height_at_s(self, t_s: float) -> float:
        return self._alt0_m + sum(p.vertical_speed_mps * (min(t_s, p.t1_s) - p.t0_s)
                                  for p in self.pieces if t_s > p.t0_s)


def _arc_extremes(c_a: float, c_b: float, w: tuple[float, float, float],
                  v: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """(airspeed, course) of the largest and of the smallest airspeed ``|v u(course) - w|`` over
    the courses from ``c_a`` to ``c_b`` (rad, the point's course moving one way between them):
    an end of the arc, or straight into (or with) the wind's horizontal part if the arc holds it."""

    def need(c: float) -> float:
        return math.sqrt((v * math.cos(c) - w[0]) ** 2 + (v * math.sin(c) - w[1]) ** 2 + w[2] ** 2)

    lo, span = min(c_a, c_b), abs(c_b - c_a)
    candidates = [c_a, c_b]
    if w[0] != 0.0 or w[1] != 0.0:
        for c in (math.atan2(-w[1], -w[0]), math.atan2(w[1], w[0])):  # into the wind, with it
            if (c - lo) % (2.0 * math.pi) <= span:
                candidates.append(c)
    most, least = max(candidates, key=need), min(candidates, key=need)
    return (need(most), most), (need(least), least)


def check_wind_flyable(s: Scenario) -> None:
    """Refuse a ``wind:`` list (with the gusts beside it) that the airspeed range or the pitch
    limit cannot fly against, as :func:`check_gusts_flyable` refuses gusts.

    The wind is each model's ``held_wind_ned`` (fully risen; a model that gives none is not
    checked) plus the gusts' (each at its sign, as above), taken at every event and every
    boundary of the route's pieces, and held until the next; over that span the point's
    final speed is flown along every course it turns through, so a steady wind is met head on
    in an orbit. The fields named are the largest model or gust blowing then."""
    if not s.wind:
        return
    route = _Route(s.leader)
    end_s = s.duration_s
    times = sorted(t for t in {0.0, *(p.t0_s for p in route.pieces), *s.gust_event_times_s()} if t < end_s)
    gust_vectors = [tuple(g.amplitude_mps * c for c in gust_unit_vector_ned(
        g.direction, g.direction_ned, route.course_at_s(g.start_s))) for g in s.gusts]
    v_final = s.leader.speed.final_mps
    lim = s.limits
    for k, t in enumerate(times):
        sources: list[tuple[tuple[str, float], tuple[str, float], tuple[float, float, float]]] = []
        for i, g in enumerate(s.gusts):  # ((horizontal field, value), (vertical field, value), wind)
            if t + 1e-12 >= g.start_s:
                sign = -1.0 if g.reverse_s is not None and t + 1e-12 >= g.reverse_s else 1.0
                named = (f"gusts.{i}.amplitude_mps", g.amplitude_mps)
                sources.append((named, named, (sign * gust_vectors[i][0], sign * gust_vectors[i][1],
                                               sign * gust_vectors[i][2])))
        for i, m in enumerate(s.wind):
            held = m.held_wind_ned(t, route)
            if held is not None and any(held):
                horizontal, vertical = m.flyable_fields
                sources.append(((f"wind.{i}.{horizontal}", getattr(m, horizontal)),
                                (f"wind.{i}.{vertical}", getattr(m, vertical)), held))
        if not sources:
            continue
        w = (sum(src[2][0] for src in sources), sum(src[2][1] for src in sources), sum(src[2][2] for src in sources))
        t_next = times[k + 1] if k + 1 < len(times) else end_s
        most, least = _arc_extremes(route.course_at_s(t), route.course_at_s(t_next), w, v_final)
        if most[0] > lim.airspeed_max_mps or (least[0] < lim.airspeed_min_mps and v_final > 0):
            (field, value), _, _ = max(sources, key=lambda src: math.hypot(src[2][0], src[2][1]))
            need, course = most if most[0] > lim.airspeed_max_mps else least
            raise FieldError(
                field, value,
                f"needs an airspeed of {need:.1f} m/s from {t:g} s to hold the point's {v_final:g} m/s "
                f"(course {math.degrees(course) % 360.0:.0f} deg), outside "
                f"{lim.airspeed_min_mps:g}-{lim.airspeed_max_mps:g} m/s")
        ratio = abs(w[2]) / lim.airspeed_max_mps
        need_deg = 90.0 if ratio >= 1.0 else math.degrees(math.asin(ratio))
        if w[2] != 0.0 and need_deg > lim.pitch_deg:
            _, (field, value), _ = max(sources, key=lambda src: abs(src[2][2]))
            side, act = ("down", "climb") if w[2] > 0.0 else ("up", "descent")
            raise FieldError(
                field, value,
                f"{abs(w[2]):.3g} m/s {side} from {t:g} s needs a {need_deg:.1f} deg {act} at "
                f"{lim.airspeed_max_mps:g} m/s, beyond limits.pitch_deg {lim.pitch_deg:g}")
