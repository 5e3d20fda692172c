"""Step responses of an aircraft's autopilot channels on the real JSBSim model.

Run: ``.venv/bin/python benchmarks/step_responses.py [--aircraft NAME]`` (``aapf-run --list aircraft``)
(about 30 s per aircraft). Prints the trim at 10/15/20 m/s, per case the settling time,
overshoot and the extreme roll/pitch/airspeed, and the roll-path figures (open-loop roll
time constant and bank rate, bank step and reversal through the autopilot, dutch-roll
frequency and damping fitted to a doublet), the figures quoted in docs/aircraft_results.md.
Each case starts trimmed in level flight at 300 m, heading north.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from harness.backends import properties as jp
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend

ROOT = Path(__file__).resolve().parent.parent


def _declaration(aircraft: str) -> dict:
    """The aircraft's aircraft.yaml (surfaces.rudder_pos null: no rudder, aileron doublet)."""
    path = ROOT / "aircraft" / aircraft / "aircraft.yaml"
    return yaml.safe_load(path.read_text()) if path.is_file() else {}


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
    prefix = ""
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
    elif channel in ("pitch", "pitch_rel"):
        if channel == "pitch_rel":
            target = math.degrees(rep.pitch_rad) + target
            prefix = f"pitch trim{target - math.degrees(rep.pitch_rad):+g} "
            channel = "pitch"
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
        case=(prefix + f"{channel} {v0_mps:g} m/s -> {target:.4g}") + (f" (roll limit {roll_limit_deg:g})" if roll_limit_deg != 30 else ""),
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
    # the steps docs/aircraft_results.md compares across aircraft
    ("heading", 15.0, 10.0, 30.0),
    ("heading", 15.0, 45.0, 30.0),
    ("heading", 15.0, -45.0, 30.0),
    ("pitch_rel", 15.0, 5.0, 30.0),
    ("pitch_rel", 15.0, -5.0, 30.0),
    ("airspeed", 15.0, 18.0, 30.0),
    ("airspeed", 15.0, 12.0, 30.0),
]


def _trim(b: JSBSimBackend, v_mps: float):
    rep = b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, v_mps), LIMITS)
    if not rep.ok:
        raise RuntimeError(f"trim failed at {v_mps} m/s: {rep.message}")
    return rep


def _fit_oscillation(t: list[float], x: list[float], fmin: float = 1.0, fmax: float = 20.0) -> tuple[float, float]:
    """Natural frequency (rad/s) and damping ratio of the least-damped oscillatory mode in
    ``x(t)``: a 4th-order linear-prediction (Prony) fit on the 30 Hz resampled signal."""
    dt = 1.0 / 30.0
    ts = np.arange(t[0], t[-1], dt)
    xs = np.interp(ts, t, x)
    n = 4
    rows = np.array([xs[k:k + n][::-1] for k in range(len(xs) - n)])
    coef, *_ = np.linalg.lstsq(rows, xs[n:], rcond=None)
    best = (math.nan, math.nan)
    for z in np.roots(np.concatenate([[1.0], -coef])):
        if abs(z.imag) < 1e-9 or z.imag < 0 or abs(z) < 1e-12:
            continue
        sp = np.log(z) / dt
        wn = abs(sp)
        zeta = -sp.real / wn
        if fmin <= wn <= fmax and (math.isnan(best[1]) or zeta < best[1]):
            best = (float(wn), float(zeta))
    return best


