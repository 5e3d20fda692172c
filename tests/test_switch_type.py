"""``--set controller.type=X`` (and ``backend.type``) on every shipped scenario, in sweep grids
and in tune files: the new type starts from its own defaults, the old type's keys from the file
are dropped with one note, and every other key given for the mapping applies to the new type."""

from __future__ import annotations

from pathlib import Path

import pytest

from harness.backends import backend_spec, backend_types, parse_backend
from harness.cli.run import listing, paper_note
from harness.config import apply_overrides, load_scenario, read_yaml
from harness.controllers import controller_spec, controller_types, parse_controller
from harness.core.aircraft import aircraft_names, load_aircraft
from harness.metrics.keys import all_figures, console_keys, is_summary_key, summary_keys, unit_of
from harness.sweep import SweepError, expand, run_notes, sweep_from_dict

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_every_controller_type_flies_from_its_own_defaults_on_every_scenario(path):
    for ctype in controller_types():
        notes: list[str] = []
        s = load_scenario(path, [("controller.type", ctype)], notes)
        own = load_scenario(path).controller
        if ctype == own.type:
            assert s.controller == own and notes == []  # the same type: nothing dropped
        else:
            assert s.controller == parse_controller({"type": ctype})
            raw = read_yaml(path)
            keys = set(raw.get("controller") or {}) - {"type"}
            key_notes = [n for n in notes if "keys" in n]
            assert len(key_notes) == bool(keys)
            for k in keys:  # the note names every key it dropped
                assert k in key_notes[0]
            assert s.expect == {} and s.expect_for == {}  # the bounds were the file's controller's
            assert len(notes) == len(key_notes) + bool(raw.get("expect") or raw.get("expect_for"))
    for btype in backend_types():
        s = load_scenario(path, [("backend.type", btype)])
        assert s.backend == parse_backend({"type": btype})


def test_keys_given_with_the_switch_apply_to_the_new_type_whatever_their_order():
    path = ROOT / "scenarios" / "lateral.yaml"
    a = load_scenario(path, [("controller.type", "linear_pid"), ("controller.kp_y", 1.5)])
    b = load_scenario(path, [("controller.kp_y", 1.5), ("controller.type", "linear_pid")])
    assert a.controller == b.controller == parse_controller({"type": "linear_pid", "kp_y": 1.5})
    notes: list[str] = []
    load_scenario(path, [("controller.type", "pursuit")], notes)
    assert notes[:1] == ["controller.type: aapf_pid -> pursuit: dropped aapf_pid's keys x_form, alpha, beta, gamma, "
                     "epsilon, delta_iy, delta_iz, delta_dy, delta_dz (pursuit starts from its own defaults)"]


def test_a_controller_switch_drops_the_bounds_measured_with_the_old_controller():
    """The bounds of lateral.yaml are the AAPF-PID's: another controller's run would fail them
    (exit 1) for flying another law, not for flying worse. As an aircraft switch drops
    ``expect``, a controller switch drops ``expect`` and ``expect_for`` (the other aircraft's
    bounds are the AAPF-PID's too)."""
    path = ROOT / "scenarios" / "lateral.yaml"
    own = load_scenario(path)
    assert own.expect and own.expect_for  # the file has both
    notes: list[str] = []
    s = load_scenario(path, [("controller.type", "pursuit")], notes)
    assert s.expect == {} and s.expect_for == {} and s.expectations == {}
    assert notes[-1] == ("controller.type: aapf_pid -> pursuit: the bounds of expect and expect_for are "
                         "aapf_pid's: no bounds apply")
    # bounds an override gives are asked for: kept, and so is the other kind left unnamed
    s = load_scenario(path, [("controller.type", "pursuit"), ("expect.rms_error_y_m", {"max": 3})])
    assert set(s.expect) == set(own.expect) and s.expect["rms_error_y_m"].max == 3 and s.expect_for == {}
    s = load_scenario(path, [("expect_for", {"zagi": {"rms_error_y_m": {"max": 4}}}), ("controller.type", "pursuit")])
    assert s.expect == {} and list(s.expect_for) == ["zagi"]
    # the same type, or a switch there and back, flies the file's controller: its bounds stay
    for overrides in ([("controller.type", "aapf_pid")],
                      [("controller.type", "pursuit"), ("controller.type", "aapf_pid")]):
        s = load_scenario(path, overrides)
        assert (s.expect, s.expect_for) == (own.expect, own.expect_for)
    # a whole controller mapping is not a switch of the type: it names its own gains
    s = load_scenario(path, [("controller", {"type": "linear_pid"})])
    assert s.expect == own.expect
    # and the switch to another aircraft drops expect only, as before
    s = load_scenario(path, [("aircraft", "ultrastick25e")])
    assert s.expect == own.expect and s.expectations == own.expect_for["ultrastick25e"]


