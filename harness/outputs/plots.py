"""Figures from a run (matplotlib, Agg): the paper's Figures 9-11 layout, the track, the field."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.metrics.names import AXES, axis_label  # noqa: E402
from harness.sim.loop import RunResult  # noqa: E402

AXIS_LABELS = {a: axis_label(a) for a in AXES}


def _mark_events(ax, events_s, divergence_s=None) -> None:
    for t in events_s:
        ax.axvline(t, color="0.5", lw=0.8, ls="--")
    if divergence_s is not None:
        ax.axvline(divergence_s, color="red", lw=1.0)


def errors_figure(result: RunResult, path: Path) -> Path:
    """E_x, E_y, E_z against time, stacked, gust changes dashed (paper, Figures 9-11)."""
    df = result.timeseries
    t = df["time_s"].to_numpy()
    fig, axes = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True, constrained_layout=True)
    events = result.scenario.gust_event_times_s()
    div = result.divergence.time_s if result.divergence else None
    for ax, a in zip(axes, "xyz", strict=False):
        ax.plot(t, df[f"error_{a}_m"].to_numpy(), lw=1.0)
        ax.axhline(0.0, color="0.7", lw=0.6)
        _mark_events(ax, events, div)
        ax.set_ylabel(AXIS_LABELS[a])
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    title = f"{result.scenario.name}: tracking error"
    if result.divergence:
        title += f" (diverged at {result.divergence.time_s:.1f} s)"
    axes[0].set_title(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def track_figure(result: RunResult, path: Path) -> Path:
    """Top view of the point and the UAV, with arrows of the wind actually applied."""
    df = result.timeseries
    fig, ax = plt.subplots(figsize=(6, 7), constrained_layout=True)
    ax.plot(df["leader_east_m"], df["leader_north_m"], "k--", lw=1.0, label="tracked point")
    ax.plot(df["uav_east_m"], df["uav_north_m"], lw=1.2, label="UAV")
    step = max(1, len(df) // 25)
    sub = df.iloc[::step]
    wind = np.hypot(sub["wind_north_mps"].to_numpy(), sub["wind_east_mps"].to_numpy())
    if float(np.max(wind, initial=0.0)) > 1e-6:
        ax.quiver(sub["uav_east_m"], sub["uav_north_m"], sub["wind_east_mps"], sub["wind_north_mps"],
                  color="tab:red", width=0.004, alpha=0.7, label="wind")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(f"{result.scenario.name}: track (top view)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def field_figure(controller_config, leader_speed_mps: float, path: Path, extent_m: float = 10.0,
                 title: str | None = None) -> Path:
    """The AAPF velocity field in the x-y plane of the point (paper, Figures 1-2).

    Drawn at the UAV's position relative to the point (``-e``), arrows showing where the
    field sends the UAV, colour its speed.
    """
    from aapf_pid import Gains, velocity_field

    gains = Gains(**controller_config.gains_dict())
    n = 25
    r = np.linspace(-extent_m, extent_m, n)
    px, py = np.meshgrid(r, r)  # UAV position relative to the point, point axes
    vx, vy, _ = velocity_field(-px, -py, np.zeros_like(px), gains, leader_speed_mps,
                               x_form=controller_config.x_form)
    speed = np.hypot(vx, vy)
    fig, ax = plt.subplots(figsize=(6, 5.5), constrained_layout=True)
    from matplotlib.colors import LogNorm

    # Log colours: the acceleration branch grows with r^2 and would wash out the rest.
    q = ax.quiver(py, px, vy / np.maximum(speed, 1e-9), vx / np.maximum(speed, 1e-9), speed,
                  cmap="viridis", pivot="mid", norm=LogNorm(vmin=max(float(speed.min()), 1e-3),
                                                              vmax=max(float(speed.max()), 1e-2)))
    fig.colorbar(q, ax=ax, label="field speed [m/s]")
    ax.plot([0], [0], "r*", ms=12, label="tracked point")
    ax.set_xlabel("cross-track position of the UAV, y [m] (right +)")
    ax.set_ylabel("along-track position of the UAV, x [m] (ahead +)")
    ax.set_aspect("equal")
    ax.legend(loc="upper right")
    ax.set_title(title or f"AAPF velocity field ({controller_config.x_form}), V_L = {leader_speed_mps:g} m/s\n"
                          f"alpha={gains.alpha:g}  beta={gains.beta:g}  gamma={gains.gamma:g}")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(result: RunResult, out_dir: Path) -> dict[str, Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {
        "errors": errors_figure(result, out_dir / "errors.png"),
        "track": track_figure(result, out_dir / "track.png"),
    }
    if result.scenario.controller.type == "aapf_pid":
        paths["field"] = field_figure(result.scenario.controller, result.scenario.leader.speed.final_mps,
                                      out_dir / "field.png")
    return paths
