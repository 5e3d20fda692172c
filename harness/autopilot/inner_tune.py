"""``aapf-aircraft tune``: the generic autopilot's inner-loop gains from measured responses.

On the aircraft's trimmed JSBSim model (through the adapter :mod:`harness.backends.jsbsim`):

1. identify the actuators, then roll and pitch with the autopilot off
   (:mod:`harness.autopilot.inner_identify`);
2. design the roll and pitch holds for the declared bandwidth and damping (``autopilot.design``,
   :mod:`harness.core.autopilot_design`; a bandwidth left null starts from Beard & McLain's
   saturation rule, full surface at ``saturation_error_deg``, and is lowered in steps of 15 %
   until the loop's margins hold), then the heading loop ``separation`` times slower;
3. identify the dutch roll (a rudder) with the roll hold on, and the airspeed with roll and pitch
   held, and design the yaw damper / sideslip loop and the airspeed PI;
4. set the crossfeeds that cancel the identified roll-yaw couplings (:func:`crossfeeds`);
5. compute every loop's margins (:func:`harness.autopilot.loop_design.margins`: servo or engine
   lag and one frame of delay, broken at the surface command);
6. verify with closed-loop step responses of heading, pitch and airspeed through the generic
   autopilot with the new gains (settling time, overshoot).

The result is a :class:`Tuning`: the plants, each loop's gains, design and margins, the step
responses, the ``autopilot.settings`` to write, and the problems (a loop whose margins or step
response fail, with what to try). Writes nothing: the command does (harness/cli/aircraft_tune.py).
The design is :mod:`harness.autopilot.inner_design`, the experiments
:mod:`harness.autopilot.inner_experiments`, the steps :mod:`harness.autopilot.inner_verify`; this
module runs them and redesigns a loop whose step fails.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

from harness.autopilot import inner_identify as ii, yaw_fcs
from harness.autopilot.inner_design import (
    FEEDS,
    GA,
    LoopResult,
    _what_to_try,
    airframe_settings,
    crossfeeds,
    design_loops,
)
from harness.autopilot.inner_experiments import identify, throttle_step
from harness.autopilot.inner_verify import StepCheck, _step_problem, _taus, airspeed_step, verification_speeds, verify
from harness.backends import properties as jp
from harness.backends.base import InitialConditions
from harness.core.autopilot_design import AutopilotDesign

__all__ = ["FEEDS", "GA", "LoopResult", "StepCheck", "Tuning", "airframe_settings", "airspeed_step", "crossfeeds",
           "design_loops", "identify", "throttle_step", "tune", "verification_speeds", "verify"]


@dataclass(frozen=True)
class Tuning:
    plants: ii.Plants
    loops: tuple[LoopResult, ...]
    steps: tuple[StepCheck, ...]
    settings: Mapping[str, float]
    problems: tuple[str, ...]
    crossfeeds: Mapping[str, float] = field(default_factory=dict)
    choices: tuple[str, ...] = ()  # the redesigns after a failed step, in order
    across: tuple[str, ...] = ()  # the steps that fail near the envelope's ends (reported, not refused)


RETRIES = 4  # redesigns of a loop whose verifying step fails, each at another bandwidth
RETRY_FACTOR = 0.7  # the bandwidth times this after an overshoot or no settling, over it after a slow step


def tune(name: str, root: Path | None, airspeed_mps: float, alt_m: float, design: AutopilotDesign,
         has_rudder: bool, engines: int = 1, envelope: tuple[float, float] | None = None) -> Tuning:
    """Identify, design, compute the margins and verify (module docstring). A pitch or airspeed
    loop of an automatic bandwidth whose step fails is designed again, its bandwidth lowered by
    :data:`RETRY_FACTOR` after an overshoot or no settling and raised after a slow step (the
    margins search still lowering it where they fail), up to :data:`RETRIES` times, and what it
    chose is said in ``choices``; an airspeed loop's first redesign is the PI whose step settles
    soonest on the identified plant (:mod:`harness.autopilot.airspeed_design`). Where that fails,
    everything is designed and verified again on each of :func:`_second_plants` in turn (the yaw
    plant through the model's own yaw damper, the airspeed after a baseline of the trim), and the
    first tuning that passes is taken."""
    from harness.backends.jsbsim import JSBSimBackend

    backend = JSBSimBackend(aircraft=name, sim_rate_hz=ii.SIM_RATE_HZ, root_dir=root)
    flight = ii.Flight(airspeed_mps, alt_m)
    plants, air = identify(backend, flight, has_rudder, design, engines)
    first = _design_and_verify(backend, flight, plants, air, design, envelope)
    if not first.problems:
        return first
    # the surface's plant and the plain throttle step first (where they fly, their gains are known
    # to work), then the plants a second look at the model gave, alone and together
    tried: list[str] = []
    for why, other in _second_plants(plants):
        second = _design_and_verify(backend, flight, other, {**air, **airframe_settings(other, has_rudder)},
                                    design, envelope)
        if not second.problems:
            return replace(second, choices=(f"{why}: the first design failed ({'; '.join(first.problems)}), "
                                            "designed again on it", *second.choices))
        tried.append(f"{why}: designed again on it, which failed too ({'; '.join(second.problems)})")
    return replace(first, choices=(*first.choices, *tried))


def _second_plants(p: ii.Plants) -> list[tuple[str, ii.Plants]]:
    """The plants to design on where the first fails, each with why: the yaw plant the rudder
    command drives through the model's own damper (:mod:`harness.autopilot.yaw_fcs`), the airspeed
    fitted after a baseline of the trim (``Plants.airspeed_baselined``), and both."""
    out: list[tuple[str, ii.Plants]] = []
    fb = p.rudder_feedback
    folded = None
    if fb is not None and p.yaw is not None and p.rudder is not None:
        yaw, rudder = yaw_fcs.fold(p.yaw, fb)
        folded = (f"yaw: the model's own damper moves the rudder ({fb.per_r_s:.3g} rad per rad/s of yaw rate, "
                  f"{fb.per_beta:.3g} per rad of sideslip, {abs(fb.per_command_rad):.3g} rad per unit command; "
                  f"a command step measured {abs(p.rudder.full_rad):.3g}): the plant the command drives",
                  replace(p, yaw=yaw, rudder=rudder, rudder_feedback=None))
        out.append(folded)
    b = p.airspeed_baselined
    if b is not None and p.airspeed is not None:
        why = (f"airspeed: the throttle step's engine lag at the fit's floor (b_v {p.airspeed.b_v:.3g} m/s^2 "
               f"shared with the fit's constant); after a baseline of the trim b_v {b.b_v:.3g} m/s^2, lag "
               f"{b.engine_tau_s:.3g} s")
        out.append((why, replace(p, airspeed=b, airspeed_baselined=None)))
        if folded is not None:
            out.append((f"{folded[0]}; {why}", replace(folded[1], airspeed=b, airspeed_baselined=None)))
    return out


def _design_and_verify(backend, flight: ii.Flight, plants: ii.Plants, air: Mapping[str, float],
                       design: AutopilotDesign, envelope: tuple[float, float] | None) -> Tuning:
    """Design on ``plants``, verify, redesign a loop whose step fails (:func:`tune`)."""
    airspeed_mps, alt_m = flight.airspeed_mps, flight.alt_m
    feeds = crossfeeds(plants)
    per_mps = plants.airspeed.loop_a_v / plants.airspeed.b_v if plants.airspeed is not None else 0.0
    start: dict[str, float] = {}
    choices: list[str] = []
    steps: dict[tuple[float, str, int], StepCheck] = {}
    flights = [flight]
    for v in verification_speeds(airspeed_mps, envelope):
        f = ii.Flight(v, alt_m)
        if backend.initialize(InitialConditions(52.0, 21.0, alt_m, 0.0, v), f.limits()).ok:
            flights.append(f)
        else:
            choices.append(f"not verified at {v:g} m/s: the model does not trim there")
    previous: dict[str, float] = {}
    tried: dict[str, list[float]] = {}  # each loop's bandwidths designed so far
    stuck: set[str] = set()  # the loops whose redesign gave the same gains
    retry: dict[str, float] = {}
    # the first redesign of a failed airspeed step: the PI chosen by its step on the plant
    by_step = tried_by_step = False
    for attempt in range(RETRIES + 1):
        loops, gains, problems = design_loops(plants, design, start, by_step)
        settings = {**air, **gains, **feeds}
        if problems:
            return Tuning(plants, tuple(loops), (), settings, tuple(problems), feeds, tuple(choices))
        changed = tuple(n for n in ("heading", "pitch", "airspeed")
                        if any(previous.get(k) != v for k, v in gains.items() if _loop_of(k) == n))
        for n in sorted(set(retry) - set(changed)):  # retry: the loops the last attempt redesigned
            # a pitch bandwidth below the airframe's own frequency designs the gains of the floor again
            stuck.add(n)
            choices.append(f"{n}: the design at {retry[n]:.3g} rad/s has the gains of the one before: not retried")
        previous = dict(gains)
        taus = _taus(plants, loops, gains)
        for c in verify(backend, flight, settings, design, taus, per_mps, envelope, changed):
            # a heading step is known by its size; pitch's and airspeed's by the name
            steps[(airspeed_mps, c.name, round(abs(c.size)) if c.name == "heading" else 0)] = c
        failed = [c for c in steps.values() if not c.ok]
        bws = {lp.loop: lp.bandwidth_radps for lp in loops}
        for loop, w in bws.items():
            tried.setdefault(loop, []).append(w)
        retry = {}
        for c in failed:
            if c.name in retry or c.name in stuck:
                continue
            automatic = {"pitch": design.pitch.bandwidth_radps, "airspeed": design.airspeed.bandwidth_radps}
            if c.name not in automatic or automatic[c.name] is not None or attempt == RETRIES:
                continue
            head = f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s with {bws[c.name]:.3g} rad/s"
            if c.name == "airspeed" and not tried_by_step:
                tried_by_step = by_step = True
                retry[c.name] = bws[c.name]
                choices.append(f"{head}: designed again as the PI whose step settles soonest on the plant")
                continue
            by_step = by_step and c.name != "airspeed"
            slow = (math.isfinite(c.settle_s) or c.short) and c.overshoot <= design.max_overshoot
            retry[c.name] = _untried(bws[c.name], bws[c.name] / RETRY_FACTOR if slow else bws[c.name] * RETRY_FACTOR,
                                     tried.setdefault(c.name, []))
            choices.append(f"{head}: designed again at {retry[c.name]:.3g} rad/s")
        if not retry:
            break
        start.update({k: v for k, v in retry.items() if not (k == "airspeed" and by_step)})
    for c in steps.values():
        if not c.ok:
            problems.append(f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s"
                            f"{_tried_text(tried, c.name)}: {_what_to_try(c.name)}")
    across: list[str] = []
    if not problems:  # the same gains (the autopilot scales them with the dynamic pressure) at both ends
        for f in flights[1:]:
            checks = verify(backend, f, settings, design, taus, per_mps, envelope)
            steps |= {(f.airspeed_mps, c.name, k): c for k, c in enumerate(checks)}
            across += [f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s" for c in checks if not c.ok]
    order = list(steps.values())  # by speed as flown (the tuning speed first), each in verify's order
    return Tuning(plants, tuple(loops), tuple(order), settings, tuple(problems), feeds, tuple(choices), tuple(across))


def _tried_text(tried: Mapping[str, list[float]], loop: str) -> str:
    """The bandwidths tune designed the loop at itself, where it retried (else '')."""
    ws = list(dict.fromkeys(round(w, 3) for w in tried.get(loop, ()) if math.isfinite(w)))
    return f" (designed at {', '.join(f'{w:.3g}' for w in ws)} rad/s in turn)" if len(ws) > 1 else ""


def _untried(current: float, proposed: float, tried: list[float]) -> float:
    """``proposed``, or where a design at it failed already (a step too slow at one bandwidth and
    unsettled at the next, wrightFlyer1903's pitch at 3.79 and 5.42 rad/s), the geometric middle
    between it and ``current``: the retries close in instead of alternating."""
    if any(abs(proposed / w - 1.0) < 0.01 for w in tried if w > 0.0):
        return math.sqrt(current * proposed)
    return proposed


def _loop_of(prop: str) -> str:
    """The verified loop a gain belongs to (heading, pitch, airspeed; '' for the others)."""
    for loop in ("heading", "pitch", "airspeed"):
        if prop.startswith(jp.NAMESPACE + loop):
            return loop
    return ""
