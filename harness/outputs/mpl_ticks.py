"""matplotlib's ticks made as copies of an axis's first tick, for the plotting process.

An axis makes every tick after its first by building a complete ``Tick`` (two tick marks, a
grid line and two labels, each set up from ``rcParams``) and then copying the first tick's
properties over it (``Axis._copy_tick_props``, whose ``Line2D.update_from`` deep-copies
each marker): about 2.8 M instructions a tick under callgrind, for about 150 ticks in the
three figures of a run (docs/performance.md). :func:`install` makes the same tick by
copying the first one's attributes: what the copy had left of a fresh tick is what the
first tick was made with (the same ``rcParams`` and tick keywords), and what differs (its
position and text) is set by the axis before any tick is drawn. Each copy gets its own
mutable parts: the callback registry, the sticky edges, the labels' font properties. The
PNGs are the same bytes (tests/test_perf_outputs.py draws with and without it).
"""

from __future__ import annotations

from typing import Any

_PARTS = ("tick1line", "tick2line", "gridline", "label1", "label2")


def _copy_artist(artist: Any) -> Any:
    from matplotlib import cbook
    from matplotlib.artist import _XYPair

    new = object.__new__(type(artist))  # not copy.copy: Artist.__getstate__ drops the stale callback
    new.__dict__.update(artist.__dict__)
    new._callbacks = cbook.CallbackRegistry(signals=["pchanged"])
    edges = artist._sticky_edges
    if edges is not None:
        new._sticky_edges = _XYPair(list(edges.x), list(edges.y))
    font = getattr(artist, "_fontproperties", None)
    if font is not None:
        new._fontproperties = font.copy()
    return new


def copy_tick(first: Any) -> Any:
    """A new tick of ``first``'s axis with ``first``'s properties (as ``get_major_ticks`` makes)."""
    tick = _copy_artist(first)
    for part in _PARTS:
        setattr(tick, part, _copy_artist(getattr(first, part)))
    return tick


def _extended(ticks, numticks):
    while len(ticks) < numticks:
        ticks.append(copy_tick(ticks[0]))
    return ticks[:numticks]


def _get_major_ticks(self, numticks=None):
    if numticks is None:
        numticks = len(self.get_majorticklocs())
    return _extended(self.majorTicks, numticks)


def _get_minor_ticks(self, numticks=None):
    if numticks is None:
        numticks = len(self.get_minorticklocs())
    return _extended(self.minorTicks, numticks)


def install() -> None:
    """Make every axis's further ticks by :func:`copy_tick` (this process only)."""
    from matplotlib.axis import Axis

    Axis.get_major_ticks = _get_major_ticks  # type: ignore[method-assign]
    Axis.get_minor_ticks = _get_minor_ticks  # type: ignore[method-assign]
