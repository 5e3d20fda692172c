"""The AAPF nonlinear PID (Kownacki & Ambroziak, Sensors 2022, eq. 3-18) as a stateful update.

One :meth:`NonlinearPID.update` per outer-loop step: tracking error in, velocity vector and
inner-loop setpoints out. The reading of the paper is ``docs/equations.md``;
where this code makes one of its choices a one-line comment says so. The hot path is plain
floats and :mod:`math` (a few microseconds in CPython, see ``benchmarks/bench_controller.py``).

Frames: ``e = (e_x, e_y, e_z)`` [m] is the tracked point relative to the UAV along the point's
course, to its right and up; ``r = -e_x`` is the UAV relative to the point along track.
``r >= 0`` (``e_x <= 0``) is the deceleration zone, ``r < 0`` (``e_x > 0``) the acceleration zone.

Per update, with ``n = alpha V_L`` (printed) or ``V_L`` (normalized):

1. accumulators (forward rectangle, never reset during a run):
   ``A_x += r dt``, ``A_y += e_y dt``, ``A_z += e_z dt`` [m s];
2. gated integrals (eq. 8, 10, 11): ``I = A`` if ``A`` and the error have the same sign
   (zero counted as positive), else 0; ``k_I = |I_x|``;
3. x: ``k_D = sign(r) dr/dt`` and the slope ``s = alpha + delta_Ix1 k_I + delta_Dx1 k_D``
   (r >= 0) or ``beta + delta_Ix2 k_I + delta_Dx2 k_D`` (r < 0); ``PID_x = n / (1 + max(0, s) r^2)``
   or ``n + max(0, s) r^2`` (eq. 12, 13);
4. y, z: ``PID_y = P_y + delta_Iy I_y + delta_Dy de_y/dt`` (eq. 9, 14), same for z (eq. 15);
5. turn (eq. 3): rotate ``(PID_x, PID_y)`` by ``a = epsilon psi_L_dot``;
6. setpoints (eq. 16-18): heading offset ``atan2(V_y, V_x)``, pitch
   ``atan2(V_z, |V_xy|)``, airspeed ``|V|``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .gains import Gains, check_x_form

__all__ = [
    "ControllerOutput",
    "NonlinearPID",
    "TERM_NAMES",
    "f_pid_x",
    "gate_integral",
    "heading_setpoint_rad",
    "rotate_by_turn",
    "setpoints",
    "wrap_angle_rad",
    "wrap_heading_rad",
]

_PI = math.pi
_TAU = math.tau
_INF = math.inf
_atan2 = math.atan2
_hypot = math.hypot
_cos = math.cos
_sin = math.sin
_isfinite = math.isfinite


# --- small pure helpers (the reference forms; update() inlines the same arithmetic) -------


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle [rad] to ``(-pi, pi]``."""
    wrapped = math.remainder(angle_rad, _TAU)  # in [-pi, pi]
    return _PI if wrapped <= -_PI else wrapped


def wrap_heading_rad(angle_rad: float) -> float:
    """Wrap a heading [rad] to ``[0, 2 pi)``."""
    wrapped = angle_rad % _TAU
    return 0.0 if wrapped >= _TAU else wrapped  # a tiny negative angle rounds up to 2 pi


def heading_setpoint_rad(leader_course_rad: float, heading_offset_rad: float) -> float:
    """Eq. 16: the heading setpoint ``psi_L + atan2(V_y, V_x)`` [rad], wrapped to ``[0, 2 pi)``."""
    return wrap_heading_rad(leader_course_rad + heading_offset_rad)


def gate_integral(accumulator: float, error: float) -> float:
    """Eq. 8, 10, 11: the conditional integral ``I`` from its accumulator ``A`` and the error.

    ``I = A`` when ``A`` agrees in sign with the error (``error >= 0 and A >= 0``, or
    ``error < 0 and A < 0``), else ``0`` (paper Figures 3 and 4). For x pass ``r = -e_x``.
    """
    return accumulator if (accumulator >= 0.0) == (error >= 0.0) else 0.0


