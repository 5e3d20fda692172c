"""The point mass fitted to an aircraft: its inner loops measured on the JSBSim model.

:func:`measure` flies step responses on the JSBSim model from the trim at ``airspeed_mps``
(the outer loop's view: setpoints in, state out) and fits the point mass of
:mod:`harness.backends.point_mass` to them, the same equations driven by the same setpoints
(:func:`simulate`, vectorised over candidate parameters; a test holds it to
:class:`~harness.backends.point_mass.FakeBackend` bit for bit):

- lateral: heading steps of 10 deg (the linear heading loop) and 90 deg (the bank at its
  limit) and a bank reversal (a heading setpoint 150 deg to one side, then 150 deg to the
  other: the bank command crosses the whole range at its rate limit), fitted together on the
  roll angle and the heading: the roll time constant, the bank-command rate limit and the
  heading time constant;
- pitch: +-3 deg steps, fitted on the pitch angle;
- airspeed: steps to the airspeed range's ends and of +-2 m/s, each back after 8 s, with the pitch
  setpoint held at the trim, fitted together on the airspeed: its time constant and its rate
  limit (symmetric in the point mass; the aircraft accelerates on thrust and slows on drag,
  and near the bottom of the envelope slowly: at the trim pitch it descends as it slows). The
  fit depends on the steps chosen (the response is not first order): the small steps alone
  give a faster lag, the steps to the ends alone a slower one.

The trim speed and the airspeed range are the paper's, 15 m/s within 10-20 m/s, on an aircraft
whose envelope holds them (both shipped ones); on another (the J3Cub: 17-46 m/s) they are moved
by the rule of a scenario's ``speeds: adapt`` (x cruise / 15, clamped into the envelope;
:func:`measured_speeds`), so that the measurement flies where the aircraft's scenarios do.

The fit is :func:`scipy.optimize.least_squares` of each channel's signals over the logarithms of
its parameters, within bounds, from the best point of a coarse scan (:func:`fit_log`). The
rate limits' clip makes the objective piecewise smooth: local minima a few 0.1 % apart in the
parameters differ in it by about 1e-6 of its value, and the fit ends in the one its start
leads to. The result is a :class:`Measurement`: the parameters (the keys of ``backend.type:
point_mass``) and the RMS residual of each fitted signal. Pure computation: the command that
writes it into ``aircraft/<name>/aircraft.yaml`` is ``aapf-aircraft measure``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import optimize

from harness.backends.point_mass import G_MPS2

SIM_RATE_HZ = 120.0
LIMITS_DEG_MPS = (30.0, 15.0, 10.0, 20.0)  # the paper's roll, pitch limits and airspeed range
PAPER_TRIM_MPS = 15.0
_NO_LIMIT = 1e9  # a rate limit that never acts, inside the vectorised model


@dataclass(frozen=True)
class Flight:
    """One step response: the setpoints written at every step and the state read after it
    (arrays of one length, SI, angles in rad); ``x0`` the state at the first step."""

    name: str
    sp_heading_rad: np.ndarray
    sp_pitch_rad: np.ndarray
    sp_airspeed_mps: np.ndarray
    roll_rad: np.ndarray
    heading_rad: np.ndarray
    pitch_rad: np.ndarray
    airspeed_mps: np.ndarray
    x0: tuple[float, float, float, float]  # roll, heading, pitch, airspeed
    limits: tuple[float, float, float, float] = LIMITS_DEG_MPS  # roll, pitch (deg), airspeed range (m/s) flown


@dataclass(frozen=True)
class Measurement:
    """The fitted point mass (``point_mass`` keys: s, deg/s, m/s^2; a rate limit None is
    none) and the RMS residual of each fitted signal (deg, m/s)."""

    params: Mapping[str, float | None]
    residual: Mapping[str, float]
    airspeed_mps: float


def simulate(params: Mapping[str, Any], flight: Flight, dt_s: float, limits=None) -> dict[str, np.ndarray]:
    """The point mass's roll, heading, pitch and airspeed (rows: steps; columns: the
    candidates, broadcast from ``params``' arrays) under ``flight``'s setpoints, the update of
    :meth:`FakeBackend.step` as arrays (``heading_tau_s`` set; rate limits in rad/s and m/s^2,
    inf for none), within ``limits`` (default: the flight's)."""
    limits = flight.limits if limits is None else limits
    roll_lim, pitch_lim = math.radians(limits[0]), math.radians(limits[1])
    shape = np.broadcast(*[np.asarray(v, dtype=float) for v in params.values()]).shape
    p = {k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in params.items()}
    rate_r = np.where(np.isfinite(p["roll_rate_limit_radps"]), p["roll_rate_limit_radps"], _NO_LIMIT) * dt_s
    rate_v = np.where(np.isfinite(p["airspeed_rate_limit_mps2"]), p["airspeed_rate_limit_mps2"], _NO_LIMIT) * dt_s
    a_r, a_p, a_v = dt_s / p["roll_tau_s"], dt_s / p["pitch_tau_s"], dt_s / p["airspeed_tau_s"]
    roll0, heading0, pitch0, v0 = flight.x0
    roll, cmd, heading = np.full(shape, roll0), np.full(shape, roll0), np.full(shape, heading0)
    pitch, v = np.full(shape, pitch0), np.full(shape, v0)
    n = len(flight.roll_rad)
    out = {k: np.empty((n, *shape)) for k in ("roll_rad", "heading_rad", "pitch_rad", "airspeed_mps")}
    two_pi = 2.0 * math.pi
    for k in range(n):
        herr = np.remainder(flight.sp_heading_rad[k] - heading + math.pi, two_pi) - math.pi
        gain = np.maximum(5.0, v) / (G_MPS2 * p["heading_tau_s"])
        raw = np.clip(gain * herr, -roll_lim, roll_lim)
        cmd = cmd + np.clip(raw - cmd, -rate_r, rate_r)
        roll = roll + (cmd - roll) * a_r
        pitch = pitch + (min(pitch_lim, max(-pitch_lim, flight.sp_pitch_rad[k])) - pitch) * a_p
        v_cmd = min(limits[3], max(limits[2], flight.sp_airspeed_mps[k]))
        v = v + np.clip((v_cmd - v) * a_v, -rate_v, rate_v)
        heading = np.remainder(heading + G_MPS2 * np.tan(roll) / v * dt_s, two_pi)
        out["roll_rad"][k], out["heading_rad"][k], out["pitch_rad"][k], out["airspeed_mps"][k] = roll, heading, pitch, v
    return out


def _wrap(x: np.ndarray) -> np.ndarray:
    return np.remainder(x + math.pi, 2.0 * math.pi) - math.pi


def fit_log(residuals: Callable[..., np.ndarray], ranges: Mapping[str, tuple[float, float]], scan: int = 4,
            rel_step: float = 1e-7) -> dict[str, float]:
    """The parameters within ``ranges`` (low, high > 0) that minimise the sum of squares of
    ``residuals(**arrays)`` (rows: the residuals; columns: the candidates in the arrays):
    :func:`scipy.optimize.least_squares` over their logarithms, bounded, started from the best
    point of a ``scan``-point log grid inside the bounds (a rate limit that never acts has no
    gradient, so a start there would not move). The Jacobian is a forward difference of
    ``rel_step`` in the logarithms, every column in one vectorised call."""
    names = list(ranges)
    lo, hi = (np.log([ranges[k][i] for k in names]) for i in (0, 1))

    def at(x: np.ndarray) -> np.ndarray:  # x: (parameter, candidate) in logs
        return np.asarray(residuals(**{k: np.exp(x[i]) for i, k in enumerate(names)}))

    axes = np.meshgrid(*[np.linspace(a, b, scan + 2)[1:-1] for a, b in zip(lo, hi)], indexing="ij")
    grid = np.array([a.ravel() for a in axes])
    x0 = grid[:, int(np.nanargmin(np.sum(at(grid) ** 2, axis=0)))]

    last = {"x": np.full_like(x0, np.nan), "jac": np.empty(0)}

    def fun(x: np.ndarray) -> np.ndarray:  # the Jacobian's columns in the same call: as cheap as one
        cols = at(np.column_stack([x, x[:, None] + rel_step * np.eye(len(x))]))
        last.update(x=x.copy(), jac=(cols[:, 1:] - cols[:, :1]) / rel_step)
        return cols[:, 0]

    def jac(x: np.ndarray) -> np.ndarray:
        if not np.array_equal(x, last["x"]):
            fun(x)
        return last["jac"]

    sol = optimize.least_squares(fun, x0, jac=jac, bounds=(lo, hi), x_scale=1.0, ftol=1e-10, xtol=1e-10, gtol=1e-10)
    return {k: float(np.exp(sol.x[i])) for i, k in enumerate(names)}


def measured_speeds(envelope: Any) -> tuple[float, float, float]:
    """(trim, low, high) [m/s] of the measurement on an aircraft with ``envelope`` (its
    declaration's, or None): the paper's 15 m/s in 10-20 m/s where the envelope holds them, else
    the same by ``speeds: adapt``'s rule (:meth:`harness.core.aircraft.Envelope.adapted`)."""
    paper = (PAPER_TRIM_MPS, LIMITS_DEG_MPS[2], LIMITS_DEG_MPS[3])
    if envelope is None:
        return paper
    trim, low, high = envelope.adapted(paper, PAPER_TRIM_MPS)
    return trim, low, high


def fly(aircraft: str, airspeed_mps: float = 15.0, backend: Any = None,
        airspeed_range_mps: tuple[float, float] | None = None) -> dict[str, list[Flight]]:
    """The step responses of :func:`measure` on the aircraft's JSBSim model (or on
    ``backend``, any backend at :data:`SIM_RATE_HZ`: the tests fly the point mass), by channel,
    within ``airspeed_range_mps`` (default the paper's 10-20 m/s)."""
    from harness.backends.base import InitialConditions, Limits

    if backend is None:
        from harness.backends.jsbsim import JSBSimBackend

        backend = JSBSimBackend(aircraft=aircraft, sim_rate_hz=SIM_RATE_HZ)
    b = backend
    roll_deg, pitch_deg, v_min, v_max = LIMITS_DEG_MPS
    if airspeed_range_mps is not None:
        v_min, v_max = airspeed_range_mps
    limits = (roll_deg, pitch_deg, v_min, v_max)
    lim = Limits(math.radians(roll_deg), math.radians(pitch_deg), v_min, v_max)

    def one(name: str, schedule: Sequence[tuple[float, Mapping[str, float]]], seconds: float) -> Flight:
        """``schedule``: (time from the step [s], setpoint offsets from the trim; a heading
        offset relative to the heading flown at that time) pairs."""
        trim = b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, airspeed_mps), lim)
        if not trim.ok:
            raise RuntimeError(f"{aircraft}: trim at {airspeed_mps:g} m/s failed: {trim.message}")
        sp = {"heading_rad": 0.0, "pitch_rad": trim.pitch_rad, "airspeed_mps": trim.airspeed_mps}
        b.set_setpoints(**sp)
        b.step_many(int(SIM_RATE_HZ))  # 1 s to settle after the engagement
        s0 = b.state()
        rows: list[tuple[float, ...]] = []
        pending = sorted(schedule, key=lambda e: e[0])
        for k in range(int(seconds * SIM_RATE_HZ)):
            while pending and k >= pending[0][0] * SIM_RATE_HZ:
                offsets = pending.pop(0)[1]
                s = b.state()
                sp = {"heading_rad": s.heading_rad + offsets.get("heading_rad", 0.0) if "heading_rad" in offsets
                      else sp["heading_rad"],
                      "pitch_rad": trim.pitch_rad + offsets.get("pitch_rad", 0.0),
                      "airspeed_mps": trim.airspeed_mps + offsets.get("airspeed_mps", 0.0)}
                b.set_setpoints(**sp)
            b.step()
            s = b.state()
            rows.append((sp["heading_rad"], sp["pitch_rad"], sp["airspeed_mps"],
                         s.roll_rad, s.heading_rad, s.pitch_rad, s.airspeed_mps))
        c = np.asarray(rows).T
        return Flight(name, c[0], c[1], c[2], c[3], c[4], c[5], c[6],
                      x0=(s0.roll_rad, s0.heading_rad, s0.pitch_rad, s0.airspeed_mps), limits=limits)

    r = math.radians
    v_lo, v_hi = v_min - airspeed_mps, v_max - airspeed_mps
    return {
        "lateral": [one("heading +10 deg", [(0.0, {"heading_rad": r(10.0)})], 5.0),
                    one("heading +90 deg", [(0.0, {"heading_rad": r(90.0)})], 7.0),
                    one("bank reversal", [(0.0, {"heading_rad": r(150.0)}), (2.5, {"heading_rad": r(-150.0)})], 5.0)],
        "pitch": [one(f"pitch {d:+g} deg", [(0.0, {"pitch_rad": r(d)})], 3.0) for d in (3.0, -3.0)],
        "airspeed": [one(f"airspeed {airspeed_mps + d:g} m/s and back", [(0.0, {"airspeed_mps": d}), (8.0, {})], 16.0)
                     for d in (v_hi, v_lo, 2.0, -2.0)],
    }


