"""The generic autopilot's inner-loop gains from identified plants (pure computation, no JSBSim):
each loop designed for the declared bandwidth and damping (``autopilot.design``,
:mod:`harness.core.autopilot_design`; a bandwidth left null starts from its rule and is lowered
in steps of 15 % until the loop's margins hold), the crossfeeds that cancel the identified
couplings and the airframe settings measured on the model (:mod:`harness.autopilot.inner_tune`
runs it)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from harness.autopilot import inner_identify as ii, loop_design as ld, roll_rule as rr
from harness.autopilot.airspeed_design import STEP_HORIZON, fastest_pi
from harness.backends import properties as jp
from harness.core.autopilot_design import AutopilotDesign

GA = jp.GENERIC_AP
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


UNSTABLE_STIFFENING_STEP = 1.25  # a statically unstable dutch roll's stiffening raised by this factor
UNSTABLE_STIFFENING_STEPS = 4  # at most this many times, until the yaw loop's margins hold


def _meets(m: ld.Margins, design: AutopilotDesign) -> bool:
    # nan (no phase margin to read) compares false: not met
    return (m.closed_loop_stable and m.phase_margin_deg >= design.margins.phase_deg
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
    crossover = (f"crossover {m.crossover_radps:.3g} rad/s" if math.isfinite(m.crossover_radps)
                 else "no gain crossover")
    unstable = "" if m.closed_loop_stable else "; the closed loop is unstable"
    return f"{crossover}, PM {m.phase_margin_deg:.0f} deg, GM {m.gain_margin_db:.1f} dB{unstable}"


def design_loops(p: ii.Plants, design: AutopilotDesign, start: Mapping[str, float] | None = None,
                 airspeed_by_step: bool = False) -> tuple[list[LoopResult], dict[str, float], list[str]]:
    """Roll, pitch and heading from the attitude plants (and yaw, airspeed where identified);
    ``start``: loop -> the bandwidth an automatic search starts from instead of its rule's (a
    retry after a failed step, :func:`tune`); ``airspeed_by_step``: the airspeed PI that settles
    soonest on its plant (:func:`harness.autopilot.airspeed_design.fastest_pi`) instead of the
    crossover rule's, where one meets the margins."""
    start = start or {}
    dt, problems, out = p.dt_s, [], []
    ratio = design.integrator_ratio
    a1, a2 = p.roll.a_phi1, abs(p.roll.a_phi2)
    r = design.roll
    # the slope's deflection at full command, not a measured stop: the stop is read one way only
    # (a held +1), which an asymmetric travel shows as well (the L410's elevator: 0.14 rad nose-down)
    ail = abs(p.aileron.full_rad)
    rate = r.bank_rate_fraction * a2 * ail / max(a1, 1e-6)
    w_sat = math.sqrt(a2 * ail / math.radians(r.saturation_error_deg))
    # the bank command is rate limited: the saturation rule's step never comes (roll_rule)
    w0 = r.bandwidth_radps or rr.reversal_bandwidth(
        a1, a2, r.damping, ratio, ail, rate, math.radians(design.heading.bank_range_deg),
        p.aileron.tau_s, dt, w_sat)

    def roll(w: float) -> tuple[ld.Pid, ld.Margins]:
        pid = ld.design_roll(a1, a2, w, r.damping, ratio)
        return pid, ld.margins(ld.roll_loop(a1, a2, pid, p.aileron.tau_s, dt))

    w_roll, roll_pid, m = _search(w0, r.bandwidth_radps is not None, roll, design)
    out.append(LoopResult("roll", {GA.ROLL_KP.name: roll_pid.kp, GA.ROLL_KD.name: roll_pid.kd_s,
                                   GA.ROLL_KI.name: roll_pid.ki_per_s, GA.ROLL_RATE_LIMIT.name: rate},
                          _second_order(w_roll, (a1 + roll_pid.kd_s * a2) / (2.0 * w_roll), r.damping)
                          + (f"; the aileron within full through a +-{design.heading.bank_range_deg:g} deg bank "
                             f"reversal at the rate limit (saturation rule {w_sat:.3g} rad/s)"
                             if r.bandwidth_radps is None and w0 > w_sat else ""),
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
        # a rudder that stops short of its slope (the Camel's, at 7 deg): its sideslip gain no lower
        # than the saturation rule's, or the turn coordinator lets the sideslip build to the stop
        floor = p.rudder.stop_rad / math.radians(yd.stop_sideslip_deg) if math.isfinite(p.rudder.stop_rad) else 0.0
        w0_sq = y.n_beta + y.y_beta * y.n_r
        # a statically unstable dutch roll (w0^2 < 0) needs the sideslip loop to hold the airframe at all:
        # its stiffening is raised until the margins hold (XB-70 at 89.8 m/s: PM 31 deg at 1.2, 45 at 1.5)
        stiffenings = [yd.stiffening * UNSTABLE_STIFFENING_STEP ** k for k in range(UNSTABLE_STIFFENING_STEPS + 1)]
        for stiffening in stiffenings if w0_sq < 0.0 else stiffenings[:1]:
            try:
                g = ld.design_yaw(y.y_beta, y.n_beta, y.n_r, y.n_dr, yd.damping, stiffening, ratio, floor)
            except ValueError as err:
                problems.append(f"yaw: {err}; declare no rudder (surfaces.rudder_pos: null) to leave it off")
                break
            my = ld.margins(ld.yaw_loop(y.y_beta, y.n_beta, y.n_r, y.n_dr, g, yd.washout_s, p.rudder.tau_s, dt))
            if _meets(my, design) or stiffening == stiffenings[-1] or w0_sq >= 0.0:
                own = (f"{math.sqrt(w0_sq):.3g}" if w0_sq >= 0.0 else
                       f"unstable (divergence {math.sqrt(-w0_sq):.3g} 1/s, stiffened {stiffening:.3g} times "
                       "its mirror)")
                out.append(LoopResult("yaw", {GA.YAW_DAMPER.name: g.yaw_damper_s, GA.YAW_WASHOUT.name: yd.washout_s,
                                              GA.SIDESLIP_KP.name: g.sideslip_gain,
                                              GA.SIDESLIP_KI.name: g.sideslip_ki_per_s},
                                      f"dutch roll {own} -> {g.omega_radps:.3g} rad/s, zeta {g.zeta:.2f}"
                                      + (f"; sideslip gain the rudder's stop {p.rudder.stop_rad:.3g} rad per "
                                         f"{yd.stop_sideslip_deg:g} deg" if g.sideslip_gain == floor > 0 else ""),
                                      my, _meets(my, design)))
                break
    if p.dutch_roll is not None and p.rudder is None:
        out.append(_sideslip_to_roll(p, p.dutch_roll, roll_pid, tau, design))
    if p.airspeed is not None:
        a = p.airspeed
        ad = design.airspeed
        w0 = ad.bandwidth_radps or start.get("airspeed") or w_pitch / ad.separation

        def speed(w: float) -> tuple[ld.Pid, ld.Margins]:
            pid = ld.design_airspeed_crossover(a.loop_a_v, a.b_v, a.engine_tau_s, w, ad.zero_ratio)
            return pid, ld.margins(ld.airspeed_loop(a.loop_a_v, a.b_v, pid, a.engine_tau_s, dt))

        fast = None
        if airspeed_by_step:
            fast = fastest_pi(a.loop_a_v, a.b_v, a.engine_tau_s, dt, ad.bandwidth_radps or w_pitch / ad.separation,
                              design.margins.phase_deg, design.margins.gain_db, design.max_overshoot,
                              STEP_HORIZON * design.max_settle_s)
        if fast is not None:
            w_v, v_pid, m = fast.crossover_radps, fast.pid, fast.margins
            why = (f"the PI that settles soonest on the plant: crossover {w_v:.3g} rad/s, PI zero "
                   f"{w_v / fast.zero_ratio:.3g} rad/s, its step {fast.settle_s:.3g} s there")
        else:
            w_v, v_pid, m = _search(w0, ad.bandwidth_radps is not None, speed, design)
            why = f"crossover {w_v:.3g} rad/s, PI zero {w_v / ad.zero_ratio:.3g} rad/s"
        out.append(LoopResult("airspeed", {GA.AIRSPEED_KP.name: v_pid.kp, GA.AIRSPEED_KI.name: v_pid.ki_per_s},
                              f"{why}; engine lag {a.engine_tau_s:.3g} s", m, _meets(m, design), w_v))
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
