"""The engine start's frozen run (harness/backends/engines.py): when its accelerations have
diverged, so that the start is run again at rest."""

from __future__ import annotations

import math

from harness.backends.engines import FROZEN_DIVERGED_FPS2, frozen_diverged


def test_a_frozen_start_whose_accelerations_grew_without_bound_has_diverged():
    assert frozen_diverged(-9.5, 1.5e8)  # the paraglider's after 2.5 s frozen at 15 m/s
    assert frozen_diverged(math.nan, 0.0)
    assert frozen_diverged(0.0, -2.0 * FROZEN_DIVERGED_FPS2)


def test_an_ordinary_frozen_start_has_not_diverged():
    assert not frozen_diverged(-9.5, 7.7)  # the paraglider's first frame
    assert not frozen_diverged(0.0, 32.2)  # a frozen airframe at rest: gravity
