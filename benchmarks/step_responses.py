"""Step responses of the Zagi autopilot channels on the real JSBSim model.

Run: ``.venv/bin/python benchmarks/step_responses.py`` (about 10 s). Prints, per case,
the settling time, overshoot and the extreme roll/pitch/airspeed, the figures quoted
in docs/aircraft.md. Each case starts trimmed in level flight at 300 m, heading north.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend

LIMITS = Limits(math.radians(30.0), math.radians(15.0), 10.0, 20.0)


@dataclass(frozen=True)
class StepResult:
    case: str
    settle_s: float  # last time the error left the band (nan if never inside at the end)
    overshoot: float  # beyond the target, in the channel's unit
    final_error: float
    max_roll_deg: float
    alt_change_m: float  # max |alt - alt0|
    tail_pp: float  # peak-to-peak of the signal over the last 10 s (sustained oscillation)


def _wrap_deg(x: float) -> float:
    return (x + 180.0) % 360.0 - 180.0


def run_step(
    channel: str,
    v0_mps: float,
    target: float,
    *,
    roll_limit_deg: float = 30.0,
    duration_s: float = 40.0,
    band: float | None = None,
    backend: JSBSimBackend | None = None,
) -> tuple[StepResult, dict[str, list[float]]]:
    """Trim at ``v0_mps``, hold 2 s, then step ``channel`` ("heading" deg, "pitch" deg,
    "airspeed" m/s) to ``target``; return the figures and the time histories."""
    b = backend or JSBSimBackend()
    lim = Limits(math.radians(roll_limit_deg), LIMITS.pitch_limit_rad, LIMITS.airspeed_min_mps, LIMITS.airspeed_max_mps)
    rep = b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v0_mps), lim)
    if not rep.ok:
        raise RuntimeError(f"trim failed at {v0_mps} m/s: {rep.message}")
    hdg, pitch, spd = 0.0, rep.pitch_rad, rep.airspeed_mps
    b.step_many(int(2.0 / b.dt_s))
    s0 = b.state()
    if channel == "heading":
        hdg = math.radians(target)
        band = 3.0 if band is None else band
    elif channel == "pitch":
        pitch = math.radians(target)
        band = 1.0 if band is None else band
    elif channel == "airspeed":
        spd = target
        band = 0.5 if band is None else band
    else:
        raise ValueError(f"unknown channel {channel!r}")
    b.set_setpoints(heading_rad=hdg, pitch_rad=pitch, airspeed_mps=spd)
    hist: dict[str, list[float]] = {k: [] for k in ("t", "heading_deg", "roll_deg", "pitch_deg", "airspeed_mps", "alt_m")}
    n = int(duration_s / b.dt_s)
    for i in range(n):
        b.step()
        s = b.state()
        hist["t"].append((i + 1) * b.dt_s)
        hist["heading_deg"].append(math.degrees(s.heading_rad))
        hist["roll_deg"].append(math.degrees(s.roll_rad))
        hist["pitch_deg"].append(math.degrees(s.pitch_rad))
        hist["airspeed_mps"].append(s.airspeed_mps)
        hist["alt_m"].append(s.alt_m)
    if channel == "heading":
        eff = min(target, math.degrees(LIMITS.pitch_limit_rad) * 1e9)  # heading has no limit
        err = [_wrap_deg(h - eff) for h in hist["heading_deg"]]
        start_sign = math.copysign(1.0, _wrap_deg(eff - math.degrees(s0.heading_rad)))
        sig = hist["heading_deg"]
    elif channel == "pitch":
        eff = max(-15.0, min(15.0, target))
        err = [p - eff for p in hist["pitch_deg"]]
        start_sign = math.copysign(1.0, eff - math.degrees(s0.pitch_rad))
        sig = hist["pitch_deg"]
    else:
        eff = max(LIMITS.airspeed_min_mps, min(LIMITS.airspeed_max_mps, target))
        err = [v - eff for v in hist["airspeed_mps"]]
        start_sign = math.copysign(1.0, eff - s0.airspeed_mps)
        sig = hist["airspeed_mps"]
    last_out = -1
    for i, e in enumerate(err):
        if abs(e) > band:
            last_out = i
    settle = hist["t"][last_out] if last_out >= 0 else 0.0
    if last_out == n - 1:
        settle = math.nan
    overshoot = max(0.0, max(e * start_sign for e in err))
    tail = sig[-int(10.0 / b.dt_s):]
    if channel == "heading":
        tail = [_wrap_deg(x - tail[0]) for x in tail]
    res = StepResult(
        case=f"{channel} {v0_mps:g} m/s -> {target:g}" + (f" (roll limit {roll_limit_deg:g})" if roll_limit_deg != 30 else ""),
        settle_s=settle,
        overshoot=overshoot,
        final_error=err[-1],
        max_roll_deg=max(abs(r) for r in hist["roll_deg"]),
        alt_change_m=max(abs(a - s0.alt_m) for a in hist["alt_m"]),
        tail_pp=max(tail) - min(tail),
    )
    return res, hist


CASES = [
    ("heading", 15.0, 90.0, 30.0),
    ("heading", 15.0, -90.0, 30.0),
    ("heading", 15.0, 90.0, 20.0),
    ("heading", 10.0, 90.0, 30.0),
    ("heading", 20.0, 90.0, 30.0),
    ("heading", 15.0, 135.0, 30.0),
    ("heading", 15.0, -135.0, 30.0),
    ("pitch", 15.0, 15.0, 30.0),
    ("pitch", 15.0, -15.0, 30.0),
    ("pitch", 20.0, 10.0, 30.0),
    ("pitch", 10.0, 5.0, 30.0),
    ("pitch", 15.0, 25.0, 30.0),
    ("airspeed", 15.0, 20.0, 30.0),
    ("airspeed", 15.0, 10.0, 30.0),
    ("airspeed", 10.0, 20.0, 30.0),
    ("airspeed", 20.0, 10.0, 30.0),
    ("airspeed", 15.0, 25.0, 30.0),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=40.0, help="seconds after the step")
    ap.add_argument("--markdown", action="store_true", help="print the tables as in docs/aircraft.md")
    args = ap.parse_args()
    if args.markdown:
        _markdown(args.duration)
        return
    b = JSBSimBackend()
    print(f"JSBSim {b.jsbsim_version}, aircraft {b.aircraft}, {b.sim_rate_hz:g} Hz")
    print("trim (level, 300 m):  V m/s  alpha deg  throttle  elevator norm  elevator deg  prop rpm  thrust N")
    for v in (10.0, 15.0, 20.0):
        rep = b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v), LIMITS)
        de = b.get_property(jp.ELEVATOR_POS)
        print(
            f"  {'ok ' if rep.ok else 'FAIL'}              {v:5.1f}  {math.degrees(rep.alpha_rad):9.3f}  {rep.throttle:8.4f}"
            f"  {rep.elevator_norm:13.4f}  {math.degrees(de):12.2f}  {b.get_property(jp.PROPELLER_RPM):8.0f}"
            f"  {b.get_property(jp.THRUST) * 4.4482216:8.3f}"
        )
    print(f"{'case':42s} {'settle_s':>8s} {'oversh':>7s} {'final':>7s} {'max|roll|':>9s} {'|dalt|m':>8s} {'tail_pp':>7s}")
    for ch, v0, tgt, rl in CASES:
        r, _ = run_step(ch, v0, tgt, roll_limit_deg=rl, duration_s=args.duration, backend=b)
        print(f"{r.case:42s} {r.settle_s:8.2f} {r.overshoot:7.2f} {r.final_error:7.2f} {r.max_roll_deg:9.2f} {r.alt_change_m:8.2f} {r.tail_pp:7.3f}")


def _markdown(duration_s: float) -> None:
    b = JSBSimBackend()
    print("| airspeed | alpha = pitch | throttle | elevator (norm / deg) | propeller | thrust |")
    print("|---|---|---|---|---|---|")
    for v in (10.0, 15.0, 20.0):
        rep = b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v), LIMITS)
        de = math.degrees(b.get_property(jp.ELEVATOR_POS))
        print(
            f"| {v:g} m/s | {math.degrees(rep.alpha_rad):.2f} deg | {rep.throttle:.3f} | "
            f"{rep.elevator_norm:.3f} / {de:.1f} | {b.get_property(jp.PROPELLER_RPM):.0f} rpm | "
            f"{b.get_property(jp.THRUST) * 4.4482216:.2f} N |"
        )
    print()
    print("| case | settle s | overshoot | final error | max abs roll deg | abs dalt m | tail_pp |")
    print("|---|---|---|---|---|---|---|")
    for ch, v0, tgt, rl in CASES:
        r, _ = run_step(ch, v0, tgt, roll_limit_deg=rl, duration_s=duration_s, backend=b)
        settle = "never" if math.isnan(r.settle_s) else f"{r.settle_s:.2f}"
        print(
            f"| {r.case} | {settle} | {r.overshoot:.2f} | {r.final_error:.2f} | {r.max_roll_deg:.2f} | "
            f"{r.alt_change_m:.2f} | {r.tail_pp:.3f} |"
        )


if __name__ == "__main__":
    main()
