"""Identification of the inner-loop plants (harness/autopilot/inner_identify.py): the fits on
synthetic responses of known parameters, and one real identification on the Ultra Stick's JSBSim
model against the numbers derived from its source data."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from harness.autopilot import airspeed_identify as ai, inner_identify as ii
from harness.backends import properties as jp
from harness.core.aircraft import load_aircraft, project_root, replace_section

DT = 1.0 / 120.0


def _rec(n: int, **arrays: np.ndarray) -> dict[str, np.ndarray]:
    return {"time_s": np.arange(n) * DT, **arrays}


def test_actuator_fit_recovers_a_bilinear_lag():
    # JSBSim's lag: y[k] = c y[k-1] + b (u[k] + u[k-1]), c = (2 - dt/tau)/(2 + dt/tau), b = g (1 - c)/2
    tau, g = 0.04, -0.31
    c = (2 - DT / tau) / (2 + DT / tau)
    b = g * (1 - c) / 2
    u = np.r_[0.0, np.full(59, 0.05)]
    y = np.zeros(60)
    for k in range(1, 60):
        y[k] = c * y[k - 1] + b * (u[k] + u[k - 1])
    a = ii.fit_actuator(_rec(60, u=u, aileron_rad=y), "aileron_rad", "aileron")
    assert (a.full_rad, a.tau_s) == pytest.approx((g, tau), rel=1e-9)


def test_actuator_without_lag_is_the_scaled_command():
    u = np.r_[0.0, np.full(59, 0.05)]
    a = ii.fit_actuator(_rec(60, u=u, elevator_rad=0.14 * u), "elevator_rad", "elevator")
    assert (a.full_rad, a.tau_s) == (pytest.approx(0.14), 0.0)


def test_a_surface_that_does_not_move_is_named():
    u = np.r_[0.0, np.full(59, 0.05)]
    with pytest.raises(ii.IdentificationError, match="rudder actuator.*surfaces.rudder_pos"):
        ii.fit_actuator(_rec(60, u=u, rudder_rad=np.zeros(60)), "rudder_rad", "rudder")


def test_airspeed_fit_recovers_the_plant_and_the_engine_lag():
    a_v, b_v, tau = 0.12, 2.5, 0.6
    n = 720
    u = np.r_[0.0, np.full(n - 1, 0.1)]
    x = np.zeros(n)
    v = np.full(n, 30.0)
    for k in range(1, n):
        x[k] = x[k - 1] + (1 - math.exp(-DT / tau)) * (u[k] - x[k - 1])
        v[k] = v[k - 1] + DT * (-a_v * (v[k - 1] - 30.0) + b_v * x[k])
    plant = ai.fit_airspeed(_rec(n, u=u, airspeed_mps=v))
    assert (plant.a_v, plant.b_v, plant.engine_tau_s) == pytest.approx((a_v, b_v, tau), rel=1e-6)


def test_a_response_the_input_does_not_explain_is_unidentifiable():
    rng = np.random.default_rng(1)
    n = 240
    rec = _rec(n, u=np.zeros(n), p_radps=rng.normal(size=n), aileron_rad=np.r_[np.zeros(n - 1), 1e-9],
               beta_rad=rng.normal(size=n), r_radps=rng.normal(size=n))
    with pytest.raises(ii.IdentificationError, match="^roll: .*try another --airspeed"):
        ii.fit_roll(rec)


@pytest.fixture(scope="module")
def ultrastick():
    from harness.backends.jsbsim import JSBSimBackend

    return JSBSimBackend(aircraft="ultrastick25e", sim_rate_hz=ii.SIM_RATE_HZ)


def test_identifies_the_ultrasticks_plants_from_its_source_numbers(ultrastick):
    # The Ultra Stick autopilot's header derives from the source's tables at 15 m/s, sea level:
    # a_phi1 20.2 1/s, a_phi2 269 1/s^2; a_th1 11.8 1/s, a_th2 217, a_th3 -162 1/s^2; servos
    # 50.27 rad/s (tau 0.01989 s) at 0.4363 rad per unit command. Flown at 300 m the density is
    # ISA's 1.225 (1 - 2.25577e-5 * 300)^4.2559 = 1.1901 kg/m^3, 0.9715 of sea level's, and every
    # derivative scales with qbar (a_phi1 and a_th1 with rho V: the same ratio at 15 m/s). The
    # header neglects the inertia coupling and uses the 14/16 m/s rows' mean: 4 % tolerance.
    f = ii.Flight(15.0, 300.0)
    ail = ii.fit_actuator(ii._record(ultrastick, f, jp.AILERON_CMD, ii.step(0.05), 0.5, engaged=False),
                          "aileron_rad", "aileron")
    assert (ail.full_rad, ail.tau_s) == pytest.approx((0.4363, 1 / 50.27), rel=1e-3)
    roll = ii.fit_roll(ii._record(ultrastick, f, jp.AILERON_CMD, ii.doublet(0.1, 0.5), 2.0, engaged=False))
    pitch = ii.fit_pitch(ii._record(ultrastick, f, jp.ELEVATOR_CMD, ii.doublet(0.1, 0.5), 2.0, engaged=False))
    rho = 0.9715
    assert (roll.a_phi1, roll.a_phi2) == pytest.approx((20.2 * rho, 269 * rho), rel=0.04)
    assert (pitch.a_th1, pitch.a_th2, pitch.a_th3) == pytest.approx((11.8 * rho, 217 * rho, -162 * rho), rel=0.04)
    assert roll.r2 > 0.999 and pitch.r2 > 0.999


def test_replace_section_writes_a_nested_section_in_place(tmp_path):
    shutil.copytree(project_root() / "aircraft" / "zagi", tmp_path / "aircraft" / "zagi")
    path = tmp_path / "aircraft" / "zagi" / "aircraft.yaml"
    before = path.read_text(encoding="utf-8")
    block = "  settings:\n    # a comment\n    aapf/roll-kp: 1.25\n"
    replace_section("zagi", "autopilot.settings", block, tmp_path)
    once = path.read_text(encoding="utf-8")
    assert load_aircraft("zagi", tmp_path).autopilot.settings == {"aapf/roll-kp": 1.25}
    assert once.replace(block, "") == before  # inserted after the autopilot's last line, nothing else moved
    replace_section("zagi", "autopilot.settings", block.replace("1.25", "0.5"), tmp_path)
    assert path.read_text(encoding="utf-8") == once.replace("1.25", "0.5")  # replaced in place
    assert load_aircraft("zagi", tmp_path).autopilot.tunable == load_aircraft("zagi").autopilot.tunable


def test_a_diverged_experiment_is_reported_not_fitted():
    n = 60
    p = np.r_[np.zeros(n - 1), np.nan]
    rec = _rec(n, u=np.zeros(n), p_radps=p, aileron_rad=np.zeros(n), beta_rad=np.zeros(n), r_radps=np.zeros(n))
    with pytest.raises(ii.IdentificationError, match="diverged during the experiment"):
        ii.fit_roll(rec)


def _clipped_surface(slope_rad: float, clip: float, trim: float = 0.0):
    """A lagless surface: the command (an increment over ``trim``) and the trim summed, clipped at
    +-``clip``, then scaled by ``slope_rad``."""
    def record(schedule, seconds: float) -> dict[str, np.ndarray]:
        n = int(round(seconds / DT)) + 1
        u = np.array([0.0] + [schedule(k * DT) for k in range(n - 1)])
        return _rec(n, u=u, rudder_rad=slope_rad * np.clip(trim + u, -clip, clip))
    return record


def test_a_clip_before_the_scale_is_the_surfaces_stop():
    # the Camel's rudder: 0.35 rad per unit command, the command clipped at 0.35 first
    record = _clipped_surface(0.35, 0.35)
    act, _ = ii.identify_actuator(record, "rudder_rad", "rudder")
    assert act.full_rad == pytest.approx(0.35)  # the small steps see the slope
    stop = ii.surface_stop(record, "rudder_rad", act)
    assert stop == pytest.approx(0.1225)
    assert ii.Actuator(act.full_rad, act.tau_s, stop).authority_rad == pytest.approx(0.1225)


def test_a_trimmed_surface_short_of_full_travel_by_its_trim_has_no_stop():
    # the L410's elevator: trimmed at -0.6 of full command, the sum clipped at +-1: a unit more
    # reaches 0.4 of the slope (0.14 rad), all the travel the trim leaves, not a stop
    record = _clipped_surface(0.35, 1.0, trim=-0.6)
    act, _ = ii.identify_actuator(record, "rudder_rad", "rudder")
    assert ii.surface_stop(record, "rudder_rad", act) == math.inf
    # the same trim with a clip at 0.3 before the scale: a stop at 0.105 rad
    clipped = _clipped_surface(0.35, 0.3, trim=-0.6)
    assert ii.surface_stop(clipped, "rudder_rad", act) == pytest.approx(0.105)


def test_a_surface_that_reaches_its_slopes_deflection_has_no_stop():
    record = _clipped_surface(0.35, 1.0)  # a trim summer's clip at +-1
    act, _ = ii.identify_actuator(record, "rudder_rad", "rudder")
    assert ii.surface_stop(record, "rudder_rad", act) == math.inf
    assert act.authority_rad == pytest.approx(0.35)
