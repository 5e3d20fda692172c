"""The asymmetrical artificial potential field: potential, gradient, velocity field (eq. 1-5).

Grid functions for plotting the paper's Figures 1 and 2: numpy arrays (or scalars) of the
tracking error in, arrays out, all broadcast to one shape. Frames and signs are those of
``docs/equations.md``: ``e = (e_x, e_y, e_z)`` is the tracked point relative to
the UAV (ahead, right, above positive), ``r = -e_x`` is the UAV relative to the point along
track; ``r >= 0`` (``e_x <= 0``) is the deceleration zone, ``r < 0`` the acceleration zone.

The paper's coordinates are ``(r, e_y, e_z)``: in them the gradient of ``U`` is exactly the
proportional terms ``(P_x, P_y, P_z)`` of :mod:`aapf_pid.controller`, with the numerator
``n = alpha * V_L`` (``x_form="printed"``) or ``n = V_L`` (``"normalized"``):

    P_x = n / (1 + alpha r^2)      r >= 0          P_y = gamma sgn(e_y) e_y^2
    P_x = n + beta r^2             r <  0          P_z = gamma sgn(e_z) e_z^2

The potential is their antiderivative, zero at ``e = 0`` (eq. 1, recomputed):

    U_x(r) = n * atan(sqrt(alpha) r) / sqrt(alpha)     r >= 0   (= n r if alpha = 0)
    U_x(r) = n r + beta r^3 / 3                        r <  0
    U_y    = gamma |e_y|^3 / 3,   U_z = gamma |e_z|^3 / 3,   U = U_x + U_y + U_z

since d/dr [atan(sqrt(alpha) r) / sqrt(alpha)] = 1 / (1 + alpha r^2). For the printed form
``U_x = sqrt(alpha) V_L atan(sqrt(alpha) r)``; the paper prints ``V_L atan(alpha x)``, whose
derivative ``alpha V_L / (1 + alpha^2 x^2)`` is not its own eq. 2. ``U_x`` increases with ``r``
and is negative for ``r < 0`` (as eq. 1 prints it): ``P_x`` is a forward speed, not a
descent direction, so only ``U_y + U_z`` has its minimum (zero) on the x axis.

Agreement with :class:`aapf_pid.NonlinearPID` with zero integral and derivative is exact
(same operations in the same order; the turn's sine and cosine are scalars from ``math``).
"""

from __future__ import annotations

import math

import numpy as np

from .gains import Gains, check_x_form

__all__ = [
    "x_numerator_mps",
    "potential",
    "potential_gradient",
    "velocity_field",
    "equilibrium_error_x_m",
]


def x_numerator_mps(gains: Gains, leader_speed_mps: float, x_form: str = "printed") -> float:
    """The x-axis speed at zero along-track error, ``n`` [m/s]: ``alpha * V_L`` or ``V_L``."""
    # equations.md: x_form "printed" keeps alpha in the numerator, "normalized" drops it
    if check_x_form(x_form) == "printed":
        return gains.alpha * leader_speed_mps
    return float(leader_speed_mps)


def _grid(e_x, e_y, e_z):
    return np.broadcast_arrays(
        np.asarray(e_x, dtype=float), np.asarray(e_y, dtype=float), np.asarray(e_z, dtype=float)
    )


def potential(e_x, e_y, e_z, gains: Gains, leader_speed_mps: float, x_form: str = "printed"):
    """The asymmetrical potential ``U(e)`` of eq. 1 (recomputed, see module docstring) [m^2/s].

    Arguments are the tracking error components [m] (arrays or scalars, broadcast) and the
    tracked point's speed ``V_L`` [m/s]. Returns an array of the broadcast shape.
    """
    ex, ey, ez = _grid(e_x, e_y, e_z)
    n = x_numerator_mps(gains, leader_speed_mps, x_form)
    r = -ex  # equations.md: the x formulas are written in r = -e_x
    alpha, beta, gamma = gains.alpha, gains.beta, gains.gamma
    if alpha > 0.0:
        root = math.sqrt(alpha)
        u_decel = n * np.arctan(root * r) / root
    else:
        u_decel = n * r  # limit of atan(sqrt(a) r) / sqrt(a) as a -> 0
    u_accel = n * r + beta * r * r * r / 3.0
    u_x = np.where(r >= 0.0, u_decel, u_accel)
    u_y = gamma * np.abs(ey) ** 3 / 3.0
    u_z = gamma * np.abs(ez) ** 3 / 3.0
    return u_x + u_y + u_z


