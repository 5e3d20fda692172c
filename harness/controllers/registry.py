"""The controller registry: one declaration per controller, everything else derived.

A controller module declares a :class:`ControllerSpec` (its ``type`` tag, its configuration
model, how to build its loop) and calls :func:`register_controller` once. The scenario's
``controller`` key, the list of types, the loop factory and the CLI's listing all read this
registry, so adding a controller is one module (docs/architecture.md).
"""

from __future__ import annotations

import builtins
import contextlib
import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from harness.core.base import TaggedConfig
from harness.core.discovery import Discovery
from harness.core.registry import Registry

if TYPE_CHECKING:
    from harness.backends.base import Limits
    from harness.controllers.base import OuterLoop

DEFAULT_CONTROLLER = "aapf_pid"
"""The type of a ``controller`` mapping without ``type`` (the paper's controller)."""


class ControllerConfig(TaggedConfig):
    """Base of every controller's configuration model; ``type`` is its registry tag."""

    @classmethod
    def default_type(cls) -> str:
        return DEFAULT_CONTROLLER

    @classmethod
    def registered_types(cls) -> tuple[str, ...]:
        return controller_types()


@dataclass(frozen=True)
class Tuning:
    """How ``aapf-tune`` searches a controller's gains: one tune file per tuning
    (tools/make_tunes.py writes ``tunes/<aircraft>/<name>.yaml``).

    ``name``: the file's name (the type, or the type and a variant); ``label``: its row in the
    report (default ``name``); ``fixed``: keys set in every trial (e.g. ``x_form``); ``ranges``:
    key -> ``(min, max, scale)`` with scale ``log`` or ``linear``; ``start``: the first trial
    (the hand-tuned or stated gains), by key."""

    name: str
    ranges: Mapping[str, tuple[float, float, str]]
    start: Mapping[str, Any]
    fixed: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    label: str = ""


@dataclass(frozen=True)
class RegimeTerms:
    """Which of a controller's logged terms (``term_*`` columns) are its velocity command's
    along-track and cross-track components [m/s] and its x integral [m s], for the regime
    figures of harness/metrics/regime.py; None where the controller has no such term."""

    velocity_x: str | None = None
    velocity_y: str | None = None
    x_integral: str | None = None


@dataclass(frozen=True)
class ControllerSpec:
    """One controller: ``type`` (the tag in scenario files), ``config`` (its pydantic model,
    whose ``type`` field is ``Literal[type]``), ``build(config, limits) -> OuterLoop``, a
    one-line ``summary`` for listings, ``tunings`` (how aapf-tune searches it; none declared:
    :func:`controller_tunings` derives one from the config's defaults) and its ``regime_terms``.

    ``adapter``: not a law but a way to fly one given elsewhere (``policy``: a policy module), so
    flown only where a scenario names it: :func:`controller_types` (``all``, the tunes, the
    baseline comparison) leaves it out, ``--list controllers`` shows it; ``example``: the keys
    beyond its defaults that a valid config needs (the registration builds the loop from them);
    ``time_powers``: gain -> the power of seconds in its unit, for the gains that the outer loop's
    time scale rescales (harness/config/outer_scaling.py; a gain not named, a velocity bound, an
    angle, a length, is kept)."""

    type: str
    config: builtins.type[ControllerConfig]
    build: Callable[[Any, Limits | None], OuterLoop]
    summary: str = ""
    tunings: tuple[Tuning, ...] = ()
    regime_terms: RegimeTerms = RegimeTerms()
    adapter: bool = False
    example: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    time_powers: Mapping[str, int] = dataclasses.field(default_factory=dict)


TERM_PREFIX = "term_"
"""Every logged controller term starts with this: the loop's own columns (``throttle``,
``heading_setpoint_deg``, ...) never do, so a term cannot take one of their names."""


