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
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from harness.autopilot import inner_identify as ii, loop_design as ld
from harness.backends import properties as jp
from harness.backends.base import InitialConditions
from harness.core.autopilot_design import AutopilotDesign

GA = jp.GENERIC_AP
PA_PER_PSF = 47.880259
_LOWER = 0.85  # the factor an automatic bandwidth is lowered by until the margins hold
_TRIES = 25


@dataclass(frozen=True)
class LoopResult:
    """One loop: its gains (property -> value), its design in words, its margins and whether
    they meet the declared ones."""

    loop: str
    gains: Mapping[str, float]
    design: str
    margins: ld.Margins
    ok: bool
    bandwidth_radps: float = math.nan  # the design's frequency (a retry's starting point)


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


def _meets(m: ld.Margins, design: AutopilotDesign) -> bool:
    return (math.isfinite(m.phase_margin_deg) and m.phase_margin_deg >= design.margins.phase_deg
            and m.gain_margin_db >= design.margins.gain_db)


def _search(start_radps: float, declared: bool, build: Callable[[float], tuple[ld.Pid, ld.Margins]],
            design: AutopilotDesign, floor_radps: float = 0.0) -> tuple[float, ld.Pid, ld.Margins]:
    """The declared bandwidth, or the highest of ``start * 0.85^k`` whose loop meets the margins."""
    w = start_radps
    gains, m = build(w)
    for _ in range(_TRIES if not declared else 0):
        if _meets(m, design) or w * _LOWER <= floor_radps:
            break
        w *= _LOWER
        gains, m = build(w)
    return w, gains, m


def _margins_text(m: ld.Margins) -> str:
    return f"crossover {m.crossover_radps:.3g} rad/s, PM {m.phase_margin_deg:.0f} deg, GM {m.gain_margin_db:.1f} dB"


