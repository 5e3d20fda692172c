"""The experiments of ``aapf-aircraft tune`` on the trimmed JSBSim model: the actuators, roll and
pitch with the autopilot off, then the dutch roll (or yaw) and the airspeed with the attitude
loops of a first design holding (:mod:`harness.autopilot.inner_identify` fits each)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from harness.autopilot import airspeed_identify as ai, inner_identify as ii, pitch_fcs, yaw_fcs
from harness.autopilot.inner_design import FEEDS, GA, airframe_settings, design_loops
from harness.backends import properties as jp
from harness.backends.base import InitialConditions
from harness.core.autopilot_design import AutopilotDesign

PA_PER_PSF = 47.880259


def _props(settings: Mapping[str, float]) -> dict[jp.Prop, float]:
    return {jp.Prop(k, "declared"): v for k, v in settings.items()}


def identify(backend, flight: ii.Flight, has_rudder: bool, design: AutopilotDesign,
             engines: int = 1) -> tuple[ii.Plants, dict[str, float]]:
    """Every plant and the airframe settings (yaw and airspeed are identified with the attitude
    loops of the first design holding; the throttle step moves every engine's throttle)."""
    def actuator(cmd: jp.Prop, surface: str, axis: str) -> tuple[ii.Actuator, float]:
        def record(schedule: ii.Schedule, seconds: float) -> ii.Record:
            return ii._record(backend, flight, cmd, schedule, seconds, engaged=False)

        act, step = ii.identify_actuator(record, surface, axis)
        return replace(act, stop_rad=ii.surface_stop(record, surface, act)), step

    # each doublet twice the step that moves its surface (0.1 where 0.05 does): beyond the band
    ail, ail_step = actuator(jp.AILERON_CMD, "aileron_rad", "aileron")
    elev, elev_step = actuator(jp.ELEVATOR_CMD, "elevator_rad", "elevator")
    rud, rud_step = actuator(jp.RUDDER_CMD, "rudder_rad", "rudder") if has_rudder else (None, 0.05)
    roll = ii.fit_roll(ii._record(backend, flight, jp.AILERON_CMD, ii.doublet(2.0 * ail_step, 0.5), 2.0,
                                  engaged=False))
    doublet = ii._record(backend, flight, jp.ELEVATOR_CMD, ii.doublet(2.0 * elev_step, 0.5), 2.0, engaged=False)
    pitch = ii.fit_pitch(doublet)
    fcs = pitch_fcs.surface_feedback(doublet, elev)
    if fcs is not None:  # a fly-by-wire: the plant the command drives
        pitch, elev = pitch_fcs.fold(pitch, fcs)
    backend.initialize(InitialConditions(52.0, 21.0, flight.alt_m, 0.0, flight.airspeed_mps), flight.limits())
    qbar = backend.get_property(jp.QBAR) * PA_PER_PSF
    plants = ii.Plants(flight.airspeed_mps, flight.alt_m, qbar, backend.dt_s, ail, elev, rud, roll, pitch, None, None,
                       span_m=backend.get_property(jp.WING_SPAN) * jp.M_PER_FT,
                       # the trimmed surfaces of a fly-by-wire are its integrator's, not the command's:
                       # the lift feed-forward is left off
                       elevator_per_cl_rad=_elevator_per_cl(backend, flight) if fcs is None else 0.0,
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
        rec = ii._record(backend, flight, jp.RUDDER_CMD, ii.doublet(2.0 * rud_step, 0.5), 3.0, engaged=True,
                         settings=_props(off))
        yaw = ii.fit_yaw(rec, flight.airspeed_mps)
        # the model's own yaw damper, kept for tune's second design (harness.autopilot.inner_tune)
        plants = _replace(plants, yaw=yaw, rudder_feedback=yaw_fcs.rudder_feedback(rec, rud))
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

    def after_baseline() -> ii.AirspeedPlant:
        return ai.fit_airspeed(ii._record(backend, flight, throttles, ii.step(du, BASELINE_S),
                                          BASELINE_S + AIRSPEED_RECORD_S, engaged=True, settings=_props(hold)))

    baselined = None
    try:
        speed = ai.fit_airspeed(ii._record(backend, flight, throttles, ii.step(du), AIRSPEED_RECORD_S, engaged=True,
                                           settings=_props(hold)))
    except ii.IdentificationError:
        # a short engine lag makes the lagged throttle a constant from the first frame on, which
        # the fit's constant then takes for itself (f15: a steady +0.8 m/s^2 fitted as b_v -2.5
        # and c +1.1; Short_S23: 68 % of the increments, the throttle 31 % of the speed): the
        # step after a baseline of the trim, which pins the constant
        speed = after_baseline()
    else:
        if ai.engine_lag_at_floor(speed):
            # the same confusion where the fit is accepted (f16 at 81.23 m/s: b_v 21.8 m/s^2, lag
            # 0.01 s; after a baseline 15.0 m/s^2, 0.29 s): kept for tune's second design
            try:
                baselined = after_baseline()
            except ii.IdentificationError:
                baselined = None
    if ai.engine_lag_bounded(speed):  # an engine slower than the bound: a record that sees it settle
        seconds = AIRSPEED_RECORD_S * LONG_RECORD_FACTOR
        speed = ai.fit_airspeed(ii._record(backend, flight, throttles, ii.step(du), seconds, engaged=True,
                                           settings=_props(hold)), (0.01, seconds))
    plants = _replace(plants, airspeed=speed, airspeed_baselined=baselined)
    return plants, airframe_settings(plants, has_rudder)


THROTTLE_STEP = 0.1
# the throttle step's record: t6texan2's a_v of 0.05 1/s gives a fit of its increments explaining
# 84 % over 6 s, 95 % over 10 s
AIRSPEED_RECORD_S = 10.0
# where the lag fits at its bound: Camel's rotary engine, 7.7 s over 30 s (9.6 s over 10 s, the
# response not yet bent over; the bound of 5 s gave 5.0 s and a loop that settled in 33 s)
LONG_RECORD_FACTOR = 3.0
BASELINE_S = 2.0  # the trim held before the throttle step where the plain step's fit is against it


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
