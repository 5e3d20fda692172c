"""A scenario's speeds against the flown aircraft's envelope (``envelope:`` of its declaration,
:class:`harness.core.aircraft.Envelope`; docs/limits.md, "Speeds and the aircraft's envelope").

The speeds are the point's (``leader.speed.initial_mps``, ``final_mps``), the UAV's initial
airspeed (``uav.airspeed_mps``; each follower's ``start.airspeed_mps`` in a formation) and the
airspeed limits (``limits.airspeed_min_mps``, ``airspeed_max_mps``). The flown aircraft are the
scenario's ``aircraft`` (no followers), or the followers' and a leader aircraft's; one without a
declared envelope is not checked. On a backend that does not fly the aircraft's JSBSim model
(the point mass) nothing is checked.

``speeds: check`` (default): :func:`check_speeds` refuses, in the scenario's validation, a speed
outside the envelope, naming the field, the value and the envelope. ``speeds: adapt``:
:func:`adapt_speeds`, applied to the document after its overrides, flies the scenario at the
aircraft's speeds when one of them lies outside: every speed not set explicitly (by ``--set``,
a sweep's ``set`` or grid) is multiplied by ``cruise_mps / leader.speed.final_mps`` (the point's
settled speed goes to the aircraft's cruise, the others keep their ratio to it) and clamped into
the envelope; ``divergence.stall_airspeed_mps`` is scaled the same way, at most to the envelope's
lowest speed. Speeds that all lie inside are left as written (the shipped aircraft fly the
shipped scenarios unchanged). Gusts and turbulence are not scaled. Several flown aircraft adapt
to the speeds they share (the intersection of their envelopes, its middle as the cruise). A
flown aircraft without an envelope is refused under ``speeds: adapt``: nothing to adapt to.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from harness.config.outer_scaling import flies_the_model, scale_route
from harness.core.aircraft import AircraftError, Envelope, adapt_speed, load_aircraft
from harness.core.base import FieldError

Scenario = Any  # harness.config.scenario.Scenario, which imports this module

# (path, default): the checked speeds of a single-UAV scenario; a follower's start airspeed is added per follower
CHECKED = ((("leader", "speed", "initial_mps"), 15.0), (("leader", "speed", "final_mps"), 15.0),
           (("limits", "airspeed_min_mps"), 10.0), (("limits", "airspeed_max_mps"), 20.0))
UAV = (("uav", "airspeed_mps"), 15.0)
STALL = (("divergence", "stall_airspeed_mps"), 7.0)
FOLLOWER_START = 15.0


def _envelopes(names: Sequence[Any]) -> list[tuple[str, Envelope]]:
    out = []
    for name in dict.fromkeys(names):
        if not isinstance(name, str):
            continue  # validation reports it
        try:
            env = load_aircraft(name).envelope
        except AircraftError:
            continue  # a missing or bad aircraft is reported on its own
        if env is not None:
            out.append((name, env))
    return out


def _refuse_without_envelope(flown: Sequence[Any], envs: list[tuple[str, Envelope]]) -> None:
    """``speeds: adapt`` needs every flown aircraft's envelope: without one there is nothing to
    adapt to, and the run would fail its trim at the scenario's own speeds."""
    have = {n for n, _ in envs}
    for name in dict.fromkeys(flown):
        if not isinstance(name, str) or name in have:
            continue
        try:
            load_aircraft(name)
        except AircraftError:
            continue  # a missing or bad aircraft is reported on its own
        raise FieldError("speeds", "adapt", f"aircraft {name} declares no envelope to adapt to (find it with "
                         f"`aapf-aircraft envelope {name}`, or give the speeds and speeds: check)")


def _flown(aircraft: Any, leader: tuple[str, Any], followers: Sequence[Any]) -> list[Any]:
    if not followers:
        return [aircraft]
    kind, name = leader
    return [*followers, *([name or aircraft] if kind == "aircraft" else [])]


def check_speeds(s: Scenario) -> None:
    """Refuse a speed of ``s`` outside a flown aircraft's envelope (FieldError, one line)."""
    if not type(s.backend).flies_aero_tables:
        return
    followers = [f.aircraft for f in s.followers]
    point, lim = s.leader.speed, s.limits
    shared = [("leader.speed.initial_mps", point.initial_mps), ("leader.speed.final_mps", point.final_mps),
              ("limits.airspeed_min_mps", lim.airspeed_min_mps), ("limits.airspeed_max_mps", lim.airspeed_max_mps)]
    for name, env in _envelopes(_flown(s.aircraft, (s.leader.type, s.leader.aircraft), followers)):
        own = [("uav.airspeed_mps", s.uav.airspeed_mps)] if not s.followers else [
            (f"followers.{i}.start.airspeed_mps", f.start.airspeed_mps) for i, f in enumerate(s.followers)
            if f.aircraft == name]
        for field, value in shared + own:
            if not env.holds(value):
                hint = ("speeds: adapt leaves the speeds set explicitly as they are" if s.speeds == "adapt" else
                        "fly it at the aircraft's speeds with speeds: adapt (--set speeds=adapt), or set the speed")
                raise FieldError(field, value, f"outside the level-flight envelope of {name} "
                                 f"({env.describe(name)}); {hint}")


