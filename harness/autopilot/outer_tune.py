"""The outer loop's time scale measured on the aircraft's own JSBSim model (``aapf-aircraft tune``;
docs/outer_loop_scaling.md, "Rule 1, measured").

Rule 1 (:mod:`harness.config.outer_scaling`) slows the outer loop by ``s_max = max(1, tau_psi /
1.2 s)``, which keeps the phase of a loop closed around a first-order heading lag as it is on the
Zagi. Measured on the adopted aircraft it is too slow: a 5 m/s crosswind then drifts the aircraft
by about ``s`` times the Zagi's error, and the aircraft whose heading hold is 3.5-6.7 s track best
at ``s`` near 2 whatever their ``tau_psi`` (the lag alone does not set where the loop begins to
limit-cycle: the bank and its rate limits, the roll loop and the airframe's own yaw do too). So
``tune`` flies the linear PID's outer loop on the model, with the tuned inner loops, through
:func:`experiment` at ``s_max``, ``0.8 s_max``, ``0.64 s_max`` ... down to 1, slowest first,
stopping at the first that does not track after one that did, and :func:`choose` keeps the one with the smallest RMS
error among those that track, never the fastest that tracks next to one that did not (one rung,
x 1.25, of margin to the limit cycle). It is written as ``outer_loop.time_scale`` of the
declaration, which rule 1 then flies instead of ``s_max``.

The linear PID's lateral velocity gain ``kd_y`` (no unit of time, so rule 1 leaves it at the
Zagi's 1) is measured the same way (:func:`measure_damping`): the ladder flown again with
``kd_y`` 2, then 3, each from the rung chosen before it, while the error falls. Its velocity
feedback speeds the loop around the heading hold, so a faster outer loop stays clear of the
limit cycle (lateral case, 737: 3.08 m RMS at kd_y 1, s 1.77; 1.55 m at kd_y 2, s 1.13). It is
written as ``outer_loop.linear_pid`` and flown by the linear PID's lateral axis only (the
experiment does not move the along-track error: T37 at s 1 limit-cycled along track in the
lateral case); its other axes and the other controllers fly ``time_scale``, measured at kd_y 1.

Behind a slow airspeed loop (:mod:`harness.autopilot.outer_along`: the along-track axis's phase
margin below its threshold) the common time scale is held by the along-track axis: faster, it
oscillates along track with the throttle between its stops. There the lateral axis's own time
scale is measured too (:func:`measure_lateral`): its gains alone flown faster, a rung at a time
from the scale chosen with its kd_y, while the error falls by 5 % (Camel, rotary engine, speed
loop 0.111 rad/s: 5.78 m at 2.821, 5.02 m with the lateral axis at 2.257, 5.33 m at 1.805).
There too the along-track speed feedback ``kd_x`` (a proportional feedback of the speed around
the airspeed hold, no unit of time) is measured (:func:`measure_speed_feedback`): the experiment
flown from :data:`ALONG_TRACK_START_M` behind the point, ``kd_x`` raised by
:data:`SPEED_FEEDBACK_RATIO` while the axis's phase margin (:mod:`harness.autopilot.outer_along`)
rises, each kept while its error falls by 5 % (Camel: 8.41 m at kd_x 4, 6.50 at 5, 5.54 at
6.25, 5.81 at 7.81, so 6.25).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

LADDER_RATIO = 0.8
"""Each rung of the ladder is this times the one before (1.25 x faster)."""
DAMPING = (2.0, 3.0)
"""The linear PID's ``kd_y`` tried after its default's ladder, in order."""
IMPROVEMENT = 0.95  # a kd_y is kept where its error is at most this times the one before
EXPERIMENT_DURATION_S = 70.0
GUST_MPS = 5.0  # the shipped scenarios' crosswind gust amplitude
ALONG_TRACK_START_M = -20.0  # the shipped scenarios' along-track start, for the speed feedback's flights
SPEED_FEEDBACK_RATIO = 1.25
"""Each ``kd_x`` the speed feedback's ladder flies is this times the one before."""


@dataclass(frozen=True)
class Rung:
    """One flight of the experiment: the time scale ``s``, the regime (harness/metrics/regime.py)
    and the RMS 3-D error from the window's start [m]."""

    time_scale: float
    regime: str
    rms_3d_m: float

    @property
    def tracks(self) -> bool:
        return self.regime == "tracking" and math.isfinite(self.rms_3d_m)


def ladder(s_max: float) -> list[float]:
    """The time scales flown, slowest first: ``s_max`` times :data:`LADDER_RATIO` to the power
    0, 1, 2 ... while above 1, then 1 (4 significant digits); ``[1.0]`` for ``s_max`` <= 1."""
    if not (math.isfinite(s_max) and s_max > 1.0):
        return [1.0]
    out, s = [], s_max
    while s > 1.0 + 1e-9:
        out.append(float(f"{s:.4g}"))
        s *= LADDER_RATIO
    return [*out, 1.0]


