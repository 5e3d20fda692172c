"""Adopting a JSBSim model as an aircraft of the harness (``aapf-aircraft new``; docs/aircraft.md,
"Adopting a JSBSim model"): the model and every file it needs copied into ``aircraft/NAME/``,
the generic autopilot copied in and wired (:mod:`harness.airframes.wiring`), and what the
declaration needs found in the model: the surfaces' position properties (the FCS outputs the
autopilot's commands reach, :mod:`harness.airframes.fcs_graph`), their full deflections, the
engines (count and kind, from the engine files) and the trim mode. No JSBSim here: the XML is
read as text and with :mod:`xml.etree`; the envelope (which flies the model) is found after.

Everything is written into a hidden sibling folder first and renamed into place at the end, so a
refusal or an error leaves no half-made aircraft behind.
"""

from __future__ import annotations

import math
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

from harness.airframes import engine_files, generic_autopilot, wiring
from harness.airframes.fcs_graph import canonical, command_bound, find_file, load_model, reached, writers, xml_name
from harness.airframes.levers import ModelLevers, find_levers, levers_block
from harness.backends import properties as P
from harness.backends.engines import KINDS

COMMON = "common"  # aircraft/common/: the canonical generic autopilot, not an aircraft
GENERIC_AUTOPILOT = Path("aircraft") / COMMON / f"{generic_autopilot.STEM}.xml"  # canonical_path(), relative
ENGINE_KINDS = KINDS  # the engine file's root element -> the declaration's propulsion.engines kind
# the surface position each axis's command reaches, in order of preference, then any "-pos-rad"
PREFERRED = {
    "aileron": ("fcs/effective-aileron-pos-rad", "fcs/aileron-pos-rad", "fcs/left-aileron-pos-rad"),
    "elevator": ("fcs/elevator-pos-rad",),
    "rudder": ("fcs/rudder-pos-rad",),
}


DESCRIPTION_CHARS = 200  # a model's <description> in the declaration, at most (docs/limits.md)


class AdoptError(ValueError):
    """A model that cannot be adopted; one line saying why (and what was looked for)."""


@dataclass
class Found:
    """What adoption found in the model, each with how it was found (the declaration's comments)."""

    surfaces: dict[str, str] = field(default_factory=dict)
    full_rad: dict[str, float] = field(default_factory=dict)  # per unit command (the scale's slope)
    stop_rad: dict[str, float] = field(default_factory=dict)  # where a clip before the scale stops it
    how: dict[str, str] = field(default_factory=dict)
    engines: list[tuple[str, str]] = field(default_factory=list)  # (file, kind)
    engine_tags: list[str] = field(default_factory=list)  # each engine file's root element
    wired: list[str] = field(default_factory=list)
    redirected: int = 0
    outputs: list[str] = field(default_factory=list)  # the model's own <output> directives, disabled
    mended: list[str] = field(default_factory=list)  # engine_files' notes on the copied propeller files
    levers: ModelLevers = ModelLevers(False, (), False)  # mixture, propeller, gear
    flightgear: list[str] = field(default_factory=list)  # FlightGear properties read -> the JSBSim ones
    defaults: tuple[str, ...] = ()  # properties read that only FlightGear sets, declared 0
    wires: list[wiring.Wire] = field(default_factory=list)


