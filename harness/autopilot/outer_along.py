"""The linear PID's along-track axis closed around the tuned airspeed loop, as a linear loop
(pure computation, no JSBSim): the margin ``aapf-aircraft tune`` reports after the outer loop's
time scale (docs/outer_loop_scaling.md, "The along-track axis around the speed loop").

The x axis commands the airspeed ``V_c = V_L + kp e + kd e' + ki int e`` from the along-track
error ``e`` (point minus aircraft), and in still air ``e' = V_L - V``. The airspeed hold closes
``V = T_v V_c`` with ``T_v = L_v / (1 + L_v)``, ``L_v`` the PI on ``b_v/(s + a_v)`` behind the
engine lag and one frame (:func:`harness.autopilot.loop_design.airspeed_loop`). Broken at the
speed, the along-track loop is

    L_x(s) = T_v(s) (kd s^2 + kp s + ki) / s^2.

Rule 1 divides ``omega_n = sqrt(ki / (1 + kd))`` by the time scale of the heading hold, which
says nothing of the speed loop: behind a slow one (Camel's rotary engine, lag 7.85 s, speed
loop crossover 0.111 rad/s) the axis crosses over where the speed loop has lost its phase, and
it oscillates at that crossover with the throttle swinging between its stops (Camel, lateral
case at time scale 2.821: phase margin 6.1 deg at 0.324 rad/s, a 19 s period; flown, the
along-track error +-6 m at a 20 s period with the throttle 0-1). ``kd`` has no unit of time and
speeds the loop up (a speed feedback of ``kd`` around the airspeed hold) while adding its phase
lead, so neither slower
``kp, ki`` nor another ``kd`` gives the axis much margin behind such a speed loop (Camel: 28 deg
at time scale 8, and flown so, a worse lateral case: the slow speed loop is the limit).
"""

from __future__ import annotations

import math

import control as ct

from harness.autopilot import loop_design as ld

MIN_PHASE_DEG = 30.0
"""Below this phase margin the along-track axis is reported as likely to oscillate."""


def along_track_loop(a_v: float, b_v: float, engine_tau_s: float, speed_pi: ld.Pid, delay_s: float,
                     kp_x_per_s: float, ki_x_per_s2: float, kd_x: float) -> ld.Loop:
    """``L_x``, broken at the airspeed (module docstring): the speed plant ``a_v`` [1/s], ``b_v``
    [m/s^2 per unit throttle], ``engine_tau_s`` [s], its PI ``speed_pi`` and the frame's
    ``delay_s`` [s]; the linear PID's x gains as flown (``kp_x`` [1/s], ``ki_x`` [1/s^2], ``kd_x``)."""
    speed = ct.feedback(ld.airspeed_loop(a_v, b_v, speed_pi, engine_tau_s, delay_s), 1)
    return speed * ct.tf([kd_x, kp_x_per_s, ki_x_per_s2], [1.0, 0.0, 0.0])


def along_track_margins(a_v: float, b_v: float, engine_tau_s: float, speed_pi: ld.Pid, delay_s: float,
                        time_scale: float, kp_x_per_s: float, ki_x_per_s2: float, kd_x: float) -> ld.Margins:
    """The margins of :func:`along_track_loop` with the x gains written for the Zagi at the
    outer loop's ``time_scale`` (rule 1: ``kp / s``, ``ki / s^2``, ``kd`` kept)."""
    if not (math.isfinite(time_scale) and time_scale > 0.0):
        raise ValueError(f"time_scale must be positive and finite, got {time_scale!r}")
    return ld.margins(along_track_loop(a_v, b_v, engine_tau_s, speed_pi, delay_s, kp_x_per_s / time_scale,
                                       ki_x_per_s2 / time_scale ** 2, kd_x))


def along_track_limits(m: ld.Margins) -> bool:
    """Whether the axis's phase margin is below :data:`MIN_PHASE_DEG` (or its closed loop unstable):
    the speed loop, not the heading hold, then limits the outer loop's common time scale."""
    return not (m.closed_loop_stable and math.isfinite(m.phase_margin_deg) and m.phase_margin_deg >= MIN_PHASE_DEG)


def along_track_note(m: ld.Margins, time_scale: float) -> str | None:
    """The note ``tune`` prints where :func:`along_track_limits`, else None."""
    if not along_track_limits(m):
        return None
    period = f", an oscillation of about {2.0 * math.pi / m.crossover_radps:.3g} s" if m.crossover_radps > 0 else ""
    state = "" if m.closed_loop_stable else ", its closed loop unstable"
    return (f"the linear PID's along-track axis at time scale {time_scale:.4g} around the tuned airspeed loop: "
            f"phase margin {m.phase_margin_deg:.3g} deg at {m.crossover_radps:.3g} rad/s (below "
            f"{MIN_PHASE_DEG:g}{state}){period} with the throttle between its stops is likely: the speed loop "
            "is slow beside the outer loop (docs/outer_loop_scaling.md, \"The along-track axis around the "
            "speed loop\")")