def design_loops(p: ii.Plants, design: AutopilotDesign, start: Mapping[str, float] | None = None
                 ) -> tuple[list[LoopResult], dict[str, float], list[str]]:
    """Roll, pitch and heading from the attitude plants (and yaw, airspeed where identified);
    ``start``: loop -> the bandwidth an automatic search starts from instead of its rule's (a
    retry after a failed step, :func:`tune`)."""
    start = start or {}
    dt, problems, out = p.dt_s, [], []
    ratio = design.integrator_ratio
    a1, a2 = p.roll.a_phi1, abs(p.roll.a_phi2)
    r = design.roll
    w0 = r.bandwidth_radps or math.sqrt(a2 * abs(p.aileron.full_rad) / math.radians(r.saturation_error_deg))

    def roll(w: float) -> tuple[ld.Pid, ld.Margins]:
        pid = ld.design_roll(a1, a2, w, r.damping, ratio)
        return pid, ld.margins(ld.roll_loop(a1, a2, pid, p.aileron.tau_s, dt))

    w_roll, roll_pid, m = _search(w0, r.bandwidth_radps is not None, roll, design)
    rate = r.bank_rate_fraction * a2 * abs(p.aileron.full_rad) / max(a1, 1e-6)
    out.append(LoopResult("roll", {GA.ROLL_KP.name: roll_pid.kp, GA.ROLL_KD.name: roll_pid.kd_s,
                                   GA.ROLL_KI.name: roll_pid.ki_per_s, GA.ROLL_RATE_LIMIT.name: rate},
                          _second_order(w_roll, (a1 + roll_pid.kd_s * a2) / (2.0 * w_roll), r.damping),
                          m, _meets(m, design)))
    h = design.heading
    # no faster than the bank command sweeps +-bank_range_deg at its rate limit: a heading loop
    # faster than that makes the outer loop limit-cycle through the rate limit (measured on the
    # J3Cub's lateral case with the linear PID: rate x tau of 0.78 and 1.05 rad limit-cycled at
    # 95 and 24 m RMS, 1.10-1.6 rad tracked at 1.2-1.3 m; 40 deg: 1.40 rad)
    sweep = 2.0 * math.radians(h.bank_range_deg) / rate
    tau = max(ld.heading_tau_s(w_roll, h.separation), sweep)
    why = (f"first order, {h.separation:g}x below the roll loop" if tau > sweep else
           f"first order, the bank-command rate's sweep of +-{h.bank_range_deg:g} deg")
    mh = ld.margins(ld.heading_loop(tau, ld.roll_closed(a1, a2, roll_pid, p.aileron.tau_s, dt)))
    out.append(LoopResult("heading", {GA.HEADING_TAU.name: tau}, why, mh, _meets(mh, design)))
    t1, t2, t3 = p.pitch.a_th1, p.pitch.a_th2, p.pitch.a_th3
    pd = design.pitch
    w0 = pd.bandwidth_radps or start.get("pitch") or math.sqrt(
        max(t2, 0.0) + abs(t3) * abs(p.elevator.full_rad) / math.radians(pd.saturation_error_deg))
    floor = 1.05 * math.sqrt(max(t2, 0.0))

    z_a = p.pitch.z_alpha

    def pitch(w: float) -> tuple[ld.Pid, ld.Margins]:
        pid = ld.design_pitch(t1, t2, t3, max(w, floor), pd.damping, ratio)
        # the integrator a decade below the flight path's pole where that is slower than the loop
        fp = ld.flight_path_pole(t1, t2, t3, z_a, pid, p.elevator.tau_s)
        if fp < max(w, floor):
            pid = ld.Pid(pid.kp, pid.kd_s, pid.kp * fp / ratio)
        return pid, ld.margins(ld.pitch_loop(t1, t2, t3, pid, p.elevator.tau_s, dt, z_a))

    w_pitch, pitch_pid, m = _search(w0, pd.bandwidth_radps is not None, pitch, design, floor)
    fp = ld.flight_path_pole(t1, t2, t3, z_a, pitch_pid, p.elevator.tau_s)
    lagged = f"; lift lag {z_a:.3g} 1/s, flight path {fp:.3g} rad/s, integrator below it" if fp < w_pitch else ""
    out.append(LoopResult("pitch", {GA.PITCH_KP.name: pitch_pid.kp, GA.PITCH_KD.name: pitch_pid.kd_s,
                                    GA.PITCH_KI.name: pitch_pid.ki_per_s},
                          _second_order(w_pitch, (t1 + pitch_pid.kd_s * abs(t3)) / (2.0 * w_pitch), pd.damping)
                          + lagged, m, _meets(m, design), w_pitch))
    if p.yaw is not None and p.rudder is not None:
        y, yd = p.yaw, design.yaw
        try:
            g = ld.design_yaw(y.y_beta, y.n_beta, y.n_r, y.n_dr, yd.damping, yd.stiffening, ratio)
        except ValueError as err:
            problems.append(f"yaw: {err}; declare no rudder (surfaces.rudder_pos: null) to leave it off")
        else:
            my = ld.margins(ld.yaw_loop(y.y_beta, y.n_beta, y.n_r, y.n_dr, g, yd.washout_s, p.rudder.tau_s, dt))
            out.append(LoopResult("yaw", {GA.YAW_DAMPER.name: g.yaw_damper_s, GA.YAW_WASHOUT.name: yd.washout_s,
                                          GA.SIDESLIP_KP.name: g.sideslip_gain,
                                          GA.SIDESLIP_KI.name: g.sideslip_ki_per_s},
                                  f"dutch roll {math.sqrt(max(y.n_beta + y.y_beta * y.n_r, 0)):.3g} -> "
                                  f"{g.omega_radps:.3g} rad/s, zeta {g.zeta:.2f}", my, _meets(my, design)))
    if p.dutch_roll is not None and p.rudder is None:
        out.append(_sideslip_to_roll(p, p.dutch_roll, roll_pid, tau, design))
    if p.airspeed is not None:
        a = p.airspeed
        ad = design.airspeed
        w0 = ad.bandwidth_radps or start.get("airspeed") or w_pitch / ad.separation

        def speed(w: float) -> tuple[ld.Pid, ld.Margins]:
            pid = ld.design_airspeed_crossover(a.a_v, a.b_v, a.engine_tau_s, w, ad.zero_ratio)
            return pid, ld.margins(ld.airspeed_loop(a.a_v, a.b_v, pid, a.engine_tau_s, dt))

        w_v, v_pid, m = _search(w0, ad.bandwidth_radps is not None, speed, design)
        out.append(LoopResult("airspeed", {GA.AIRSPEED_KP.name: v_pid.kp, GA.AIRSPEED_KI.name: v_pid.ki_per_s},
                              f"crossover {w_v:.3g} rad/s, PI zero {w_v / ad.zero_ratio:.3g} rad/s; engine lag "
                              f"{a.engine_tau_s:.3g} s", m, _meets(m, design), w_v))
    for loop in out:
        if not loop.ok:
            problems.append(f"{loop.loop}: margins not met ({_margins_text(loop.margins)}; required PM "
                            f"{design.margins.phase_deg:g} deg, GM {design.margins.gain_db:g} dB): "
                            + _what_to_try(loop.loop))
    settings = {k: float(v) for loop in out for k, v in loop.gains.items()}
    return out, settings, problems


