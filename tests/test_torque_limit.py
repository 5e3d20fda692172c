"""A turboprop's torque limit below its own rating (harness/airframes/engine_files.py's
``mended_torque_limit``): an ``<ielumaxtorque>`` that holds the engine under half its
``<maxpower>`` at its propeller's maximum rpm is raised to the rating's torque in the copy; a limit
at the rating (every other stock turboprop's) is copied as it is."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.airframes.engine_files import mended_copy, mended_torque_limit, thruster_drivers

_PW125 = ("<turboprop_engine name='PW125BX'>\n  <maxpower unit=\"HP\">          2500   </maxpower>\n"
          "  <ielumaxtorque unit=\"FT*LB\"> 640     </ielumaxtorque>\n</turboprop_engine>")
_DOWTY = "<propeller name='dowty-rotol'><gearratio> 2.22 </gearratio><maxrpm> 1296 </maxrpm></propeller>"


def test_the_fokker50s_limit_is_raised_to_its_ratings_torque():
    text, note = mended_torque_limit(_PW125, "PW125BX.xml", ET.fromstring(_DOWTY), "dowty-rotol-aero.xml")
    root = ET.fromstring(text)
    assert float(root.findtext("ielumaxtorque")) == pytest.approx(2500 * 5252 / 1296, rel=1e-4)  # 10131
    assert root.find("ielumaxtorque").get("unit") == "FT*LB" and root.findtext("maxpower").strip() == "2500"
    assert note == ("PW125BX.xml: its <ielumaxtorque> 640 ft*lb holds it to 158 of its 2500 hp at "
                    "dowty-rotol-aero.xml's 1296 rpm: 10131 ft*lb in the copy, its rating's torque there")


@pytest.mark.parametrize("engine, prop", [
    (_PW125.replace("2500", "549.8").replace("640", "1303.7"),  # the pc7's PT6A: its rating's torque
     _DOWTY.replace("1296", "2200")),
    (_PW125.replace("640", "5100"), _DOWTY),  # over half the rating: a limit, not a slip
    (_PW125.replace("turboprop_engine", "piston_engine"), _DOWTY),
    (_PW125, "<propeller name='p'/>"),  # no maximum rpm to judge it at
])
def test_any_other_limit_is_copied_as_it_is(engine, prop):
    assert mended_torque_limit(engine, "e.xml", ET.fromstring(prop), "p.xml") == (engine, "")


def test_the_copy_mends_the_engine_file_by_the_propeller_it_drives(tmp_path: Path):
    (tmp_path / "Engines").mkdir()
    (tmp_path / "Engines" / "PW125BX.xml").write_text(_PW125, encoding="utf-8")
    (tmp_path / "Engines" / "dowty.xml").write_text(_DOWTY, encoding="utf-8")
    engines = ET.fromstring("<propulsion><engine file='PW125BX'><thruster file='dowty'/></engine>"
                            "<engine file='PW125BX'><thruster file='dowty'/></engine></propulsion>").findall("engine")
    drivers = thruster_drivers(engines, tmp_path, None)
    text, notes = mended_copy(tmp_path / "Engines" / "PW125BX.xml", drivers)
    assert float(ET.fromstring(text).findtext("ielumaxtorque")) > 10000 and len(notes) == 1
    prop_text, prop_notes = mended_copy(tmp_path / "Engines" / "dowty.xml", drivers)  # no <ixx>: nothing to mend
    assert (prop_text, prop_notes) == (_DOWTY, [])
