"""What `aapf-aircraft new` does to the engines of a model whose envelope a plain trim cannot find:
a propeller file's unitless diameter read as it was meant (harness/airframes/engine_files.py), a
turboprop's governed propeller found apart from a piston's and held only once measured
(harness/airframes/levers.py), a propeller a failed trim left windmilling counted as stopped
(harness/backends/engines.py), so the envelope search gives up early, and engines well short of
their rated power named with what in their file holds them there (harness/airframes/engine_power.py)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from harness.airframes.engine_files import PROPELLER_MAX_FT, mended_propeller
from harness.airframes.engine_power import rating, shortfall
from harness.airframes.levers import find_levers, levers_block
from harness.backends import engines, properties as jp
from harness.core.aircraft import AircraftSpec

_L410_PROP = "<propeller name='prop'>\n  <diameter>   99 </diameter>\n  <numblades> 3 </numblades>\n</propeller>"


def test_a_unitless_diameter_larger_than_any_propeller_is_read_as_inches():
    text, note = mended_propeller(_L410_PROP, "vrtule2.xml")
    assert ET.fromstring(text).find("diameter").get("unit") == "IN"
    assert float(ET.fromstring(text).findtext("diameter")) == 99.0
    assert "vrtule2.xml" in note and "99 ft" in note and 'unit="IN"' in note


@pytest.mark.parametrize("text", [
    "<propeller><diameter> 7.5 </diameter></propeller>",  # feet, as JSBSim reads it: a plausible propeller
    f"<propeller><diameter> {PROPELLER_MAX_FT:g} </diameter></propeller>",
    "<propeller><diameter unit='IN'> 99 </diameter></propeller>",  # the unit given
    "<piston_engine><diameter> 99 </diameter></piston_engine>",  # not a propeller
])
def test_any_other_diameter_is_left_as_written(text):
    assert mended_propeller(text, "p.xml") == (text, "")


_GOVERNED = ("<propeller><minpitch>-12</minpitch><maxpitch>45</maxpitch><minrpm>1900</minrpm>"
             "<maxrpm>2200</maxrpm></propeller>")


def _model(tmp_path):
    (tmp_path / "Engines").mkdir()
    (tmp_path / "Engines" / "Propeller.xml").write_text(_GOVERNED, encoding="utf-8")
    return ET.fromstring("<fdm_config><propulsion><engine file='PT6A'><thruster file='Propeller'/></engine>"
                         "</propulsion></fdm_config>")


def test_a_turboprops_governed_propeller_is_left_to_its_governor_until_a_blade_is_measured(tmp_path):
    found = find_levers(_model(tmp_path), tmp_path, None, ["turboprop"])
    assert found.turboprop_governed == ("Propeller.xml (pitch -12-45 deg, 1900-2200 rpm)",)
    assert found.governed == () and not found.mixture  # not a piston's: not held by default
    assert found.turboprop_fine_deg == (-12.0,) and found.fine_deg == ()
    assert levers_block(found) == []  # the declaration as before: no levers
    text = "\n".join(levers_block(found, 9.243, "with its governor it trimmed nowhere"))
    assert "propeller_blade_deg: 9.243" in text and "of a turboprop" in text and "trimmed nowhere" in text


def test_a_turbines_propeller_is_no_lever(tmp_path):
    found = find_levers(_model(tmp_path), tmp_path, None, ["turbine"])
    assert found.turboprop_governed == () and found.governed == () and levers_block(found, 9.0) == []


def _stopped(rpm: float, started_rpm: float, running: float = 1.0, n1: float = 80.0) -> tuple[int, ...]:
    """The stopped-engine rule on one turboprop's properties."""
    spec = AircraftSpec.model_validate({
        "name": "x", "surfaces": {"aileron_pos": "a", "elevator_pos": "e"}, "autopilot": {"file": "f"},
        "propulsion": {"engines": ["turboprop"], "start": {"method": "set_running"}}})
    values = {jp.propeller_rpm(0).name: rpm, jp.engine_running(0).name: running, jp.engine_n1(0).name: n1}
    model = engines.Model(lambda p: values[p.name], lambda p, v: None, lambda p: p.name in values,
                          lambda: None, lambda: None)
    return engines.stopped_engines(model, spec, (started_rpm,))


@pytest.mark.parametrize(("rpm", "started", "stopped"), [
    (0.0, 1902.0, True),  # the pc7's PT6A after a failed trim: running, N1 68 %, its propeller at rest
    (112.0, 1902.0, True),  # windmilling
    (1500.0, 1902.0, False),
    (0.0, math.nan, False),  # no propeller rpm at the start: the rule does not apply
    (30000.0, 1902.0, True),  # diverged
])
def test_a_propeller_a_failed_trim_left_far_below_its_start_is_a_stopped_engine(rpm, started, stopped):
    assert _stopped(rpm, started) == ((0,) if stopped else ())


