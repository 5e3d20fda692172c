"""The shape every registry of declarations shares: specs by name, found when asked.

A controller, wind or metric module declares one spec and registers it; the registry refuses a
name that is not an identifier or is taken, runs its own ``check`` on the spec, and imports what
declares a name only when that name is looked up (:class:`~harness.core.discovery.Discovery`:
the built-in's module alone, or, on a miss or a listing, the package and its plugins).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterable, Iterator, Mapping
from typing import Any, Generic, TypeVar

from harness.core.base import FieldError, validate_nested
from harness.core.discovery import Discovery

S = TypeVar("S")


class Registry(Generic[S]):
    """Specs by their ``name_of(spec)``; ``noun`` names an entry in errors ("controller type":
    "unknown controller type 'x'; one of ..."), ``id_noun`` its name (default ``noun``);
    ``check(spec)`` raises ValueError for a spec the registry refuses; a spec with a ``config``
    model must give it a ``type`` field (the tag it is parsed by)."""

    def __init__(self, noun: str, discovery: Discovery, *, id_noun: str | None = None,
                 name_of: Callable[[S], str] = lambda spec: spec.type,  # type: ignore[attr-defined]
                 check: Callable[[S], None] | None = None) -> None:
        self.noun, self.id_noun, self.discovery = noun, id_noun or noun, discovery
        self.name_of, self.check = name_of, check
        self.specs: dict[str, S] = {}

    def register(self, spec: S) -> S:
        name = self.name_of(spec)
        if not name or not name.isidentifier():
            raise ValueError(f"{self.id_noun} must be an identifier, got {name!r}")
        if name in self.specs and self.specs[name] is not spec:
            raise ValueError(f"{self.noun} {name!r} is registered already")
        config = getattr(spec, "config", None)
        if config is not None and "type" not in config.model_fields:
            raise ValueError(f"{config.__name__} has no 'type' field")
        if self.check is not None:
            self.check(spec)
        self.specs[name] = spec
        return spec

    def unregister(self, name: str) -> None:
        self.specs.pop(name, None)

    @contextlib.contextmanager
    def registered(self, spec: S) -> Iterator[S]:
        """``with registry.registered(spec):`` the spec exists inside the block only."""
        self.register(spec)
        try:
            yield spec
        finally:
            self.unregister(self.name_of(spec))

    def names(self) -> tuple[str, ...]:
        """Every registered name, after discovery: the built-ins, then the others in registration order."""
        self.discovery()
        return self.discovery.ordered(self.specs)

    def lookup(self, name: object) -> bool:
        """Import what declares ``name`` if it is not registered yet (its built-in module, or
        everything); whether it is registered then."""
        if not (isinstance(name, str) and name in self.specs) and not self.discovery.builtin(name):
            self.discovery()
        return isinstance(name, str) and name in self.specs

    def get(self, name: str, choices: Callable[[], Iterable[str]] | None = None) -> S:
        """The spec of ``name``; ValueError naming ``choices`` (default all) if there is none."""
        if not self.lookup(name):
            raise ValueError(f"unknown {self.noun} {name!r}; one of {', '.join((choices or self.names)())}")
        return self.specs[name]

    def parse(self, value: Any, base: type, default: str | None, shape: str,
              choices: Callable[[], Iterable[str]] | None = None) -> Any:
        """A scenario's mapping dispatched on its ``type`` (``default`` where it has none) to the
        spec's config model; a ``base`` config object as it is. ``shape``: the error of a value
        that is not a mapping; ``choices``: the types an unknown one is told (default all)."""
        if isinstance(value, base):
            return value
        if not isinstance(value, Mapping):
            raise FieldError("", value, shape)
        tag = value.get("type", default)
        if not self.lookup(tag):
            raise FieldError("type", tag, f"must be one of {', '.join((choices or self.names)())}")
        return validate_nested(self.specs[tag].config, dict(value))  # type: ignore[attr-defined]
