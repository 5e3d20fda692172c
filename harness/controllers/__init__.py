"""Outer-loop controllers: one module each, declared to the registry.

``from harness.controllers import build_controller, controller_types`` is all the loop and
the CLIs need. Importing this package registers the built-in controllers (the AAPF-PID and
the three baselines of docs/baselines.md) in the order of the listings; any other module of
this package and any installed plugin (entry-point group ``aapf_harness.controllers``) is
imported the first time a lookup misses or every type is listed (:mod:`harness.core.discovery`):
a new controller is one module that calls :func:`register_controller` (docs/architecture.md).
"""
# ruff: noqa: I001  (the import order is the registration order)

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
from harness.controllers import aapf_pid, linear_pid, symmetric_apf, pursuit  # noqa: F401
from harness.controllers.aapf_pid import AapfPidConfig, AapfPidLoop
from harness.controllers.linear_pid import LinearPidConfig, LinearPidLoop
from harness.controllers.pursuit import PursuitConfig, PursuitLoop
from harness.controllers.symmetric_apf import SymmetricApfConfig, SymmetricApfLoop

__all__ = [
    "DEFAULT_CONTROLLER", "AapfPidConfig", "AapfPidLoop", "BaselineLoop", "Command", "ControllerConfig",
    "ControllerSpec", "LinearPidConfig", "LinearPidLoop", "OuterLoop", "PursuitConfig", "PursuitLoop",
    "SymmetricApfConfig", "SymmetricApfLoop", "TrackingInput", "Tuning", "build_controller", "controller_spec",
    "controller_tunings", "controller_types", "output_limits", "parse_controller", "register_controller",
    "registered_controller", "unregister_controller",
]
