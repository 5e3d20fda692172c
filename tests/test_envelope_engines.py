"""What `aapf-aircraft new` does to the engines of a model whose envelope a plain trim cannot find:
a propeller file's unitless diameter read as it was meant (harness/airframes/engine_files.py)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from harness.airframes.engine_files import PROPELLER_MAX_FT, mended_propeller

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
