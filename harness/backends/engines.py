"""A JSBSim model's engines: what they are (:func:`model_engines`, read from its XML) and
starting them before the trim as its declaration's ``propulsion`` says
(:class:`harness.core.aircraft.Propulsion`; :func:`start_engines`): no aircraft fact is in the adapter.

With the four Propagate integrators set to 0 (none) the airframe does not move while the
engine and propeller models run: JSBSim's propeller starts at 0 RPM, powering it from rest in
flight gives a one-step torque spike, and the trim's steady-state search needs it running.
This module drives the model through the adapter's property access (it does not import
JSBSim; harness/backends/jsbsim.py does).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from harness.backends import properties as jp
from harness.core.aircraft import AircraftSpec

KINDS = {"electric_engine": "electric", "piston_engine": "piston", "turbine_engine": "turbine",
         "turboprop_engine": "turboprop", "rocket_engine": "rocket",
         "brushless_dc_motor": "electric"}  # the engine file's root element -> kind
START_ALT_FT = 1000.0  # where the engines start: any altitude, the frozen airframe does not move


@dataclass(frozen=True)
class Model:
    """The adapter's hands on a loaded model: read, write, test for a property; step; run the ICs."""

    get: Callable[[jp.Prop], float]
    set: Callable[[jp.Prop, float], None]
    has: Callable[[jp.Prop], bool]
    run: Callable[[], object]
    run_ic: Callable[[], object]


def set_throttles(model: Model, spec: AircraftSpec, value: float) -> None:
    """Every engine's pilot/trim throttle (``fcs/throttle-cmd-norm[i]``)."""
    for i in range(spec.propulsion.count):
        model.set(jp.throttle_cmd(i), value)


def start_engines(model: Model, spec: AircraftSpec, dt_s: float) -> None:
    """Start every engine as ``spec.propulsion.start`` declares, with the airframe frozen; raise
    RuntimeError (one line: the engine, what it reached, what to try) when one is not running."""
    start = spec.propulsion.start
    _frozen_run(model, spec, start.airspeed_mps, start.duration_s, dt_s,
                lambda: set_throttles(model, spec, start.throttle))
    if frozen_diverged(model.get(jp.UDOT), model.get(jp.WDOT)):  # started again at rest, where it does not
        _frozen_run(model, spec, 0.0, start.duration_s, dt_s, lambda: set_throttles(model, spec, start.throttle))
    check_started(model, spec)


# A frozen airframe's accelerations beyond this [ft/s^2] (1000 g) have diverged: the paraglider's
# grow 30-fold a second at any relative wind (its aerodynamics read the angle of attack's rate,
# which the frozen airframe computes from the acceleration itself), and JSBSim carries them into
# the flight, which they blow up at its first step; at rest that rate is zero.
FROZEN_DIVERGED_FPS2 = 32174.0


def frozen_diverged(udot_fps2: float, wdot_fps2: float) -> bool:
    """Whether the body accelerations at the end of a frozen start have diverged."""
    return not all(math.isfinite(a) and abs(a) <= FROZEN_DIVERGED_FPS2 for a in (udot_fps2, wdot_fps2))


def _frozen_run(model: Model, spec: AircraftSpec, airspeed_mps: float, duration_s: float, dt_s: float,
                levers: Callable[[], None]) -> None:
    """Start every engine, then run ``duration_s`` with the airframe frozen at ``airspeed_mps`` of
    relative wind, the declared levers and then ``levers()`` set."""
    gear_up = spec.propulsion.levers.gear_up
    if gear_up:  # before the initial conditions, which carry a kinematic gear's position over
        model.set(jp.GEAR_CMD, 0.0)
        model.set(jp.GEAR_POS, 0.0)
    model.set(jp.IC_ALT_SL, START_ALT_FT)
    model.set(jp.IC_VT, airspeed_mps * jp.FT_PER_M)
    model.run_ic()
    if spec.propulsion.start.method == "set_running":
        model.set(jp.SET_RUNNING, -1.0)  # every engine: a piston's magnetos and mixture, a turbine's spool
    saved = [model.get(p) for p in jp.INTEGRATORS]
    for p in jp.INTEGRATORS:
        model.set(p, 0.0)
    steps = int(round(duration_s / dt_s))
    if spec.propulsion.start.method == "set_running" and not all_running(model, spec):
        crank(model, spec, steps)
    set_levers(model, spec)
    levers()
    for _ in range(steps):
        model.run()
    for p, v in zip(jp.INTEGRATORS, saved, strict=False):
        model.set(p, v)


def all_running(model: Model, spec: AircraftSpec) -> bool:
    """Every engine's JSBSim running flag set."""
    return all(model.get(jp.engine_running(i)) >= 0.5 for i in range(spec.propulsion.count))


