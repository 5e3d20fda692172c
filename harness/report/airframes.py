"""The airframes survey's page: which of the jsbsim package's models the harness adopts, tunes,
checks and flies, as a pure function of the survey's measured rows.

``benchmarks/adopt_survey.py`` (``make airframes``) runs every model through ``aapf-aircraft new``,
``tune``, ``check`` and a flight of ``scenarios/lateral.yaml`` and writes one :class:`Row` per
model to ``airframes.csv``; :func:`render` turns the rows into ``docs/reproduction/airframes.md``.
Every sentence of the page comes from a rule here (:func:`goal_sentence`, :func:`count_lines`),
each tested with the opposite data.

The class (:func:`classify`) comes from the model's XML (:func:`read_facts`: its engines, their
thrusters, buoyancy, wing area) and, for a jet, from whether it trims in the class's range:

1. no ``<engine>``: refused (a glider, a balloon, a store: nothing for the airspeed hold's throttle);
2. a rocket engine: refused (thrust for seconds, no level cruise);
3. buoyant gas cells: refused (an airship: lift from buoyancy, not from airspeed);
4. a rotor thruster: refused (a rotorcraft: no fixed wing to bank);
5. no wing area: refused (a multirotor or an object: the harness steers by banking a wing);
5a. landing gear pitched 60 deg or more from the body's axes: refused (a tail-sitter VTOL, which
   rests, takes off and lands on its tail; the Pogo's <contact> <orientation> pitch -80 deg);
6. every thruster a propeller: **targeted** (the class the harness is built for: propeller
   aircraft flying level between about 10 and 100 m/s); its not trimming is a failure to fix;
7. otherwise (turbine thrust without a propeller, a jet): targeted when ``new`` finds it trims
   level with its lowest speed at or below :data:`CLASS_TOP_MPS` (its level flight reaches into
   the class), else refused (a jet flies faster than the class, where the scenarios' 30 deg bank
   limit turns over kilometres and a turbine's spool lag rules the airspeed hold).
"""

from __future__ import annotations

import csv
import dataclasses
import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

CLASS_TOP_MPS = 100.0
"""The top of the targeted class's speeds: a jet whose lowest level speed lies above it is refused."""
TRACKING_RMS_M = 5.0
"""A flight tracks when its regime is ``tracking`` and its RMS 3-D error is at most this."""
GOAL_FRACTION = 0.8
"""The share of the targeted models that should track."""
TARGETED, REFUSED = "targeted", "refused"


@dataclass(frozen=True)
class Facts:
    """What the class rule reads from a model: each engine's kind (its file's root element) and
    thruster (``propeller``, ``direct``, ``nozzle``, ``rotor``), buoyancy, the wing area [m^2]."""

    engines: tuple[str, ...] = ()
    thrusters: tuple[str, ...] = ()
    buoyant: bool = False
    wing_area_m2: float = 0.0
    gear_pitch_deg: float = 0.0  # the largest |pitch| of a ground contact's <orientation>


FT2_TO_M2 = 0.09290304


def _xml(name: str) -> str:
    return name if name.endswith(".xml") else f"{name}.xml"


def _root_tag(model_dir: Path, package: Path, name: str) -> str:
    for place in (model_dir / "Engines" / _xml(name), model_dir / _xml(name), package / "engine" / _xml(name)):
        if place.is_file():
            try:
                return ET.parse(place).getroot().tag
            except ET.ParseError:
                return "unreadable"
    return "missing"


def read_facts(model_xml: Path, package: Path) -> Facts:
    """The :class:`Facts` of the JSBSim model ``model_xml``, its engine and thruster files looked
    up where JSBSim looks (``Engines/`` and the folder beside the model, then ``package/engine/``)."""
    model_dir = model_xml.parent
    root = ET.parse(model_xml).getroot()
    prop = root.find("propulsion")
    if prop is not None and prop.get("file"):
        prop = ET.parse(model_dir / _xml(prop.get("file", ""))).getroot()
    kinds, thrusters = [], []
    for engine in ([] if prop is None else prop.findall("engine")):
        kinds.append(_root_tag(model_dir, package, engine.get("file", "")).removesuffix("_engine"))
        thruster = engine.find("thruster")
        thrusters.append("none" if thruster is None else _root_tag(model_dir, package, thruster.get("file", "")))
    area = root.find("metrics/wingarea")
    try:
        value = float((area.text or "0").strip()) if area is not None else 0.0
    except ValueError:
        value = 0.0
    unit = (area.get("unit") or "FT2").upper() if area is not None else "FT2"
    return Facts(tuple(kinds), tuple(thrusters), root.find("buoyant_forces") is not None,
                 value if unit == "M2" else value * FT2_TO_M2, _gear_pitch_deg(root))