_R1820 = ("<piston_engine name='R-1820-97'><minmp unit='INHG'>20</minmp><maxmp unit='INHG'>48.0</maxmp>"
          "<maxhp>1200</maxhp></piston_engine>")
_PW125 = ("<turboprop_engine name='PW125BX'><maxpower unit='HP'>2500</maxpower>"
          "<ielumaxtorque unit='FT*LB'>640</ielumaxtorque></turboprop_engine>")


def test_a_piston_rated_above_the_ambient_pressure_without_a_supercharger_is_named():
    r = rating(ET.fromstring(_R1820), None, "R-1820-97.xml")
    assert r is not None and r.rated_hp == 1200 and "<maxmp> 48 inHg" in r.limit and "supercharger" in r.limit
    boosted = rating(ET.fromstring(_R1820.replace("<maxhp>", "<numboostspeeds>1</numboostspeeds><maxhp>")),
                     None, "R-1820-97.xml")
    assert boosted is not None and boosted.limit == ""


def test_a_turboprops_torque_limit_below_its_power_is_named():
    prop = ET.fromstring("<propeller><minrpm>750</minrpm><maxrpm>1296</maxrpm></propeller>")
    r = rating(ET.fromstring(_PW125), prop, "PW125BX.xml")
    assert r is not None and r.rated_hp == 2500 and "holds it to 158 hp at its propeller's 1296 rpm" in r.limit
    pt6 = _PW125.replace("2500", "549.8").replace(">640<", ">1303.7<")  # the pc7's: 546 hp at 2200 rpm
    ok = rating(ET.fromstring(pt6), ET.fromstring("<propeller><maxrpm>2200</maxrpm></propeller>"), "PT6A.xml")
    assert ok is not None and ok.limit == ""


def test_only_engines_well_short_of_their_rating_are_named():
    rated = [rating(ET.fromstring(_R1820), None, "R-1820-97.xml")] * 4
    text = shortfall((593.0,) * 4, rated)
    assert text.startswith("each engine gives at most 593 of its rated 1200 hp") and "supercharger" in text
    assert shortfall((700.0,) * 4, rated) == ""  # over half the rating: not the reason
    assert shortfall((math.nan,) * 4, rated) == "" and shortfall((10.0,), [None]) == ""
    assert shortfall((593.0, 900.0, 900.0, 900.0), rated).startswith("engine 0 gives at most 593")


def test_a_model_whose_own_trim_diverges_is_told_so_with_the_speeds():
    from harness.airframes.envelope import EnvelopeError, _Trim, search

    def trim(v: float) -> _Trim:  # the paraglider's: NaN accelerations at 8-10 m/s, no convergence elsewhere
        return _Trim(v, False, "", 0.5, 0.0, nan=8 <= v <= 10)

    with pytest.raises(EnvelopeError) as err:
        search(trim, name="glider", altitude_m=150.0, resolution_mps=0.05, floor_mps=5.0)
    assert "JSBSim's own trim diverged (NaN accelerations) at 8-10 m/s and converged nowhere else" in str(err.value)
    with pytest.raises(EnvelopeError) as err:
        search(lambda v: _Trim(v, False, "", 0.5, 0.0), name="glider", altitude_m=150.0, resolution_mps=0.05)
    assert "NaN" not in str(err.value)


def test_a_pistons_governor_at_its_fine_stop_gives_way_to_the_coarse_stop(tmp_path):
    (tmp_path / "Engines").mkdir()
    (tmp_path / "Engines" / "propHS139v.xml").write_text(  # the B17's
        "<propeller><minpitch>12</minpitch><maxpitch>30</maxpitch><minrpm>1400</minrpm><maxrpm>1700</maxrpm>"
        "</propeller>", encoding="utf-8")
    root = ET.fromstring("<fdm_config><propulsion><engine file='R-1820-97'><thruster file='propHS139v'/></engine>"
                         "</propulsion></fdm_config>")
    found = find_levers(root, tmp_path, None, ["piston"])
    assert found.fine_deg == (12.0,) and found.coarse_deg == (30.0,)
    text = "\n".join(levers_block(found, 30.0, "at the governor's 12 deg, its fine stop at full power"))
    assert "propeller_blade_deg: 30   # constant-speed propHS139v.xml" in text and "its coarse stop" in text
    assert "its fine stop, the propeller lever" in "\n".join(levers_block(found, 12.0, "at 27 deg it trimmed nowhere"))
