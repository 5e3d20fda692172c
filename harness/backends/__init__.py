"""Flight models behind one boundary (:mod:`.base`), declared to :mod:`.registry`.

The registry names the built-in backends (``jsbsim``, the default, and ``point_mass``) and
imports each declaration the first time it is looked up (``jsbsim``'s without importing
JSBSim); :func:`make_backend` builds one for a scenario.
Any other module of this package (a new backend) and any installed plugin (entry-point group
``aapf_harness.backends``) is imported the first time a lookup misses or every type is listed.
The airframe workshop and the loop design that build on these models are
:mod:`harness.airframes` and :mod:`harness.autopilot`, which a run never imports.
"""

# The built-ins register themselves when the registry imports them. jsbsim.py is the adapter
# itself, imported only when a model is built.
from harness.backends.base import (
    STATE_FIELDS,
    AircraftState,
    Backend,
    BackendBase,
    InitialConditions,
    Limits,
    TrimReport,
)
from harness.backends.registry import (
    DEFAULT_BACKEND,
    BackendConfig,
    BackendSpec,
    backend_spec,
    backend_types,
    canonical_backend,
    make_backend,
    parse_backend,
    register_backend,
    registered_backend,
    unregister_backend,
)

__all__ = [
    "DEFAULT_BACKEND", "STATE_FIELDS", "AircraftState", "Backend", "BackendBase", "BackendConfig", "BackendSpec",
    "InitialConditions", "Limits", "TrimReport", "backend_spec", "backend_types", "canonical_backend",
    "make_backend", "parse_backend", "register_backend", "registered_backend", "unregister_backend",
]