TAIL_SITTER_DEG = 60.0
"""A ground contact pitched this far from the body's axes holds the aircraft on its tail."""


def _gear_pitch_deg(root: ET.Element) -> float:
    """The largest |pitch| [deg] of a ``<contact>``'s ``<orientation>`` (0: none oriented)."""
    worst = 0.0
    for orientation in (c.find("orientation") for c in root.iter("contact")):
        pitch = orientation.find("pitch") if orientation is not None else None
        if orientation is None or pitch is None:
            continue
        try:
            value = abs(float((pitch.text or "0").strip()))
        except ValueError:
            continue
        unit = (orientation.get("unit") or "RAD").upper()  # JSBSim's unit where none is given
        worst = max(worst, value if unit == "DEG" else math.degrees(value))
    return worst


def classify(facts: Facts, lowest_level_mps: float | None = None) -> tuple[str, str]:
    """``(class, reason)`` by the rule of the module docstring; ``lowest_level_mps``: the lowest
    level speed ``new`` found (None: none found, or not yet run), read for a jet only."""
    if not facts.engines:
        return REFUSED, "no engine: a glider, balloon or store has nothing for the airspeed hold's throttle"
    if "rocket" in facts.engines:
        return REFUSED, "rocket engine: thrust for seconds, no level cruise to hold"
    if facts.buoyant:
        return REFUSED, "airship: lift from buoyancy, not from airspeed"
    if "rotor" in facts.thrusters:
        return REFUSED, "rotorcraft: no fixed wing to bank"
    if facts.wing_area_m2 <= 0.0:
        return REFUSED, "no wing area: a multirotor or an object, not a wing the harness can bank"
    if facts.gear_pitch_deg >= TAIL_SITTER_DEG:
        return REFUSED, (f"tail-sitter VTOL: its landing gear is pitched {facts.gear_pitch_deg:.0f} deg, it rests, "
                         "takes off and lands on its tail")
    if all(t == "propeller" for t in facts.thrusters):
        return TARGETED, "propeller aircraft"
    what = "jet" if "turbine" in facts.engines else "thrust without a propeller"
    if lowest_level_mps is not None and lowest_level_mps <= CLASS_TOP_MPS:
        return TARGETED, f"{what}, trims level from {lowest_level_mps:.1f} m/s"
    return REFUSED, f"{what}: trims level nowhere at or below {CLASS_TOP_MPS:g} m/s"


def needs_trim(facts: Facts) -> bool:
    """Whether the class of a model with ``facts`` waits for ``new``'s envelope (a jet)."""
    first, _ = classify(facts, None)
    return first == REFUSED and classify(facts, 0.0)[0] == TARGETED


@dataclass(frozen=True)
class Row:
    """One model's survey: its class, each step's outcome ('yes', 'no', '' not run) and the first
    line of each failing step's error; the flight's regime and RMS 3-D error [m]."""

    model: str
    klass: str
    class_reason: str
    adopted: str = ""
    envelope: str = ""
    tuned: str = ""
    flyable: str = ""
    regime: str = ""
    rms_3d_m: str = ""
    failed_step: str = ""
    reason: str = ""
    seconds: str = ""


COLUMNS = tuple(f.name for f in dataclasses.fields(Row))


def tracks(row: Row) -> bool:
    """The tracking rule: regime ``tracking`` and RMS 3-D at most :data:`TRACKING_RMS_M`."""
    try:
        rms = float(row.rms_3d_m)
    except ValueError:
        return False
    return row.regime == "tracking" and rms <= TRACKING_RMS_M


def read_rows(path: Path) -> list[Row]:
    """The rows of a survey CSV (none if it does not exist); a row with other columns is skipped."""
    if not path.is_file():
        return []
    with path.open(newline="", encoding="utf-8") as f:
        return [Row(**{k: r[k] or "" for k in COLUMNS}) for r in csv.DictReader(f) if set(COLUMNS) <= set(r)]


