"""The wiring's inverse of a surface actuator's hysteresis band (harness/airframes/wiring.py):
the band read from the model's XML, and on the real c172x (0.05 rad of elevator hysteresis) a
command smaller than the band moving the surface both ways, as a linear actuator would."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.airframes import fcs_graph, wiring
from harness.airframes.adopt import GENERIC_AUTOPILOT, adopt

ROOT = Path(__file__).resolve().parents[1]

FCS = """<flight_control name="x"><channel name="pitch">
  <summer name="fcs/pitch-trim-sum"><input>fcs/elevator-cmd-norm</input><input>fcs/pitch-trim-cmd-norm</input>
    <clipto><min>-1</min><max>1</max></clipto></summer>
  <aerosurface_scale name="fcs/elevator-control"><input>fcs/pitch-trim-sum</input>
    <range><min>-28</min><max>23</max></range><gain>0.01745</gain></aerosurface_scale>
  <actuator name="fcs/elevator-actuator"><input>fcs/elevator-control</input><lag>60</lag>
    {band}<clipto><min>-0.34</min><max>0.34</max></clipto><output>fcs/elevator-pos-rad</output></actuator>
</channel></flight_control>"""


def _comps(band: str) -> list[fcs_graph.Component]:
    return list(fcs_graph.components(ET.fromstring(FCS.format(band=band)), "x"))


def test_the_band_and_both_sides_of_the_scale_are_read_from_the_model():
    band = wiring.band_of(_comps("<hysteresis_width>0.05</hysteresis_width>"), "fcs/elevator-cmd-norm")
    assert band == wiring.Band(0.05, pytest.approx(23 * 0.01745), pytest.approx(28 * 0.01745))
    # the opposite data: no band, or a band the command does not reach
    assert wiring.band_of(_comps(""), "fcs/elevator-cmd-norm") is None
    assert wiring.band_of(_comps("<hysteresis_width>0.05</hysteresis_width>"), "fcs/aileron-cmd-norm") is None


def test_a_sum_without_a_band_is_the_plain_summer():
    plain = wiring.Wire("fcs/elevator-cmd-norm", "aapf/elevator-cmd-norm", "aapf/wiring/elevator-cmd-norm", -1, 1)
    text = wiring.wiring_xml([plain], "m", "jsbsim:m")
    assert "hysteresis_width" not in text and '<summer name="aapf/wiring/elevator-cmd-norm">' in text
    banded = wiring.Wire(plain.pilot, plain.autopilot, plain.summed, -1, 1, band=wiring.Band(0.05, 0.4, 0.5))
    text = wiring.wiring_xml([banded], "m", "jsbsim:m")
    assert '<fcs_function name="aapf/wiring/elevator-cmd-norm">' in text
    assert "<hysteresis_width> 0.01 </hysteresis_width>" in text  # the play: a tenth of 0.05 rad / 0.5


def test_the_c172x_elevator_follows_a_command_inside_its_band_both_ways(tmp_path):
    """A +0.03 then -0.03 pilot command (0.012-0.015 rad, inside the 0.025 rad half band, which holds
    the bare model's elevator still) moves the wired c172x's elevator up and back by about the
    command times the scale; the bare model's stays put."""
    import jsbsim

    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    adopt("c172", "jsbsim:c172x", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)

    def surface_after(fdm, cmd: str, sequence: list[float]) -> list[float]:
        out = []
        for u in sequence:
            fdm[cmd] = u
            for _ in range(60):  # 0.5 s at 120 Hz: the 60 1/s lag long settled
                fdm.run()
            out.append(fdm["fcs/elevator-pos-rad"])
        return out

    def loaded(root: Path, model: str):
        fdm = jsbsim.FGFDMExec(str(root), None)
        fdm.set_debug_level(0)
        fdm.set_dt(1.0 / 120.0)
        assert fdm.load_model(model)
        fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 3000.0, 150.0
        fdm.run_ic()
        return fdm

    wired = surface_after(loaded(tmp_path, "c172"), "fcs/elevator-cmd-norm", [0.0, 0.03, 0.0, -0.03, 0.0])
    bare = surface_after(loaded(package_root(), "c172x"), "fcs/elevator-cmd-norm", [0.0, 0.03, 0.0, -0.03, 0.0])
    assert max(bare) - min(bare) < 1e-9  # the band swallows every step
    moves = [b - a for a, b in zip(wired, wired[1:])]
    # up 0.03 x 0.401 (the 23 deg side), back, down 0.03 x 0.489, back: each within the play
    # (a tenth of the band, 0.005 rad) of the linear actuator's
    expected = [0.03 * 23 * 0.01745, -0.03 * 23 * 0.01745, -0.03 * 28 * 0.01745, 0.03 * 28 * 0.01745]
    assert moves == pytest.approx(expected, abs=0.005)
