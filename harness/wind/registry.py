"""The wind registry: one declaration per model, as for controllers and backends.

A model's module declares a :class:`WindSpec` (its ``type`` tag, its configuration model,
how to build it) and calls :func:`register_wind`; a scenario's ``wind:`` list names models
by ``type`` and :func:`build_wind` turns the list (with the scenario's ``gusts:``) into the
one :class:`~harness.wind.base.WindModel` the loop calls.
"""

from __future__ import annotations

import builtins
import contextlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

from harness.core.base import FieldError, TaggedConfig, validate_nested
from harness.core.discovery import Discovery
from harness.wind.base import Wind, WindModel

DEFAULT_WIND = "one_minus_cosine"
CourseAt = Callable[[float], float]
"""``course_at_s(t_s) -> rad``: the tracked point's course, for a model named relative to it."""


class Route(Protocol):
    """The tracked point's route as the scenario's checks see it: its course (rad) and height
    above mean sea level (m) at a time."""

    def course_at_s(self, t_s: float) -> float: ...

    def height_at_s(self, t_s: float) -> float: ...


class WindConfig(TaggedConfig):
    """Base of every wind model's configuration; ``type`` is its registry tag.

    ``event_times_s()``: when the model starts to change the wind (the figures of merit
    measure settling and overshoot from each); none by default.

    ``held_wind_ned(t_s, route)``: the wind (NED, m/s) the aircraft must hold against from
    ``t_s`` on, fully risen, for the scenario's flyability check (harness/config/flyable.py,
    asked at each event and each of the route's piece boundaries); ``None`` (the default): the
    model is not checked. ``flyable_fields``: the keys that check names, for the horizontal
    and the vertical part."""

    flyable_fields: ClassVar[tuple[str, str]] = ("speed_mps", "down_mps")

    def held_wind_ned(self, t_s: float, route: Route) -> Wind | None:
        return None

    @classmethod
    def default_type(cls) -> str:
        return DEFAULT_WIND

    @classmethod
    def registered_types(cls) -> tuple[str, ...]:
        return wind_types()

    def event_times_s(self) -> tuple[float, ...]:
        return ()


@dataclass(frozen=True)
class WindSpec:
    """One wind model: ``type``, ``config`` (pydantic model with ``type: Literal[type]``),
    ``build(config, course_at_s) -> WindModel``, a one-line ``summary``."""

    type: str
    config: builtins.type[WindConfig]
    build: Callable[[Any, CourseAt], WindModel]
    summary: str = ""


_REGISTRY: dict[str, WindSpec] = {}
_discover = Discovery("harness.wind", skip={"base", "registry"}, group="aapf_harness.wind",
                      builtins={"one_minus_cosine": "one_minus_cosine", "steady": "steady", "step": "step",
                                "shear": "shear"})
"""The built-ins, each imported when its type is looked up; the package's other modules and the
plugins, imported when a lookup misses or all are listed."""


def register_wind(spec: WindSpec) -> WindSpec:
    if not spec.type or not spec.type.isidentifier():
        raise ValueError(f"wind type must be an identifier, got {spec.type!r}")
    if spec.type in _REGISTRY and _REGISTRY[spec.type] is not spec:
        raise ValueError(f"wind type {spec.type!r} is registered already")
    if "type" not in spec.config.model_fields:
        raise ValueError(f"{spec.config.__name__} has no 'type' field")
    _REGISTRY[spec.type] = spec
    return spec


def unregister_wind(name: str) -> None:
    _REGISTRY.pop(name, None)


@contextlib.contextmanager
def registered_wind(spec: WindSpec) -> Iterator[WindSpec]:
    """``with registered_wind(spec):`` the model exists inside the block only."""
    register_wind(spec)
    try:
        yield spec
    finally:
        unregister_wind(spec.type)


def wind_types() -> tuple[str, ...]:
    """The registered wind types: the built-ins, then the others in registration order."""
    _discover()
    return _discover.ordered(_REGISTRY)


def _lookup(name: object) -> None:
    """Import what declares ``name`` if it is not registered yet: its built-in module, or everything."""
    if not (isinstance(name, str) and name in _REGISTRY) and not _discover.builtin(name):
        _discover()


def wind_spec(name: str) -> WindSpec:
    _lookup(name)
    try:
        return _REGISTRY[name]
    except KeyError:
        raise ValueError(f"unknown wind type {name!r}; one of {', '.join(wind_types())}") from None


def parse_wind(value: Any) -> Any:
    """One entry of a scenario's ``wind:`` list, dispatched on its ``type`` (required)."""
    if isinstance(value, WindConfig):
        return value
    if not isinstance(value, Mapping):
        raise FieldError("", value, "must be a mapping with a 'type'")
    tag = value.get("type")
    _lookup(tag)
    if not isinstance(tag, str) or tag not in _REGISTRY:
        raise FieldError("type", tag, f"must be one of {', '.join(wind_types())}")
    return validate_nested(_REGISTRY[tag].config, dict(value))


def build_wind(configs: Sequence[WindConfig], course_at_s: CourseAt) -> list[WindModel]:
    """One model per entry of ``configs``, in their order."""
    return [wind_spec(c.type).build(c, course_at_s) for c in configs]
