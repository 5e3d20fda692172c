"""The generic autopilot against the shipped aircraft's own, step by step, on the real JSBSim model.

Run: ``.venv/bin/python benchmarks/generic_autopilot.py [--aircraft zagi ultrastick25e] [--duration 40]
[--show-tune]``. Each aircraft is flown through the cases of benchmarks/step_responses.py (trimmed
level at 300 m heading north, step after 2 s) four times: with its own autopilot, and as temporary
copies whose model includes ``aircraft/common/generic_autopilot.xml`` instead, with the settings
below (the own autopilot's gains: the structure matches), with the airframe facts alone (the
generic file's default gains), and with the gains ``aapf-aircraft tune`` designs for the copy.
Prints one markdown table per aircraft (settle, overshoot, tail oscillation and final error, as
step_responses.py measures them) and the sentences docs/aircraft_results.md quotes, produced from the
numbers by :func:`verdict` and :func:`largest_difference`, and the cost of a JSBSim step of the
generic copy relative to the own model (:func:`step_cost_ratio`, CPU time measured in this run).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import math
import os
import platform
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from step_responses import CASES, StepResult, run_step

from harness.airframes.generic_autopilot import copy_with_generic_autopilot
from harness.backends.base import InitialConditions, Limits
from harness.backends.jsbsim import JSBSimBackend
from harness.cli import aircraft as aircraft_cli

# The Zagi's own gains (aircraft/zagi/Systems/zagi_autopilot.xml), all of its structure: the same
# loops, the sideslip-to-bank term, the constant aileron feed-forward of Clb beta + Clr r and the
# lift feed-forward. The one difference: the generic file's reference qbar in Pa (137.8 = 2.878 psf).
ZAGI_SETTINGS: dict[str, float] = {
    "aapf/aileron-full-rad": 0.5236, "aapf/elevator-full-rad": 0.7854,
    "aapf/heading-tau-s": 1.2, "aapf/roll-cmd-rate-limit-radps": 0.8, "aapf/sideslip-to-roll-gain": 1.0,
    "aapf/roll-kp": 1.0, "aapf/roll-kd-s": 0.12, "aapf/roll-ki": 0.3, "aapf/roll-guard-gain": 3.0,
    "aapf/aileron-ff-beta-gain": 0.16968, "aapf/aileron-ff-r-gain": -0.18228,
    "aapf/pitch-kp": 2.0, "aapf/pitch-kd-s": 0.35, "aapf/pitch-ki": 1.0,
    "aapf/elevator-ff-dcl-gain": -0.57624, "aapf/elevator-ff-q-gain": -3.30701, "aapf/turn-dcl-max": 1.5,
    "aapf/airspeed-kp": 0.39, "aapf/airspeed-ki": 0.22,
}

# The Ultra Stick's own gains (aircraft/ultrastick25e/Systems/ultrastick25e_autopilot.xml). Its
# crossfeeds are tables over airspeed; the generic file has c + c_lift qbar-ratio instead, fitted by
# least squares to the tables' 10-20 m/s rows at 300 m (s = qbar-ratio = 137.8 Pa / qbar, residuals
# under 0.04): aileron on beta -0.0096 + 0.2611 s, on r b/2V 0.0384 - 0.5427 s; rudder on p b/2V
# 0.145 - 0.8938 s, on r_turn b/2V -1.0625 - 0.2323 s. The yaw-acceleration crossfeed
# 0.30528 / (qbar Cn_dr) with Cn_dr = -0.05283 (15 m/s) is -0.0419 s^2 x qbar-ratio.
ULTRASTICK_SETTINGS: dict[str, float] = {
    "aapf/has-rudder": 1.0,
    "aapf/heading-tau-s": 0.8, "aapf/roll-cmd-rate-limit-radps": 2.0,
    "aapf/roll-kp": 1.0, "aapf/roll-kd-s": 0.05, "aapf/roll-ki": 0.5, "aapf/roll-guard-gain": 1.5,
    "aapf/aileron-ff-beta-gain": -0.0096, "aapf/aileron-ff-beta-lift-gain": 0.2611,
    "aapf/aileron-ff-r-gain": 0.0384, "aapf/aileron-ff-r-lift-gain": -0.5427,
    "aapf/pitch-kp": 2.0, "aapf/pitch-kd-s": 0.13, "aapf/pitch-ki": 2.5,
    "aapf/elevator-ff-dcl-gain": -0.41924, "aapf/elevator-ff-q-gain": -7.19659, "aapf/turn-dcl-max": 1.0,
    "aapf/airspeed-kp": 0.5, "aapf/airspeed-ki": 0.4,
    "aapf/yaw-damper-gain-s": 0.3, "aapf/yaw-damper-washout-s": 1.0,
    "aapf/sideslip-to-rudder-gain": 0.5, "aapf/sideslip-to-rudder-ki": 0.5,
    "aapf/rudder-ff-p-gain": 0.145, "aapf/rudder-ff-p-lift-gain": -0.8938,
    "aapf/rudder-ff-r-gain": -1.0625, "aapf/rudder-ff-r-lift-gain": -0.2323,
    "aapf/rudder-ff-accel-s2": -0.0419,
}

SETTINGS = {"zagi": ZAGI_SETTINGS, "ultrastick25e": ULTRASTICK_SETTINGS}
# The airframe facts alone (surface deflections, the rudder switch), every gain at the generic
# file's default: what a newly adopted aircraft flies before its gains are tuned.
FACTS = {"zagi": {k: ZAGI_SETTINGS[k] for k in ("aapf/aileron-full-rad", "aapf/elevator-full-rad")},
         "ultrastick25e": {"aapf/has-rudder": 1.0}}

# a case is a tie unless the settling times differ by more than this (s) or, when both settle
# alike, the overshoots by more than OVERSHOOT_TIE (the channel's unit)
SETTLE_TIE_S = 0.1
OVERSHOOT_TIE = 0.1
LIST_AT_MOST = 8  # the verdict names the cases of a group this small


@dataclass(frozen=True)
class Row:
    """One case flown by the aircraft's own autopilot, by the generic one with the own gains, by
    the generic one with its default gains, and by the generic one with the gains
    ``aapf-aircraft tune`` designed for it (None: tune refused the aircraft)."""

    case: str
    own: StepResult
    generic: StepResult
    defaults: StepResult
    tuned: StepResult | None


def generic_backend(aircraft: str, tmp: Path, settings: Mapping[str, float] | None = None) -> JSBSimBackend:
    """A backend on a copy of ``aircraft`` in ``tmp`` flying the generic autopilot (``settings``
    default: :data:`SETTINGS` of the aircraft)."""
    copy_with_generic_autopilot(aircraft, tmp, SETTINGS[aircraft] if settings is None else settings)
    return JSBSimBackend(aircraft=aircraft, root_dir=tmp)


def tuned_backend(aircraft: str, tmp: Path) -> tuple[JSBSimBackend | None, str]:
    """A copy of ``aircraft`` in ``tmp`` flying the generic autopilot with the airframe facts
    (:data:`FACTS`), then ``aapf-aircraft tune`` on it: the backend (None if tune refused) and
    what tune printed (its margins table, or why it refused)."""
    copy_with_generic_autopilot(aircraft, tmp, FACTS[aircraft])
    out, err = io.StringIO(), io.StringIO()
    before = os.environ.get("AAPF_ROOT")
    os.environ["AAPF_ROOT"] = str(tmp)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = aircraft_cli.main(["tune", aircraft])
    finally:
        if before is None:
            del os.environ["AAPF_ROOT"]
        else:
            os.environ["AAPF_ROOT"] = before
    if status != 0:
        return None, "; ".join(ln.strip() for ln in err.getvalue().splitlines() if ln.strip())
    return JSBSimBackend(aircraft=aircraft, root_dir=tmp), out.getvalue().strip()


def compare(aircraft: str, duration_s: float, cases: Sequence[tuple[str, float, float, float]] = CASES
            ) -> tuple[list[Row], str]:
    """Every case flown four ways (:class:`Row`), and what tune printed."""
    with tempfile.TemporaryDirectory() as tmp:
        tuned, said = tuned_backend(aircraft, Path(tmp) / "tuned")
        backends = (JSBSimBackend(aircraft=aircraft), generic_backend(aircraft, Path(tmp) / "own"),
                    generic_backend(aircraft, Path(tmp) / "defaults", FACTS[aircraft]))
        out = []
        for ch, v0, tgt, rl in cases:
            res = [run_step(ch, v0, tgt, roll_limit_deg=rl, duration_s=duration_s, backend=b)[0] for b in backends]
            t = run_step(ch, v0, tgt, roll_limit_deg=rl, duration_s=duration_s, backend=tuned)[0] if tuned else None
            out.append(Row(res[0].case, res[0], res[1], res[2], t))
    return out, said


def step_cost_ratio(aircraft: str, steps: int = 4000, repeats: int = 7) -> float:
    """Time per JSBSim step of the generic copy over the own model's (level flight at 15 m/s,
    best of ``repeats`` runs of ``steps`` steps each, both measured in this run)."""
    limits = Limits(math.radians(30.0), math.radians(15.0), 10.0, 20.0)
    with tempfile.TemporaryDirectory() as tmp:
        backends = {"own": JSBSimBackend(aircraft=aircraft), "generic": generic_backend(aircraft, Path(tmp))}
        best = dict.fromkeys(backends, math.inf)
        for _ in range(repeats):
            for key, b in backends.items():
                b.initialize(InitialConditions(52.0, 21.0, 300.0, 0.0, 15.0), limits)
                t0 = time.process_time()
                b.step_many(steps)
                best[key] = min(best[key], time.process_time() - t0)
    return best["generic"] / best["own"]


def better(own: StepResult, other: StepResult) -> str:
    """"own", "generic", "tie" or "mixed" for one step: settling time first (never settling is
    the worst), then overshoot; one that settles sooner but overshoots more (beyond the ties
    :data:`SETTLE_TIE_S`, :data:`OVERSHOOT_TIE`) is "mixed"."""
    def settle(r: StepResult) -> float:
        return math.inf if math.isnan(r.settle_s) else r.settle_s

    a, b = settle(own), settle(other)
    by_settle = 0 if (a == b or abs(a - b) <= SETTLE_TIE_S) else (1 if b < a else -1)
    d = own.overshoot - other.overshoot
    by_overshoot = 0 if abs(d) <= OVERSHOOT_TIE else (1 if d > 0 else -1)
    if by_settle * by_overshoot < 0:
        return "mixed"
    return {1: "generic", -1: "own", 0: "tie"}[by_settle or by_overshoot]


def verdict(aircraft: str, which: str, pairs: Sequence[tuple[str, StepResult, StepResult]]) -> str:
    """The finding docs/aircraft_results.md quotes, from the numbers: in how many of the (case, own,
    generic) steps each autopilot is better (:func:`better`)."""
    wins: dict[str, list[str]] = {"own": [], "generic": [], "tie": [], "mixed": []}
    for case, own, other in pairs:
        wins[better(own, other)].append(case)
    parts = [f"{aircraft}, the generic autopilot with {which}: of {len(pairs)} steps it does as well as "
             f"the own autopilot in {len(wins['tie'])}"]
    for who, label in (("generic", "better in"), ("own", "worse in"),
                       ("mixed", "faster but overshooting more, or the reverse, in")):
        if wins[who]:
            named = f" ({'; '.join(wins[who])})" if len(wins[who]) <= LIST_AT_MOST else ""
            parts.append(f"{label} {len(wins[who])}{named}")
    return ", ".join(parts) + "."


def largest_difference(pairs: Sequence[tuple[str, StepResult, StepResult]]) -> tuple[float, str, str]:
    """The largest absolute difference between the two autopilots over every figure of every
    (case, own, generic) step: (difference, figure, case); a step one settles and the other
    never does counts as infinite."""
    worst = (0.0, "none", "none")
    for case, own, other in pairs:
        for figure in ("settle_s", "overshoot", "tail_pp", "final_error"):
            a, b = getattr(own, figure), getattr(other, figure)
            d = 0.0 if (math.isnan(a) and math.isnan(b)) else math.inf if (math.isnan(a) or math.isnan(b)) else abs(a - b)
            if d > worst[0]:
                worst = (d, figure, case)
    return worst


def _fmt(x: float) -> str:
    return "never" if math.isnan(x) else f"{x:.2f}"


def table(rows: Sequence[Row]) -> str:
    def cells(r: Row, fmt) -> str:
        return " / ".join(fmt(x) if x is not None else "-" for x in (r.own, r.generic, r.defaults, r.tuned))

    lines = ["| case | settle s | overshoot | tail_pp | final error |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r.case} | {cells(r, lambda x: _fmt(x.settle_s))} | {cells(r, lambda x: f'{x.overshoot:.2f}')} "
                     f"| {cells(r, lambda x: f'{x.tail_pp:.3f}')} | {cells(r, lambda x: f'{x.final_error:.2f}')} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--aircraft", nargs="+", default=["zagi", "ultrastick25e"], choices=sorted(SETTINGS))
    ap.add_argument("--duration", type=float, default=40.0, help="seconds after the step")
    ap.add_argument("--show-tune", action="store_true", help="print what aapf-aircraft tune printed for each copy")
    args = ap.parse_args()
    print(f"JSBSim {JSBSimBackend.jsbsim_version}, 120 Hz; settle = last time outside the band (3 deg, 1 deg, "
          f"0.5 m/s); tail_pp = peak-to-peak over the last 10 s of {args.duration:g} s")
    print("each cell: own autopilot / generic with the own gains / generic with its default gains / "
          "generic tuned by aapf-aircraft tune")
    for aircraft in args.aircraft:
        rows, said = compare(aircraft, args.duration)
        print(f"\n### {aircraft}\n")
        print(table(rows))
        print()
        same = [(r.case, r.own, r.generic) for r in rows]
        print(verdict(aircraft, "the own gains", same))
        d, figure, case = largest_difference(same)
        print(f"{aircraft}: the largest difference between the own autopilot and the generic one with the own "
              f"gains is {d:.3f} ({figure}, {case}).")
        print(verdict(aircraft, "its default gains", [(r.case, r.own, r.defaults) for r in rows]))
        if all(r.tuned is not None for r in rows):
            print(verdict(aircraft, "the gains of aapf-aircraft tune",
                          [(r.case, r.own, r.tuned) for r in rows if r.tuned is not None]))
        else:
            print(f"{aircraft}: aapf-aircraft tune refused it: {said}")
        print(f"{aircraft}: time per JSBSim step, generic copy / own model: {step_cost_ratio(aircraft):.2f} "
              f"(CPU time, best of 7 x 4000 steps each, interleaved, one run; {platform.machine()}, {os.cpu_count()} cores, "
              f"Python {platform.python_version()})")
        if args.show_tune:
            print(f"\naapf-aircraft tune {aircraft} (on the copy):\n\n{said}")


if __name__ == "__main__":
    main()