def _sideslip_to_roll(p: ii.Plants, d: ii.DutchRoll, roll_pid: ld.Pid, heading_tau_s: float,
                      design: AutopilotDesign) -> LoopResult:
    """A rudderless airframe's dutch-roll damping: the bank command against the sideslip
    (:func:`harness.autopilot.loop_design.design_sideslip_to_roll`) for ``design.yaw.damping``."""
    r = p.roll
    lat = ld.Lateral(d.y_beta, d.p_beta, d.n_beta, d.n_r, d.n_p, d.n_da, r.a_phi1, r.a_phi2, r.l_beta, r.l_r,
                     p.airspeed_mps)
    a, _, _ = ld.lateral_matrices(lat, roll_pid, p.aileron.tau_s, heading_tau_s)
    k, z = ld.design_sideslip_to_roll(lat, roll_pid, p.aileron.tau_s, heading_tau_s, design.yaw.damping)
    m = ld.margins(ld.sideslip_roll_loop(lat, roll_pid, k, p.aileron.tau_s, heading_tau_s, p.dt_s))
    w0 = math.sqrt(max(d.n_beta + d.y_beta * d.n_r, 0.0))
    return LoopResult("sideslip", {GA.SIDESLIP_TO_ROLL.name: k},
                      f"no rudder: dutch roll {w0:.3g} rad/s, least damping {ld.least_damping(a):.2f} -> {z:.2f} "
                      f"({design.yaw.damping:.2f} asked)", m, _meets(m, design) if k > 0 else True)


def _second_order(w: float, zeta: float, asked: float) -> str:
    """The closed loop's natural frequency and damping (more than asked where the airframe's
    own damping exceeds it: no negative damping gain)."""
    more = f" (the airframe's own; {asked:.2f} asked)" if zeta > asked + 5e-3 else ""
    return f"omega_n {w:.3g} rad/s, zeta {zeta:.2f}{more}"


def _what_to_try(loop: str) -> str:
    return {"roll": "declare a lower autopilot.design.roll.bandwidth_radps or more damping",
            "pitch": "declare a lower autopilot.design.pitch.bandwidth_radps or more damping",
            "heading": "declare a larger autopilot.design.heading.separation",
            "airspeed": "declare a lower autopilot.design.airspeed.bandwidth_radps",
            "yaw": "declare less autopilot.design.yaw.stiffening or damping",
            "sideslip": "declare less autopilot.design.yaw.damping"}[loop]


def airframe_settings(p: ii.Plants, has_rudder: bool) -> dict[str, float]:
    """The generic autopilot's airframe properties measured on the model: each surface's
    deflection at full command, its sense, the rudder switch and the reference dynamic pressure."""
    out = {GA.AILERON_FULL.name: abs(p.aileron.full_rad), GA.ELEVATOR_FULL.name: abs(p.elevator.full_rad),
           # + aileron rolls right, + elevator pitches down, + rudder yaws left (the autopilot's senses)
           GA.AILERON_SIGN.name: 1.0 if p.roll.a_phi2 * p.aileron.full_rad > 0 else -1.0,
           GA.ELEVATOR_SIGN.name: 1.0 if p.pitch.a_th3 * p.elevator.full_rad < 0 else -1.0,
           GA.HAS_RUDDER.name: 1.0 if has_rudder else 0.0, GA.QBAR_REF.name: p.qbar_pa}
    if has_rudder and p.rudder is not None and p.yaw is not None:
        out[GA.RUDDER_FULL.name] = abs(p.rudder.full_rad)
        out[GA.RUDDER_SIGN.name] = 1.0 if p.yaw.n_dr * p.rudder.full_rad < 0 else -1.0
    return out


FEEDS = tuple(p.name for p in (GA.AILERON_FF_BETA, GA.AILERON_FF_R, GA.RUDDER_FF_P, GA.RUDDER_FF_R, GA.RUDDER_FF_ACCEL,
                                GA.ELEVATOR_FF_DCL, GA.ELEVATOR_FF_Q))


