"""Figures of merit beyond the built-in table, one module per metric, each declared to
:mod:`.registry` with its figures and a pure function of the metrics window's columns.

Any module of this package and any installed plugin (entry-point group
``aapf_harness.metrics``) is imported the first time the figures are asked for: when a summary
is computed, a sweep's CSV header is fixed, or a key outside the built-in table is looked up;
importing :mod:`harness.metrics.names` imports none of it. A new metric is one module that
calls :func:`register_metric` (docs/architecture.md).
"""

from harness.metrics.extra.registry import (
    MetricSpec,
    extra_figures,
    metric_figures,
    metric_names,
    metric_specs,
    register_metric,
    registered_metric,
    unregister_metric,
)

__all__ = ["MetricSpec", "extra_figures", "metric_figures", "metric_names", "metric_specs", "register_metric",
           "registered_metric", "unregister_metric"]