def test_an_alias_of_the_same_backend_drops_nothing():
    raw = {"backend": {"type": "point_mass", "roll_tau_s": 0.2}}
    notes: list[str] = []
    assert apply_overrides(raw, [("backend.type", "fake")], notes)["backend"] == {"type": "fake", "roll_tau_s": 0.2}
    assert notes == []
    out = apply_overrides(raw, [("backend.type", "jsbsim")], notes)
    assert out["backend"] == {"type": "jsbsim"} and "dropped point_mass's keys roll_tau_s" in notes[0]


def test_a_type_that_is_not_a_dispatched_mapping_is_set_as_it_is():
    raw = {"leader": {"type": "virtual", "north_m": 5.0}, "gusts": []}
    out = apply_overrides(raw, [("leader.type", "aircraft")])
    assert out["leader"] == {"type": "aircraft", "north_m": 5.0}  # the leader's keys are both types'


def test_an_override_of_one_follower_leaves_the_others_that_share_a_yaml_alias():
    """formation_v.yaml gives every follower the same ``*aapf`` mapping: one override, one follower."""
    path = ROOT / "scenarios" / "formation_v.yaml"
    s = load_scenario(path, [("followers.0.controller.gamma", 2.5)])
    assert s.followers[0].controller.gamma == 2.5
    assert all(f.controller.gamma != 2.5 for f in s.followers[1:]) and s.controller.gamma != 2.5
    s = load_scenario(path, [("followers.1.controller.type", "linear_pid")])
    assert [f.controller.type for f in s.followers] == ["aapf_pid", "linear_pid"] + ["aapf_pid"] * (
        len(s.followers) - 2)


def test_the_paper_note_follows_the_scenario_that_flies_not_the_override_strings():
    path = ROOT / "scenarios" / "lateral.yaml"

    def note(overrides=(), p=path):
        return paper_note(p, load_scenario(p, list(overrides)), "limit_cycle")  # a regime that is not tracking

    assert note() is not None
    assert paper_note(path, load_scenario(path), "tracking") is None  # a run that tracks needs no note
    assert note([("controller.gamma", 1)]) is not None  # the file's own value
    assert note([("controller", read_yaml(path)["controller"])]) is not None
    assert note([("controller.gamma", 2)]) is None
    assert note([("controller", {"type": "linear_pid"})]) is None
    assert note([("controller.type", "linear_pid")]) is None
    assert note([("backend.type", "point_mass")]) is None  # not the aircraft
    assert note(p=ROOT / "scenarios" / "tuned_lateral.yaml") is None


def test_a_sweep_grid_over_every_registered_controller_type(tmp_path):
    base = ROOT / "scenarios" / "lateral.yaml"
    sw = sweep_from_dict({"base": str(base), "grid": {"controller.type": "all"}})
    runs = expand(sw)
    assert [r.scenario.controller.type for r in runs] == list(controller_types())
    assert [r.params for r in runs] == [{"controller.type": c} for c in controller_types()]
    notes = run_notes(runs)
    assert len(notes) == 2 * (len(controller_types()) - 1)  # per other type: its keys, then the bounds
    assert sum("dropped aapf_pid's keys" in n for n in notes) == len(controller_types()) - 1
    assert [r.scenario.expect != {} for r in runs] == [c == "aapf_pid" for c in controller_types()]
    # A list works the same; a key given in `set` applies to every type that has it.
    sw = sweep_from_dict({"base": str(base), "set": {"controller.error_rate": "difference"},
                          "grid": {"controller.type": ["aapf_pid", "linear_pid"]}})
    runs = expand(sw)
    assert [r.scenario.controller.error_rate for r in runs] == ["difference"] * 2
    assert runs[0].scenario.controller.gamma == 1.0  # aapf_pid keeps the file's gains


