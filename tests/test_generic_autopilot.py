"""The generic autopilot (aircraft/common/generic_autopilot.xml) and the declaration key
``autopilot.settings``: the file meets the contract on both shipped airframes, the settings are
validated and written before the trim, and the autopilot flies closed-loop steps on the real
JSBSim model (a copy of the Ultra Stick flying it instead of its own) within stated bounds."""

from __future__ import annotations

import math
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from harness.airframes.contract import HARNESS_WRITES, contract_problems
from harness.airframes.generic_autopilot import (
    SYSTEM_FILE,
    canonical_path,
    copy_is_current,
    copy_with_generic_autopilot,
    declared_defaults,
)
from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend
from harness.core.aircraft import AircraftError, load_aircraft

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import generic_autopilot as bench  # noqa: E402  (benchmarks/generic_autopilot.py: the settings and the verdict rule)
from step_responses import StepResult  # noqa: E402

sys.path.remove(str(ROOT / "benchmarks"))

LIMITS = Limits(math.radians(30.0), math.radians(15.0), 10.0, 20.0)
IC = InitialConditions(52.0, 21.0, 300.0, 0.0, 15.0)


def _prop(name: str) -> jp.Prop:
    return jp.Prop(name, "")


@pytest.fixture(scope="module")
def stick_root(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("generic")
    copy_with_generic_autopilot("ultrastick25e", root, bench.ULTRASTICK_SETTINGS)
    return root


@pytest.mark.parametrize("name", ["zagi", "ultrastick25e"])
def test_a_copy_flying_it_meets_the_contract_and_holds_the_canonical_file(tmp_path, name):
    folder = copy_with_generic_autopilot(name, tmp_path, bench.SETTINGS[name])
    assert contract_problems(folder) == []
    assert copy_is_current(folder, ROOT)
    assert load_aircraft(name, tmp_path).autopilot.file == SYSTEM_FILE
    (folder / SYSTEM_FILE).write_text((folder / SYSTEM_FILE).read_text() + "\n")
    assert not copy_is_current(folder, ROOT)


def test_every_setting_of_the_benchmark_is_a_declared_property_and_the_interface_has_the_shipped_names():
    defaults = declared_defaults()
    for settings in bench.SETTINGS.values():
        assert set(settings) <= set(defaults)
    # the same names as the shipped autopilots for the same role: every tunable either declares
    shipped = set(load_aircraft("zagi").autopilot.tunable) | set(load_aircraft("ultrastick25e").autopilot.tunable)
    assert shipped <= set(defaults), shipped - set(defaults)
    assert defaults["aapf/engage"] == 0.0 and defaults["aapf/has-rudder"] == 0.0


def test_the_shipped_aircraft_have_no_settings():
    # an empty autopilot.settings writes nothing: the shipped runs stay byte-identical
    assert load_aircraft("zagi").autopilot.settings == {}
    assert load_aircraft("ultrastick25e").autopilot.settings == {}


@pytest.mark.parametrize(("settings", "field"), [
    ({"aapf/roll-kp": "fast"}, "aapf/roll-kp"),
    ({"aapf/roll-kp": float("nan")}, "aapf/roll-kp"),
    ({"aapf/roll kp": 1.0}, "settings"),
])
def test_bad_settings_are_one_line_naming_the_field(tmp_path, settings, field):
    folder = tmp_path / "aircraft" / "zagi"
    shutil.copytree(ROOT / "aircraft" / "zagi", folder)
    data = yaml.safe_load((folder / "aircraft.yaml").read_text())
    data["autopilot"]["settings"] = settings
    (folder / "aircraft.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(AircraftError) as err:
        load_aircraft("zagi", tmp_path)
    assert "\n" not in str(err.value) and field in str(err.value) and "settings" in str(err.value)


def test_a_setting_the_autopilot_does_not_declare_is_a_contract_problem(tmp_path):
    copied = copy_with_generic_autopilot("zagi", tmp_path / "a", {"aapf/roll-kp": 1.1})
    folder = tmp_path / "aircraft" / "zagi"  # a fresh folder: declarations are cached by path
    shutil.copytree(copied, folder)
    text = (folder / "aircraft.yaml").read_text().replace("aapf/roll-kp: 1.1", "aapf/roll-kpp: 1.1")
    (folder / "aircraft.yaml").write_text(text)
    assert contract_problems(folder) == [
        f"autopilot {SYSTEM_FILE}: does not declare aapf/roll-kpp (autopilot.settings of aircraft.yaml)"]
    with pytest.raises(ValueError, match="aapf/roll-kpp"):
        copy_with_generic_autopilot("zagi", tmp_path / "b", {"aapf/roll-kpp": 1.0})
    assert not (tmp_path / "b").exists()  # refused before anything is written


def test_settings_are_in_force_from_the_trim_on(tmp_path):
    copy_with_generic_autopilot("zagi", tmp_path, {**bench.ZAGI_SETTINGS, "aapf/roll-kp": 0.77})
    b = JSBSimBackend(aircraft="zagi", root_dir=tmp_path)
    assert b.get_property(_prop("aapf/roll-kp")) == 0.77  # written on load, before spin-up and trim
    assert b.initialize(IC, LIMITS).ok
    assert b.get_property(_prop("aapf/roll-kp")) == 0.77
    assert declared_defaults()["aapf/sideslip-to-roll-gain"] == 0.0  # a setting that differs from the file's default
    assert b.get_property(_prop("aapf/sideslip-to-roll-gain")) == 1.0


def _fly(b: JSBSimBackend, seconds: float, record: tuple[str, ...] = ()) -> dict[str, list[float]]:
    hist: dict[str, list[float]] = {k: [] for k in ("t", "heading_deg", "roll_deg", "beta_deg", *record)}
    for _ in range(int(round(seconds / b.dt_s))):
        b.step()
        s = b.state()
        hist["t"].append(s.time_s)
        hist["heading_deg"].append(math.degrees(s.heading_rad))
        hist["roll_deg"].append(math.degrees(s.roll_rad))
        hist["beta_deg"].append(math.degrees(s.beta_rad))
        for name in record:
            hist[name].append(b.get_property(_prop(name)))
    return hist


def test_the_generic_autopilot_turns_the_ultra_stick_45_deg_within_the_bank_limits_pace(stick_root):
    # Bounds: at the 30 deg bank limit a coordinated turn at 15 m/s runs at g tan(30 deg)/V =
    # 21.6 deg/s, so 45 deg take at least 2.1 s once banked (the roll-in at the 2 rad/s
    # bank-command rate adds 0.26 s): inside the 3 deg band no sooner than 1.8 s after the
    # step, and by 3.0 s (the own autopilot: 2.2 s); no overshoot beyond 0.5 deg, the bank
    # inside the limit + 1 deg, sideslip (turn coordination) under 4 deg.
    b = JSBSimBackend(aircraft="ultrastick25e", root_dir=stick_root)
    rep = b.initialize(IC, LIMITS)
    assert rep.ok, rep.message
    b.set_setpoints(heading_rad=math.radians(45.0), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
    h = _fly(b, 5.0, ("aapf/rudder-cmd-norm", "aapf/aileron-cmd-norm", "aapf/elevator-cmd-norm",
                      "aapf/elevon-left-cmd-norm", "aapf/elevon-right-cmd-norm"))
    err = [hd - 45.0 for hd in h["heading_deg"]]
    outside = [t for t, e in zip(h["t"], err, strict=True) if abs(e) > 3.0]
    assert 1.8 <= outside[-1] <= 3.0, outside[-1]
    assert max(err) < 0.5 and abs(err[-1]) < 0.5
    assert max(abs(r) for r in h["roll_deg"]) < 31.0
    assert max(abs(x) for x in h["beta_deg"]) < 4.0
    assert max(abs(x) for x in h["aapf/rudder-cmd-norm"]) > 0.01  # the rudder works with aapf/has-rudder = 1
    # elevon mixing: left = elevator + aileron, right = elevator - aileron, at every frame
    for e, a, left, right in zip(h["aapf/elevator-cmd-norm"], h["aapf/aileron-cmd-norm"],
                                 h["aapf/elevon-left-cmd-norm"], h["aapf/elevon-right-cmd-norm"], strict=True):
        assert left == pytest.approx(e + a, abs=1e-12) and right == pytest.approx(e - a, abs=1e-12)


def test_the_generic_autopilot_holds_pitch_and_airspeed_steps_on_the_ultra_stick(stick_root):
    # Pitch +5 deg from the trim: the pitch loop's omega_n of 23 rad/s at zeta 0.7 (its design,
    # docs/aircraft_design.md) settles in about 4/(zeta omega_n) = 0.25 s: inside 1 deg by 0.6 s,
    # overshoot under 1.5 deg. Airspeed 15 -> 18 m/s: the PI's crossover of 2.6 rad/s: inside
    # 0.5 m/s by 2.5 s, overshoot under 0.3 m/s; the pitch held meanwhile within 1 deg.
    b = JSBSimBackend(aircraft="ultrastick25e", root_dir=stick_root)
    rep = b.initialize(IC, LIMITS)
    target = rep.pitch_rad + math.radians(5.0)
    b.set_setpoints(heading_rad=0.0, pitch_rad=target, airspeed_mps=15.0)
    t, err = [], []
    for _ in range(int(2.0 / b.dt_s)):
        b.step()
        s = b.state()
        t.append(s.time_s)
        err.append(math.degrees(s.pitch_rad - target))
    assert [tt for tt, e in zip(t, err, strict=True) if abs(e) > 1.0][-1] <= 0.6
    assert max(err) < 1.5
    rep = b.initialize(IC, LIMITS)
    b.set_setpoints(heading_rad=0.0, pitch_rad=rep.pitch_rad, airspeed_mps=18.0)
    t, err, pitch = [], [], []
    for _ in range(int(4.0 / b.dt_s)):
        b.step()
        s = b.state()
        t.append(s.time_s)
        err.append(s.airspeed_mps - 18.0)
        pitch.append(math.degrees(s.pitch_rad - rep.pitch_rad))
    assert [tt for tt, e in zip(t, err, strict=True) if abs(e) > 0.5][-1] <= 2.5
    assert max(err) < 0.3 and max(abs(x) for x in pitch) < 1.0


def test_without_the_rudder_switch_the_rudder_stays_neutral_and_the_sideslip_grows(tmp_path, stick_root):
    copy_with_generic_autopilot("ultrastick25e", tmp_path, {**bench.ULTRASTICK_SETTINGS, "aapf/has-rudder": 0.0})
    sideslip = {}
    for label, root in (("off", tmp_path), ("on", stick_root)):
        b = JSBSimBackend(aircraft="ultrastick25e", root_dir=root)
        rep = b.initialize(IC, LIMITS)
        b.set_setpoints(heading_rad=math.radians(45.0), pitch_rad=rep.pitch_rad, airspeed_mps=15.0)
        h = _fly(b, 3.0, ("aapf/rudder-cmd-norm",))
        if label == "off":
            assert set(h["aapf/rudder-cmd-norm"]) == {0.0}
        sideslip[label] = max(abs(x) for x in h["beta_deg"])
    assert sideslip["off"] > 1.5 * sideslip["on"], sideslip


def test_disengaged_every_output_is_zero_and_the_integrators_reset(stick_root):
    b = JSBSimBackend(aircraft="ultrastick25e", root_dir=stick_root)
    rep = b.initialize(IC, LIMITS)
    b.set_setpoints(heading_rad=math.radians(90.0), pitch_rad=rep.pitch_rad + 0.05, airspeed_mps=17.0)
    _fly(b, 1.0)
    outputs = ("aapf/aileron-cmd-norm", "aapf/elevator-cmd-norm", "aapf/rudder-cmd-norm", "aapf/throttle-cmd-norm")
    assert all(abs(b.get_property(_prop(n))) > 1e-4 for n in outputs)
    assert abs(b.get_property(_prop("aapf/airspeed-int-norm"))) > 1e-4
    b.set_property(jp.AP_ENGAGE, 0.0)
    b.step()
    for n in (*outputs, "aapf/roll-int-rad", "aapf/pitch-int-rad", "aapf/airspeed-int-norm", "aapf/sideslip-int-rad"):
        assert b.get_property(_prop(n)) == 0.0, n


def _unmixed_zagi(root: Path) -> Path:
    """A generic-autopilot copy of the Zagi whose FCS does not mix the autopilot's commands: its
    elevon summers take aapf/elevon-left/right-cmd-norm (x 0.7854 rad, the elevon's deflection),
    the aileron and elevator summers only the pilot and trim commands."""
    folder = copy_with_generic_autopilot(
        "zagi", root, {**bench.ZAGI_SETTINGS, "aapf/aileron-full-rad": 0.7854, "aapf/elevator-full-rad": 0.7854})
    model = folder / "zagi.xml"
    text = model.read_text()
    def gain(side: str) -> str:
        return (f'<pure_gain name="fcs/ap-elevon-{side}-rad"> <input> aapf/elevon-{side}-cmd-norm </input> '
                "<gain> 0.7854 </gain> </pure_gain>")

    def summer(side: str) -> str:
        return f'<summer name="fcs/elevon-{side}-cmd-rad">'

    for old, new in (
        ("<input> aapf/elevator-cmd-norm </input>", ""),
        ("<input> aapf/aileron-cmd-norm </input>", ""),
        (summer("left"), gain("left") + gain("right") + summer("left") + " <input> fcs/ap-elevon-left-rad </input>"),
        (summer("right"), summer("right") + " <input> fcs/ap-elevon-right-rad </input>"),
    ):
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    model.write_text(text)
    return folder


def test_a_flying_wing_that_does_not_mix_flies_the_elevon_outputs_as_the_mixing_one(tmp_path):
    # The same elevon deflections by either wiring (aileron and elevator rad summed per elevon), so
    # away from saturation the two copies fly the same 45 deg turn; without the elevon commands
    # the unmixed copy would not turn at all.
    unmixed = _unmixed_zagi(tmp_path / "unmixed")
    assert contract_problems(unmixed) == []
    copy_with_generic_autopilot("zagi", tmp_path / "mixed", bench.ZAGI_SETTINGS)
    flown = {}
    for label in ("mixed", "unmixed"):
        b = JSBSimBackend(aircraft="zagi", root_dir=tmp_path / label)
        rep = b.initialize(IC, LIMITS)
        assert rep.ok, rep.message
        b.set_setpoints(heading_rad=math.radians(45.0), pitch_rad=rep.pitch_rad + 0.03, airspeed_mps=15.0)
        flown[label] = _fly(b, 5.0)
    assert flown["unmixed"]["heading_deg"][-1] > 40.0
    # and the turn itself, within the Zagi's pace: its bank-command rate limit (0.8 rad/s) takes
    # 0.65 s to the 30 deg limit, where it turns at g tan(30 deg)/V = 21.6 deg/s: inside the 3 deg
    # band no sooner than 2.3 s after the step, and by 4.0 s (its own autopilot: 3.2 s)
    h = flown["mixed"]
    outside = [t for t, hd in zip(h["t"], h["heading_deg"], strict=True) if abs(hd - 45.0) > 3.0]
    assert 2.3 <= outside[-1] <= 4.0, outside[-1]
    assert max(abs(r) for r in h["roll_deg"]) < 31.0
    for key in ("heading_deg", "roll_deg", "beta_deg"):
        diff = max(abs(a - b) for a, b in zip(flown["mixed"][key], flown["unmixed"][key], strict=True))
        assert diff < 1e-3, (key, diff)


def _result(settle_s: float, overshoot: float) -> StepResult:
    return StepResult("c", settle_s, overshoot, 0.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize(("own", "generic", "expected"), [
    ((2.0, 0.0), (3.0, 0.0), "own"),
    ((3.0, 0.0), (2.0, 0.0), "generic"),
    ((2.0, 0.0), (2.05, 0.0), "tie"),
    ((2.0, 1.0), (2.0, 0.0), "generic"),
    ((2.0, 0.0), (2.0, 1.0), "own"),
    ((math.nan, 0.0), (9.0, 0.0), "generic"),
    ((9.0, 0.0), (math.nan, 0.0), "own"),
    ((3.0, 0.0), (2.0, 1.0), "mixed"),
    ((2.0, 1.0), (3.0, 0.0), "mixed"),
    ((3.0, 1.0), (2.0, 0.0), "generic"),
])
def test_the_verdict_rule_follows_the_numbers(own, generic, expected):
    a, b = _result(*own), _result(*generic)
    assert bench.better(a, b) == expected
    text = bench.verdict("x", "its gains", [("step A", a, b), ("step B", a, a)])
    assert "does as well as the own autopilot in " + ("2" if expected == "tie" else "1") in text
    assert ("worse in 1 (step A)" in text) == (expected == "own")
    assert ("better in 1 (step A)" in text) == (expected == "generic")
    assert ("the reverse, in 1 (step A)" in text) == (expected == "mixed")


def test_the_largest_difference_is_found_and_never_settling_is_infinite():
    a, b = _result(2.0, 0.5), _result(2.0, 0.75)
    assert bench.largest_difference([("s", a, a), ("t", a, b)]) == (0.25, "overshoot", "t")
    assert bench.largest_difference([("s", a, a)]) == (0.0, "none", "none")
    assert bench.largest_difference([("s", a, _result(math.nan, 0.5))])[0] == math.inf
    assert bench.largest_difference([("s", _result(math.nan, 0.5), _result(math.nan, 0.5))])[0] == 0.0


def test_the_canonical_file_is_where_the_docs_say():
    assert canonical_path(ROOT) == ROOT / "aircraft" / "common" / "generic_autopilot.xml"
    assert "aircraft/common/generic_autopilot.xml" in (ROOT / "docs" / "aircraft.md").read_text()


def test_every_property_of_the_file_is_documented_with_its_default():
    docs = (ROOT / "docs" / "aircraft_design.md").read_text()
    start = docs.index("### The generic autopilot")
    section = docs[start:docs.index("\n## ", start)]
    rows = [ln for ln in section.splitlines() if ln.startswith("| `aapf/")]
    interface = {p.name for p in HARNESS_WRITES}
    for name, default in declared_defaults().items():
        if name in interface:
            continue  # the interface every autopilot has, documented with the contract
        row = next((r for r in rows if f"`{name}`" in r.split("|")[1]), None)
        assert row is not None, name
        names = [c.strip(" `") for c in row.split("|")[1].split(",")]
        defaults = [float(c) for c in row.split("|")[3].split(",")]  # one value: the same for all
        assert defaults[names.index(name) if len(defaults) > 1 else 0] == default, (name, row)


def test_the_catalogs_generic_properties_and_elevon_commands_are_the_files():
    # the names tune writes (properties.GENERIC_AP) are declared by the file, the elevon
    # commands the contract accepts are computed by it: one rename breaks this, not a flight
    defaults = declared_defaults()
    catalogued = [v for v in vars(jp.GENERIC_AP).values() if isinstance(v, jp.Prop)]
    assert catalogued and all(p.name in defaults for p in catalogued), [p.name for p in catalogued
                                                                        if p.name not in defaults]
    text = canonical_path(ROOT).read_text()
    assert all(f'name="{p.name}"' in text for p in jp.GENERIC_ELEVONS)


def _tables(xml_text: str, component: str) -> list[list[tuple[float, ...]]]:
    root = ET.fromstring(xml_text)
    comp = next(e for e in root.iter("fcs_function") if e.get("name") == component)
    return [[tuple(map(float, ln.split())) for ln in (t.findtext("tableData") or "").splitlines() if ln.strip()]
            for t in comp.iter("table")]


def test_the_ultra_sticks_crossfeed_settings_are_the_least_squares_fit_of_its_tables():
    # The generic file's c + c_lift s (s = 137.8 Pa / qbar) in place of the Ultra Stick's tables over
    # airspeed: fitted to the 10-20 m/s rows at 300 m (ISA density 1.1901 kg/m^3); the settings in
    # benchmarks/generic_autopilot.py are that fit to 4 decimals, and it misses no row by 0.04.
    text = (ROOT / "aircraft" / "ultrastick25e" / "Systems" / "ultrastick25e_autopilot.xml").read_text()
    rho = 1.225 * ((288.15 - 0.0065 * 300.0) / 288.15) ** 4.2559
    names = {"aapf/aileron-ff-rad": ("aileron-ff-beta", "aileron-ff-r"),
             "aapf/rudder-ff-rad": ("rudder-ff-p", "rudder-ff-r")}
    for component, keys in names.items():
        for key, table in zip(keys, _tables(text, component), strict=True):
            v, y = np.array([r for r in table if 10.0 <= r[0] <= 20.0]).T
            s = 137.8 / (0.5 * rho * v**2)
            (c, c_lift), *_ = np.linalg.lstsq(np.c_[np.ones_like(s), s], y, rcond=None)
            assert bench.ULTRASTICK_SETTINGS[f"aapf/{key}-gain"] == pytest.approx(c, abs=1e-4), key
            assert bench.ULTRASTICK_SETTINGS[f"aapf/{key}-lift-gain"] == pytest.approx(c_lift, abs=1e-4), key
            assert max(abs(c + c_lift * s - y)) < 0.04, key
    # the yaw-acceleration crossfeed 0.30528 / (qbar Cn_dr) is k_acc s with k_acc = 0.30528 /
    # (137.8 Pa Cn_dr), Cn_dr of its table at 15 m/s
    (cn_dr,) = _tables(text, "aapf/rudder-ff-accel-rad")
    v, cn = np.array(cn_dr).T
    k_acc = 0.30528 / (137.8 * float(np.interp(15.0, v, cn)))
    assert bench.ULTRASTICK_SETTINGS["aapf/rudder-ff-accel-s2"] == pytest.approx(k_acc, abs=1e-4)
