"""``aapf-plot results.csv``: figures of a sweep from its CSV (and its kept time series).

- ``<stem>_error_<axis>.png``: the paper's Figure 9/10 layout, one panel per label (3x3 for
  the tables), E_y (or ``--axis x`` for Table 3) against time, every run of a label overlaid
  (e.g. seeds); needs the time series kept with ``aapf-sweep --keep-timeseries DIR``.
- ``<stem>_<metric>.png``: a figure of merit (default ``rms_error_<axis>_m``) by label (when
  there are few labels) and against each varied parameter; diverged/errored runs in red.

Exit codes: 0 written; 2 bad input (no such CSV, unknown metric, no time series found).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from harness.outputs.owned import (  # noqa: E402
    OutputRefused,
    is_matplotlib_png,
    kind,
    refuse_to_replace,
    savefig,
    shown,
)
from harness.outputs.plots import AXIS_LABELS  # noqa: E402  the run's figures and the sweep's: one set of labels

NON_PARAM = {"run_id", "label", "diverged_at_s", "trim_ok", "scenario_hash", "status", "regime", "message", "wall_s"}
MAX_PANELS = 100
MAX_BARS = 30


class PlotError(ValueError):
    """Bad plot input; ``str()`` is one line."""


def read_results(csv_path: str | Path) -> pd.DataFrame:
    path = Path(csv_path)
    if path.is_dir():
        raise PlotError(f"{path}: is a folder, not a sweep CSV")
    if not path.is_file():
        raise PlotError(f"{path}: no such file")
    try:
        df = pd.read_csv(path, dtype={"run_id": str, "label": str, "status": str, "message": str},
                         keep_default_na=False, na_values=[""])
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as err:
        raise PlotError(f"{path}: not a sweep CSV ({' '.join(str(err).split())[:120]})") from None
    except OSError as err:
        raise PlotError(f"{path}: cannot read ({err.strerror})") from None
    for col in ("run_id", "label", "status"):
        if col not in df.columns:
            raise PlotError(f"{path}: not a sweep CSV (no {col} column)")
    return df


def read_timeseries(path: Path) -> pd.DataFrame:
    """A kept time series (``.csv`` or ``.parquet``); a corrupt or unreadable one is a :class:`PlotError`."""
    try:
        return pd.read_csv(path) if path.suffix == ".csv" else pd.read_parquet(path)
    except OSError as err:
        raise PlotError(f"{path}: cannot read ({err.strerror or ' '.join(str(err).split())[:120]})") from None
    except (ValueError, UnicodeDecodeError, ImportError) as err:  # pandas' and pyarrow's parse errors
        raise PlotError(f"{path}: not a time series ({' '.join(str(err).split())[:120]})") from None


def param_columns(df: pd.DataFrame) -> list[str]:
    """The varied parameters: every column that is not an id, a summary figure or metadata."""
    from harness.metrics.keys import summary_keys

    n = max((int(m.group(1)) for c in df.columns if (m := re.search(r"_e(\d+)$", c))), default=0)
    figures = summary_keys(n)
    return [c for c in df.columns if c not in NON_PARAM and c not in figures]


def _gust_events(ts: pd.DataFrame) -> list[float]:
    """Times at which the gust starts to change after being steady (from the kept time series)."""
    cols = [c for c in ("gust_north_mps", "gust_east_mps", "gust_down_mps") if c in ts.columns]
    if not cols or len(ts) < 3:
        return []
    g = ts[cols].to_numpy()
    moving = np.any(np.abs(np.diff(g, axis=0)) > 1e-9, axis=1)
    starts = np.nonzero(moving[1:] & ~moving[:-1])[0] + 1
    if len(moving) and moving[0]:
        starts = np.concatenate([[0], starts])
    t = ts["time_s"].to_numpy()
    return [float(t[i]) for i in starts]


def errors_panels(df: pd.DataFrame, timeseries_dir: Path, path: Path, axis: str = "y") -> Path:
    """One panel per label, error along ``axis`` against time (paper, Figures 9 and 10)."""
    labels = list(dict.fromkeys(df["label"]))
    if len(labels) > MAX_PANELS:
        labels = labels[:MAX_PANELS]
    found = 0
    n = len(labels)
    ncols = math.ceil(math.sqrt(n))
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 2.5 * nrows), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    col = f"error_{axis}_m"
    for ax, label in zip(axes.flat, labels, strict=False):
        rows = df[df["label"] == label]
        events: list[float] = []
        bad = []
        for _, row in rows.iterrows():
            f = timeseries_dir / f"{row['run_id']}.csv"
            if not f.is_file():  # aapf-sweep --format parquet
                f = f.with_suffix(".parquet")
                if not f.is_file():
                    continue
            ts = read_timeseries(f)
            if col not in ts.columns:
                raise PlotError(f"{f}: no {col} column")
            found += 1
            many = len(rows) > 1
            ax.plot(ts["time_s"], ts[col], lw=0.7 if many else 1.0, alpha=0.6 if many else 1.0,
                    color="red" if row["status"] != "ok" else None)
            events = events or _gust_events(ts)
            if row["status"] != "ok":
                bad.append(row["status"])
        for t in events:
            ax.axvline(t, color="0.5", lw=0.8, ls="--")
        ax.axhline(0.0, color="0.7", lw=0.6)
        ax.set_title(label + (f" ({', '.join(sorted(set(bad)))})" if bad else ""), fontsize=9,
                     color="red" if bad else "black")
        ax.grid(True, alpha=0.3)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax in axes[-1, :]:
        ax.set_xlabel("time [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel(AXIS_LABELS[axis])
    if found == 0:
        plt.close(fig)
        raise PlotError(f"{timeseries_dir}: no time series of these runs (run the sweep with --keep-timeseries)")
    fig.suptitle(f"tracking error {AXIS_LABELS[axis]} by label")
    _save(fig, path, dpi=110)
    return path


def _save(fig, path: Path, **kwargs) -> None:
    """Written under a temporary name and renamed (harness/outputs/owned.py): a full disk or a
    Ctrl-C leaves the old figure whole, never half a PNG."""
    try:
        savefig(fig, path, **kwargs)
    except OSError as err:
        raise PlotError(f"--out: cannot write {shown(path)} ({err.strerror or err})") from None
    finally:
        plt.close(fig)


def _numeric(s: pd.Series) -> pd.Series | None:
    v = pd.to_numeric(s, errors="coerce")
    return v if v.notna().all() and v.nunique() > 1 else None


def metric_chart(df: pd.DataFrame, metric: str, path: Path) -> Path:
    """The figure of merit by label and against each varied numeric parameter."""
    if metric not in df.columns:
        raise PlotError(f"--metric: not a column of the CSV, got {metric!r}")
    y = pd.to_numeric(df[metric], errors="coerce")
    ok = (df["status"] == "ok").to_numpy()
    params = [(c, v) for c in param_columns(df) if (v := _numeric(df[c])) is not None]
    labels = list(dict.fromkeys(df["label"]))
    with_bars = len(labels) <= MAX_BARS
    n = len(params) + (1 if with_bars else 0)
    if n == 0:
        raise PlotError("nothing to plot against: no varied numeric parameter and too many labels")
    ncols = min(n, 3)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.2 * nrows), squeeze=False,
                             constrained_layout=True)
    flat = list(axes.flat)
    k = 0
    if with_bars:
        ax = flat[k]
        k += 1
        means = [float(np.nanmean(y[df["label"] == lb])) if (df["label"] == lb).any() else math.nan for lb in labels]
        colors = ["C0" if (df.loc[df["label"] == lb, "status"] == "ok").all() else "red" for lb in labels]
        ax.bar(range(len(labels)), means, color=colors)
        ax.set_xticks(range(len(labels)), labels, rotation=60 if len(labels) > 6 else 0, ha="right" if
                      len(labels) > 6 else "center", fontsize=8)
        ax.set_ylabel(metric)
        ax.set_title("by label")
        ax.grid(True, axis="y", alpha=0.3)
    for c, x in params:
        ax = flat[k]
        k += 1
        ax.scatter(x[ok], y[ok], s=16, label="ok")
        if (~ok).any():
            ax.scatter(x[~ok], y[~ok], s=22, marker="x", color="red", label="diverged/error")
            ax.legend(fontsize=7)
        positive = x[x > 0]
        if len(positive) and positive.max() / positive.min() >= 100:
            if (x <= 0).any():
                ax.set_xscale("symlog", linthresh=float(positive.min()))
            else:
                ax.set_xscale("log")
        ax.set_xlabel(c)
        ax.set_ylabel(metric)
        ax.grid(True, alpha=0.3)
    for ax in flat[k:]:
        ax.set_visible(False)
    fig.suptitle(f"{metric} over the sweep ({len(df)} runs)")
    _save(fig, path, dpi=110)
    return path


def plot_sweep(csv_path: str | Path, timeseries_dir: str | Path | None = None, out_dir: str | Path | None = None,
               axis: str = "y", metric: str | None = None, force: bool = True) -> list[Path]:
    """Write the sweep's figures; returns their paths. A figure's name that holds something
    already is refused unless ``force``, and then replaced only if it is a figure (a PNG
    matplotlib wrote), never a link, a folder or another file."""
    if axis not in AXIS_LABELS:
        raise PlotError(f"--axis: must be x, y or z, got {axis!r}")
    csv_path = Path(csv_path)
    df = read_results(csv_path)
    if df.empty:
        raise PlotError(f"{csv_path}: no rows")
    out = Path(out_dir) if out_dir is not None else csv_path.parent
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise PlotError(f"--out: cannot create {str(out)!r} ({err.strerror})") from None
    metric = metric or f"rms_error_{axis}_m"
    targets = [out / f"{csv_path.stem}_{metric}.png"]
    if timeseries_dir is not None:
        targets.insert(0, out / f"{csv_path.stem}_error_{axis}.png")
    for target in targets:  # before anything is drawn
        try:
            if not force and kind(target) != "missing":
                raise OutputRefused(f"--out: {shown(target)} exists; use --force to replace it")
            refuse_to_replace(target, "--out", is_matplotlib_png, "aapf-plot (a figure)")
        except OutputRefused as err:
            raise PlotError(str(err)) from None
    paths = []
    if timeseries_dir is not None:
        ts = Path(timeseries_dir)
        if not ts.is_dir():
            raise PlotError(f"--timeseries: no such folder, got {str(ts)!r}")
        paths.append(errors_panels(df, ts, targets[0], axis))
    paths.append(metric_chart(df, metric, targets[-1]))
    return paths
