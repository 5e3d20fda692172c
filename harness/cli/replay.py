"""``aapf-run``'s options to see the flight: ``--acmi`` (a Tacview recording in the run folder),
``--flightgear HOST:PORT`` (live, through JSBSim's FlightGear output) and ``--realtime [FACTOR]``.

Each is off by default, and off costs nothing: no module of this feature is imported and the
backend is not wrapped (the whole-command benchmark, benchmarks/bench_command.py).
"""

from __future__ import annotations

import argparse
import contextlib
import math
from collections.abc import Callable
from pathlib import Path

ACMI_FORMATS = ("text", "zip")


REALTIME_RANGE = (0.01, 1000.0)  # 100 s of flight per second of watching .. a thousandth of it


def _factor(text: str) -> float:
    """``--realtime``'s FACTOR: outside the range the sleeps overflow (1e-300) or a 3 s flight
    takes years (1e-9); past 1000x no one watches, and full speed is the default anyway."""
    lo, hi = REALTIME_RANGE
    try:
        value = float(text.strip()) if text.strip().isascii() else math.nan
    except ValueError:
        value = math.nan
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"expected a factor within {lo:g}..{hi:g}, got {text!r}")
    return value


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--acmi", nargs="?", const="text", default=None, choices=ACMI_FORMATS,
                   help="also write the flight for Tacview: flight.acmi (text), or flight.zip.acmi with 'zip'")
    p.add_argument("--flightgear", metavar="HOST:PORT", default=None,
                   help="stream the flight live to FlightGear (its --native-fdm=socket,in,60,,PORT,udp), JSBSim only")
    p.add_argument("--realtime", nargs="?", const=1.0, default=None, type=_factor, metavar="FACTOR",
                   help="pace the flight at FACTOR x real time (0.01..1000, default 1) so that it can be watched; "
                   "off: full speed")


def acmi_name(fmt: str) -> str:
    return "flight.zip.acmi" if fmt == "zip" else "flight.acmi"


def write_recording(result, folder: Path, fmt: str) -> dict[str, Path]:
    """The run's (or formation's) Tacview recording in ``folder``."""
    from harness.outputs.acmi import write_acmi
    from harness.outputs.acmi_run import result_recording

    return {"acmi": write_acmi(result_recording(result), Path(folder) / acmi_name(fmt))}


def check(args: argparse.Namespace, scenario) -> str | None:
    """The one-line reason the options do not fit the scenario, or None."""
    if args.realtime is not None and scenario.followers:
        return "--realtime: paces one aircraft's flight; a formation flies at full speed"
    if args.flightgear is None:
        return None
    from harness.backends.flightgear import parse_target

    try:
        parse_target(args.flightgear)
    except ValueError as err:
        return f"--flightgear: {err}"
    if scenario.followers:
        return "--flightgear: shows one aircraft; a formation has several (use --acmi and Tacview)"
    if scenario.backend.type != "jsbsim":
        return f"--flightgear: streams through JSBSim's FlightGear output, got backend {scenario.backend.type!r}"
    return None


def attach(backend, args: argparse.Namespace):
    """``backend`` streaming to FlightGear and/or paced, as the options ask (checked by :func:`check`)."""
    if args.flightgear is not None:
        from harness.backends.flightgear import output_directive, parse_target

        backend.stream_flightgear(output_directive(parse_target(args.flightgear)))
    if args.realtime is not None:
        from harness.backends.realtime import RealTimePacing

        backend = RealTimePacing(backend, args.realtime)
    return backend


def streaming(args: argparse.Namespace, report: Callable[[str], None]) -> contextlib.AbstractContextManager:
    """Around the flight: with ``--flightgear``, JSBSim's per-packet send errors on standard
    output counted and given to ``report`` as one line at the end
    (harness.backends.flightgear.send_errors_counted); else nothing."""
    if args.flightgear is None:
        return contextlib.nullcontext()
    from harness.backends.flightgear import parse_target, send_errors_counted

    return send_errors_counted(parse_target(args.flightgear), report)
