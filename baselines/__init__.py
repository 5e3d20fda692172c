"""Baseline outer-loop laws to fly beside the AAPF-PID, as a pure library.

Like :mod:`aapf_pid`: no simulator, no configuration files, no plotting, no I/O. Each law
takes the tracking error in the tracked point's axes (x ahead, y right, z up; ``e`` = point
minus UAV) and returns the same three setpoints as the AAPF-PID: a heading offset from the
point's course, a pitch and an airspeed. See ``docs/baselines.md``.

- :mod:`baselines.linear_pid`: linear PID per axis (:class:`LinearPID`, :class:`LinearPidGains`);
- :mod:`baselines.symmetric_apf`: the classic quadratic potential ``k/2 |e|^2`` with the
  point's velocity fed forward (:class:`SymmetricAPF`, :class:`SymmetricApfGains`);
- :mod:`baselines.pursuit`: L1 lateral guidance (Park, Deyst & How 2004, as in ArduPlane),
  a speed PI on the along-track error and a pitch PI on the vertical one
  (:class:`PursuitL1`, :class:`PursuitGains`);
- :class:`OutputLimits`: the saturations every law clamps its outputs to.

Each name is imported from its module on first use, so a program that flies one law (or
only needs :class:`OutputLimits`) does not import the others.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ._common import OutputLimits
    from .linear_pid import LINEAR_PID_TERM_NAMES, LinearPID, LinearPidGains, LinearPidOutput
    from .pursuit import (
        PURSUIT_TERM_NAMES,
        PursuitGains,
        PursuitL1,
        PursuitOutput,
        l1_distance_m,
        l1_eta_rad,
        l1_lateral_accel_mps2,
    )
    from .symmetric_apf import (
        SYMMETRIC_APF_TERM_NAMES,
        SymmetricAPF,
        SymmetricApfGains,
        SymmetricApfOutput,
        reversal_distance_m,
    )

_MODULES = {
    "_common": ("OutputLimits",),
    "linear_pid": ("LinearPID", "LinearPidGains", "LinearPidOutput", "LINEAR_PID_TERM_NAMES"),
    "symmetric_apf": ("SymmetricAPF", "SymmetricApfGains", "SymmetricApfOutput", "SYMMETRIC_APF_TERM_NAMES",
                      "reversal_distance_m"),
    "pursuit": ("PursuitL1", "PursuitGains", "PursuitOutput", "PURSUIT_TERM_NAMES", "l1_distance_m", "l1_eta_rad",
                "l1_lateral_accel_mps2"),
}
_WHERE = {name: module for module, names in _MODULES.items() for name in names}

__all__ = [
    "OutputLimits",
    "LinearPID", "LinearPidGains", "LinearPidOutput", "LINEAR_PID_TERM_NAMES",
    "SymmetricAPF", "SymmetricApfGains", "SymmetricApfOutput", "SYMMETRIC_APF_TERM_NAMES", "reversal_distance_m",
    "PursuitL1", "PursuitGains", "PursuitOutput", "PURSUIT_TERM_NAMES",
    "l1_distance_m", "l1_eta_rad", "l1_lateral_accel_mps2",
]
assert sorted(__all__) == sorted(_WHERE)


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'baselines' has no attribute {name!r}")
    return getattr(importlib.import_module(f"baselines.{module}"), name)
