"""The ``aapf/*`` contract between the harness, an aircraft's autopilot and its FCS, written once,
and :func:`contract_problems`, which lists every missing item of it for an aircraft folder at
once (docs/aircraft_design.md, "The contract, checked"). Reads the XML with :mod:`xml.etree` (no JSBSim).

Both directions:

- the harness writes the engaged switch, the three setpoints and the four limits (and the
  declared tunables): the autopilot file must declare each (a ``<property>``) or compute it;
  the declaration's ``autopilot.settings`` (written before the trim) must be declared;
- the harness reads the autopilot's commands after its limits: the file must compute them;
- the autopilot produces the normalised surface and throttle commands (``aapf/*-cmd-norm``; the
  rudder's only where the declaration has a rudder): the file must compute them, and the
  model's flight controls (its ``<flight_control>`` and the ``<system>`` files it includes,
  :mod:`harness.airframes.fcs_graph`) must consume each (an ``<input>`` or a function's
  ``<property>``) and carry it to its surface's position, the throttle's to every engine's
  ``fcs/throttle-pos-norm[i]`` (directly or through other components, e.g. the wiring of an
  adopted model, :mod:`harness.airframes.wiring`; a flying wing may consume the generic
  autopilot's two elevon commands instead of the aileron and elevator ones);
- the model includes the autopilot file (``<system file=...>``) and computes the surface
  positions its declaration names.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from harness.airframes import fcs_graph
from harness.backends import properties as P
from harness.core.aircraft import DECLARATION, AircraftError, load_aircraft

HARNESS_WRITES = (P.AP_ENGAGE, P.AP_HEADING_SETPOINT, P.AP_PITCH_SETPOINT, P.AP_AIRSPEED_SETPOINT,
                  P.AP_ROLL_LIMIT, P.AP_PITCH_LIMIT, P.AP_AIRSPEED_MIN, P.AP_AIRSPEED_MAX)
HARNESS_READS = (P.AP_ROLL_CMD, P.AP_PITCH_CMD, P.AP_AIRSPEED_CMD, P.AP_HEADING_ERROR)
COMMANDS = (P.AP_AILERON_CMD, P.AP_ELEVATOR_CMD, P.AP_THROTTLE_CMD)
(RUDDER_COMMAND,) = P.RUDDER_ONLY


def _names(root: ET.Element, section: str | None = None) -> tuple[set[str], set[str], set[str]]:
    """(declared, computed, consumed) property names: top-level ``<property>`` elements,
    components' ``name`` and ``<output>``, and ``<input>`` texts (sign dropped)."""
    scope = root if section is None else root.find(section)
    if scope is None:
        return set(), set(), set()
    declared = {(e.text or "").strip() for e in scope.findall("property")}
    computed: set[str] = set()
    consumed: set[str] = set()
    for e in scope.iter():
        name = e.get("name")
        if name and e.tag not in ("property", "channel", "system", "flight_control", "function"):
            computed.add(name.strip())
        if e.tag == "output":
            computed.add((e.text or "").strip())
        if e.tag == "input":
            consumed.add((e.text or "").strip().lstrip("-").strip())
    return declared, computed, consumed


def _parse(path: Path, what: str, problems: list[str]) -> ET.Element | None:
    if not path.is_file():
        problems.append(f"{what}: no file {path.name}")
        return None
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as err:
        problems.append(f"{what}: {path.name} is not XML ({err})")
        return None


def contract_problems(folder: Path) -> list[str]:
    """Every missing item of the contract for the aircraft in ``folder`` (``aircraft/NAME``),
    one line each (empty: the contract holds)."""
    folder = Path(folder)
    name = folder.name
    try:
        spec = load_aircraft(name, folder.parent.parent)
    except AircraftError as err:
        return [f"{DECLARATION}: {err}"]
    problems: list[str] = []
    model = _parse(folder / f"{name}.xml", "model", problems)
    autopilot = _parse(folder / spec.autopilot.file, "autopilot", problems)
    commands = COMMANDS + ((RUDDER_COMMAND,) if spec.surfaces.rudder_pos else ())
    if autopilot is not None:
        declared, computed, _ = _names(autopilot)
        for prop in HARNESS_WRITES:
            if prop.name not in declared | computed:
                problems.append(f"autopilot {spec.autopilot.file}: does not declare {prop.name} "
                                "(the harness writes it)")
        for tunable in spec.autopilot.tunable:
            if tunable not in declared | computed:
                problems.append(f"autopilot {spec.autopilot.file}: does not declare {tunable} "
                                f"(a tunable of {DECLARATION})")
        for setting in spec.autopilot.settings:
            if setting not in declared:
                problems.append(f"autopilot {spec.autopilot.file}: does not declare {setting} "
                                f"(autopilot.settings of {DECLARATION})")
        for prop in HARNESS_READS + commands:
            if prop.name not in computed:
                problems.append(f"autopilot {spec.autopilot.file}: does not compute {prop.name}")
    if model is not None:
        stem = Path(spec.autopilot.file).stem
        if not any(Path(s.get("file", "")).stem == stem for s in model.iter("system")):
            problems.append(f"model {name}.xml: no <system file=\"{stem}\"/> (the autopilot is not included)")
        problems += _fcs_problems(folder / f"{name}.xml", spec, commands)
    return problems


def _fcs_problems(model_path: Path, spec, commands: tuple[P.Prop, ...]) -> list[str]:
    """The model side: each command consumed by the flight controls and reaching its surface or
    every engine's throttle; the declared surfaces computed there."""
    name = model_path.stem
    try:
        model = fcs_graph.load_model(model_path)
    except (ET.ParseError, OSError):  # reported by the caller's parse
        return []
    problems = [f"model {name}.xml: {m}" for m in model.missing]
    autopilot = Path(spec.autopilot.file).as_posix()
    comps = [c for c in model.components() if c.where != autopilot]
    surfaces = {"aileron_pos": spec.surfaces.aileron_pos, "elevator_pos": spec.surfaces.elevator_pos,
                "rudder_pos": spec.surfaces.rudder_pos}
    targets = {P.AP_AILERON_CMD.name: [spec.surfaces.aileron_pos], P.AP_ELEVATOR_CMD.name: [spec.surfaces.elevator_pos],
               RUDDER_COMMAND.name: [spec.surfaces.rudder_pos or ""],
               P.AP_THROTTLE_CMD.name: [f"{P.THROTTLE_POS.name}[{i}]" for i in range(max(1, len(model.engines)))]}
    # a flying wing whose FCS does not mix may consume the generic autopilot's two elevon
    # commands in place of the aileron and elevator ones
    mixed = all(fcs_graph.readers(comps, p.name) for p in P.GENERIC_ELEVONS)
    for prop in commands:
        if mixed and prop in (P.AP_AILERON_CMD, P.AP_ELEVATOR_CMD):
            continue
        if not fcs_graph.readers(comps, prop.name):
            problems.append(f"model {name}.xml: its flight control system does not consume {prop.name} "
                            "(an <input> of a component of <flight_control> or an included <system>)")
            continue
        out = fcs_graph.reached(comps, prop.name)
        lost = [t for t in targets[prop.name] if fcs_graph.canonical(t) not in out]
        if lost:
            problems.append(f"model {name}.xml: {prop.name} is consumed but does not reach {', '.join(lost)}")
    computed = set().union(*(c.writes for c in comps)) if comps else set()
    for key, prop_name in surfaces.items():
        if prop_name and fcs_graph.canonical(prop_name) not in computed:
            problems.append(f"model {name}.xml: its flight control system does not compute {prop_name} "
                            f"(surfaces.{key} of {DECLARATION})")
    return problems
