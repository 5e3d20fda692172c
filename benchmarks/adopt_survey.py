"""Which models of the jsbsim package ``aapf-aircraft new`` adopts, and whether each runs wired.

Run: ``.venv/bin/python benchmarks/adopt_survey.py [--markdown]`` (a few seconds). For every
model folder of the package's ``aircraft/`` it runs :func:`harness.airframes.adopt.adopt` (the
copy and the wiring of ``new``, without the envelope's trims) into a temporary folder, then
loads the adopted copy in JSBSim and runs it 1 s with the generic autopilot engaged (no trim:
that it loads and runs, not that it flies well); a copy that fails there is run as shipped
too, so a failure of the model itself (a property only FlightGear provides) is told from one
of the wiring. Prints one row per model and the counts.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

import jsbsim

from harness.airframes.adopt import GENERIC_AUTOPILOT, AdoptError, adopt
from harness.backends.capture import _captured_stdout
from harness.backends.jsbsim import package_root

ROOT = Path(__file__).resolve().parent.parent


def _flies(root: Path, model: str, engage: bool) -> str:
    """'' if the model loads and runs 1 s from 150 ft/s at 5000 ft; else JSBSim's complaint."""
    fdm = jsbsim.FGFDMExec(str(root), None)
    fdm.set_debug_level(0)
    try:
        with _captured_stdout():  # the models' own notes (obsolete keys, ...)
            loaded = fdm.load_model(model)
        if not loaded:
            return "does not load"
        fdm["ic/vt-fps"], fdm["ic/h-sl-ft"] = 150.0, 5000.0
        fdm.run_ic()
        if engage:
            fdm["aapf/engage"] = 1.0
        for _ in range(120):
            fdm.run()
    except Exception as err:  # JSBSim's own errors: a missing property, a bad table
        return " ".join(str(err).split())[:90]
    return ""


def survey() -> list[tuple[str, str, str]]:
    """(model, result, detail) per model of the package: adopted / refused / own failure / wiring failure."""
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    pkg = package_root()
    models = sorted(p.name for p in (pkg / "aircraft").iterdir() if (p / f"{p.name}.xml").is_file())
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "aircraft").mkdir()
        for i, model in enumerate(models):
            name = f"m{i}"
            try:
                _, found = adopt(name, f"jsbsim:{model}", Path(tmp) / "aircraft", pkg, ROOT / GENERIC_AUTOPILOT)
            except AdoptError as err:
                rows.append((model, "refused", str(err).split(": ", 1)[-1].split(" (looked")[0]))
                continue
            wired = _flies(Path(tmp), name, engage=True)
            if not wired:
                kinds = "+".join(sorted({k for _, k in found.engines}))
                rows.append((model, "adopted, runs", f"{len(found.engines)} {kinds}, "
                             f"{'rudder' if 'rudder' in found.surfaces else 'no rudder'}"))
            elif _flies(pkg, model, engage=False):
                rows.append((model, "fails as shipped too", wired))
            else:
                rows.append((model, "fails wired only", wired))
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--markdown", action="store_true", help="print a markdown table")
    args = p.parse_args()
    rows = survey()
    if args.markdown:
        print("| model | result | detail |\n|---|---|---|")
        for row in rows:
            print("| " + " | ".join(row) + " |")
    else:
        width = max(len(m) for m, _, _ in rows)
        for model, result, detail in rows:
            print(f"{model:<{width}}  {result:<20}  {detail}")
    counts: dict[str, int] = {}
    for _, result, _ in rows:
        counts[result] = counts.get(result, 0) + 1
    print(f"{len(rows)} models: " + ", ".join(f"{n} {r}" for r, n in sorted(counts.items(), key=lambda kv: -kv[1])))


if __name__ == "__main__":
    main()
