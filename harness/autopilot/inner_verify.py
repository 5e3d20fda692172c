"""The verification of ``aapf-aircraft tune``: closed-loop heading, pitch and airspeed steps
through the generic autopilot on the JSBSim model (settling time into 5 %, overshoot), at the
tuning speed and near both ends of the envelope."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from harness.autopilot import inner_identify as ii, loop_design as ld
from harness.autopilot.inner_design import GA, LoopResult
from harness.autopilot.inner_experiments import _props
from harness.backends import properties as jp
from harness.backends.base import InitialConditions
from harness.core.autopilot_design import AutopilotDesign


@dataclass(frozen=True)
class StepCheck:
    """A closed-loop step of the generic autopilot: size (deg or m/s), settling time into 5 %
    of it [s] (nan: never), overshoot as a fraction of it, and whether both pass."""

    name: str
    size: float
    settle_s: float
    overshoot: float
    ok: bool
    max_beta_deg: float = math.nan
    airspeed_mps: float = math.nan  # the trimmed speed it was flown from
    note: str = ""  # why the step went the way it did, where not the usual one
    # never settled, and still short of its band when the record ended, never past it: too slow
    # rather than unstable, which a record bounded at twice the slowest allowed cannot tell apart
    short: bool = False


def airspeed_step(v_mps: float, trim_throttle: float, throttle_per_mps: float,
                  envelope: tuple[float, float] | None) -> float:
    """The verifying airspeed step [m/s], signed: 10 % of the speed, up or down, whichever keeps
    more of it with the target 5 % of the envelope's width inside it and the throttle that holds
    the target (``throttle_per_mps`` = ``a_v/b_v``, the plant's) 2 % inside its stops."""
    lo, hi = envelope if envelope is not None else (0.5 * v_mps, 1.5 * v_mps)
    pad = 0.05 * (hi - lo)
    per = max(throttle_per_mps, 1e-6)
    up = min(0.1 * v_mps, hi - pad - v_mps, (0.98 - trim_throttle) / per)
    down = min(0.1 * v_mps, v_mps - lo - pad, (trim_throttle - 0.02) / per)
    size = up if up >= down else -down
    return math.copysign(max(round(abs(size), 1), 0.1), size)


PITCH_STEP_DEG = 3.0
PITCH_LIMIT_PAD_DEG = 1.0  # the step's target at least this far inside the autopilot's pitch limit
ELEVATOR_ROOM = 0.25  # the trimmed elevator at least this far (of the command's -1..1) from its nose-up stop


def pitch_step(trim_pitch_rad: float, pitch_limit_rad: float, elevator_own_norm: float) -> float:
    """The verifying pitch step [deg], signed: up, unless its target passes the autopilot's pitch
    limit (less :data:`PITCH_LIMIT_PAD_DEG`) or the trimmed elevator (the pilot's command and
    trim in the autopilot's sense, + nose down, -1 its nose-up stop) is within
    :data:`ELEVATOR_ROOM` of its nose-up stop, and down has more room. Near the stall a model
    trims at a high pitch with the elevator near full nose-up (f16 at 72 m/s: 14.4 deg against
    the 15 deg limit; 787-8 at 94 m/s: elevator -0.94), where a step up is cut at the limit or
    the stop and measures neither the loop nor its settling."""
    limit = math.degrees(pitch_limit_rad) - PITCH_LIMIT_PAD_DEG
    trim = math.degrees(trim_pitch_rad)
    up_room, down_room = limit - trim, trim + limit
    cramped = up_room < PITCH_STEP_DEG or elevator_own_norm + 1.0 < ELEVATOR_ROOM
    if cramped and min(down_room, 1.0 - elevator_own_norm) > min(up_room, elevator_own_norm + 1.0):
        return -PITCH_STEP_DEG
    return PITCH_STEP_DEG


def pitch_step_note(trim_pitch_rad: float, pitch_limit_rad: float, elevator_own_norm: float) -> str:
    """Why :func:`pitch_step` stepped down: the limit that leaves no room up."""
    if math.degrees(pitch_limit_rad) - PITCH_LIMIT_PAD_DEG - math.degrees(trim_pitch_rad) < PITCH_STEP_DEG:
        return (f"stepped down: trimmed at {math.degrees(trim_pitch_rad):.1f} deg of pitch against the "
                f"{math.degrees(pitch_limit_rad):g} deg limit")
    return f"stepped down: the trimmed elevator at {elevator_own_norm:+.2f}, near its nose-up stop (-1)"


def verify(backend, flight: ii.Flight, settings: Mapping[str, float], design: AutopilotDesign,
           taus: Mapping[str, float], throttle_per_mps: float = 0.0,
           envelope: tuple[float, float] | None = None, only: tuple[str, ...] = ()) -> list[StepCheck]:
    """Heading, pitch and airspeed steps through the generic autopilot with ``settings`` (those
    of ``only`` where given); the airspeed step sized by :func:`airspeed_step`."""
    out = []
    v = flight.airspeed_mps
    slow = design.max_settle_s + 2.0  # long enough to see a step settle too late
    for name, size, seconds in (("heading", 10.0, 4.0 + 8.0 * taus["heading"]),
                                ("heading", 60.0, 8.0 + 8.0 * taus["heading"]),
                                # at most twice the slowest allowed: the pitch held for minutes climbs a large
                # aircraft through a kilometre (B747: 3 deg for 330 s), whose drift is the outer loop's
                ("pitch", PITCH_STEP_DEG, min(max(3.0 + 8.0 * taus["pitch"], slow), 2.0 * slow)),
                                ("airspeed", math.nan, max(5.0 + 8.0 * taus["airspeed"], slow))):
        if only and name not in only:
            continue
        note = ""
        trim = backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, v), flight.limits())
        for prop, value in _props(settings).items():
            backend.set_property(prop, value)
        if name == "airspeed":
            size = airspeed_step(v, trim.throttle, throttle_per_mps, envelope)
        elif name == "pitch":
            own = settings.get(GA.ELEVATOR_SIGN.name, 1.0) * (backend.get_property(jp.ELEVATOR_CMD)
                                                               + backend.get_property(jp.PITCH_TRIM_CMD))
            size = pitch_step(trim.pitch_rad, flight.limits().pitch_limit_rad, own)
            if size < 0.0:  # started as high above the tuning altitude as the step will descend
                note = pitch_step_note(trim.pitch_rad, flight.limits().pitch_limit_rad, own)
                alt_m = flight.alt_m + v * math.sin(math.radians(-size)) * seconds
                high = backend.initialize(InitialConditions(52.0, 21.0, alt_m, 0.0, v), flight.limits())
                # where it does not trim up there: from the tuning altitude after all
                trim = high if high.ok else backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, v),
                                                               flight.limits())
                for prop, value in _props(settings).items():
                    backend.set_property(prop, value)
        sign, size = math.copysign(1.0, size), abs(size)
        sp = {"heading_rad": backend.state().heading_rad, "pitch_rad": trim.pitch_rad,
              "airspeed_mps": trim.airspeed_mps}
        start = {"heading": math.degrees(sp["heading_rad"]), "pitch": math.degrees(trim.pitch_rad),
                 "airspeed": trim.airspeed_mps}[name]
        key = {"heading": "heading_rad", "pitch": "pitch_rad", "airspeed": "airspeed_mps"}[name]
        sp[key] += sign * (math.radians(size) if name != "airspeed" else size)
        backend.set_setpoints(**sp)
        n = int(round(seconds / backend.dt_s))
        values, beta = [], 0.0
        for _ in range(n):
            backend.step()
            st = backend.state()
            x = getattr(st, key)
            values.append((math.degrees(x) if name != "airspeed" else x) - start)
            beta = max(beta, abs(st.beta_rad))
        if name == "heading":
            values = [(e + 180.0) % 360.0 - 180.0 for e in values]
        values = [sign * x for x in values]
        err = [abs(x - size) for x in values]
        outside = [k for k, e in enumerate(err) if e > 0.05 * size or not math.isfinite(e)]
        settle = math.nan if outside and outside[-1] == n - 1 else (outside[-1] + 1) * backend.dt_s if outside else 0.0
        over = max(0.0, max(values) - size) / size
        ok = (math.isfinite(settle) and over <= design.max_overshoot
              and (name == "heading" or settle <= design.max_settle_s))
        short = (not math.isfinite(settle) and bool(values) and math.isfinite(values[-1])
                 and values[-1] < 0.95 * size and max(values) <= 1.05 * size)
        out.append(StepCheck(name, sign * size, settle, over, ok, math.degrees(beta), v, note, short))
    return out