def roll_path(b: JSBSimBackend, v_mps: float = 15.0) -> dict[str, float]:
    """Roll-path figures at ``v_mps``: open-loop roll time constant and bank rate (half
    aileron step, autopilot off), the bank step 0 -> limit and the +-limit reversal through
    the autopilot (heading setpoint +-150 deg), and the dutch-roll frequency and damping
    fitted to a doublet (rudder if the aircraft has one, else aileron), autopilot off and on."""
    out: dict[str, float] = {}
    dt = b.dt_s
    # open loop: half-aileron step
    _trim(b, v_mps)
    b.set_property(jp.AP_ENGAGE, 0.0)
    a0 = b.get_property(jp.AILERON_CMD)
    b.set_property(jp.AILERON_CMD, a0 + 0.5)
    t, p = [], []
    for i in range(int(0.8 / dt)):
        b.step()
        t.append((i + 1) * dt)
        p.append(b.state().p_radps)
    p_ref = max(p)
    out["roll_tau_s"] = next(tt for tt, pp in zip(t, p) if pp >= 0.632 * p_ref)
    out["roll_rate_half_aileron_degps"] = math.degrees(p_ref)
    # bank step and reversal through the autopilot
    _trim(b, v_mps)
    lim = math.degrees(LIMITS.roll_limit_rad)
    b.set_setpoints(heading_rad=math.radians(150.0), pitch_rad=b.state().pitch_rad, airspeed_mps=v_mps)
    t, phi = [], []
    for i in range(int(4.0 / dt)):
        b.step()
        t.append((i + 1) * dt)
        phi.append(math.degrees(b.state().roll_rad))
    out["bank_step_t90_s"] = next(tt for tt, ph in zip(t, phi) if ph >= 0.9 * lim)
    out["bank_step_overshoot_deg"] = max(phi) - lim
    out["bank_step_max_rate_degps"] = max(np.diff(phi) / dt)
    s = b.state()
    b.set_setpoints(heading_rad=s.heading_rad - math.radians(150.0), pitch_rad=s.pitch_rad, airspeed_mps=v_mps)
    t, phi = [], []
    for i in range(int(4.0 / dt)):
        b.step()
        t.append((i + 1) * dt)
        phi.append(math.degrees(b.state().roll_rad))
    t_start = next(tt for tt, ph in zip(t, phi) if ph <= 0.9 * lim)
    t_end = next(tt for tt, ph in zip(t, phi) if ph <= -0.9 * lim)
    out["bank_reversal_time_s"] = t_end - t_start
    out["bank_reversal_overshoot_deg"] = -lim - min(phi)
    out["bank_reversal_max_rate_degps"] = -min(np.diff(phi) / dt)
    # dutch roll: doublet, autopilot off and on
    has_rudder = _declaration(b.aircraft).get("surfaces", {}).get("rudder_pos") is not None
    for engaged in (0.0, 1.0):
        _trim(b, v_mps)
        b.set_property(jp.AP_ENGAGE, engaged)
        cmd = jp.RUDDER_CMD if has_rudder else jp.AILERON_CMD
        c0 = b.get_property(cmd)
        t, beta = [], []
        for i in range(int(10.0 / dt)):
            tt = (i + 1) * dt
            b.set_property(cmd, c0 + (0.3 if tt <= 0.3 else -0.3 if tt <= 0.6 else 0.0))
            b.step()
            if tt > 0.6:
                t.append(tt)
                beta.append(b.state().beta_rad)
        wn, zeta = _fit_oscillation(t, beta)
        key = "ap_on" if engaged else "ap_off"
        out[f"dutch_roll_wn_radps_{key}"] = wn
        out[f"dutch_roll_zeta_{key}"] = zeta
        out["dutch_roll_doublet"] = 1.0 if has_rudder else 0.0
    return out


def print_roll_path(b: JSBSimBackend, markdown: bool = False) -> None:
    f = roll_path(b)
    rows = [
        ("open-loop roll time constant (63 % of the roll rate, half-aileron step)", f"{f['roll_tau_s']:.3f} s"),
        ("open-loop roll rate, half aileron", f"{f['roll_rate_half_aileron_degps']:.0f} deg/s"),
        ("bank step 0 -> 30 deg through the autopilot: time to 27 deg", f"{f['bank_step_t90_s']:.2f} s"),
        ("  overshoot beyond 30 deg / max bank rate", f"{f['bank_step_overshoot_deg']:.2f} deg / {f['bank_step_max_rate_degps']:.0f} deg/s"),
        ("bank reversal +30 -> -30 deg: time from +27 to -27 deg", f"{f['bank_reversal_time_s']:.2f} s"),
        ("  overshoot beyond -30 deg / max bank rate", f"{f['bank_reversal_overshoot_deg']:.2f} deg / {f['bank_reversal_max_rate_degps']:.0f} deg/s"),
        (f"dutch roll, autopilot off ({'rudder' if f['dutch_roll_doublet'] else 'aileron'} doublet, fitted): omega_n / zeta",
         f"{f['dutch_roll_wn_radps_ap_off']:.2f} rad/s / {f['dutch_roll_zeta_ap_off']:.3f}"),
        ("dutch roll, autopilot on: omega_n / zeta",
         f"{f['dutch_roll_wn_radps_ap_on']:.2f} rad/s / {f['dutch_roll_zeta_ap_on']:.3f}"),
    ]
    if markdown:
        print("| roll path at 15 m/s | value |")
        print("|---|---|")
        for k, v in rows:
            print(f"| {k.strip()} | {v} |")
    else:
        print("roll path at 15 m/s:")
        for k, v in rows:
            print(f"  {k:78s} {v}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--aircraft", default="zagi", help="aircraft folder under aircraft/ (default zagi)")
    ap.add_argument("--duration", type=float, default=40.0, help="seconds after the step")
    ap.add_argument("--markdown", action="store_true", help="print the tables as in docs/aircraft_results.md")
    args = ap.parse_args()
    if args.markdown:
        _markdown(args.duration, args.aircraft)
        return
    b = JSBSimBackend(aircraft=args.aircraft)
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
    print_roll_path(b)


def _markdown(duration_s: float, aircraft: str = "zagi") -> None:
    b = JSBSimBackend(aircraft=aircraft)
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
    print()
    print_roll_path(b, markdown=True)


if __name__ == "__main__":
    main()