def check_term_names(ctype: str, names: Any) -> tuple[str, ...]:
    """``names`` (a loop's ``term_names``) as the time series' columns allow them: a tuple of
    distinct identifiers, each starting with :data:`TERM_PREFIX`. Raises ValueError naming the term."""
    if not isinstance(names, tuple) or not all(isinstance(n, str) for n in names):
        raise ValueError(f"controller {ctype!r}: term_names must be a tuple of strings, got {names!r}")
    for n in names:
        if not n.startswith(TERM_PREFIX) or not n.isidentifier() or n == TERM_PREFIX:
            raise ValueError(f"controller {ctype!r}: logged term {n!r} must be an identifier starting with "
                             f"{TERM_PREFIX!r} (its column in the time series; e.g. {TERM_PREFIX + n!r}), so that "
                             f"it cannot take the name of one of the loop's own columns")
    seen = {n for n in names if names.count(n) > 1}
    if seen:
        raise ValueError(f"controller {ctype!r}: logged term {sorted(seen)[0]!r} is named twice (one column each)")
    return names


def _check_loop(spec: ControllerSpec) -> None:
    """Refuse a controller whose loop, built from its defaults, logs terms the time series
    cannot hold (:func:`check_term_names`) or names regime terms it does not log."""
    loop = spec.build(spec.config.model_validate({"type": spec.type, **spec.example}), None)
    check_term_names(spec.type, getattr(loop, "term_names", None))
    rt = spec.regime_terms
    missing = [t for t in (rt.velocity_x, rt.velocity_y, rt.x_integral) if t is not None and t not in loop.term_names]
    if missing:
        raise ValueError(f"controller {spec.type!r}: regime_terms names terms its loop does not log: {missing}")


_REGISTRY: Registry[ControllerSpec] = Registry(
    "controller type", Discovery("harness.controllers", skip={"base", "registry"}, group="aapf_harness.controllers",
                                 builtins={"aapf_pid": "aapf_pid", "linear_pid": "linear_pid",
                                           "symmetric_apf": "symmetric_apf", "pursuit": "pursuit"}),
    check=_check_loop)
"""The built-ins, each imported when its type is looked up; the package's other modules and the
plugins, imported when a lookup misses or all are listed."""


def register_controller(spec: ControllerSpec) -> ControllerSpec:
    """Add ``spec``; a second spec under the same tag is refused (a typo would shadow one), and
    so is one :func:`_check_loop` refuses."""
    return _REGISTRY.register(spec)


def unregister_controller(name: str) -> None:
    """Remove a registered controller (tests that register a toy one)."""
    _REGISTRY.unregister(name)


def registered_controller(spec: ControllerSpec) -> contextlib.AbstractContextManager[ControllerSpec]:
    """``with registered_controller(spec):`` the controller exists inside the block only."""
    return _REGISTRY.registered(spec)


def controller_types(adapters: bool = False) -> tuple[str, ...]:
    """The registered ``controller.type`` values of the laws (the built-ins, then the others in
    registration order); with ``adapters``, the adapters after them (:attr:`ControllerSpec.adapter`)."""
    ordered = _REGISTRY.names()
    laws = tuple(name for name in ordered if not _REGISTRY.specs[name].adapter)
    return laws + tuple(name for name in ordered if _REGISTRY.specs[name].adapter) if adapters else laws


def controller_spec(name: str) -> ControllerSpec:
    return _REGISTRY.get(name, controller_types)


def controller_tunings(name: str) -> tuple[Tuning, ...]:
    """The declared tunings of controller ``name``; without any, one over each positive number
    of its config's defaults, a decade either side on a log scale, started at the default."""
    spec = controller_spec(name)
    if spec.tunings:
        return spec.tunings
    defaults = spec.config.model_validate({"type": name, **spec.example}).model_dump()
    numbers = {k: v for k, v in defaults.items()
               if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0}
    return (Tuning(name=name, ranges={k: (v / 10.0, v * 10.0, "log") for k, v in numbers.items()}, start=numbers),)


def parse_controller(value: Any) -> Any:
    """The ``controller`` key of a scenario: a mapping dispatched on ``type`` to its model
    (no ``type``: :data:`DEFAULT_CONTROLLER`), or a config object as it is."""
    return _REGISTRY.parse(value, ControllerConfig, DEFAULT_CONTROLLER, "must be a mapping",
                           lambda: controller_types(adapters=True))  # shown as 'controller: must be ...'


def build_controller(config: ControllerConfig, limits: Limits | None = None) -> OuterLoop:
    """The outer loop for a ``controller`` config; ``limits``: the scenario's saturations
    (a :class:`harness.backends.base.Limits`) or None for the paper's."""
    loop = controller_spec(config.type).build(config, limits)
    check_term_names(config.type, loop.term_names)  # a config may change the terms: checked again
    return loop
