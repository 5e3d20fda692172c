"""matplotlib's font matching with its pure scores remembered, for the plotting process.

``FontManager.findfont`` scores every font of its list (71 here) against the properties it
is asked for, once per new set of properties (about 30 in the warm-up: the mathtext fonts
and the labels'). Two of the six scores are pure functions of two values that take a
handful of values in all, yet cost the most per font: ``score_stretch`` tries ``int()`` on
each name and catches the ``ValueError`` (twice per font for ``'normal'``), and
``score_weight`` checks ``numbers.Integral`` through the ABC machinery. :func:`install`
gives the font manager the same functions remembered per pair of arguments: every answer
is the original's, computed the first time the pair is seen, so every font found, and
every PNG, is the same (tests/test_perf_outputs.py draws with and without them).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def _remembered(score: Callable[[Any, Any, Any], float]) -> Callable[[Any, Any, Any], float]:
    """``score(self, a, b)`` answered from a dict per typed ``(a, b)``; unhashable pairs as before."""
    answers: dict[tuple[type, Any, type, Any], float] = {}

    def remembered(self, a, b):
        key = (type(a), a, type(b), b)  # 400 and 400.0 are one key to a dict, not to the original
        try:
            return answers[key]
        except KeyError:
            pass
        except TypeError:  # an unhashable value: nothing to remember
            return score(self, a, b)
        answers[key] = found = score(self, a, b)
        return found

    remembered.__wrapped__ = score  # type: ignore[attr-defined]
    return remembered


def install() -> None:
    """Remember ``score_stretch`` and ``score_weight`` on matplotlib's ``FontManager`` (once)."""
    from matplotlib.font_manager import FontManager

    for name in ("score_stretch", "score_weight"):
        score = getattr(FontManager, name)
        if not hasattr(score, "__wrapped__"):
            setattr(FontManager, name, _remembered(score))