def crank(model: Model, spec: AircraftSpec, steps: int) -> None:
    """The pilot's start for the engines ``propulsion/set-running`` left stopped (JSBSim's
    InitRunning leaves a piston dead whose rpm its steady-state search pulls under 80 % of idle,
    a governed propeller's at its minimum rpm for one, and a piston runs again only from a
    starter or a windmill above that rpm): mixture rich, each governor at its maximum rpm, the
    throttle at the start's, magnetos both, a turbine's fuel cutoff open and the starter on for up
    to ``steps`` frames, until every engine runs; then the starter off (magnetos and fuel on)."""
    for i in range(spec.propulsion.count):
        if model.has(jp.mixture_cmd(i)):
            model.set(jp.mixture_cmd(i), 1.0)
        if model.has(jp.advance_cmd(i)):
            model.set(jp.advance_cmd(i), 1.0)
    set_throttles(model, spec, spec.propulsion.start.throttle)
    starter, magnetos, cutoff = jp.START_SWITCHES
    for prop, value in ((magnetos, 3.0), (cutoff, 0.0), (starter, 1.0)):
        if model.has(prop):
            model.set(prop, value)
    for _ in range(steps):
        model.run()
        if all_running(model, spec):
            break
    if model.has(starter):
        model.set(starter, 0.0)


def set_levers(model: Model, spec: AircraftSpec) -> None:
    """The declared mixture and propeller blade on every engine that has them (``propulsion.levers``)."""
    levers = spec.propulsion.levers
    for i in range(spec.propulsion.count):
        if levers.mixture is not None and model.has(jp.mixture_cmd(i)):
            model.set(jp.mixture_cmd(i), levers.mixture)
        if levers.propeller_blade_deg is not None and model.has(jp.blade_angle(i)):
            model.set(jp.constant_speed_mode(i), 0.0)
            model.set(jp.blade_angle(i), levers.propeller_blade_deg)


def governed_blade_deg(model: Model, spec: AircraftSpec, airspeed_mps: float, dt_s: float,
                       duration_s: float = 5.0) -> tuple[float, ...]:
    """The blade angle of each engine's propeller (nan: none) after its own governor has held the
    propeller's maximum rpm (``fcs/advance-cmd-norm`` 1) for ``duration_s`` at full throttle with
    the airframe frozen at ``airspeed_mps`` of relative wind: the pitch a constant-speed propeller
    takes for the engine's full power there (``propulsion.levers.propeller_blade_deg``)."""
    n = spec.propulsion.count

    def full_power() -> None:
        for i in range(n):
            if model.has(jp.constant_speed_mode(i)):
                model.set(jp.constant_speed_mode(i), 1.0)
            if model.has(jp.advance_cmd(i)):
                model.set(jp.advance_cmd(i), 1.0)
        set_throttles(model, spec, 1.0)

    _frozen_run(model, spec, airspeed_mps, duration_s, dt_s, full_power)
    return tuple(model.get(jp.blade_angle(i)) if model.has(jp.blade_angle(i)) else math.nan for i in range(n))


def full_power_hp(model: Model, spec: AircraftSpec, airspeed_mps: float, dt_s: float,
                  duration_s: float) -> tuple[float, ...]:
    """The shaft power [hp] of each engine (nan: none read) after :func:`governed_blade_deg`'s
    run: its governor at maximum rpm, full throttle, the airframe frozen at ``airspeed_mps``."""
    governed_blade_deg(model, spec, airspeed_mps, dt_s, duration_s)
    return tuple(model.get(jp.engine_power(i)) if model.has(jp.engine_power(i)) else math.nan
                 for i in range(spec.propulsion.count))


def hold_trimmed_n1(model: Model, spec: AircraftSpec) -> None:
    """Each turboprop's N1 kept as JSBSim's trim left it. FGTurboProp sets its N1 to idle on its
    first frame with time running after a trim (the L410's M601s at 78 m/s: 84.5 % -> 60.2 %, 222
    -> 24 hp, spooling back over 3 s while the trimmed aircraft loses 1 m/s): that frame is run here
    with the airframe frozen, and each N1 set back after it. Nothing runs without a turboprop."""
    turboprops = [i for i, kind in enumerate(spec.propulsion.engines)
                  if kind == "turboprop" and model.has(jp.engine_n1(i))]
    if not turboprops:
        return
    trimmed = [model.get(jp.engine_n1(i)) for i in turboprops]
    saved = [model.get(p) for p in jp.INTEGRATORS]
    for p in jp.INTEGRATORS:
        model.set(p, 0.0)
    model.run()
    for p, v in zip(jp.INTEGRATORS, saved, strict=True):
        model.set(p, v)
    for i, n1 in zip(turboprops, trimmed, strict=True):
        model.set(jp.engine_n1(i), n1)


RPM_DIVERGED = 20000.0  # no stock propeller turns this fast: an rpm beyond it is a diverged integration
N1_RUNNING = 10.0  # % N1: below it a turbine is windmilling, not running (idle is 50-70 %)
# Of the rpm the engine start left: a propeller a failed trim leaves slower than this is stopped or
# windmilling, though its engine's flag says running (pc7's PT6A: 1902 rpm started, 0 after the trim).
RPM_STARTED_FRACTION = 0.1


