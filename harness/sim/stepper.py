"""Every aircraft's start and its stepper: initial conditions and trim, the autopilot's
tuning, turbulence, the wind models, and one controller period of sub-steps with the gust
written only when it changes (a steady period one ``step_many`` call)."""

from __future__ import annotations

from collections.abc import Callable

from harness.backends import Backend, InitialConditions, Limits, TrimReport
from harness.config.scenario import Scenario
from harness.wind import WindModel, WindState, build_wind, combined
from harness.wind.one_minus_cosine import GustField

CALM = (0.0, 0.0, 0.0)

Gust = tuple[float, float, float]
Stepper = Callable[[float, float, tuple[float, float, float]], Gust]


def set_turbulence(backend: Backend, scenario: Scenario) -> None:
    """The scenario's turbulence; calm also on a backend object that flew a turbulent run before."""
    tb = scenario.turbulence
    if tb.kind != "none":
        backend.set_turbulence(kind=tb.kind, windspeed_20ft_mps=tb.windspeed_20ft_mps,
                               severity=tb.severity, seed=scenario.seed)
    else:  # the values of a new backend
        backend.set_turbulence(kind="none", windspeed_20ft_mps=0.0, severity=0, seed=0)


def make_stepper(backend: Backend, wind: WindModel, steps: int) -> Stepper:
    """``advance(t_s, airspeed_mps, pos_ned_m) -> gust``: one controller period of ``steps``
    sub-steps from ``t_s``; the wind (NED, m/s) is asked per sub-step with the state read at the
    update and written into the model only when it changes, and while the wind promises no
    change during the period the sub-steps are one ``step_many`` call."""
    step_many, step, set_gust, gust_at = backend.step_many, backend.step, backend.set_gust_ned_mps, wind.advance
    dt_sim = backend.dt_s
    last_sub_s = (steps - 1) * dt_sim
    gust: Gust = CALM

    def advance(t: float, airspeed: float, pos_ned_m: tuple[float, float, float]) -> Gust:
        nonlocal gust
        if t + last_sub_s + 1e-12 < wind.steady_until_s:
            step_many(steps)  # no gust changes during these sub-steps
            return gust
        for j in range(steps):
            g = gust_at(WindState(t + j * dt_sim, dt_sim, pos_ned_m, airspeed))
            if g != gust:  # written only when it changes: most of a run it is constant
                gust = g
                set_gust(*g)
            step()
        return gust

    return advance


def scenario_wind(scenario: Scenario, course_at_s: Callable[[float], float]) -> WindModel:
    """The scenario's ``gusts:`` (one field, as they have always been flown) and its ``wind:``
    models, as the one model the stepper asks."""
    models: list[WindModel] = [GustField(scenario.gusts, course_at_s)] if scenario.gusts else []
    return combined(models + build_wind(scenario.wind, course_at_s))


def prepare_aircraft(scenario: Scenario, backend: Backend, ic: InitialConditions, limits: Limits,
                     course_at_s: Callable[[float], float]) -> tuple[TrimReport, float, Stepper]:
    """Every aircraft's start (a UAV's, a formation's leader's): initial conditions and trim,
    the autopilot's tuning, turbulence, calm gust. Returns the trim, the pitch offset added to
    the pitch setpoint and the aircraft's stepper (:func:`make_stepper`, its gust field)."""
    trim, pitch_offset, advance, _ = prepare_with_wind(scenario, backend, ic, limits, course_at_s)
    return trim, pitch_offset, advance


def prepare_with_wind(scenario: Scenario, backend: Backend, ic: InitialConditions, limits: Limits,
             course_at_s: Callable[[float], float]) -> tuple[TrimReport, float, Stepper, WindModel]:
    """:func:`prepare_aircraft`, and the wind model its stepper asks."""
    trim = backend.initialize(ic, limits)
    if scenario.autopilot.tuning:  # after the trim, before the first step (harness/backends/jsbsim.py)
        backend.apply_tuning(scenario.autopilot.tuning)
    # Scenario choice autopilot.pitch_offset: eq. 17 plus the trimmed attitude, or as printed.
    pitch_offset = trim.pitch_rad if scenario.autopilot.pitch_offset == "trim" else 0.0
    set_turbulence(backend, scenario)
    wind = scenario_wind(scenario, course_at_s)
    advance = make_stepper(backend, wind, scenario.steps_per_update)
    backend.set_gust_ned_mps(*CALM)
    return trim, pitch_offset, advance, wind
