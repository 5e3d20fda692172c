"""Files from a run: ``timeseries.csv`` and ``summary.json`` (I/O lives here, at the edge)."""

from __future__ import annotations

import json
import math
from pathlib import Path

from harness.sim.loop import RunResult


def _clean(obj):
    """JSON has no NaN: write null instead, recursively."""
    if isinstance(obj, float):
        return None if not math.isfinite(obj) else obj
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def timeseries_to_csv(timeseries, path: Path) -> None:
    """The one CSV format of a time series (``aapf-run`` and ``aapf-sweep --keep-timeseries``).

    A fixed float format and line ending make the file byte-identical run to run."""
    timeseries.to_csv(path, index=False, float_format="%.9g", lineterminator="\n")


def write_timeseries(result: RunResult, path: Path) -> Path:
    timeseries_to_csv(result.timeseries, path)
    return path


def summary_for_file(result: RunResult) -> dict:
    summary = dict(result.summary)
    summary.pop("wall_s", None)  # wall time differs run to run; it is printed, not stored
    return _clean(summary)


def write_summary(result: RunResult, path: Path) -> Path:
    path.write_text(json.dumps(summary_for_file(result), indent=2, sort_keys=False) + "\n")
    return path


def write_run(result: RunResult, out_dir: Path) -> dict[str, Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    return {
        "timeseries": write_timeseries(result, out_dir / "timeseries.csv"),
        "summary": write_summary(result, out_dir / "summary.json"),
    }
