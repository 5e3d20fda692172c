"""The questions asked of every figure of merit, the table's (:mod:`harness.metrics.names`) and
the plug-ins' (:mod:`harness.metrics.extra`, after them): a run's keys, whether a key is a
figure, its unit, the console table's keys.

The plug-ins are discovered on the first call that needs them: listing every key does; asking
about one key does only when the table does not hold it, so a scenario whose ``expect`` names
built-in figures alone discovers nothing.
"""

from __future__ import annotations

from harness.metrics.extra import metric_figures
from harness.metrics.names import FIGURES, Figure


def all_figures() -> tuple[Figure, ...]:
    """:data:`~harness.metrics.names.FIGURES`, then the plug-in metrics' figures."""
    return FIGURES + metric_figures()


def summary_keys(n_events: int, *, plugins: bool = True) -> set[str]:
    """Every scalar key :func:`harness.metrics.compute.summarize` can produce for ``n_events``
    (``plugins=False``: the table's alone, with nothing discovered)."""
    return {k for f in (all_figures() if plugins else FIGURES) for k in f.keys(n_events)}


def _figure_of(key: str) -> Figure | None:
    """The figure ``key`` belongs to: the table's first, the plug-ins' on a miss."""
    found = next((f for f in FIGURES if f.matches(key)), None)
    return found if found is not None else next((f for f in metric_figures() if f.matches(key)), None)


def is_summary_key(key: str) -> bool:
    """Whether ``key`` is a summary figure of some run (any number of gust changes)."""
    return _figure_of(key) is not None


def unit_of(key: str) -> str:
    """The unit of a summary key (empty if the key is not a figure of merit)."""
    found = _figure_of(key)
    return found.unit if found else ""


def console_keys() -> tuple[str, ...]:
    """The figures ``aapf-run`` prints after a run: those marked ``console``, in the order of
    :func:`all_figures`, each ``{a}`` figure on its ``console_axes``."""
    return tuple(k for f in all_figures() if f.console and "{i}" not in f.key for k in f.keys(0, f.console_axes))