FIXED = {"roll_tau_s": 0.3, "roll_rate_limit_radps": math.inf, "heading_tau_s": 1.0, "pitch_tau_s": 0.4,
         "airspeed_tau_s": 1.5, "airspeed_rate_limit_mps2": math.inf}
"""The parameters a channel's fit does not fit (SI, rad/s)."""
LATERAL_RANGES = {"roll_tau_s": (0.02, 1.0), "roll_rate_limit_radps": (0.1, 20.0), "heading_tau_s": (0.2, 5.0)}
PITCH_RANGES = {"pitch_tau_s": (0.02, 3.0)}
AIRSPEED_RANGES = {"airspeed_tau_s": (0.05, 10.0), "airspeed_rate_limit_mps2": (0.1, 20.0)}
_UNITS = {"roll_rad": ("roll_deg", math.degrees(1.0)), "heading_rad": ("heading_deg", math.degrees(1.0)),
          "pitch_rad": ("pitch_deg", math.degrees(1.0)), "airspeed_mps": ("airspeed_mps", 1.0)}


def errors(flights: Sequence[Flight], signals: Sequence[str], dt_s: float, **params: Any) -> np.ndarray:
    """The fit's residuals (rows; columns: the candidates in ``params``' arrays, over
    :data:`FIXED`): the point mass's ``signals`` less the flights' [deg, m/s], each flight's
    weighted by 1/sqrt(its length), so that the sum of squares is the sum over flights and
    signals of the mean square error."""
    rows = []
    for f in flights:
        sim = simulate({**FIXED, **params}, f, dt_s)
        for sig in signals:
            e = sim[sig] - getattr(f, sig)[:, None]
            rows.append((_wrap(e) if sig == "heading_rad" else e) * (_UNITS[sig][1] / math.sqrt(len(e))))
    return np.concatenate(rows)


