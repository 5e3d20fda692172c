"""A model's propeller files as JSBSim reads them, mended in the adopted copy where a number
cannot mean what it says (``aapf-aircraft new``; docs/aircraft.md, "Adopting a JSBSim model").

JSBSim reads a propeller's ``<diameter>`` in feet unless the element names its unit
(``FGPropeller``: the value converted to FT, none when no ``unit`` is given). A diameter without a
unit that is larger than any propeller flies is inches written without the unit (the jsbsim
package's ``vrtule2.xml``, the L410's: ``<diameter> 99 </diameter>``, read as 99 ft, turns the
propeller under 6 rpm and the engine never runs): the copy says ``unit="IN"``, and ``new`` says so.

A ``<propeller>`` driven by a ``<turbine_engine>`` (a jet's thrust model) gets the turbine's thrust
[lbf] as its shaft power [ft*lbf/s]: JSBSim's FGTurbine hands its thrust to the thruster's
``Calculate``, which a propeller reads as power (the C130's ``t56.xml``: 10080 lbf at full throttle
reach its ``t56_prop.xml`` as 18 hp of the 4500 its header says; the blade falls to its fine stop
within 0.5 s of the trim and the thrust to 20 lbf). The turbine's file is a whole thrust model
(``<milthrust>``, its ``MilThrust`` table against Mach), so the copy's thruster is ``<direct>``:
the turbine's thrust as its file gives it (:func:`direct_thruster`). A turboprop's propeller too
light for JSBSim's trim is made heavier (:mod:`harness.airframes.propeller_inertia`).

A turboprop's ``<ielumaxtorque>`` is the torque [ft*lb] at which FGTurboProp's limiter cuts the
throttle, compared unconverted with the propeller's torque; the stock turboprops declare their
rating's torque at the propeller's maximum rpm (PT6A 1303.7 of 1312, PT6A-27 1629 of 1523, M601
1751 of 1767 ft*lb). One that holds the engine under :data:`SHORT_FRACTION` of its ``<maxpower>``
there (the fokker50's PW125BX: 640 ft*lb, 158 of 2500 hp at 1296 rpm; the rating's is 10131, and
4564 on the engine side of its 2.22 gear) limits it to what it was never rated at: the copy's is
the rating's torque (:func:`mended_torque_limit`).
No JSBSim here: the files are read and written as text.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path
from xml.sax.saxutils import quoteattr

from harness.airframes import propeller_inertia
from harness.airframes.engine_power import FT_LBF_HP_RPM, SHORT_FRACTION, TO_HP, tag_value
from harness.airframes.fcs_graph import find_file

# Larger than any propeller: the largest flown were about 6 m (19.7 ft) across.
PROPELLER_MAX_FT = 20.0
FT_LBF_PER_S_HP = 550.0  # 1 hp in ft*lbf/s
_IELU = re.compile(r"<ielumaxtorque(\s[^>]*)?>\s*([-+0-9.eE]+)\s*</ielumaxtorque>")
_DIAMETER = re.compile(r"<diameter(\s*)>\s*([-+0-9.eE]+)\s*</diameter>")


def mended_propeller(text: str, file_name: str) -> tuple[str, str]:
    """``text`` of a thruster file with a unitless ``<diameter>`` above :data:`PROPELLER_MAX_FT`
    given ``unit="IN"``, and the note saying so (``""`` and ``text`` unchanged otherwise)."""
    if "<propeller" not in text:
        return text, ""
    m = _DIAMETER.search(text)
    if m is None:
        return text, ""
    try:
        value = float(m.group(2))
    except ValueError:
        return text, ""
    if not value > PROPELLER_MAX_FT:
        return text, ""
    mended = text[:m.start()] + f'<diameter unit="IN"> {m.group(2)} </diameter>' + text[m.end():]
    note = (f"{file_name}: <diameter> {m.group(2)} has no unit, which JSBSim reads as {value:g} ft (no propeller "
            f"is over {PROPELLER_MAX_FT:g} ft): read as inches, unit=\"IN\" in the copy")
    return mended, note


def _root(path: Path | None) -> ET.Element | None:
    try:
        return ET.parse(path).getroot() if path is not None else None
    except (ET.ParseError, OSError):
        return None


def thruster_drivers(engines: Iterable[ET.Element], model_dir: Path,
                     package_root: Path | None) -> dict[Path, list[Path | None]]:
    """Each thruster file of the model's ``<engine>`` elements, to the engine files that drive it
    (None: not found), all looked up from ``model_dir`` as JSBSim does."""
    drivers: dict[Path, list[Path | None]] = {}
    for el in engines:
        thr = el.find("thruster")
        thruster = find_file(thr.get("file", ""), model_dir, "engine", package_root) if thr is not None else None
        if thruster is not None:
            drivers.setdefault(thruster, []).append(find_file(el.get("file", ""), model_dir, "engine", package_root))
    return drivers


def _driven_by(drivers: list[Path | None], tag: str) -> tuple[Path, ET.Element] | None:
    """The first of ``drivers`` and its root where every one is a ``tag`` file (None otherwise: a
    propeller that another kind of engine also drives is that engine's too)."""
    roots = [_root(d) for d in drivers]
    if not drivers or not all(r is not None and r.tag == tag for r in roots):
        return None
    first, root = drivers[0], roots[0]
    return (first, root) if first is not None and root is not None else None


def mended(text: str, file_name: str, drivers: list[Path | None]) -> tuple[str, list[str]]:
    """A thruster file's copy and the notes on it, ``drivers`` the engine files that drive it
    (:func:`thruster_drivers`): :func:`direct_thruster` for a propeller only turbines drive, else
    :func:`mended_propeller`, then for one only turboprops drive
    :func:`harness.airframes.propeller_inertia.heavier`."""
    turbine = _driven_by(drivers, "turbine_engine")
    if turbine is not None:
        text, note = direct_thruster(text, file_name, turbine[0])
        return text, [note] if note else []
    text, note = mended_propeller(text, file_name)
    notes = [note] if note else []
    turboprop = _driven_by(drivers, "turboprop_engine")
    if turboprop is not None:
        text, note = propeller_inertia.heavier(text, file_name, turboprop[1], turboprop[0].name)
        notes += [note] if note else []
    return text, notes


def direct_thruster(text: str, file_name: str, engine: Path) -> tuple[str, str]:
    """The copy of the propeller file ``file_name`` (its ``text``) that the ``<turbine_engine>``
    file ``engine`` drives: a ``<direct>`` thruster, and the note saying why (``text`` and ``""``
    where ``text`` is no propeller)."""
    if "<propeller" not in text:
        return text, ""
    root = _root(engine)
    thrust = root.find("milthrust") if root is not None else None
    in_lbf = thrust is not None and thrust.get("unit", "LBS") == "LBS"  # the figure only in JSBSim's default unit
    try:
        lbf = float((thrust.text or "").strip()) if thrust is not None and in_lbf else math.nan
    except ValueError:
        lbf = math.nan
    given = (f" ({lbf:g} lbf at full throttle reach it as {lbf / FT_LBF_PER_S_HP:.0f} hp)"
             if math.isfinite(lbf) else "")
    why = (f"{file_name} of the model is a <propeller> that the <turbine_engine> {engine.name} drives; JSBSim would "
           "hand it the turbine's thrust as its shaft power, so this copy passes the thrust on as it is "
           "(aapf-aircraft new)").replace("--", "- -")  # no "--" inside an XML comment
    direct = f'<?xml version="1.0"?>\n<!-- {why} -->\n<direct name={quoteattr(Path(file_name).stem)}>\n</direct>\n'
    note = (f"{file_name}: a <propeller> driven by {engine.name}, a <turbine_engine>, whose thrust [lbf] JSBSim hands "
            f"it as its shaft power [ft*lbf/s]{given}: a <direct> thruster in the copy, the turbine's thrust as "
            "its file gives it")
    return direct, note


def mended_torque_limit(text: str, file_name: str, propeller: ET.Element | None,
                        propeller_name: str) -> tuple[str, str]:
    """The copy of the ``<turboprop_engine>`` file ``file_name`` (its ``text``) whose
    ``<ielumaxtorque>`` at the ``<maxrpm>`` of the propeller it drives (root ``propeller``) gives
    under :data:`SHORT_FRACTION` of its ``<maxpower>``: the limit raised to the rating's torque
    there, and the note saying so (``text`` and ``""`` otherwise)."""
    try:
        engine = ET.fromstring(text)
    except ET.ParseError:
        return text, ""
    if engine.tag != "turboprop_engine" or propeller is None:
        return text, ""
    power, unit = tag_value(engine, "maxpower")
    torque, _ = tag_value(engine, "ielumaxtorque")
    rpm, _ = tag_value(propeller, "maxrpm")
    to_hp = TO_HP.get(unit or "HP")
    m = _IELU.search(text)
    if not (power and torque and rpm and to_hp and m) or min(power, torque, rpm) <= 0:
        return text, ""
    hp = power * to_hp
    if torque * rpm / FT_LBF_HP_RPM >= SHORT_FRACTION * hp:
        return text, ""
    rated = hp * FT_LBF_HP_RPM / rpm
    mended = text[:m.start(2)] + f"{rated:.5g}" + text[m.end(2):]
    held_hp = torque * rpm / FT_LBF_HP_RPM
    note = (f"{file_name}: its <ielumaxtorque> {torque:g} ft*lb holds it to {held_hp:.0f} of its {hp:g} hp at "
            f"{propeller_name}'s {rpm:g} rpm: {rated:.5g} ft*lb in the copy, its rating's torque there")
    return mended, note


def mended_copy(src: Path, drivers: dict[Path, list[Path | None]]) -> tuple[str, list[str]]:
    """The text of the engine or thruster file ``src`` for the adopted copy and the notes on what
    was mended, ``drivers`` the model's :func:`thruster_drivers`."""
    text = src.read_text(encoding="utf-8")
    driven = [t for t, engines in drivers.items() if src in engines]
    if src in drivers or not driven:
        return mended(text, src.name, drivers.get(src, []))
    text, note = mended_torque_limit(text, src.name, _root(driven[0]), driven[0].name)
    return text, [note] if note else []
