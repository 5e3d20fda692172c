"""Engines that JSBSim's ``propulsion/set-running`` leaves stopped: the jsbsim package's c182 (a
230 hp piston whose governed propeller sits at its 900 rpm minimum, 80 % of which is the idle
floor below which JSBSim's piston stops) is started by the pilot's sequence the adapter runs for
such an engine (starter, magnetos both, mixture rich, governor at maximum rpm), and the J3Cub,
which set-running starts, never gets the starter (a fake model records every write)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from harness.airframes import fcs_graph, wiring
from harness.airframes.adopt import GENERIC_AUTOPILOT, adopt, declaration_text
from harness.backends import engines, properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend, package_root
from harness.cli.aircraft import main as aircraft
from harness.core.aircraft import DECLARATION, AircraftSpec, Propulsion, Start

ROOT = Path(__file__).resolve().parents[1]


def _adopted(tmp_path: Path, model: str, with_found: bool = False):
    name = f"s_{model.lower()}"
    (tmp_path / "aircraft").mkdir()
    shutil.copytree(ROOT / "aircraft" / "common", tmp_path / "aircraft" / "common")
    folder, found = adopt(name, f"jsbsim:{model}", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    (folder / DECLARATION).write_text(declaration_text(name, f"jsbsim:{model}", folder, found,
                                                       f"Systems/{GENERIC_AUTOPILOT.name}"))
    return (name, found) if with_found else name


def test_the_c182s_engine_that_set_running_leaves_stopped_is_cranked_and_runs(tmp_path):
    name = _adopted(tmp_path, "c182")
    b = JSBSimBackend(aircraft=name, root_dir=tmp_path)
    assert b.get_property(jp.engine_running(0)) == 1.0
    assert b.get_property(jp.PROPELLER_RPM) > 1000.0  # under power, not the starter's crank
    assert b.get_property(jp.START_SWITCHES[0]) == 0.0  # released once it runs


class _Fake:
    """A model whose engines run from the start (``running``) or only once the starter turns."""

    def __init__(self, running: bool) -> None:
        self.values: dict[str, float] = {jp.engine_running(0).name: 1.0 if running else 0.0,
                                         jp.START_SWITCHES[0].name: 0.0}
        self.writes: list[tuple[str, float]] = []

    def model(self) -> engines.Model:
        def set_(p: jp.Prop, v: float) -> None:
            self.writes.append((p.name, v))
            self.values[p.name] = v

        def run() -> None:
            if self.values.get(jp.START_SWITCHES[0].name) == 1.0:
                self.values[jp.engine_running(0).name] = 1.0

        return engines.Model(lambda p: self.values.get(p.name, 0.0), set_, lambda p: p.name in self.values,
                             run, lambda: None)


def _spec() -> AircraftSpec:
    base = AircraftSpec.model_construct()
    return base.model_copy(update={"name": "fake", "propulsion": Propulsion(engines=("piston",),
                                                                            start=Start(method="set_running"))})


def test_an_engine_set_running_starts_is_never_cranked_and_a_stopped_one_is():
    for running, cranked in ((True, False), (False, True)):
        fake = _Fake(running)
        engines.start_engines(fake.model(), _spec(), 0.5)
        starter = [v for p, v in fake.writes if p == jp.START_SWITCHES[0].name]
        assert (starter == [1.0, 0.0]) is cranked and (starter == []) is not cranked, fake.writes
        assert fake.values[jp.engine_running(0).name] == 1.0


def _comp(reads: set[str], writes: set[str]) -> fcs_graph.Component:
    return fcs_graph.Component(where="test", reads=reads, writes=writes)


def test_flightgears_throttle_lever_and_engine_copies_read_as_the_harness_throttle_and_jsbsims():
    wires, _ = wiring.plan([_comp({"fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm"}, set())], 1)
    reads = {"/controls/engines/engine/throttle", "controls/engines/engine[0]/mixture", "/engines/engine/mp-inhg"}
    renames = wiring.flightgear_renames([_comp(reads, {"systems/x"})], wires, 1)
    assert renames["/controls/engines/engine/throttle"] == "aapf/wiring/throttle-cmd-norm-0"
    assert renames["/controls/engines/engine[0]/throttle"] == "aapf/wiring/throttle-cmd-norm-0"
    assert renames["/engines/engine/mp-inhg"] == "propulsion/engine[0]/map-inhg"
    assert renames["controls/engines/engine[0]/mixture"] == "fcs/mixture-cmd-norm[0]"
    text, n = wiring.redirect("<test> /controls/engines/engine[0]/throttle LT 0.25 </test>"
                              "<input>-/engines/engine/mp-inhg</input><output>/engines/engine/mp-inhg-x</output>",
                              wires, renames)
    assert n == 2 and "aapf/wiring/throttle-cmd-norm-0 LT" in text and "-propulsion/engine[0]/map-inhg" in text
    # opposite data: a model that writes the lever itself (its own FlightGear side) keeps it
    assert wiring.flightgear_renames([_comp(reads, {"/controls/engines/engine/throttle"})], wires, 1).get(
        "/controls/engines/engine/throttle") is None
    assert wiring.flightgear_renames([_comp({"fcs/throttle-cmd-norm"}, set())], wires, 1) == {}


def test_properties_only_flightgear_sets_are_declared_zero_in_the_wiring():
    wires, _ = wiring.plan([_comp({"fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm"}, set())], 1)
    text = wiring.wiring_xml(wires, "m", "jsbsim:m", ("/sim/model/pushback/position-norm",))
    assert '<property value="0"> /sim/model/pushback/position-norm </property>' in text
    assert "<property" not in wiring.wiring_xml(wires, "m", "jsbsim:m")


def test_the_boeing314_trims_with_its_blade_at_the_fine_stop_where_the_governors_trims_nowhere(
        tmp_path, monkeypatch, capsys):
    """Its governor at maximum rpm and full throttle sits at the coarse stop (30 deg), where the
    four 1600 hp pistons stop in JSBSim's trim and no speed trims; `new` then holds the fine stop."""
    shutil.copytree(ROOT / "aircraft", tmp_path / "aircraft")
    monkeypatch.setenv("AAPF_ROOT", str(tmp_path))
    assert aircraft(["new", "b314", "--from", "jsbsim:Boeing314"]) == 0
    out = capsys.readouterr().out
    assert "held at 30 deg" in out and "held at 10 deg, its fine stop" in out, out
    decl = yaml.safe_load((tmp_path / "aircraft" / "b314" / "aircraft.yaml").read_text())
    assert decl["propulsion"]["levers"]["propeller_blade_deg"] == 10
    assert decl["envelope"]["min_level_mps"] < 45.0 < 70.0 < decl["envelope"]["max_level_mps"], decl["envelope"]
    assert "its fine stop" in (tmp_path / "aircraft" / "b314" / "aircraft.yaml").read_text()


