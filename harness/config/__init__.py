"""Configuration: YAML parsed once into frozen, validated objects.

:mod:`.scenario` (the scenario models), :mod:`.loading` (files and ``--set`` overrides),
:mod:`.formation` (followers and datalinks). The scenario's controller and backend blocks
are validated by the models their registries hold (:mod:`harness.controllers`,
:mod:`harness.backends`); the model base, the one-line errors and the per-aircraft
declarations they all build on are in :mod:`harness.core`, beneath the blocks. The
submodules are imported lazily, so ``from harness.config import Scenario`` costs only what
it uses.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Gust": "scenario", "Leader": "scenario", "Scenario": "scenario", "ScenarioError": "scenario",
    "apply_overrides": "loading", "load_scenario": "loading", "parse_override": "loading",
    "read_yaml": "loading", "scenario_from_dict": "loading",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    try:
        module = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'harness.config' has no attribute {name!r}") from None
    return getattr(importlib.import_module(f"harness.config.{module}"), name)
