"""controller.type in scenarios: the union, its default, its errors, and the adapters."""

import math

import pytest

from baselines import LinearPidGains, PursuitGains, SymmetricApfGains
from harness.backends.base import Limits
from harness.config import ScenarioError, apply_overrides, scenario_from_dict
from harness.controllers import (
    DEFAULT_CONTROLLER,
    AapfPidConfig,
    BaselineLoop,
    LinearPidConfig,
    PursuitConfig,
    SymmetricApfConfig,
    TrackingInput,
    build_controller,
    controller_spec,
    controller_types,
)


def _s(controller):
    return scenario_from_dict({"controller": controller})


CONTROLLER_TYPES = controller_types()
EVERY_TYPE = controller_types(adapters=True)  # the laws, then the adapters (policy)


def test_the_paper_s_controller_comes_first_and_every_controller_module_is_registered():
    from pathlib import Path

    import harness.controllers as pkg

    assert CONTROLLER_TYPES[0] == DEFAULT_CONTROLLER == AapfPidConfig().type
    modules = {p.stem for p in Path(pkg.__file__).parent.glob("*.py")} - {"__init__", "base", "registry"}
    assert modules <= set(EVERY_TYPE)  # each built-in module registers the type of its name
    assert set(EVERY_TYPE) - set(CONTROLLER_TYPES) == {"policy"}  # an adapter: not in controller.type: all


def test_no_type_means_aapf_pid_and_old_mappings_keep_working():
    s = _s({"alpha": 1, "gamma": 2, "x_form": "normalized"})
    assert isinstance(s.controller, AapfPidConfig) and s.controller.type == "aapf_pid"
    assert (s.controller.alpha, s.controller.gamma, s.controller.x_form) == (1.0, 2.0, "normalized")
    assert isinstance(scenario_from_dict({}).controller, AapfPidConfig)
    assert _s({}).controller == AapfPidConfig()


@pytest.mark.parametrize("ctype, cls, gains", [
    ("linear_pid", LinearPidConfig, LinearPidGains()),
    ("symmetric_apf", SymmetricApfConfig, SymmetricApfGains()),
    ("pursuit", PursuitConfig, PursuitGains()),
])
def test_each_type_parses_with_the_defaults_of_its_gains_dataclass(ctype, cls, gains):
    cfg = _s({"type": ctype}).controller
    assert isinstance(cfg, cls)
    assert cfg.gains() == gains


def test_degrees_in_config_radians_in_the_law():
    cfg = _s({"type": "linear_pid", "heading_offset_max_deg": 45}).controller
    assert cfg.gains().heading_offset_max_rad == pytest.approx(math.pi / 4)
    cfg = _s({"type": "pursuit", "heading_lead_max_deg": 30, "i_max_z_deg": 5, "l1_period_s": 10}).controller
    g = cfg.gains()
    assert (g.heading_lead_max_rad, g.i_max_z_rad, g.l1_period_s) == pytest.approx((math.pi / 6, math.radians(5), 10))


@pytest.mark.parametrize("controller, message", [
    ({"type": "pid"}, f"controller.type: must be one of {', '.join(EVERY_TYPE)}, got 'pid'"),
    ({"type": None}, f"controller.type: must be one of {', '.join(EVERY_TYPE)}, got None"),
    ({"type": "linear_pid", "alpha": 1}, "controller.alpha: unknown key"),
    ({"type": "pursuit", "kp_x": -1}, "controller.kp_x: Input should be greater than or equal to 0, got -1"),
    ({"type": "symmetric_apf", "k": 0}, "controller.k: Input should be greater than 0, got 0"),
    ({"type": "linear_pid", "heading_offset_max_deg": 120},
     "controller.heading_offset_max_deg: Input should be less than or equal to 90, got 120"),
    ({"type": "pursuit", "turn_feed_forward": "maybe"}, "controller.turn_feed_forward:"),
    ({"gama": 1}, "controller.gama: unknown key"),
])
def test_errors_are_one_line_naming_the_field_and_value(controller, message):
    with pytest.raises(ScenarioError) as info:
        _s(controller)
    text = str(info.value)
    assert text.startswith(message) and "\n" not in text


