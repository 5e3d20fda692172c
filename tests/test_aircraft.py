"""The Zagi JSBSim model and the adapter, on the real model.

Oracles: the trim must satisfy Beard & McLain's own force and moment equations
(Table E.1, eqs. 4.9-4.15) evaluated independently here; positions must agree
with the integral of the ground velocity; wind must be what we wrote.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import pytest

from harness.backends import properties as jp
from harness.backends.base import InitialConditions
from harness.backends.jsbsim import JSBSimBackend

ROOT = Path(__file__).resolve().parent.parent
G = 9.80665
RHO_SL = 1.225

# Beard & McLain, Table E.1 (Zagi)
MASS_KG, S_M2 = 1.56, 0.2589
CL0, CLA, CLDE = 0.09167, 3.5016, 0.2724
CM0, CMA, CMDE = -0.02338, -0.5675, -0.3254


def _isa_density(alt_m: float) -> float:
    t = 288.15 - 0.0065 * alt_m
    return RHO_SL * (t / 288.15) ** 4.2559


def test_model_loads_and_every_catalogued_property_exists(zagi):
    missing = []
    for name, prop in vars(jp).items():
        if isinstance(prop, jp.Prop) and not name.startswith("IC_"):
            try:
                zagi.get_property(prop)
            except ValueError:
                missing.append(prop.name)
    assert not missing, f"properties missing from the zagi model: {missing}"
    assert re.fullmatch(r"\d+\.\d+\.\d+.*", JSBSimBackend.jsbsim_version), JSBSimBackend.jsbsim_version


def test_property_catalog_is_unique_and_has_units():
    props = [p for p in vars(jp).values() if isinstance(p, jp.Prop)]
    names = [p.name for p in props]
    assert len(names) == len(set(names)), "duplicate property names in harness.backends.properties"
    assert all(p.unit for p in props), [p.name for p in props if not p.unit]


def test_missing_aircraft_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no_such_plane"):
        JSBSimBackend(aircraft="no_such_plane")
    with pytest.raises(FileNotFoundError, match="zagi"):
        JSBSimBackend(aircraft="zagi", root_dir=tmp_path)
    with pytest.raises(ValueError, match="sim_rate_hz"):
        JSBSimBackend(sim_rate_hz=0.0)


def test_bad_limits_are_rejected(zagi, cruise_ic, paper_limits):
    with pytest.raises(ValueError, match="airspeed_max_mps"):
        zagi.initialize(cruise_ic, dataclasses.replace(paper_limits, airspeed_max_mps=5.0))


@pytest.mark.parametrize("airspeed_mps", [10.0, 15.0, 20.0])
def test_trims_level_and_satisfies_beards_equations(zagi, paper_limits, airspeed_mps):
    ic = InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=300.0, heading_rad=0.3, airspeed_mps=airspeed_mps)
    rep = zagi.initialize(ic, paper_limits)
    assert rep.ok, rep.message
    assert rep.airspeed_mps == pytest.approx(airspeed_mps, abs=0.01)
    for p, tol in ((jp.UDOT, 1e-2), (jp.WDOT, 1e-2), (jp.QDOT, 1e-3)):
        value = zagi.get_property(p)
        assert abs(value) < tol, f"{p.name} = {value:.3g} after trim at {airspeed_mps} m/s"
    assert 0.0 < rep.throttle < 1.0, f"trim throttle {rep.throttle:.3f} at {airspeed_mps} m/s"
    # level flight: pitch = alpha (gamma = 0, wings level)
    assert rep.pitch_rad == pytest.approx(rep.alpha_rad, abs=1e-3)
    de = zagi.get_property(jp.ELEVATOR_POS)
    a = rep.alpha_rad
    # Beard eq. 4.13 with q = 0: Cm0 + Cma alpha + Cmde de = 0
    cm = CM0 + CMA * a + CMDE * de
    assert abs(cm) < 2e-3, f"Cm = {cm:.2e} at trim (alpha {a:.4f}, de {de:.4f}) at {airspeed_mps} m/s"
    # vertical balance at gamma = 0: lift (perpendicular to the horizontal velocity) plus the
    # thrust's vertical share (thrust along the body x axis, alpha above the horizon) = weight
    rho = _isa_density(ic.alt_m)
    qs = 0.5 * rho * airspeed_mps**2 * S_M2
    thrust_n = zagi.get_property(jp.THRUST) * 4.4482216152605
    cl = CL0 + CLA * a + CLDE * de  # sigmoid weight is < 1e-3 below 17 deg
    lift_n = cl * qs + thrust_n * math.sin(a)
    assert lift_n == pytest.approx(MASS_KG * G, rel=0.01), (
        f"at {airspeed_mps} m/s: CL {cl:.4f}, qS {qs:.2f} N, thrust {thrust_n:.2f} N -> "
        f"{lift_n:.2f} N vs weight {MASS_KG * G:.2f} N"
    )
    # the setpoints start at the trimmed state
    assert zagi.get_property(jp.AP_AIRSPEED_SETPOINT) == pytest.approx(airspeed_mps, abs=0.01)
    assert math.radians(zagi.get_property(jp.AP_PITCH_SETPOINT)) == pytest.approx(rep.pitch_rad, abs=1e-6)
    assert math.radians(zagi.get_property(jp.AP_HEADING_SETPOINT)) == pytest.approx(0.3, abs=1e-3)


def test_trim_figures_are_monotone_in_airspeed(zagi, paper_limits):
    reps = [
        zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v), paper_limits) for v in (10.0, 15.0, 20.0)
    ]
    alphas = [r.alpha_rad for r in reps]
    elevators = [r.elevator_norm for r in reps]
    assert alphas[0] > alphas[1] > alphas[2] > 0, f"trim alpha (rad) at 10/15/20 m/s: {alphas}"
    assert elevators[0] < elevators[1] < elevators[2] < 0, f"trim elevator (norm) at 10/15/20 m/s: {elevators}"
    assert reps[2].throttle > reps[1].throttle, f"throttle at 15/20 m/s: {reps[1].throttle}, {reps[2].throttle}"


def test_hands_off_60s_at_cruise(zagi, cruise_ic, paper_limits):
    rep = zagi.initialize(cruise_ic, paper_limits)
    assert rep.ok, rep.message
    s0 = zagi.state()
    dalt, dv, roll = 0.0, 0.0, 0.0
    for _ in range(int(60.0 / zagi.dt_s)):
        zagi.step()
        s = zagi.state()
        dalt = max(dalt, abs(s.alt_m - s0.alt_m))
        dv = max(dv, abs(s.airspeed_mps - 15.0))
        roll = max(roll, abs(s.roll_rad))
    assert s.time_s == pytest.approx(60.0, abs=zagi.dt_s)
    assert dalt < 2.0, f"altitude wandered {dalt:.2f} m in 60 s hands-off"
    assert dv < 0.5, f"airspeed wandered {dv:.3f} m/s in 60 s hands-off"
    assert math.degrees(roll) < 2.0, f"max |roll| {math.degrees(roll):.2f} deg in 60 s hands-off"
    # 60 s north at 15 m/s: 900 m, along the meridian
    assert s.north_m == pytest.approx(900.0, rel=0.01), s.north_m
    assert abs(s.east_m) < 5.0, s.east_m


def test_local_frame_offset_and_velocity_integral(zagi, paper_limits):
    ic = InitialConditions(lat_deg=-33.9, lon_deg=151.2, alt_m=500.0, heading_rad=math.radians(60.0),
                           airspeed_mps=15.0, north_m=-1200.0, east_m=350.0)
    zagi.initialize(ic, paper_limits)
    s = zagi.state()
    assert s.north_m == pytest.approx(-1200.0, abs=0.05), (s.north_m, s.east_m)
    assert s.east_m == pytest.approx(350.0, abs=0.05), (s.north_m, s.east_m)
    assert s.alt_m == pytest.approx(500.0, abs=0.05)
    assert s.alt_agl_m == pytest.approx(500.0, abs=0.5)
    n_int, e_int = s.north_m, s.east_m
    for _ in range(int(20.0 / zagi.dt_s)):
        zagi.step()
        s = zagi.state()
        n_int += s.vel_north_mps * zagi.dt_s
        e_int += s.vel_east_mps * zagi.dt_s
    assert s.north_m == pytest.approx(n_int, abs=0.5) and s.east_m == pytest.approx(e_int, abs=0.5), (
        f"position ({s.north_m:.2f}, {s.east_m:.2f}) vs integrated velocity ({n_int:.2f}, {e_int:.2f})"
    )
    assert math.degrees(math.atan2(s.east_m - 350.0, s.north_m + 1200.0)) == pytest.approx(60.0, abs=1.0)


def test_reinitialize_is_repeatable(zagi, cruise_ic, paper_limits):
    a = zagi.initialize(cruise_ic, paper_limits)
    zagi.set_setpoints(heading_rad=1.0, pitch_rad=0.0, airspeed_mps=18.0)
    zagi.step_many(600)
    s_a = zagi.state()
    b = zagi.initialize(cruise_ic, paper_limits)
    zagi.set_setpoints(heading_rad=1.0, pitch_rad=0.0, airspeed_mps=18.0)
    zagi.step_many(600)
    s_b = zagi.state()
    assert a == b
    assert s_a == s_b


def test_crosswind_300s_no_nan_no_loss_of_control(zagi, cruise_ic, paper_limits):
    rep = zagi.initialize(cruise_ic, paper_limits)
    assert rep.ok, rep.message
    zagi.set_gust_ned_mps(0.0, 5.0, 0.0)
    worst_roll_late, worst_alt, worst_hdg_late = 0.0, 0.0, 0.0
    for _ in range(int(300.0 / zagi.dt_s)):
        zagi.step()
        s = zagi.state()
        values = dataclasses.astuple(s)
        assert all(math.isfinite(v) for v in values), f"non-finite state at t = {s.time_s:.2f} s: {s}"
        worst_alt = max(worst_alt, abs(s.alt_m - 300.0))
        if s.time_s > 30.0:
            worst_roll_late = max(worst_roll_late, abs(math.degrees(s.roll_rad)))
            worst_hdg_late = max(worst_hdg_late, abs(math.degrees(math.remainder(s.heading_rad, math.tau))))
    assert s.wind_east_mps == pytest.approx(5.0, abs=1e-6) and abs(s.wind_north_mps) < 1e-6
    assert worst_alt < 10.0, f"altitude excursion {worst_alt:.2f} m in the 5 m/s crosswind"
    assert worst_roll_late < 5.0, f"max |roll| after 30 s: {worst_roll_late:.2f} deg"
    assert worst_hdg_late < 3.0, f"heading error after 30 s: {worst_hdg_late:.2f} deg"
    assert s.airspeed_mps == pytest.approx(15.0, abs=0.3)
    # heading hold in a crosswind: the aircraft drifts downwind at the wind speed
    assert s.east_m / s.time_s == pytest.approx(5.0, rel=0.05), f"east drift {s.east_m:.1f} m in {s.time_s:.0f} s"


def test_turbulence_configures_and_flies(zagi, cruise_ic, paper_limits):
    zagi.set_turbulence(kind="milspec", windspeed_20ft_mps=5.0, severity=3, seed=7)
    zagi.initialize(cruise_ic, paper_limits)
    assert zagi.get_property(jp.TURB_TYPE) == 3
    moved = 0.0
    for _ in range(int(30.0 / zagi.dt_s)):
        zagi.step()
        s = zagi.state()
        assert all(math.isfinite(v) for v in dataclasses.astuple(s)), s
        moved = max(moved, math.hypot(s.wind_north_mps, s.wind_east_mps))
    assert moved > 0.05, f"turbulence never moved the air: max horizontal wind {moved:.3f} m/s"
    with pytest.raises(ValueError, match="kind"):
        zagi.set_turbulence(kind="gale", windspeed_20ft_mps=1.0, severity=1, seed=1)
    zagi.set_turbulence(kind="none", windspeed_20ft_mps=0.0, severity=0, seed=0)
    assert zagi.get_property(jp.TURB_TYPE) == 0


def test_trim_failure_is_reported_not_raised(zagi, paper_limits, capfd):
    # 3 m/s is far below the stall speed (about 9.8 m/s): no level trim exists
    rep = zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, 3.0), paper_limits)
    assert not rep.ok
    assert "trim" in rep.message.lower(), rep.message
    assert "trimmable" in rep.message, rep.message  # JSBSim's own diagnosis, captured
    out, err = capfd.readouterr()
    assert out == "" and err == "", (out, err)
    # and the backend is usable again afterwards
    assert zagi.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, 15.0), paper_limits).ok


def test_turbulence_is_repeatable_by_seed(zagi, cruise_ic, paper_limits):
    def fly(seed):
        zagi.set_turbulence(kind="milspec", windspeed_20ft_mps=8.0, severity=4, seed=seed)
        zagi.initialize(cruise_ic, paper_limits)
        zagi.step_many(int(10.0 / zagi.dt_s))
        return zagi.state()

    a, b, c = fly(11), fly(11), fly(12)
    assert a == b, "same seed, different flight"
    assert a != c, "different seeds gave the same flight"


def test_demo_writes_csv_and_png(tmp_path, capsys):
    from harness.cli import demo

    assert demo.main(["--out", str(tmp_path), "--duration", "12"]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and out.startswith("demo: aircraft zagi"), out
    lines = (tmp_path / "demo.csv").read_text().splitlines()
    assert len(lines) == 1 + 12 * 40, len(lines)
    header = lines[0].split(",")
    last = dict(zip(header, map(float, lines[-1].split(","))))
    # the 90 deg heading step at t = 5 s is done 7 s later
    assert math.degrees(last["heading_rad"]) == pytest.approx(90.0, abs=3.0), last["heading_rad"]
    assert (tmp_path / "demo.png").stat().st_size > 10_000


@pytest.mark.parametrize("duration", ["0", "nan", "-3"])
def test_demo_refuses_a_duration_without_a_tick_in_one_line(tmp_path, capsys, duration):
    from harness.cli import demo

    with pytest.raises(SystemExit) as exc:
        demo.main(["--out", str(tmp_path), "--duration", duration])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("python -m harness.cli.demo: error: --duration: must be at least 0.025 s")
    assert err.count("\n") == 1
    assert not (tmp_path / "demo.csv").exists()
