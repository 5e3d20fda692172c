"""Where the aircraft models live (``<project root>/aircraft/<name>/<name>.xml``)."""

from __future__ import annotations

import os
from pathlib import Path


def project_root() -> Path:
    """The JSBSim root folder: ``$AAPF_ROOT`` if set, else the folder above ``harness``."""
    env = os.environ.get("AAPF_ROOT")
    return Path(env) if env else Path(__file__).resolve().parent.parent


def aircraft_file(name: str, root: Path | None = None) -> Path:
    root = project_root() if root is None else root
    return root / "aircraft" / name / f"{name}.xml"


def aircraft_exists(name: str, root: Path | None = None) -> bool:
    return bool(name) and "/" not in name and aircraft_file(name, root).is_file()
