"""A model's propeller files as JSBSim reads them, mended in the adopted copy where a number
cannot mean what it says (``aapf-aircraft new``; docs/aircraft.md, "Adopting a JSBSim model").

JSBSim reads a propeller's ``<diameter>`` in feet unless the element names its unit
(``FGPropeller``: the value converted to FT, none when no ``unit`` is given). A diameter without a
unit that is larger than any propeller flies is inches written without the unit (the jsbsim
package's ``vrtule2.xml``, the L410's: ``<diameter> 99 </diameter>``, read as 99 ft, turns the
propeller under 6 rpm and the engine never runs): the copy says ``unit="IN"``, and ``new`` says so.
No JSBSim here: the file is read and written as text.
"""

from __future__ import annotations

import re

# Larger than any propeller: the largest flown were about 6 m (19.7 ft) across.
PROPELLER_MAX_FT = 20.0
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
