"""A turboprop's propeller too light for JSBSim's trim (harness/airframes/propeller_inertia.py):
its rpm time constant under the bound that JSBSim's 0.5 s steady-state march needs gets a
heavier ``<ixx>`` in the adopted copy; every other propeller keeps its own."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from harness.airframes.engine_files import mended
from harness.airframes.propeller_inertia import STABLE_TAU_S, TARGET_TAU_S, heavier, rpm_tau_s

_M601 = "<turboprop_engine name='M601'><maxpower unit='HP'> 700.0 </maxpower></turboprop_engine>"
_VRTULE2 = ("<propeller name='prop'>\n  <ixx>        2.8432943206787 </ixx>\n  <diameter unit='IN'> 99 </diameter>\n"
            "  <minpitch> 15 </minpitch>\n  <maxpitch> 83 </maxpitch>\n  <minrpm> 1600 </minrpm>\n"
            "  <maxrpm> 2080 </maxrpm>\n</propeller>")


def _tau(prop: str, engine: str) -> float:
    p, e = ET.fromstring(prop), ET.fromstring(engine)
    return rpm_tau_s(float(p.findtext("ixx")), float(p.findtext("maxrpm")), float(e.findtext("maxpower")))


def test_the_l410s_propeller_is_made_heavy_enough_for_the_trims_march():
    assert _tau(_VRTULE2, _M601) == pytest.approx(0.350, abs=0.001)
    text, note = heavier(_VRTULE2, "vrtule2.xml", ET.fromstring(_M601), "engtm601.xml")
    assert _tau(text, _M601) == pytest.approx(TARGET_TAU_S, rel=1e-3)
    assert ET.fromstring(text).findtext("maxrpm").strip() == "2080"  # nothing else changes
    assert "vrtule2.xml: its <ixx> 2.84329 gives the rpm a time constant of 0.35 s at engtm601.xml's 700 hp" in note


@pytest.mark.parametrize("prop, engine", [
    (_VRTULE2.replace("2.8432943206787", "6.01793").replace("2080", "2200"),  # the pc7's: tau 1.06 s
     _M601.replace("700.0", "549.8")),
    (_VRTULE2, _M601.replace("turboprop_engine", "piston_engine")),  # a piston's torque holds up: no bound
    (_VRTULE2.replace("<maxrpm> 2080 </maxrpm>", ""), _M601),  # no maximum rpm to judge it at
])
def test_any_other_propeller_keeps_its_inertia(prop, engine):
    assert heavier(prop, "p.xml", ET.fromstring(engine), "e.xml") == (prop, "")


def test_the_bound_is_the_marchs_stability_for_a_constant_power_engine():
    # explicit Euler on a net torque falling at 3 / tau is stable while step * 3 / tau < 2
    assert STABLE_TAU_S == pytest.approx(0.5 * 3 / 2) and TARGET_TAU_S > STABLE_TAU_S


def test_a_propeller_only_turboprops_drive_is_mended_with_both_rules(tmp_path):
    (tmp_path / "engtm601.xml").write_text(_M601, encoding="utf-8")
    unitless = _VRTULE2.replace("<diameter unit='IN'> 99 </diameter>", "<diameter> 99 </diameter>")
    text, notes = mended(unitless, "vrtule2.xml", [tmp_path / "engtm601.xml"] * 2)
    assert [n.split(":")[1].split()[0] for n in notes] == ["<diameter>", "its"] and "<ixx>" in notes[1]
    assert ET.fromstring(text).find("diameter").get("unit") == "IN"
    (tmp_path / "io360.xml").write_text("<piston_engine/>", encoding="utf-8")
    assert len(mended(unitless, "vrtule2.xml", [tmp_path / "engtm601.xml", tmp_path / "io360.xml"])[1]) == 1