def test_override_switches_the_controller_and_round_trips():
    base = {"controller": {"alpha": 10, "gamma": 1}}
    for ctype in CONTROLLER_TYPES:
        s = scenario_from_dict(apply_overrides(base, {"controller": {"type": ctype}}))
        assert s.controller.type == ctype
        again = scenario_from_dict(s.canonical_dict())
        assert again == s and again.hash() == s.hash()
    s = scenario_from_dict(apply_overrides({"controller": {"type": "pursuit"}}, {"controller.l1_period_s": 9}))
    assert s.controller.l1_period_s == 9.0


def test_aapf_pid_canonical_form_unchanged():
    """Scenario hashes (and sweep run ids) of existing AAPF-PID scenarios do not move."""
    d = _s({"alpha": 10}).canonical_dict()["controller"]
    # the escapes (docs/equations.md section 10) at their defaults are left out of the dump
    escapes = {"airspeed_command", "x_integral_reset", "lateral_speed_limit_mps", "heading_offset_limit_deg",
               "wind_correction", "wind_filter_s", "pitch_reference", "flight_path_filter_s",
               "climb_feed_forward"}
    assert d["type"] == "aapf_pid" and set(d) == set(AapfPidConfig.model_fields) - escapes


@pytest.mark.parametrize("ctype", CONTROLLER_TYPES)
def test_built_controller_logs_the_terms_it_names(ctype):
    loop = build_controller(_s({"type": ctype}).controller)
    loop.reset()
    cmd = loop.update(TrackingInput((5.0, 2.0, -1.0), (0.5, -0.2, 0.0), 15.0, 0.0, (14.0, 1.0, 0.0), 15.0, 0.025,
                                    0.0, 0.0))
    # numbers the log packs as doubles: floats, or bools for the AAPF's two zone flags (1.0/0.0)
    assert len(cmd.terms) == len(loop.term_names) and all(isinstance(v, (float, bool)) for v in cmd.terms)
    assert all(isinstance(v, float) for v, n in zip(cmd.terms, loop.term_names, strict=True)
               if n not in ("term_accel_zone", "term_clamp_active"))
    assert all(n.startswith("term_") for n in loop.term_names)
    assert cmd.heading_offset_rad > 0 and cmd.pitch_rad < 0 and cmd.airspeed_mps > 15.0


@pytest.mark.parametrize("ctype", [t for t in CONTROLLER_TYPES if isinstance(controller_spec(t).build, type)
                                   and issubclass(controller_spec(t).build, BaselineLoop)])
def test_baselines_clamp_to_the_limits_they_are_given(ctype):
    lim = Limits(roll_limit_rad=math.radians(20), pitch_limit_rad=math.radians(8), airspeed_min_mps=12.0,
                 airspeed_max_mps=17.0)
    loop = build_controller(_s({"type": ctype}).controller, lim)
    up = loop.update(TrackingInput((60.0, 0.0, 60.0), (0.0, 0.0, 0.0), 15.0, 0.0, (15.0, 0.0, 0.0), 15.0, 0.025,
                                     0.0, 0.0))
    slow = loop.update(TrackingInput((-8.0, 0.0, 0.0), (0.0, 0.0, 0.0), 15.0, 0.0, (15.0, 0.0, 0.0), 15.0, 0.025,
                                       0.0, 0.0))
    down = loop.update(TrackingInput((0.0, 0.0, -60.0), (0.0, 0.0, 0.0), 15.0, 0.0, (15.0, 0.0, 0.0), 15.0, 0.025,
                                       0.0, 0.0))
    assert up.airspeed_mps == 17.0 and up.pitch_rad == pytest.approx(math.radians(8))
    assert slow.airspeed_mps == 12.0 and down.pitch_rad == pytest.approx(-math.radians(8))