def f_pid_x(
    r_m: float,
    k_i: float,
    k_d: float,
    gains: Gains,
    leader_speed_mps: float,
    x_form: str = "printed",
) -> tuple[float, float]:
    """Eq. 13: the x output ``f_PID(x, I(x), D(x))`` [m/s] and the raw slope inside ``max(0, .)``.

    ``r_m`` is ``-e_x`` [m]; ``k_i = |I_x|`` [m s]; ``k_d = sign(r) dr/dt`` [m/s]. Returns
    ``(PID_x, slope_raw)``; ``f_pid_x(r, 0, 0) == P_x`` (eq. 2) and ``PID_x(0, ., .) = n``.
    """
    # equations.md: x_form "printed" keeps alpha in the numerator, "normalized" drops it
    n = gains.alpha * leader_speed_mps if check_x_form(x_form) == "printed" else leader_speed_mps
    if r_m >= 0.0:  # deceleration zone
        # equations.md: delta_Ix1 in the first branch (the paper prints delta_Ix2)
        slope_raw = gains.alpha + gains.delta_ix1 * k_i + gains.delta_dx1 * k_d
        slope = slope_raw if slope_raw > 0.0 else 0.0  # equations.md: the clamp max(0, .)
        return n / (1.0 + slope * r_m * r_m), slope_raw
    slope_raw = gains.beta + gains.delta_ix2 * k_i + gains.delta_dx2 * k_d
    slope = slope_raw if slope_raw > 0.0 else 0.0
    return n + slope * r_m * r_m, slope_raw  # equations.md: no sgn(x) factor, P_x > 0


def rotate_by_turn(v_x: float, v_y: float, angle_rad: float) -> tuple[float, float]:
    """Eq. 3: rotate ``(v_x, v_y)`` about the vertical by ``angle_rad`` (positive = to the right)."""
    if angle_rad == 0.0:
        return v_x, v_y
    c, s = _cos(angle_rad), _sin(angle_rad)
    return v_x * c - v_y * s, v_x * s + v_y * c


def setpoints(v_x: float, v_y: float, v_z: float) -> tuple[float, float, float]:
    """Eq. 16-18: ``(heading offset [rad] in (-pi, pi], pitch [rad], airspeed [m/s])``."""
    heading = _atan2(v_y, v_x)
    if heading == -_PI:  # atan2(-0.0, negative); keep the interval (-pi, pi]
        heading = _PI
    return heading, _atan2(v_z, _hypot(v_x, v_y)), _hypot(v_x, v_y, v_z)


# --- the result ---------------------------------------------------------------------------


class ControllerOutput(NamedTuple):
    """One update's result: the command and every term, for logging. Immutable.

    A ``NamedTuple`` rather than a frozen slots dataclass: with this many fields the frozen
    dataclass ``__init__`` alone costs about 3.5 us, more than the rest of the update.
    Units: speeds [m/s], accumulators and integrals [m s], angles [rad], x slopes [1/m^2]
    times whatever ``V_L`` scaling the gain carries (see :mod:`aapf_pid.gains`).
    """

    velocity_mps: tuple[float, float, float]  # (V_x, V_y, V_z) after the turn rotation (eq. 3)
    heading_offset_rad: float  # eq. 16 relative to the point's course, in (-pi, pi]
    pitch_rad: float  # eq. 17, positive = nose up
    airspeed_mps: float  # eq. 18, unsaturated
    accel_zone: bool  # e_x > 0 (UAV behind the point); False = deceleration zone
    p_x: float  # eq. 2 proportional terms, m/s
    p_y: float
    p_z: float
    acc_x: float  # raw accumulators A: of r = -e_x, of e_y, of e_z [m s]
    acc_y: float
    acc_z: float
    i_x: float  # gated integrals I (eq. 8, 10, 11) [m s]
    i_y: float
    i_z: float
    k_i: float  # |I_x| [m s]
    rate_x: float  # error rates used, de/dt [m/s] (given, or finite difference)
    rate_y: float
    rate_z: float
    k_d: float  # d|r|/dt = sign(r) dr/dt [m/s]
    i_contrib_x: float  # delta_Ix(1|2) * k_I: integral contribution to the x slope
    i_contrib_y: float  # delta_Iy * I_y [m/s]
    i_contrib_z: float  # delta_Iz * I_z [m/s]
    d_contrib_x: float  # delta_Dx(1|2) * k_D: derivative contribution to the x slope
    d_contrib_y: float  # delta_Dy * de_y/dt [m/s]
    d_contrib_z: float  # delta_Dz * de_z/dt [m/s]
    slope_x_raw: float  # the value inside max(0, .) of eq. 13
    slope_x: float  # max(0, slope_x_raw), the slope used
    clamp_active: bool  # slope_x_raw < 0
    pid_x: float  # eq. 12, 14, 15 outputs before the rotation [m/s]
    pid_y: float
    pid_z: float
    turn_angle_rad: float  # epsilon * psi_L_dot

    @property
    def zone(self) -> str:
        """``"acceleration"`` (``e_x > 0``) or ``"deceleration"`` (``e_x <= 0``)."""
        return "acceleration" if self.accel_zone else "deceleration"

    @classmethod
    def term_names(cls) -> tuple[str, ...]:
        """Keys of :meth:`terms`, in order (CSV column names)."""
        return TERM_NAMES

    def as_dict(self) -> dict[str, float]:
        """Every scalar as a flat ``{field: float}`` dict; ``velocity_mps`` becomes ``vel_x/y/z``."""
        v_x, v_y, v_z = self[0]
        return dict(zip(_FLAT_NAMES, (v_x, v_y, v_z, *map(float, self[1:])), strict=True))

    def terms(self) -> dict[str, float]:
        """:meth:`as_dict` with keys prefixed ``term_`` (``term_p_x``, ...): the logged columns."""
        v_x, v_y, v_z = self[0]
        return dict(zip(TERM_NAMES, (v_x, v_y, v_z, *map(float, self[1:])), strict=True))


