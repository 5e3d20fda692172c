"""The race's statistics: scale-free means over cases and a paired bootstrap of their ratio.

Cases differ in scale by orders of magnitude (a gust case beside a join-up from 150 m),
so an arithmetic mean over cases is the capture cases' mean. Entries are compared by the
**geometric mean** of a figure over the same cases: the ratio of two entries' geometric means
is the geometric mean of their per-case ratios, so a case counts by how much better one entry
is, not by how large its errors are. The interval is a **paired** bootstrap over cases (both
entries resampled on the same case indices), percentile method, seeded: reproducible.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


def geometric_mean(values: Sequence[float]) -> float:
    """exp(mean(log v)) of positive values (NaN for none; a value <= 0 counts as 1e-9)."""
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return math.nan
    return float(np.exp(np.mean(np.log(np.maximum(a, 1e-9)))))


MIN_CASES = 3
"""Fewer paired cases than this decide nothing: a bootstrap of one or two cases has no spread to speak of."""


@dataclass(frozen=True)
class Ratio:
    """``value``: geometric-mean ratio of ``a`` to ``b`` over paired cases; ``low``, ``high``:
    its bootstrap interval; ``n``: the cases."""

    value: float
    low: float
    high: float
    n: int

    @property
    def below_one(self) -> bool:
        """``a`` better than ``b`` with the interval wholly below 1 (over at least :data:`MIN_CASES` cases)."""
        return self.n >= MIN_CASES and self.high < 1.0

    @property
    def above_one(self) -> bool:
        """``a`` worse than ``b`` with the interval wholly above 1 (over at least :data:`MIN_CASES` cases)."""
        return self.n >= MIN_CASES and self.low > 1.0


def paired_ratio(a: Sequence[float], b: Sequence[float], *, resamples: int, seed: int,
                 level: float = 0.95) -> Ratio:
    """The geometric-mean ratio of ``a`` to ``b`` (paired by index) with a ``level`` paired
    bootstrap interval of ``resamples`` resamples. One case gives a zero-width interval."""
    la = np.log(np.maximum(np.asarray(a, dtype=float), 1e-9))
    lb = np.log(np.maximum(np.asarray(b, dtype=float), 1e-9))
    if la.shape != lb.shape:
        raise ValueError(f"paired samples of different lengths: {la.shape} and {lb.shape}")
    n = la.size
    if n == 0:
        return Ratio(math.nan, math.nan, math.nan, 0)
    d = la - lb
    value = float(np.exp(d.mean()))
    if n == 1:
        return Ratio(value, value, value, 1)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, n, size=(resamples, n))
    means = d[idx].mean(axis=1)
    tail = 0.5 * (1.0 - level)
    low, high = np.quantile(means, [tail, 1.0 - tail])
    return Ratio(value, float(np.exp(low)), float(np.exp(high)), n)