@pytest.mark.parametrize(("grid", "message"), [
    ({"seed": "all"}, "seed: 'all' (every registered type) needs the type of a controller or backend"),
    ({"controller.gamma": "all"}, "controller.gamma: 'all'"),
])
def test_all_is_only_for_a_registered_type(grid, message):
    with pytest.raises(SweepError, match=message.replace("(", r"\(").replace(")", r"\)")):
        sweep_from_dict({"base": str(ROOT / "scenarios" / "lateral.yaml"), "grid": grid})


def test_backend_type_all_in_a_grid():
    sw = sweep_from_dict({"base": str(ROOT / "scenarios" / "lateral.yaml"), "grid": {"backend.type": "all"}})
    assert [r.scenario.backend.type for r in expand(sw)] == list(backend_types())


def test_list_prints_every_registered_name_with_its_summary():
    lines = listing("controllers").splitlines()
    assert [ln.split()[0] for ln in lines] == list(controller_types(adapters=True))
    assert controller_types(adapters=True)[-1] == "policy" and "policy" not in controller_types()
    for ln, name in zip(lines, controller_types(adapters=True), strict=True):
        assert ln.endswith(controller_spec(name).summary)
    lines = listing("backends").splitlines()
    assert [ln.split()[0] for ln in lines] == list(backend_types())
    assert all(backend_spec(n).summary in ln for ln, n in zip(lines, backend_types(), strict=True))
    lines = listing("aircraft").splitlines()
    assert [ln.split()[0] for ln in lines] == list(aircraft_names())
    assert all(ln.endswith(load_aircraft(n).description) for ln, n in zip(lines, aircraft_names(), strict=True))


def test_summary_keys_are_recognised_for_any_number_of_gust_changes():
    assert is_summary_key("settling_time_y_s_e12") and unit_of("settling_time_y_s_e12") == "s"
    assert summary_keys(12) >= {"overshoot_x_m_e12"}
    assert all(is_summary_key(k) for k in summary_keys(3))
    for bad in ("overshoot_w_m_e1", "overshoot_x_m_e0", "rms_error_x_m_extra", "nope"):
        assert not is_summary_key(bad) and unit_of(bad) == ""


def test_the_console_order_is_the_declared_order_of_the_figures():
    figures = all_figures()  # the table's, then any plug-in metric's
    marked = [f for f in figures if f.console]
    keys = console_keys()
    assert keys == tuple(k for f in marked for k in f.keys(0, f.console_axes))
    positions = [next(i for i, f in enumerate(figures) if f.matches(k)) for k in keys]
    assert positions == sorted(positions)
    assert "max_overshoot_z_m" not in keys and "max_overshoot_y_m" in keys


def test_aapf_run_flies_the_switched_type_and_says_once_what_it_dropped(tmp_path, capsys):
    import json

    from harness.cli.run import main

    out = tmp_path / "run"
    code = main([str(ROOT / "scenarios" / "lateral.yaml"), "--set", "controller.type=linear_pid",
                 "--set", "controller.kp_y=1.5", "--set", "backend.type=point_mass", "--no-plots", "--out", str(out)])
    cap = capsys.readouterr()
    assert code == 0, cap.err
    notes = [ln for ln in cap.err.splitlines() if "note:" in ln]
    assert len(notes) == 2 and notes[0].startswith("aapf-run: note: controller.type: aapf_pid -> linear_pid: dropped")
    assert notes[1].endswith("the bounds of expect and expect_for are aapf_pid's: no bounds apply")
    assert "paper's gains" not in cap.out
    controller = json.loads((out / "summary.json").read_text())["scenario"]["controller"]
    assert controller["type"] == "linear_pid" and controller["kp_y"] == 1.5
    assert main(["--list", "controllers"]) == 0
    assert capsys.readouterr().out.splitlines()[0].split()[0] == controller_types()[0]
