"""Configuration: YAML parsed once into frozen, validated objects.

:mod:`.base` (the model base and the one-line errors), :mod:`.scenario` (the scenario
models), :mod:`.loading` (files and ``--set`` overrides), :mod:`.aircraft` (the per-aircraft
declarations). The controller and backend blocks of a scenario are validated by the models
their registries hold (:mod:`harness.controllers`, :mod:`harness.backends`), which build on
:mod:`.base`; so this package imports its submodules lazily (``from harness.config import
Scenario`` works, and importing :mod:`.base` alone stays free of cycles).
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "ConfigError": "base", "ConfigModel": "base", "FieldError": "base",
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