def _get(data: Mapping[str, Any], path: Sequence[str], default: Any) -> Any:
    node: Any = data
    for part in path:
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, Mapping) and node.get(part) is not None:
            node = node[part]
        else:
            return default
    return node


def _put(data: dict, path: Sequence[str], value: float) -> bool:
    """Write ``value`` at ``path`` (mappings made where missing); False, writing nothing, where the
    document holds something else on the way (validation reports it)."""
    node: Any = data
    for part in path[:-1]:
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, dict) and isinstance(node.get(part, {}), (dict, list)):
            node = node.setdefault(part, {})
        else:
            return False
    if not isinstance(node, dict):
        return False
    node[path[-1]] = value
    return True


def _number(value: Any) -> float | None:
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def adapt_speeds(data: dict, given: Sequence[tuple[str, ...]], notes: list[str] | None = None) -> None:
    """Rewrite, in place, the speeds of the document ``data`` that asks ``speeds: adapt`` (the
    rule of the module docstring); ``given``: the dotted paths set explicitly, kept as set."""
    if data.get("speeds") != "adapt" or not flies_the_model(data.get("backend")):
        return
    raw_followers = data.get("followers") or []
    followers = [_get(f, ("aircraft",), "zagi") for f in raw_followers] if isinstance(raw_followers, list) else []
    leader: Mapping[str, Any] = data["leader"] if isinstance(data.get("leader"), Mapping) else {}
    aircraft = data.get("aircraft") or "zagi"
    if not isinstance(aircraft, str) or not all(isinstance(n, str) for n in followers):
        return  # validation reports it
    flown = _flown(aircraft, (str(leader.get("type") or "virtual"), leader.get("aircraft")), followers)
    envs = _envelopes(flown)
    _refuse_without_envelope(flown, envs)
    if not envs:
        return
    lo, hi = max(e.min_level_mps for _, e in envs), min(e.max_level_mps for _, e in envs)
    if lo > hi:
        raise FieldError("speeds", "adapt", "the envelopes of " + ", ".join(
            f"{n} ({e.min_level_mps:g}-{e.max_level_mps:g} m/s)" for n, e in envs) + " share no speed")
    cruise = envs[0][1].cruise_mps if len(envs) == 1 else round((lo + hi) / 2.0, 2)
    starts = [(("followers", str(i), "start", "airspeed_mps"), FOLLOWER_START) for i in range(len(followers))]
    fields = [*CHECKED, *([UAV] if not followers else starts)]
    values = [(path, _number(_get(data, path, default))) for path, default in fields]
    if all(v is None or lo <= v <= hi for _, v in values):
        return  # every speed inside: flown as written
    reference = _number(_get(data, ("leader", "speed", "final_mps"), 15.0))
    if not reference or reference <= 0.0:
        raise FieldError("leader.speed.final_mps", reference, "speeds: adapt scales the speeds to the point's, "
                         "which must be above 0")
    k = cruise / reference

    def explicit(path: tuple[str, ...]) -> bool:
        return any(path[: len(g)] == g for g in given)

    changed = []
    for path, v in values:
        if v is None or explicit(path):
            continue
        new = adapt_speed(v, k, lo, hi)
        if new != v and _put(data, path, new):
            changed.append(f"{'.'.join(path)} {v:g} -> {new:g}")
    stall_path, stall_default = STALL
    stall = _number(_get(data, stall_path, stall_default))
    if stall is not None and not explicit(stall_path):
        new = round(min(lo, stall * k), 3)
        if new != stall and _put(data, stall_path, new):
            changed.append(f"{'.'.join(stall_path)} {stall:g} -> {new:g}")
    if notes is not None and changed:
        names = ", ".join(n for n, _ in envs)
        notes.append(f"speeds: adapt: to the envelope of {names} ({lo:g}-{hi:g} m/s), every speed x {k:.4g} "
                     f"(cruise {cruise:g} m/s / the point's {reference:g} m/s), clamped into it: " + ", ".join(changed))
    scale_route(data, k, given, notes)
