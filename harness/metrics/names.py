"""The one table of the figures of merit: every scalar of a run's summary, with its unit.

``summary.json`` keys, the sweep CSV's headers, the console table, ``expect`` validation and
plot labels read this table; :func:`harness.metrics.compute.figures` computes them (a test holds
the two to each other). Definitions: docs/metrics.md. Pure data: importing it costs nothing.

Plug-in figures (:mod:`harness.metrics.extra`, one module each) follow the table's; the
questions asked of both (a run's keys, whether a key is a figure, its unit, the console's keys)
are :mod:`harness.metrics.keys`'s, which discovers the plug-ins on first use.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

AXES = ("x", "y", "z")


@dataclass(frozen=True, slots=True)
class Figure:
    """A figure of merit. ``key`` may hold ``{a}`` (an axis) and ``{i}`` (a gust change, from 1)."""

    key: str
    unit: str
    label: str  # for a table or a plot axis, without the unit
    console: bool = False  # in aapf-run's table after a run, in the order of FIGURES
    console_axes: str = "xyz"  # the axes of an {a} figure that the table shows

    def keys(self, n_events: int, axes: str = "xyz") -> list[str]:
        names = tuple(axes) if "{a}" in self.key else ("",)
        events = range(1, n_events + 1) if "{i}" in self.key else (0,)
        return [self.key.format(a=a, i=i) for a in names for i in events]

    def matches(self, key: str) -> bool:
        """Whether ``key`` is one of this figure's keys, for any number of gust changes."""
        pattern = re.escape(self.key).replace(re.escape("{a}"), "[xyz]").replace(re.escape("{i}"), "[1-9][0-9]*")
        return re.fullmatch(pattern, key) is not None


FIGURES: tuple[Figure, ...] = (
    Figure("window_start_s", "s", "window start"),
    Figure("window_end_s", "s", "window end"),
    Figure("rms_error_{a}_m", "m", "RMS error E_{a}", console=True),
    Figure("rms_error_3d_m", "m", "RMS 3-D error", console=True),
    Figure("max_abs_error_{a}_m", "m", "max |E_{a}|", console=True),
    Figure("max_error_3d_m", "m", "max 3-D error", console=True),
    Figure("mean_error_{a}_m", "m", "mean E_{a}"),
    Figure("steady_error_{a}_m_before_e{i}", "m", "steady E_{a} before gust change {i}"),
    Figure("overshoot_{a}_m_e{i}", "m", "overshoot of E_{a} after gust change {i}"),
    Figure("settling_time_{a}_s_e{i}", "s", "settling time of E_{a} after gust change {i}"),
    Figure("steady_error_{a}_m_end", "m", "steady E_{a} at the end", console=True),
    # x and y only in the table: no vertical gust in most cases, kept short
    Figure("max_overshoot_{a}_m", "m", "largest overshoot of E_{a}", console=True, console_axes="xy"),
    Figure("max_settling_time_{a}_s", "s", "longest settling time of E_{a}", console=True, console_axes="xy"),
    Figure("rms_roll_deg", "deg", "RMS roll", console=True),
    Figure("rms_heading_setpoint_rate_dps", "deg/s", "RMS heading-setpoint rate"),
    Figure("rms_pitch_setpoint_rate_dps", "deg/s", "RMS pitch-setpoint rate"),
    Figure("rms_airspeed_setpoint_rate_mps2", "m/s^2", "RMS airspeed-setpoint rate"),
    Figure("rms_aileron_deg", "deg", "RMS aileron"),
    Figure("rms_elevator_deg", "deg", "RMS elevator"),
    Figure("mean_throttle", "0..1", "mean throttle", console=True),
    # The regime figures (harness/metrics/regime.py; "regime" itself is a word, not a figure).
    Figure("airspeed_setpoint_at_max_fraction", "0..1", "airspeed setpoint at its maximum", console=True),
    Figure("airspeed_setpoint_at_min_fraction", "0..1", "airspeed setpoint at its minimum", console=True),
    Figure("heading_offset_beyond_80deg_fraction", "0..1", "heading offset beyond 80 deg", console=True),
    Figure("vy_exceeds_vx_fraction", "0..1", "|V_y| above |V_x|", console=True),
    Figure("x_integral_end_m_s", "m s", "x integral at the end", console=True),
    Figure("along_track_speed_excess_mps", "m/s", "mean along-track speed minus the point's", console=True),
    Figure("capture_time_s", "s", "capture time (3-D error inside 5 m for good)", console=True),
    # The validity figures (harness/metrics/validity.py): absent where the model has no table
    # over the quantity (a point mass has none); "extrapolated" is their flag, not a figure.
    Figure("alpha_outside_tables_fraction", "0..1", "alpha outside the aero tables", console=True),
    Figure("beta_outside_tables_fraction", "0..1", "beta outside the aero tables", console=True),
    Figure("airspeed_outside_tables_fraction", "0..1", "airspeed outside the aero tables", console=True),
)


def axis_label(axis: str) -> str:
    """The label of a tracking-error axis on a plot: quantity and unit."""
    return f"E$_{axis}$ [m]"
