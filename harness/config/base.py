"""The base of every configuration model (scenario, controller, backend, aircraft, sweep).

Frozen, unknown keys refused; errors are one line naming the dotted field and the value.
:class:`FieldError` is what a validator raises to name its field; :func:`format_validation_error`
turns pydantic's error into that line. Nothing here knows any concrete model, so every other
configuration module can import it without a cycle.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError


class ConfigModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)


PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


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
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def format_validation_error(err: ValidationError, skip_tags: frozenset[str] = frozenset()) -> str:
    """The first error of ``err`` as ``dotted.field: reason, got value``.

    ``skip_tags``: the tags of discriminated unions, which pydantic puts in the location.
    """
    first = err.errors()[0]
    loc = ".".join(str(p) for p in first["loc"] if not (isinstance(p, str) and p in skip_tags))
    msg = first["msg"]
    if first["type"] == "extra_forbidden":
        return f"{loc}: unknown key"
    value = first.get("input")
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
        raise NestedError(format_validation_error(err, skip_tags)) from None
    except NestedError:
        raise
    except FieldError as err:
        raise NestedError(str(err)) from None
