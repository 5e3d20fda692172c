"""``aapf-aircraft tune NAME [--airspeed MPS] [--altitude M] [--dry-run]``: the generic
autopilot's inner-loop gains from responses measured on the aircraft's JSBSim model
(:mod:`harness.autopilot.inner_tune`), written into ``autopilot.settings:`` of
``aircraft/NAME/aircraft.yaml`` with the margins table printed. A loop that cannot be identified,
or whose margins or step response fail, is named with what to try; nothing is written then and
the exit status is 1."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Mapping
from pathlib import Path

from harness.backends.properties import NAMESPACE
from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED

PROG = "aapf-aircraft"
GENERIC = "generic_autopilot.xml"


def _g(x: float, fmt: str = ".3g") -> str:
    return "-" if not math.isfinite(x) else format(x, fmt)


def margins_table(name: str, tuning) -> str:
    """The plants, the gains with their design and margins, and the step responses (Markdown)."""
    p = tuning.plants
    lines = [f"{name}: inner loops tuned at {p.airspeed_mps:g} m/s, {p.alt_m:g} m (qbar {p.qbar_pa:.1f} Pa), "
             f"{1.0 / p.dt_s:g} Hz",
             f"plants: roll a_phi1 {p.roll.a_phi1:.3g} 1/s, a_phi2 {p.roll.a_phi2:.3g} 1/s^2 "
             f"(fit R^2 {p.roll.r2:.4f}); "
             f"pitch a_th1 {p.pitch.a_th1:.3g} 1/s, a_th2 {p.pitch.a_th2:.3g} 1/s^2, a_th3 {p.pitch.a_th3:.3g} 1/s^2 "
             f"(R^2 {p.pitch.r2:.4f}), lift lag z_alpha {p.pitch.z_alpha:.3g} 1/s"]
    if p.yaw is not None:
        lines.append(f"        yaw Y_beta {p.yaw.y_beta:.3g} 1/s, N_beta {p.yaw.n_beta:.3g} 1/s^2, N_r {p.yaw.n_r:.3g} "
                     f"1/s, N_dr {p.yaw.n_dr:.3g} 1/s^2 (R^2 {p.yaw.r2:.4f})")
    if p.dutch_roll is not None:
        d = p.dutch_roll
        lines.append(f"        dutch roll (no rudder, roll held) Y_beta {d.y_beta:.3g} 1/s, "
                     f"N_beta {d.n_beta:.3g} 1/s^2, "
                     f"N_r {d.n_r:.3g} 1/s, N_p {d.n_p:.3g} 1/s, N_da {d.n_da:.3g} 1/s^2 (R^2 {d.r2:.4f})")
    if p.airspeed is not None:
        a = p.airspeed
        climb = f", climb g dgamma/dV {a.loop_a_v - a.a_v:.3g} 1/s" if a.climb_per_mps else ""
        lines.append(f"        airspeed a_v {a.a_v:.3g} 1/s{climb}, b_v {a.b_v:.3g} m/s^2, engine lag "
                     f"{a.engine_tau_s:.3g} s (R^2 {a.r2:.4f})")
    acts = [("aileron", p.aileron), ("elevator", p.elevator)] + ([("rudder", p.rudder)] if p.rudder else [])
    lines.append("actuators: " + ", ".join(
        f"{k} {abs(a.full_rad):.4g} rad " + (f"per unit command, {a.stop_rad:.4g} rad at its stop (a clip before "
                                             "its scale)" if math.isfinite(a.stop_rad) else "at full command")
        + f", lag {a.tau_s:.3g} s" for k, a in acts))
    lines += ["", "| loop | gains | design | crossover rad/s | PM deg | GM dB | margins |",
              "|---|---|---|---|---|---|---|"]
    for lp in tuning.loops:
        gains = ", ".join(f"{k.removeprefix(NAMESPACE)} {v:.3g}" for k, v in lp.gains.items())
        m = lp.margins
        lines.append(f"| {lp.loop} | {gains} | {lp.design} | {_g(m.crossover_radps)} | {_g(m.phase_margin_deg, '.0f')} "
                     f"| {_g(m.gain_margin_db, '.1f')} | {'met' if lp.ok else 'NOT MET'} |")
    if tuning.crossfeeds:
        feeds = ", ".join(f"{k.removeprefix(NAMESPACE)} {v:.3g}" for k, v in tuning.crossfeeds.items())
        lines += ["", f"crossfeeds (feed-forward, no loop): {feeds}"]
    if tuning.choices:
        lines += ["", "redesigned after a failed step: " + "; ".join(tuning.choices)]
    if tuning.across:
        lines += ["", "near the envelope's ends, not holding (reported, not refused): " + "; ".join(tuning.across)]
    lines += ["", "| step (closed loop, JSBSim) | size | settle s (5 %) | overshoot | max sideslip deg | from m/s | |",
              "|---|---|---|---|---|---|---|"]
    units = {"heading": "deg", "pitch": "deg", "airspeed": "m/s"}
    for s in tuning.steps:
        lines.append(f"| {s.name} | {s.size:g} {units[s.name]} | {_g(s.settle_s, '.2f')} | {s.overshoot:.0%} "
                     f"| {_g(s.max_beta_deg, '.1f')} | {_g(s.airspeed_mps, 'g')} | {'ok' if s.ok else 'FAILED'} |")
    return "\n".join(lines)


def settings_block(name: str, settings: Mapping[str, float], kept: Mapping[str, float], airspeed_mps: float,
                   alt_m: float) -> str:
    """The ``  settings:`` section of ``autopilot:`` (two-space indented)."""
    out = ["  settings:",
           f"    # Written by `{PROG} tune {name}` at {airspeed_mps:g} m/s, {alt_m:g} m "
           "(harness/autopilot/inner_tune.py):",
           "    # the generic autopilot's airframe facts and inner-loop gains from the model's measured responses;",
           "    # tune again rather than edit (the keys after `kept` were here before and are left as they were)."]
    out += [f"    {k}: {v:.6g}" for k, v in settings.items()]
    if kept:
        out.append("    # kept")
        out += [f"    {k}: {v:.6g}" for k, v in kept.items()]
    return "\n".join(out) + "\n"


# The identified plant parameter each loop's design rule needs positive (harness/autopilot/loop_design.py).
_LOOP_OF = {"a_phi2": ("roll", "aileron"), "a_th3": ("pitch", "elevator"), "b_v": ("airspeed", "throttle"),
            "n_dr": ("yaw", "rudder"), "roll_omega_radps": ("heading", "roll loop")}


def design_failure(err: Exception) -> str:
    """One line for a loop design that raised: the loop, the identified value, what to try."""
    text = " ".join(str(err).split())
    name = text.split(" ", 1)[0]
    if name in _LOOP_OF:
        loop, control = _LOOP_OF[name]
        return (f"{loop}: the identified plant's {text} (the {control}'s measured effect has the wrong sign or "
                f"none); try another --airspeed, or check that the {control} acts at this speed")
    return f"the design of the inner loops stopped: {type(err).__name__}: {text[:300]}"


def _failures(speeds: list[float], tried: list[str]) -> str:
    """One line for a tune that failed at every speed it tried (``tried``: "at V m/s: why" each):
    the reason once with its speeds when they agree, else each speed's in turn."""
    reasons = [t.split(": ", 1)[1] for t in tried]
    if len(set(reasons)) == 1:
        where = ", ".join(f"{v:g}" for v in speeds)
        return reasons[0] + (f" (at {where} m/s)" if len(speeds) > 1 else "")
    return "; ".join(tried)


