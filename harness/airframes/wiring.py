"""Wiring the generic autopilot into an adopted model's flight controls, with no file edited by
hand (``aapf-aircraft new``, docs/aircraft.md "Adopting a JSBSim model").

The design: a generated system file ``Systems/aapf_wiring.xml``, included after the autopilot
and before the model's own flight controls, sums each pilot command the model reads and the
autopilot's increment on it (``aapf/wiring/aileron-cmd-norm = fcs/aileron-cmd-norm +
aapf/aileron-cmd-norm``, clipped to the command's range; the throttle once per engine), and every
read of that pilot command in the model's files is redirected to the sum. Whatever the model's
FCS does with its pilot commands (a summer, a gain, a table, elevon mixing, a switch) it then
does with pilot + autopilot, so the aapf/* commands reach the surfaces through the model's own
servos and limits, and JSBSim's trim, which writes the pilot commands, still trims the model.
An engine whose throttle position no component writes (JSBSim copies the command to it) gets
it from the wiring's sum. A model whose FCS reads FlightGear's throttle lever
(``/controls/engines/engine[i]/throttle``, which FlightGear copies from the JSBSim command and
bare JSBSim never sets) has those reads redirected to the same sum: its lever is the command; its
reads of FlightGear's copies of the engine's state (``/engines/engine[i]/mp-inhg``) read JSBSim's.
A model that reads no pitch trim (``fcs/pitch-trim-cmd-norm``, which JSBSim's trim moves to zero
qdot) gets it summed into its elevator command, or its trim could not move the elevator.

A surface whose actuator has a hysteresis band (``<hysteresis_width>``, c172x's elevator: 0.05
rad) gets the band's inverse on its sum: the sum plus half the band in the direction the sum
last moved (:func:`band_of`, through the two sides of the model's scale from command to rad), so the
surface follows the command as a linear actuator would and
the autopilot's hold settles instead of hunting inside the band. The direction is the sign of
the sum less a copy of it through a play a tenth of the band wide (a JSBSim ``<actuator>`` of
that hysteresis, reset by the trim as the model's own is), ramped across that tenth so the
inverse stays continuous.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from harness.airframes.fcs_graph import Component, canonical, components, readers, writers
from harness.airframes.generic_autopilot import STEM
from harness.backends import properties as P

WIRING_FILE = "aapf_wiring"
AUTOPILOT_FILE = STEM
# tags whose text is a property the component writes, not reads
_TAG_RE = re.compile(r"(<!--.*?-->|<[^>]*>)", re.DOTALL)


@dataclass(frozen=True)
class Wire:
    """One sum of the wiring: the pilot command, the autopilot's, the sum and its range; the
    throttle position it writes where no component of the model does."""

    pilot: str
    autopilot: str
    summed: str
    low: float
    high: float
    writes: str | None = None
    trim: str | None = None  # JSBSim's pitch trim, summed in where no component of the model reads it
    schedule: str | None = None  # the throttle position the model's lever schedule now writes
    band: Band | None = None  # the hysteresis band of the surface it drives (none: a plain sum)


def throttle(index: int, name: str) -> str:
    return f"{name}[{index}]"


def plan(comps: list[Component], n_engines: int) -> tuple[list[Wire], list[str]]:
    """The sums to make for a model whose components are ``comps`` with ``n_engines`` engines,
    and what is missing to wire it (empty: it can be wired). The aileron and elevator commands
    must be read by the model; the rudder is wired where the model reads it."""
    wires: list[Wire] = []
    missing: list[str] = []
    axes = ((P.AILERON_CMD, P.AP_AILERON_CMD, True), (P.ELEVATOR_CMD, P.AP_ELEVATOR_CMD, True),
            (P.RUDDER_CMD, P.RUDDER_ONLY[0], False))
    untrimmed = not readers(comps, P.PITCH_TRIM_CMD.name)  # JSBSim's trim moves it for qdot
    for pilot, ap, required in axes:
        if readers(comps, pilot.name):
            trim = P.PITCH_TRIM_CMD.name if pilot == P.ELEVATOR_CMD and untrimmed else None
            wires.append(Wire(pilot.name, ap.name, P.wired_name(pilot.name), -1.0, 1.0, trim=trim,
                              band=band_of(comps, pilot.name)))
        elif required:
            missing.append(f"no component of its flight controls reads {pilot.name}")
    if n_engines < 1:
        missing.append("no <engine> in its <propulsion>")
    for i in range(n_engines):
        pos = canonical(throttle(i, P.THROTTLE_POS.name))
        cmd = throttle(i, P.THROTTLE_CMD.name)
        scheduled = lever_schedule(comps, i)
        written = bool(writers(comps, pos)) or scheduled
        wires.append(Wire(canonical(cmd), P.AP_THROTTLE_CMD.name, P.wired_name(P.THROTTLE_CMD.name, i),
                          0.0, 1.0, None if written else throttle(i, P.THROTTLE_POS.name),
                          schedule=throttle(i, P.THROTTLE_POS.name) if scheduled else None))
    return wires, missing


def lever_schedule(comps: list[Component], engine: int) -> bool:
    """Whether the model computes JSBSim's throttle command of ``engine`` from FlightGear's lever
    (every component writing it reads the lever: the fokker50's engine control multiplies it).
    Such a component is the engine's throttle schedule: adopted, it reads the throttle sum and
    writes the throttle position, or JSBSim's trim, which writes the command, would be
    overwritten every frame and the sum would feed back into itself."""
    cmd = canonical(throttle(engine, P.THROTTLE_CMD.name))
    forms = {canonical(f) for f in spellings(P.flightgear_throttle(engine).name)}
    found = writers(comps, cmd)
    return bool(found) and all(c.reads & forms for c in found)


def spellings(name: str) -> tuple[str, ...]:
    """The ways a model may spell property ``name``: with and without the root's ``/``, and an
    index ``[0]`` with and without it."""
    forms = [name, name.replace("[0]", "")]
    return tuple(dict.fromkeys(f for form in forms for f in (form, form.lstrip("/"))))


def flightgear_renames(comps: list[Component], wires: list[Wire], n_engines: int) -> dict[str, str]:
    """What the model reads of FlightGear's property tree, by each spelling, -> the JSBSim property
    it stands for: each engine's throttle lever -> the wiring's throttle sum, its other levers
    and FlightGear's copies of its state -> JSBSim's own (``properties.flightgear_engine_copies``).
    Only where the model reads it and no component of the model writes it."""
    sums = {canonical(w.pilot): w.summed for w in wires}
    table: dict[str, str] = {}
    for i in range(n_engines):
        table[P.flightgear_throttle(i).name] = sums[canonical(throttle(i, P.THROTTLE_CMD.name))]
        table.update(P.flightgear_engine_copies(i))
    out: dict[str, str] = {}
    for fg, js in table.items():
        forms = spellings(fg)
        if any(readers(comps, f) for f in forms) and not any(writers(comps, f) for f in forms):
            out.update({f: js for f in forms})
    return out


PLAY_FRACTION = 0.1  # the direction detector's play, a fraction of the band


@dataclass(frozen=True)
class Band:
    """A surface actuator's hysteresis band [rad] and the deflection per unit command [rad] of
    the ``aerosurface_scale`` before it, for a positive and a negative command."""

    width_rad: float
    rad_per_up: float
    rad_per_down: float


def band_of(comps: list[Component], command: str) -> Band | None:
    """The hysteresis band that ``command`` (normalised) meets on its way to the surfaces: the
    narrowest ``<hysteresis_width>`` of an ``<actuator>`` it reaches (a band compensated by more
    than it is would make one of its own), with the two sides of the ``aerosurface_scale``
    (default domain -1..1) before it; None where there is none, or no scale gives the band in
    command units."""
    props, todo, chain = {canonical(command)}, [canonical(command)], []
    while todo:
        prop = todo.pop()
        for c in comps:
            if prop in c.reads and c not in chain:
                chain.append(c)
                for w in c.writes - props:
                    props.add(w)
                    todo.append(w)
    widths, scales = [], []
    for c in chain:
        el = c.element
        if el is None:
            continue
        try:
            if el.tag == "actuator" and el.findtext("hysteresis_width"):
                widths.append(abs(float(el.findtext("hysteresis_width", "0"))))
            elif el.tag == "aerosurface_scale" and (rng := el.find("range")) is not None and el.find("domain") is None:
                gain = abs(float(el.findtext("gain", "1")))
                up, down = (gain * abs(float(rng.findtext(k, "0"))) for k in ("max", "min"))
                scales.append((up, down))
        except ValueError:
            continue
    widths = [w for w in widths if w > 0.0]
    scales = [(up, down) for up, down in scales if up > 0.0 and down > 0.0]
    if not widths or not scales:
        return None
    return Band(min(widths), *scales[0])


def _compensated(w: Wire) -> list[str]:
    """The band inverse of a sum (module docstring): the sum ``u``, its play, the direction
    ``d`` in -1..1, and the command the model reads, ``g^-1(g(u) + d width/2)`` with ``g`` the
    scale's two-sided deflection per unit command: the surface past the band is then ``g(u)``."""
    assert w.band is not None
    b = w.band
    raw, play, rad = f"{w.summed}-sum", f"{w.summed}-play", f"{w.summed}-rad"
    eps = PLAY_FRACTION * b.width_rad / max(b.rad_per_up, b.rad_per_down)

    def sided(x: str, up: str, down: str) -> str:
        return (f"<ifthen> <ge> <property> {x} </property> <value> 0 </value> </ge> "
                f"<product> <property> {x} </property> <value> {up} </value> </product> "
                f"<product> <property> {x} </property> <value> {down} </value> </product> </ifthen>")

    return [f'    <summer name="{raw}">',
            f"      <input> {w.pilot} </input>",
            f"      <input> {w.autopilot} </input>",
            *([f"      <input> {w.trim} </input>   <!-- JSBSim's pitch trim: the model reads none -->"]
              if w.trim else []),
            f"      <clipto> <min> {w.low:g} </min> <max> {w.high:g} </max> </clipto>",
            "    </summer>",
            f"    <!-- the surface's hysteresis band, {b.width_rad:g} rad: half of it added in the direction the "
            "command last moved -->",
            f'    <actuator name="{play}">',
            f"      <input> {raw} </input>",
            f"      <hysteresis_width> {eps:.6g} </hysteresis_width>",
            "    </actuator>",
            f'    <fcs_function name="{rad}">',
            f"      <function> <sum> {sided(raw, f'{b.rad_per_up:.6g}', f'{b.rad_per_down:.6g}')}",
            f"        <product> <value> {0.5 * b.width_rad:.6g} </value>",
            "          <min> <value> 1 </value> <max> <value> -1 </value>",
            f"            <quotient> <difference> <property> {raw} </property> <property> {play} </property> "
            f"</difference> <value> {0.5 * eps:.6g} </value> </quotient>",
            "          </max> </min> </product> </sum> </function>",
            "    </fcs_function>",
            f'    <fcs_function name="{w.summed}">',
            f"      <function> {sided(rad, f'{1.0 / b.rad_per_up:.9g}', f'{1.0 / b.rad_per_down:.9g}')} </function>",
            f"      <clipto> <min> {w.low:g} </min> <max> {w.high:g} </max> </clipto>",
            "    </fcs_function>"]


def wiring_xml(wires: list[Wire], model: str, source: str, defaults: tuple[str, ...] = ()) -> str:
    """The text of ``Systems/aapf_wiring.xml``; ``defaults``: properties the model reads that
    only FlightGear sets, declared there with FlightGear's value of an unset property, 0."""
    out = ['<?xml version="1.0"?>',
           "<!--",
           f"  Generated by `aapf-aircraft new` (harness/airframes/wiring.py) for {model}, adopted from",
           f"  {source}: do not edit; `aapf-aircraft new` writes it again. Each sum is a pilot command",
           "  plus the generic autopilot's increment on it; the model's files read the sum wherever",
           "  they read the pilot command (docs/aircraft.md, \"Adopting a JSBSim model\").",
           "-->",
           f'<system name="{WIRING_FILE}">']
    if defaults:
        out.append("  <!-- read by the model, set only by FlightGear: 0, as FlightGear reads an unset property -->")
        out += [f'  <property value="0"> {d} </property>' for d in defaults]
    out.append('  <channel name="pilot plus autopilot">')
    for w in wires:
        if w.band is not None and not w.writes:
            out += _compensated(w)
            continue
        out += [f'    <summer name="{w.summed}">',
                f"      <input> {w.pilot} </input>",
                f"      <input> {w.autopilot} </input>",
                *([f"      <input> {w.trim} </input>   <!-- JSBSim's pitch trim: the model reads none -->"]
                  if w.trim else []),
                f"      <clipto> <min> {w.low:g} </min> <max> {w.high:g} </max> </clipto>"]
        if w.writes:
            out.append(f"      <output> {w.writes} </output>")
        out.append("    </summer>")
    out += ["  </channel>", "</system>", ""]
    return "\n".join(out)


def _token(prop: str) -> re.Pattern[str]:
    """``prop`` as a whole property name (not a prefix of a longer one, not another index)."""
    names = [re.escape(prop)]
    if prop.endswith("[0]"):
        names.append(re.escape(prop[:-3]))
    elif "[" not in prop:
        names.append(re.escape(prop + "[0]"))
    # not inside a longer name; a leading "-" is a sign (JSBSim's negated input) unless it follows a name
    return re.compile(r"(?<![\w/\[])(?<![\w/]-)(?:" + "|".join(names) + r")(?![\w\-\[/])")


def _pass_throughs(text: str, wires: list[Wire]) -> dict[tuple[str, str], set[str]]:
    """The components of ``text`` that write a wired pilot command (a model's own autopilot that
    passes the pilot's through while disengaged: Short_S23's auto-boost switches), by (tag,
    name), with the pilot commands each writes: their reads of those stay the pilot's, or the
    autopilot's increment would be added to the pilot command again every frame."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError:
        return {}
    pilots = {canonical(w.pilot) for w in wires}
    found: dict[tuple[str, str], set[str]] = {}
    for section in [root] if root.tag in ("system", "autopilot", "flight_control") else root:
        for comp in components(section, ""):
            if comp.element is not None and comp.writes & pilots:
                found[(comp.element.tag, comp.element.get("name", ""))] = comp.writes & pilots
    return found


def redirect(text: str, wires: list[Wire], renames: dict[str, str] | None = None) -> tuple[str, int]:
    """``text`` (a model or system file) with every read of a wired pilot command replaced by
    its sum, every read of a name in ``renames`` (:func:`flightgear_renames`) by its JSBSim
    property, and the count of replacements. What the text writes (``<output>``, a component's
    ``name``), its comments, and the reads of a component that writes that pilot command itself
    are left as they are."""
    keep = _pass_throughs(text, wires)
    parts = _TAG_RE.split(text)
    count = 0
    in_output = False
    inside: list[tuple[str, set[str]]] = []  # the open pass-through component: its tag, its pilots

    def sub(s: str) -> str:
        nonlocal count
        skip = inside[-1][1] if inside else set()
        for w in wires:
            if canonical(w.pilot) not in skip:
                s, n = _token(w.pilot).subn(w.summed, s)
                count += n
        for name, to in (renames or {}).items():
            s, n = _token(name).subn(to, s)
            count += n
        return s

    for i, part in enumerate(parts):
        if i % 2:  # a tag or a comment
            if part.startswith("<!--"):
                continue
            opened = re.match(r'<([\w-]+)\b[^>]*?\bname="([^"]*)"', part)
            if opened and (opened.group(1), opened.group(2)) in keep and not part.endswith("/>"):
                inside.append((opened.group(1), keep[(opened.group(1), opened.group(2))]))
            elif inside and part.startswith(f"</{inside[-1][0]}"):
                inside.pop()
            if re.match(r"<output\b", part) and not part.endswith("/>"):
                in_output = True
            elif part.startswith("</output"):
                in_output = False
            elif re.match(r"<(default|test)\b", part):  # a switch's value="prop" is a read
                parts[i] = re.sub(r'value="([^"]*)"', lambda m: f'value="{sub(m.group(1))}"', part)
        elif not in_output:
            parts[i] = sub(part)
        else:  # a lever schedule's command becomes the throttle position it sets
            for w in wires:
                if w.schedule:
                    parts[i], n = _token(w.pilot).subn(w.schedule, parts[i])
                    count += n
    return "".join(parts), count


def include(text: str) -> str | None:
    """The model's text with the autopilot and the wiring included before its first
    ``<system>``, ``<autopilot>`` or ``<flight_control>`` (so they run first in each frame),
    or None if it has none."""
    parts = _TAG_RE.split(text)
    offset = 0
    for i, part in enumerate(parts):
        if i % 2 and re.match(r"<(system|autopilot|flight_control)\b", part):
            line_start = text.rfind("\n", 0, offset) + 1
            indent = re.match(r"[ \t]*", text[line_start:offset])
            pad = indent.group(0) if indent else " "
            note = "<!-- added by aapf-aircraft new:"
            added = (f'<system file="{AUTOPILOT_FILE}"/>  {note} the generic autopilot -->\n'
                     f'{pad}<system file="{WIRING_FILE}"/>  {note} pilot + autopilot sums -->\n{pad}')
            return text[:offset] + added + text[offset:]
        offset += len(part)
    return None


_DISABLED = "<!-- disabled by aapf-aircraft new (the harness writes its own outputs): {} -->"


def without_outputs(text: str) -> tuple[str, list[str]]:
    """The model's text with each of its own ``<output>`` directives (children of the root: a
    CSV file, a socket) replaced by a comment, and their opening tags. JSBSim would write them
    into the working directory on every run; the harness writes its own outputs. A component's
    ``<output>`` (a property it writes) lies deeper and stays."""
    parts = re.split(r"(<!--.*?-->|<!\[CDATA\[.*?\]\]>|<[^>]*>)", text, flags=re.DOTALL)
    depth, start, removed = 0, None, []
    out: list[str] = []
    for i, part in enumerate(parts):
        tag = i % 2 == 1 and not part.startswith(("<!--", "<![CDATA[", "<?", "<!"))
        if tag and part.startswith("</"):
            depth -= 1
            if start is None:
                out.append(part)
            elif depth == 1:
                out.append(_DISABLED.format(removed[-1]))
                start = None
            continue
        if tag and depth == 1 and start is None and re.match(r"<output\b", part):
            removed.append(" ".join(part.replace("--", "- -").split()))
            if part.endswith("/>"):
                out.append(_DISABLED.format(removed[-1]))
                continue
            start, depth = i, depth + 1
            continue
        if tag and not part.endswith("/>"):
            depth += 1
        if start is None:
            out.append(part)
    return "".join(out), removed
