"""Files of a formation run: per follower its own folder, the formation's summary and top view.

    out/summary.json                the formation: separations, a ``followers`` list
    out/leader.csv                  the leader's true state at the controller updates
    out/formation_top.png           top view: the leader, every follower, its slot
    out/follower_<i>/timeseries.csv each follower as a plain run (+ summary.json, plots)
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from harness.metrics.formation import formation_summary  # noqa: F401  (re-exported for callers)
from harness.outputs.files import _clean, summary_for_file, timeseries_to_csv, write_run

FORMATION_KEYS = ("min_separation_m", "min_separation_at_s", "loss_of_separation", "loss_of_separation_at_s")


def write_formation(result, out_dir: Path, plots: bool = True) -> dict[str, Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    for i, r in enumerate(result.followers):
        sub = out_dir / f"follower_{i + 1}"
        paths.update({f"follower_{i + 1}.{k}": v for k, v in write_run(r, sub).items()})
        if plots:
            from harness.outputs.plots import errors_figure, track_figure

            paths[f"follower_{i + 1}.errors"] = errors_figure(r, sub / "errors.png")
            paths[f"follower_{i + 1}.track"] = track_figure(r, sub / "track.png")
    leader_csv = out_dir / "leader.csv"
    timeseries_to_csv(result.leader, leader_csv)
    paths["leader"] = leader_csv
    summary = {k: v for k, v in result.summary.items() if k != "wall_s" and "." not in k}
    p = out_dir / "summary.json"
    p.write_text(json.dumps(_clean(summary), indent=2) + "\n")
    paths["summary"] = p
    if plots:
        paths["top"] = top_view_figure(result, out_dir / "formation_top.png")
    return paths


def top_view_figure(result, path: Path, snapshots: int = 6) -> Path:
    """The whole formation from above: tracks, and at a few times each aircraft (filled)
    beside its slot point (hollow), joined by a thin line (the true tracking error)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lead = result.leader
    fig, ax = plt.subplots(figsize=(7, 7.5), constrained_layout=True)
    ax.plot(lead["east_m"], lead["north_m"], "k-", lw=1.4, label=f"leader ({result.scenario.leader.type})")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    n = len(lead)
    idx = sorted({min(n - 1, int(round(j * (n - 1) / max(snapshots - 1, 1)))) for j in range(snapshots)})
    ax.plot(lead["east_m"].to_numpy()[idx], lead["north_m"].to_numpy()[idx], "k^", ms=8)
    for i, (name, r) in enumerate(zip(result.names, result.followers, strict=True)):
        df = r.timeseries
        col = colors[i % len(colors)]
        ax.plot(df["uav_east_m"], df["uav_north_m"], lw=0.9, color=col, label=name)
        ue, un = df["uav_east_m"].to_numpy()[idx], df["uav_north_m"].to_numpy()[idx]
        se, sn = df["leader_east_m"].to_numpy()[idx], df["leader_north_m"].to_numpy()[idx]
        ax.plot(ue, un, "o", color=col, ms=5)
        ax.plot(se, sn, "o", mfc="none", mec=col, ms=9)
        for a, b, c, d in zip(ue, un, se, sn, strict=True):
            ax.plot([a, c], [b, d], color=col, lw=0.6)
    sep = result.separation
    title = f"{result.scenario.name}: formation, top view (slot: hollow)\nmin separation {sep.min_m:.1f} m"
    if math.isfinite(sep.at_s):
        title += f" at {sep.at_s:.1f} s ({' / '.join(sep.pair)})"
    if sep.loss:
        title += f"; LOSS under {sep.threshold_m:g} m at {sep.loss_at_s:.1f} s"
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


__all__ = ["FORMATION_KEYS", "formation_summary", "summary_for_file", "top_view_figure", "write_formation"]
