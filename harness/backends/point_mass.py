"""A point-mass stand-in for the JSBSim model, for fast tests of the loop.

Kinematics of a coordinated fixed-wing: first-order roll, pitch and airspeed responses
to the (saturated) setpoints, a heading hold that banks towards the wrapped heading
error, turn rate ``g tan(phi) / V``, flight path angle equal to pitch, and the wind added
to the air-relative velocity. It honours the same :class:`~harness.backends.base.Backend`
contract, so the loop cannot tell it from the real model except by its fidelity.

As a scenario's plant (``backend: {type: point_mass, ...}``, :class:`PointMassConfig`) every
inner-loop property is a key, so the plant is an experimental variable: time constants
(``roll_tau_s``, ``pitch_tau_s``, ``airspeed_tau_s``), the heading hold's time constant
(``heading_tau_s``: bank command ``V / (g tau) * heading error`` as in the Zagi autopilot,
so the small-angle heading response is first order with that time constant; unset, the
fixed gain of 2 rad of bank per rad of heading error, about 0.77 s at 15 m/s), a rate limit
of the bank command (``roll_rate_limit_deg_s``, the Zagi autopilot's
``aapf/roll-cmd-rate-limit-radps``) and of the airspeed (``airspeed_rate_limit_mps2``). The
paper's saturations (roll, pitch, airspeed range) are always on. The defaults are the
model as it was before these keys existed, so old results stay byte-identical.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, ClassVar, Literal

from pydantic import Field, model_validator

from harness.backends.base import AircraftState, BackendBase, InitialConditions, Limits, TrimReport
from harness.backends.registry import BackendConfig, BackendSpec, register_backend
from harness.core.base import FieldError, Number, OmitAtDefault

G_MPS2 = 9.80665


class FakeBackend(BackendBase):
    """Point-mass kinematic aircraft; time constants in seconds."""


    def __init__(self, *, sim_rate_hz: float = 120.0, tau_roll_s: float = 0.3, tau_pitch_s: float = 0.4,
                 tau_airspeed_s: float = 1.5, heading_gain: float = 2.0, steady_wind_ned_mps=(0.0, 0.0, 0.0),
                 heading_tau_s: float | None = None, roll_rate_limit_radps: float | None = None,
                 airspeed_rate_limit_mps2: float | None = None):
        self.dt_s = 1.0 / sim_rate_hz
        self.tau_roll_s, self.tau_pitch_s, self.tau_airspeed_s = tau_roll_s, tau_pitch_s, tau_airspeed_s
        self.heading_gain = heading_gain  # rad of bank per rad of heading error, if heading_tau_s is None
        self.heading_tau_s = heading_tau_s
        self.roll_rate_limit_radps = roll_rate_limit_radps
        self.airspeed_rate_limit_mps2 = airspeed_rate_limit_mps2
        self.steady_wind = tuple(steady_wind_ned_mps)
        self.gust = (0.0, 0.0, 0.0)
        self.fail_at_s: float | None = None  # tests: make the model produce NaN from then on

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        self.t = 0.0
        self.n, self.e, self.alt = ic.north_m, ic.east_m, ic.alt_m
        self.heading = ic.heading_rad
        self.v = ic.airspeed_mps
        self.roll = self.pitch = 0.0
        self.roll_cmd = 0.0  # the bank command after its rate limit
        self.limits = limits
        self.sp_heading, self.sp_pitch, self.sp_airspeed = self.heading, 0.0, self.v
        return TrimReport(ok=True, airspeed_mps=self.v, alpha_rad=0.0, pitch_rad=0.0, throttle=0.5,
                          elevator_norm=0.0, message="point mass: trimmed by construction")

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        self.sp_heading, self.sp_pitch, self.sp_airspeed = heading_rad, pitch_rad, airspeed_mps

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        self.gust = (north_mps, east_mps, down_mps)

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        pass  # the point mass has no turbulence model

    def _wind(self) -> tuple[float, float, float]:
        return tuple(a + b for a, b in zip(self.steady_wind, self.gust, strict=False))

    def step(self) -> None:
        dt, lim = self.dt_s, self.limits
        herr = math.remainder(self.sp_heading - self.heading, 2.0 * math.pi)
        # The unset options keep the original arithmetic exactly (byte-identical outputs).
        gain = (self.heading_gain if self.heading_tau_s is None
                else max(5.0, self.v) / (G_MPS2 * self.heading_tau_s))  # the Zagi autopilot's law
        roll_cmd = max(-lim.roll_limit_rad, min(lim.roll_limit_rad, gain * herr))
        if self.roll_rate_limit_radps is not None:
            step_max = self.roll_rate_limit_radps * dt
            roll_cmd = self.roll_cmd + max(-step_max, min(step_max, roll_cmd - self.roll_cmd))
            self.roll_cmd = roll_cmd
        pitch_cmd = max(-lim.pitch_limit_rad, min(lim.pitch_limit_rad, self.sp_pitch))
        v_cmd = max(lim.airspeed_min_mps, min(lim.airspeed_max_mps, self.sp_airspeed))
        self.roll += (roll_cmd - self.roll) * dt / self.tau_roll_s
        self.pitch += (pitch_cmd - self.pitch) * dt / self.tau_pitch_s
        dv = (v_cmd - self.v) * dt / self.tau_airspeed_s
        if self.airspeed_rate_limit_mps2 is not None:
            dv = max(-self.airspeed_rate_limit_mps2 * dt, min(self.airspeed_rate_limit_mps2 * dt, dv))
        self.v += dv
        self.heading = (self.heading + G_MPS2 * math.tan(self.roll) / self.v * dt) % (2.0 * math.pi)
        wn, we, wd = self._wind()
        vh = self.v * math.cos(self.pitch)
        self.n += (vh * math.cos(self.heading) + wn) * dt
        self.e += (vh * math.sin(self.heading) + we) * dt
        self.alt += (self.v * math.sin(self.pitch) - wd) * dt
        self.t += dt
        if self.fail_at_s is not None and self.t >= self.fail_at_s:
            self.alt = math.nan

    def state(self) -> AircraftState:
        wn, we, wd = self._wind()
        vh = self.v * math.cos(self.pitch)
        vn = vh * math.cos(self.heading) + wn
        ve = vh * math.sin(self.heading) + we
        vd = -self.v * math.sin(self.pitch) + wd
        return AircraftState(
            time_s=self.t, north_m=self.n, east_m=self.e, alt_m=self.alt, alt_agl_m=self.alt,
            vel_north_mps=vn, vel_east_mps=ve, vel_down_mps=vd,
            airspeed_mps=self.v, groundspeed_mps=math.hypot(vn, ve),
            roll_rad=self.roll, pitch_rad=self.pitch, heading_rad=self.heading,
            alpha_rad=0.0, beta_rad=0.0, p_radps=0.0, q_radps=0.0, r_radps=0.0,
            throttle=0.5, aileron_rad=0.0, elevator_rad=0.0, rudder_rad=0.0,
            wind_north_mps=wn, wind_east_mps=we, wind_down_mps=wd,
        )


_Tau = Annotated[float, Number, Field(ge=0.01, le=30.0, allow_inf_nan=False)]  # explicit Euler: stays >= dt at 120 Hz
_Rate = Annotated[float, Number, Field(gt=0.0, allow_inf_nan=False)] | None


class PointMassConfig(OmitAtDefault, BackendConfig):
    """``backend.type: point_mass`` (alias ``fake``): the kinematic point mass above.

    Seconds, deg/s and m/s^2. ``heading_tau_s`` None keeps the fixed heading gain of 2 rad
    of bank per rad of heading error (a heading time constant of ``V / (2 g)``, 0.77 s at
    15 m/s); a number makes the bank command ``max(V, 5) / (g heading_tau_s)`` times the
    heading error, the Zagi autopilot's law (``aapf/heading-tau-s``). Rate limits None are off.

    ``like: <aircraft>`` takes every key not given from the aircraft's measured point mass
    (``point_mass_model`` in ``aircraft/<aircraft>/aircraft.yaml``, written by
    ``aapf-aircraft measure``): its lags, heading time constant and rate limits.
    """

    type: Literal["point_mass"] = "point_mass"
    like: str | None = None
    roll_tau_s: _Tau = 0.3
    pitch_tau_s: _Tau = 0.4
    airspeed_tau_s: _Tau = 1.5
    heading_tau_s: _Tau | None = None
    roll_rate_limit_deg_s: _Rate = None
    airspeed_rate_limit_mps2: _Rate = None

    @model_validator(mode="before")
    @classmethod
    def _like(cls, data: Any) -> Any:
        like = data.get("like") if isinstance(data, dict) else None
        if like is None:
            return data
        from harness.core.aircraft import AircraftError, aircraft_names, load_aircraft

        if not isinstance(like, str) or like not in aircraft_names():
            raise FieldError("like", like, f"must be one of {', '.join(aircraft_names())}")
        try:
            model = load_aircraft(like).point_mass_model
        except AircraftError as err:
            raise FieldError("like", like, str(err)) from None
        if model is None:
            raise FieldError("like", like, f"aircraft/{like}/aircraft.yaml has no point_mass_model "
                             f"(aapf-aircraft measure {like} writes it)")
        return {**model.backend_keys(), **data}

    # unset, ``like`` is not written: the point-mass scenarios keep their dump and hash
    omit_at_default: ClassVar[tuple[str, ...]] = ("like",)

    def check_scenario(self, scenario: Any) -> None:
        # Explicit Euler on x' = (x_cmd - x) / tau overshoots for dt > tau and grows without
        # bound for dt > 2 tau (1e32 deg of roll): each time constant at least one step.
        dt_s = 1.0 / scenario.sim_rate_hz
        for name in ("roll_tau_s", "pitch_tau_s", "airspeed_tau_s", "heading_tau_s"):
            tau = getattr(self, name)
            if tau is not None and tau < dt_s:
                raise FieldError(f"backend.{name}", tau, f"below the time step 1/sim_rate_hz = {dt_s:g} s "
                                 f"(the point mass's Euler step would blow up); raise sim_rate_hz")


def build(scenario: Any, config: PointMassConfig, **kwargs: Any) -> FakeBackend:
    """The point mass at the scenario's rate, as ``config`` says. ``fail_at_s`` (a keyword)
    makes the model produce NaN from then on, for tests; other keywords override the config."""
    fail_at_s = kwargs.pop("fail_at_s", None)
    rate = config.roll_rate_limit_deg_s
    params: dict[str, Any] = {
        "tau_roll_s": config.roll_tau_s, "tau_pitch_s": config.pitch_tau_s, "tau_airspeed_s": config.airspeed_tau_s,
        "heading_tau_s": config.heading_tau_s, "airspeed_rate_limit_mps2": config.airspeed_rate_limit_mps2,
        "roll_rate_limit_radps": None if rate is None else math.radians(rate),
    }
    b = FakeBackend(sim_rate_hz=scenario.sim_rate_hz, **{**params, **kwargs})
    b.fail_at_s = fail_at_s
    return b


SPEC = register_backend(BackendSpec(
    type="point_mass", config=PointMassConfig, build=build, aliases=("fake",),
    summary="a kinematic point mass with first-order roll, pitch and airspeed responses"))
