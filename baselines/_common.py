"""Pieces shared by the baseline laws: validated output limits and small numeric helpers.

Pure Python (``math`` only), like :mod:`aapf_pid`: no simulator, configuration or plotting.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from numbers import Real
from typing import Any

_TAU = math.tau


def clamp(value: float, lo: float, hi: float) -> float:
    """``value`` limited to ``[lo, hi]``."""
    return lo if value < lo else hi if value > hi else value


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap to ``(-pi, pi]``."""
    wrapped = math.remainder(angle_rad, _TAU)
    return math.pi if wrapped <= -math.pi else wrapped


def check_real(owner: str, name: str, value: Any, *, positive: bool = False, nonneg: bool = True) -> float:
    """``value`` as a finite float, else ``ValueError`` naming ``owner.name`` and the value."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{owner}.{name} must be a finite real number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{owner}.{name} must be finite, got {value!r}")
    if positive and not v > 0.0:
        raise ValueError(f"{owner}.{name} must be > 0, got {value!r}")
    if nonneg and v < 0.0:
        raise ValueError(f"{owner}.{name} must be >= 0, got {value!r}")
    return v


def validate_fields(obj: Any, positive: tuple[str, ...] = (), flags: tuple[str, ...] = ()) -> None:
    """Validate every field of a frozen gains dataclass in place (floats >= 0; ``positive`` > 0;
    ``flags`` must be ``bool``). Stores the floats back as ``float``."""
    owner = type(obj).__name__
    for f in fields(obj):
        value = getattr(obj, f.name)
        if f.name in flags:
            if not isinstance(value, bool):
                raise ValueError(f"{owner}.{f.name} must be True or False, got {value!r}")
            continue
        object.__setattr__(obj, f.name, check_real(owner, f.name, value, positive=f.name in positive))


@dataclass(frozen=True, slots=True, kw_only=True)
class OutputLimits:
    """Saturations the laws clamp their own outputs to (and stop integrating against).

    The defaults are the paper's (Section 5): airspeed 10-20 m/s, pitch +-15 deg, roll +-30 deg.
    The harness passes the scenario's ``limits`` here, so a controller never asks for more than
    the aircraft's autopilot will give it.
    """

    airspeed_min_mps: float = 10.0
    airspeed_max_mps: float = 20.0
    pitch_max_rad: float = math.radians(15.0)
    roll_max_rad: float = math.radians(30.0)

    def __post_init__(self) -> None:
        validate_fields(self, positive=("airspeed_min_mps", "airspeed_max_mps", "pitch_max_rad", "roll_max_rad"))
        if self.airspeed_min_mps >= self.airspeed_max_mps:
            raise ValueError(
                f"OutputLimits.airspeed_min_mps must be below airspeed_max_mps, got {self.airspeed_min_mps!r}"
            )
        if self.pitch_max_rad >= math.pi / 2 or self.roll_max_rad >= math.pi / 2:
            raise ValueError(
                f"OutputLimits: pitch_max_rad and roll_max_rad must be below pi/2, got "
                f"{self.pitch_max_rad!r}, {self.roll_max_rad!r}"
            )


def check_inputs(error_m, rates, leader_speed_mps: float, dt_s: float) -> None:
    if not 0.0 < dt_s < math.inf:
        raise ValueError(f"dt_s must be finite and > 0, got {dt_s!r}")
    if not 0.0 <= leader_speed_mps < math.inf:
        raise ValueError(f"leader_speed_mps must be finite and >= 0, got {leader_speed_mps!r}")
    # strict=False: a wrong length is the caller's to report, where it unpacks the tuple
    for i, (axis, value) in enumerate(zip("xyz", error_m, strict=False)):
        if not math.isfinite(value):
            raise ValueError(f"error_m[{i}] (e_{axis}) must be finite, got {value!r}")
    for i, (axis, value) in enumerate(zip("xyz", rates, strict=False)):
        if not math.isfinite(value):
            raise ValueError(f"error rate [{i}] (de_{axis}/dt) must be finite, got {value!r}")


def bounded_integral(acc: float, err: float, dt_s: float, ki: float, i_max: float) -> float:
    """The accumulator ``acc`` advanced by ``err * dt_s`` (forward rectangle), then bounded so
    that its contribution ``|ki acc| <= i_max`` (no bound for ``ki == 0``)."""
    acc += err * dt_s
    if ki > 0.0:
        bound = i_max / ki
        acc = clamp(acc, -bound, bound)
    return acc


def speed_pi(acc: float, err_x_m: float, dt_s: float, leader_speed_mps: float, kp: float, ki: float,
             i_max_mps: float, limits: OutputLimits) -> tuple[float, float, bool]:
    """The along-track speed PI of the pursuit-style laws: airspeed ``V_L + kp e_x + ki A_x``
    [m/s] clamped to the limits, ``A_x`` bounded by :func:`bounded_integral` and not advanced in
    a step where the command is beyond a limit on the error's side (conditional integration).
    Returns ``(A_x, airspeed, saturated)``."""
    a = bounded_integral(acc, err_x_m, dt_s, ki, i_max_mps)
    v = leader_speed_mps + kp * err_x_m + ki * a
    if (v > limits.airspeed_max_mps and err_x_m > 0.0) or (v < limits.airspeed_min_mps and err_x_m < 0.0):
        a = acc
        v = leader_speed_mps + kp * err_x_m + ki * a
    saturated = not limits.airspeed_min_mps <= v <= limits.airspeed_max_mps
    return a, clamp(v, limits.airspeed_min_mps, limits.airspeed_max_mps), saturated


def pitch_pi(acc: float, err_z_m: float, dt_s: float, kp: float, ki: float, i_max_rad: float,
             pitch_max_rad: float) -> tuple[float, float, bool]:
    """The vertical pitch PI of the pursuit-style laws: ``kp e_z + ki A_z`` [rad] clamped to
    ``+-pitch_max_rad``, with the same two anti-windup layers as :func:`speed_pi`.
    Returns ``(A_z, pitch, saturated)``."""
    a = bounded_integral(acc, err_z_m, dt_s, ki, i_max_rad)
    th = kp * err_z_m + ki * a
    if abs(th) > pitch_max_rad and (th > 0.0) == (err_z_m > 0.0) and err_z_m != 0.0:
        a = acc
        th = kp * err_z_m + ki * a
    return a, clamp(th, -pitch_max_rad, pitch_max_rad), abs(th) > pitch_max_rad