def tuning_speeds(envelope) -> list[float]:
    """Where tune designs the loops, in order: the cruise, then the middle of its upper half,
    then of its lower half (rounded to 0.01 m/s)."""
    lo, mid, hi = envelope.min_level_mps, envelope.cruise_mps, envelope.max_level_mps
    return [mid, round(0.5 * (mid + hi), 2), round(0.5 * (lo + mid), 2)]


def _error(message: str) -> int:
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def cmd_tune(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_adopt import unknown_name
    from harness.core.aircraft import AircraftError, load_aircraft, project_root, replace_section

    if (problem := unknown_name(args.name)) is not None:
        return _error(problem)
    try:
        spec = load_aircraft(args.name)
    except AircraftError as err:
        return _error(str(err))
    if Path(spec.autopilot.file).name != GENERIC:
        return _error(f"NAME: {args.name} flies its own autopilot (autopilot.file: {spec.autopilot.file}); "
                      "tune designs "
                      f"the generic autopilot's gains (Systems/{GENERIC}, docs/aircraft.md)")
    envelope = getattr(spec, "envelope", None)
    airspeed = args.airspeed if args.airspeed is not None else (envelope.cruise_mps if envelope else 15.0)
    alt = args.altitude if args.altitude is not None else (envelope.altitude_m if envelope else 300.0)
    if not (math.isfinite(airspeed) and 1.0 <= airspeed <= 100.0):
        return _error(f"--airspeed: must be within 1-100 m/s, got {airspeed:g}")
    if not (math.isfinite(alt) and 10.0 <= alt <= 10000.0):
        return _error(f"--altitude: must be within 10-10000 m, got {alt:g}")
    propulsion = getattr(spec, "propulsion", None)
    engines = propulsion.count if propulsion is not None else 1
    from harness.autopilot.inner_identify import IdentificationError
    from harness.autopilot.inner_tune import tune

    bounds = (envelope.min_level_mps, envelope.max_level_mps) if envelope is not None else None
    # the declared speed, or the cruise and then two others of the envelope where the cruise fails
    speeds = [airspeed] if args.airspeed is not None or envelope is None else tuning_speeds(envelope)
    tried: list[str] = []
    for v in speeds:
        try:
            t = tune(args.name, project_root(), v, alt, spec.autopilot.design,
                     has_rudder=spec.surfaces.rudder_pos is not None, engines=engines, envelope=bounds)
        except IdentificationError as err:
            tried.append(f"at {v:g} m/s: {err}")
            continue
        except (ValueError, ArithmeticError) as err:  # a design rule given an identified plant it cannot take
            tried.append(f"at {v:g} m/s: {design_failure(err)}")
            continue
        if not t.problems or v == speeds[-1]:
            break
        tried.append(f"at {v:g} m/s: " + "; ".join(t.problems))
    else:
        print(f"{PROG}: tune {args.name} failed: {_failures(speeds, tried)}", file=sys.stderr)
        return EXIT_FAILED
    airspeed = v
    for line in tried:
        print(f"{PROG}: tune {args.name}: note: not tuned {line}; tried the next speed", file=sys.stderr)
    print(margins_table(args.name, t))
    if t.problems:
        for problem in t.problems:
            print(f"{PROG}: tune {args.name}: {problem}", file=sys.stderr)
        print(f"{PROG}: tune {args.name}: nothing written", file=sys.stderr)
        return EXIT_FAILED
    if args.dry_run:
        return 0
    kept = {k: v for k, v in spec.autopilot.settings.items() if k not in t.settings}
    try:
        path = replace_section(args.name, "autopilot.settings",
                               settings_block(args.name, t.settings, kept, airspeed, alt))
    except AircraftError as err:  # a full disk: the declaration is left as it was
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return EXIT_FAILED
    print(f"wrote autopilot.settings into {path}")
    rc = _tune_outer_loop(args.name)
    _along_track_note(args.name, t)
    return rc


def fly_experiment(name: str, time_scale: float, kd_y: float | None = None):
    """One flight of the outer loop's experiment (:func:`harness.autopilot.outer_tune.experiment`)
    at ``time_scale`` (and the linear PID's ``kd_y`` where given), its gains given so rule 1 leaves
    them as they are: an ``outer_tune.Rung``."""
    from harness import api
    from harness.autopilot import outer_tune
    from harness.config import apply_overrides, scenario_from_dict
    from harness.controllers.registry import controller_spec

    spec = controller_spec("linear_pid")
    defaults = {k: spec.config.model_fields[k].default for k in spec.time_powers}
    doc = outer_tune.experiment(name, time_scale, defaults, spec.time_powers,
                                {"kd_y": kd_y} if kd_y is not None else None)
    gains = [(f"controller.{k}", v) for k, v in doc["controller"].items() if k != "type"]
    summary = api.run(scenario_from_dict(apply_overrides(doc, gains, notes=[]))).summary
    rms = summary.get("rms_error_3d_m")
    return outer_tune.Rung(time_scale, str(summary.get("regime") or summary.get("status") or ""),
                           float(rms) if isinstance(rms, (int, float)) else math.nan)


def _tune_outer_loop(name: str) -> int:
    """The outer loop's time scale measured with the inner loops just written
    (:mod:`harness.autopilot.outer_tune`), written as ``outer_loop:``; none tracking leaves rule 1's."""
    from harness.autopilot import outer_tune
    from harness.config.outer_scaling import heading_tau_s, time_scale
    from harness.core.aircraft import AircraftError, replace_section

    tau = heading_tau_s(name, {})
    if tau is None or time_scale(tau) == 1.0:
        return 0  # the gains as written: nothing to measure
    try:
        chosen, rungs = outer_tune.measure(name, time_scale(tau), fly_experiment)
        damping = outer_tune.measure_damping(name, chosen, fly_experiment) if chosen is not None else None
    except Exception as err:  # a flight that fails its trim or its start: rule 1 stays
        print(f"{PROG}: tune {name}: note: outer loop not measured ({type(err).__name__}: "
              f"{' '.join(str(err).split())[:200]}); flown at tau / 1.2 s", file=sys.stderr)
        return 0
    flown = ", ".join(f"s {r.time_scale:g}: {r.regime} {r.rms_3d_m:.3g} m" for r in rungs)
    if chosen is None:
        print(f"{PROG}: tune {name}: note: the outer loop tracked at no time scale ({flown}); flown at "
              "tau / 1.2 s", file=sys.stderr)
        return 0
    try:
        path = replace_section(name, "outer_loop", outer_tune.outer_loop_block(chosen, rungs, tau, damping))
    except AircraftError as err:
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return EXIT_FAILED
    print(f"outer loop: time scale {chosen.time_scale:g} (tau / 1.2 s: {time_scale(tau):.4g}) from the crosswind "
          f"experiment ({flown})")
    if damping is not None and damping[0] != 1.0:
        print(f"outer loop, linear PID: kd_y {damping[0]:g} at time scale {damping[1].time_scale:g} "
              f"({damping[1].rms_3d_m:.3g} m against {chosen.rms_3d_m:.3g} m at kd_y 1)")
    print(f"wrote outer_loop into {path}")
    return 0


def _along_track_note(name: str, t) -> None:
    """A note where the linear PID's along-track axis, at the time scale the outer loop flies, has
    little phase margin around the airspeed loop just tuned (:mod:`harness.autopilot.outer_along`)."""
    from harness.autopilot import loop_design as ld
    from harness.autopilot.outer_along import along_track_margins, along_track_note
    from harness.backends.properties import GENERIC_AP as GA
    from harness.config.outer_scaling import flown_time_scale, heading_tau_s
    from harness.controllers.registry import controller_spec

    plant, tau = t.plants.airspeed, heading_tau_s(name, {})
    if plant is None or tau is None or GA.AIRSPEED_KP.name not in t.settings:
        return
    fields = controller_spec("linear_pid").config.model_fields
    pi = ld.Pid(kp=t.settings[GA.AIRSPEED_KP.name], kd_s=0.0, ki_per_s=t.settings[GA.AIRSPEED_KI.name])
    s, _ = flown_time_scale(name, tau)
    m = along_track_margins(plant.loop_a_v, plant.b_v, plant.engine_tau_s, pi, t.plants.dt_s, s,
                            fields["kp_x"].default, fields["ki_x"].default, fields["kd_x"].default)
    if (note := along_track_note(m, s)) is not None:
        print(f"{PROG}: tune {name}: note: {note}", file=sys.stderr)


def add_parser(sub) -> None:
    t = sub.add_parser("tune", help="identify the inner-loop plants on JSBSim, design the generic autopilot's gains, "
                       "write them into autopilot.settings of aircraft/NAME/aircraft.yaml and print the margins table")
    t.add_argument("name", metavar="NAME", help="an aircraft folder of aircraft/ flying the generic autopilot")
    t.add_argument("--airspeed", type=float, default=None,
                   help="trimmed airspeed of the experiments [m/s] (default: the envelope's cruise, else 15)")
    t.add_argument("--altitude", type=float, default=None,
                   help="altitude [m] (default: the envelope's, else 300)")
    t.add_argument("--dry-run", action="store_true", help="print the table, write nothing")
