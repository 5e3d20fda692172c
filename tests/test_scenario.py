"""Scenario validation: every bad input is one line naming the field and the value."""

import textwrap

import pytest

from harness.config import ScenarioError, apply_overrides, load_scenario, parse_override, scenario_from_dict
from harness.controllers import controller_types


def _err(data) -> str:
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(data)
    msg = str(info.value)
    assert "\n" not in msg
    return msg


def test_defaults_are_the_paper_settings():
    s = scenario_from_dict({})
    lim = s.limits
    assert (lim.roll_deg, lim.pitch_deg, lim.airspeed_min_mps, lim.airspeed_max_mps) == (30, 15, 10, 20)
    assert s.sim_rate_hz == 120 and s.controller_rate_hz == 40 and s.steps_per_update == 3
    assert s.n_updates == 4001  # 100 s at 40 Hz, both ends included


@pytest.mark.parametrize(
    "data,field,value",
    [
        ({"duration_s": -5}, "duration_s", "-5"),
        ({"duraton_s": 5}, "duraton_s", "unknown key"),
        ({"controller": {"gama": 1}}, "controller.gama", "unknown key"),
        ({"controller": {"gamma": -1}}, "controller.gamma", "-1"),
        ({"controller": {"gamma": "lots"}}, "controller.gamma", "'lots'"),
        ({"controller": {"x_form": "weird"}}, "controller.x_form", "'weird'"),
        ({"controller_rate_hz": 50}, "controller_rate_hz", "50"),
        ({"uav": {"airspeed_mps": 25}}, "uav.airspeed_mps", "25"),
        ({"limits": {"airspeed_min_mps": 20, "airspeed_max_mps": 10}}, "limits", "20"),
        ({"gusts": [{"direction": "tailwind", "amplitude_mps": 8, "start_s": 10}]}, "gusts.0.amplitude_mps", "8"),
        ({"gusts": [{"direction": "sideways", "amplitude_mps": 1, "start_s": 10}]}, "gusts.0.direction", "'sideways'"),
        ({"gusts": [{"direction": "tailwind", "amplitude_mps": 1, "start_s": 10, "reverse_s": 5}]}, "gusts.0", "5"),
        ({"gusts": [{"direction": "tailwind", "amplitude_mps": 1, "start_s": 500}]}, "gusts.0.start_s", "500"),
        ({"leader": {"segments": [{"type": "loop", "duration_s": 3}]}}, "leader.segments.0", "loop"),
        ({"leader": {"segments": [{"type": "turn", "duration_s": 3, "course_rate_deg_s": 0}]}},
         "leader.segments.0.course_rate_deg_s", "0"),
        ({"aircraft": "no_such_plane"}, "aircraft", "'no_such_plane'"),
        ({"expect": {"rms_error_q_m": {"max": 1}}}, "expect.rms_error_q_m", "rms_error_q_m"),
        ({"duration_s": float("nan")}, "duration_s", "nan"),
    ],
)
def test_bad_input_names_field_and_value(data, field, value):
    msg = _err(data)
    assert msg.startswith(field), msg
    assert value in msg, msg



@pytest.mark.parametrize("data,message", [
    ({"limits": {"airspeed_min_mps": 20, "airspeed_max_mps": 10}},
     "limits.airspeed_min_mps: must be below airspeed_max_mps (10), got 20.0"),
    ({"gusts": [{"direction": "tailwind", "amplitude_mps": 1, "start_s": 10, "reverse_s": 5}]},
     "gusts.0.reverse_s: must come after start_s (10), got 5.0"),
    ({"gusts": [{"direction_ned": [0, 0, 0], "amplitude_mps": 1, "start_s": 10}]},
     "gusts.0.direction_ned: must not be zero, got [0.0, 0.0, 0.0]"),
    ({"controller": {"type": "pid"}},
     f"controller.type: must be one of {', '.join(controller_types(adapters=True))}, got 'pid'"),
])
def test_a_nested_validator_names_the_dotted_field_and_its_value_once(data, message):
    assert _err(data) == message

def test_malformed_yaml_is_one_line(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("duration_s: [1, 2\nname: x\n")
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    assert "malformed YAML" in str(info.value) and "line" in str(info.value)
    with pytest.raises(ScenarioError, match="no such file"):
        load_scenario(tmp_path / "missing.yaml")
    p.write_text("- a list\n- not a mapping\n")
    with pytest.raises(ScenarioError, match="mapping"):
        load_scenario(p)


def test_yaml_tags_are_not_executed(tmp_path):
    p = tmp_path / "evil.yaml"
    p.write_text("name: !!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(ScenarioError, match="malformed YAML"):
        load_scenario(p)


def test_overrides_by_dotted_path(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(textwrap.dedent("""
        controller: {gamma: 1}
        gusts:
          - {direction: tailwind, amplitude_mps: 3, start_s: 50}
    """))
    s = load_scenario(p, [parse_override("controller.gamma=10"), parse_override("gusts.0.amplitude_mps=2"),
                          parse_override("controller.x_form=normalized")])
    assert s.controller.gamma == 10.0 and s.gusts[0].amplitude_mps == 2.0
    assert s.controller.x_form == "normalized"
    assert s.name == "s"
    with pytest.raises(ScenarioError, match=r"^controller\.gama: unknown key"):
        load_scenario(p, [parse_override("controller.gama=10")])
    with pytest.raises(ScenarioError, match="index out of range"):
        load_scenario(p, [parse_override("gusts.3.amplitude_mps=2")])
    with pytest.raises(ScenarioError, match="KEY=VALUE"):
        parse_override("controller.gamma")


def test_override_does_not_touch_the_input():
    raw = {"controller": {"gamma": 1}}
    out = apply_overrides(raw, {"controller.gamma": 5})
    assert raw["controller"]["gamma"] == 1 and out["controller"]["gamma"] == 5


def test_scenario_is_frozen_and_hash_is_stable():
    a, b = scenario_from_dict({"duration_s": 10}), scenario_from_dict({"duration_s": 10.0})
    assert a.hash() == b.hash()
    assert a.hash() != scenario_from_dict({"duration_s": 11}).hash()
    with pytest.raises(Exception):  # noqa: B017 - the test pins that assignment fails, not how
        a.duration_s = 3  # type: ignore[misc]
