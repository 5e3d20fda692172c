"""Adopting a JSBSim model (harness/airframes/adopt.py, wiring.py, fcs_graph.py; `aapf-aircraft new`):
the wiring's text transform on hand-made inputs, the J3Cub of the jsbsim package copied and wired
(the autopilot's command on its surfaces in the same frame, on the real model), and the refusals."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from harness.airframes import fcs_graph, wiring
from harness.airframes.adopt import GENERIC_AUTOPILOT, AdoptError, adopt

ROOT = Path(__file__).resolve().parents[1]
WIRES = [wiring.Wire("fcs/aileron-cmd-norm", "aapf/aileron-cmd-norm", "aapf/wiring/aileron-cmd-norm", -1, 1),
         wiring.Wire("fcs/throttle-cmd-norm", "aapf/throttle-cmd-norm", "aapf/wiring/throttle-cmd-norm-0", 0, 1)]


def test_redirect_rewrites_the_reads_only():
    text = """<system name="x"><channel name="x">
  <!-- fcs/aileron-cmd-norm in a comment stays -->
  <summer name="fcs/aileron-cmd-norm-filtered">
    <input> -fcs/aileron-cmd-norm </input>
    <input>fcs/throttle-cmd-norm[0]</input>
    <input>fcs/throttle-cmd-norm[1]</input>
    <output>fcs/other</output>
  </summer>
  <switch name="s"><default value="fcs/aileron-cmd-norm"/>
    <test value="fcs/throttle-cmd-norm"> fcs/aileron-cmd-norm GT 0.5 </test></switch>
  <fcs_function name="f"><function><property>fcs/aileron-cmd-norm-x</property></function></fcs_function>
  <pure_gain name="fcs/aileron-cmd-norm"><input>fcs/x</input></pure_gain>
</channel></system>"""
    out, n = wiring.redirect(text, WIRES)
    # read: the negated input, throttle [0], the default, the test's value and its condition (5);
    # kept: the comment, a component's name, throttle [1] and a longer name
    assert n == 5
    assert "<input> -aapf/wiring/aileron-cmd-norm </input>" in out
    assert "<input>aapf/wiring/throttle-cmd-norm-0</input>" in out
    assert "<input>fcs/throttle-cmd-norm[1]</input>" in out
    assert '<default value="aapf/wiring/aileron-cmd-norm"/>' in out
    assert '<test value="aapf/wiring/throttle-cmd-norm-0"> aapf/wiring/aileron-cmd-norm GT 0.5 </test>' in out
    assert "<!-- fcs/aileron-cmd-norm in a comment stays -->" in out
    assert 'name="fcs/aileron-cmd-norm-filtered"' in out and "fcs/aileron-cmd-norm-x" in out
    assert '<pure_gain name="fcs/aileron-cmd-norm">' in out


def test_a_component_that_passes_the_pilot_command_through_keeps_reading_it():
    """A model's own autopilot that writes the pilot throttle (Short_S23's auto-boost: the pilot's
    value while disengaged) must read the pilot's, not the sum, or each frame would add the
    autopilot's increment to the pilot command again; its other reads are redirected."""
    text = """<system name="x"><channel name="x">
  <switch name="auto-boost/throttle-cmd-norm[0]">
   <default value="fcs/throttle-cmd-norm[0]"/>
   <test value="auto-boost/throttle-cmd[0]"> fcs/aileron-cmd-norm GT 0.0 </test>
   <output>fcs/throttle-cmd-norm[0]</output>
  </switch>
  <summer name="other"><input>fcs/throttle-cmd-norm[0]</input></summer>
</channel></system>"""
    out, n = wiring.redirect(text, WIRES)
    assert n == 2
    assert '<default value="fcs/throttle-cmd-norm[0]"/>' in out and "<output>fcs/throttle-cmd-norm[0]</output>" in out
    assert "aapf/wiring/aileron-cmd-norm GT 0.0" in out
    assert '<summer name="other"><input>aapf/wiring/throttle-cmd-norm-0</input></summer>' in out


