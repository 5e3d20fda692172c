"""The raw log of one UAV's updates and the time series made from it.

A row per controller update: the state (``STATE_FIELDS``, :class:`AircraftState` order, SI),
then :data:`LOOP_FIELDS`, then the controller's terms. Degrees, wraps and the tracked point's
columns are made once, vectorised, by :func:`timeseries_array` (elementwise: a block of rows
gives the bits of the whole).
"""

from __future__ import annotations

import math

import numpy as np

from harness.backends import STATE_FIELDS
from harness.sim.leader import LeaderTrajectory

_DEG = 180.0 / math.pi

BASE_COLUMNS: tuple[str, ...] = (
    "time_s",
    "error_x_m", "error_y_m", "error_z_m",
    "error_rate_x_mps", "error_rate_y_mps", "error_rate_z_mps",
    "leader_north_m", "leader_east_m", "leader_alt_m", "leader_course_deg", "leader_speed_mps",
    "uav_north_m", "uav_east_m", "uav_alt_m",
    "airspeed_mps", "groundspeed_mps",
    "roll_deg", "pitch_deg", "heading_deg", "alpha_deg", "beta_deg",
    "heading_setpoint_deg", "pitch_setpoint_deg", "airspeed_setpoint_mps",
    "heading_offset_deg",
    "wind_north_mps", "wind_east_mps", "wind_down_mps",
    "gust_north_mps", "gust_east_mps", "gust_down_mps",
    "throttle", "aileron_deg", "elevator_deg", "rudder_deg",
)

LOOP_FIELDS = ("error_x_m", "error_y_m", "error_z_m", "error_rate_x_mps", "error_rate_y_mps", "error_rate_z_mps",
               "heading_setpoint_rad", "pitch_setpoint_rad", "airspeed_setpoint_mps", "heading_offset_rad",
               "gust_north_mps", "gust_east_mps", "gust_down_mps")


def timeseries_array(log: np.ndarray, traj: LeaderTrajectory, controller_rate_hz: float,
                     columns: tuple[str, ...], start: int = 0) -> np.ndarray:
    """The time series (``BASE_COLUMNS`` + terms) from the raw log, vectorised: a C-ordered
    float64 array, a row per update (``RunResult.data``); ``log`` holds the raw rows from
    update ``start`` on, ``traj`` the tracked point's true path (elementwise arithmetic: a
    block gives the same bits as the whole)."""
    rows = len(log)
    end = start + rows
    ns = len(STATE_FIELDS)
    st = {name: log[:, i] for i, name in enumerate(STATE_FIELDS)}
    lp = {name: log[:, ns + i] for i, name in enumerate(LOOP_FIELDS)}
    out = np.empty((rows, len(columns)))
    cols = (
        np.arange(start, end) * (1.0 / controller_rate_hz),
        lp["error_x_m"], lp["error_y_m"], lp["error_z_m"],
        lp["error_rate_x_mps"], lp["error_rate_y_mps"], lp["error_rate_z_mps"],
        traj.north_m[start:end], traj.east_m[start:end], traj.alt_m[start:end],
        (traj.course_rad[start:end] * _DEG) % 360.0, traj.speed_mps[start:end],
        st["north_m"], st["east_m"], st["alt_m"],
        st["airspeed_mps"], st["groundspeed_mps"],
        st["roll_rad"] * _DEG, st["pitch_rad"] * _DEG, (st["heading_rad"] * _DEG) % 360.0, st["alpha_rad"] * _DEG,
        st["beta_rad"] * _DEG,
        lp["heading_setpoint_rad"] * _DEG, lp["pitch_setpoint_rad"] * _DEG, lp["airspeed_setpoint_mps"],
        lp["heading_offset_rad"] * _DEG,
        st["wind_north_mps"], st["wind_east_mps"], st["wind_down_mps"],
        lp["gust_north_mps"], lp["gust_east_mps"], lp["gust_down_mps"],
        st["throttle"], st["aileron_rad"] * _DEG, st["elevator_rad"] * _DEG, st["rudder_rad"] * _DEG,
    )
    assert len(cols) == len(BASE_COLUMNS)
    for i, col in enumerate(cols):
        out[:, i] = col
    out[:, len(BASE_COLUMNS):] = log[:, ns + len(LOOP_FIELDS):]
    return out
