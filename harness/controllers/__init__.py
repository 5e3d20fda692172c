"""Outer-loop controllers: one module each, declared to the registry.

``from harness.controllers import build_controller, controller_types`` is all the loop and
the CLIs need. The registry names the built-in controllers (the AAPF-PID and the three
baselines of docs/baselines.md) in the order of the listings and imports each module the
first time its type is looked up, so a run pays for the controller it flies only; their
classes are importable from here all the same (imported on first use). Any other module of
this package and any installed plugin (entry-point group ``aapf_harness.controllers``) is
imported the first time a lookup misses or every type is listed (:mod:`harness.core.discovery`):
a new controller is one module that calls :func:`register_controller` (docs/architecture.md).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from harness.controllers.base import BaselineLoop, Command, OuterLoop, TrackingInput, output_limits
from harness.controllers.registry import (
    DEFAULT_CONTROLLER,
    ControllerConfig,
    ControllerSpec,
    Tuning,
    build_controller,
    controller_spec,
    controller_tunings,
    controller_types,
    parse_controller,
    register_controller,
    registered_controller,
    unregister_controller,
)

if TYPE_CHECKING:
    from harness.controllers.aapf_pid import AapfPidConfig, AapfPidLoop
    from harness.controllers.linear_pid import LinearPidConfig, LinearPidLoop
    from harness.controllers.pursuit import PursuitConfig, PursuitLoop
    from harness.controllers.symmetric_apf import SymmetricApfConfig, SymmetricApfLoop

_LAZY = {
    "AapfPidConfig": "aapf_pid", "AapfPidLoop": "aapf_pid", "LinearPidConfig": "linear_pid",
    "LinearPidLoop": "linear_pid", "PursuitConfig": "pursuit", "PursuitLoop": "pursuit",
    "SymmetricApfConfig": "symmetric_apf", "SymmetricApfLoop": "symmetric_apf",
}

__all__ = [
    "DEFAULT_CONTROLLER", "AapfPidConfig", "AapfPidLoop", "BaselineLoop", "Command", "ControllerConfig",
    "ControllerSpec", "LinearPidConfig", "LinearPidLoop", "OuterLoop", "PursuitConfig", "PursuitLoop",
    "SymmetricApfConfig", "SymmetricApfLoop", "TrackingInput", "Tuning", "build_controller", "controller_spec",
    "controller_tunings", "controller_types", "output_limits", "parse_controller", "register_controller",
    "registered_controller", "unregister_controller",
]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'harness.controllers' has no attribute {name!r}")
    return getattr(importlib.import_module(f"harness.controllers.{module}"), name)
