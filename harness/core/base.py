"""The base of every configuration model (scenario, controller, backend, aircraft, sweep).

Frozen, unknown keys refused; errors are one line naming the dotted field and the value.
:class:`FieldError` is what a validator raises to name its field; :func:`format_validation_error`
turns pydantic's error into that line. Nothing here knows any concrete model, so every other
configuration module can import it without a cycle.
"""

from __future__ import annotations

import difflib
import reprlib
import types
import typing
from typing import Annotated, Any, ClassVar

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    SerializerFunctionWrapHandler,
    ValidationError,
    model_serializer,
)


class ConfigModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)


class OmitAtDefault(ConfigModel):
    """A configuration whose keys named in ``omit_at_default`` are left out of its dump (and so
    of a scenario's canonical form and hash) while they hold their default: a key added later
    leaves every earlier file's dump and hash as they were. Put it first among the bases."""

    omit_at_default: ClassVar[tuple[str, ...]] = ()

    @model_serializer(mode="wrap")
    def _omit_at_default(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        data = handler(self)
        fields = type(self).model_fields
        for key in self.omit_at_default:
            default = fields[key].default
            # a tuple default is dumped as a list in JSON mode
            if key in data and (data[key] == default or (isinstance(default, tuple) and data[key] == list(default))):
                del data[key]
        return data


class TaggedConfig(ConfigModel):
    """Base of a configuration that a registry dispatches on its ``type`` (a controller's, a
    backend's). Each kind answers which types exist and which one a mapping without ``type``
    is, so that ``--set controller.type=X`` and ``grid: {controller.type: all}`` need no list
    of their own (:func:`harness.config.loading.apply_overrides`)."""

    type: str

    @classmethod
    def default_type(cls) -> str:
        """The type of a mapping that gives none."""
        raise NotImplementedError

    @classmethod
    def registered_types(cls) -> tuple[str, ...]:
        """Every type of this kind, in registration order."""
        raise NotImplementedError

    @classmethod
    def canonical_type(cls, name: Any) -> Any:
        """The registered type ``name`` stands for (an alias resolved), else ``name`` itself."""
        return name


def tagged_config_at(model: type[BaseModel], path: typing.Sequence[str]) -> type[TaggedConfig] | None:
    """The :class:`TaggedConfig` kind held at dotted ``path`` of ``model`` (list indices
    skipped), e.g. ``("followers", "0", "controller")`` of the scenario; None if it is not one."""
    current: type[BaseModel] = model
    for part in path:
        if part.lstrip("-").isdigit():
            continue
        field = current.model_fields.get(part)
        candidates = _models_in(field.annotation) if field is not None else []
        if len(candidates) != 1:
            return None
        current = candidates[0]
    if path and isinstance(current, type) and issubclass(current, TaggedConfig):
        return current
    return None


def not_a_boolean(value: Any) -> Any:
    """Refuse ``True``/``False`` where a number is expected.

    pydantic's lax mode reads ``alpha: true`` as 1.0 (bool is an int subclass); in a scenario
    that is always a typing slip, never a gain. Ints stay numbers, and so does a quoted number
    (``"10"``): YAML users quote by habit and the value is unambiguous.
    """
    if isinstance(value, bool):
        raise ValueError("must be a number, not a boolean")
    return value


Number = BeforeValidator(not_a_boolean)
"""Annotate any ``float``/``int`` field of a configuration model with this (the types below do)."""

StrictFloat = Annotated[float, Number]
StrictInt = Annotated[int, Number]
PositiveFloat = Annotated[float, Number, Field(gt=0, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Number, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Number, Field(allow_inf_nan=False)]
MAX_FILTER_S = 3600.0  # a filter's time constant: past an hour its estimate never moves in any flight
FilterTime = Annotated[float, Number, Field(ge=0, le=MAX_FILTER_S, allow_inf_nan=False)]


class ConfigError(ValueError):
    """Bad configuration input; ``str()`` is one line naming the field and the value."""


class FieldError(ValueError):
    """A validator's error naming its field (dotted, relative to the model that raises it)."""

    def __init__(self, field: str, value: Any, reason: str):
        super().__init__(f"{field}: {reason}, got {value!r}")
        self.field, self.value, self.reason = field, value, reason


class NestedError(FieldError):
    """A sub-model validated by hand (a registry dispatch) failed: its own one-line message,
    relative to the field that dispatched it."""

    def __init__(self, message: str):
        ValueError.__init__(self, message)
        self.field, self.value, self.reason = "", None, message


def short(value: Any) -> str:
    """``repr(value)`` in at most 60 characters, in time bounded whatever ``value`` holds:
    a structure of more than a few dozen items (or one that holds itself) is shown by
    :mod:`reprlib`, which stops at a few items per level, never by expanding it whole."""
    text = repr(value) if _small(value) else _REPR.repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _small(value: Any, budget: int = 64) -> bool:
    """True when ``value`` holds at most ``budget`` items in all (visited up to the budget)."""
    stack = [value]
    while stack:
        v = stack.pop()
        budget -= 1
        if budget < 0:
            return False
        if isinstance(v, dict):
            stack.extend(v.keys())
            stack.extend(v.values())
        elif isinstance(v, (list, tuple, set, frozenset)):
            stack.extend(v)
        elif isinstance(v, (str, bytes)) and len(v) > 1000:
            return False
        elif isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > 1000:
            return False  # repr of a huge int costs quadratic time (and may be refused)
    return True


class _BoundedRepr(reprlib.Repr):
    def repr_int(self, x: int, level: int) -> str:
        if x.bit_length() > 1000:  # repr would take quadratic time, past 4300 digits is refused
            return f"<an integer of about {int(x.bit_length() * 0.30103)} digits>"
        return super().repr_int(x, level)


_REPR = _BoundedRepr()
_REPR.maxlevel, _REPR.maxstring, _REPR.maxother, _REPR.maxlong = 3, 60, 60, 40


_MAPPING_ERRORS = frozenset({"model_type", "model_attributes_type", "dict_type", "dataclass_type"})


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """The pydantic models an annotation can hold (through Annotated, unions, tuples, dicts)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    origin = typing.get_origin(annotation)
    if origin is None:
        return []
    args = typing.get_args(annotation)
    if origin is Annotated:
        args = args[:1]
    elif origin is dict or (isinstance(origin, type) and issubclass(origin, dict)):
        args = args[1:]
    out: list[type[BaseModel]] = []
    for a in args:
        out.extend(_models_in(a))
    return out


def _field_names(model: type[BaseModel]) -> list[str]:
    return [f.alias or name for name, f in model.model_fields.items()]


def _model_at(model: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    """Walk pydantic's error location from ``model`` to the model that holds its last part.

    A list index keeps the candidates; a discriminated union (two or more models under one
    field) is resolved by the next part of the location, which pydantic sets to the tag.
    """
    current: type[BaseModel] | dict[str, type[BaseModel]] | None = model
    skip_key = False
    for part in loc[:-1]:
        if isinstance(part, int):
            continue
        if skip_key:  # a key of a dict of models (a sweep's random.params.<path>)
            skip_key = False
            continue
        if isinstance(current, dict):  # the tag of a union picks its model
            current = current.get(part)
            continue
        if current is None:
            return None
        fields = {(f.alias or n): f for n, f in current.model_fields.items()}
        if part not in fields:
            return None
        candidates = _models_in(fields[part].annotation)
        skip_key = _is_dict(fields[part].annotation)
        current = candidates[0] if len(candidates) == 1 else (_by_tag(candidates) or None)
    return current if isinstance(current, type) else None


def _is_dict(annotation: Any) -> bool:
    origin = typing.get_origin(annotation)
    if origin is Annotated or origin in (typing.Union, types.UnionType):
        return any(_is_dict(a) for a in typing.get_args(annotation)[:1 if origin is Annotated else None])
    return origin is dict or (isinstance(origin, type) and issubclass(origin, dict))


def _by_tag(models: list[type[BaseModel]]) -> dict[str, type[BaseModel]]:
    tags: dict[str, type[BaseModel]] = {}
    for m in models:
        field = m.model_fields.get("type")
        for tag in typing.get_args(field.annotation) if field is not None else ():
            tags[tag] = m
    return tags


def unknown_key_message(key: str, valid: list[str]) -> str:
    """``unknown key (did you mean gamma?)``, or the valid keys when none is close."""
    close = difflib.get_close_matches(key, valid, n=1, cutoff=0.6)
    if close:
        return f"unknown key (did you mean {close[0]}?)"
    return f"unknown key (valid keys: {', '.join(valid)})"


def unknown_key_reason(model: type[BaseModel] | None, loc: tuple) -> str:
    """What to say of the unknown key at pydantic's ``loc`` in ``model``."""
    holder = _model_at(model, loc) if model is not None else None
    if holder is None:
        return "unknown key"
    return unknown_key_message(str(loc[-1]), _field_names(holder))


def format_validation_error(err: ValidationError, skip_tags: frozenset[str] = frozenset(),
                            model: type[BaseModel] | None = None) -> str:
    """The first error of ``err`` as ``dotted.field: reason, got value``.

    ``skip_tags``: the tags of discriminated unions, which pydantic puts in the location.
    ``model``: the model validated, so that an unknown key is answered with the closest
    valid one (or the list of them); without it the line just says ``unknown key``.
    """
    errors = err.errors()
    # A typo in a key explains the 'required' error of the key it meant: name the typo first.
    first = next((e for e in errors if e["type"] == "extra_forbidden"), errors[0])
    loc = ".".join(str(p) for p in first["loc"] if not (isinstance(p, str) and p in skip_tags))
    msg = first["msg"]
    if first["type"] == "extra_forbidden":
        return f"{loc}: {unknown_key_reason(model, tuple(first['loc']))}"
    if first["type"] == "missing":
        return f"{loc}: required key missing"
    value = first.get("input")
    if first["type"] in _MAPPING_ERRORS:  # pydantic says 'a valid dictionary or instance of Leader'
        return f"{loc or '(top level)'}: must be a mapping, got {short(value)}"
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    inner = first.get("ctx", {}).get("error")
    if isinstance(inner, FieldError):  # its field is relative to the model that raised it
        text = str(inner)
        if not loc:
            return text
        return f"{loc}.{text}" if not text.startswith(":") else f"{loc}{text}"
    return f"{loc or '(top level)'}: {msg}, got {short(value)}"


def validate_nested(model: type[BaseModel], value: Any, skip_tags: frozenset[str] = frozenset()) -> Any:
    """``model.model_validate(value)``, its error re-raised as a :class:`NestedError`."""
    try:
        return model.model_validate(value)
    except ValidationError as err:
        raise NestedError(format_validation_error(err, skip_tags, model)) from None
    except NestedError:
        raise
    except FieldError as err:
        raise NestedError(str(err)) from None
