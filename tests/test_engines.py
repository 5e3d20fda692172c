"""Engines and their start from the declaration (``propulsion:`` of aircraft.yaml), on real
JSBSim models: the jsbsim package's piston J3Cub started by ``set_running`` in a temporary
root, the same Cub declared as an electric motor (the spin-up the adapter had hard-coded fails
on it, by name), two engines each given the throttle, and the shipped Zagi's spin-up held to a
floor it cannot reach. And a failed trim names its axis, speed, configuration and a remedy."""

from __future__ import annotations

import math

import pytest
from _jsbsim_models import PACKAGE_AIRCRAFT, ROOT, cub, shipped_copy

from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.engines import model_engines
from harness.backends.jsbsim import JSBSimBackend
from harness.backends.trim_axes import failed_axis, what_to_try
from harness.core.aircraft import AircraftError, load_aircraft

CUB_LIMITS = Limits(math.radians(30), math.radians(15), 20.0, 40.0)


def _ic(v_mps: float, alt_m: float = 150.0) -> InitialConditions:
    return InitialConditions(52.0, 21.0, alt_m, 0.0, v_mps)


def test_set_running_starts_the_j3cubs_piston_engine_and_it_trims(tmp_path):
    cub(tmp_path)
    b = JSBSimBackend(aircraft="j3cub", root_dir=tmp_path)
    assert b.get_property(jp.engine_running(0)) == 1.0
    assert b.get_property(jp.PROPELLER_RPM) > 500.0  # turning under power, not windmilling from rest
    rep = b.initialize(_ic(25.0), CUB_LIMITS)
    assert rep.ok, rep.message
    assert 0.0 < rep.throttle < 1.0 and rep.axis == ""


def test_the_cub_declared_as_a_spun_up_motor_fails_naming_the_engine_and_the_remedy(tmp_path):
    """The adapter's old hard-coded start (0.5 throttle for 3 s, > 1000 rpm) on a piston engine:
    without set-running it never turns, and the message says which engine and what to try."""
    cub(tmp_path, propulsion="propulsion: {engines: [electric]}")
    with pytest.raises(RuntimeError) as err:
        JSBSimBackend(aircraft="j3cub", root_dir=tmp_path)
    text = str(err.value)
    assert "engine 0 (electric) at 0 rpm" in text and "min_rpm 1000" in text
    assert "method: set_running" in text and "\n" not in text


def test_a_piston_engine_declared_with_spin_up_is_refused_in_one_line(tmp_path):
    cub(tmp_path, propulsion="propulsion: {engines: [piston], start: {method: spin_up}}")
    with pytest.raises(AircraftError, match=r"propulsion\.start\.method: .*piston engine needs method: set_running"):
        load_aircraft("j3cub", tmp_path)


def test_every_engine_gets_the_start_throttle_and_the_trims(tmp_path):
    cub(tmp_path, second_engine_feed=0,
        propulsion="propulsion: {engines: [piston, piston], start: {method: set_running, throttle: 0.3}}")
    b = JSBSimBackend(aircraft="j3cub", root_dir=tmp_path)
    # after the start, before any trim: JSBSim's default throttle is 0, the declaration's 0.3
    assert [b.get_property(jp.throttle_cmd(i)) for i in (0, 1)] == [0.3, 0.3]
    assert all(b.get_property(jp.engine_running(i)) == 1.0 for i in (0, 1))
    rep = b.initialize(_ic(25.0), CUB_LIMITS)
    assert rep.ok, rep.message
    assert b.get_property(jp.throttle_cmd(1)) == pytest.approx(rep.throttle)


def test_a_declared_engine_count_the_model_does_not_have_is_refused(tmp_path):
    cub(tmp_path, propulsion="propulsion: {engines: [piston, piston], start: {method: set_running}}")
    with pytest.raises(ValueError, match=r"declares 2 engine\(s\).*its model has 1"):
        JSBSimBackend(aircraft="j3cub", root_dir=tmp_path)


def test_the_zagis_spin_up_is_checked_against_the_declared_floor(tmp_path):
    """Opposite data for the default start: the Zagi spins up (about 7000 rpm, so the default
    1000 passes); declared to need 20000 rpm, the same spin-up is refused with its rpm."""
    shipped_copy(tmp_path, "zagi", "propulsion: {start: {min_rpm: 20000}}\n")
    with pytest.raises(RuntimeError, match=r"engine 0 \(electric\) at \d+ rpm after spin_up at throttle 0.5 for 3 s"):
        JSBSimBackend(aircraft="zagi", root_dir=tmp_path)
    assert JSBSimBackend(aircraft="zagi").get_property(jp.PROPELLER_RPM) > 1000.0


def test_model_engines_reads_kind_and_count_from_the_xml():
    root = PACKAGE_AIRCRAFT.parent
    assert model_engines(PACKAGE_AIRCRAFT / "J3Cub" / "J3Cub.xml", root) == ("piston",)
    assert model_engines(PACKAGE_AIRCRAFT / "c310" / "c310.xml", root) == ("piston", "piston")
    assert model_engines(PACKAGE_AIRCRAFT / "737" / "737.xml", root) == ("turbine", "turbine")
    zagi = load_aircraft("zagi")
    assert model_engines(ROOT / "aircraft" / "zagi" / "zagi.xml", ROOT) == zagi.propulsion.engines


@pytest.mark.parametrize("v_mps, axis", [(30.0, "udot/throttle"), (7.0, "wdot/alpha")])
def test_a_failed_trim_names_the_axis_the_speed_the_configuration_and_a_remedy(zagi, paper_limits, v_mps, axis):
    """The Zagi trims level from about 9.5 to 24 m/s (its envelope): at 30 m/s full throttle
    cannot hold the speed, at 7 m/s no alpha gives the lift."""
    rep = zagi.initialize(_ic(v_mps), paper_limits)
    assert not rep.ok and rep.axis == axis
    assert f"{axis} would not trim at {v_mps:g} m/s, 150 m, longitudinal trim" in rep.message
    assert what_to_try(axis) in rep.message and "\n" not in rep.message
    assert "its envelope: 9.22-24.03 m/s at 150 m, aircraft/zagi/aircraft.yaml" in rep.message


def test_failed_axis_reads_jsbsims_words():
    assert failed_axis("Sorry, qdot doesn't appear to be trimmable Trim Failed") == "qdot/elevator"
    assert failed_axis("Trim Failed") == ""
    assert what_to_try("") != what_to_try("udot/throttle") != what_to_try("wdot/alpha")
