"""The generic autopilot (``aircraft/common/generic_autopilot.xml``) as files: where its canonical
copy is, the properties it declares with their defaults, and a copy of an aircraft that flies it
instead of its own autopilot (what benchmarks/generic_autopilot.py measures against the shipped
autopilots). Reads and writes XML and YAML text only (no JSBSim).

An aircraft that uses it holds a byte-identical copy at ``aircraft/<name>/Systems/generic_autopilot.xml``
(JSBSim finds ``<system file="generic_autopilot"/>`` there), declares
``autopilot: {file: Systems/generic_autopilot.xml, settings: {...}}`` and its FCS sums the
``aapf/*-cmd-norm`` commands into its surfaces and every engine's throttle (docs/aircraft_design.md,
"The generic autopilot").
"""

from __future__ import annotations

import re
import shutil
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import yaml

from harness.core.aircraft import load_aircraft, project_root, replace_section

STEM = "generic_autopilot"
SYSTEM_FILE = f"Systems/{STEM}.xml"  # in an aircraft folder, as autopilot.file names it


def canonical_path(root: Path | None = None) -> Path:
    """The canonical copy, ``<root>/aircraft/common/generic_autopilot.xml``."""
    return (project_root() if root is None else Path(root)) / "aircraft" / "common" / f"{STEM}.xml"


def declared_defaults(path: Path | None = None) -> dict[str, float]:
    """Every top-level ``<property value=...>`` of the file (default: the canonical copy), in file
    order: the interface, the airframe description, the gains and limits with their defaults."""
    root = ET.parse(canonical_path() if path is None else path).getroot()
    return {(e.text or "").strip(): float(e.get("value", "0")) for e in root.findall("property")}


def copy_is_current(folder: Path, root: Path | None = None) -> bool:
    """Whether ``folder/Systems/generic_autopilot.xml`` is byte-identical to the canonical copy."""
    copy = Path(folder) / SYSTEM_FILE
    return copy.is_file() and copy.read_bytes() == canonical_path(root).read_bytes()


def _swap_include(model_xml: str, own_stem: str) -> str:
    pattern = re.compile(r'<system\s+file="' + re.escape(own_stem) + r'"\s*/>')
    if not pattern.search(model_xml):
        raise ValueError(f"model includes no <system file=\"{own_stem}\"/> to replace")
    return pattern.sub(f'<system file="{STEM}"/>', model_xml, count=1)


def copy_with_generic_autopilot(name: str, dest_root: Path, settings: Mapping[str, float],
                                src_root: Path | None = None) -> Path:
    """Copy aircraft ``name`` from ``src_root`` (default the project) into
    ``dest_root/aircraft/name`` flying the generic autopilot instead of its own: the model's
    ``<system file=...>`` of its autopilot replaced by ``generic_autopilot``, the canonical file
    copied into its Systems/, and its declaration's ``autopilot`` section rewritten to the
    generic file with ``settings`` and those of its tunables the generic file declares.
    The FCS is kept: it must already sum the aapf/*-cmd-norm commands (the shipped aircraft do).
    Returns the copy's folder."""
    src_root = project_root() if src_root is None else Path(src_root)
    spec = load_aircraft(name, src_root)
    known = declared_defaults(canonical_path(src_root))
    unknown = sorted(set(settings) - set(known))
    if unknown:  # refused before anything is written
        raise ValueError(f"settings: the generic autopilot declares no {unknown[0]!r}")
    src, dest = src_root / "aircraft" / name, Path(dest_root) / "aircraft" / name
    shutil.copytree(src, dest, dirs_exist_ok=True)
    common = Path(dest_root) / "aircraft" / "common"
    common.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(canonical_path(src_root), common / f"{STEM}.xml")
    shutil.copyfile(canonical_path(src_root), dest / SYSTEM_FILE)
    model = dest / f"{name}.xml"
    model.write_text(_swap_include(model.read_text(encoding="utf-8"), Path(spec.autopilot.file).stem),
                     encoding="utf-8")
    tunable = {k: v.model_dump() for k, v in spec.autopilot.tunable.items() if k in known}
    section = {"autopilot": {"file": SYSTEM_FILE, "tunable": tunable,
                             "settings": {k: float(v) for k, v in settings.items()}}}
    replace_section(name, "autopilot", yaml.safe_dump(section, sort_keys=False, width=200), Path(dest_root))
    return dest


__all__ = ["STEM", "SYSTEM_FILE", "canonical_path", "copy_is_current",
           "copy_with_generic_autopilot", "declared_defaults"]
