"""Figures from a run (matplotlib, Agg): the paper's Figures 9-11 layout, the track, the field."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from harness.metrics.names import AXES, axis_label
from harness.outputs.png import save_figure_png
from harness.sim.loop import RunResult

# Fixed margins (figure fractions) instead of constrained layout: the layout engine measured
# every tick label's text extent in two extra passes, half the cost of a figure
# (docs/performance.md). The labels are known, and the margins leave room for tick labels of
# up to seven characters (a diverged run's -12500), for the figure legend at the bottom and
# for the gust names above the first axes.
_ERRORS_GRID = {"left": 0.105, "right": 0.975, "bottom": 0.075, "top": 0.9, "hspace": 0.12}
_TRACK_GRID = {"width_ratios": [1.15, 1], "left": 0.075, "right": 0.985, "bottom": 0.17, "top": 0.9,
               "wspace": 0.22}
_FIELD_GRID = {"left": 0.135, "right": 0.82, "bottom": 0.16, "top": 0.88}
_FIELD_COLORBAR = (0.85, 0.16, 0.035, 0.72)  # left, bottom, width, height
_DPI = 110


def _figure(figsize: tuple[float, float]) -> Figure:
    """A figure on its own Agg canvas: no pyplot (its import, its figure manager, the backend
    switch), the same pixels."""
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


AXIS_NAMES = {"x": "along-track error", "y": "cross-track error", "z": "vertical error"}
AXIS_LABELS = {a: f"{AXIS_NAMES[a]} {axis_label(a)}" for a in AXES}
"""Each axis label: the quantity in words, its symbol (the paper's E_x, E_y, E_z) and its unit."""


def gust_events(scenario) -> list[tuple[float, str]]:
    """(time s, label) of every gust change: 'gust 1 starts', 'gust 1 reverses', merged when equal."""
    by_time: dict[float, list[str]] = {}
    for i, g in enumerate(scenario.gusts, start=1):
        by_time.setdefault(g.start_s, []).append(f"gust {i} starts")
        if g.reverse_s is not None:
            by_time.setdefault(g.reverse_s, []).append(f"gust {i} reverses")
    if len(scenario.gusts) == 1:
        by_time = {t: [x.replace("gust 1", "gust") for x in v] for t, v in by_time.items()}
    return [(t, ", ".join(v)) for t, v in sorted(by_time.items())]


def _mark_events(ax, events, divergence_s=None, label: bool = False) -> None:
    """Dashed line at each gust change; with ``label``, its name above the axes."""
    for t, text in events:
        ax.axvline(t, color="0.5", lw=0.8, ls="--")
        if label:
            ax.annotate(text, xy=(t, 1.0), xycoords=("data", "axes fraction"), xytext=(2, 2),
                        textcoords="offset points", fontsize=8, color="0.3", va="bottom", ha="left")
    if divergence_s is not None:
        ax.axvline(divergence_s, color="red", lw=1.0)
        if label:
            ax.annotate("diverged", xy=(divergence_s, 1.0), xycoords=("data", "axes fraction"), xytext=(2, 2),
                        textcoords="offset points", fontsize=8, color="red", va="bottom")


def errors_axes(result: RunResult):
    """The figure of :func:`errors_figure`, not yet saved (tests read its labels)."""
    col = result.column
    t = col("time_s")
    fig = _figure((8, 7))
    axes = fig.subplots(3, 1, sharex=True, gridspec_kw=_ERRORS_GRID)
    events = gust_events(result.scenario)
    div = result.divergence.time_s if result.divergence else None
    for i, (ax, a) in enumerate(zip(axes, "xyz", strict=True)):
        ax.plot(t, col(f"error_{a}_m"), lw=1.0)
        ax.axhline(0.0, color="0.7", lw=0.6)
        _mark_events(ax, events, div, label=(i == 0))
        ax.set_ylabel(AXIS_LABELS[a])
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time t [s]")
    title = f"{result.scenario.name}: tracking error (point relative to the UAV)"
    if result.divergence:
        title += f", diverged at {result.divergence.time_s:.1f} s"
    fig.suptitle(title)
    return fig


def errors_figure(result: RunResult, path: Path) -> Path:
    """E_x, E_y, E_z against time, stacked, gust changes dashed and named (paper, Figures 9-11)."""
    fig = errors_axes(result)
    save_figure_png(fig, path, _DPI)
    return path


def _start_end(ax, x, y) -> None:
    ax.plot(x[0], y[0], "o", color="tab:green", ms=7, label="start", zorder=5)
    ax.plot(x[-1], y[-1], "s", color="tab:purple", ms=7, label="end", zorder=5)


def track_axes(result: RunResult):
    """The figure of :func:`track_figure`, not yet saved (tests read its labels)."""
    col = result.column
    fig = _figure((11, 6.5))
    ax, rel = fig.subplots(1, 2, gridspec_kw=_TRACK_GRID)
    east, north = col("uav_east_m"), col("uav_north_m")
    ax.plot(col("leader_east_m"), col("leader_north_m"), "k--", lw=1.0, label="tracked point")
    ax.plot(east, north, lw=1.2, color="tab:blue", label="UAV")
    _start_end(ax, east, north)
    step = max(1, len(east) // 25)
    wn, we = col("wind_north_mps")[::step], col("wind_east_mps")[::step]
    peak = float(np.max(np.hypot(wn, we), initial=0.0))
    if peak > 1e-6:
        q = ax.quiver(east[::step], north[::step], we, wn, color="tab:red", width=0.004, alpha=0.7,
                      label="wind (where the air moves)")
        key = float(max(1, round(peak)))
        ax.quiverkey(q, 0.84, 1.02, key, f"wind {key:g} m/s", labelpos="W", coordinates="axes",
                     fontproperties={"size": 8})
    ax.set_xlabel("east position [m]")
    ax.set_ylabel("north position [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.set_title("top view")

    # The same flight seen from the point: metres of tracking error, invisible at the scale of
    # the path, fill this panel. Position of the UAV relative to the point = -e, point axes.
    cross, along = -col("error_y_m"), -col("error_x_m")
    rel.plot(cross, along, lw=0.9, color="tab:blue")
    rel.plot([0], [0], "k*", ms=12, label="tracked point (origin)")
    _start_end(rel, cross, along)
    rel.set_xlabel("UAV cross-track offset from the point, -E$_y$ [m] (right +)")
    rel.set_ylabel("UAV along-track offset from the point, -E$_x$ [m] (ahead +)")
    rel.set_aspect("equal", adjustable="datalim")
    rel.grid(True, alpha=0.3)
    rel.set_title("UAV relative to the point")
    handles, labels = ax.get_legend_handles_labels()
    extra = [(h, lab) for h, lab in zip(*rel.get_legend_handles_labels(), strict=True) if lab not in labels]
    handles += [h for h, _ in extra]
    labels += [lab for _, lab in extra]
    fig.legend(handles, labels, loc="lower center", ncols=min(len(labels), 6), fontsize=9)  # in the bottom margin
    fig.suptitle(f"{result.scenario.name}: track")
    return fig


def track_figure(result: RunResult, path: Path) -> Path:
    """Top view of the point and the UAV with the wind (arrows and their scale), start and end
    marked, beside the UAV's position relative to the point (where metre-level errors show)."""
    fig = track_axes(result)
    save_figure_png(fig, path, _DPI)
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
    fig = _figure((6, 6))
    ax = fig.subplots(gridspec_kw=_FIELD_GRID)
    from matplotlib.colors import LogNorm

    # Log colours: the acceleration branch grows with r^2 and would wash out the rest.
    q = ax.quiver(py, px, vy / np.maximum(speed, 1e-9), vx / np.maximum(speed, 1e-9), speed,
                  cmap="viridis", pivot="mid", norm=LogNorm(vmin=max(float(speed.min()), 1e-3),
                                                              vmax=max(float(speed.max()), 1e-2)))
    fig.colorbar(q, cax=fig.add_axes(_FIELD_COLORBAR), label="field speed [m/s]")
    ax.plot([0], [0], "r*", ms=12, label="tracked point")
    ax.set_xlabel("cross-track position of the UAV, y [m] (right +)")
    ax.set_ylabel("along-track position of the UAV, x [m] (ahead +)")
    ax.set_aspect("equal")
    fig.legend(loc="lower center", fontsize=9)  # in the bottom margin, clear of the arrows
    ax.set_title(title or f"AAPF velocity field ({controller_config.x_form}), V_L = {leader_speed_mps:g} m/s\n"
                          f"alpha={gains.alpha:g}  beta={gains.beta:g}  gamma={gains.gamma:g}")
    save_figure_png(fig, path, _DPI)
    return path


def warm_up() -> None:
    """Load what every figure loads on first use (the font, the mathtext parser of the axis
    labels' subscripts): the plotting process does it during the flight, so the first figure
    drawn after it does not (harness.outputs.background)."""
    fig = _figure((1, 1))
    fig.text(0.5, 0.5, AXIS_LABELS["x"])
    fig.canvas.draw()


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
