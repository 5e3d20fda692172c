"""The Python API beside the CLI, for notebooks and scripts.

    >>> from harness import api
    >>> result = api.run("scenarios/lateral.yaml", overrides={"controller.gamma": 10})
    >>> result.timeseries.head(); result.summary["rms_error_y_m"]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from harness.backends.base import Backend
from harness.config import Scenario, load_scenario, scenario_from_dict
from harness.sim.loop import LogSink, RunResult, run_scenario

__all__ = ["Scenario", "RunResult", "load", "run", "load_scenario", "scenario_from_dict", "write"]


def load(path: str | Path, overrides: Mapping[str, Any] | Sequence[tuple[str, Any]] = ()) -> Scenario:
    """Read and validate a scenario file, with dotted-path overrides."""
    return load_scenario(path, overrides)


def run(
    scenario: Scenario | str | Path,
    overrides: Mapping[str, Any] | Sequence[tuple[str, Any]] = (),
    backend: Backend | None = None,
    progress: Callable[[int, int], None] | None = None,
    log_sink: LogSink | None = None,
) -> RunResult:
    """Fly a scenario (object or path) and return its result (time series + summary);
    ``log_sink`` takes the rows as they are flown (not for a formation)."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, overrides)
    elif overrides:
        from harness.config import apply_overrides

        scenario = scenario_from_dict(apply_overrides(scenario.canonical_dict(), overrides))
    if scenario.followers:  # a formation (harness/sim/formation.py): one flight model per aircraft
        from harness.sim.formation import run_formation

        if backend is not None:
            raise ValueError("backend: a formation makes one flight model per aircraft; pass none")
        return run_formation(scenario, progress=progress)  # type: ignore[return-value]
    return run_scenario(scenario, backend=backend, progress=progress, log_sink=log_sink)


def write(result: RunResult, out_dir: str | Path, plots: bool = True, fmt: str = "csv") -> dict[str, Path]:
    """Write ``timeseries.csv`` (``timeseries.parquet`` with ``fmt="parquet"``), ``summary.json``
    and (optionally) the PNGs into ``out_dir``."""
    from harness.outputs.files import write_run

    out = Path(out_dir)
    if getattr(result, "followers", None):  # a FormationResult
        from harness.outputs.formation import write_formation

        return write_formation(result, out, plots=plots)
    paths = write_run(result, out, fmt)
    if plots:
        from harness.outputs.plots import write_plots

        paths.update(write_plots(result, out))
    return paths