def crossfeeds(p: ii.Plants) -> dict[str, float]:
    """The generic autopilot's crossfeeds at the tuning speed (their ``-lift-gain`` parts left 0):
    the aileron that cancels the rolling moments of sideslip and yaw rate, ``-L_b/a_phi2`` and
    ``-(L_r/a_phi2) 2V/b``, and where there is a rudder the rudder that cancels the yawing moments
    of a steady roll (the roll rate's and the aileron's that holds it, ``da = (a_phi1/a_phi2) p``),
    of the turn's yaw rate and of its spin-up: ``(N_p'/|N_dr|) 2V/b``, ``(N_r/|N_dr|) 2V/b`` and
    ``-1/|N_dr|`` (the autopilot's senses: + aileron rolls right, + rudder yaws left)."""
    r, v = p.roll, p.airspeed_mps
    if p.span_m <= 0.0:
        return {}
    b2v = 2.0 * v / p.span_m
    a2 = abs(r.a_phi2)
    out = {GA.AILERON_FF_BETA.name: -r.l_beta / a2, GA.AILERON_FF_R.name: -r.l_r / a2 * b2v}
    if p.elevator_per_cl_rad != 0.0 and p.chord_m > 0.0:
        # the autopilot's elevator sense (+ nose down): the surface's times its sign and the command's
        sense = airframe_settings(p, False)[GA.ELEVATOR_SIGN.name] * math.copysign(1.0, p.elevator.full_rad)
        out |= {GA.ELEVATOR_FF_DCL.name: sense * p.elevator_per_cl_rad,
                GA.ELEVATOR_FF_Q.name: -p.pitch.a_th1 / abs(p.pitch.a_th3) * 2.0 * v / p.chord_m}
    if p.yaw is not None:
        ndr = abs(p.yaw.n_dr)
        n_p = r.n_p + r.n_da * r.a_phi1 / r.a_phi2
        out |= {GA.RUDDER_FF_P.name: n_p / ndr * b2v, GA.RUDDER_FF_R.name: p.yaw.n_r / ndr * b2v,
                GA.RUDDER_FF_ACCEL.name: -1.0 / ndr}
    return out


def _props(settings: Mapping[str, float]) -> dict[jp.Prop, float]:
    return {jp.Prop(k, "declared"): v for k, v in settings.items()}


def identify(backend, flight: ii.Flight, has_rudder: bool, design: AutopilotDesign,
             engines: int = 1) -> tuple[ii.Plants, dict[str, float]]:
    """Every plant and the airframe settings (yaw and airspeed are identified with the attitude
    loops of the first design holding; the throttle step moves every engine's throttle)."""
    def actuator(cmd: jp.Prop, surface: str, axis: str) -> tuple[ii.Actuator, float]:
        return ii.identify_actuator(lambda schedule, seconds: ii._record(backend, flight, cmd, schedule, seconds,
                                                                         engaged=False), surface, axis)

    # each doublet twice the step that moves its surface (0.1 where 0.05 does): beyond the band
    ail, ail_step = actuator(jp.AILERON_CMD, "aileron_rad", "aileron")
    elev, elev_step = actuator(jp.ELEVATOR_CMD, "elevator_rad", "elevator")
    rud, rud_step = actuator(jp.RUDDER_CMD, "rudder_rad", "rudder") if has_rudder else (None, 0.05)
    roll = ii.fit_roll(ii._record(backend, flight, jp.AILERON_CMD, ii.doublet(2.0 * ail_step, 0.5), 2.0,
                                  engaged=False))
    pitch = ii.fit_pitch(ii._record(backend, flight, jp.ELEVATOR_CMD, ii.doublet(2.0 * elev_step, 0.5), 2.0,
                                    engaged=False))
    backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, flight.airspeed_mps), flight.limits())
    qbar = backend.get_property(jp.QBAR) * PA_PER_PSF
    plants = ii.Plants(flight.airspeed_mps, flight.alt_m, qbar, backend.dt_s, ail, elev, rud, roll, pitch, None, None,
                       span_m=backend.get_property(jp.WING_SPAN) * jp.M_PER_FT,
                       elevator_per_cl_rad=_elevator_per_cl(backend, flight),
                       chord_m=backend.get_property(jp.WING_CHORD) * jp.M_PER_FT)
    air = airframe_settings(plants, has_rudder)
    _, gains, problems = design_loops(plants, design)
    if problems:  # the attitude loops cannot hold the yaw and airspeed experiments
        return plants, air
    # every property tune sets, at the first design's value or off, so that a tune does not depend
    # on the settings a previous one left in the declaration (the adapter writes them at load)
    feeds_off = dict.fromkeys(FEEDS, 0.0)
    hold = {**air, **gains, **feeds_off, GA.HEADING_TAU.name: 1e3,  # the heading loop off: a sideslip turns it
            GA.AIRSPEED_KP.name: 0.0, GA.AIRSPEED_KI.name: 0.0}
    yaw = None
    if rud is not None:
        off = {**hold, GA.YAW_DAMPER.name: 0.0, GA.SIDESLIP_KP.name: 0.0, GA.SIDESLIP_KI.name: 0.0}
        yaw = ii.fit_yaw(ii._record(backend, flight, jp.RUDDER_CMD, ii.doublet(2.0 * rud_step, 0.5), 3.0, engaged=True,
                                    settings=_props(off)), flight.airspeed_mps)
        plants = _replace(plants, yaw=yaw)
        _, gains, _ = design_loops(plants, design)
        lateral = (jp.NAMESPACE + "yaw", jp.NAMESPACE + "sideslip")
        hold = {**hold, **{k: v for k, v in gains.items() if k.startswith(lateral)}}
    else:  # rudderless: the dutch roll from an aileron doublet with the roll hold on
        hold[GA.SIDESLIP_TO_ROLL.name] = 0.0
        dutch = ii.fit_dutch_roll(ii._record(backend, flight, jp.AILERON_CMD, ii.doublet(0.1, 0.5), 4.0,
                                             engaged=True, settings=_props(hold)), flight.airspeed_mps)
        plants = _replace(plants, dutch_roll=dutch)
        _, gains, _ = design_loops(plants, design)
        hold[GA.SIDESLIP_TO_ROLL.name] = gains.get(GA.SIDESLIP_TO_ROLL.name, 0.0)
    du = throttle_step(backend.get_property(jp.THROTTLE_CMD))
    throttles = tuple(jp.throttle_cmd(i) for i in range(engines))
    speed = ii.fit_airspeed(ii._record(backend, flight, throttles, ii.step(du), AIRSPEED_RECORD_S, engaged=True,
                                       settings=_props(hold)))
    plants = _replace(plants, airspeed=speed)
    return plants, airframe_settings(plants, has_rudder)


