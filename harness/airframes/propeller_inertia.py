"""A turboprop's propeller too light for JSBSim's trim, made heavier in the adopted copy
(``aapf-aircraft new``; docs/aircraft.md, "Adopting a JSBSim model").

JSBSim's trim brings the engines to a steady state by marching them in fixed steps of
:data:`TRIM_STEP_S` (FGPropulsion::GetSteadyState), the propeller's rpm integrated explicitly
from its net torque over its ``<ixx>``. Near the steady state the net torque falls with the rpm
at a rate of ``3 / tau``: the load torque grows with the rpm squared and a turboprop's power
stays about constant, so its torque falls as 1 / rpm; ``tau = Ixx w^2 / P`` at the propeller's
maximum rpm ``w`` and the engine's rated power ``P``. The march is stable only while
``TRIM_STEP_S * 3 / tau < 2``, so below :data:`STABLE_TAU_S` it overshoots through 0 rpm (the
L410's ``vrtule2.xml``: tau 0.35 s; after the march at 60 m/s the propeller turns at 468 rpm and
its M601 gives 0.5 hp, where a frozen run at 1/120 s gives 218 hp at 1392 rpm) and no trim
converges. The steady state itself does not depend on ``<ixx>``, so the copy's is raised to give
:data:`TARGET_TAU_S`: the rpm then follows the power within ``tau / 3`` = 0.5 s, under the 1 s of a
turboprop's own N1 spool. A piston's engine torque holds up as its rpm falls (the steady march
then needs ``tau`` over :data:`TRIM_STEP_S` only); its propellers are copied as they are.
No JSBSim here: the files are read and written as text.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET

from harness.airframes.engine_power import TO_HP, tag_value

TRIM_STEP_S = 0.5  # FGPropulsion::GetSteadyState's time step
STABLE_TAU_S = 1.5 * TRIM_STEP_S  # the march's stability bound for a turboprop: step * 3 / tau < 2
TARGET_TAU_S = 2.0 * STABLE_TAU_S  # the copy's: a margin of 2 on the bound
FT_LBF_PER_S_HP = 550.0
_TO_SLUG_FT2 = {"SLUG*FT2": 1.0, "KG*M2": 0.737562}
_IXX = re.compile(r"<ixx(\s[^>]*)?>\s*([-+0-9.eE]+)\s*</ixx>")


def rpm_tau_s(ixx_slug_ft2: float, rpm: float, power_hp: float) -> float:
    """``Ixx w^2 / P`` [s]: the propeller's rpm time constant scale at ``rpm`` and ``power_hp``."""
    w = rpm * 2.0 * math.pi / 60.0
    return ixx_slug_ft2 * w * w / (power_hp * FT_LBF_PER_S_HP)


def heavier(text: str, file_name: str, engine: ET.Element | None, engine_name: str) -> tuple[str, str]:
    """The copy of the propeller file ``file_name`` (its ``text``) that the engine file
    ``engine_name`` (root ``engine``) drives, its ``<ixx>`` raised to give :data:`TARGET_TAU_S`
    where the engine is a ``<turboprop_engine>`` and its tau is under :data:`STABLE_TAU_S`, and
    the note saying so (``text`` and ``""`` otherwise, or where a number is missing)."""
    if engine is None or engine.tag != "turboprop_engine" or "<propeller" not in text:
        return text, ""
    try:
        prop = ET.fromstring(text)
    except ET.ParseError:
        return text, ""
    power, power_unit = tag_value(engine, "maxpower")
    ixx, ixx_unit = tag_value(prop, "ixx")
    rpm, _ = tag_value(prop, "maxrpm")
    to_hp, to_slug = TO_HP.get(power_unit or "HP"), _TO_SLUG_FT2.get(ixx_unit or "SLUG*FT2")
    if not (power and ixx and rpm and to_hp and to_slug) or min(power, ixx, rpm) <= 0:
        return text, ""
    hp, slug = power * to_hp, ixx * to_slug
    tau = rpm_tau_s(slug, rpm, hp)
    m = _IXX.search(text)
    if tau >= STABLE_TAU_S or m is None:
        return text, ""
    raised = ixx * TARGET_TAU_S / tau  # in the file's own unit
    mended = text[:m.start(2)] + f"{raised:.5g}" + text[m.end(2):]
    note = (f"{file_name}: its <ixx> {ixx:g} gives the rpm a time constant of {tau:.2f} s at {engine_name}'s "
            f"{hp:g} hp and {rpm:g} rpm, under the {STABLE_TAU_S:g} s that JSBSim's trim needs (it marches the "
            f"engines in {TRIM_STEP_S:g} s steps, which overshoot through 0 rpm): <ixx> {raised:.5g} in the copy "
            f"({TARGET_TAU_S:g} s; the trimmed state does not depend on it)")
    return mended, note
