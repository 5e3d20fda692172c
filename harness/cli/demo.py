"""A short demo flight of the Zagi on JSBSim: ``python -m harness.cli.demo --out DIR``.

60 s, trimmed at 15 m/s and 300 m heading north, then: a 90 deg heading step at
t = 5 s, an airspeed step to 18 m/s at t = 25 s, a pitch step of +5 deg at t = 40 s
(back to the trim pitch at t = 50 s). Writes ``DIR/demo.csv`` and ``DIR/demo.png``
and prints a one-line summary.
"""

from __future__ import annotations

import csv
import math
import sys
from dataclasses import asdict, fields
from pathlib import Path

from harness.backends.base import AircraftState, InitialConditions, Limits

DURATION_S = 60.0
OUTER_RATE_HZ = 40.0
IC = InitialConditions(lat_deg=52.0, lon_deg=21.0, alt_m=300.0, heading_rad=0.0, airspeed_mps=15.0)
LIMITS = Limits(roll_limit_rad=math.radians(30.0), pitch_limit_rad=math.radians(15.0),
                airspeed_min_mps=10.0, airspeed_max_mps=20.0)


def schedule(t_s: float, trim_pitch_rad: float) -> tuple[float, float, float]:
    """Setpoints (heading rad, pitch rad, airspeed m/s) at time ``t_s``."""
    heading = math.radians(90.0) if t_s >= 5.0 else 0.0
    airspeed = 18.0 if t_s >= 25.0 else IC.airspeed_mps
    pitch = trim_pitch_rad + (math.radians(5.0) if 40.0 <= t_s < 50.0 else 0.0)
    return heading, pitch, airspeed


def fly(duration_s: float = DURATION_S, *, outer_rate_hz: float = OUTER_RATE_HZ):
    """Fly the demo; returns (trim report, list of (setpoints, state) rows)."""
    from harness.backends.jsbsim import JSBSimBackend

    backend = JSBSimBackend()
    trim = backend.initialize(IC, LIMITS)
    steps_per_tick = max(1, round(1.0 / (outer_rate_hz * backend.dt_s)))
    rows: list[tuple[tuple[float, float, float], AircraftState]] = []
    n_ticks = int(round(duration_s * outer_rate_hz))
    for k in range(n_ticks):
        sp = schedule(k / outer_rate_hz, trim.pitch_rad)
        backend.set_setpoints(heading_rad=sp[0], pitch_rad=sp[1], airspeed_mps=sp[2])
        backend.step_many(steps_per_tick)
        rows.append((sp, backend.state()))
    return trim, rows, backend


def write_csv(path: Path, rows) -> None:
    names = [f.name for f in fields(AircraftState)]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["heading_sp_rad", "pitch_sp_rad", "airspeed_sp_mps", *names])
        for sp, s in rows:
            d = asdict(s)
            w.writerow([f"{v:.6g}" for v in (*sp, *(d[n] for n in names))])


def write_png(path: Path, rows) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = [s.time_s for _, s in rows]
    fig, ax = plt.subplots(5, 1, figsize=(8, 11), sharex=True)
    ax[0].plot(t, [math.degrees(math.remainder(sp[0], math.tau)) for sp, _ in rows], "k--", label="setpoint")
    ax[0].plot(t, [math.degrees(math.remainder(s.heading_rad, math.tau)) for _, s in rows], label="heading")
    ax[0].set_ylabel("heading [deg]")
    ax[1].plot(t, [math.degrees(s.roll_rad) for _, s in rows], label="roll")
    ax[1].axhline(math.degrees(LIMITS.roll_limit_rad), color="r", lw=0.8, ls=":")
    ax[1].axhline(-math.degrees(LIMITS.roll_limit_rad), color="r", lw=0.8, ls=":")
    ax[1].set_ylabel("roll [deg]")
    ax[2].plot(t, [math.degrees(sp[1]) for sp, _ in rows], "k--", label="setpoint")
    ax[2].plot(t, [math.degrees(s.pitch_rad) for _, s in rows], label="pitch")
    ax[2].set_ylabel("pitch [deg]")
    ax[3].plot(t, [sp[2] for sp, _ in rows], "k--", label="setpoint")
    ax[3].plot(t, [s.airspeed_mps for _, s in rows], label="airspeed")
    ax[3].set_ylabel("airspeed [m/s]")
    ax[4].plot(t, [s.alt_m for _, s in rows], label="altitude")
    ax[4].set_ylabel("altitude [m]")
    ax[4].set_xlabel("time [s]")
    for a in ax:
        a.grid(True, lw=0.3)
        a.legend(loc="best", fontsize=8)
    fig.suptitle("Zagi on JSBSim: heading, airspeed and pitch steps")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    from harness.cli.common import OneLineParser

    ap = OneLineParser(prog="python -m harness.cli.demo", description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="output directory")
    ap.add_argument("--duration", type=float, default=DURATION_S, help="seconds (default 60)")
    args = ap.parse_args(argv)
    if not (math.isfinite(args.duration) and args.duration * OUTER_RATE_HZ >= 1.0):  # at least one tick
        ap.error(f"--duration: must be at least {1.0 / OUTER_RATE_HZ:g} s (one tick at {OUTER_RATE_HZ:g} Hz), "
                 f"got {args.duration:g}")
    args.out.mkdir(parents=True, exist_ok=True)
    trim, rows, backend = fly(args.duration)
    write_csv(args.out / "demo.csv", rows)
    write_png(args.out / "demo.png", rows)
    last = rows[-1][1]
    max_roll = max(abs(math.degrees(s.roll_rad)) for _, s in rows)
    alt0 = IC.alt_m
    print(
        f"demo: aircraft {backend.aircraft}, JSBSim {backend.jsbsim_version}, trim {'ok' if trim.ok else 'FAILED'} "
        f"(alpha {math.degrees(trim.alpha_rad):.2f} deg, throttle {trim.throttle:.3f}); {args.duration:g} s: "
        f"final heading {math.degrees(last.heading_rad):.1f} deg, airspeed {last.airspeed_mps:.2f} m/s, "
        f"altitude {last.alt_m - alt0:+.1f} m, max |roll| {max_roll:.1f} deg "
        f"-> {args.out / 'demo.csv'}, {args.out / 'demo.png'}"
    )
    return 0 if trim.ok else 1


if __name__ == "__main__":
    sys.exit(main())