_FLAT_NAMES = ("vel_x", "vel_y", "vel_z") + ControllerOutput._fields[1:]
TERM_NAMES = tuple("term_" + name for name in _FLAT_NAMES)
"""Keys of :meth:`ControllerOutput.terms`: ``term_vel_x``, ..., ``term_turn_angle_rad``."""

_new_output = tuple.__new__


def _output(flat: tuple[float | bool, ...]) -> ControllerOutput:
    """:meth:`NonlinearPID.step`'s flat tuple as the :class:`ControllerOutput` it lists."""
    return _new_output(ControllerOutput, ((flat[0], flat[1], flat[2]), *flat[3:]))


# --- the controller -----------------------------------------------------------------------


class NonlinearPID:
    """The AAPF nonlinear PID (eq. 3-18) with its integral accumulators and last error.

    ``NonlinearPID(gains, x_form="printed")``; ``x_form`` in :data:`aapf_pid.X_FORMS`.
    """

    __slots__ = ("_gains", "_x_form", "_printed", "_k", "_acc_x", "_acc_y", "_acc_z", "_prev")
    _prev: tuple[float, float, float] | None  # the last error, for the finite difference

    def __init__(self, gains: Gains, x_form: str = "printed") -> None:
        if not isinstance(gains, Gains):
            raise TypeError(f"gains must be a Gains, got {type(gains).__name__}")
        self._gains = gains
        self._x_form = check_x_form(x_form)
        self._printed = x_form == "printed"
        g = gains
        self._k = (
            g.alpha, g.beta, g.gamma, g.epsilon,
            g.delta_ix1, g.delta_ix2, g.delta_iy, g.delta_iz,
            g.delta_dx1, g.delta_dx2, g.delta_dy, g.delta_dz,
        )  # fmt: skip
        self.reset()

    @property
    def gains(self) -> Gains:
        return self._gains

    @property
    def x_form(self) -> str:
        return self._x_form

    @property
    def accumulators_ms(self) -> tuple[float, float, float]:
        """The raw integral accumulators ``(A_x of r, A_y, A_z)`` [m s]."""
        return self._acc_x, self._acc_y, self._acc_z

    def reset(self) -> None:
        """Zero the accumulators and forget the last error (the next finite difference is 0)."""
        self._acc_x = 0.0
        self._acc_y = 0.0
        self._acc_z = 0.0
        self._prev = None

    def __repr__(self) -> str:
        return f"NonlinearPID({self._gains!r}, x_form={self._x_form!r})"

    def update(
        self,
        error_m: tuple[float, float, float],
        error_rate_mps: tuple[float, float, float] | None = None,
        *,
        leader_speed_mps: float,
        leader_course_rate_radps: float = 0.0,
        dt_s: float,
    ) -> ControllerOutput:
        """Advance one step of ``dt_s`` [s] and return the command (eq. 3-18).

        ``error_m``: ``(e_x, e_y, e_z)`` [m], point relative to the UAV (ahead, right, up).
        ``error_rate_mps``: ``d e / dt`` [m/s] in the same axes, or ``None`` for the finite
        difference of successive errors (zero on the first call after construction/reset).
        ``leader_speed_mps``: ``V_L`` >= 0; ``leader_course_rate_radps``: ``psi_L_dot``,
        positive turning right. Non-finite inputs or ``dt_s <= 0`` raise ``ValueError``
        before any state changes.
        """
        ex, ey, ez = error_m
        if error_rate_mps is not None:
            rx, ry, rz = error_rate_mps
            return _output(self.step(ex, ey, ez, rx, ry, rz, leader_speed_mps, leader_course_rate_radps, dt_s))
        # the finite difference: the same checks as step(), in the same order, before the division
        if not 0.0 < dt_s < _INF:
            raise ValueError(f"dt_s must be finite and > 0, got {dt_s!r}")
        if not 0.0 <= leader_speed_mps < _INF:
            raise ValueError(f"leader_speed_mps must be finite and >= 0, got {leader_speed_mps!r}")
        prev = self._prev
        if prev is None:
            rx = ry = rz = 0.0
        else:
            rx = (ex - prev[0]) / dt_s
            ry = (ey - prev[1]) / dt_s
            rz = (ez - prev[2]) / dt_s
        if not _isfinite(ex + ey + ez + rx + ry + rz + leader_course_rate_radps):
            _raise_non_finite(error_m, (rx, ry, rz), True, leader_course_rate_radps)
        return _output(self.step(ex, ey, ez, rx, ry, rz, leader_speed_mps, leader_course_rate_radps, dt_s))

    def step(
        self,
        ex: float,
        ey: float,
        ez: float,
        rx: float,
        ry: float,
        rz: float,
        leader_speed_mps: float,
        leader_course_rate_radps: float,
        dt_s: float,
    ) -> tuple[float | bool, ...]:
        """:meth:`update` with every input a positional float and a plain tuple out (the
        loop's call: no keywords, no named tuple to build and free, each a third of the
        law's cost): the error ``(ex, ey, ez)`` [m] and its rate ``(rx, ry, rz)`` [m/s] in
        the point's axes, ``V_L`` [m/s], ``psi_L_dot`` [rad/s], ``dt_s`` [s] (eq. 3-18).
        Returns the values of :meth:`ControllerOutput.terms` in :data:`TERM_NAMES` order
        (``V_x, V_y, V_z``, heading offset, pitch, airspeed, ...; the two flags as bools).
        The same checks as :meth:`update`, before any state changes."""
        if not 0.0 < dt_s < _INF:
            raise ValueError(f"dt_s must be finite and > 0, got {dt_s!r}")
        if not 0.0 <= leader_speed_mps < _INF:
            raise ValueError(f"leader_speed_mps must be finite and >= 0, got {leader_speed_mps!r}")
        if not _isfinite(ex + ey + ez + rx + ry + rz + leader_course_rate_radps):
            _raise_non_finite((ex, ey, ez), (rx, ry, rz), False, leader_course_rate_radps)

        alpha, beta, gamma, eps, dix1, dix2, diy, diz, ddx1, ddx2, ddy, ddz = self._k
        self._prev = (ex, ey, ez)

        # integrals: forward rectangle, then the gate on the new value (equations.md)
        r = -ex  # equations.md: the x axis works in r = -e_x (UAV relative to the point)
        acc_x = self._acc_x + r * dt_s  # equations.md: A_x integrates r, not e_x
        acc_y = self._acc_y + ey * dt_s
        acc_z = self._acc_z + ez * dt_s
        self._acc_x = acc_x
        self._acc_y = acc_y
        self._acc_z = acc_z
        i_x = acc_x if (acc_x >= 0.0) == (r >= 0.0) else 0.0
        i_y = acc_y if (acc_y >= 0.0) == (ey >= 0.0) else 0.0
        i_z = acc_z if (acc_z >= 0.0) == (ez >= 0.0) else 0.0
        k_i = abs(i_x)  # equations.md: |I_x| in the slope, not I(x)

        # x axis (eq. 12, 13): the integral and derivative change the slope of the active branch
        # equations.md: x_form "printed" keeps alpha in the numerator, "normalized" drops it
        n = alpha * leader_speed_mps if self._printed else leader_speed_mps
        if r >= 0.0:  # deceleration zone
            k_d = -rx  # equations.md: k_D = sign(r) dr/dt, dr/dt = -de_x/dt; sign(0) = +1
            i_contrib_x = dix1 * k_i  # equations.md: delta_Ix1 here (the paper prints delta_Ix2)
            d_contrib_x = ddx1 * k_d
            slope_raw = alpha + i_contrib_x + d_contrib_x
            slope = slope_raw if slope_raw > 0.0 else 0.0  # equations.md: the clamp max(0, .)
            p_x = n / (1.0 + alpha * r * r)
            pid_x = n / (1.0 + slope * r * r)
            accel = False
        else:  # acceleration zone
            k_d = rx
            i_contrib_x = dix2 * k_i
            d_contrib_x = ddx2 * k_d
            slope_raw = beta + i_contrib_x + d_contrib_x
            slope = slope_raw if slope_raw > 0.0 else 0.0
            p_x = n + beta * r * r  # equations.md: no sgn(x) factor, P_x > 0
            pid_x = n + slope * r * r
            accel = True

        # y and z axes (eq. 9, 14, 15): integral and derivative add
        p_y = gamma * ey * abs(ey)
        p_z = gamma * ez * abs(ez)
        i_contrib_y = diy * i_y
        i_contrib_z = diz * i_z
        d_contrib_y = ddy * ry
        d_contrib_z = ddz * rz
        pid_y = p_y + i_contrib_y + d_contrib_y
        pid_z = p_z + i_contrib_z + d_contrib_z

        # turn feed-forward (eq. 3), then setpoints (eq. 16-18)
        angle = eps * leader_course_rate_radps
        if angle == 0.0:
            vx = pid_x
            vy = pid_y
        else:
            c = _cos(angle)
            s = _sin(angle)
            vx = pid_x * c - pid_y * s
            vy = pid_x * s + pid_y * c
        # equations.md: eq. 16-18 take the rotated V (the paper prints PID(x), PID(y))
        heading = _atan2(vy, vx)
        if heading == -_PI:  # defensive: only atan2(-0.0, negative); keep (-pi, pi]
            heading = _PI
        pitch = _atan2(pid_z, _hypot(vx, vy))
        airspeed = _hypot(vx, vy, pid_z)

        return (
            vx, vy, pid_z, heading, pitch, airspeed, accel,
            p_x, p_y, p_z, acc_x, acc_y, acc_z, i_x, i_y, i_z, k_i,
            rx, ry, rz, k_d, i_contrib_x, i_contrib_y, i_contrib_z, d_contrib_x, d_contrib_y, d_contrib_z,
            slope_raw, slope, slope_raw < 0.0, pid_x, pid_y, pid_z, angle,
        )  # fmt: skip


def _raise_non_finite(error_m, rates, differenced: bool, course_rate) -> None:
    for i, (axis, value) in enumerate(zip("xyz", error_m, strict=True)):
        if not _isfinite(value):
            raise ValueError(f"error_m[{i}] (e_{axis}) must be finite, got {value!r}")
    for i, (axis, value) in enumerate(zip("xyz", rates, strict=True)):
        if not _isfinite(value):
            source = "the finite difference of error_m" if differenced else "error_rate_mps"
            raise ValueError(f"{source}[{i}] (de_{axis}/dt) must be finite, got {value!r}")
    if not _isfinite(course_rate):
        raise ValueError(f"leader_course_rate_radps must be finite, got {course_rate!r}")
    raise ValueError(  # finite parts whose sum overflows
        f"inputs too large: error_m={tuple(error_m)!r}, error rates={tuple(rates)!r}"
    )
