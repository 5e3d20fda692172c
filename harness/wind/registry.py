"""The wind registry: one declaration per model, as for controllers and backends.

A model's module declares a :class:`WindSpec` (its ``type`` tag, its configuration model,
how to build it) and calls :func:`register_wind`; a scenario's ``wind:`` list names models
by ``type`` and :func:`build_wind` turns the list (with the scenario's ``gusts:``) into the
one :class:`~harness.wind.base.WindModel` the loop calls.
"""

from __future__ import annotations

import builtins
import contextlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

from harness.core.base import TaggedConfig
from harness.core.discovery import Discovery
from harness.core.registry import Registry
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


_REGISTRY: Registry[WindSpec] = Registry(
    "wind type", Discovery("harness.wind", skip={"base", "registry"}, group="aapf_harness.wind",
                           builtins={"one_minus_cosine": "one_minus_cosine", "steady": "steady", "step": "step",
                                     "shear": "shear"}))
"""The built-ins, each imported when its type is looked up; the package's other modules and the
plugins, imported when a lookup misses or all are listed."""


def register_wind(spec: WindSpec) -> WindSpec:
    return _REGISTRY.register(spec)


def unregister_wind(name: str) -> None:
    _REGISTRY.unregister(name)


def registered_wind(spec: WindSpec) -> contextlib.AbstractContextManager[WindSpec]:
    """``with registered_wind(spec):`` the model exists inside the block only."""
    return _REGISTRY.registered(spec)


def wind_types() -> tuple[str, ...]:
    """The registered wind types: the built-ins, then the others in registration order."""
    return _REGISTRY.names()


def wind_spec(name: str) -> WindSpec:
    return _REGISTRY.get(name)


def parse_wind(value: Any) -> Any:
    """One entry of a scenario's ``wind:`` list, dispatched on its ``type`` (required)."""
    return _REGISTRY.parse(value, WindConfig, None, "must be a mapping with a 'type'")


def build_wind(configs: Sequence[WindConfig], course_at_s: CourseAt) -> list[WindModel]:
    """One model per entry of ``configs``, in their order."""
    return [wind_spec(c.type).build(c, course_at_s) for c in configs]