def source_model(source: str, package_root: Path) -> tuple[Path, Path]:
    """The model file and the JSBSim root its shared engine/ and systems/ are looked up in, for
    ``jsbsim:MODEL`` or a path (a model file, or a folder holding ``<folder name>.xml``)."""
    if source.startswith("jsbsim:"):
        model = source.split(":", 1)[1]
        path = package_root / "aircraft" / model / f"{model}.xml"
        if not model or "/" in model or not path.is_file():
            shipped = sorted(p.name for p in (package_root / "aircraft").iterdir()
                             if (p / f"{p.name}.xml").is_file())
            import difflib

            close = difflib.get_close_matches(model, shipped, n=3, cutoff=0.5)
            hint = f" (did you mean {', '.join(close)}?)" if close else f" ({len(shipped)} models, e.g. J3Cub, c172p)"
            raise AdoptError(f"--from: no model {model!r} in the jsbsim package{hint}")
        return path, package_root
    path = Path(source)
    if path.is_dir():
        path = path / f"{path.name}.xml"
    if path.is_symlink():  # a model's files are copied, never followed
        raise AdoptError(f"--from: {str(path)!r} is a link; give the model file itself")
    if not path.is_file():
        raise AdoptError(f"--from: no such model file, got {source!r} (a model .xml, its folder, or jsbsim:MODEL)")
    root = path.parent.parent.parent  # <root>/aircraft/<model>/<model>.xml has its own engine/ systems/
    if path.parent.parent.name == "aircraft" and any((root / d).is_dir() for d in ("engine", "systems")):
        return path, root
    return path, package_root


def _destination(found: Path, src: Path, sub: str) -> Path:
    """Where a file the model needs goes in the new folder: the same place if it was in the
    model's folder, else the ``Systems/`` or ``Engines/`` where JSBSim looks first. Both paths
    are resolved (:func:`check_references` has refused links and climbs)."""
    found, src = found.resolve(), src.resolve()
    return found.relative_to(src) if found.is_relative_to(src) else Path(sub) / found.name


def parse_model(path: Path) -> ET.Element:
    """The root of the model file at ``path``; anything that is not a readable XML file (a
    billion-laughs DTD, an external entity, binary data, a folder) is an :class:`AdoptError`."""
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as err:
        raise AdoptError(f"--from: {path.name} is not a JSBSim model: not XML ({err})") from None
    except OSError as err:
        raise AdoptError(f"--from: cannot read {str(path)!r} ({err.strerror or err})") from None


def check_references(model_path: Path, root: ET.Element) -> None:
    """Refuse every ``file=`` of the model that could reach outside its folder once copied: an
    absolute path, a drive, or one through ``..`` (the copy keeps the reference, and each file
    goes to the same relative place)."""
    for el in root.iter():
        file = el.get("file")
        if file is None:
            continue
        parts = PurePosixPath(file.replace("\\", "/")).parts
        if file.startswith(("/", "\\")) or ".." in parts or (parts and ":" in parts[0]):
            raise AdoptError(f'cannot adopt {model_path.name}: <{el.tag} file="{file[:80]}">: a path out of the '
                             "model's folder; its files must lie in its folder, its Systems/ or Engines/, or the "
                             "jsbsim package's")


def _no_link(found: Path, file: str, tag: str, model_path: Path) -> Path:
    """``found`` unless it, or a folder on its way from the model's folder, is a link."""
    base, step = model_path.parent, found
    while step.is_relative_to(base) and step != base:
        if step.is_symlink():
            raise AdoptError(f'cannot adopt {model_path.name}: <{tag} file="{file[:80]}">: {str(step)!r} is a '
                             "link; a model's files are copied, never followed")
        step = step.parent
    return found


def _needed_files(model_path: Path, root: ET.Element, package_root: Path) -> tuple[dict[Path, Path], list[str]]:
    """Every file the model includes: source path -> path inside the new folder; and what is missing."""
    src = model_path.parent
    files: dict[Path, Path] = {}
    missing: list[str] = []
    for el in root:
        file = el.get("file")
        if not file:
            continue
        kind = "system" if el.tag in wiring_sections() else "other"
        found = find_file(file, src, kind, package_root if kind == "system" else None)
        if found is None:
            missing.append(f'<{el.tag} file="{file}">')
        else:
            files[_no_link(found, file, el.tag, model_path)] = _destination(found, src, "Systems")
    propulsion = root.find("propulsion")
    for el in (propulsion.iter() if propulsion is not None else ()):
        if el.tag in ("engine", "thruster") and el.get("file"):
            found = find_file(el.get("file", ""), src, "engine", package_root)
            if found is None:
                missing.append(f'<{el.tag} file="{el.get("file")}">')
            else:
                files[_no_link(found, el.get("file", ""), el.tag, model_path)] = _destination(found, src, "Engines")
    return files, missing


