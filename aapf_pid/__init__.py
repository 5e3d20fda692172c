"""The AAPF nonlinear PID of Kownacki & Ambroziak (Sensors 2022, 22(15), 5474) as a pure library.

No simulator, no configuration files, no plotting, no I/O: the control law of the paper's
Sections 2-5 as read in ``docs/equations.md`` (see ``docs/controller.md``).

- :class:`Gains`, :data:`X_FORMS` (:mod:`aapf_pid.gains`);
- :class:`NonlinearPID`, :class:`ControllerOutput`, :data:`TERM_NAMES` and the pure pieces of
  one update (:mod:`aapf_pid.controller`);
- the potential, its gradient and the velocity field on grids (:mod:`aapf_pid.field`);
- the opt-in departures from the paper, :class:`Escapes`, :class:`EscapedPID`, :func:`make_pid`,
  and the air-data pieces two of them use, :class:`WindEstimator`, :func:`wind_triangle`,
  :class:`AlphaEstimator`, and :class:`AirData`, which applies both to any law's setpoints
  (:mod:`aapf_pid.escapes`, :mod:`aapf_pid.air_data`; the defaults are the paper's law).
"""

from .air_data import PITCH_REFERENCES, WIND_CORRECTIONS, AirData, AlphaEstimator, WindEstimator, wind_triangle
from .controller import (
    TERM_NAMES,
    ControllerOutput,
    NonlinearPID,
    f_pid_x,
    gate_integral,
    heading_setpoint_rad,
    rotate_by_turn,
    setpoints,
    wrap_angle_rad,
    wrap_heading_rad,
)
from .escapes import AIRSPEED_COMMANDS, X_INTEGRAL_RESETS, EscapedPID, Escapes, escaped_setpoints, make_pid
from .field import equilibrium_error_x_m, potential, potential_gradient, velocity_field, x_numerator_mps
from .gains import X_FORMS, Gains, check_x_form

__all__ = [
    "X_FORMS",
    "TERM_NAMES",
    "Gains",
    "check_x_form",
    "NonlinearPID",
    "ControllerOutput",
    "f_pid_x",
    "gate_integral",
    "rotate_by_turn",
    "setpoints",
    "heading_setpoint_rad",
    "wrap_angle_rad",
    "wrap_heading_rad",
    "potential",
    "potential_gradient",
    "velocity_field",
    "equilibrium_error_x_m",
    "x_numerator_mps",
    "AIRSPEED_COMMANDS",
    "X_INTEGRAL_RESETS",
    "Escapes",
    "EscapedPID",
    "escaped_setpoints",
    "make_pid",
    "WIND_CORRECTIONS",
    "PITCH_REFERENCES",
    "WindEstimator",
    "AlphaEstimator",
    "AirData",
    "wind_triangle",
]
