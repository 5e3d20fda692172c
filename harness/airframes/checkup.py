"""``aapf-aircraft check NAME``: is the aircraft flyable? Every problem at once (docs/aircraft.md,
"Checking an aircraft"): the contract (:func:`harness.airframes.contract.contract_problems`), the
generic autopilot's copy against the project's, the declared envelope, and a trim at its lowest,
cruise and highest speed on the JSBSim model (the adapter's trim, whose failure says which axis
would not trim, at what speed and configuration, and what to try), and at the cruise each
surface's sign against the autopilot's ``aapf/*-sign``.
"""

from __future__ import annotations

import math
from pathlib import Path

from harness.airframes import generic_autopilot
from harness.airframes.adopt import GENERIC_AUTOPILOT
from harness.airframes.contract import contract_problems
from harness.airframes.envelope import level_ic
from harness.backends import properties as P
from harness.backends.base import Limits, TrimReport
from harness.core.aircraft import AircraftError, AircraftSpec, load_aircraft

PITCH_LIMIT_RAD = math.radians(15.0)
ROLL_LIMIT_RAD = math.radians(30.0)


def trim_at(name: str, root: Path, speed_mps: float, altitude_m: float) -> TrimReport:
    """A trim of the JSBSim model at ``speed_mps`` level at ``altitude_m`` (the adapter's own)."""
    from harness.backends.jsbsim import JSBSimBackend

    backend = JSBSimBackend(aircraft=name, root_dir=root)
    # where find_envelope trims (gravity varies with latitude): an end it declared trims here too
    ic = level_ic(altitude_m, speed_mps)
    return backend.initialize(ic, Limits(ROLL_LIMIT_RAD, PITCH_LIMIT_RAD, speed_mps, speed_mps))


# Each surface's sign, as the generic autopilot assumes it (JSBSim's convention, aapf/*-sign = 1): a
# +0.1 pilot command from the cruise trim, held 0.3 s with the autopilot disengaged, must turn the
# body rate this way.
SIGNS = (("aileron", P.AILERON_CMD, P.P, 1.0, ("rolls right", "rolls left")),
         ("elevator", P.ELEVATOR_CMD, P.Q, -1.0, ("pitches nose down", "pitches nose up")),
         ("rudder", P.RUDDER_CMD, P.R, -1.0, ("yaws nose left", "yaws nose right")))
PULSE, PULSE_S = 0.1, 0.3


def sign_problems(name: str, root: Path, spec: AircraftSpec, speed_mps: float, altitude_m: float) -> list[str]:
    """Each surface whose response to a + command is not the one its ``aapf/*-sign`` declares."""
    from harness.backends.jsbsim import JSBSimBackend

    problems = []
    for axis, command, rate, expected, meaning in SIGNS:
        if axis == "rudder" and not spec.surfaces.rudder_pos:
            continue
        backend = JSBSimBackend(aircraft=name, root_dir=root)
        ic = level_ic(altitude_m, speed_mps)
        if not backend.initialize(ic, Limits(ROLL_LIMIT_RAD, PITCH_LIMIT_RAD, speed_mps, speed_mps)).ok:
            return []  # the trim's own problem is reported
        backend.set_property(P.AP_ENGAGE, 0.0)
        backend.set_property(command, backend.get_property(command) + PULSE)
        backend.step_many(round(PULSE_S / backend.dt_s))
        declared = spec.autopilot.settings.get(f"{P.NAMESPACE}{axis}-sign", 1.0)
        value = backend.get_property(rate)
        needed = 1.0 if value * expected > 0 else -1.0  # the sign that makes + the convention's way
        if needed != declared:
            does = meaning[0] if needed > 0 else meaning[1]
            problems.append(f"sign: a + {command.name} {does} ({rate.name} {value:+.3g} after {PULSE_S:g} s at "
                            f"{speed_mps:.1f} m/s) but aapf/{axis}-sign is {declared:g}: set autopilot.settings "
                            f"{P.NAMESPACE}{axis}-sign: {needed:g}")
    return problems


def autopilot_copy_problems(root: Path, folder: Path, spec: AircraftSpec) -> list[str]:
    """A generic autopilot's copy must be the project's, byte for byte."""
    if spec.autopilot.file != generic_autopilot.SYSTEM_FILE:
        return []  # the aircraft's own autopilot (the Zagi's, the Ultra Stick's)
    canonical = GENERIC_AUTOPILOT.as_posix()
    if not generic_autopilot.canonical_path(root).is_file():
        return [f"autopilot: no {canonical} to compare {spec.autopilot.file} with"]
    if not generic_autopilot.copy_is_current(folder, root):
        return [f"autopilot: {spec.autopilot.file} differs from {canonical} "
                f"(copy it again: cp {canonical} aircraft/{folder.name}/{spec.autopilot.file})"]
    return []


def check(root: Path, name: str) -> tuple[list[str], list[str]]:
    """(what was checked, one line each; every problem found, one line each)."""
    folder = root / "aircraft" / name
    lines: list[str] = []
    problems = contract_problems(folder)
    lines.append(f"contract: {'holds' if not problems else f'{len(problems)} missing or wrong'} "
                 "(harness/airframes/contract.py)")
    try:
        spec = load_aircraft(name, root)
    except AircraftError:
        return lines, problems  # the declaration's own line is among the contract's problems
    copy = autopilot_copy_problems(root, folder, spec)
    problems += copy
    if not copy and spec.autopilot.file == generic_autopilot.SYSTEM_FILE:
        lines.append(f"autopilot: {spec.autopilot.file} is the project's {GENERIC_AUTOPILOT.as_posix()}")
    envelope = spec.envelope
    if envelope is None:
        problems.append(f"envelope: none declared in aircraft/{name}/aircraft.yaml, so no speed to trim at "
                        f"(`aapf-aircraft new` finds it by trimming; or declare envelope:)")
        return lines, problems
    if problems and any(p.startswith("model ") for p in problems):
        return lines, problems  # a model that does not meet the contract is not flown
    speeds = (("lowest", envelope.min_level_mps), ("cruise", envelope.cruise_mps), ("highest", envelope.max_level_mps))
    for label, speed in speeds:
        try:
            report = trim_at(name, root, speed, envelope.altitude_m)
        except (RuntimeError, ValueError) as err:  # a model that does not load or start
            problems.append(f"trim: {label} speed {speed:.1f} m/s: {err}")
            break
        if report.ok:
            lines.append(f"trim at {speed:5.1f} m/s ({label}): ok, throttle {report.throttle:.3f}, elevator trim "
                         f"{report.elevator_norm:+.3f}, alpha {math.degrees(report.alpha_rad):+.2f} deg"
                         + (" (flown until settled: trim.method flown)" if spec.trim.method == "flown" else ""))
        else:  # the adapter's line: which axis, at what speed and configuration, what to try
            problems.append(f"trim at the envelope's {label} speed, {speed:.1f} m/s: {report.message}")
        if label == "cruise" and report.ok:
            signs = sign_problems(name, root, spec, speed, envelope.altitude_m)
            problems += signs
            if not signs:
                rudder = ", + rudder yaws nose left" if spec.surfaces.rudder_pos else ""
                lines.append("signs: each surface turns the aircraft the way its aapf/*-sign declares (+ aileron "
                             f"rolls right, + elevator pitches nose down{rudder} at sign 1)")
    return lines, problems