def append_row(path: Path, row: Row) -> None:
    """Append ``row`` to the survey CSV (its header written first in a new file)."""
    new = not path.is_file() or path.stat().st_size == 0
    with path.open("a", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        if new:
            w.writerow(COLUMNS)
        w.writerow(dataclasses.astuple(row))


def goal_sentence(n_track: int, n_targeted: int, goal: float = GOAL_FRACTION) -> str:
    """The class goal, met or not, from the counts."""
    if n_targeted == 0:
        return f"No surveyed model is targeted; the goal is {goal:.0%} of the targeted models tracking."
    share = n_track / n_targeted
    verdict = "met" if share >= goal else "not met"
    return (f"{n_track} of {n_targeted} targeted models track ({share:.0%}); the goal is {goal:.0%}: "
            f"{verdict}.")


def count_lines(rows: Sequence[Row]) -> list[str]:
    """The step counts over the targeted models, one markdown table row per step."""
    t = [r for r in rows if r.klass == TARGETED]
    steps = (("`new` adopts", lambda r: r.adopted == "yes"),
             ("`new` finds an envelope", lambda r: bool(r.envelope)),
             ("`tune` writes gains", lambda r: r.tuned == "yes"),
             ("`check` says flyable", lambda r: r.flyable == "yes"),
             (f"lateral case tracks (regime tracking, RMS 3-D <= {TRACKING_RMS_M:g} m)", tracks))
    return [f"| {name} | {sum(1 for r in t if ok(r))} of {len(t)} |" for name, ok in steps]


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _row_line(r: Row) -> str:
    rms = f" {float(r.rms_3d_m):.3g} m" if r.rms_3d_m else ""
    flight = f"{r.regime}{rms}" if r.regime else ""
    why = f"{r.failed_step}: {r.reason}" if r.failed_step else ""
    return "| " + " | ".join(_cell(c) for c in (r.model, r.adopted, r.envelope, r.tuned, r.flyable, flight,
                                                "yes" if tracks(r) else "no", why)) + " |"


def render(rows: Iterable[Row], command: str = "make airframes") -> str:
    """The page, from the survey's rows alone."""
    rows = sorted(rows, key=lambda r: r.model.lower())
    targeted = [r for r in rows if r.klass == TARGETED]
    refused = [r for r in rows if r.klass != TARGETED]
    n_track = sum(1 for r in targeted if tracks(r))
    out = ["# The jsbsim package's models: adopted, tuned, checked, flown", "",
           f"Regenerate with `{command}` (`benchmarks/adopt_survey.py`); every row, count and sentence below comes "
           "from that command's rows (`airframes.csv` beside this page) by the rules of "
           "`harness/report/airframes.py`. Each model is adopted into a temporary folder with "
           "`aapf-aircraft new`, then `tune`, `check`, and `aapf-run scenarios/lateral.yaml --set "
           "controller.type=linear_pid --set speeds=adapt --set aircraft=NAME`; a flight tracks when its "
           f"regime is `tracking` and its RMS 3-D error at most {TRACKING_RMS_M:g} m.", "",
           "## The goal", "", goal_sentence(n_track, len(targeted)), "",
           "| step (targeted models) | passed |", "|---|---|", *count_lines(rows), "",
           f"{len(rows)} models surveyed: {len(targeted)} targeted, {len(refused)} refused by design.", "",
           "## Targeted models", "",
           "Propeller aircraft, and jets that trim level at or below "
           f"{CLASS_TOP_MPS:g} m/s (the class rule: `classify` of `harness/report/airframes.py`). A failing step "
           "gives the first line of the command's error.", "",
           "| model | adopted | envelope | tuned | flyable | lateral flight (regime, RMS 3-D) | tracks | "
           "first failure |", "|---|---|---|---|---|---|---|---|",
           *[_row_line(r) for r in targeted], "", "## Refused by design", "",
           "The class comes from the model (`read_facts`, `classify`), in this order: no `<engine>` (a glider, "
           "a balloon, a store), a rocket engine, buoyant gas cells (an airship), a rotor thruster (a rotorcraft), "
           "no wing area (a multirotor, an object): refused; every thruster a propeller: targeted; otherwise "
           "(turbine thrust without a propeller, a jet): targeted when `new` finds it trims level from "
           f"{CLASS_TOP_MPS:g} m/s or below, else refused.", "",
           "| model | reason |", "|---|---|", *[f"| {_cell(r.model)} | {_cell(r.class_reason)} |" for r in refused]]
    return "\n".join(out) + "\n"


def write_page(csv_path: Path, page: Path) -> None:
    """Write the page from the survey CSV."""
    page.write_text(render(read_rows(csv_path)), encoding="utf-8")
