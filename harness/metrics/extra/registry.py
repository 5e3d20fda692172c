"""The metric registry: one declaration per plug-in figure of merit, as for controllers and
wind models.

A metric's module declares a :class:`MetricSpec` (a name, its
:class:`~harness.metrics.names.Figure` rows, the time-series columns it reads and the pure
function computing its figures from them) and calls :func:`register_metric`. The summary holds
its figures after the built-in ones, in registration order; the sweep CSV, ``expect`` and the
console table read them with the built-in table (:func:`harness.metrics.keys.all_figures`).
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from harness.core.discovery import Discovery
from harness.core.registry import Registry
from harness.metrics.names import FIGURES, Figure

# The summary's and a sweep row's own keys: a figure named like one would overwrite it.
RESERVED = ("status", "cause", "diverged_at_s", "regime", "warnings", "scenario_name", "scenario_hash", "versions",
            "trim", "wall_s", "expect_failures", "scenario", "run_id", "label", "trim_ok", "message")


@dataclass(frozen=True)
class MetricSpec:
    """One plug-in metric: ``name`` (an identifier), its ``figures`` (keys may hold ``{a}``, not
    ``{i}``: the function sees the window, not the gust changes), the ``columns`` of the time
    series it reads and ``compute(columns) -> {key: value}``, given each column over the metrics
    window (numpy arrays, at least one row) and giving a value for every key of its figures."""

    name: str
    figures: tuple[Figure, ...]
    columns: tuple[str, ...]
    compute: Callable[[Mapping[str, np.ndarray]], Mapping[str, float]]
    summary: str = ""

    def keys(self) -> list[str]:
        return [k for f in self.figures for k in f.keys(0)]

    def evaluate(self, column: Callable[[str], np.ndarray], window: np.ndarray) -> dict[str, float]:
        """This metric's figures over the rows of ``window`` (a mask of the run's rows), in the
        order of its keys; NaN for an empty window, as the built-in window figures."""
        keys = self.keys()
        if not np.any(window):
            return dict.fromkeys(keys, math.nan)
        got = self.compute({c: np.asarray(column(c))[window] for c in self.columns})
        odd = sorted(set(got) ^ set(keys))
        if odd:
            raise ValueError(f"metric {self.name!r} gave {odd[0]!r}: its figures are {', '.join(keys)}")
        return {k: float(got[k]) for k in keys}


def _collision(spec: MetricSpec) -> str | None:
    """The first of ``spec``'s keys another figure (built-in or registered) can also produce."""
    others = [(f, "built-in figure") for f in FIGURES]
    others += [(f, f"figure of metric {s.name!r}")
               for s in _REGISTRY.specs.values() if s.name != spec.name for f in s.figures]
    for g in spec.figures:
        for key in g.keys(0):
            if key in RESERVED:
                return f"figure {key!r} is a key of the summary itself"
            # ours are concrete keys ({a} spelled out, no {i}): a match of the other's pattern is all
            for f, whose in others:
                if f.matches(key):
                    both = "" if key in (g.key, f.key) else f" (both give {key!r})"
                    return f"figure {g.key!r} collides with the {whose} {f.key!r}{both}"
    return None


def _check_figures(spec: MetricSpec) -> None:
    """Refuse a metric without figures, with a figure of the gust changes, with a key twice or
    with one another figure can also produce (:func:`_collision`)."""
    if not spec.figures:
        raise ValueError(f"metric {spec.name!r} declares no figure")
    held = [f.key for f in spec.figures if "{i}" in f.key]
    if held:
        raise ValueError(f"metric {spec.name!r}: figure {held[0]!r} holds {{i}} (a gust change); a metric sees "
                         "the window only")
    keys = spec.keys()
    if len(set(keys)) != len(keys):
        raise ValueError(f"metric {spec.name!r} declares a figure key twice")
    clash = _collision(spec)
    if clash:
        raise ValueError(f"metric {spec.name!r}: {clash}")


_REGISTRY: Registry[MetricSpec] = Registry(
    "metric", Discovery("harness.metrics.extra", skip={"registry"}, group="aapf_harness.metrics"),
    id_noun="metric name", name_of=lambda spec: spec.name, check=_check_figures)


def register_metric(spec: MetricSpec) -> MetricSpec:
    return _REGISTRY.register(spec)


def unregister_metric(name: str) -> None:
    _REGISTRY.unregister(name)


def registered_metric(spec: MetricSpec) -> contextlib.AbstractContextManager[MetricSpec]:
    """``with registered_metric(spec):`` the metric exists inside the block only."""
    return _REGISTRY.registered(spec)


def metric_specs() -> tuple[MetricSpec, ...]:
    """The registered metrics, in registration order (the package's modules by name, then the
    plugins), after discovery."""
    return tuple(_REGISTRY.specs[name] for name in _REGISTRY.names())


def metric_names() -> tuple[str, ...]:
    """The registered metrics' names, in the order of :func:`metric_specs`."""
    return tuple(spec.name for spec in metric_specs())


def metric_figures() -> tuple[Figure, ...]:
    """The plug-in metrics' figures, in the order their values enter a summary."""
    return tuple(f for spec in metric_specs() for f in spec.figures)


def extra_figures(column: Callable[[str], np.ndarray], window: np.ndarray) -> dict[str, float]:
    """Every registered metric's figures over the rows of ``window``, in registration order."""
    out: dict[str, float] = {}
    for spec in metric_specs():
        out.update(spec.evaluate(column, window))
    return out
