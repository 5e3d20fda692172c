"""A propeller that a jet's thrust model drives (harness/airframes/engine_files.py): JSBSim hands
a ``<turbine_engine>``'s thrust [lbf] to its thruster as shaft power [ft*lbf/s], so `aapf-aircraft
new` gives such a propeller's copy a ``<direct>`` thruster; every other thruster is copied as the
propeller rules say."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.airframes.adopt import GENERIC_AUTOPILOT, adopt
from harness.airframes.engine_files import direct_thruster, mended, mended_propeller, thruster_drivers
from harness.backends.jsbsim import package_root

ROOT = Path(__file__).resolve().parent.parent
_TURBINE = "<turbine_engine name='t'><milthrust> 10080 </milthrust></turbine_engine>"
_PROP = "<propeller name='prop'><minpitch>10</minpitch><maxpitch>30</maxpitch></propeller>"


def _engines(tmp_path: Path, files: dict[str, str], pairs: list[tuple[str, str]]) -> list[ET.Element]:
    (tmp_path / "Engines").mkdir()
    for name, text in files.items():
        (tmp_path / "Engines" / f"{name}.xml").write_text(text, encoding="utf-8")
    xml = "".join(f"<engine file='{e}'><thruster file='{t}'/></engine>" for e, t in pairs)
    return ET.fromstring(f"<propulsion>{xml}</propulsion>").findall("engine")


def test_a_propeller_only_turbines_drive_becomes_a_direct_thruster(tmp_path):
    engines = _engines(tmp_path, {"t56": _TURBINE, "t56_prop": _PROP}, [("t56", "t56_prop")] * 4)
    drivers = thruster_drivers(engines, tmp_path, None)
    assert drivers == {tmp_path / "Engines" / "t56_prop.xml": [tmp_path / "Engines" / "t56.xml"] * 4}
    text, notes = mended(_PROP, "t56_prop.xml", drivers[tmp_path / "Engines" / "t56_prop.xml"])
    assert ET.fromstring(text).tag == "direct" and len(notes) == 1


@pytest.mark.parametrize("files, pairs", [
    ({"pt6": "<turboprop_engine/>", "p": _PROP}, [("pt6", "p")]),  # a turboprop gives its propeller power
    ({"io360": "<piston_engine/>", "p": _PROP}, [("io360", "p")]),
    ({"t": _TURBINE, "direct": "<direct/>"}, [("t", "direct")]),  # a jet's own thruster
    ({"t": _TURBINE, "io360": "<piston_engine/>", "p": _PROP}, [("t", "p"), ("io360", "p")]),  # shared: the piston's
])
def test_any_other_engine_and_thruster_is_left_alone(tmp_path, files, pairs):
    for thruster, drivers in thruster_drivers(_engines(tmp_path, files, pairs), tmp_path, None).items():
        text = thruster.read_text(encoding="utf-8")
        assert mended(text, thruster.name, drivers) == (text, [])


def test_a_turbines_propeller_is_copied_as_a_direct_thruster(tmp_path):
    (tmp_path / "t56.xml").write_text(_TURBINE, encoding="utf-8")
    text, note = direct_thruster(_PROP, "t56_prop.xml", tmp_path / "t56.xml")
    root = ET.fromstring(text)
    assert root.tag == "direct" and root.get("name") == "t56_prop" and len(root) == 0
    assert "10080 lbf at full throttle reach it as 18 hp" in note and "<direct> thruster" in note
    assert direct_thruster("<direct/>", "d.xml", tmp_path / "t56.xml") == ("<direct/>", "")
    l410 = "<propeller><diameter> 99 </diameter></propeller>"
    text, note = mended_propeller(l410, "vrtule2.xml")
    assert mended(l410, "vrtule2.xml", []) == (text, [note])  # no turbine: the diameter's rule


def test_the_c130s_propellers_are_direct_thrusters_in_its_copy_and_nowhere_else(tmp_path):
    folder, found = adopt("c130", "jsbsim:C130", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    assert ET.parse(folder / "Engines" / "t56_prop.xml").getroot().tag == "direct"
    assert ET.parse(folder / "Engines" / "t56.xml").getroot().tag == "turbine_engine"
    assert [n for n in found.mended if n.startswith("t56_prop.xml: a <propeller> driven by t56.xml")]
    assert ET.parse(package_root() / "engine" / "t56_prop.xml").getroot().tag == "propeller"  # the stock file
    _, dhc6 = adopt("dhc6", "jsbsim:DHC6", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    assert dhc6.mended == []  # its PT6A-27s are turboprops: their propellers stay
