"""Automatic tuning: ``aapf-tune`` (Optuna over a tune file's search space and training cases).

:mod:`.spec` (the tune file) -> :mod:`.objective` (one trial: fly the training cases, one
number) -> :mod:`.study` (the Optuna study in a database, workers, resume, the outputs);
:mod:`.evaluate` flies tuned and stated controllers on held-out cases for
:mod:`harness.report.paper.compare`. docs/tuning.md, 'Automatic tuning'.
"""

from harness.tune.spec import Tune, TuneError, load_tune, tune_from_dict

__all__ = ["Tune", "TuneError", "load_tune", "tune_from_dict"]