def choose(rungs: Sequence[Rung]) -> Rung | None:
    """The rung to fly from ``rungs`` (flown slowest first, up to the first that does not track
    after one that did): the smallest RMS error among those that track, the fastest that tracks
    left out when a faster one did not (it borders the limit cycle); None when none tracks."""
    tracked = [r for r in rungs if r.tracks]
    if not tracked:
        return None
    fastest = min(tracked, key=lambda r: r.time_scale)
    failed = any(not r.tracks and r.time_scale < fastest.time_scale for r in rungs)
    pool = [r for r in tracked if r is not fastest] if failed and len(tracked) > 1 else tracked
    return min(pool, key=lambda r: (r.rms_3d_m, -r.time_scale))


def experiment(name: str, time_scale: float, defaults: Mapping[str, float], powers: Mapping[str, int],
               extra: Mapping[str, float] | None = None, time_scale_y: float | None = None,
               along_track_m: float = 0.0) -> dict[str, Any]:
    """The experiment's scenario document on aircraft ``name`` at the outer loop's ``time_scale``:
    the point flies straight and level at the cruise (``speeds: adapt``), the aircraft starts 10 m
    to its right, a crosswind of :data:`GUST_MPS` from the right sets in at 20 s and reverses at
    40 s; the linear PID with its ``defaults`` gains times ``s**n`` (``powers``: rule 1's), the RMS
    error from 10 s; ``extra``: gains flown as given (``kd_y``); ``time_scale_y``: the lateral
    gains' (``*_y``) own time scale, else ``time_scale``; ``along_track_m``: the start behind
    (negative) the point [m]."""
    s_y = time_scale if time_scale_y is None else time_scale_y
    gains = {k: float(f"{defaults[k] * (s_y if k.endswith('_y') else time_scale) ** n:.6g}")
             for k, n in powers.items()} | dict(extra or {})
    return {
        "name": "outer-loop-time-scale", "description": f"{name}: the outer loop at s = {time_scale:g}",
        "aircraft": name, "duration_s": EXPERIMENT_DURATION_S, "sim_rate_hz": 120, "controller_rate_hz": 40,
        "seed": 0, "speeds": "adapt",
        "leader": {"alt_m": 150, "course_deg": 0, "speed": {"initial_mps": 15, "final_mps": 15, "ramp_s": 0}},
        "uav": {"along_track_m": along_track_m, "cross_track_m": 10, "airspeed_mps": 15},
        "controller": {"type": "linear_pid", **gains},
        "limits": {"roll_deg": 30, "pitch_deg": 15, "airspeed_min_mps": 10, "airspeed_max_mps": 20},
        "gusts": [{"direction": "lateral_from_right", "amplitude_mps": GUST_MPS, "length_m": 30,
                   "start_s": 20, "reverse_s": 40}],
        "metrics": {"window_start_s": 10},
    }


def measure(name: str, s_max: float, flight: Callable[[str, float], Rung]) -> tuple[Rung | None, list[Rung]]:
    """The chosen rung (None: none tracked) and every rung ``flight`` flew (one flight of
    :func:`experiment`: harness/cli/aircraft_tune.py), down the :func:`ladder` from
    ``s_max`` to the first that does not track after one that did (a loop too slow for the
    crosswind can oscillate slowly at ``s_max`` and track faster)."""
    rungs: list[Rung] = []
    for s in ladder(s_max):
        rungs.append(flight(name, s))
        if not rungs[-1].tracks and any(r.tracks for r in rungs):
            break
    return choose(rungs), rungs


def measure_damping(name: str, start: Rung, flight: Callable[[str, float, float], Rung]
                    ) -> tuple[float, Rung, list[tuple[float, list[Rung]]]]:
    """``(kd_y, chosen rung, [(kd_y, rungs flown)])``: the linear PID's lateral velocity gain
    whose ladder (:func:`measure`, ``flight(name, s, kd_y)``) gives the smallest error, from
    ``start`` (the rung chosen at the default kd_y 1) through :data:`DAMPING` in turn, each ladder
    from the rung chosen before it, stopping at the first that does not lower the error by 5 %."""
    best_kd, best = 1.0, start
    flown: list[tuple[float, list[Rung]]] = []
    for kd in DAMPING:
        chosen, rungs = measure(name, best.time_scale, functools.partial(_at, flight, kd))
        flown.append((kd, rungs))
        if chosen is None or chosen.rms_3d_m >= IMPROVEMENT * best.rms_3d_m:
            break
        best_kd, best = kd, chosen
    return best_kd, best, flown