THROTTLE_STEP = 0.1
# the throttle step's record: t6texan2's a_v of 0.05 1/s gives a fit of its increments explaining
# 84 % over 6 s, 95 % over 10 s
AIRSPEED_RECORD_S = 10.0


def throttle_step(trim_throttle: float) -> float:
    """The airspeed experiment's throttle step from the trim's throttle: +0.1 where the throttle
    has that much room, else toward the side with more, at most half of it (a step into the stop
    would be cut, and the fit would see a smaller one than it was told)."""
    up, down = 1.0 - trim_throttle, trim_throttle
    if up >= 2.0 * THROTTLE_STEP:
        return THROTTLE_STEP
    return min(THROTTLE_STEP, 0.5 * up) if up >= down else -min(THROTTLE_STEP, 0.5 * down)


def _elevator_per_cl(backend, flight: ii.Flight) -> float:
    """``d(elevator)/d(CL)`` of level trims at 0.9 and 1.1 of the speed, ``CL = W/(qbar S)``
    [rad of surface]; 0 where either does not trim (the lift feed-forward is then left off)."""
    points = []
    for v in (0.9 * flight.airspeed_mps, 1.1 * flight.airspeed_mps):
        f = ii.Flight(v, flight.alt_m)
        if not backend.initialize(InitialConditions(52.0, 21.0, f.alt_m, 0.0, v), f.limits()).ok:
            return 0.0
        cl = backend.get_property(jp.WEIGHT) / (backend.get_property(jp.QBAR) * backend.get_property(jp.WING_AREA))
        points.append((cl, backend.state().elevator_rad))
    (c0, d0), (c1, d1) = points
    return (d1 - d0) / (c1 - c0) if abs(c1 - c0) > 1e-9 else 0.0


def _replace(p: ii.Plants, **changes: object) -> ii.Plants:
    from dataclasses import replace

    return replace(p, **changes)  # type: ignore[arg-type]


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
                                ("pitch", 3.0, max(3.0 + 8.0 * taus["pitch"], slow)),
                                ("airspeed", math.nan, max(5.0 + 8.0 * taus["airspeed"], slow))):
        if only and name not in only:
            continue
        trim = backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, v), flight.limits())
        for prop, value in _props(settings).items():
            backend.set_property(prop, value)
        if name == "airspeed":
            size = airspeed_step(v, trim.throttle, throttle_per_mps, envelope)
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
        out.append(StepCheck(name, sign * size, settle, over, ok, math.degrees(beta), v))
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


