"""Reading scenarios: YAML files and ``--set`` overrides into a validated :class:`Scenario`."""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from harness.config.outer_scaling import scale_controller
from harness.config.scenario import Scenario, ScenarioError
from harness.config.segments import SEGMENT_TYPES
from harness.config.speeds import adapt_speeds
from harness.config.yaml_io import MAX_DEPTH, DuplicateKeyError, YamlLimitError, read_bounded, yaml_load
from harness.core.aircraft import aircraft_exists
from harness.core.base import FieldError, format_validation_error, short, tagged_config_at

__all__ = ["DuplicateKeyError", "YamlLimitError", "apply_overrides", "load_scenario", "parse_override", "read_yaml",
           "scenario_from_dict", "yaml_load"]

_DEFAULT_AIRCRAFT = Scenario.model_fields["aircraft"].default


def parse_override(text: str) -> tuple[str, Any]:
    """``controller.gamma=10`` -> (``controller.gamma``, 10.0); the value is read as YAML."""
    if "=" not in text:
        raise ScenarioError(f"--set: expected KEY=VALUE, got {short(text)}")
    key, _, raw = text.partition("=")
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise ScenarioError(f"--set: bad key in {short(text)}")
    if key.count(".") >= MAX_DEPTH:
        raise ScenarioError(f"--set: a key of more than {MAX_DEPTH} parts, got {short(key)}")
    try:
        value = yaml_load(raw) if raw.strip() else ""
    except (DuplicateKeyError, YamlLimitError) as err:
        raise ScenarioError(f"--set {key if len(key) <= 60 else short(key)}: {err}") from None
    except yaml.YAMLError:
        value = raw
    return key, value


def apply_overrides(raw: Mapping[str, Any], overrides: Mapping[str, Any] | Sequence[tuple[str, Any]],
                    notes: list[str] | None = None) -> dict:
    """Return a copy of ``raw`` with dotted-path overrides applied, in order.

    List elements are addressed by index (``gusts.0.amplitude_mps``). A path into a key
    that does not exist is kept, so validation reports it as an unknown key.

    An override that flies another aircraft than the document's, one its ``expect_for`` does
    not list, drops its ``expect`` (the bounds are the document's aircraft's), with a note; a
    ``controller.type`` override that flies another controller than the document's drops both
    ``expect`` and ``expect_for`` (every bound is the document's controller's), with a note. A
    document asking ``speeds: adapt`` has its speeds adapted to the flown aircraft's envelope
    after the overrides, those they set left as set (:func:`harness.config.speeds.adapt_speeds`),
    and its route's turns kept at their bank; the controller's gains are then put in the time scale
    of the flown aircraft's heading hold (:mod:`harness.config.outer_scaling`).

    ``controller.type=X`` (any registry-dispatched mapping: ``backend``, ``followers.N.controller``)
    that changes the type makes the mapping the new type's: the keys the old type had from
    ``raw`` are dropped, so X starts from its own defaults, and one line saying so is appended
    to ``notes``. Keys given by an override (before or after) are kept: they are asked for.
    """
    data = _copy_tree(dict(raw))
    items = list(overrides.items() if isinstance(overrides, Mapping) else overrides)
    given = [tuple(key.split(".")) for key, _ in items]
    for key, value in items:
        parts = key.split(".")
        if len(parts) > MAX_DEPTH:  # each part is a level of nesting
            raise ScenarioError(f"{short(key)}: a path of more than {MAX_DEPTH} parts")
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
            if last == "type" and len(parts) > 1:
                _switch_type(node, tuple(parts[:-1]), value, given, notes)
            node[last] = value
        else:
            raise ScenarioError(f"{'.'.join(parts[:-1])}: is not a mapping, cannot set {key}")
    _bounds_for_another_controller(data, raw, given, notes)
    _bounds_for_another_aircraft(data, raw, given, notes)
    try:
        adapt_speeds(data, given, notes)  # speeds: adapt, once the document is complete
        scale_controller(data, given, notes)  # the outer loop at the flown aircraft's time scale
    except FieldError as err:
        raise ScenarioError(str(err)) from None
    return data


def _bounds_for_another_aircraft(data: dict, raw: Mapping[str, Any], given: list[tuple[str, ...]],
                                 notes: list[str] | None) -> None:
    """``expect`` holds the bounds measured on the aircraft the document names: an override that
    flies another aircraft, one ``expect_for`` does not list, drops them (a new aircraft needs
    no bounds for its runs to pass; ``expect_for`` keeps the shipped ones'), with a note.
    Bounds an override gives are kept: they are asked for."""
    before, after = raw.get("aircraft") or _DEFAULT_AIRCRAFT, data.get("aircraft") or _DEFAULT_AIRCRAFT
    expect_for = data.get("expect_for")
    if (not isinstance(after, str) or before == after or not data.get("expect")
            or any(g[:1] == ("expect",) for g in given) or (isinstance(expect_for, Mapping) and after in expect_for)):
        return
    del data["expect"]
    if notes is not None:
        notes.append(f"aircraft: {before} -> {after}: the expect bounds are {before}'s and expect_for names none "
                     f"for {after}: no bounds apply")


