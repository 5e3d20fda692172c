"""A level trim found by flying: the model flown from its initial conditions with the engines
running, held by the generic autopilot, until it is settled; the settled controls become the
pilot's, as JSBSim's trim leaves them.

For a model whose JSBSim trim cannot work: its steady-state search marches the engines in 0.5 s
steps without running the flight controls, so an engine whose throttle a component of the FCS
moves (the p51d's manifold-pressure PID) cannot be trimmed, and stops in the search. Flying runs
every component at the simulation rate, as a flight does.

The start: the initial conditions run again at the angle of attack at which a lift slope of
:data:`LIFT_SLOPE_PER_RAD` holds the weight (at most :data:`ALPHA_GUESS_MAX_RAD`), so the model
does not first fall to gain it. The holds: the generic autopilot's airspeed hold (throttle) at
the speed asked, its heading hold at the initial heading, and its pitch hold with a pitch
setpoint that is the angle of attack (low-pass filtered, :data:`ALPHA_TAU_S`) plus a climb back
to the starting altitude (:data:`ALTITUDE_TAU_S`, at most :data:`CLIMB_MAX_RAD`): level flight
is pitch = angle of attack. Its gains are those of the autopilot's file, not the declaration's
(``aapf-aircraft tune`` writes those after the envelope is found with the file's: the p51d's slow
tuned airspeed loop does not settle within the flight), held at the trim's own dynamic pressure
(``aapf/qbar-ref-pa`` set to it), so they act as written at every speed; its limits are
:data:`LIMITS_DEG` and :data:`AIRSPEED_LIMITS`, not the caller's (the outcome near an edge of the
envelope depends on them); the declaration's airframe description (:data:`AIRFRAME`) stays. All
are restored after.

Settled (:func:`settled_for_s`): for :data:`SETTLE_WINDOW_S` on end, sampled every
:data:`SAMPLE_S`, the airspeed within :data:`AIRSPEED_TOL_MPS` of the one asked, the vertical speed
under :data:`CLIMB_TOL_MPS`, the body rates under :data:`RATE_TOL_RADPS` and the body accelerations
under :data:`ACCEL_TOL_MPS2` and :data:`ANGULAR_ACCEL_TOL_RADPS2`. A flight that has not settled
after :data:`MAX_FLIGHT_S`, whose engines stop, or that comes within :data:`GROUND_CLEARANCE_M` of
the ground fails, with one line saying which. Deterministic: the same model and speed fly the same
steps. This module drives the model through the adapter's hands
(:class:`harness.backends.engines.Model`); it does not import JSBSim.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from harness.backends import engines as engine_start, properties as jp
from harness.core.aircraft import AircraftSpec

SAMPLE_S = 0.1
SETTLE_WINDOW_S = 5.0
MAX_FLIGHT_S = 90.0
AIRSPEED_TOL_MPS = 0.1
CLIMB_TOL_MPS = 0.1
RATE_TOL_RADPS = math.radians(0.2)
ACCEL_TOL_MPS2 = 0.05
ANGULAR_ACCEL_TOL_RADPS2 = math.radians(0.5)
ALPHA_TAU_S = 2.0
ALTITUDE_TAU_S = 10.0
CLIMB_MAX_RAD = math.radians(5.0)
LIFT_SLOPE_PER_RAD = 5.0  # a straight wing's of aspect ratio 6-8 (Helmbold), from zero lift
ALPHA_GUESS_MAX_RAD = math.radians(10.0)
# the autopilot's limits while flying (the caller's are restored after): roll, pitch [deg]; the
# airspeed's as fractions of the speed asked
LIMITS_DEG = (30.0, 15.0)
AIRSPEED_LIMITS = (0.5, 1.5)
GROUND_CLEARANCE_M = 20.0
SATURATED = 0.995  # a pilot command this near its end: the hold ran out of it
PA_PER_PSF = jp.N_PER_LBF * jp.FT_PER_M ** 2
_GA = jp.GENERIC_AP
# the declared settings that describe the airframe rather than tune a loop: kept while flying
AIRFRAME = frozenset(p.name for p in (_GA.AILERON_FULL, _GA.ELEVATOR_FULL, _GA.RUDDER_FULL, _GA.AILERON_SIGN,
                                      _GA.ELEVATOR_SIGN, _GA.RUDDER_SIGN, _GA.HAS_RUDDER))


@dataclass(frozen=True)
class Sample:
    """One sample of the flight [SI]: airspeed, vertical speed (down +), body rates and accelerations."""

    time_s: float
    airspeed_mps: float
    vel_down_mps: float
    p_radps: float
    q_radps: float
    r_radps: float
    udot_mps2: float
    wdot_mps2: float
    pdot_radps2: float
    qdot_radps2: float
    rdot_radps2: float


@dataclass(frozen=True)
class FlownTrim:
    ok: bool
    message: str
    axis: str = ""  # the control that ran out ("udot/throttle", "qdot/elevator"), or ""
    stopped: tuple[int, ...] = ()
    diverged: bool = False
    flown_s: float = 0.0


def _quiet(s: Sample, airspeed_mps: float) -> bool:
    return (abs(s.airspeed_mps - airspeed_mps) <= AIRSPEED_TOL_MPS and abs(s.vel_down_mps) <= CLIMB_TOL_MPS
            and max(abs(s.p_radps), abs(s.q_radps), abs(s.r_radps)) <= RATE_TOL_RADPS
            and max(abs(s.udot_mps2), abs(s.wdot_mps2)) <= ACCEL_TOL_MPS2
            and max(abs(s.pdot_radps2), abs(s.qdot_radps2), abs(s.rdot_radps2)) <= ANGULAR_ACCEL_TOL_RADPS2)


def unsettled_by(s: Sample, airspeed_mps: float) -> str:
    """What of the sample ``s`` is beyond its tolerance, one phrase each ("" where nothing is)."""
    out = []
    if abs(s.airspeed_mps - airspeed_mps) > AIRSPEED_TOL_MPS:
        out.append(f"airspeed {s.airspeed_mps:.2f} m/s")
    if abs(s.vel_down_mps) > CLIMB_TOL_MPS:
        out.append(f"vertical speed {-s.vel_down_mps:+.2f} m/s")
    rate = max(abs(s.p_radps), abs(s.q_radps), abs(s.r_radps))
    if rate > RATE_TOL_RADPS:
        out.append(f"body rate {math.degrees(rate):.2f} deg/s")
    if max(abs(s.udot_mps2), abs(s.wdot_mps2)) > ACCEL_TOL_MPS2:
        out.append(f"acceleration {max(abs(s.udot_mps2), abs(s.wdot_mps2)):.2f} m/s^2")
    spin = max(abs(s.pdot_radps2), abs(s.qdot_radps2), abs(s.rdot_radps2))
    if spin > ANGULAR_ACCEL_TOL_RADPS2:
        out.append(f"angular acceleration {math.degrees(spin):.2f} deg/s^2")
    return ", ".join(out)


def settled_for_s(samples: Sequence[Sample], airspeed_mps: float) -> float:
    """How long [s] the record has been settled at ``airspeed_mps`` on its end: the time since the
    last sample that was not (0 where the last one is not)."""
    if not samples or not _quiet(samples[-1], airspeed_mps):
        return 0.0
    first = len(samples) - 1
    while first > 0 and _quiet(samples[first - 1], airspeed_mps):
        first -= 1
    return samples[-1].time_s - samples[first].time_s


def _sample(model: engine_start.Model, t_s: float) -> Sample:
    g = model.get
    return Sample(t_s, g(jp.VT) * jp.M_PER_FT, g(jp.V_DOWN) * jp.M_PER_FT, g(jp.P), g(jp.Q), g(jp.R),
                  g(jp.UDOT) * jp.M_PER_FT, g(jp.WDOT) * jp.M_PER_FT, g(jp.PDOT), g(jp.QDOT), g(jp.RDOT))


def _commands(spec: AircraftSpec) -> list[tuple[jp.Prop, jp.Prop, float]]:
    """(pilot command, the autopilot's increment on it, the command's lower end) of each axis."""
    out = [(jp.AILERON_CMD, jp.AP_AILERON_CMD, -1.0), (jp.ELEVATOR_CMD, jp.AP_ELEVATOR_CMD, -1.0)]
    if spec.surfaces.rudder_pos:
        out.append((jp.RUDDER_CMD, jp.RUDDER_ONLY[0], -1.0))
    out += [(jp.throttle_cmd(i), jp.AP_THROTTLE_CMD, 0.0) for i in range(spec.propulsion.count)]
    return out


def fly_level(model: engine_start.Model, spec: AircraftSpec, *, airspeed_mps: float, alt_m: float,
              heading_rad: float, dt_s: float, started_rpm: tuple[float, ...],
              file_settings: Mapping[str, float]) -> FlownTrim:
    """Fly the model (its initial conditions run, the autopilot disengaged) level at
    ``airspeed_mps`` until settled; then hand the autopilot's increments to the pilot commands
    and disengage it, one step, as JSBSim's trim leaves the model. ``file_settings``: the
    autopilot file's values of the declaration's settings. The autopilot's setpoints are the
    caller's to set afterwards (:meth:`JSBSimBackend.initialize`)."""
    limits = {jp.AP_ROLL_LIMIT: LIMITS_DEG[0], jp.AP_PITCH_LIMIT: LIMITS_DEG[1],
              jp.AP_AIRSPEED_MIN: AIRSPEED_LIMITS[0] * airspeed_mps,
              jp.AP_AIRSPEED_MAX: AIRSPEED_LIMITS[1] * airspeed_mps}
    gains = {jp.Prop(n, ""): v for n, v in file_settings.items() if n not in AIRFRAME}
    declared = {p: model.get(p) for p in (*gains, *limits, _GA.QBAR_REF)}
    for p, v in (*gains.items(), *limits.items()):
        model.set(p, v)
    model.set(_GA.QBAR_REF, max(1.0, model.get(jp.QBAR) * PA_PER_PSF))
    lift_n = model.get(jp.WEIGHT) * jp.N_PER_LBF
    qs_n = model.get(jp.QBAR) * model.get(jp.WING_AREA) * jp.N_PER_LBF
    alpha = min(ALPHA_GUESS_MAX_RAD, max(0.0, lift_n / qs_n / LIFT_SLOPE_PER_RAD)) if qs_n > 0 else 0.0
    model.set(jp.IC_ALPHA, math.degrees(alpha if math.isfinite(alpha) else 0.0))
    model.set(jp.AP_HEADING_SETPOINT, math.degrees(heading_rad))
    model.set(jp.AP_AIRSPEED_SETPOINT, airspeed_mps)
    model.set(jp.AP_PITCH_SETPOINT, math.degrees(alpha))
    model.run_ic()  # again: the flight controls start from these values, not the caller's
    model.set(jp.AP_ENGAGE, 1.0)
    alpha_lp = model.get(jp.ALPHA)
    every = max(1, int(round(SAMPLE_S / dt_s)))
    samples: list[Sample] = []
    steps = int(round(MAX_FLIGHT_S / dt_s))
    why = ""
    for k in range(1, steps + 1):
        alpha_lp += (model.get(jp.ALPHA) - alpha_lp) * dt_s / ALPHA_TAU_S
        climb = (alt_m - model.get(jp.ALT_SL) * jp.M_PER_FT) / (max(airspeed_mps, 1.0) * ALTITUDE_TAU_S)
        model.set(jp.AP_PITCH_SETPOINT, math.degrees(alpha_lp + max(-CLIMB_MAX_RAD, min(CLIMB_MAX_RAD, climb))))
        model.run()
        if k % every:
            continue
        s = _sample(model, k * dt_s)
        if not all(map(math.isfinite, (s.airspeed_mps, s.udot_mps2, s.wdot_mps2, s.qdot_radps2))):
            why = "the model diverged (non-finite accelerations)"
            break
        if model.get(jp.ALT_AGL) * jp.M_PER_FT < GROUND_CLEARANCE_M:
            why = f"it came down to {GROUND_CLEARANCE_M:g} m above the ground"
            break
        samples.append(s)
        if settled_for_s(samples, airspeed_mps) >= SETTLE_WINDOW_S:
            break
    flown_s = samples[-1].time_s if samples else 0.0
    stopped = engine_start.stopped_engines(model, spec, started_rpm)
    settled = not why and settled_for_s(samples, airspeed_mps) >= SETTLE_WINDOW_S
    totals = [(pilot, ap, lo, model.get(pilot) + model.get(ap)) for pilot, ap, lo in _commands(spec)]
    for pilot, _, lo, total in totals:  # the autopilot's increments become the pilot's
        model.set(pilot, max(lo, min(1.0, total)))
    model.set(jp.AP_ENGAGE, 0.0)
    for p, v in declared.items():
        model.set(p, v)
    model.run()  # the disengaged autopilot resets its integrators and outputs zero
    throttle = totals[-1][3]
    elevator = model.get(jp.ELEVATOR_CMD) + model.get(jp.PITCH_TRIM_CMD)
    axis = ("qdot/elevator" if abs(elevator) >= SATURATED else
            "udot/throttle" if not 0.0 < throttle < SATURATED else "")
    where = f"flown {flown_s:.1f} s at {airspeed_mps:.2f} m/s"
    if stopped:
        how = engine_start.stopped_how(model, stopped[0])
        return FlownTrim(False, f"flown trim: engine {', '.join(map(str, stopped))} stopped ({how}), {where}",
                         axis, stopped, flown_s=flown_s)
    if why:
        return FlownTrim(False, f"flown trim: {why}, {where}", axis, diverged="diverged" in why, flown_s=flown_s)
    if not settled or axis:
        ran_out = {"udot/throttle": "; the throttle at its end", "qdot/elevator": "; the elevator at its end"}
        last = unsettled_by(samples[-1], airspeed_mps) if samples else ""
        return FlownTrim(False, f"flown trim: not settled within {MAX_FLIGHT_S:g} s at {airspeed_mps:.2f} m/s"
                         + (f" (at the end: {last})" if last else "") + ran_out.get(axis, ""), axis, flown_s=flown_s)
    return FlownTrim(True, f"flown trim ok (settled {SETTLE_WINDOW_S:g} s after {flown_s - SETTLE_WINDOW_S:.1f} s: "
                     f"throttle {throttle:.3f}, elevator {elevator:+.3f})", flown_s=flown_s)