def test_component_names_become_jsbsims_properties():
    assert fcs_graph.component_property("Roll Trim Sum") == "fcs/roll-trim-sum"
    assert fcs_graph.component_property(" aapf/x[0] ") == "aapf/x"


@pytest.fixture(scope="module")
def cub(tmp_path_factory):
    """The J3Cub of the jsbsim package adopted as 'cub' into a fresh aircraft/ folder."""
    from harness.backends.jsbsim import package_root

    base = tmp_path_factory.mktemp("root")
    (base / "aircraft").mkdir()
    folder, found = adopt("cub", "jsbsim:J3Cub", base / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    return folder, found


def test_the_cub_is_copied_and_wired(cub):
    from harness.backends.jsbsim import package_root

    folder, found = cub
    source = package_root() / "aircraft" / "J3Cub"
    names = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*.xml"))
    assert names == ["Engines/CM7445 MCCauley.xml", "Engines/Continental A-65-8.xml",
                     "Systems/Conventional Controls.xml", "Systems/aapf_wiring.xml",
                     "Systems/generic_autopilot.xml", "cub.xml"]
    assert (folder / "Systems/generic_autopilot.xml").read_bytes() == (ROOT / GENERIC_AUTOPILOT).read_bytes()
    # the Cub's FCS reads its three pilot commands once each (its trim summers): those three lines change
    old = (source / "Systems/Conventional Controls.xml").read_text().splitlines()
    new = (folder / "Systems/Conventional Controls.xml").read_text().splitlines()
    changed = [(a.strip(), b.strip()) for a, b in zip(old, new, strict=True) if a != b]
    assert changed == [(f"<input>fcs/{a}-cmd-norm</input>", f"<input>aapf/wiring/{a}-cmd-norm</input>")
                       for a in ("elevator", "aileron", "rudder")]
    assert found.redirected == 3
    model = fcs_graph.load_model(folder / "cub.xml")
    assert [w for w, _ in model.sections][:3] == ["Systems/generic_autopilot.xml", "Systems/aapf_wiring.xml",
                                                  "Systems/Conventional Controls.xml"]
    comps = model.components()
    # no FCS throttle: the wiring's
    assert "fcs/throttle-pos-norm" in fcs_graph.reached(comps, "aapf/throttle-cmd-norm")
    assert found.surfaces == {"aileron": "fcs/left-aileron-pos-rad", "elevator": "fcs/elevator-pos-rad",
                              "rudder": "fcs/rudder-pos-rad"}
    assert found.full_rad == {"aileron": 0.31, "elevator": 0.14, "rudder": 0.52}  # its aerosurface_scale ranges
    assert found.stop_rad == {}  # its trim summers clip at +-1: each surface reaches its range
    assert found.engines == [("Continental A-65-8", "piston")]


def test_the_autopilots_command_reaches_the_cubs_surfaces_in_the_same_frame(cub):
    """On the real model: after each step, each surface is the Cub's own law (its clip and its
    aerosurface_scale range) applied to pilot + autopilot, and the throttle is pilot + autopilot."""
    import jsbsim

    folder, _ = cub
    fdm = jsbsim.FGFDMExec(str(folder.parent.parent), None)
    fdm.set_debug_level(0)
    assert fdm.load_model("cub")
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 3000.0, 80.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["fcs/aileron-cmd-norm"], fdm["fcs/elevator-cmd-norm"], fdm["fcs/throttle-cmd-norm"] = 0.2, -0.1, 0.6
    fdm["aapf/engage"], fdm["aapf/heading-setpoint-deg"], fdm["aapf/pitch-setpoint-deg"] = 1.0, 60.0, 5.0
    fdm["aapf/airspeed-setpoint-mps"] = 26.0
    seen = set()
    for _ in range(40):
        fdm.run()
        ail, elev, thr = fdm["aapf/aileron-cmd-norm"], fdm["aapf/elevator-cmd-norm"], fdm["aapf/throttle-cmd-norm"]
        seen |= {round(ail, 3) != 0, round(elev, 3) != 0, round(thr, 3) != 0}
        clip = lambda x, lo=-1.0: max(lo, min(1.0, x))  # noqa: E731
        assert fdm["fcs/left-aileron-pos-rad"] == pytest.approx(0.31 * clip(0.2 + ail), abs=1e-9)
        assert fdm["fcs/right-aileron-pos-rad"] == pytest.approx(-0.31 * clip(0.2 + ail), abs=1e-9)
        assert fdm["fcs/elevator-pos-rad"] == pytest.approx(
            0.14 * clip(clip(-0.1 + elev) + fdm["fcs/pitch-trim-cmd-norm"]), abs=1e-9)
        assert fdm["fcs/throttle-pos-norm"] == pytest.approx(clip(0.6 + thr, 0.0), abs=1e-9)
    assert seen == {True}  # the autopilot did command every axis


def test_a_model_by_path_brings_the_packages_shared_files_along(tmp_path):
    """The c172x by its folder: its engine and two of its systems are in the package's shared
    engine/ and systems/ folders; they come into Engines/ and Systems/, where JSBSim looks first,
    and its own autopilot file (c172ap.xml) reads pilot + autopilot like its FCS."""
    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    folder, found = adopt("c172", str(package_root() / "aircraft" / "c172x"), tmp_path / "aircraft",
                          package_root(), ROOT / GENERIC_AUTOPILOT)
    names = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*.xml"))
    assert names == ["Engines/eng_io320.xml", "Engines/prop_75in2f.xml", "Systems/Autopilot.xml",
                     "Systems/GNCUtilities.xml", "Systems/aapf_wiring.xml", "Systems/generic_autopilot.xml",
                     "c172.xml", "c172ap.xml"]
    assert not (package_root() / "aircraft" / "c172x" / "Systems").exists()  # they were shared
    model = fcs_graph.load_model(folder / "c172.xml")  # no package root: the copy stands alone
    assert model.missing == [] and found.engines == [("eng_io320", "piston")]
    comps = [c for c in model.components() if c.where != "Systems/generic_autopilot.xml"]
    for pilot in ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm"):
        assert [c.where for c in fcs_graph.readers(comps, pilot)] == ["Systems/aapf_wiring.xml"], pilot


def test_every_engines_throttle_is_pilot_plus_autopilot(tmp_path):
    """The twin-piston c310: one sum per engine, each writing its engine's throttle position (its
    FCS writes none); on the real model each is its own pilot throttle plus the autopilot's."""
    import jsbsim

    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    folder, found = adopt("twin", "jsbsim:c310", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    assert [k for _, k in found.engines] == ["piston", "piston"]
    comps = fcs_graph.load_model(folder / "twin.xml").components()
    assert {"fcs/throttle-pos-norm", "fcs/throttle-pos-norm[1]"} <= fcs_graph.reached(comps, "aapf/throttle-cmd-norm")
    fdm = jsbsim.FGFDMExec(str(tmp_path), None)
    fdm.set_debug_level(0)
    assert fdm.load_model("twin")
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 5000.0, 150.0
    fdm.run_ic()
    fdm["fcs/throttle-cmd-norm[0]"], fdm["fcs/throttle-cmd-norm[1]"] = 0.3, 0.4
    fdm["aapf/engage"], fdm["aapf/airspeed-min-mps"], fdm["aapf/airspeed-max-mps"] = 1.0, 1.0, 100.0
    fdm["aapf/airspeed-setpoint-mps"] = 47.0  # above the 45.7 m/s it flies: the autopilot adds throttle
    for _ in range(10):
        fdm.run()
        ap = fdm["aapf/throttle-cmd-norm"]
        assert fdm["fcs/throttle-pos-norm[0]"] == pytest.approx(min(1.0, max(0.0, 0.3 + ap)), abs=1e-9)
        assert fdm["fcs/throttle-pos-norm[1]"] == pytest.approx(min(1.0, max(0.0, 0.4 + ap)), abs=1e-9)
    assert ap > 0.1


@pytest.mark.parametrize("source, needle", [
    ("jsbsim:J3Cubb", "--from: no model 'J3Cubb' in the jsbsim package (did you mean J3Cub"),
    ("jsbsim:ball", "cannot wire ball.xml: no component of its flight controls reads fcs/aileron-cmd-norm"),
    ("jsbsim:SGS", "cannot wire SGS.xml: no <engine> in its <propulsion>"),
    ("{tmp}/nothing.xml", "--from: no such model file"),
])
def test_a_model_that_cannot_be_adopted_is_refused_and_nothing_is_written(tmp_path, source, needle):
    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    with pytest.raises(AdoptError) as err:
        adopt("x", source.format(tmp=tmp_path), tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    assert needle in str(err.value) and "\n" not in str(err.value)
    assert list((tmp_path / "aircraft").iterdir()) == []
def _project_copy(tmp_path: Path) -> Path:
    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    return root


@pytest.mark.parametrize("argv, needle", [
    (["new", "zagi", "--from", "jsbsim:J3Cub"], "NAME: aircraft/zagi exists already"),
    (["new", "common", "--from", "jsbsim:J3Cub"], "NAME: a folder name"),
    (["new", "a/b", "--from", "jsbsim:J3Cub"], "NAME: a folder name"),
    (["new", "cub", "--from", "jsbsim:NoSuchModel"], "--from: no model 'NoSuchModel'"),
    (["new", "cub", "--from", "jsbsim:ball"], "cannot wire ball.xml"),
    (["check", "nosuch"], "NAME: no such aircraft"),
])
def test_the_cli_refuses_in_one_line(tmp_path, monkeypatch, capsys, argv, needle):
    from harness.cli.aircraft import main

    root = _project_copy(tmp_path)
    monkeypatch.setenv("AAPF_ROOT", str(root))
    before = sorted(p.name for p in (root / "aircraft").iterdir())
    assert main(argv) == 2
    out = capsys.readouterr()
    assert out.err.startswith("aapf-aircraft: error: ") and needle in out.err and out.err.count("\n") == 1, out.err
    assert sorted(p.name for p in (root / "aircraft").iterdir()) == before


def test_new_interrupted_while_it_trims_leaves_nothing(tmp_path, monkeypatch, capsys):
    """`new` builds the aircraft in a staging folder and moves it into aircraft/ last: a Ctrl-C
    during the envelope's trims (the longest part) leaves aircraft/ as it was."""
    import harness.airframes.envelope as envelope
    from harness.cli.aircraft import main

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    root = _project_copy(tmp_path)
    monkeypatch.setenv("AAPF_ROOT", str(root))
    monkeypatch.setattr(envelope, "find_envelope", interrupted)
    before = sorted(p.name for p in (root / "aircraft").iterdir())
    assert main(["new", "cub", "--from", "jsbsim:J3Cub"]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert sorted(p.name for p in (root / "aircraft").iterdir()) == before


def test_new_without_an_envelope_says_so_and_check_lists_it(tmp_path, monkeypatch, capsys):
    import harness.airframes.envelope as envelope
    from harness.cli.aircraft import main

    def nowhere(*args, **kwargs):
        raise envelope.EnvelopeError("cub trims level nowhere at 150 m: wdot/alpha at 1-100 m/s")

    root = _project_copy(tmp_path)
    monkeypatch.setenv("AAPF_ROOT", str(root))
    monkeypatch.setattr(envelope, "find_envelope", nowhere)
    assert main(["new", "cub", "--from", "jsbsim:J3Cub"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no envelope found: cub trims level nowhere" in err
    assert "aircraft/cub/ written without one" in err
    assert (root / "aircraft" / "cub" / "cub.xml").is_file()
    assert main(["check", "cub"]) == 1
    assert "envelope: none declared in aircraft/cub/aircraft.yaml" in capsys.readouterr().err


def test_a_models_own_pass_through_of_the_pilot_throttle_does_not_integrate_the_autopilot(tmp_path):
    """On the real Short_S23 (its take-off autopilot's switches write each pilot throttle, passing
    it through while disengaged): with the generic autopilot adding throttle, the pilot commands
    stay where they were set and each engine gets pilot + autopilot."""
    import jsbsim

    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    adopt("s23", "jsbsim:Short_S23", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    fdm = jsbsim.FGFDMExec(str(tmp_path), None)
    fdm.set_debug_level(0)
    assert fdm.load_model("s23")
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 5000.0, 150.0
    fdm.run_ic()
    for i in range(4):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 0.3
    fdm["aapf/engage"], fdm["aapf/airspeed-min-mps"], fdm["aapf/airspeed-max-mps"] = 1.0, 1.0, 100.0
    fdm["aapf/airspeed-setpoint-mps"] = 46.0  # just above its 45.7 m/s: a small, unsaturated increment
    for _ in range(60):
        fdm.run()
        ap = fdm["aapf/throttle-cmd-norm"]
        for i in range(4):
            assert fdm[f"fcs/throttle-cmd-norm[{i}]"] == pytest.approx(0.3, abs=1e-12)
            assert fdm[f"fcs/throttle-pos-norm[{i}]"] == pytest.approx(min(1.0, max(0.0, 0.3 + ap)), abs=1e-9)
    assert 0.0 < ap < 0.7


def test_a_models_own_ap_autopilot_stays_beside_the_harness_namespace(tmp_path):
    """The c172x has its own autopilot (c172ap.xml, JSBSim's systems/Autopilot.xml) in ``ap/*``,
    writing ``ap/throttle-cmd-norm`` among others. Adopted, it stays in place with every ``ap/*``
    line as shipped; on the real model the harness's properties (the catalog's, the generic
    autopilot's, the wiring's) all lie under ``aapf/``, the model's under ``ap/``, and the
    generic autopilot's throttle increment moves the throttle while the model's own stays put."""
    import re

    import jsbsim

    from harness.backends import properties as P
    from harness.backends.jsbsim import package_root

    source = package_root() / "aircraft" / "c172x"
    (tmp_path / "aircraft").mkdir()
    folder, _ = adopt("c172", "jsbsim:c172x", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)

    def ap_lines(text: str) -> list[str]:
        return [line for line in text.splitlines() if re.search(r"(?<![\w/.-])ap/", line)]

    for own, copy in (("c172ap.xml", "c172ap.xml"), ("../../systems/Autopilot.xml", "Systems/Autopilot.xml")):
        shipped = ap_lines((source / own).read_text(encoding="utf-8"))
        assert shipped and ap_lines((folder / copy).read_text(encoding="utf-8")) == shipped, own
    for harness_file in ("generic_autopilot.xml", "aapf_wiring.xml"):
        assert ap_lines((folder / "Systems" / harness_file).read_text(encoding="utf-8")) == [], harness_file

    fdm = jsbsim.FGFDMExec(str(tmp_path), None)
    fdm.set_debug_level(0)
    assert fdm.load_model("c172")
    leaves = [line.split(" ")[0] for line in fdm.query_property_catalog("/").splitlines()]
    tree = {"/".join(leaf.split("/")[:k]) for leaf in leaves for k in range(2, leaf.count("/") + 2)}
    model_names = {n for n in tree if n.startswith("ap/")}
    harness_names = {n for n in tree if n.startswith("aapf/")}
    assert {"ap/throttle-cmd-norm", "ap/heading_hold", "ap/roll-pid-kp"} <= model_names
    catalog = [p.name for p in vars(P).values() if isinstance(p, P.Prop)]
    catalog += [p.name for p in vars(P.GENERIC_AP).values() if isinstance(p, P.Prop)]
    catalog += [p.name for p in P.RUDDER_ONLY + P.GENERIC_ELEVONS]
    assert {n for n in catalog if n.split("/")[0] in ("ap", "aapf")} <= harness_names
    assert P.wired_name("fcs/throttle-cmd-norm", 0) in harness_names
    # the one leaf name both autopilots use is two nodes, one in each namespace
    shared = {n.split("/", 1)[1] for n in model_names} & {n.split("/", 1)[1] for n in harness_names}
    assert shared == {"throttle-cmd-norm"} and not model_names & harness_names
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 3000.0, 150.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["fcs/throttle-cmd-norm"] = 0.4
    own_throttle = fdm["ap/throttle-cmd-norm"]
    fdm[P.AP_ENGAGE.name], fdm[P.AP_AIRSPEED_MIN.name], fdm[P.AP_AIRSPEED_MAX.name] = 1.0, 1.0, 100.0
    fdm[P.AP_AIRSPEED_SETPOINT.name] = 60.0  # far above its 45.7 m/s: the generic autopilot adds throttle
    for _ in range(20):
        fdm.run()
    assert fdm[P.AP_THROTTLE_CMD.name] > 0.1
    assert fdm["ap/throttle-cmd-norm"] == own_throttle
    assert fdm["fcs/throttle-pos-norm"] == pytest.approx(min(1.0, 0.4 + fdm[P.AP_THROTTLE_CMD.name]), abs=1e-9)


def _chain(*parts: str) -> list:
    import xml.etree.ElementTree as ET

    text = f'<system name="x"><channel name="x">{"".join(parts)}</channel></system>'
    return list(fcs_graph.components(ET.fromstring(text), "x"))


CMD_SUM = ("<summer name='Rudder Command Sum'><input>aapf/rudder-cmd-norm</input><input>fcs/yaw-trim</input>"
           "<clipto><min>-{c}</min><max>{c}</max></clipto></summer>")
SCALE = ("<aerosurface_scale name='Rudder Control'><input>fcs/rudder-command-sum</input>"
         "<range><min>-0.35</min><max>0.35</max></range><output>fcs/rudder-pos-rad</output></aerosurface_scale>")


def test_a_clip_before_the_scale_bounds_the_scales_input():
    # the Camel's and B17's yaw channel: the command clipped at +-0.35, then scaled to +-0.35 rad
    bound, why = fcs_graph.command_bound(_chain(CMD_SUM.format(c=0.35), SCALE), "fcs/rudder-command-sum",
                                         "aapf/rudder-cmd-norm")
    assert bound == pytest.approx(0.35) and "'Rudder Command Sum' at +-0.35" in why
    # the clip at +-1 of a trim summer (c172p, J3Cub) bounds nothing the command does not
    assert fcs_graph.command_bound(_chain(CMD_SUM.format(c=1), SCALE), "fcs/rudder-command-sum",
                                   "aapf/rudder-cmd-norm") == (1.0, "")


def test_a_gain_before_a_clip_reaches_it_sooner():
    gain = "<pure_gain name='fcs/half'><input>aapf/rudder-cmd-norm</input><gain>0.5</gain></pure_gain>"
    clip = ("<summer name='fcs/rudder-command-sum'><input>fcs/half</input>"
            "<clipto><min>-0.4</min><max>0.4</max></clipto></summer>")
    # gain then clip: 0.5 at full command, the clip at 0.4 holds it
    assert fcs_graph.command_bound(_chain(gain, clip), "fcs/rudder-command-sum", "aapf/rudder-cmd-norm")[0] == 0.4
    # gain then a clip beyond its reach: the gain's 0.5, and no clip named
    wide = clip.replace("0.4", "0.6")
    assert fcs_graph.command_bound(_chain(gain, wide), "fcs/rudder-command-sum", "aapf/rudder-cmd-norm") == (0.5, "")
    # through a function the bound is not read
    fn = ("<fcs_function name='fcs/rudder-command-sum'><function><product><property>aapf/rudder-cmd-norm</property>"
          "<value>0.2</value></product></function></fcs_function>")
    assert fcs_graph.command_bound(_chain(fn), "fcs/rudder-command-sum", "aapf/rudder-cmd-norm")[0] == float("inf")


def test_the_camels_rudder_stops_at_the_clip_before_its_scale(tmp_path):
    from harness.backends.jsbsim import package_root

    (tmp_path / "aircraft").mkdir()
    _, found = adopt("camel", "jsbsim:Camel", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    # 0.35 rad per unit command, but the command is clipped at 0.35 first: 7 deg at the stop
    assert found.full_rad["rudder"] == 0.35
    assert found.stop_rad == {"rudder": pytest.approx(0.1225)}
    assert "0.1225 rad at its stop" in found.how["rudder_full"]
