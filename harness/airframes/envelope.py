"""An aircraft's level-flight speed envelope, found by trimming its JSBSim model.

:func:`find_envelope` trims the model level (the adapter's :meth:`JSBSimBackend.initialize`,
the trim mode and engine start of its declaration) at ``altitude_m``, at whole speeds from where
a lift coefficient of :data:`CL_CEILING` would hold the model's weight (1 m/s steps to 20 m/s,
10 % above) until one trims, then up the trimmed run in 1 m/s steps until one does not; each
edge is bisected on whole speeds to neighbours and then to ``resolution_mps`` (:func:`search`).
The ends are those of a scan of every whole speed from 1 m/s, in fewer of the costly failed
trims below the stall. A speed counts when JSBSim's trim converges with its controls inside
their ranges (throttle 0..1 and pitch trim -1..1: JSBSim's trim holds them there, and the result
is checked). The envelope is the run of speeds that trim around the first one found, going on
upwards past a failure that is JSBSim's trim rather than a limit (one that names neither the
throttle nor the elevator, both short of their ends: up to :data:`GAP_TRIES` whole speeds are
tried beyond it; the c310 fails at 51-56 m/s between trims at 50 and 57 m/s, with the throttle
at 0.67); its ends are the lowest and highest
speed that trimmed, trimmed again once rounded (moved inwards until they do), so each declared
end trims. The search stops at :data:`SCAN_CAP_MPS`, the harness's top speed, and says so, or after the
first :data:`STOPPED_TRIES` speeds where every trim left an engine stopped. The
cruise is the middle of the two: the paper flies the Zagi at 15 m/s within airspeed limits of
10-20 m/s, near the middle of its 9.5-24 m/s; the middle keeps the largest margin to both ends
for another aircraft too. Where JSBSim's trim itself fails (:func:`jsbsim_trim_broken`), the search
is made again with flown trims (:mod:`harness.backends.flown_trim`; :data:`FLOWN`).

Each end records the axis that would not trim just beyond it (JSBSim's "Sorry, udot doesn't
appear to be trimmable": udot/throttle, wdot/alpha, qdot/elevator; where JSBSim names none,
the control that the trims inside run out of, extrapolated linearly to the failed speed), the
control at its end and the last trim's values. A model that trims nowhere raises
:class:`EnvelopeError`, one line naming each axis that would not trim over which speeds, and
what to try. ``aapf-aircraft envelope NAME`` writes the result into the declaration
(:func:`declaration_block`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from harness.backends.base import InitialConditions, Limits, TrimReport
from harness.backends.trim_axes import what_to_try
from harness.core.aircraft import Envelope

SCAN_FIRST_MPS = 1
# The harness's top speed: a scenario's speeds and a declared envelope are at most 100 m/s
# (harness/config/scenario.py, harness/core/aircraft.py), so the search stops there and says so.
SCAN_CAP_MPS = 100
# No clean wing lifts more: below the speed at which this lift coefficient holds the weight no
# speed can trim level, so the scan starts there.
CL_CEILING = 3.0
SCAN_STEP_FRACTION = 0.1  # the scan's step up to the first trim, of the speed (whole m/s, at least 1)
RESOLUTION_MPS = 0.05
ALTITUDE_M = 150.0  # the shipped scenarios' leader altitude
LAT_DEG, LON_DEG = 52.0, 21.0  # where the trims are (checkup.py trims the declared ends at the same place)
_LIMITS = Limits(math.radians(30.0), math.radians(15.0), 1.0, 100.0)  # the autopilot's: not used by the trim
ENDS_TRIED = 10  # declared ends moved inwards by 0.01 m/s at most this often until they trim
# Past a failed trim above the run that names neither the throttle nor the elevator, with both
# short of ROOM of their range at the last trim, a gap of up to this many failed whole speeds is bridged.
GAP_TRIES = 8
ROOM = 0.95
# The scan gives up once this many speeds in a row, from the first, failed with the engines stopped
# (or diverged) by JSBSim's trim: a failed trim costs seconds, and the scan would go on to the cap.
STOPPED_TRIES = 3


class EnvelopeError(RuntimeError):
    """No level trim anywhere: one line with each failed axis, its speeds and what to try."""

    def __init__(self, message: str, trim_broken: str = "") -> None:
        super().__init__(message)
        self.trim_broken = trim_broken  # why JSBSim's trim itself failed (jsbsim_trim_broken); "" if not


@dataclass(frozen=True)
class _Trim:
    v: float
    ok: bool
    axis: str
    throttle: float
    elevator: float
    alpha_deg: float = math.nan
    stopped: bool = False  # the engines stopped (or diverged) in the failed trim
    nan: bool = False  # JSBSim's trim itself diverged: NaN accelerations


Progress = Callable[[float, bool, int], None]  # (speed tried, it trimmed, trims so far)


def level_ic(altitude_m: float, airspeed_mps: float) -> InitialConditions:
    """The level start every trim of the envelope flies from (and `check`'s of its ends)."""
    return InitialConditions(LAT_DEG, LON_DEG, altitude_m, 0.0, airspeed_mps)


def find_envelope(name: str, root: Path | None = None, *, altitude_m: float = ALTITUDE_M,
                  resolution_mps: float = RESOLUTION_MPS, progress: Progress | None = None,
                  fly_if_broken: bool = True, after: EnvelopeError | None = None) -> Envelope:
    """The level-flight envelope of aircraft ``name`` of ``root`` (default the project root).

    Where JSBSim's trim is broken (:func:`jsbsim_trim_broken`) the search runs again with flown
    trims; with ``fly_if_broken`` false it raises instead, the error's ``trim_broken`` saying why,
    so that the caller can first try a lever that mends JSBSim's trim; ``after``, such an error,
    skips JSBSim's search and flies at once."""
    from harness.backends import properties as P
    from harness.backends.jsbsim import JSBSimBackend  # the JSBSim import stays lazy

    backend = JSBSimBackend(aircraft=name, root_dir=root)
    weight_n = backend.get_property(P.WEIGHT) * P.N_PER_LBF
    area_m2 = backend.get_property(P.WING_AREA) * P.M_PER_FT ** 2

    tried: list[_Trim] = []

    def trim(v: float) -> _Trim:
        rep = backend.initialize(level_ic(altitude_m, v), _LIMITS)
        tried.append(_judge(v, rep))
        return tried[-1]

    floor_mps = lowest_lift_speed(weight_n, area_m2, altitude_m)
    declared = backend.trim_method == "flown"
    if after is None:
        try:
            env = search(trim, name=name, altitude_m=altitude_m, resolution_mps=resolution_mps,
                         floor_mps=floor_mps, progress=progress, flown=declared)
        except EnvelopeError as err:
            why = "" if declared else jsbsim_trim_broken(tried)
            if not why:
                raise
            after = EnvelopeError(str(err), trim_broken=why)
            if not fly_if_broken:
                raise after from None
        else:
            if not declared:
                return env
            return env.model_copy(update={"found_by": f"{FLOWN}, as its declaration's trim.method says: "
                                          + env.found_by})
    why = after.trim_broken
    backend.trim_method = "flown"
    done, counted = len(tried), progress  # the count goes on from JSBSim's trims
    progress = None if counted is None else lambda v, ok, n: counted(v, ok, done + n)  # noqa: E731
    try:
        env = search(trim, name=name, altitude_m=altitude_m, resolution_mps=resolution_mps, floor_mps=floor_mps,
                     progress=progress, flown=True)
    except EnvelopeError as flown_err:
        raise EnvelopeError(f"{after}; flown instead ({why}): {str(flown_err).removeprefix(name + ': ')}") from None
    return env.model_copy(update={"found_by": f"{FLOWN}, as {why}: " + env.found_by})


FLOWN = "flown level trims (harness/backends/flown_trim.py)"  # found_by's head: trim.method flown


def jsbsim_trim_broken(tried: list[_Trim]) -> str:
    """Why JSBSim's trim itself fails, where it trimmed nowhere: every trim stopped an engine (the
    p51d's, whose throttle its FCS moves), or some diverged to NaN; "" otherwise."""
    if not tried or any(t.ok for t in tried):
        return ""
    if all(t.stopped for t in tried):
        return "JSBSim's trim stopped the engines at every speed tried"
    nan = [t.v for t in tried if t.nan]
    return f"JSBSim's trim diverged (NaN) at {_speeds(sorted(set(nan)))} m/s" if nan else ""


def found_by_flying(env: Envelope) -> bool:
    """Whether ``env`` was found by flown trims (so the aircraft declares ``trim.method: flown``)."""
    return env.found_by.startswith(FLOWN)


def trim_method_line(env: Envelope) -> str:
    """The ``trim.method`` line an envelope found by flying writes into the declaration."""
    why = env.found_by.removeprefix(FLOWN + ", as ").partition(":")[0]
    return f"  method: flown   # {why}: every trim flies the model level until settled (harness/backends/flown_trim.py)"


def lowest_lift_speed(weight_n: float, area_m2: float, altitude_m: float) -> float:
    """The speed at which :data:`CL_CEILING` holds ``weight_n`` level (1 m/s if the model gives
    no weight or wing area)."""
    from harness.airframes.adopt import isa_density_kgpm3

    if not (math.isfinite(weight_n) and math.isfinite(area_m2) and weight_n > 0 and area_m2 > 0):
        return float(SCAN_FIRST_MPS)
    return math.sqrt(2.0 * weight_n / (isa_density_kgpm3(altitude_m) * area_m2 * CL_CEILING))


def _judge(v: float, rep: TrimReport) -> _Trim:
    ok, axis = rep.ok, rep.axis
    if ok and not 0.0 <= rep.throttle <= 1.0:
        ok, axis = False, "udot/throttle"
    if ok and not -1.0 <= rep.elevator_norm <= 1.0:
        ok, axis = False, "qdot/elevator"
    return _Trim(v, ok, axis, rep.throttle, rep.elevator_norm, math.degrees(rep.alpha_rad),
                 not ok and bool(rep.engines_stopped), not ok and rep.diverged)


def _next(v: int) -> int:
    """The scan's next speed: 1 m/s steps to 20 m/s, then about 10 % (whole m/s), ending on the cap."""
    return min(SCAN_CAP_MPS, v + max(1, int(v * SCAN_STEP_FRACTION)))


def search(trim: Callable[[float], _Trim], *, name: str, altitude_m: float, resolution_mps: float,
           floor_mps: float = SCAN_FIRST_MPS, progress: Progress | None = None, flown: bool = False) -> Envelope:
    """The scan and bisection of :func:`find_envelope` over ``trim(v)`` (separate for tests).

    Whole speeds from ``floor_mps`` up (1 m/s steps, 10 % above 20 m/s) to the first that trims
    (down in 1 m/s steps where the first tried already does), then on up in 1 m/s steps to the
    first that does not; the lower edge is bisected on whole speeds to two neighbours, each edge
    then to ``resolution_mps``. The failed trims below the stall are the costly ones (JSBSim
    iterates to its limit), the 1 m/s scan of the trimmed run is cheap."""
    tried: list[_Trim] = []

    def at(v: float) -> _Trim:
        t = trim(float(v))
        tried.append(t)
        if progress is not None:
            progress(v, t.ok, len(tried))
        return t

    start = max(SCAN_FIRST_MPS, min(SCAN_CAP_MPS, int(floor_mps)))
    below = low = None
    v = start
    while low is None:
        t = at(v)
        if t.ok:
            low = t
        else:
            below = t
        if v >= SCAN_CAP_MPS:
            break
        if len(tried) >= STOPPED_TRIES and all(x.stopped for x in tried):
            raise EnvelopeError(_stopped(name, altitude_m, tried, flown))
        v = _next(v)
    if low is None:
        raise EnvelopeError(_nowhere(name, altitude_m, tried))
    while below is None and low.v > SCAN_FIRST_MPS:  # the first speed tried trims: down to its edge
        t = at(low.v - 1)
        low, below = (t, None) if t.ok else (low, t)
    high, above = low, None
    up = int(low.v)
    gaps: list[tuple[float, float]] = []
    while up < SCAN_CAP_MPS and above is None:  # 1 m/s steps: the run the first trim is in
        up += 1
        t = at(up)
        high, above = (t, None) if t.ok else (high, t)
        if above is not None and _has_room(high, above):  # JSBSim's trim, not a limit: look past it
            for ahead in range(up + 1, min(SCAN_CAP_MPS, up + GAP_TRIES) + 1):
                t = at(ahead)
                if t.ok:
                    gaps.append((float(up), ahead - 1.0))
                    high, above, up = t, None, ahead
                    break
    inner_low = inner_high = None
    if below is not None:
        low, below = _whole(at, low, below)
        low, below, inner_low = _bisect(at, low, below, resolution_mps)
    if above is not None:
        high, above = _whole(at, high, above)
        high, above, inner_high = _bisect(at, high, above, resolution_mps)
    lo = _trimmed_end(at, math.ceil(low.v * 100.0 - 1e-6) / 100.0, +0.01)  # inwards: each declared end trims
    hi = _trimmed_end(at, math.floor(high.v * 100.0 + 1e-6) / 100.0, -0.01)
    if not lo < hi:  # a single speed, or a band narrower than the rounding: nothing to fly between
        raise EnvelopeError(f"{name}: trims level at {altitude_m:g} m only at {low.v:.2f}-{high.v:.2f} m/s, no "
                            f"range of speeds to fly (below: {_limit(low, inner_low, below, 'none', 'low')}; above: "
                            f"{_limit(high, inner_high, above, 'none', 'high')})")
    cap = f"{SCAN_CAP_MPS:g} m/s, the search's cap (the harness flies no faster), trims: the model's top is above it"
    return Envelope(
        min_level_mps=lo, max_level_mps=hi, cruise_mps=round((lo + hi) / 2.0, 2), altitude_m=altitude_m,
        found_by=f"find_envelope: level trims at {altitude_m:g} m from {start:g} m/s (lift coefficient "
                 f"{CL_CEILING:g}) up to the cap of {SCAN_CAP_MPS:g} m/s, ends bisected to {resolution_mps:g} m/s "
                 "(harness/airframes/envelope.py)" + _gaps_text(gaps),
        min_limited_by=_limit(low, inner_low, below, f"{SCAN_FIRST_MPS:g} m/s, the lowest tried, trims", "low"),
        max_limited_by=_limit(high, inner_high, above, cap, "high"))


def _has_room(last: _Trim, failed: _Trim) -> bool:
    """Whether a failed trim above the trimmed ``last`` is JSBSim's trim failing to converge rather
    than a limit: it names neither the throttle nor the elevator, and both had room at ``last``.
    Level flight between two speeds that trim is physical (the drag is convex in the speed, the
    throttle and the elevator monotone), so the search looks past such a failure."""
    return (not failed.axis.startswith(("udot", "qdot")) and last.throttle < ROOM
            and abs(last.elevator) < ROOM)


def _gaps_text(gaps: list[tuple[float, float]]) -> str:
    if not gaps:
        return ""
    spans = ", ".join(f"{a:g}" if a == b else f"{a:g}-{b:g}" for a, b in gaps)
    return (f"; inside it JSBSim's trim did not converge at {spans} m/s, with the throttle and the elevator "
            "short of their ends on both sides (flown, not trimmed there)")


def _whole(at: Callable[[float], _Trim], ok: _Trim, bad: _Trim) -> tuple[_Trim, _Trim]:
    """A trimmed and a failed whole speed narrowed to neighbours, by bisection on whole speeds."""
    while abs(bad.v - ok.v) > 1:
        t = at(float(int((ok.v + bad.v) / 2.0)))
        ok, bad = (t, bad) if t.ok else (ok, t)
    return ok, bad


def _trimmed_end(at: Callable[[float], _Trim], v: float, inwards: float) -> float:
    """``v`` if it trims, else the first of up to :data:`ENDS_TRIED` speeds ``inwards`` of it that
    does (a trim's convergence is not monotone in speed at an edge); ``v`` if none does."""
    for k in range(ENDS_TRIED):
        u = round(v + k * inwards, 2)
        if at(u).ok:
            return u
    return v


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


def _limit(edge: _Trim, inner: _Trim | None, failed: _Trim | None, none: str, side: str) -> str:
    """What ends the run at ``failed``: the axis and, from the last trim inside, the control that
    is at its end (the throttle at full, the elevator at its stop) or, for the angle of attack,
    where it was."""
    if failed is None:
        return none
    axis = failed.axis or _ran_out(edge, inner, failed.v)
    said = "" if failed.axis else " (extrapolated: JSBSim named no axis)"
    last = (f"throttle {edge.throttle:.3f}, elevator {edge.elevator:+.3f}"
            + (f", alpha {edge.alpha_deg:+.1f} deg" if math.isfinite(edge.alpha_deg) else ""))
    if axis.startswith("udot") and edge.throttle >= 0.9:
        why = "the throttle at full"
    elif axis.startswith("qdot") and abs(edge.elevator) >= 0.9:
        why = "the elevator at its stop"
    elif axis.startswith("wdot"):
        why = ("the wing at its highest lift" if side == "low" else
               "no angle of attack JSBSim's trim can find; not the throttle nor the elevator")
    else:
        why = ""
    return (f"{axis or 'no axis named'} at {failed.v:.2f} m/s{said}" + (f": {why}" if why else "")
            + f" (the last trim, at {edge.v:.2f} m/s: {last})")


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


def _stopped(name: str, altitude_m: float, tried: list[_Trim], flown: bool = False) -> str:
    speeds = ", ".join(f"{t.v:g}" for t in tried)
    how = "flying level" if flown else "JSBSim's trim"
    why = "" if flown else "; its steady-state search marches the engines in 0.5 s steps"
    return (f"{name}: no level trim at {altitude_m:g} m: its engines stopped in {how} at each of the first "
            f"{len(tried)} speeds tried ({speeds} m/s{why}), "
            "so the search stops; what to try: check propulsion.start and propulsion.levers (a propeller blade held "
            "nearer its fine stop, a governor), or the model's engine and propeller files")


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
    cap = (f", the search's cap: the harness flies no faster, and {name}'s wing lacks the lift for level flight up "
           "to it (its level flight, if any, is faster)" if tried[-1].axis == "wdot/alpha" else
           ", the search's cap (the harness flies no faster)")
    nan = [t.v for t in tried if t.nan]
    diverged = (f": JSBSim's own trim diverged (NaN accelerations) at {_speeds(nan)} m/s and converged nowhere "
                "else" if nan else "")
    return (f"{name}: no level trim at {altitude_m:g} m anywhere from {tried[0].v:g} to {tried[-1].v:g} m/s"
            f"{cap}{diverged} "
            f"({'; '.join(parts)}); what to try: {' / '.join(advice)}")


def _speeds(vs: list[float]) -> str:
    """``[8, 9, 10, 40]`` -> ``"8-10, 40"``: runs of whole speeds."""
    runs: list[list[float]] = []
    for v in vs:
        if runs and v - runs[-1][-1] <= 1:
            runs[-1].append(v)
        else:
            runs.append([v])
    return ", ".join(f"{r[0]:g}" if len(r) == 1 else f"{r[0]:g}-{r[-1]:g}" for r in runs)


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
