"""``aapf-bench``: the fair race between controllers (docs/benchmark.md).

A suite file declares the entries (each a controller and the information it is given), the
aircraft, one tuning budget for every entry, the training cases and the held-out test cases;
:func:`run_race` tunes each entry with that budget, flies the test split (and the gain and
sensing perturbations), and writes a leaderboard whose every sentence comes from a rule.
"""

from harness.bench.race import Quick, RaceResult, quick_suite, run_race
from harness.bench.suite import Suite, SuiteError, load_suite

__all__ = ["Quick", "RaceResult", "Suite", "SuiteError", "load_suite", "quick_suite", "run_race"]