def _bounds_for_another_controller(data: dict, raw: Mapping[str, Any], given: list[tuple[str, ...]],
                                   notes: list[str] | None) -> None:
    """``expect`` and ``expect_for`` hold bounds measured with the document's controller: a
    ``controller.type`` override that flies another type drops them (the new type's runs would
    fail the old one's bounds), with a note. Bounds an override gives are kept: they are asked
    for. A whole ``controller`` mapping given by an override is not a switch: it names its gains."""
    if ("controller", "type") not in given:
        return
    kind = tagged_config_at(Scenario, ("controller",))
    before_node, after_node = raw.get("controller"), data.get("controller")
    if kind is None or not isinstance(after_node, Mapping):
        return
    before = before_node.get("type", kind.default_type()) if isinstance(before_node, Mapping) else kind.default_type()
    after = after_node.get("type", kind.default_type())
    if kind.canonical_type(before) == kind.canonical_type(after):
        return
    dropped = [k for k in ("expect", "expect_for") if data.get(k) and not any(g[:1] == (k,) for g in given)]
    for k in dropped:
        del data[k]
    if dropped and notes is not None:
        notes.append(f"controller.type: {before} -> {after}: the bounds of {' and '.join(dropped)} are {before}'s: "
                     f"no bounds apply")


def _copy_tree(value: Any) -> Any:
    """A copy of YAML data in which no two places share an object (a YAML alias, ``*aapf``,
    gives one dict to every place that names it, and ``copy.deepcopy`` keeps that sharing:
    an override of one follower's controller would change every follower's)."""
    if isinstance(value, dict):
        return {k: _copy_tree(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copy_tree(v) for v in value]
    return copy.deepcopy(value)


def _switch_type(node: dict, path: tuple[str, ...], new: Any, given: list[tuple[str, ...]],
                 notes: list[str] | None) -> None:
    """``<path>.type = new`` on the mapping ``node``: drop the old type's keys from the file."""
    kind = tagged_config_at(Scenario, path)
    if kind is None or not isinstance(new, str):
        return
    old = node.get("type", kind.default_type())
    if kind.canonical_type(old) == kind.canonical_type(new):
        return
    dropped = [k for k in node if k != "type" and not any(
        g[: len(path) + 1] == (*path, k) or (*path, k)[: len(g)] == g for g in given)]
    for k in dropped:
        del node[k]
    if dropped and notes is not None:
        notes.append(f"{'.'.join(path)}.type: {old} -> {new}: dropped {old}'s keys {', '.join(map(str, dropped))} "
                     f"({new} starts from its own defaults)")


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
        raise ScenarioError(format_validation_error(err, SEGMENT_TYPES, Scenario)) from None
    except FieldError as err:  # raised inside a model validator not wrapped by pydantic
        raise ScenarioError(str(err)) from None
    if not aircraft_exists(scenario.aircraft):
        raise ScenarioError(f"aircraft: no such aircraft in aircraft/, got {scenario.aircraft!r}")
    others = [("leader.aircraft", scenario.leader.aircraft)]
    others += [(f"followers.{i}.aircraft", f.aircraft) for i, f in enumerate(scenario.followers)]
    for where, name in others:
        if name is not None and not aircraft_exists(name):
            raise ScenarioError(f"{where}: no such aircraft in aircraft/, got {name!r}")
    for name in scenario.expect_for:
        if not aircraft_exists(name):
            raise ScenarioError(f"expect_for.{name}: no such aircraft in aircraft/, got {name!r}")
    return scenario


def read_yaml(path: str | Path, what: str = "scenario") -> dict[str, Any]:
    """Read a YAML mapping (a scenario, or a sweep with ``what="sweep"``).

    Refused, one line each: a missing or unreadable file, bytes that are not UTF-8, malformed
    YAML, a key given twice, a document that is empty or only comments (a scenario left
    empty by mistake would otherwise fly the 100 s defaults), and a document that is not a mapping.
    """
    path = Path(path)
    try:
        raw = read_bounded(path)
    except YamlLimitError as err:
        raise ScenarioError(f"{path}: {err}") from None
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ScenarioError(f"{path}: is a folder, not a {what} file") from None
    except OSError as err:
        raise ScenarioError(f"{path}: cannot read ({err.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")  # strict; a byte-order mark is allowed
    except UnicodeDecodeError as err:
        line = raw[: err.start].count(b"\n") + 1
        raise ScenarioError(f"{path}: not UTF-8 text (byte 0x{raw[err.start]:02x} at line {line}); "
                            f"save the file as UTF-8") from None
    try:
        data = yaml_load(text)
    except (DuplicateKeyError, YamlLimitError) as err:
        raise ScenarioError(f"{path}: {err}") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or "malformed YAML"
        raise ScenarioError(f"{path}: malformed YAML{where}: {problem}") from None
    if data is None:
        raise ScenarioError(f"{path}: empty {what} file (no keys, only blanks or comments)")
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: a {what} must be a mapping, got {short(data)}")
    return data


def load_scenario(
    path: str | Path,
    overrides: Mapping[str, Any] | Sequence[tuple[str, Any]] = (),
    notes: list[str] | None = None,
) -> Scenario:
    """Read a YAML scenario, apply dotted-path overrides (their notes, e.g. the keys a
    ``controller.type`` switch dropped, appended to ``notes``), validate."""
    raw = read_yaml(path)
    raw.setdefault("name", Path(path).stem)
    return scenario_from_dict(apply_overrides(raw, overrides, notes))
