"""The plant as a scenario key: the point mass's inner-loop keys, the setpoint delay,
the autopilot tuning written into JSBSim, and the refusals of bad backend / tuning input."""

import subprocess
import sys
from pathlib import Path

import pytest

from harness import api
from harness.backends import make_backend, properties as jp
from harness.backends.delay import DelayedSetpoints
from harness.backends.point_mass import FakeBackend
from harness.config import ScenarioError, load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parents[1]
COMBINED = ROOT / "scenarios" / "combined.yaml"
# Near-ideal inner loops (docs/reproduction/plant.md, plant "point mass, near-ideal").
NEAR_IDEAL = {"backend.type": "point_mass", "backend.roll_tau_s": 0.02, "backend.pitch_tau_s": 0.02,
              "backend.airspeed_tau_s": 0.05, "backend.heading_tau_s": 0.05}
# Bounds: measured on this file (0.77 m RMS, 3.55 m max 3-D when this test was written) plus margin.
NEAR_IDEAL_RMS_3D_M = 1.2
NEAR_IDEAL_MAX_3D_M = 6.0


@pytest.fixture(scope="module")
def near_ideal():
    return api.run(load_scenario(COMBINED, NEAR_IDEAL)).summary


def test_near_ideal_point_mass_flies_figure_11_near_the_paper(near_ideal):
    assert near_ideal["status"] == "ok"
    assert near_ideal["rms_error_3d_m"] < NEAR_IDEAL_RMS_3D_M, near_ideal["rms_error_3d_m"]
    assert near_ideal["max_error_3d_m"] < NEAR_IDEAL_MAX_3D_M, near_ideal["max_error_3d_m"]


def test_the_zagi_bank_rate_limit_breaks_it(near_ideal):
    """46 deg/s = the Zagi autopilot's aapf/roll-cmd-rate-limit-radps of 0.8 rad/s."""
    limited = api.run(load_scenario(COMBINED, {**NEAR_IDEAL, "backend.roll_rate_limit_deg_s": 46})).summary
    assert limited["rms_error_3d_m"] > 10 * near_ideal["rms_error_3d_m"], limited["rms_error_3d_m"]


def test_point_mass_defaults_are_the_old_fake_backend():
    s = load_scenario(COMBINED, {"backend.type": "point_mass", "duration_s": 20, "gusts": []})
    new = api.run(s).timeseries
    old = api.run(s, backend=FakeBackend(sim_rate_hz=s.sim_rate_hz)).timeseries
    assert new.equals(old)


class _Recorder(FakeBackend):
    def __init__(self):
        super().__init__()
        self.log = []

    def set_setpoints(self, **kw):
        self.log.append((round(self.t / self.dt_s), kw["heading_rad"]))
        super().set_setpoints(**kw)


def test_setpoint_delay_applies_each_setpoint_whole_steps_later():
    from harness.backends.base import InitialConditions, Limits

    inner = _Recorder()
    b = DelayedSetpoints(inner, 0.1)  # 12 steps at 120 Hz
    b.initialize(InitialConditions(52, 21, 150, 0.0, 15.0), Limits(0.5, 0.26, 10, 20))
    for k in range(30):
        b.set_setpoints(heading_rad=float(k), pitch_rad=0.0, airspeed_mps=15.0)
        b.step()
    assert inner.log[0] == (12, 0.0) and inner.log[-1] == (29, 17.0)
    assert all(step - int(h) == 12 for step, h in inner.log)


def test_delay_zero_builds_no_wrapper_and_a_delay_builds_one():
    s = load_scenario(COMBINED, {"backend.type": "point_mass"})
    assert isinstance(make_backend(s), FakeBackend)
    s2 = load_scenario(COMBINED, {"backend.type": "point_mass", "backend.setpoint_delay_s": 0.25})
    b = make_backend(s2)
    assert isinstance(b, DelayedSetpoints) and b.delay_steps == 30


def test_autopilot_tuning_reaches_the_jsbsim_property():
    prop = jp.Prop("aapf/roll-cmd-rate-limit-radps", "rad/s")
    short = {"duration_s": 1, "gusts": []}
    plain = load_scenario(COMBINED, short)
    b0 = make_backend(plain)
    api.run(plain, backend=b0)
    assert b0.get_property(prop) == pytest.approx(0.8)  # as shipped (aircraft/zagi/Systems/zagi_autopilot.xml)
    tuned = load_scenario(COMBINED, [*short.items(), ("autopilot.tuning.aapf/roll-cmd-rate-limit-radps", 3.2)])
    b = make_backend(tuned)
    api.run(tuned, backend=b)
    assert b.get_property(prop) == pytest.approx(3.2)


@pytest.mark.parametrize("key,value,needle", [
    ("backend.type", "xplane", "backend.type"),
    ("backend.roll_tau_s", -1, "backend.roll_tau_s"),
    ("backend.roll_tau_s", 0.001, "backend.roll_tau_s"),
    ("backend.rol_tau_s", 0.1, "backend.rol_tau_s: unknown key"),
    ("backend.setpoint_delay_s", -0.1, "backend.setpoint_delay_s"),
    ("backend.roll_rate_limit_deg_s", 0, "backend.roll_rate_limit_deg_s"),
    ("autopilot.tuning.aapf/roll-nope", 1.0, "autopilot.tuning.aapf/roll-nope"),
    ("autopilot.tuning.aapf/roll-cmd-rate-limit-radps", 100.0, "outside 0.1-20 rad/s"),
    ("autopilot.tuning.aapf/roll-cmd-rate-limit-radps", "fast", "autopilot.tuning.aapf/roll-cmd-rate-limit-radps"),
])
def test_bad_backend_and_tuning_input_is_one_line(key, value, needle):
    with pytest.raises(ScenarioError) as err:
        load_scenario(COMBINED, {key: value})
    text = str(err.value)
    assert "\n" not in text and needle in text, text


def test_tuning_on_the_point_mass_is_refused():
    data = {"backend": {"type": "point_mass"}, "autopilot": {"tuning": {"aapf/roll-kp": 1.0}}}
    with pytest.raises(ScenarioError, match="point_mass backend has no autopilot properties"):
        scenario_from_dict(data)


def test_cli_refuses_bad_tuning_with_exit_2_and_one_line():
    proc = subprocess.run([sys.executable, "-m", "harness.cli.run", str(COMBINED), "--quiet", "--no-plots",
                           "--set", "autopilot.tuning.aapf/roll-cmd-rate-limit-radps=50"],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "autopilot.tuning.aapf/roll-cmd-rate-limit-radps" in lines[0], proc.stderr


def test_boundary_value_is_the_worst_plant_with_every_better_one_under_the_bound():
    import pandas as pd

    from harness.report.plant.study import boundary_value

    df = pd.DataFrame({"case": ["a"] * 5, "value": [0.1, 0.2, 0.3, 0.4, 0.5], "status": ["ok"] * 5,
                       "rms_error_3d_m": [0.5, 0.9, 1.5, 0.8, 3.0]})
    assert boundary_value(df, "a", larger_is_better=False) == 0.2  # 0.4 is under 1 m but 0.3 is not
    assert boundary_value(df, "a", larger_is_better=True) == pytest.approx(float("nan"), nan_ok=True)
    df.loc[4, "rms_error_3d_m"] = 0.7
    assert boundary_value(df, "a", larger_is_better=True) == 0.4
