"""An aircraft's level-flight speed envelope, found by trimming its JSBSim model.

:func:`find_envelope` trims the model level (the adapter's :meth:`JSBSimBackend.initialize`,
the trim mode and engine start of its declaration) at ``altitude_m`` from 1 m/s up in 1 m/s
steps until a speed that trimmed is followed by one that does not, then bisects each edge to
``resolution_mps``. A speed counts when JSBSim's trim converges with its controls inside their
ranges (throttle 0..1 and pitch trim -1..1: JSBSim's trim holds them there, and the result is
checked). The envelope is the run of speeds that trim around the first one found (a model
whose trims have a gap is described by its lowest run); its ends are the lowest and highest
speed that trimmed, so each declared end trims. The cruise is the middle of the two: the
paper flies the Zagi at 15 m/s within airspeed limits of 10-20 m/s, near the middle of its
9.5-24 m/s; the middle keeps the largest margin to both ends for another aircraft too.

Each end records the axis that would not trim just beyond it (JSBSim's "Sorry, udot doesn't
appear to be trimmable": udot/throttle, wdot/alpha, qdot/elevator; where JSBSim names none,
the control that the trims inside run out of, extrapolated linearly to the failed speed).
A model that trims nowhere raises :class:`EnvelopeError`, one line naming each axis that would
not trim over which speeds, and what to try. ``aapf-aircraft envelope NAME`` writes the result
into the declaration (:func:`declaration_block`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from harness.backends.base import InitialConditions, Limits, TrimReport
from harness.backends.trim_axes import what_to_try
from harness.core.aircraft import Envelope

SCAN_MPS = (1.0, 100.0, 1.0)  # first, last, step: the scenarios' airspeeds are at most 100 m/s
RESOLUTION_MPS = 0.05
ALTITUDE_M = 150.0  # the shipped scenarios' leader altitude
_LIMITS = Limits(math.radians(30.0), math.radians(15.0), 1.0, 100.0)  # the autopilot's: not used by the trim


class EnvelopeError(RuntimeError):
    """No level trim anywhere: one line with each failed axis, its speeds and what to try."""


@dataclass(frozen=True)
class _Trim:
    v: float
    ok: bool
    axis: str
    throttle: float
    elevator: float


def find_envelope(name: str, root: Path | None = None, *, altitude_m: float = ALTITUDE_M,
                  resolution_mps: float = RESOLUTION_MPS) -> Envelope:
    """The level-flight envelope of aircraft ``name`` of ``root`` (default the project root)."""
    from harness.backends.jsbsim import JSBSimBackend  # the JSBSim import stays lazy

    backend = JSBSimBackend(aircraft=name, root_dir=root)

    def trim(v: float) -> _Trim:
        rep = backend.initialize(InitialConditions(52.0, 21.0, altitude_m, 0.0, v), _LIMITS)
        return _judge(v, rep)

    return search(trim, name=name, altitude_m=altitude_m, resolution_mps=resolution_mps)


def _judge(v: float, rep: TrimReport) -> _Trim:
    ok, axis = rep.ok, rep.axis
    if ok and not 0.0 <= rep.throttle <= 1.0:
        ok, axis = False, "udot/throttle"
    if ok and not -1.0 <= rep.elevator_norm <= 1.0:
        ok, axis = False, "qdot/elevator"
    return _Trim(v, ok, axis, rep.throttle, rep.elevator_norm)


def search(trim: Callable[[float], _Trim], *, name: str, altitude_m: float, resolution_mps: float) -> Envelope:
    """The scan and bisection of :func:`find_envelope` over ``trim(v)`` (separate for tests)."""
    first, last, step = SCAN_MPS
    tried: list[_Trim] = []
    below = low = high = above = None
    v = first
    while v <= last + 1e-9:
        t = trim(v)
        tried.append(t)
        if t.ok and low is None:
            low = high = t
        elif t.ok:
            high = t
        elif low is None:
            below = t
        else:
            above = t
            break
        v += step
    if low is None or high is None:
        raise EnvelopeError(_nowhere(name, altitude_m, tried))
    inner_low = inner_high = None
    if below is not None:
        low, below, inner_low = _bisect(trim, low, below, resolution_mps)
    if above is not None:
        high, above, inner_high = _bisect(trim, high, above, resolution_mps)
    lo = math.ceil(low.v * 100.0 - 1e-6) / 100.0  # rounded inwards: each declared end still trims
    hi = math.floor(high.v * 100.0 + 1e-6) / 100.0
    lo, hi = min(lo, hi), max(lo, hi)
    return Envelope(
        min_level_mps=lo, max_level_mps=hi, cruise_mps=round((lo + hi) / 2.0, 2), altitude_m=altitude_m,
        found_by=f"find_envelope: level trims at {altitude_m:g} m from {first:g} m/s up, ends bisected to "
                 f"{resolution_mps:g} m/s (harness/airframes/envelope.py)",
        min_limited_by=_limit(low, inner_low, below, f"{first:g} m/s, the lowest tried, trims"),
        max_limited_by=_limit(high, inner_high, above, f"{last:g} m/s, the highest tried, trims"))


def _bisect(trim: Callable[[float], _Trim], ok: _Trim, bad: _Trim, resolution_mps: float) -> tuple[_Trim, _Trim, _Trim]:
    """Narrow the edge between a trimmed speed and a failed one; also the trimmed speed before
    the last trimmed one (for extrapolating the controls)."""
    inner = ok
    while abs(bad.v - ok.v) > resolution_mps:
        t = trim(0.5 * (ok.v + bad.v))
        if t.ok:
            inner, ok = ok, t
        else:
            bad = t
    return ok, bad, inner


def _limit(edge: _Trim, inner: _Trim | None, failed: _Trim | None, none: str) -> str:
    if failed is None:
        return none
    axis = failed.axis or _ran_out(edge, inner, failed.v)
    said = "" if failed.axis else " (extrapolated: JSBSim named no axis)"
    return f"{axis or 'no axis named'} at {failed.v:.2f} m/s{said}"


def _ran_out(edge: _Trim, inner: _Trim | None, v: float) -> str:
    """The control that the trims at ``inner`` and ``edge`` extrapolate past its range at ``v``."""
    if inner is None or inner.v == edge.v:
        return ""
    worst, axis = 0.0, ""
    for name, lo, hi, a, b in (("udot/throttle", 0.0, 1.0, inner.throttle, edge.throttle),
                               ("qdot/elevator", -1.0, 1.0, inner.elevator, edge.elevator)):
        at_v = b + (b - a) / (edge.v - inner.v) * (v - edge.v)
        beyond = max(lo - at_v, at_v - hi)
        if beyond > worst:
            worst, axis = beyond, name
    return axis


def _nowhere(name: str, altitude_m: float, tried: list[_Trim]) -> str:
    spans: list[tuple[str, float, float]] = []
    for t in tried:
        axis = t.axis or "no axis named"
        if spans and spans[-1][0] == axis:
            spans[-1] = (axis, spans[-1][1], t.v)
        else:
            spans.append((axis, t.v, t.v))
    parts = [f"{axis} at {a:g}-{b:g} m/s" if a != b else f"{axis} at {a:g} m/s" for axis, a, b in spans]
    advice = [f"{axis}: {what_to_try('' if axis == 'no axis named' else axis)}"
              for axis in dict.fromkeys(a for a, _, _ in spans)]
    return (f"{name}: no level trim at {altitude_m:g} m anywhere from {tried[0].v:g} to {tried[-1].v:g} m/s "
            f"({'; '.join(parts)}); what to try: {' / '.join(advice)}")


def declaration_block(name: str, env: Envelope) -> str:
    """The ``envelope:`` section of ``aircraft/<name>/aircraft.yaml``."""
    return "\n".join([
        "envelope:",
        f"  # Written by `aapf-aircraft envelope {name}`: the speeds at which this model trims level",
        "  # (harness/airframes/envelope.py). Scenario speeds outside them are refused, or adapted with",
        "  # speeds: adapt (docs/limits.md). Measure again rather than edit: tests/test_envelope.py compares.",
        f"  min_level_mps: {env.min_level_mps:g}",
        f"  max_level_mps: {env.max_level_mps:g}",
        f"  cruise_mps: {env.cruise_mps:g}   # the middle of the two",
        f"  altitude_m: {env.altitude_m:g}",
        f"  found_by: {_quoted(env.found_by)}",
        f"  min_limited_by: {_quoted(env.min_limited_by)}",
        f"  max_limited_by: {_quoted(env.max_limited_by)}",
    ]) + "\n"


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
