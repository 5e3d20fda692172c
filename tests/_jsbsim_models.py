"""Aircraft folders built in a temporary project root for the tests: a model shipped in the
jsbsim package (J3Cub: a piston Continental A-65) copied under its own name with a stub
autopilot (the ``aapf/*`` properties the adapter writes, no control law: enough to start the
engines and trim), and a shipped aircraft copied with a changed declaration."""

from __future__ import annotations

import shutil
from pathlib import Path

import jsbsim  # the tests may; the harness imports it in harness/backends/jsbsim.py only

ROOT = Path(__file__).resolve().parent.parent
PACKAGE_AIRCRAFT = Path(jsbsim.__file__).parent / "aircraft"

STUB_AUTOPILOT = """<?xml version="1.0"?>
<system name="stub autopilot">
  <property value="0">aapf/engage</property>
  <property value="0">aapf/heading-setpoint-deg</property>
  <property value="0">aapf/pitch-setpoint-deg</property>
  <property value="25">aapf/airspeed-setpoint-mps</property>
  <property value="30">aapf/roll-limit-deg</property>
  <property value="15">aapf/pitch-limit-deg</property>
  <property value="20">aapf/airspeed-min-mps</property>
  <property value="40">aapf/airspeed-max-mps</property>
</system>
"""

CUB_YAML = """name: {name}
trim: {{mode: full}}
surfaces: {{aileron_pos: fcs/left-aileron-pos-rad, elevator_pos: fcs/elevator-pos-rad, rudder_pos: fcs/rudder-pos-rad}}
autopilot: {{file: Systems/stub_autopilot.xml}}
{propulsion}
"""

SECOND_ENGINE = """  <engine file="Continental A-65-8">
    <feed> {feed} </feed>
    <thruster file="CM7445 MCCauley">
     <location unit="IN"> <x> -68.90 </x> <y> 40.0 </y> <z> -24.41 </z> </location>
     <orient unit="DEG"> <pitch> 0.00 </pitch> <roll> 0.00 </roll> <yaw> 0.00 </yaw> </orient>
     <sense> 1 </sense>
    </thruster>
  </engine>
"""


def cub(root: Path, propulsion: str = "propulsion: {engines: [piston], start: {method: set_running}}",
        name: str = "j3cub", second_engine_feed: int | None = None) -> Path:
    """The jsbsim package's J3Cub as ``<root>/aircraft/<name>/`` with the stub autopilot and
    the declaration's ``propulsion`` text; ``second_engine_feed``: add a second engine fed from
    that tank (a tank that does not exist starves it)."""
    folder = root / "aircraft" / name
    shutil.copytree(PACKAGE_AIRCRAFT / "J3Cub", folder)
    model = (folder / "J3Cub.xml").read_text(encoding="utf-8")
    (folder / "J3Cub.xml").unlink()
    model = model.replace('<system file="Conventional Controls.xml"/>',
                          '<system file="Conventional Controls.xml"/>\n <system file="stub_autopilot"/>')
    if second_engine_feed is not None:
        model = model.replace("  <tank type=", SECOND_ENGINE.format(feed=second_engine_feed) + "\n  <tank type=", 1)
    (folder / f"{name}.xml").write_text(model, encoding="utf-8")
    (folder / "Systems" / "stub_autopilot.xml").write_text(STUB_AUTOPILOT, encoding="utf-8")
    (folder / "aircraft.yaml").write_text(CUB_YAML.format(name=name, propulsion=propulsion), encoding="utf-8")
    return folder


def shipped_copy(root: Path, name: str, extra_yaml: str = "") -> Path:
    """``aircraft/<name>`` of the project copied into ``root`` with ``extra_yaml`` appended to
    its declaration."""
    folder = root / "aircraft" / name
    shutil.copytree(ROOT / "aircraft" / name, folder)
    if extra_yaml:
        decl = folder / "aircraft.yaml"
        decl.write_text(decl.read_text(encoding="utf-8") + extra_yaml, encoding="utf-8")
    return folder