def verification_speeds(airspeed_mps: float, envelope: tuple[float, float] | None) -> list[float]:
    """Besides the tuning speed, the low and the high end of the envelope, a tenth of its width
    inside each (rounded to 0.01 m/s; none without an envelope): one set of gains, scaled with
    the dynamic pressure by the generic autopilot, must hold across it."""
    if envelope is None:
        return []
    lo, hi = envelope
    ends = [round(lo + 0.1 * (hi - lo), 2), round(hi - 0.1 * (hi - lo), 2)]
    return [v for v in ends if abs(v - airspeed_mps) > 0.05 * (hi - lo)]


def _taus(plants: ii.Plants, loops: list[LoopResult], gains: Mapping[str, float]) -> dict[str, float]:
    """Each verified loop's slowest time constant [s], for the length of its step."""
    bw = {lp.loop: lp.margins.crossover_radps for lp in loops}
    taus = {k: 1.0 / bw[k] if math.isfinite(bw.get(k, math.nan)) and bw[k] > 0 else 5.0
            for k in ("heading", "pitch", "airspeed")}
    # the pitch hold's slowest pole is its integrator's (the PD's static gain is below 1)
    b, pp = abs(plants.pitch.a_th3), plants.pitch
    taus["pitch"] = max(taus["pitch"], (pp.a_th2 + gains[GA.PITCH_KP.name] * b)
                        / max(gains[GA.PITCH_KI.name] * b, 1e-9))
    if pp.z_alpha > 0.0:  # with the lift lag: the slowest pole of the whole hold
        pid = ld.Pid(gains[GA.PITCH_KP.name], gains[GA.PITCH_KD.name], gains[GA.PITCH_KI.name])
        lam = np.linalg.eigvals(ld.pitch_matrix(pp.a_th1, pp.a_th2, pp.a_th3, pp.z_alpha, pid, plants.elevator.tau_s))
        taus["pitch"] = 1.0 / max(float(np.min(-lam.real)), 1e-3)
    return taus


def _step_problem(s: StepCheck, design: AutopilotDesign) -> str:
    if not math.isfinite(s.settle_s):
        why = "never settled within 5 %" + (" (still short of it when the record ended)" if s.short else "")
    elif s.overshoot > design.max_overshoot:
        why = f"overshot by {s.overshoot:.0%} (at most {design.max_overshoot:.0%})"
    else:
        why = f"settled in {s.settle_s:.0f} s (at most {design.max_settle_s:g}, autopilot.design.max_settle_s)"
    return f"the {s.size:g} step {why}" + (f" ({s.note})" if s.note else "")