def wiring_sections() -> tuple[str, ...]:
    return ("system", "autopilot", "flight_control")


def _engine_tag(path: Path | None) -> str:
    """The engine file's root element (``piston_engine``...), or ``unknown``."""
    try:
        return ET.parse(path).getroot().tag if path is not None else "unknown"
    except (ET.ParseError, OSError):
        return "unknown"


def _full_deflection(comps: list, prop: str) -> tuple[float | None, str, str]:
    """The deflection [rad] at a normalised command of 1: the ``<range>`` of the
    ``aerosurface_scale`` that writes ``prop`` times its ``<gain>`` (JSBSim's default domain is
    -1..1, the one case read here), how it was found and the scale's input."""
    for c in writers(comps, prop):
        el = c.element
        rng = el.find("range") if el is not None and el.tag == "aerosurface_scale" else None
        if rng is None or el is None:
            continue
        domain = el.find("domain")
        try:
            lo, hi = float(rng.findtext("min", "nan")), float(rng.findtext("max", "nan"))
            gain = float(el.findtext("gain", "1"))
            unit = domain is None or (float(domain.findtext("min", "nan")),
                                      float(domain.findtext("max", "nan"))) == (-1.0, 1.0)
        except ValueError:
            continue
        full = max(abs(lo), abs(hi)) * abs(gain)
        if unit and math.isfinite(full) and full > 0:
            scaled = f" x its gain {gain:g}" if gain != 1 else ""
            return (full, f"the range of its aerosurface_scale {el.get('name', '?')!r}{scaled} ({c.where})",
                    el.findtext("input", ""))
    return None, "", ""


def find_surfaces(comps: list, found: Found) -> list[str]:
    """The surface position each wired command reaches; what is missing (empty: all found)."""
    missing = []
    axes = (("aileron", P.AP_AILERON_CMD.name), ("elevator", P.AP_ELEVATOR_CMD.name),
            ("rudder", P.RUDDER_ONLY[0].name))
    for axis, command in axes:
        if axis == "rudder" and command not in {w.split(" ")[0] for w in found.wired}:
            continue
        outs = sorted(p for p in reached(comps, command) if p.endswith("-pos-rad"))
        pick = next((p for p in PREFERRED[axis] if p in outs), None)
        pick = pick or next((p for p in outs if axis in p), None) or (outs[0] if outs else None)
        if pick is None:
            missing.append(f"no surface position in rad (an FCS output ending -pos-rad) reached from {command}")
            continue
        found.surfaces[axis] = pick
        others = [p for p in outs if p != pick]
        found.how[axis] = (f"{command} reaches {pick}" + (f" (also {', '.join(others)})" if others else ""))
        full, how, scale_input = _full_deflection(comps, pick)
        if full is not None:
            found.full_rad[axis] = full
            found.how[f"{axis}_full"] = how
            # a clip before the scale: the surface's stop is short of the scale's range
            bound, clip = command_bound(comps, scale_input, command)
            if bound < 1.0:
                found.stop_rad[axis] = full * bound
                found.how[f"{axis}_full"] += f"; {clip} before it: {full * bound:.4g} rad at its stop"
    return missing