def potential_gradient(e_x, e_y, e_z, gains: Gains, leader_speed_mps: float, x_form: str = "printed"):
    """Gradient of ``U`` in the paper's coordinates ``(r, e_y, e_z)``: ``(P_x, P_y, P_z)`` [m/s].

    Eq. 2 (and eq. 5): the proportional terms of the nonlinear PID. Returns three arrays of
    the broadcast shape. ``P_x > 0`` whenever ``n > 0`` (equations.md: no ``sgn(x)`` factor).
    """
    ex, ey, ez = _grid(e_x, e_y, e_z)
    n = x_numerator_mps(gains, leader_speed_mps, x_form)
    r = -ex
    alpha, beta, gamma = gains.alpha, gains.beta, gains.gamma
    p_decel = n / (1.0 + alpha * r * r)
    p_accel = n + beta * r * r
    p_x = np.where(r >= 0.0, p_decel, p_accel)
    p_y = gamma * ey * np.abs(ey)  # = gamma sgn(e_y) e_y^2
    p_z = gamma * ez * np.abs(ez)
    return p_x, p_y, p_z


def velocity_field(
    e_x,
    e_y,
    e_z,
    gains: Gains,
    leader_speed_mps: float,
    x_form: str = "printed",
    leader_course_rate_radps: float = 0.0,
):
    """The velocity field ``V_iS`` of eq. 3 [m/s], in the tracked point's axes.

    The gradient (P terms) rotated about the vertical by ``a = epsilon * psi_L_dot`` towards
    the point's turn (``psi_L_dot`` [rad/s], positive = turning right). This is what
    :meth:`aapf_pid.NonlinearPID.update` returns as ``velocity_mps`` when every integral and
    derivative contribution is zero. Returns ``(V_x, V_y, V_z)`` arrays.
    """
    p_x, p_y, p_z = potential_gradient(e_x, e_y, e_z, gains, leader_speed_mps, x_form)
    angle = gains.epsilon * leader_course_rate_radps
    if angle == 0.0:
        return p_x.copy(), p_y.copy(), p_z.copy()
    c, s = math.cos(angle), math.sin(angle)
    return p_x * c - p_y * s, p_x * s + p_y * c, p_z.copy()


def equilibrium_error_x_m(gains: Gains, leader_speed_mps: float, x_form: str = "printed") -> float:
    """Along-track error ``e_x`` [m] where the field's forward speed ``P_x`` equals ``V_L``.

    With P alone, no wind and a straight point, this is where the UAV settles. Normalized
    form: 0. Printed form (``n = alpha V_L``):

    - ``alpha >= 1``: deceleration branch, ``alpha V_L / (1 + alpha r^2) = V_L`` gives
      ``r^2 = (alpha - 1) / alpha``, so ``e_x = -sqrt((alpha - 1) / alpha)``: the UAV
      flies ``0.949 m`` ahead of the point for ``alpha = 10``;
    - ``alpha < 1``: acceleration branch, ``alpha V_L + beta r^2 = V_L`` gives
      ``e_x = +sqrt((1 - alpha) V_L / beta)`` behind the point (``inf`` if ``beta = 0``).

    ``V_L = 0`` returns 0.
    """
    if check_x_form(x_form) == "normalized" or leader_speed_mps == 0.0:
        return 0.0
    alpha, beta = gains.alpha, gains.beta
    if alpha >= 1.0:
        return -math.sqrt((alpha - 1.0) / alpha)
    if beta == 0.0:
        return math.inf
    return math.sqrt((1.0 - alpha) * leader_speed_mps / beta)
