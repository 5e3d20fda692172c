"""A JSBSim model's flight controls as a graph of properties, read from its XML (no JSBSim):
which files it includes, which property each component reads and writes, and which outputs a
command reaches. :mod:`harness.airframes.contract` checks with it that the autopilot's commands
reach the surfaces and every engine's throttle; :mod:`harness.airframes.adopt` finds the
surfaces of a model it adopts with it.

File look-up follows JSBSim's own order: a ``<system>``, ``<autopilot>`` or ``<flight_control>``
``file`` is looked for in the aircraft's folder, its ``Systems/``, then the package's
``systems/``; an ``<engine>`` or ``<thruster>`` file in the folder, its ``Engines/``, then the
package's ``engine/``. A name without ``.xml`` gets it.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

FCS_SECTIONS = ("system", "autopilot", "flight_control")
# Elements of a component that are not properties it reads or writes (its settings).
_NOT_READ = {"output", "clipto", "range", "domain", "c1", "c2", "c3", "c4", "c5", "c6", "width",
             "gain", "kp", "ki", "kd", "bias", "rate_limit", "delay", "description", "documentation"}
# a leading "/" kept: an absolute name is FlightGear's tree root, a relative one JSBSim's /fdm/jsbsim
_PROPERTY_RE = re.compile(r"-?(/?[A-Za-z_][\w\-]*(?:/[\w\-]+(?:\[\d+\])?)+(?:\[\d+\])?)")


def canonical(prop: str) -> str:
    """A property name without its sign and with ``[0]`` dropped (``a/b[0]`` is ``a/b``)."""
    name = prop.strip().lstrip("-").strip()
    return name[:-3] if name.endswith("[0]") else name


def component_property(name: str) -> str:
    """The property a component named ``name`` writes: the name itself if it is a path, else
    ``fcs/`` + the name lower-cased with spaces as dashes (JSBSim's mkPropertyName)."""
    name = name.strip()
    if "/" in name:
        return canonical(name)
    return "fcs/" + re.sub(r"\s+", "-", name.lower())


def xml_name(file: str) -> str:
    return file if file.endswith(".xml") else file + ".xml"


def find_file(file: str, folder: Path, kind: str, package_root: Path | None = None) -> Path | None:
    """Where JSBSim finds the ``file`` of a ``kind`` element ("system" or "engine") of the
    model in ``folder``: the folder, then ``Systems/`` or ``Engines/``, then the package's."""
    sub, shared = ("Engines", "engine") if kind == "engine" else ("Systems", "systems")
    candidates = [folder / xml_name(file), folder / sub / xml_name(file)]
    if package_root is not None:
        candidates.append(package_root / shared / xml_name(file))
    return next((c for c in candidates if c.is_file()), None)


@dataclass
class Component:
    """One FCS component: where it is, the properties it reads and those it writes."""

    where: str
    reads: set[str] = field(default_factory=set)
    writes: set[str] = field(default_factory=set)
    element: ET.Element | None = None


def _reads(el: ET.Element) -> Iterator[str]:
    for child in el.iter():
        if child is el or child.tag in _NOT_READ:
            continue
        if child.tag in ("input", "property", "independentVar"):
            text = (child.text or "").strip()
            if text:
                yield canonical(text)
        elif child.tag == "test":  # "prop GE value" conditions
            for m in _PROPERTY_RE.finditer(child.text or ""):
                yield canonical(m.group(1))
        for key in ("value", "default"):  # a switch's <default value="prop"/> or <test value=...>
            value = child.get(key)
            if value and "/" in value:
                yield canonical(value)


def components(section: ET.Element, where: str) -> Iterator[Component]:
    """The components of one ``<system>``/``<autopilot>``/``<flight_control>`` element."""
    for channel in section.iter("channel"):
        for el in channel:
            if not isinstance(el.tag, str):
                continue
            comp = Component(where=where, element=el)
            name = el.get("name")
            if name:
                comp.writes.add(component_property(name))
            comp.writes |= {canonical(o.text or "") for o in el.findall("output") if (o.text or "").strip()}
            comp.reads = set(_reads(el))
            yield comp


@dataclass
class Model:
    """A parsed model: its root, its folder, the FCS sections (with the file each came from) and
    the engine count."""

    path: Path
    root: ET.Element
    sections: list[tuple[str, ET.Element]]
    missing: list[str]
    engines: list[ET.Element]

    @property
    def folder(self) -> Path:
        return self.path.parent

    def components(self) -> list[Component]:
        return [c for where, s in self.sections for c in components(s, where)]


def load_model(path: Path, package_root: Path | None = None) -> Model:
    """Parse the model at ``path`` and every FCS file it includes, in document order (the order
    JSBSim runs them). Raises ``ET.ParseError`` / ``OSError`` for the model file itself; an
    included file that is missing or broken is listed in ``missing``."""
    root = ET.parse(path).getroot()
    sections: list[tuple[str, ET.Element]] = []
    missing: list[str] = []
    for el in root:
        if el.tag not in FCS_SECTIONS:
            continue
        file = el.get("file")
        if not file:
            sections.append((f"<{el.tag}> of {path.name}", el))
            continue
        found = find_file(file, path.parent, "system", package_root)
        if found is None:
            missing.append(f'<{el.tag} file="{file}"/>: no such file')
            continue
        try:
            sections.append((found.relative_to(path.parent).as_posix()
                             if found.is_relative_to(path.parent) else found.name, ET.parse(found).getroot()))
        except ET.ParseError as err:
            missing.append(f'<{el.tag} file="{file}"/>: not XML ({err})')
    propulsion = root.find("propulsion")
    engines = [] if propulsion is None else propulsion.findall("engine")
    return Model(path=path, root=root, sections=sections, missing=missing, engines=engines)


def all_reads(model: Model) -> set[str]:
    """Every property name the model's file and its FCS files hold anywhere (a component's input
    or gain, a function, a table, a test, a switch's value), as :func:`canonical` names; what
    JSBSim itself defines is among them (:func:`harness.backends.jsbsim.absent_properties` sorts)."""
    names: set[str] = set()
    for el in (model.root, *(s for _, s in model.sections)):
        names |= set(_reads(el))
        for child in el.iter():
            text = (child.text or "").strip()
            if _PROPERTY_RE.fullmatch(text):
                names.add(canonical(text))
    return names


def readers(comps: Iterable[Component], prop: str) -> list[Component]:
    prop = canonical(prop)
    return [c for c in comps if prop in c.reads]


def writers(comps: Iterable[Component], prop: str) -> list[Component]:
    prop = canonical(prop)
    return [c for c in comps if prop in c.writes]


# the components whose output is their input times a <gain> (1 by default) within their <clipto>
# at steady state; through any other (a function, a switch, a table) a bound is not read
_PASSING = {"summer", "pure_gain", "actuator", "lag_filter", "deadband"}


def command_bound(comps: Iterable[Component], prop: str, command: str) -> tuple[float, str]:
    """The largest ``|prop|`` while ``|command| <= 1`` along the one chain of components between
    them (summers, pure gains, actuators, lag filters: each ``<gain>`` scales the bound, each
    ``<clipto>`` caps it at its larger end), and the clip that sets it ("" where none does). A
    chain that forks, or that reaches ``prop`` from no writer, gives no bound (``inf``): the
    other inputs of a summer (a trim) are taken at 0."""
    comps = list(comps)
    command, todo = canonical(command), canonical(prop)
    upstream = reached(comps, command) | {command}
    chain: list[Component] = []
    while todo != command:
        ws = [c for c in writers(comps, todo) if c.element is not None and c.element.tag in _PASSING]
        ins = [r for r in ws[0].reads if r in upstream] if len(ws) == 1 else []
        if len(ins) != 1 or any(c is ws[0] for c in chain):
            return math.inf, ""
        chain.append(ws[0])
        todo = ins[0]
    bound, why = 1.0, ""
    for c in reversed(chain):  # from the command on
        el = c.element
        assert el is not None
        try:
            bound *= abs(float(el.findtext("gain", "1")))
            clip = el.find("clipto")
            cap = math.inf if clip is None else max(abs(float(clip.findtext("min", "inf"))),
                                                     abs(float(clip.findtext("max", "inf"))))
        except ValueError:  # a gain or clip given by a property: not read
            return math.inf, ""
        if cap < bound:
            bound, why = cap, f"the <clipto> of {el.get('name', el.tag)!r} at +-{cap:g} ({c.where})"
    return bound, why


def reached(comps: Iterable[Component], start: str) -> set[str]:
    """Every property written, directly or through other components, from ``start``."""
    comps = list(comps)
    seen: set[str] = set()
    todo = [canonical(start)]
    while todo:
        prop = todo.pop()
        for c in comps:
            if prop in c.reads:
                for w in c.writes - seen:
                    seen.add(w)
                    todo.append(w)
    return seen
