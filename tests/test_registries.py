"""The registries: a new controller and a new backend are one declaration each.

Two kinds of checks:

- conformance: every registered controller and backend (the built-ins, and anything a
  contributor adds) passes the same contract, so a new one is checked by adding it;
- extension: a toy controller and a toy backend are declared from inside this file, through
  the public registration only, and flown end to end by the public API.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import pytest

from harness import api
from harness.backends import (
    STATE_FIELDS,
    AircraftState,
    BackendBase,
    BackendConfig,
    BackendSpec,
    InitialConditions,
    Limits,
    TrimReport,
    backend_types,
    make_backend,
    registered_backend,
)
from harness.config import ScenarioError, scenario_from_dict
from harness.controllers import (
    Command,
    ControllerConfig,
    ControllerSpec,
    TrackingInput,
    build_controller,
    controller_spec,
    controller_types,
    parse_controller,
    registered_controller,
)
from harness.core.base import NonNegFloat

SHORT = {
    "duration_s": 8,
    "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -5, "cross_track_m": 3, "airspeed_mps": 15},
    "metrics": {"window_start_s": 0},
}
LIMITS = Limits(roll_limit_rad=math.radians(30), pitch_limit_rad=math.radians(15),
                airspeed_min_mps=10.0, airspeed_max_mps=20.0)


# --------------------------------------------------------------------------- conformance


@pytest.mark.parametrize("ctype", controller_types())
def test_every_controller_conforms(ctype):
    spec = controller_spec(ctype)
    config = parse_controller({"type": ctype})  # the defaults alone make a valid controller
    assert isinstance(config, spec.config) and config.type == ctype
    assert spec.summary, "a one-line summary for the listings"
    loop = build_controller(config, LIMITS)
    assert isinstance(loop.term_names, tuple) and all(isinstance(n, str) for n in loop.term_names)
    assert len(set(loop.term_names)) == len(loop.term_names)
    loop.reset()
    inp = TrackingInput((2.0, -1.0, 0.5), (0.1, 0.0, 0.0), 15.0, 0.0, (15.0, 0.0, 0.0), 15.0, 0.025, 0.0, 0.0)
    out = loop.update(inp)
    assert isinstance(out, Command) and len(out.terms) == len(loop.term_names)
    assert all(math.isfinite(v) for v in (out.heading_offset_rad, out.pitch_rad, out.airspeed_mps))
    # the config round-trips through the scenario's dump (what summary.json and sweeps hold)
    s = scenario_from_dict({"controller": {"type": ctype}})
    assert scenario_from_dict(s.canonical_dict()).controller == s.controller


@pytest.mark.parametrize("btype", backend_types())
def test_every_backend_conforms(btype):
    scenario = scenario_from_dict(SHORT)
    b = make_backend(scenario, btype)
    assert b.dt_s == pytest.approx(1.0 / scenario.sim_rate_hz)
    trim = b.initialize(InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=150.0, heading_rad=0.0,
                                          airspeed_mps=15.0), LIMITS)
    assert isinstance(trim, TrimReport) and trim.ok, trim.message
    b.set_setpoints(heading_rad=0.0, pitch_rad=trim.pitch_rad, airspeed_mps=15.0)
    b.set_gust_ned_mps(0.0, 0.0, 0.0)
    b.set_turbulence(kind="none", windspeed_20ft_mps=0.0, severity=0, seed=0)
    b.step()
    b.step_many(11)
    values = b.state_values()
    assert len(values) == len(STATE_FIELDS)
    state = b.state()
    assert isinstance(state, AircraftState)
    assert tuple(getattr(state, f) for f in STATE_FIELDS) == pytest.approx(values)
    assert state.time_s == pytest.approx(12 * b.dt_s, abs=1e-9)
    assert isinstance(b.versions(), dict)


def test_the_scenario_refuses_an_unregistered_controller_type_naming_the_registered_ones():
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict({"controller": {"type": "toy_p"}})
    assert str(info.value).startswith("controller.type: must be one of " + ", ".join(controller_types()))


# --------------------------------------------------------------------------- extension


class ToyPConfig(ControllerConfig):
    """A proportional cross-track law, the smallest controller there is."""

    type: Literal["toy_p"] = "toy_p"
    k_rad_per_m: NonNegFloat = 0.05


class ToyPLoop:
    term_names = ("term_toy_heading_rad",)

    def __init__(self, config: ToyPConfig, limits: Any = None) -> None:
        self.k = config.k_rad_per_m

    def reset(self) -> None:
        pass

    def update(self, inp: TrackingInput) -> Command:
        ex, ey, _ = inp.error_m
        heading = max(-0.5, min(0.5, self.k * ey))
        return Command(heading, 0.0, min(20.0, max(10.0, inp.leader_speed_mps + 0.2 * ex)), (heading,))


class ToyBackendConfig(BackendConfig):
    type: Literal["toy_straight"] = "toy_straight"


class ToyStraightBackend(BackendBase):
    """An aircraft that flies exactly the commanded heading and airspeed (no dynamics)."""

    def __init__(self, sim_rate_hz: float) -> None:
        self.dt_s = 1.0 / sim_rate_hz

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        self.t, self.n, self.e, self.alt = 0.0, ic.north_m, ic.east_m, ic.alt_m
        self.hdg, self.v = ic.heading_rad, ic.airspeed_mps
        return TrimReport(ok=True, airspeed_mps=self.v, alpha_rad=0.0, pitch_rad=0.0, throttle=0.5,
                          elevator_norm=0.0, message="toy")

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        self.hdg, self.v = heading_rad, airspeed_mps

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        pass

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        pass

    def step(self) -> None:
        self.n += self.v * math.cos(self.hdg) * self.dt_s
        self.e += self.v * math.sin(self.hdg) * self.dt_s
        self.t += self.dt_s

    def state(self) -> AircraftState:
        vn, ve = self.v * math.cos(self.hdg), self.v * math.sin(self.hdg)
        return AircraftState(self.t, self.n, self.e, self.alt, self.alt, vn, ve, 0.0, self.v, self.v,
                             0.0, 0.0, self.hdg % (2 * math.pi), 0.0, 0.0, 0.0, 0.0, 0.0,
                             0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


TOY_P = ControllerSpec(type="toy_p", config=ToyPConfig, build=ToyPLoop, summary="toy proportional law")
TOY_BACKEND = BackendSpec(type="toy_straight", config=ToyBackendConfig,
                          build=lambda scenario, config: ToyStraightBackend(scenario.sim_rate_hz),
                          summary="toy kinematic aircraft")


def test_a_toy_controller_and_backend_declared_here_fly_through_the_public_api():
    with registered_controller(TOY_P), registered_backend(TOY_BACKEND):
        assert "toy_p" in controller_types() and "toy_straight" in backend_types()
        scenario = scenario_from_dict({**SHORT, "controller": {"type": "toy_p", "k_rad_per_m": 0.1}})
        result = api.run(scenario, backend=make_backend(scenario, "toy_straight"))
        df = result.timeseries
        assert result.status == "ok"
        assert list(df.columns[-1:]) == ["term_toy_heading_rad"]  # the toy's logged term
        # Started 3 m right of the point (E_y = -3 m): the law heads left, towards it.
        assert df.error_y_m.iloc[0] == pytest.approx(-3.0, abs=1e-9)
        assert df.heading_offset_deg.iloc[0] == pytest.approx(math.degrees(0.1 * -3.0), abs=1e-9)
        assert abs(df.error_y_m.iloc[-1]) < abs(df.error_y_m.iloc[0])
        # Its gain is a validated field like any other: a negative gain is one line naming it.
        with pytest.raises(ScenarioError, match=r"^controller\.k_rad_per_m: .*got -1"):
            scenario_from_dict({"controller": {"type": "toy_p", "k_rad_per_m": -1}})
    # Outside the block neither exists any more.
    assert "toy_p" not in controller_types() and "toy_straight" not in backend_types()


@pytest.mark.parametrize(("names", "why"), [
    (("throttle",), r"logged term 'throttle' must be an identifier starting with 'term_'"),
    (("term_a", "term_a"), r"logged term 'term_a' is named twice"),
    (("term_ok", "heading_setpoint_deg"), r"'heading_setpoint_deg' must be an identifier starting with 'term_'"),
    (("term_a b",), r"'term_a b' must be an identifier"),
    (["term_a"], r"term_names must be a tuple of strings"),
])
def test_a_controller_whose_terms_would_clash_with_a_column_is_refused_at_registration(names, why):
    """A term named ``throttle`` gave the time series two ``throttle`` columns: refused, naming it."""
    from harness.controllers import register_controller

    class Loop(ToyPLoop):
        term_names = names

    spec = ControllerSpec(type="toy_clash", config=ToyClashConfig, build=Loop, summary="clash")
    with pytest.raises(ValueError, match=r"^controller 'toy_clash': .*" + why):
        register_controller(spec)
    assert "toy_clash" not in controller_types()


class ToyClashConfig(ControllerConfig):
    type: Literal["toy_clash"] = "toy_clash"
    k_rad_per_m: NonNegFloat = 0.05


def test_a_config_that_changes_the_terms_is_checked_when_built():
    class Loop(ToyPLoop):
        def __init__(self, config, limits=None):
            super().__init__(config, limits)
            self.term_names = ("term_toy",) if config.k_rad_per_m < 1 else ("throttle",)

    with registered_controller(ControllerSpec(type="toy_clash", config=ToyClashConfig, build=Loop, summary="x")):
        build_controller(parse_controller({"type": "toy_clash"}))
        with pytest.raises(ValueError, match="logged term 'throttle' must"):
            build_controller(parse_controller({"type": "toy_clash", "k_rad_per_m": 2}))


def test_a_second_declaration_under_a_taken_tag_is_refused():
    from harness.controllers import register_controller

    clash = ControllerSpec(type="aapf_pid", config=ToyPConfig, build=ToyPLoop)
    with pytest.raises(ValueError, match="registered already"):
        register_controller(clash)


def test_discovery_imports_the_folder_once_and_only_when_asked(tmp_path, monkeypatch):
    import sys

    from harness.core.discovery import Discovery

    pkg = tmp_path / "toy_plugins"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("FOUND = []\n")
    (pkg / "helper.py").write_text("raise AssertionError('a skipped module was imported')\n")
    (pkg / "newcomer.py").write_text("from toy_plugins import FOUND\nFOUND.append('newcomer')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    found = Discovery("toy_plugins", skip={"helper"}, group="aapf_harness.no_such_group")
    try:
        import toy_plugins

        assert "toy_plugins.newcomer" not in sys.modules  # nothing before the first lookup
        found()
        found()
        assert toy_plugins.FOUND == ["newcomer"]  # a new module found with nothing listing it, once
    finally:
        for name in [m for m in sys.modules if m == "toy_plugins" or m.startswith("toy_plugins.")]:
            del sys.modules[name]