def adopt(name: str, source: str, aircraft_dir: Path, package_root: Path, autopilot: Path) -> tuple[Path, Found]:
    """Copy and wire the model ``source`` into ``aircraft_dir/name`` (which must not exist).
    Returns the folder and what was found; raises :class:`AdoptError` (nothing written)."""
    dest = aircraft_dir / name
    model_path, lookup_root = source_model(source, package_root)
    check_references(model_path, parse_model(model_path))
    model = load_model(model_path, lookup_root)
    if model.missing:
        raise AdoptError(f"cannot adopt {model_path.name}: {'; '.join(model.missing)}")
    files, missing = _needed_files(model_path, model.root, lookup_root)
    if missing:
        raise AdoptError(f"cannot adopt {model_path.name}: no file for {', '.join(missing)}")
    comps = model.components()
    wires, problems = wiring.plan(comps, len(model.engines))
    if problems:
        raise AdoptError(f"cannot wire {model_path.name}: {'; '.join(problems)} (looked in its <system>, "
                         "<autopilot> and <flight_control> files for the components that read the pilot commands)")
    found = Found(wired=[f"{w.autopilot} {w.pilot}" for w in wires], wires=wires)
    for el in model.engines:
        path = find_file(el.get("file", ""), model_path.parent, "engine", lookup_root)
        tag = _engine_tag(path)
        found.engine_tags.append(tag)
        found.engines.append((el.get("file", ""), ENGINE_KINDS.get(tag, tag)))
    found.levers = find_levers(model.root, model_path.parent, lookup_root, [k for _, k in found.engines])
    bad = [f"{f} ({k})" for f, k in found.engines if k not in ENGINE_KINDS.values()]
    if bad:
        raise AdoptError(f"cannot adopt {model_path.name}: engines of a kind the harness cannot start: "
                         f"{', '.join(bad)} (looked for {', '.join(sorted(ENGINE_KINDS))})")

    drivers = engine_files.thruster_drivers(model.engines, model_path.parent, lookup_root)
    tmp = aircraft_dir / f".{name}.adopting"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        (tmp / "Systems").mkdir(parents=True)
        text = model_path.read_text(encoding="utf-8")
        renames = wiring.flightgear_renames(comps, wires, len(model.engines))
        found.flightgear = sorted({v: f"/{k.lstrip('/')} -> {v}" for k, v in reversed(renames.items())}.values())
        text, n = wiring.redirect(text, wires, renames)
        found.redirected += n
        text, found.outputs = wiring.without_outputs(text)
        included = wiring.include(text)
        if included is None:
            raise AdoptError(f"cannot wire {model_path.name}: it has no <system>, <autopilot> or <flight_control>")
        (tmp / f"{name}.xml").write_text(included, encoding="utf-8")
        fcs_files = {find_file(s.get("file", ""), model_path.parent, "system", lookup_root)
                     for s in model.root if s.tag in wiring_sections() and s.get("file")}
        for src, rel in files.items():
            out = _inside(tmp, rel)
            out.parent.mkdir(parents=True, exist_ok=True)
            if src in fcs_files:
                sub, n = wiring.redirect(src.read_text(encoding="utf-8"), wires, renames)
                found.redirected += n
                out.write_text(sub, encoding="utf-8")
            elif rel.parts[0] == "Engines":
                sub, notes = engine_files.mended_copy(src, drivers)
                found.mended += notes
                out.write_text(sub, encoding="utf-8")
            else:
                shutil.copyfile(src, out)
        shutil.copyfile(autopilot, tmp / "Systems" / autopilot.name)
        (tmp / "Systems" / f"{wiring.WIRING_FILE}.xml").write_text(
            wiring.wiring_xml(wires, name, source), encoding="utf-8")
        wired = load_model(tmp / f"{name}.xml")
        surface_problems = find_surfaces(wired.components(), found)  # the autopilot writes no -pos-rad
        if surface_problems:
            raise AdoptError(f"cannot wire {model_path.name}: {'; '.join(surface_problems)}")
        own = [c for c in wired.components()
               if c.where not in (f"Systems/{autopilot.name}", f"Systems/{wiring.WIRING_FILE}.xml")]
        leftover = [w.pilot for w in wires for c in own if canonical(w.pilot) in c.reads
                    and not {w.summed, canonical(w.pilot)} & c.writes]  # a pass-through keeps the pilot's
        if leftover:
            raise AdoptError(f"cannot wire {model_path.name}: still read unsummed: {', '.join(sorted(set(leftover)))}")
        if dest.exists():
            raise AdoptError(f"NAME: aircraft/{name} exists already (choose another name or remove it)")
        tmp.rename(dest)
    except UnicodeDecodeError as err:
        raise AdoptError(f"cannot adopt {model_path.name}: a file it includes is not UTF-8 ({err.reason})") from None
    except OSError as err:
        raise AdoptError(f"cannot write {str(err.filename or tmp)!r} ({err.strerror or err})") from None
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return dest, found


