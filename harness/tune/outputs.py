"""The outputs of a tune (``OUT/best.yaml``, ``trials.csv``, ``history.png``,
``importances.png``), each written under a temporary name and renamed (harness/outputs/owned.py),
and replaced only when aapf-tune wrote what is there."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from harness.outputs.owned import (
    OutputRefused,
    atomic_path,
    is_matplotlib_png,
    kind,
    refuse_to_replace,
    starts_with,
    write_text,
)
from harness.tune.spec import Tune
from harness.tune.storage import WORKER_ATTR

BEST_HEAD = "# Written by aapf-tune from "
OUTPUTS = {"best": "best.yaml", "trials": "trials.csv", "history": "history.png", "importances": "importances.png"}


_OURS = {"best": starts_with(BEST_HEAD.encode()), "trials": starts_with(b"number,"),
         "history": is_matplotlib_png, "importances": is_matplotlib_png}


def check_outputs(out: Path) -> None:
    """Refuse, before any trial, an ``--out`` whose output names hold something aapf-tune did
    not write (a link, a folder, another program's file): it would be replaced at the end."""
    if kind(out) == "link":
        raise OutputRefused(f"--out: {str(out)!r} is a link; a tune folder is never written through one")
    if kind(out) not in ("dir", "missing"):
        raise OutputRefused(f"--out: is a file, not a folder, got {str(out)!r}")
    for key, name in OUTPUTS.items():
        refuse_to_replace(out / name, "--out", _OURS[key], "aapf-tune")

def best_scenario_text(tune: Tune, params: dict[str, Any], value: float, number: int) -> str:
    """The first training case with the best parameters, as a scenario file for aapf-run."""
    import yaml

    from harness.config import scenario_from_dict

    raw = tune.raw_for(tune.cases[0], params)
    raw["name"] = f"{tune.name}_best"
    raw["description"] = f"best of aapf-tune {tune.name} (trial {number}, objective {value:.6g})"
    raw.pop("expect", None)
    scenario_from_dict(raw)  # it must run
    head = (f"{BEST_HEAD}{tune.path or tune.name}: the best trial ({number}) of study\n"
            f"# {tune.name!r}, objective {value:.6g} over {len(tune.cases)} training cases; the scenario is\n"
            f"# the first training case ({tune.cases[0].label}). Run it: aapf-run THIS_FILE\n")
    return head + yaml.safe_dump(raw, sort_keys=False, default_flow_style=None, width=110)


def write_outputs(tune: Tune, study: Any, out: Path, plots: bool = True) -> dict[str, Path]:
    """``best.yaml`` (a scenario for aapf-run), ``trials.csv`` (every trial), and Optuna's
    ``history.png`` and ``importances.png``."""
    check_outputs(out)
    best = study.best_trial
    paths = {"best": out / OUTPUTS["best"], "trials": out / OUTPUTS["trials"]}
    write_text(paths["best"], best_scenario_text(tune, dict(best.params), float(best.value), best.number))
    df = study.trials_dataframe()
    df = df.drop(columns=[c for c in df.columns if c.endswith(WORKER_ATTR)])  # a pid: differs run to run
    with atomic_path(paths["trials"]) as tmp:
        df.to_csv(tmp, index=False)
    if not plots:
        return paths
    os.environ.setdefault("MPLBACKEND", "Agg")
    import warnings

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import optuna.visualization.matplotlib as ovm

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # ExperimentalWarning of the matplotlib backend
        for key, fn in (("history", ovm.plot_optimization_history), ("importances", ovm.plot_param_importances)):
            try:
                ax: Any = fn(study)
                fig: Any = ax.figure if hasattr(ax, "figure") else ax.flat[0].figure
                fig.set_size_inches(8, 5)
                fig.tight_layout()
            except Exception:  # noqa: BLE001  importances need two finished trials with varied params
                plt.close("all")
                continue
            with atomic_path(out / OUTPUTS[key]) as tmp:  # a full disk is the command's error
                fig.savefig(tmp, format="png", dpi=100)
            plt.close(fig)
            paths[key] = out / OUTPUTS[key]
    return paths
