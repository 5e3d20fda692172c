"""Why an adopted model finds no level trim, where the reason is its engines' power: what each
engine gives at full throttle (measured on the model) against the power its file rates, and
what in the file holds it there (``aapf-aircraft new``'s error where there is no envelope).

Read from the engine files as JSBSim reads them: a piston's ``<maxhp>`` is its power at its
``<maxmp>``, which it can reach only with a supercharger (``<numboostspeeds>``) where the
ambient pressure is lower (the B17's R-1820-97: 48 inHg rated, none declared); a turboprop's
``<ielumaxtorque>`` limits the torque at the propeller (the stock fokker50's PW125BX: 640 ft*lb, 158 hp
at its propeller's 1296 rpm, of 2500 hp).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from harness.airframes.fcs_graph import find_file, xml_name

AMBIENT_INHG = 29.92  # the sea-level standard pressure: no unboosted engine's manifold pressure is higher
FT_LBF_HP_RPM = 5252.0  # power [hp] = torque [ft*lbf] * rpm / 5252
SHORT_FRACTION = 0.5  # an engine that gives less than this of its rated power is named
MEASURED_AT_MPS = 50.0  # the relative wind of the measurement (as the governed blade's)
MEASURED_FOR_S = 30.0  # long enough for a turboprop's N1 to spool up
TO_HP = {"HP": 1.0, "KW": 1.341, "W": 0.001341, "WATTS": 0.001341}


@dataclass(frozen=True)
class Rating:
    """What one engine's file says of its power: the rated hp and what holds it below that."""

    file: str
    rated_hp: float
    limit: str = ""  # what in the file holds the engine below its rating ("" none found)


def tag_value(el: ET.Element, tag: str) -> tuple[float | None, str]:
    """``el``'s child ``tag`` as (its number, its ``unit`` attribute upper-cased); (None, "") where
    it is missing or not a number."""
    child = el.find(tag)
    if child is None:
        return None, ""
    try:
        return float((child.text or "").strip()), (child.get("unit") or "").upper()
    except ValueError:
        return None, ""


def rating(engine: ET.Element, thruster: ET.Element | None, file: str) -> Rating | None:
    """The rating of a piston or turboprop engine file's root ``engine`` (None for another kind)."""
    if engine.tag == "piston_engine":
        hp, _ = tag_value(engine, "maxhp")
        mp, _ = tag_value(engine, "maxmp")
        boost, _ = tag_value(engine, "numboostspeeds")
        limit = ""
        if mp is not None and mp > AMBIENT_INHG and not boost:
            limit = (f"{file}'s <maxmp> {mp:g} inHg needs a supercharger it does not declare (no <numboostspeeds>), "
                     f"so its manifold pressure stays under the ambient {AMBIENT_INHG:g} inHg")
        return Rating(file, hp, limit) if hp else None
    if engine.tag == "turboprop_engine":
        power, unit = tag_value(engine, "maxpower")
        if not power:
            return None
        hp = power * TO_HP.get(unit or "HP", 1.0)
        torque, _ = tag_value(engine, "ielumaxtorque")
        rpm = tag_value(thruster, "maxrpm")[0] if thruster is not None else None
        limit = ""
        if torque and rpm and torque * rpm / FT_LBF_HP_RPM < 0.9 * hp:
            limit = (f"{file}'s <ielumaxtorque> {torque:g} ft*lb holds it to {torque * rpm / FT_LBF_HP_RPM:.0f} hp "
                     f"at its propeller's {rpm:g} rpm")
        return Rating(file, hp, limit)
    return None


def ratings(model_xml: Path) -> list[Rating | None]:
    """Each engine's :func:`rating`, its files looked up beside the adopted ``model_xml``."""
    root = ET.parse(model_xml).getroot()
    out: list[Rating | None] = []
    propulsion = root.find("propulsion")
    for el in [] if propulsion is None else propulsion.findall("engine"):
        path = find_file(el.get("file", ""), model_xml.parent, "engine")
        thr = el.find("thruster")
        tpath = find_file(thr.get("file", ""), model_xml.parent, "engine") if thr is not None else None
        try:
            engine = ET.parse(path).getroot() if path is not None else None
            thruster = ET.parse(tpath).getroot() if tpath is not None else None
        except (ET.ParseError, OSError):
            engine = None
        out.append(rating(engine, thruster, xml_name(el.get("file", ""))) if engine is not None else None)
    return out


def shortfall(measured_hp: tuple[float, ...], rated: list[Rating | None]) -> str:
    """One clause naming the engines that give under :data:`SHORT_FRACTION` of their rating, and
    why where the file says (``""``: none short, or nothing to compare)."""
    short = [(i, p, r) for i, (p, r) in enumerate(zip(measured_hp, rated, strict=False))
             if r is not None and math.isfinite(p) and p < SHORT_FRACTION * r.rated_hp]
    if not short:
        return ""
    i, p, r = short[0]
    which = "each engine gives" if len(short) == len(rated) > 1 else f"engine {i} gives"
    why = f": {r.limit}" if r.limit else ""
    return (f"{which} at most {p:.0f} of its rated {r.rated_hp:.0f} hp (full throttle, frozen at "
            f"{MEASURED_AT_MPS:g} m/s for {MEASURED_FOR_S:g} s){why}")


def diagnose(name: str, root: Path) -> str:
    """:func:`shortfall` measured on aircraft ``name`` of project ``root`` (``""`` where the
    measurement fails: the envelope's own error says the rest)."""
    from harness.backends.jsbsim import JSBSimBackend  # the JSBSim import stays lazy

    try:
        rated = ratings(root / "aircraft" / name / f"{name}.xml")
        if not any(rated):
            return ""
        hp = JSBSimBackend(aircraft=name, root_dir=root).full_power_hp(MEASURED_AT_MPS, MEASURED_FOR_S)
    except (RuntimeError, ValueError, OSError, ET.ParseError):
        return ""
    return shortfall(hp, rated)
