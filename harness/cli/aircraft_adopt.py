"""``aapf-aircraft new`` and ``aapf-aircraft check`` (registered in :mod:`harness.cli.aircraft`):
adopt a JSBSim model as an aircraft of ``aircraft/``, and say whether an aircraft is flyable.

- ``new NAME --from jsbsim:MODEL | --from PATH``: :func:`harness.airframes.adopt.adopt` copies
  and wires the model, this writes its ``aircraft.yaml`` and finds its envelope by trimming;
- ``check NAME``: every problem at once (:func:`harness.airframes.checkup.problems`), exit 0
  only when there is none.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
from pathlib import Path

from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, error_text

PROG = "aapf-aircraft"
NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_\-]{0,63}")  # fullmatch: "$" would let a trailing newline through


def unknown_name(name: str) -> str | None:
    """The name check of every subcommand that reads an aircraft: None, or its one-line error."""
    from harness.core.aircraft import aircraft_names

    names = aircraft_names()
    if NAME_RE.fullmatch(name) and name in names:
        return None
    return f"NAME: no such aircraft in aircraft/, got {name!r} (one of {', '.join(names)})"


def _error(message: str, code: int = EXIT_BAD_INPUT) -> int:
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return code


def add_parsers(sub: argparse._SubParsersAction) -> None:
    n = sub.add_parser("new", help="adopt a JSBSim model: copy it into aircraft/NAME/, wire the generic "
                       "autopilot into its FCS, write aircraft.yaml with its surfaces, engines and envelope")
    n.add_argument("name", metavar="NAME", help="the new aircraft's folder name (letters, digits, - and _)")
    n.add_argument("--from", dest="source", required=True, metavar="jsbsim:MODEL|PATH",
                   help="a model shipped in the jsbsim package (jsbsim:J3Cub) or a model file or folder")
    c = sub.add_parser("check", help="list every missing or wrong item of the contract and trim across the "
                       "envelope; exit 0 only when the aircraft is flyable")
    c.add_argument("name", metavar="NAME", help="an aircraft folder of aircraft/")


def cmd_new(args: argparse.Namespace) -> int:
    from harness.airframes.adopt import COMMON, GENERIC_AUTOPILOT, AdoptError
    from harness.core.aircraft import AircraftError, project_root

    name = args.name
    root = project_root()
    if not NAME_RE.fullmatch(name) or name == COMMON:
        return _error(f"NAME: a folder name of letters, digits, - and _ starting with a letter (not {COMMON!r}), "
                      f"got {name!r}")
    if (root / "aircraft" / name).exists():
        return _error(f"NAME: aircraft/{name} exists already (choose another name or remove it)")
    autopilot = root / GENERIC_AUTOPILOT
    if not autopilot.is_file():
        return _error(f"no generic autopilot at {GENERIC_AUTOPILOT.as_posix()} (the project's copy is missing)",
                      EXIT_FAILED)
    from harness.backends.jsbsim import package_root
    from harness.outputs.owned import OutputRefused, clean_stale, kind, output_lock

    final = root / "aircraft" / name
    try:
        with output_lock(final, "NAME", f"{PROG} new"):
            clean_stale(final)
            if kind(final) != "missing":
                return _error(f"NAME: aircraft/{name} exists already (choose another name or remove it)")
            # Built in a staging root of this process beside the others (a JSBSim root of its own,
            # so the envelope's trims fly it there) and moved into aircraft/ at the end: an
            # interrupted `new` leaves nothing. mkdir, not exist_ok: a link in its place is refused.
            staging = root / "aircraft" / f".{name}.partial-{os.getpid()}"
            if kind(staging) == "dir":
                shutil.rmtree(staging)
            try:
                staging.mkdir()
            except OSError as err:
                return _error(f"NAME: cannot create {str(staging)!r} ({err.strerror})")
            try:
                return _build(args, name, root, final, staging, autopilot, package_root())
            finally:
                shutil.rmtree(staging, ignore_errors=True)
    except (OutputRefused, AdoptError) as err:
        return _error(str(err))
    except AircraftError as err:  # the staged declaration could not be written
        return _error(str(err), EXIT_FAILED)
    except OSError as err:  # a full disk, a folder that went away
        return _error(f"cannot write {str(err.filename or final)!r} ({err.strerror or err})", EXIT_FAILED)


def _build(args: argparse.Namespace, name: str, root: Path, final: Path, staging: Path, autopilot: Path,
           package: Path) -> int:
    from harness.airframes.adopt import AdoptError, adopt, declaration_text
    from harness.core.aircraft import DECLARATION, AircraftError, load_aircraft
    from harness.core.atomic import write_text

    try:
        folder, found = adopt(name, args.source, staging / "aircraft", package, autopilot)
    except AdoptError as err:
        return _error(str(err))
    rel = f"Systems/{autopilot.name}"
    write_text(folder / DECLARATION, declaration_text(name, args.source, folder, found, rel))
    try:
        load_aircraft(name, staging)
    except AircraftError as err:  # a bug of the writer
        return _error(f"the written declaration does not load: {err}", EXIT_FAILED)
    print(f"adopted {args.source} as aircraft/{name}/ ({name}.xml, {len(list(folder.rglob('*.xml')))} XML files)")
    for axis, surface in found.surfaces.items():
        print(f"  {axis:<8} {surface}   ({found.how[axis]})")
    for axis in found.stop_rad:  # the text ends with the stop
        print(f"  {axis:<8} {found.full_rad[axis]:.4g} rad per unit command: {found.how[f'{axis}_full']}")
    engines = ", ".join(f"{f} ({k})" for f, k in found.engines)
    print(f"  engines  {len(found.engines)}: {engines}")
    print(f"  wiring   Systems/aapf_wiring.xml: {found.redirected} reads of the pilot commands "
          "now read pilot + autopilot")
    for note in found.mended:
        print(f"  mended   {note}")
    if found.outputs:
        print(f"  outputs  the model's own {', '.join(found.outputs)} disabled (JSBSim would write it on every run)")
    _declare_flightgear_only(name, staging, folder, found, args.source)
    if found.levers.governed:
        _write_blade(name, staging, found)
    code = _write_envelope(name, staging, found, rel)
    os.rename(folder, final)  # under the lock, into a name checked missing at its start
    print(f"next: {PROG} tune {name}, then {PROG} check {name}")
    return code


def cmd_check(args: argparse.Namespace) -> int:
    from harness.core.aircraft import project_root

    root = project_root()
    if (problem := unknown_name(args.name)) is not None:
        return _error(problem)
    from harness.airframes.checkup import check

    lines, problems = check(Path(root), args.name)
    for line in lines:
        print(line)
    if problems:
        print(f"{args.name}: not flyable, {len(problems)} problem{'s' if len(problems) > 1 else ''}:", file=sys.stderr)
        for p in problems:
            print(f"  - {p}", file=sys.stderr)
        return EXIT_FAILED
    print(f"{args.name}: flyable (every check above passed)")
    return 0


def _declare_flightgear_only(name: str, root: Path, folder: Path, found, source: str) -> None:
    """Declare, with FlightGear's unset value 0, each property the model reads that it does not
    define once loaded in bare JSBSim (set only by FlightGear's Nasal or property tree): JSBSim
    stops at the first read of an absent property. Written into Systems/aapf_wiring.xml and said
    in the declaration."""
    from harness.airframes import wiring
    from harness.airframes.adopt import autopilot_block
    from harness.airframes.fcs_graph import all_reads, load_model
    from harness.backends.jsbsim import absent_properties
    from harness.core.aircraft import replace_section

    try:
        absent = absent_properties(root, name, all_reads(load_model(folder / f"{name}.xml")))
    except (RuntimeError, ValueError) as err:  # the envelope's trims say the same, once, after
        print(f"{PROG}: note: {name}: its properties could not be listed: {' '.join(str(err).split())[:200]}",
              file=sys.stderr)
        return
    if not absent:
        return
    found.defaults = tuple(absent)
    (folder / "Systems" / f"{wiring.WIRING_FILE}.xml").write_text(
        wiring.wiring_xml(found.wires, name, source, found.defaults), encoding="utf-8")
    replace_section(name, "autopilot", autopilot_block(found, f"Systems/{wiring.AUTOPILOT_FILE}.xml"), root)
    shown = ", ".join(absent[:4]) + (f" and {len(absent) - 4} more" if len(absent) > 4 else "")
    print(f"  defaults {len(absent)} properties only FlightGear sets, declared 0 in Systems/aapf_wiring.xml: {shown}")


def _write_blade(name: str, root: Path, found) -> None:
    """Measure the blade angle the model's governor holds at full power
    (harness.backends.engines.governed_blade_deg) and declare it as the propeller lever (left
    null, said on stderr, where it cannot be measured: the envelope is then the coarse stop's)."""
    import math

    from harness.airframes.adopt import propulsion_block
    from harness.airframes.levers import GOVERNED_AT_MPS
    from harness.backends.jsbsim import JSBSimBackend
    from harness.core.aircraft import replace_section

    try:
        blades = JSBSimBackend(aircraft=name, root_dir=root).governed_blade_deg(GOVERNED_AT_MPS)
    except (RuntimeError, ValueError) as err:
        print(f"{PROG}: note: {name}: its propellers' blade could not be measured: {' '.join(str(err).split())}",
              file=sys.stderr)
        return
    measured = [b for b in blades if math.isfinite(b)]
    if not measured:
        return
    blade = sum(measured) / len(measured)
    replace_section(name, "propulsion", propulsion_block(found, blade), root)
    print(f"  propeller blade held at {blade:.4g} deg (its governor's at maximum rpm, full throttle, "
          f"{GOVERNED_AT_MPS:g} m/s)")


def _fine_pitch(name: str, root: Path, found, err: Exception) -> bool:
    """Where the blade held at the governor's full-power pitch trims nowhere (at its coarse stop a
    heavy propeller stops its piston in JSBSim's trim, the Boeing314's), declare the fine stop
    instead, the propeller lever full forward; where that pitch is the fine stop already, the
    coarse stop; and say so. False where there is nothing to change."""
    from harness.airframes.adopt import propulsion_block
    from harness.core.aircraft import load_aircraft, replace_section

    fine, coarse = found.levers.fine_deg, found.levers.coarse_deg
    held = load_aircraft(name, root).propulsion.levers.propeller_blade_deg
    if not fine or held is None:
        return False
    if held > max(fine) + FINE_STOP_DEG:
        stop, which = max(fine), "fine"
        why = f"at the governor's {held:.4g} deg it trimmed nowhere"
    elif coarse and held < max(coarse):
        # a governor at its fine stop at full power: the engine cannot reach the maximum rpm, and a
        # blade that fine gives next to no thrust at flight speeds (the B17's R-1820s at 12 deg: 247
        # lbf each from 567 hp at 60 m/s); at the coarse stop the engine turns slower and the blade bites
        stop, which = max(coarse), "coarse"
        why = f"at the governor's {held:.4g} deg, its fine stop at full power, it trimmed nowhere"
    else:
        return False
    replace_section(name, "propulsion", propulsion_block(found, stop, why), root)
    print(f"{PROG}: note: {name}: {' '.join(str(err).split())[:160]}...; the blade held at its {which} stop, "
          f"{stop:g} deg, instead", file=sys.stderr)
    print(f"  propeller blade held at {stop:g} deg, its {which} stop ({why})")
    return True


FINE_STOP_DEG = 0.5  # a measured blade within this of the fine stop is at it


def _turboprop_blade(name: str, root: Path, found, err: Exception) -> bool:
    """Where a turboprop's governed propellers give no level trim (JSBSim's steady-state search
    marches the governor in 0.5 s steps, from stop to stop: the pc7's propeller left at 0 rpm),
    hold each blade where its governor holds it at full power, measured once the N1 has spooled,
    and say so; False where there is no such propeller, it is held already or its governor sits
    at the fine stop."""
    import math

    from harness.airframes.adopt import propulsion_block
    from harness.airframes.levers import GOVERNED_AT_MPS, TURBOPROP_SPOOL_S
    from harness.backends.jsbsim import JSBSimBackend
    from harness.core.aircraft import load_aircraft, replace_section

    held = load_aircraft(name, root).propulsion.levers.propeller_blade_deg
    if not found.levers.turboprop_governed or held is not None:
        return False
    blades = [b for b in JSBSimBackend(aircraft=name, root_dir=root).governed_blade_deg(
        GOVERNED_AT_MPS, TURBOPROP_SPOOL_S) if math.isfinite(b)]
    # a governor at its fine stop at full power has no power to spare for the maximum rpm (the
    # stock fokker50's, its PW125BXs torque-limited to 146 hp): held there, the search fails the same
    if not blades or max(blades) <= max(found.levers.turboprop_fine_deg, default=-math.inf) + FINE_STOP_DEG:
        return False
    blade = sum(blades) / len(blades)
    why = "with its governor it trimmed nowhere"
    replace_section(name, "propulsion", propulsion_block(found, blade, why), root)
    print(f"{PROG}: note: {name}: {' '.join(str(err).split())[:160]}...; the propeller blade held at {blade:.4g} deg "
          "instead", file=sys.stderr)
    print(f"  propeller blade held at {blade:.4g} deg (its governor's at maximum rpm, full power after "
          f"{TURBOPROP_SPOOL_S:g} s, {GOVERNED_AT_MPS:g} m/s: {why})")
    return True


def _search(name: str, root: Path, found, bar: _TrimBar):
    """The envelope by JSBSim's trim, else by flown trims where JSBSim's trim is broken; a governed
    turboprop's propeller blade held first where that mends JSBSim's trim (its 0.5 s steps march the
    governor from stop to stop, which diverges to NaN: the fokker50's), as flown trims of a
    governed propeller settle only near its top speed."""
    from harness.airframes.envelope import EnvelopeError, find_envelope

    try:
        return find_envelope(name, root, progress=bar.update, fly_if_broken=False)
    except EnvelopeError as err:
        if not err.trim_broken:
            raise
        done = bar.count  # the count goes on from JSBSim's trims
        counted = lambda v, ok, n: bar.update(v, ok, done + n)  # noqa: E731
        if _turboprop_blade(name, root, found, err):
            return find_envelope(name, root, progress=counted)
        return find_envelope(name, root, progress=counted, after=err)


def _write_envelope(name: str, root: Path, found, autopilot_rel: str) -> int:
    """Find the envelope of the new aircraft by trimming (harness.airframes.envelope) and write it,
    with the gain-scaling reference at its cruise, into its declaration."""
    from harness.airframes.adopt import autopilot_block, qbar_reference
    from harness.airframes.envelope import (
        EnvelopeError,
        declaration_block,
        find_envelope,
        found_by_flying,
        trim_method_line,
    )
    from harness.core.aircraft import replace_section

    bar = _TrimBar(name)
    try:
        try:
            env = _search(name, root, found, bar)
        except EnvelopeError as err:
            if not (_fine_pitch(name, root, found, err) or _turboprop_blade(name, root, found, err)):
                raise
            env = find_envelope(name, root, progress=bar.update)
    except (RuntimeError, ValueError) as err:
        from harness.airframes.engine_power import diagnose

        bar.close()
        power = diagnose(name, root) if isinstance(err, EnvelopeError) else ""
        # the reason first: a reader (and the survey's cut line) sees why before the boilerplate
        print(f"{PROG}: error: {name}: no envelope found: " + (f"{power}; " if power else "") + error_text(err)
              + (f"; {bar.cost()}" if bar.count else "") + f"; aircraft/{name}/ written without one (`{PROG} check "
              f"{name}` lists what is missing; remove the folder to adopt it again)", file=sys.stderr)
        return EXIT_FAILED
    bar.close()
    block = declaration_block(name, env).replace(f"Written by `{PROG} envelope {name}`",
                                                 f"Written by `{PROG} new {name}` (as `{PROG} envelope {name}`)")
    replace_section(name, "envelope", block, root)
    if found_by_flying(env):  # tune, check and every run trim the same way
        replace_section(name, "trim.method", trim_method_line(env), root)
        print(f"  trim     {trim_method_line(env).strip().removeprefix('method: ').replace('   # ', ': ')}")
    q, how = qbar_reference(env.cruise_mps, env.altitude_m)
    replace_section(name, "autopilot", autopilot_block(found, autopilot_rel, q, how), root)
    print(f"  envelope level flight {env.min_level_mps:.1f}-{env.max_level_mps:.1f} m/s, cruise "
          f"{env.cruise_mps:.1f} m/s at {env.altitude_m:g} m (found by trimming, {bar.count} trims)")
    print(f"           cost: {bar.cost()}")
    print(f"           below it: {env.min_limited_by}")
    print(f"           above it: {env.max_limited_by}")
    return 0


class _TrimBar:
    """The envelope's trims as a progress line on stderr, on a terminal only (as ``aapf-run``'s bar)."""

    def __init__(self, name: str) -> None:
        import time

        self.count = 0
        self._clock = time.process_time  # JSBSim trims in this process: its CPU time is theirs
        self._last = self._clock()
        self.cpu_s = {True: 0.0, False: 0.0}  # by whether the trim converged
        self.n = {True: 0, False: 0}
        self._bar = None
        try:
            tty = sys.stderr.isatty()
        except (AttributeError, ValueError):  # replaced or closed stderr
            tty = False
        if tty:
            from tqdm import tqdm

            self._bar = tqdm(desc=f"{name}: envelope", unit="trim", leave=False, file=sys.stderr, delay=0.5)

    def update(self, speed_mps: float, ok: bool, count: int) -> None:
        now = self._clock()
        self.cpu_s[ok] += now - self._last
        self.n[ok] += 1
        self._last = now
        self.count = count
        if self._bar is not None:
            self._bar.set_postfix_str(f"{speed_mps:.2f} m/s {'trims' if ok else 'does not trim'}", refresh=False)
            self._bar.update(1)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()

    def cost(self) -> str:
        """What the trims cost, the failed ones apart: where the time of a slow `new` goes."""
        total = self.cpu_s[True] + self.cpu_s[False]
        return (f"{self.count} trims in {total:.1f} s of CPU: {self.n[False]} that did not trim took "
                f"{self.cpu_s[False]:.1f} s (JSBSim iterates to its limit where a trim does not converge), "
                f"{self.n[True]} that did {self.cpu_s[True]:.1f} s")
