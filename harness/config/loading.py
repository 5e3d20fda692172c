"""Reading scenarios: YAML files and ``--set`` overrides into a validated :class:`Scenario`."""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from harness.config.aircraft import aircraft_exists
from harness.config.base import FieldError, format_validation_error, short
from harness.config.scenario import Scenario, ScenarioError

_SEGMENT_TAGS = frozenset({"straight", "turn", "climb"})  # the leader's segment union


def parse_override(text: str) -> tuple[str, Any]:
    """``controller.gamma=10`` -> (``controller.gamma``, 10.0); the value is read as YAML."""
    if "=" not in text:
        raise ScenarioError(f"--set: expected KEY=VALUE, got {text!r}")
    key, _, raw = text.partition("=")
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise ScenarioError(f"--set: bad key in {text!r}")
    try:
        value = yaml.safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError:
        value = raw
    return key, value


def apply_overrides(raw: Mapping[str, Any], overrides: Mapping[str, Any] | Sequence[tuple[str, Any]]) -> dict:
    """Return a deep copy of ``raw`` with dotted-path overrides applied.

    List elements are addressed by index (``gusts.0.amplitude_mps``). A path into a key
    that does not exist is kept, so validation reports it as an unknown key.
    """
    data = copy.deepcopy(dict(raw))
    items = overrides.items() if isinstance(overrides, Mapping) else overrides
    for key, value in items:
        parts = key.split(".")
        node: Any = data
        for i, part in enumerate(parts[:-1]):
            where = ".".join(parts[: i + 1])
            if isinstance(node, list):
                node = node[_index(part, where, len(node))]
            elif isinstance(node, dict):
                if node.get(part) is None:
                    node[part] = {}
                node = node[part]
            else:
                raise ScenarioError(f"{where}: is not a mapping, cannot set {key}")
        last = parts[-1]
        if isinstance(node, list):
            node[_index(last, key, len(node))] = value
        elif isinstance(node, dict):
            node[last] = value
        else:
            raise ScenarioError(f"{'.'.join(parts[:-1])}: is not a mapping, cannot set {key}")
    return data


def _index(part: str, where: str, n: int) -> int:
    try:
        i = int(part)
    except ValueError:
        raise ScenarioError(f"{where}: a list needs an index, got {part!r}") from None
    if not -n <= i < n:
        raise ScenarioError(f"{where}: index out of range (list has {n} items), got {i}")
    return i


def scenario_from_dict(data: Mapping[str, Any]) -> Scenario:
    if not isinstance(data, Mapping):
        raise ScenarioError(f"(top level): a scenario must be a mapping, got {short(data)}")
    try:
        scenario = Scenario.model_validate(dict(data))
    except ValidationError as err:
        raise ScenarioError(format_validation_error(err, _SEGMENT_TAGS)) from None
    except FieldError as err:  # raised inside a model validator not wrapped by pydantic
        raise ScenarioError(str(err)) from None
    if not aircraft_exists(scenario.aircraft):
        raise ScenarioError(f"aircraft: no such aircraft in aircraft/, got {scenario.aircraft!r}")
    others = [("leader.aircraft", scenario.leader.aircraft)]
    others += [(f"followers.{i}.aircraft", f.aircraft) for i, f in enumerate(scenario.followers)]
    for where, name in others:
        if name is not None and not aircraft_exists(name):
            raise ScenarioError(f"{where}: no such aircraft in aircraft/, got {name!r}")
    return scenario


def read_yaml(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such file") from None
    except OSError as err:
        raise ScenarioError(f"{path}: cannot read ({err.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or "malformed YAML"
        raise ScenarioError(f"{path}: malformed YAML{where}: {problem}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: a scenario must be a mapping, got {short(data)}")
    return data


def load_scenario(
    path: str | Path,
    overrides: Mapping[str, Any] | Sequence[tuple[str, Any]] = (),
) -> Scenario:
    """Read a YAML scenario, apply dotted-path overrides, validate."""
    raw = read_yaml(path)
    raw.setdefault("name", Path(path).stem)
    return scenario_from_dict(apply_overrides(raw, overrides))