def _inside(folder: Path, rel: Path) -> Path:
    """``folder / rel``, asserted inside ``folder`` once resolved (every write of an adoption)."""
    out = folder / rel
    if not out.resolve().is_relative_to(folder.resolve()):
        raise AdoptError(f"cannot adopt: {rel.as_posix()!r} would be written outside the new aircraft's folder")
    return out


def _header(model: Path) -> tuple[str, list[str]]:
    """The model's one-line description and its sources, from its ``<fileheader>``."""
    try:
        root = ET.parse(model).getroot()
    except (ET.ParseError, OSError):
        return "", []
    head = root.find("fileheader")
    if head is None:
        return "", []
    desc = " ".join((head.findtext("description") or "")[:100_000].split())
    if len(desc) > DESCRIPTION_CHARS:  # one line of `aapf-aircraft list`, not the model's manual
        desc = desc[:DESCRIPTION_CHARS - 3].rstrip() + "..."
    sources = [", ".join(r.get(k, "") for k in ("author", "title", "date") if r.get(k))
               for r in head.findall("reference")]
    author = " ".join((head.findtext("author") or "").split())
    return desc, ([f"JSBSim model by {author}"] if author else []) + [s for s in sources if s]


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def declaration_text(name: str, source: str, folder: Path, found: Found, autopilot_rel: str) -> str:
    """The ``aircraft.yaml`` of an adopted model, each found value with a comment saying how."""
    desc, sources = _header(folder / f"{name}.xml")
    rudder = "rudder" in found.surfaces
    lines = [
        f"# Written by `aapf-aircraft new {name} --from {source}` (harness/airframes/adopt.py); schema:",
        "# docs/aircraft.md, \"aircraft.yaml\". Each value says how it was found in the model.",
        f"name: {name}",
        f"description: {_q((desc.rstrip('.') or name) + f'; adopted from {source}')}",
        "sources:",
        *[f"  - {_q(s)}" for s in (sources or [f"JSBSim model {source}"])],
        "trim:",
        ("  # a rudder was found (the autopilot's rudder command reaches it): JSBSim's full trim zeroes all six axes"
         if rudder else "  # no rudder found: JSBSim's full trim cannot zero the yaw axis, so the longitudinal trim"),
        f"  mode: {'full' if rudder else 'longitudinal'}",
        "  propeller_torque: none",
    ]
    for axis in ("aileron", "elevator"):
        if axis in found.full_rad:
            lines.append(f"  {axis}_full_rad: {found.full_rad[axis]:.4g}   # {found.how[f'{axis}_full']}")
    lines.append("surfaces:   # the FCS outputs in rad that the autopilot's commands reach (through the wiring)")
    for axis in ("aileron", "elevator", "rudder"):
        if axis in found.surfaces:
            lines.append(f"  {axis}_pos: {found.surfaces[axis]}   # {found.how[axis]}")
    if not rudder:
        lines.append("  rudder_pos: null   # fcs/rudder-cmd-norm is read by no component: no rudder")
    return "\n".join(lines) + "\n" + propulsion_block(found) + autopilot_block(found, autopilot_rel)