def propeller_rpms(model: Model, spec: AircraftSpec) -> tuple[float, ...]:
    """Each engine's propeller rpm (nan: no propeller)."""
    return tuple(model.get(jp.propeller_rpm(i)) if model.has(jp.propeller_rpm(i)) else math.nan
                 for i in range(spec.propulsion.count))


def stopped_engines(model: Model, spec: AircraftSpec, started_rpm: tuple[float, ...]) -> tuple[int, ...]:
    """The engines a failed trim left stopped: a piston or turbine whose running flag is off, a
    turbine or turboprop under :data:`N1_RUNNING` % N1, or any propeller's rpm beyond a finite
    rate or under :data:`RPM_STARTED_FRACTION` of ``started_rpm``, the start's (JSBSim's
    steady-state search, in 0.5 s steps, stopped, diverged or windmilled them)."""
    out = []
    for i, kind in enumerate(spec.propulsion.engines):
        rpm = model.get(jp.propeller_rpm(i)) if model.has(jp.propeller_rpm(i)) else 0.0
        stopped = not (math.isfinite(rpm) and rpm < RPM_DIVERGED)
        stopped = stopped or rpm < RPM_STARTED_FRACTION * started_rpm[i]  # nan: no propeller, False
        if kind != "electric":
            stopped = stopped or model.get(jp.engine_running(i)) < 0.5
        if kind in ("turbine", "turboprop") and model.has(jp.engine_n1(i)):
            stopped = stopped or model.get(jp.engine_n1(i)) < N1_RUNNING
        if stopped:
            out.append(i)
    return tuple(out)


def stopped_how(model: Model, engine: int) -> str:
    """``"running, N1 68.1 %, propeller at 0 rpm"``: what :func:`stopped_engines` saw of ``engine``."""
    rpm = model.get(jp.propeller_rpm(engine)) if model.has(jp.propeller_rpm(engine)) else math.nan
    running = model.get(jp.engine_running(engine)) >= 0.5
    n1 = f", N1 {model.get(jp.engine_n1(engine)):.1f} %" if model.has(jp.engine_n1(engine)) else ""
    return f"{'running' if running else 'not running'}{n1}, propeller at {rpm:.0f} rpm"


def check_started(model: Model, spec: AircraftSpec) -> None:
    """Each engine running (``set_running``) and each propeller above the start's rpm floor."""
    start, engines = spec.propulsion.start, spec.propulsion.engines
    floor = start.rpm_floor
    how = f"{start.method} at throttle {start.throttle:g} for {start.duration_s:g} s"
    where = f"aircraft {spec.name!r}: propulsion.start of aircraft/{spec.name}/aircraft.yaml"
    for i, kind in enumerate(engines):
        if start.method == "set_running" and model.get(jp.engine_running(i)) < 0.5:
            raise RuntimeError(f"engine {i} ({kind}) start failed: not running after {how} ({where}); "
                               "check its engine file and its fuel tanks")
        if floor is None:
            continue
        if not model.has(jp.propeller_rpm(i)):
            raise RuntimeError(f"engine {i} ({kind}) has no propeller whose rpm min_rpm {floor:g} could check "
                               f"({where}); set min_rpm: null")
        rpm = model.get(jp.propeller_rpm(i))
        if not (math.isfinite(rpm) and rpm > floor):
            advice = ("try method: set_running (a piston or turbine engine), a higher throttle or a longer duration_s"
                      if start.method == "spin_up" else "try a higher throttle, a longer duration_s or a lower min_rpm")
            raise RuntimeError(f"propeller spin-up failed: engine {i} ({kind}) at {rpm:.0f} rpm after {how}, "
                               f"below min_rpm {floor:g} ({where}); {advice}")


def model_engines(model_xml: Path, root: Path) -> tuple[str, ...]:
    """The kind of each engine of the JSBSim model ``model_xml`` (its ``<propulsion>``'s
    ``<engine file=...>`` elements, in order; a ``<propulsion file=...>`` followed), each
    looked up where JSBSim looks: ``Engines/`` beside the model, then ``<root>/engine/``.
    Raises ValueError naming the file it cannot find or read."""
    model_xml = Path(model_xml)
    prop = ET.parse(model_xml).getroot().find("propulsion")
    if prop is not None and prop.get("file"):
        prop = ET.parse(model_xml.parent / _xml_name(prop.get("file", ""))).getroot()
    kinds = []
    for engine in ([] if prop is None else prop.findall("engine")):
        name = _xml_name(engine.get("file", ""))
        for place in (model_xml.parent / "Engines" / name, Path(root) / "engine" / name):
            if place.is_file():
                try:
                    tag = ET.parse(place).getroot().tag
                except ET.ParseError as err:
                    raise ValueError(f"engine file {place.name}: not XML ({err})") from None
                kinds.append(KINDS.get(tag, tag))
                break
        else:
            raise ValueError(f"{model_xml.name}: engine file {name!r} is in neither Engines/ nor {root}/engine/")
    return tuple(kinds)


def _xml_name(name: str) -> str:
    return name if name.endswith(".xml") else f"{name}.xml"
