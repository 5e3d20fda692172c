"""How the registries find their declarations: the modules of a package, then plugins.

A controller or backend module registers itself when imported. A registry imports its
built-ins by name and leaves the rest to a :class:`Discovery`, run once, the first time a
lookup misses or every type is listed: a new module of the package is still found with
nothing listing it (docs/architecture.md), and a run that names a built-in pays neither for
the folder's other modules nor for the scan of the installed entry points.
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
    """:func:`discover` of one package, run at most once, on the first call."""

    def __init__(self, package: str, *, skip: set[str], group: str) -> None:
        self.package, self.skip, self.group = package, frozenset(skip), group
        self.done = False

    def __call__(self) -> None:
        if self.done:
            return
        self.done = True  # first: a discovered module that looks a type up does not start it again
        try:
            pkg = importlib.import_module(self.package)
            discover(self.package, pkg.__path__, skip=set(self.skip), group=self.group)
        except BaseException:
            self.done = False  # a broken plugin fails every lookup, not only the first
            raise
