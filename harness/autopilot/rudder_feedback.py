"""The rudder as a model's FCS moves it: the record :mod:`harness.autopilot.yaw_fcs` fits and
:class:`harness.autopilot.inner_identify.Plants` carries (apart from both, so neither imports the
other for it)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RudderFeedback:
    """The rudder as the FCS moves it: ``per_command_rad`` of surface per unit command through a
    lag of ``tau_s`` [s], ``per_r_s`` [rad per rad/s of yaw rate], ``per_beta`` [rad per rad of
    sideslip]; ``r2`` of the fit."""

    per_command_rad: float
    tau_s: float
    per_r_s: float
    per_beta: float
    r2: float
