"""Outer-loop controllers: one module each, declared to the registry.

``from harness.controllers import build_controller, controller_types`` is all the loop and
the CLIs need; importing this package registers the built-in controllers (the AAPF-PID and
the three baselines of docs/baselines.md). A new controller is one module that calls
:func:`register_controller` (docs/architecture.md).
"""

from harness.controllers.base import BaselineLoop, Command, OuterLoop, TrackingInput, output_limits
from harness.controllers.registry import (
    DEFAULT_CONTROLLER,
    ControllerConfig,
    ControllerSpec,
    build_controller,
    controller_spec,
    controller_types,
    parse_controller,
    register_controller,
    registered_controller,
    unregister_controller,
)

# The built-ins register themselves on import (order = the order of the listings).
from harness.controllers import aapf_pid, linear_pid, symmetric_apf, pursuit  # noqa: E402,F401,I001
from harness.controllers.aapf_pid import AapfPidConfig, AapfPidLoop  # noqa: E402
from harness.controllers.linear_pid import LinearPidConfig, LinearPidLoop  # noqa: E402
from harness.controllers.pursuit import PursuitConfig, PursuitLoop  # noqa: E402
from harness.controllers.symmetric_apf import SymmetricApfConfig, SymmetricApfLoop  # noqa: E402

__all__ = [
    "DEFAULT_CONTROLLER", "AapfPidConfig", "AapfPidLoop", "BaselineLoop", "Command", "ControllerConfig",
    "ControllerSpec", "LinearPidConfig", "LinearPidLoop", "OuterLoop", "PursuitConfig", "PursuitLoop",
    "SymmetricApfConfig", "SymmetricApfLoop", "TrackingInput", "build_controller", "controller_spec",
    "controller_types", "output_limits", "parse_controller", "register_controller", "registered_controller",
    "unregister_controller",
]