RETRIES = 4  # redesigns of a loop whose verifying step fails, each at another bandwidth
RETRY_FACTOR = 0.7  # the bandwidth times this after an overshoot or no settling, over it after a slow step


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
        why = "never settled within 5 %"
    elif s.overshoot > design.max_overshoot:
        why = f"overshot by {s.overshoot:.0%} (at most {design.max_overshoot:.0%})"
    else:
        why = f"settled in {s.settle_s:.0f} s (at most {design.max_settle_s:g}, autopilot.design.max_settle_s)"
    return f"the {s.size:g} step {why}"


def tune(name: str, root: Path | None, airspeed_mps: float, alt_m: float, design: AutopilotDesign,
         has_rudder: bool, engines: int = 1, envelope: tuple[float, float] | None = None) -> Tuning:
    """Identify, design, compute the margins and verify (module docstring). A pitch or airspeed
    loop of an automatic bandwidth whose step fails is designed again, its bandwidth lowered by
    :data:`RETRY_FACTOR` after an overshoot or no settling and raised after a slow step (the
    margins search still lowering it where they fail), up to :data:`RETRIES` times, and what it
    chose is said in ``choices``."""
    from harness.backends.jsbsim import JSBSimBackend

    backend = JSBSimBackend(aircraft=name, sim_rate_hz=ii.SIM_RATE_HZ, root_dir=root)
    flight = ii.Flight(airspeed_mps, alt_m)
    plants, air = identify(backend, flight, has_rudder, design, engines)
    feeds = crossfeeds(plants)
    per_mps = plants.airspeed.a_v / plants.airspeed.b_v if plants.airspeed is not None else 0.0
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
    for attempt in range(RETRIES + 1):
        loops, gains, problems = design_loops(plants, design, start)
        settings = {**air, **gains, **feeds}
        if problems:
            return Tuning(plants, tuple(loops), (), settings, tuple(problems), feeds, tuple(choices))
        changed = tuple(n for n in ("heading", "pitch", "airspeed")
                        if any(previous.get(k) != v for k, v in gains.items() if _loop_of(k) == n))
        previous = dict(gains)
        taus = _taus(plants, loops, gains)
        for c in verify(backend, flight, settings, design, taus, per_mps, envelope, changed):
            # a heading step is known by its size; pitch's and airspeed's by the name
            steps[(airspeed_mps, c.name, round(abs(c.size)) if c.name == "heading" else 0)] = c
        failed = [c for c in steps.values() if not c.ok]
        bws = {lp.loop: lp.bandwidth_radps for lp in loops}
        retry = {}
        for c in failed:
            if c.name in retry:
                continue
            automatic = {"pitch": design.pitch.bandwidth_radps, "airspeed": design.airspeed.bandwidth_radps}
            if c.name not in automatic or automatic[c.name] is not None or attempt == RETRIES:
                continue
            slow = math.isfinite(c.settle_s) and c.overshoot <= design.max_overshoot
            retry[c.name] = bws[c.name] / RETRY_FACTOR if slow else bws[c.name] * RETRY_FACTOR
            choices.append(f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s with "
                           f"{bws[c.name]:.3g} rad/s: designed again at {retry[c.name]:.3g} rad/s")
        if not retry:
            break
        start.update(retry)
    for c in steps.values():
        if not c.ok:
            problems.append(f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s: {_what_to_try(c.name)}")
    across: list[str] = []
    if not problems:  # the same gains (the autopilot scales them with the dynamic pressure) at both ends
        for f in flights[1:]:
            checks = verify(backend, f, settings, design, taus, per_mps, envelope)
            steps |= {(f.airspeed_mps, c.name, k): c for k, c in enumerate(checks)}
            across += [f"{c.name}: {_step_problem(c, design)} at {c.airspeed_mps:g} m/s" for c in checks if not c.ok]
    order = list(steps.values())  # by speed as flown (the tuning speed first), each in verify's order
    return Tuning(plants, tuple(loops), tuple(order), settings, tuple(problems), feeds, tuple(choices), tuple(across))


def _loop_of(prop: str) -> str:
    """The verified loop a gain belongs to (heading, pitch, airspeed; '' for the others)."""
    for loop in ("heading", "pitch", "airspeed"):
        if prop.startswith(jp.NAMESPACE + loop):
            return loop
    return ""