def test_a_flightgear_only_property_declared_lets_the_l17_trim(tmp_path):
    """L17's flap normaliser reads fcs/flaps-pos-deg, which nothing in bare JSBSim defines (its
    kinematic writes fcs/flap-pos-deg): undeclared, JSBSim stops at its first read."""
    from harness.cli.aircraft_adopt import _declare_flightgear_only

    name, found = _adopted(tmp_path, "L17", with_found=True)
    with pytest.raises(Exception, match="fcs/flaps-pos-deg does not exist"):
        JSBSimBackend(aircraft=name, root_dir=tmp_path)
    folder = tmp_path / "aircraft" / name
    _declare_flightgear_only(name, tmp_path, folder, found, "jsbsim:L17")
    assert found.defaults == ("fcs/flaps-pos-deg",)
    assert '<property value="0"> fcs/flaps-pos-deg </property>' in (folder / "Systems" / "aapf_wiring.xml").read_text()
    assert "declared 0" in (folder / "aircraft.yaml").read_text()
    rep = JSBSimBackend(aircraft=name, root_dir=tmp_path).initialize(
        InitialConditions(52.0, 21.0, 150.0, 0.0, 50.0), Limits(0.5, 0.26, 30.0, 70.0))
    assert rep.ok, rep.message


def test_a_model_that_reads_no_pitch_trim_gets_it_summed_into_its_elevator():
    """JSBSim's trim zeroes qdot with fcs/pitch-trim-cmd-norm; the Wright Flyer's FCS reads none,
    so its elevator sum carries it (opposite data: a model that reads it keeps its own)."""
    untrimmed = [_comp({"fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm"}, {"fcs/elevator-pos-rad"})]
    wires, _ = wiring.plan(untrimmed, 1)
    elevator = next(w for w in wires if w.pilot == "fcs/elevator-cmd-norm")
    assert elevator.trim == "fcs/pitch-trim-cmd-norm"
    assert "<input> fcs/pitch-trim-cmd-norm </input>" in wiring.wiring_xml(wires, "m", "jsbsim:m")
    trimmed = [*untrimmed, _comp({"fcs/pitch-trim-cmd-norm"}, {"fcs/pitch-trim-sum"})]
    assert all(w.trim is None for w in wiring.plan(trimmed, 1)[0])