def residual(flights: Mapping[str, Sequence[Flight]], params: Mapping[str, float | None],
             dt_s: float = 1.0 / SIM_RATE_HZ) -> dict[str, float]:
    """The RMS error of each fitted signal [deg, m/s] of the point mass ``params`` (the keys of
    :attr:`Measurement.params`) flying ``flights``: the residual of :func:`fit`."""
    si = {k: v for k, v in params.items() if k != "roll_rate_limit_deg_s"}
    si["roll_rate_limit_radps"] = None if (r := params["roll_rate_limit_deg_s"]) is None else math.radians(r)
    p = {k: np.asarray([math.inf if v is None else v]) for k, v in si.items()}
    channels = {"roll_rad": "lateral", "heading_rad": "lateral", "pitch_rad": "pitch", "airspeed_mps": "airspeed"}
    return {_UNITS[sig][0]: math.sqrt(float(np.sum(errors(flights[ch], (sig,), dt_s, **p) ** 2)) / len(flights[ch]))
            for sig, ch in channels.items()}


def fit(flights: Mapping[str, Sequence[Flight]], airspeed_mps: float, dt_s: float = 1.0 / SIM_RATE_HZ) -> Measurement:
    """The point mass that flies ``flights`` (from :func:`fly`) closest to the aircraft: the
    least squares of each channel's signals (:func:`fit_log`), the others at :data:`FIXED`."""
    lateral = fit_log(lambda **p: errors(flights["lateral"], ("roll_rad", "heading_rad"), dt_s, **p), LATERAL_RANGES)
    pitch = fit_log(lambda **p: errors(flights["pitch"], ("pitch_rad",), dt_s, **p), PITCH_RANGES)
    speed = fit_log(lambda **p: errors(flights["airspeed"], ("airspeed_mps",), dt_s, **p), AIRSPEED_RANGES)
    params: dict[str, float | None] = {
        "roll_tau_s": lateral["roll_tau_s"], "pitch_tau_s": pitch["pitch_tau_s"],
        "airspeed_tau_s": speed["airspeed_tau_s"], "heading_tau_s": lateral["heading_tau_s"],
        "roll_rate_limit_deg_s": math.degrees(lateral["roll_rate_limit_radps"]),
        "airspeed_rate_limit_mps2": speed["airspeed_rate_limit_mps2"],
    }
    return Measurement(params=params, residual=residual(flights, params, dt_s), airspeed_mps=airspeed_mps)


def measure(aircraft: str, airspeed_mps: float | None = None) -> Measurement:
    """Fly :func:`fly` on the aircraft's JSBSim model and :func:`fit` the point mass to it, at
    ``airspeed_mps`` (default: :func:`measured_speeds`' trim) within :func:`measured_speeds`' range."""
    from harness.core.aircraft import load_aircraft

    trim, low, high = measured_speeds(load_aircraft(aircraft).envelope)
    v = trim if airspeed_mps is None else airspeed_mps
    return fit(fly(aircraft, v, airspeed_range_mps=(low, high)), v)
