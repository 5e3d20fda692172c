"""``aapf-aircraft``: the aircraft of ``aircraft/``, one subcommand per task.

- ``aapf-aircraft list``: every aircraft with its one-line description, whether its
  point mass is measured, and its envelope;
- ``aapf-aircraft new NAME --from jsbsim:MODEL|PATH`` and ``aapf-aircraft check NAME``: adopt a
  JSBSim model, and say whether an aircraft is flyable (:mod:`harness.cli.aircraft_adopt`);
- ``aapf-aircraft measure NAME [--airspeed MPS] [--dry-run]``: fly step responses on the
  aircraft's JSBSim model, fit the point mass to them (:mod:`harness.autopilot.identify`),
  write the result as ``point_mass_model:`` into ``aircraft/NAME/aircraft.yaml`` (what
  ``backend: {type: point_mass, like: NAME}`` flies) and print the table;
- ``aapf-aircraft tune NAME [--airspeed MPS] [--altitude M] [--dry-run]``: identify the inner-loop
  plants on the JSBSim model, design the generic autopilot's gains for ``autopilot.design``, write
  them into ``autopilot.settings`` and print the margins table (:mod:`harness.cli.aircraft_tune`);
- ``aapf-aircraft envelope NAME [--altitude M] [--dry-run]``: find the level-flight speeds by
  trimming the model (:mod:`harness.airframes.envelope`) and write them as ``envelope:`` into
  the declaration (what a scenario's speeds are checked against, docs/limits.md).

A subcommand is a function ``_cmd_<name>(args) -> int`` with its parser built in
:func:`_parser`; adding one is those two places.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Mapping

from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, OneLineParser, error_text, interruptible

PROG = "aapf-aircraft"

# The rows of the printed table and of the declaration: key, label, unit, format.
ROWS = (
    ("roll_tau_s", "roll time constant", "s", ".4g"),
    ("roll_rate_limit_deg_s", "bank-command rate limit", "deg/s", ".4g"),
    ("heading_tau_s", "heading time constant", "s", ".4g"),
    ("pitch_tau_s", "pitch time constant", "s", ".4g"),
    ("airspeed_tau_s", "airspeed time constant", "s", ".4g"),
    ("airspeed_rate_limit_mps2", "airspeed rate limit", "m/s^2", ".4g"),
)


def _number(value: float | None, fmt: str = ".4g") -> str:
    return "null" if value is None or not math.isfinite(value) else format(value, fmt)


def declaration_block(name: str, params: Mapping[str, float | None], residual: Mapping[str, float],
                      airspeed_mps: float) -> str:
    """The ``point_mass_model:`` section of ``aircraft/<name>/aircraft.yaml``."""
    lines = ["point_mass_model:",
             f"  # Written by `{PROG} measure {name}` (harness/autopilot/identify.py): the point mass fitted to",
             f"  # this model's step responses; `backend: {{type: point_mass, like: {name}}}` flies it.",
             "  # Measure again rather than edit: tests/test_identify.py re-measures and compares.",
             f"  measured_at_mps: {airspeed_mps:g}"]
    for key, label, unit, fmt in ROWS:
        lines.append(f"  {key}: {_number(params[key], fmt)}   # {label} [{unit}]")
    lines.append("  residual: {" + ", ".join(f"{k}: {v:.3g}" for k, v in residual.items())
                 + "}   # RMS of the fit's error per signal [deg, m/s]")
    return "\n".join(lines) + "\n"


def table(name: str, params: Mapping[str, float | None], residual: Mapping[str, float]) -> str:
    """The measurement as a console table."""
    width = max(len(label) + len(unit) for _, label, unit, _ in ROWS) + 3
    out = [f"{name}: the point mass fitted to its JSBSim step responses"]
    out += [f"  {f'{label} [{unit}]':<{width}} {_number(params[key], fmt):>8}" for key, label, unit, fmt in ROWS]
    out.append("  fit residual (RMS): " + ", ".join(f"{k} {v:.3g}" for k, v in residual.items()))
    return "\n".join(out)


LINE_CHARS = 300  # a line of `list`, and the text of an unforeseen error, at most


def _bounded(line: str) -> str:
    return line if len(line) <= LINE_CHARS else line[:LINE_CHARS - 3] + "..."


def _cmd_list(args: argparse.Namespace) -> int:
    from harness.core.aircraft import AircraftError, aircraft_names, load_aircraft

    names = aircraft_names()
    width = max((len(n) for n in names), default=0)
    for n in names:
        try:
            spec = load_aircraft(n)
        except AircraftError as err:
            print(_bounded(f"{n:<{width}}  (bad declaration: {error_text(err)})"))
            continue
        m, env = spec.point_mass_model, spec.envelope
        note = ("point mass not measured" if m is None else
                f"point mass: roll {m.roll_tau_s:.3g} s, bank rate {_number(m.roll_rate_limit_deg_s, '.3g')} deg/s")
        note += ("; no envelope" if env is None else
                 f"; envelope {env.min_level_mps:g}-{env.max_level_mps:g} m/s, cruise {env.cruise_mps:g}"
                 + (" (its top: the search's cap)" if "the search's cap" in env.max_limited_by else ""))
        desc = spec.description if len(spec.description) <= 200 else spec.description[:197] + "..."
        print(_bounded(f"{n:<{width}}  {' '.join(desc.split())}  [{note}]"))
    return 0


def _cmd_measure(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_adopt import unknown_name
    from harness.core.aircraft import AircraftError, load_aircraft

    if (problem := unknown_name(args.name)) is not None:
        print(f"{PROG}: error: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        spec = load_aircraft(args.name)
    except AircraftError as err:
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    from harness.autopilot.identify import measure, measured_speeds

    trim, low, high = measured_speeds(spec.envelope)  # the paper's 15 in 10-20 m/s, or adapted to the envelope
    airspeed = trim if args.airspeed is None else args.airspeed
    if not (math.isfinite(airspeed) and low <= airspeed <= high):
        where = ("the paper's 10-20 m/s" if (low, high) == (10.0, 20.0)
                 else f"{args.name}'s adapted {low:g}-{high:g} m/s")
        print(f"{PROG}: error: --airspeed: must be within {where}, got {airspeed:g}", file=sys.stderr)
        return EXIT_BAD_INPUT
    args.airspeed = airspeed
    try:
        m = measure(args.name, args.airspeed)
    except RuntimeError as err:  # a trim that fails: the model cannot fly there
        print(f"{PROG}: error: {error_text(err)}", file=sys.stderr)
        return EXIT_FAILED
    print(table(args.name, m.params, m.residual))
    if args.dry_run:
        return 0
    block = declaration_block(args.name, m.params, m.residual, args.airspeed)
    return _write_section(args.name, "point_mass_model", block)


def _write_section(name: str, key: str, block: str) -> int:
    """``block`` into the declaration (whole or not at all); a failed write is one line, exit 1."""
    from harness.core.aircraft import AircraftError, replace_section

    try:
        path = replace_section(name, key, block)
    except AircraftError as err:
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return EXIT_FAILED
    print(f"wrote {key} into {path}")
    return 0


def _cmd_tune(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_tune import cmd_tune

    return cmd_tune(args)


def _cmd_envelope(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_adopt import unknown_name
    from harness.core.aircraft import AircraftError, load_aircraft

    if (problem := unknown_name(args.name)) is not None:
        print(f"{PROG}: error: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not (math.isfinite(args.altitude) and 0.0 <= args.altitude <= 10000.0):
        print(f"{PROG}: error: --altitude: must be within 0-10000 m, got {args.altitude:g}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        load_aircraft(args.name)
    except AircraftError as err:
        print(f"{PROG}: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    from harness.airframes.envelope import (
        EnvelopeError,
        declaration_block,
        find_envelope,
        found_by_flying,
        trim_method_line,
    )

    try:
        env = find_envelope(args.name, altitude_m=args.altitude)
    except (EnvelopeError, RuntimeError, ValueError) as err:  # no trim, or the model does not start
        print(f"{PROG}: error: {error_text(err)}", file=sys.stderr)
        return EXIT_FAILED
    print(f"{args.name}: level flight at {env.altitude_m:g} m from {env.min_level_mps:g} m/s "
          f"({env.min_limited_by} below) to {env.max_level_mps:g} m/s ({env.max_limited_by} above), "
          f"cruise {env.cruise_mps:g} m/s")
    if args.dry_run:
        return 0
    if found_by_flying(env):  # tune, check and every run trim the same way
        rc = _write_section(args.name, "trim.method", trim_method_line(env))
        if rc:
            return rc
    return _write_section(args.name, "envelope", declaration_block(args.name, env))


def _cmd_new(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_adopt import cmd_new

    return cmd_new(args)


def _cmd_check(args: argparse.Namespace) -> int:
    from harness.cli.aircraft_adopt import cmd_check

    return cmd_check(args)


COMMANDS = {"list": _cmd_list, "measure": _cmd_measure, "tune": _cmd_tune, "envelope": _cmd_envelope,
            "new": _cmd_new, "check": _cmd_check}


def _parser() -> OneLineParser:
    p = OneLineParser(prog=PROG, description="The aircraft of aircraft/: list them, measure or tune their inner "
                      "loops, find their envelopes.")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=OneLineParser)
    sub.add_parser("list", help="every aircraft with its one-line summary")
    m = sub.add_parser("measure", help="fly step responses on JSBSim, fit the point mass, write it into "
                       "aircraft/NAME/aircraft.yaml and print the table (about 15 s)")
    m.add_argument("name", metavar="NAME", help="an aircraft folder of aircraft/")
    m.add_argument("--airspeed", type=float, default=None, help="trimmed airspeed of the steps [m/s] (default 15, "
                   "or on an aircraft whose envelope does not hold 10-20 m/s the same adapted to it)")
    m.add_argument("--dry-run", action="store_true", help="print the table, write nothing")
    e = sub.add_parser("envelope", help="find the level-flight speeds by trimming the JSBSim model, write them "
                       "as envelope: into aircraft/NAME/aircraft.yaml (a few seconds)")
    e.add_argument("name", metavar="NAME", help="an aircraft folder of aircraft/")
    e.add_argument("--altitude", type=float, default=150.0, help="altitude of the trims [m] (default 150)")
    e.add_argument("--dry-run", action="store_true", help="print the envelope, write nothing")
    from harness.cli.aircraft_tune import add_parser

    add_parser(sub)
    from harness.cli.aircraft_adopt import add_parsers

    add_parsers(sub)
    return p


def _one_line(args: argparse.Namespace) -> int:
    """The command, with any error it did not foresee as one line and exit 1, not a traceback
    (the model is a stranger's XML: JSBSim and the fits can fail in ways no check anticipates)."""
    try:
        return COMMANDS[args.command](args)
    except BrokenPipeError:  # interruptible's: a reader of stdout that went away
        raise
    except Exception as err:  # noqa: BLE001 - the boundary of the command
        what = " ".join(f"{args.command} {getattr(args, 'name', '')}".split())
        text = error_text(err)
        if len(text) > LINE_CHARS:
            text = text[:LINE_CHARS - 3] + "..."
        print(f"{PROG}: error: {what} failed: {type(err).__name__}: {text}", file=sys.stderr)
        return EXIT_FAILED


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    return interruptible(PROG, lambda: _one_line(args))


if __name__ == "__main__":
    sys.exit(main())
