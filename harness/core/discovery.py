"""How the registries find their declarations: the modules of a package, then plugins.

A controller or backend module registers itself when imported. A registry names its
built-ins (type -> module) without importing them: a lookup of a built-in type imports that
module alone (:meth:`Discovery.builtin`), so a run pays only for the models it flies. The
rest is left to a :class:`Discovery`, run once, the first time a lookup misses or every type
is listed: it imports the built-ins in their listing order, then the folder's other modules
(a new module of the package is found with nothing listing it, docs/architecture.md), then
the installed entry points.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Iterable


def discover(package: str, path: Iterable[str], *, skip: set[str], group: str) -> None:
    """Import every module of ``package`` not in ``skip`` (each registers itself), then every
    installed entry point of ``group`` (a plugin package's declarations). So a new controller
    or backend is one file: nothing else lists it."""
    from importlib.metadata import entry_points  # ~0.1 s of import: only when a lookup needs it

    for info in sorted(pkgutil.iter_modules(list(path)), key=lambda m: m.name):
        if info.name not in skip and not info.name.startswith("_"):
            importlib.import_module(f"{package}.{info.name}")
    for ep in entry_points(group=group):
        ep.load()


class Discovery:
    """:func:`discover` of one package, run at most once, on the first call; ``builtins``:
    type -> module of the package that declares it, in listing order (each imported by
    :meth:`builtin` when its type is asked for, all of them first when everything is)."""

    def __init__(self, package: str, *, skip: set[str], group: str, builtins: dict[str, str] | None = None) -> None:
        self.package, self.skip, self.group = package, frozenset(skip), group
        self.builtins = dict(builtins or {})
        self.done = False

    def builtin(self, name: object) -> bool:
        """Import the module that declares built-in type ``name``; False if ``name`` is none."""
        module = self.builtins.get(name) if isinstance(name, str) else None
        if module is None:
            return False
        importlib.import_module(f"{self.package}.{module}")
        return True

    def ordered(self, names: Iterable[str]) -> tuple[str, ...]:
        """``names`` (registered types) in listing order: the built-ins' order, then the others'
        registration order, however the lookups imported them."""
        rank = {n: i for i, n in enumerate(self.builtins)}
        names = list(names)
        return tuple(sorted(names, key=lambda n: (rank.get(n, len(rank)), names.index(n))))

    def __call__(self) -> None:
        if self.done:
            return
        self.done = True  # first: a discovered module that looks a type up does not start it again
        try:
            for module in dict.fromkeys(self.builtins.values()):
                importlib.import_module(f"{self.package}.{module}")
            pkg = importlib.import_module(self.package)
            discover(self.package, pkg.__path__, skip=set(self.skip), group=self.group)
        except BaseException:
            self.done = False  # a broken plugin fails every lookup, not only the first
            raise