def measure_lateral(name: str, start: Rung, flight: Callable[[str, float], Rung]) -> tuple[Rung, list[Rung]]:
    """``(chosen, rungs flown)``: the lateral axis's own time scale, ``flight(name, s_y)`` flying
    the lateral gains at ``s_y`` and the others at ``start``'s scale; from ``start`` (the rung
    chosen with the kd_y flown) down by :data:`LADDER_RATIO` to 1, each kept while it tracks and
    its error is at most :data:`IMPROVEMENT` times the one kept before; ``start`` where none is,
    and where every rung down to 1 was kept: a ladder that improves to its floor shows the
    experiment no edge, and the lateral case then limit-cycled at its end (the L410 at s_y 1:
    104 m, 1.44 m in the experiment; the pc7: 10.3 m, 2.73 m on the common scale), where the
    Camel's stopped at a rung that did worse (2.257 kept, 1.805 worse: 4.98 m in the case)."""
    best, rungs = start, []
    for s_y in ladder(start.time_scale)[1:]:
        rungs.append(flight(name, s_y))
        if not rungs[-1].tracks or rungs[-1].rms_3d_m > IMPROVEMENT * best.rms_3d_m:
            break
        best = rungs[-1]
    else:
        best = start
    return best, rungs


def measure_speed_feedback(name: str, kd_x: float, flight: Callable[[str, float], Rung],
                           phase_margin_deg: Callable[[float], float]
                           ) -> tuple[float, list[tuple[float, Rung]]]:
    """``(kd_x, [(kd_x, rung flown)])``: the along-track speed feedback from ``kd_x`` (its default,
    flown first: ``flight(name, kd_x)``) up by :data:`SPEED_FEEDBACK_RATIO` while the axis's model
    margin ``phase_margin_deg(kd_x)`` [deg] rises, each kept while it tracks and its error is at
    most :data:`IMPROVEMENT` times the one kept before; the default where none is."""
    flown = [(kd_x, flight(name, kd_x))]
    best_kd, best = flown[0]
    if not best.tracks:
        return best_kd, flown
    kd, margin = kd_x, phase_margin_deg(kd_x)
    while True:
        kd = float(f"{kd * SPEED_FEEDBACK_RATIO:.3g}")
        if not phase_margin_deg(kd) > margin:
            break
        margin = phase_margin_deg(kd)
        flown.append((kd, flight(name, kd)))
        rung = flown[-1][1]
        if not rung.tracks or rung.rms_3d_m > IMPROVEMENT * best.rms_3d_m:
            break
        best_kd, best = kd, rung
    return best_kd, flown


def _at(flight: Callable[[str, float, float], Rung], kd_y: float, name: str, s: float) -> Rung:
    return flight(name, s, kd_y)


def _flown(rungs: Sequence[Rung]) -> str:
    return ", ".join(f"{r.time_scale:g} {r.rms_3d_m:.3g} m" + ("" if r.tracks else f" {r.regime}") for r in rungs)


def outer_loop_block(chosen: Rung, rungs: Sequence[Rung], heading_tau_s: float,
                     damping: tuple[float, Rung, Sequence[tuple[float, Sequence[Rung]]]] | None = None,
                     lateral: tuple[Rung, Sequence[Rung]] | None = None,
                     speed: tuple[float, Sequence[tuple[float, Rung]]] | None = None) -> str:
    """The declaration's ``outer_loop:`` section (with ``linear_pid:`` where ``damping``, the
    result of :func:`measure_damping`, chose a kd_y other than 1, or ``lateral``, the result of
    :func:`measure_lateral` from its rung, a lateral time scale of its own, or ``speed``, the
    result of :func:`measure_speed_feedback`, a kd_x other than the first it flew)."""
    flown = _flown(rungs)
    lp = ""
    kd, best, ladders = damping if damping is not None else (1.0, chosen, [])
    s_y = lateral[0].time_scale if lateral is not None else best.time_scale
    kd_x = speed[0] if speed is not None and speed[0] != speed[1][0][0] else None
    if kd != 1.0 or s_y != chosen.time_scale or kd_x is not None:
        tried = "; ".join(f"kd_y {k:g}: s = {_flown(r)}" for k, r in ladders)
        if lateral is not None and lateral[1]:
            tried += ("; " if tried else "") + (f"the lateral axis alone from s {best.time_scale:g}: "
                                                f"s_y = {_flown(lateral[1])}")
        if kd_x is not None and speed is not None:
            tried += ("; " if tried else "") + (f"from {ALONG_TRACK_START_M:g} m along track: kd_x = "
                                                + ", ".join(f"{k:g} {r.rms_3d_m:.3g} m" for k, r in speed[1]))
        lp = (f"  linear_pid:\n    kd_y: {kd:g}\n    time_scale_y: {s_y:g}\n"
              + (f"    kd_x: {kd_x:g}\n" if kd_x is not None else "")
              + f"    found_by: \"the same experiment with {tried}\"\n")
    return ("outer_loop:   # written by `aapf-aircraft tune` (harness/autopilot/outer_tune.py): measure again, "
            "do not edit\n"
            f"  time_scale: {chosen.time_scale:g}\n"
            f"  heading_tau_s: {heading_tau_s:.6g}\n"
            f"  found_by: \"the crosswind experiment flown at s = {flown} (RMS 3-D from 10 s); "
            f"rule 1's tau_psi / 1.2 s would be {max(1.0, heading_tau_s / 1.2):.4g}\"\n" + lp)