def test_the_wright_flyer_trims_once_its_elevator_carries_the_pitch_trim(tmp_path):
    name = _adopted(tmp_path, "wrightFlyer1903")
    rep = JSBSimBackend(aircraft=name, root_dir=tmp_path).initialize(
        InitialConditions(52.0, 21.0, 150.0, 0.0, 15.7), Limits(0.5, 0.26, 10.0, 20.0))
    assert rep.ok and -1.0 < rep.elevator_norm < 0.0, rep.message


def test_the_dr1_trims_with_its_flightgear_only_properties_declared_and_its_pitch_trim_wired(tmp_path):
    """The Dr.1's pushback system reads /sim/model/pushback/* and /gear/gear/wow (FlightGear's),
    and its pitch-trim input is commented out: both fixed, it trims at its 40 m/s cruise."""
    from harness.cli.aircraft_adopt import _declare_flightgear_only

    name, found = _adopted(tmp_path, "dr1", with_found=True)
    _declare_flightgear_only(name, tmp_path, tmp_path / "aircraft" / name, found, "jsbsim:dr1")
    assert "/sim/model/pushback/position-norm" in found.defaults and "/gear/gear/wow" in found.defaults
    rep = JSBSimBackend(aircraft=name, root_dir=tmp_path).initialize(
        InitialConditions(52.0, 21.0, 150.0, 0.0, 40.0), Limits(0.5, 0.26, 25.0, 55.0))
    assert rep.ok and 0.0 < rep.throttle < 1.0, rep.message


def test_a_throttle_command_computed_from_flightgears_lever_becomes_the_throttle_position():
    """The fokker50's engine control writes fcs/throttle-cmd-norm[i] = multiplier x FlightGear's
    lever: adopted, it reads the throttle sum and writes the throttle position (JSBSim's trim
    writes the command); a component that writes the command from anything else is left alone."""
    flight = _comp({"fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm"}, set())
    schedule = _comp({"fcs/eec-throttle-multiplier", "/controls/engines/engine/throttle"}, {"fcs/throttle-cmd-norm"})
    wires, _ = wiring.plan([flight, schedule], 1)
    throttle = next(w for w in wires if w.pilot == "fcs/throttle-cmd-norm")
    assert throttle.schedule == "fcs/throttle-pos-norm[0]" and throttle.writes is None
    renames = wiring.flightgear_renames([flight, schedule], wires, 1)
    text, _ = wiring.redirect("<fcs_function name='x'><function><product><property> fcs/eec-throttle-multiplier"
                              " </property><property> /controls/engines/engine/throttle </property></product>"
                              "</function><output>fcs/throttle-cmd-norm[0]</output></fcs_function>", wires, renames)
    assert "<property> aapf/wiring/throttle-cmd-norm-0 </property>" in text
    assert "<output>fcs/throttle-pos-norm[0]</output>" in text
    other = _comp({"systems/autothrottle"}, {"fcs/throttle-cmd-norm"})
    assert all(w.schedule is None for w in wiring.plan([flight, other], 1)[0])
