"""The levers a JSBSim model has besides the throttle, found in its XML for ``aapf-aircraft new``
(the declaration's ``propulsion.levers``, :class:`harness.core.aircraft.Levers`): a piston
engine's mixture and its constant-speed propeller, a turboprop's constant-speed propeller (held
only where its governor gives no level trim), a retractable gear. No JSBSim here; the blade angle
a governed propeller is held at is measured on the model afterwards
(:func:`harness.backends.engines.governed_blade_deg`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from harness.airframes.fcs_graph import find_file, xml_name

# the relative wind at which a governed propeller's blade is measured at full power: the top of
# the level-flight range of the targeted light aircraft (pa28, c310, Camel 50-65 m/s), so that the
# held blade keeps the propeller near its maximum rpm where the power is needed most
GOVERNED_AT_MPS = 50.0
# how long a turboprop runs at full power before its blade is measured: its N1 spools at about
# 1 %/s from the start's (the pc7's PT6A: 78 % after 5 s, 100 % after 30 s; blade -7 deg, then 9.2)
TURBOPROP_SPOOL_S = 30.0


@dataclass(frozen=True)
class ModelLevers:
    """What :func:`find_levers` found, each with how (the declaration's comments)."""

    mixture: bool  # a piston engine
    governed: tuple[str, ...]  # each constant-speed propeller: file, pitch and rpm range
    gear_up: bool  # a retractable gear
    gear_how: str = ""
    fine_deg: tuple[float, ...] = ()  # each governed propeller's fine stop (its <minpitch>), deg
    coarse_deg: tuple[float, ...] = ()  # and its coarse stop (its <maxpitch>), deg
    # each constant-speed propeller of a turboprop: left to its governor, held only where no envelope
    # is found with it (the pc7's PT6A: its governor stops the propeller in JSBSim's trim)
    turboprop_governed: tuple[str, ...] = ()
    turboprop_fine_deg: tuple[float, ...] = ()  # their fine stops (<minpitch>), deg

    @property
    def any(self) -> bool:
        return self.mixture or bool(self.governed) or self.gear_up


def _number(el: ET.Element, tag: str) -> float | None:
    child = el.find(tag)
    try:
        return float((child.text or "").strip()) if child is not None else None
    except ValueError:
        return None


def constant_speed(propeller: ET.Element) -> str | None:
    """``"pitch 11-27 deg, 700-2700 rpm"`` for a propeller JSBSim governs (a variable pitch with
    an rpm range or ``<constspeed>``, as FGPropeller reads it), else None."""
    if propeller.tag != "propeller":
        return None
    lo, hi = _number(propeller, "minpitch"), _number(propeller, "maxpitch")
    if lo is None or hi is None or lo == hi:
        return None
    rpm_lo, rpm_hi, flag = _number(propeller, "minrpm"), _number(propeller, "maxrpm"), _number(propeller, "constspeed")
    governed = (rpm_lo is not None or rpm_hi is not None) if flag is None else flag != 0
    if not governed:
        return None
    rpm = f", {rpm_lo:g}-{rpm_hi:g} rpm" if rpm_lo is not None and rpm_hi is not None else ""
    return f"pitch {lo:g}-{hi:g} deg{rpm}"


def find_levers(root: ET.Element, model_dir: Path, package_root: Path | None, kinds: list[str]) -> ModelLevers:
    """The levers of the model whose root element is ``root`` (its files looked up from
    ``model_dir`` as JSBSim does), ``kinds`` the kind of each engine."""
    governed: list[str] = []
    turboprop: list[str] = []
    fine: list[float] = []
    turboprop_fine: list[float] = []
    coarse: list[float] = []
    propulsion = root.find("propulsion")
    for engine, kind in zip([] if propulsion is None else propulsion.findall("engine"), kinds, strict=False):
        thruster = engine.find("thruster")
        # not a turbine's: JSBSim gives its propeller no power (the copy's thruster is direct,
        # harness/airframes/engine_files.py)
        if kind not in ("piston", "turboprop") or thruster is None or not thruster.get("file"):
            continue
        path = find_file(thruster.get("file", ""), model_dir, "engine", package_root)
        try:
            prop = ET.parse(path).getroot() if path is not None else None
        except (ET.ParseError, OSError):
            prop = None
        how = constant_speed(prop) if prop is not None else None
        if how is not None and prop is not None and kind == "turboprop":
            turboprop.append(f"{xml_name(thruster.get('file', ''))} ({how})")
            turboprop_fine.append(_number(prop, "minpitch") or 0.0)
        elif how is not None and prop is not None:
            governed.append(f"{xml_name(thruster.get('file', ''))} ({how})")
            fine.append(_number(prop, "minpitch") or 0.0)
            coarse.append(_number(prop, "maxpitch") or 0.0)
    retractable = [c.get("name", "?") for c in root.iter("contact")
                   if c.get("type", "BOGEY").upper() == "BOGEY" and (_number(c, "retractable") or 0) != 0]
    how = f"{len(retractable)} retractable <contact> (<retractable>1: {', '.join(retractable)})" if retractable else ""
    return ModelLevers("piston" in kinds, tuple(governed), bool(retractable), how, fine_deg=tuple(fine),
                       coarse_deg=tuple(coarse), turboprop_governed=tuple(turboprop),
                       turboprop_fine_deg=tuple(turboprop_fine))


def levers_block(levers: ModelLevers, blade_deg: float | None = None, fine_because: str = "") -> list[str]:
    """The ``levers:`` lines of the ``propulsion:`` section (two-space indented), empty where
    the model has none; ``fine_because``: the blade is the fine stop, and why (a turboprop's
    governed propeller: why it is held, its blade ``blade_deg``; left out while that is None)."""
    held_turboprop = bool(levers.turboprop_governed) and not levers.governed and blade_deg is not None
    if not (levers.any or held_turboprop):
        return []
    out = ["  levers:   # set on every engine before each start (docs/aircraft.md, \"aircraft.yaml\")"]
    if levers.mixture:
        out.append("    mixture: 1   # a piston engine: full rich, JSBSim's piston model's most power low down")
    if held_turboprop and blade_deg is not None:
        props = "; ".join(levers.turboprop_governed)
        out.append(f"    propeller_blade_deg: {blade_deg:.4g}   # constant-speed {props} of a turboprop: the "
                   f"blade its governor holds at maximum rpm, full power ({TURBOPROP_SPOOL_S:g} s, N1 spooled) "
                   f"and {GOVERNED_AT_MPS:g} m/s, held fixed ({fine_because})")
    if levers.governed:
        props = "; ".join(levers.governed)
        if blade_deg is None:
            out.append(f"    propeller_blade_deg: null   # constant-speed {props}: not measured yet")
        elif fine_because and levers.coarse_deg and blade_deg >= max(levers.coarse_deg):
            out.append(f"    propeller_blade_deg: {blade_deg:.4g}   # constant-speed {props}: its coarse stop "
                       f"({fine_because})")
        elif fine_because:
            out.append(f"    propeller_blade_deg: {blade_deg:.4g}   # constant-speed {props}: its fine stop, the "
                       f"propeller lever full forward ({fine_because})")
        else:
            out.append(f"    propeller_blade_deg: {blade_deg:.4g}   # constant-speed {props}: the blade its governor "
                       f"holds at maximum rpm, full throttle and {GOVERNED_AT_MPS:g} m/s, held fixed")
    if levers.gear_up:
        out.append(f"    gear_up: true   # {levers.gear_how}: up, as in cruise")
    return out