def propulsion_block(found: Found, blade_deg: float | None = None, fine_because: str = "") -> str:
    """The ``propulsion:`` section: each engine's kind from its file, how to start them, and the
    levers the model has (a governed propeller's blade at ``blade_deg``, once measured)."""
    kinds = [k for _, k in found.engines]
    files = "; ".join(f"engine {i}: {xml_name(f)} is a <{tag}>"
                      for i, ((f, _), tag) in enumerate(zip(found.engines, found.engine_tags, strict=True)))
    electric = set(kinds) == {"electric"}
    start = ("{method: spin_up}   # electric motors only: spun up at throttle 0.5 with the airframe frozen"
             if electric else "{method: set_running}   # not electric: started by JSBSim's propulsion/set-running")
    return "\n".join(["propulsion:", f"  # found in the model's <propulsion>: {files}",
                      f"  engines: [{', '.join(kinds)}]", f"  start: {start}",
                      *levers_block(found.levers, blade_deg, fine_because), ""])


def autopilot_block(found: Found, autopilot_rel: str, qbar_ref_pa: float | None = None, how_qbar: str = "") -> str:
    """The ``autopilot:`` section: the generic autopilot's file and the settings found in the
    model (full deflections, the rudder switch) and, once the envelope is known, the dynamic
    pressure its gains are given at."""
    lines = ["autopilot:",
             f"  # the generic autopilot (a copy of {GENERIC_AUTOPILOT.as_posix()}: `aapf-aircraft check` compares),",
             "  # wired by Systems/aapf_wiring.xml: " + "; ".join(f"{a} summed into {p}" for a, p in
                                                              (w.split(" ") for w in found.wired)),
             f"  file: {autopilot_rel}",
             "  settings:   # written after the model loads, before the trim (`aapf-aircraft tune` adds the gains)"]
    for axis in ("aileron", "elevator", "rudder"):
        if axis in found.full_rad:
            lines.append(f"    aapf/{axis}-full-rad: {found.full_rad[axis]:.4g}   # {found.how[f'{axis}_full']}")
        elif axis in found.surfaces:
            lines.append(f"    # aapf/{axis}-full-rad: not found (no aerosurface_scale of domain -1..1 writes "
                         f"{found.surfaces[axis]}): the autopilot's default")
    lines.append(f"    aapf/has-rudder: {1 if 'rudder' in found.surfaces else 0}   # "
                 + ("the rudder command reaches the rudder: yaw damper and turn coordinator on"
                    if "rudder" in found.surfaces else "no rudder: the rudder output stays 0"))
    if qbar_ref_pa is not None:
        lines.append(f"    aapf/qbar-ref-pa: {qbar_ref_pa:.4g}   # {how_qbar}")
    lines += flightgear_lines(found)
    return "\n".join(lines) + "\n"


def flightgear_lines(found: Found) -> list[str]:
    """Comments of the ``autopilot:`` section on what the model reads of FlightGear's tree."""
    lines = []
    if found.flightgear:
        lines.append("  # FlightGear's properties the model reads, read as JSBSim's (Systems/aapf_wiring.xml's "
                     "redirection): " + "; ".join(found.flightgear))
    if found.defaults:
        lines.append("  # read by the model, set only by FlightGear, declared 0 (FlightGear's unset value) in "
                     "Systems/aapf_wiring.xml: " + ", ".join(found.defaults))
    return lines



def isa_density_kgpm3(altitude_m: float) -> float:
    """ISA troposphere density [kg/m^3] at geopotential ``altitude_m`` (ISO 2533)."""
    return 1.225 * (1.0 - 2.25577e-5 * altitude_m) ** 4.25588


def qbar_reference(cruise_mps: float, altitude_m: float) -> tuple[float, str]:
    """The dynamic pressure [Pa] the generic autopilot's gains are given at: the cruise's."""
    q = 0.5 * isa_density_kgpm3(altitude_m) * cruise_mps ** 2
    return q, f"the cruise's dynamic pressure, 0.5 rho({altitude_m:g} m) {cruise_mps:.3g}^2 (ISA)"
