"""The backend registry: one declaration per flight model, one ``make_backend`` for everyone.

A backend module declares a :class:`BackendSpec` (its ``type`` tag, its configuration model,
how to build it for a scenario) and calls :func:`register_backend`. ``aapf-run``,
``aapf-sweep``, the API and the report all build their flight model through
:func:`make_backend` (docs/architecture.md).
"""

from __future__ import annotations

import builtins
import contextlib
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Annotated, Any, ClassVar

from pydantic import Field

from harness.core.base import FieldError, Number, TaggedConfig, validate_nested
from harness.core.discovery import Discovery

if TYPE_CHECKING:
    from harness.backends.base import Backend

DEFAULT_BACKEND = "jsbsim"


class BackendConfig(TaggedConfig):
    """Base of every backend's configuration model; ``type`` is its registry tag.

    ``setpoint_delay_s``: a transport delay of the outer loop's setpoints (heading, pitch,
    airspeed), for every backend alike (:mod:`harness.backends.delay`); 0 (default) is none.
    ``accepts_tuning`` (a class constant): whether the backend has autopilot properties that
    a scenario's ``autopilot.tuning`` may write. ``flies_aero_tables`` (a class constant):
    whether the plant is the aircraft's JSBSim model, whose aerodynamic tables bound the
    validity figures (docs/metrics.md, "Validity"); a point mass has no tables.
    """

    accepts_tuning: ClassVar[bool] = False
    flies_aero_tables: ClassVar[bool] = False

    setpoint_delay_s: Annotated[float, Number, Field(ge=0.0, le=5.0, allow_inf_nan=False)] = 0.0

    @classmethod
    def default_type(cls) -> str:
        return DEFAULT_BACKEND

    @classmethod
    def registered_types(cls) -> tuple[str, ...]:
        return backend_types()

    @classmethod
    def canonical_type(cls, name: Any) -> Any:
        canon = canonical_backend(name) if isinstance(name, str) else None
        return name if canon is None else canon

    def check_scenario(self, scenario: Any) -> None:
        """Refuse a scenario this flight model cannot fly as meant (raise a ``FieldError``
        naming the scenario's field): a rate it is unstable at, say. Any, by default."""


@dataclass(frozen=True)
class BackendSpec:
    """One flight model: ``type``, ``config`` (pydantic model with ``type: Literal[type]``),
    ``build(scenario, config) -> Backend``, a one-line ``summary``; ``aliases`` are other names
    accepted on the command line (``fake`` for the point mass)."""

    type: str
    config: builtins.type[BackendConfig]
    build: Callable[[Any, Any], Backend]
    summary: str = ""
    aliases: tuple[str, ...] = ()


_REGISTRY: dict[str, BackendSpec] = {}
_ALIASES: dict[str, str] = {}
_discover = Discovery("harness.backends", group="aapf_harness.backends",
                      skip={"base", "registry", "properties", "jsbsim", "jsbsim_io", "capture", "delay", "flightgear",
                            "realtime", "engines", "model_ranges", "seeds", "trim_axes"},
                      builtins={"jsbsim": "jsbsim_spec", "point_mass": "point_mass", "fake": "point_mass"})
"""The built-ins (a name or alias -> its module), each imported when looked up; the package's
other modules (the ones skipped declare no backend) and the plugins, imported when a lookup
misses or all are listed."""


def register_backend(spec: BackendSpec) -> BackendSpec:
    if not spec.type or not spec.type.isidentifier():
        raise ValueError(f"backend type must be an identifier, got {spec.type!r}")
    if spec.type in _REGISTRY and _REGISTRY[spec.type] is not spec:
        raise ValueError(f"backend type {spec.type!r} is registered already")
    _REGISTRY[spec.type] = spec
    for a in spec.aliases:
        _ALIASES[a] = spec.type
    return spec


def unregister_backend(name: str) -> None:
    spec = _REGISTRY.pop(name, None)
    if spec is not None:
        for a in spec.aliases:
            _ALIASES.pop(a, None)


@contextlib.contextmanager
def registered_backend(spec: BackendSpec) -> Iterator[BackendSpec]:
    """``with registered_backend(spec):`` the backend exists inside the block only."""
    register_backend(spec)
    try:
        yield spec
    finally:
        unregister_backend(spec.type)


def backend_types() -> tuple[str, ...]:
    """The registered backends: the built-ins, then the others in registration order."""
    _discover()
    return _discover.ordered(_REGISTRY)


def canonical_backend(name: str) -> str | None:
    """The registered type for ``name`` or one of its aliases; None if unknown."""
    if name not in _REGISTRY and name not in _ALIASES and not _discover.builtin(name):
        _discover()
    if name in _REGISTRY:
        return name
    return _ALIASES.get(name)


def backend_spec(name: str) -> BackendSpec:
    canon = canonical_backend(name)
    if canon is None:
        raise ValueError(f"unknown backend {name!r}; one of {', '.join(backend_types())}")
    return _REGISTRY[canon]


def parse_backend(value: Any) -> Any:
    """The ``backend`` key of a scenario: dispatched on ``type`` (default jsbsim)."""
    if isinstance(value, BackendConfig):
        return value
    if not isinstance(value, Mapping):
        raise FieldError("", value, "must be a mapping with a 'type'")
    tag = value.get("type", DEFAULT_BACKEND)
    canon = canonical_backend(tag) if isinstance(tag, str) else None
    if canon is None:
        raise FieldError("type", tag, f"must be one of {', '.join(backend_types())}")
    return validate_nested(_REGISTRY[canon].config, {**value, "type": canon})


def default_backend_config(name: str = DEFAULT_BACKEND, **values: Any) -> BackendConfig:
    spec = backend_spec(name)
    return spec.config.model_validate({**values, "type": spec.type})


def make_backend(scenario: Any, config: BackendConfig | str | None = None) -> Backend:
    """The flight model for ``scenario``: ``config`` (a backend config or a type name), else
    the scenario's own ``backend`` key, else :data:`DEFAULT_BACKEND`."""
    if config is None:
        config = getattr(scenario, "backend", None) or default_backend_config()
    elif isinstance(config, str):
        config = default_backend_config(config)
    backend = backend_spec(config.type).build(scenario, config)
    if config.setpoint_delay_s > 0.0:  # no wrapper at 0: the undelayed loop stays byte-identical
        from harness.backends.delay import DelayedSetpoints

        backend = DelayedSetpoints(backend, config.setpoint_delay_s)
    return backend
