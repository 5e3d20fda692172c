"""How the registries find their declarations: the modules of a package, then plugins.

A controller or backend module registers itself when imported; :func:`discover` imports
them all, so nothing has to list a new one (docs/architecture.md).
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Iterable
from importlib.metadata import entry_points


def discover(package: str, path: Iterable[str], *, skip: set[str], group: str) -> None:
    """Import every module of ``package`` not in ``skip`` (each registers itself), then every
    installed entry point of ``group`` (a plugin package's declarations). So a new controller
    or backend is one file: nothing else lists it."""
    for info in sorted(pkgutil.iter_modules(list(path)), key=lambda m: m.name):
        if info.name not in skip and not info.name.startswith("_"):
            importlib.import_module(f"{package}.{info.name}")
    for ep in entry_points(group=group):
        ep.load()
