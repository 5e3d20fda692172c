"""The airframes survey: every model of the jsbsim package through ``aapf-aircraft new``, ``tune``,
``check`` and a flight of the paper's lateral case, into ``docs/reproduction/airframes.md``.

Run: ``.venv/bin/python benchmarks/adopt_survey.py [--out docs/reproduction] [--workers 2]
[--models a,b] [--resume] [--timeout-s 600]`` (``make airframes``). Each model is adopted into a
temporary project root of its own (``AAPF_ROOT``: a copy of ``aircraft/`` and ``scenarios/``,
never the project's ``aircraft/``), each command a fresh process with a timeout, reported as such.
The flight: ``aapf-run scenarios/lateral.yaml --set controller.type=linear_pid --set speeds=adapt
--set aircraft=NAME``. A model the class rule refuses from its XML alone (harness/report/airframes.py)
is not run; a jet is run through ``new`` to see where it trims.

One row per model is appended to ``airframes.csv`` beside the page as it finishes (``--resume``
keeps the rows there and runs only the missing models; without it the models run are replaced);
progress goes to stderr; the page is written from the whole CSV at the end, and the survey's
cost (wall time, and the CPU time of its commands) is printed.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

import yaml

from harness.backends.jsbsim import package_root
from harness.report.airframes import (
    TARGETED,
    Row,
    append_row,
    classify,
    needs_trim,
    read_facts,
    read_rows,
    tracks,
    write_page,
)

ROOT = Path(__file__).resolve().parent.parent
CLI = {"aircraft": "import sys; from harness.cli.aircraft import main; sys.exit(main(sys.argv[1:]))",
       "run": "import sys; from harness.cli.run import main; sys.exit(main(sys.argv[1:]))"}


def first_line(stderr: str) -> str:
    """The error a command gave: a traceback's last line, else the first line that is not a note."""
    lines = [ln.strip() for ln in stderr.splitlines() if ln.strip()]
    if any(ln.startswith("Traceback") for ln in lines):
        return "traceback: " + lines[-1][:300]
    errors = [ln for ln in lines if ": note:" not in ln and not ln.startswith("note:")]
    return (errors or lines or ["(no message)"])[0][:300]


def _step(cmd: str, args: list[str], root: Path, timeout_s: float) -> tuple[int | None, str, str]:
    """(exit status or None on a timeout, stdout, the error's line) of one command in ``root``."""
    env = {**os.environ, "AAPF_ROOT": str(root), "JSBSIM_DEBUG": "0"}
    try:
        p = subprocess.run([sys.executable, "-c", CLI[cmd], *args], cwd=root, env=env, capture_output=True,
                           text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return None, "", f"timeout: no answer within {timeout_s:g} s"
    return p.returncode, p.stdout, first_line(p.stderr) if p.returncode else ""


def _name(model: str) -> str:
    return "s_" + re.sub(r"[^a-z0-9]", "_", model.lower())


def survey_model(model: str, timeout_s: float) -> Row:
    """One model's row: its class, then new, tune, check and the lateral flight, each with a timeout."""
    pkg = package_root()
    start = time.monotonic()
    try:
        facts = read_facts(pkg / "aircraft" / model / f"{model}.xml", pkg)
    except (OSError, ValueError) as err:  # ET.ParseError is a ValueError
        return Row(model, "refused", f"unreadable model: {err}"[:200])
    klass, why = classify(facts)
    if klass != TARGETED and not needs_trim(facts):
        return Row(model, klass, why)
    with tempfile.TemporaryDirectory(prefix="survey-") as tmp:
        root = Path(tmp)
        shutil.copytree(ROOT / "aircraft", root / "aircraft")
        shutil.copytree(ROOT / "scenarios", root / "scenarios")
        name = _name(model)
        fields: dict[str, str] = {}
        failures: list[tuple[str, str]] = []

        def failed(step: str, line: str) -> None:
            failures.append((step, line))

        rc, _, err = _step("aircraft", ["new", name, "--from", f"jsbsim:{model}"], root, timeout_s)
        folder = root / "aircraft" / name
        fields["adopted"] = "yes" if folder.is_dir() else "no"
        if rc != 0:
            failed("new", err)
        env = None
        if folder.is_dir():
            env = (yaml.safe_load((folder / "aircraft.yaml").read_text()) or {}).get("envelope")
        if env:
            fields["envelope"] = f"{env['min_level_mps']:.1f}-{env['max_level_mps']:.1f} m/s"
        klass, why = classify(facts, env["min_level_mps"] if env else None)
        if klass != TARGETED and rc is None:  # where a jet trims is unknown: its timeout counts as a failure
            klass, why = TARGETED, "jet, where it trims unknown (new timed out)"
        if klass != TARGETED or not folder.is_dir():
            return Row(model, klass, why, **fields, failed_step=failures[0][0] if failures else "",
                       reason=failures[0][1] if failures else "", seconds=f"{time.monotonic() - start:.0f}")
        rc, _, err = _step("aircraft", ["tune", name], root, timeout_s)
        fields["tuned"] = "yes" if rc == 0 else "no"
        if rc != 0:
            failed("tune", err)
        rc, _, err = _step("aircraft", ["check", name], root, timeout_s)
        fields["flyable"] = "yes" if rc == 0 else "no"
        if rc != 0:
            failed("check", err)
        out = root / "run"
        rc, _, err = _step("run", ["scenarios/lateral.yaml", "--set", "controller.type=linear_pid", "--set",
                                   "speeds=adapt", "--set", f"aircraft={name}", "--no-plots", "--quiet",
                                   "--out", str(out)], root, timeout_s)
        summary = out / "summary.json"
        if summary.is_file():
            s = json.loads(summary.read_text())
            fields["regime"] = str(s.get("regime") or s.get("status") or "")
            if s.get("rms_error_3d_m") is not None:
                fields["rms_3d_m"] = f"{float(s['rms_error_3d_m']):.4g}"
        if rc != 0:
            failed("flight", err)
        row = Row(model, klass, why, **fields, failed_step=failures[0][0] if failures else "",
                  reason=failures[0][1] if failures else "", seconds=f"{time.monotonic() - start:.0f}")
        if not failures and not tracks(row):
            row = Row(**{**row.__dict__, "failed_step": "flight",
                         "reason": f"regime {row.regime}, RMS 3-D {row.rms_3d_m} m"})
        return row


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=ROOT / "docs" / "reproduction", help="the page's folder")
    p.add_argument("--workers", type=int, default=2, help="models surveyed at once (default 2)")
    p.add_argument("--models", default="", help="a comma-separated subset of the package's models")
    p.add_argument("--resume", action="store_true", help="keep the rows already in airframes.csv, run the rest")
    p.add_argument("--timeout-s", type=float, default=600.0, help="each command's time limit (default 600 s)")
    args = p.parse_args(argv)
    if args.workers < 1:
        print(f"adopt_survey: --workers: must be at least 1, got {args.workers}", file=sys.stderr)
        return 2
    if not args.timeout_s > 0:
        print(f"adopt_survey: --timeout-s: must be above 0, got {args.timeout_s:g}", file=sys.stderr)
        return 2
    pkg = package_root()
    every = sorted(p.name for p in (pkg / "aircraft").iterdir() if (p / f"{p.name}.xml").is_file())
    asked = [m for m in args.models.split(",") if m] or every
    unknown = [m for m in asked if m not in every]
    if unknown:
        print(f"adopt_survey: --models: no model {unknown[0]!r} in the jsbsim package", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path, page = args.out / "airframes.csv", args.out / "airframes.md"
    kept = read_rows(csv_path)
    if args.resume:
        todo = [m for m in asked if m not in {r.model for r in kept}]
    else:
        todo, kept = asked, [r for r in kept if r.model not in asked]
    csv_path.unlink(missing_ok=True)
    for row in kept:
        append_row(csv_path, row)
    lock, done = threading.Lock(), [0]
    start = time.monotonic()
    print(f"adopt_survey: {len(todo)} models to survey ({len(kept)} rows kept), {args.workers} at once",
          file=sys.stderr)
    with ThreadPoolExecutor(args.workers) as pool:
        futures = {pool.submit(survey_model, m, args.timeout_s): m for m in todo}
        for fut in as_completed(futures):
            row = fut.result()
            with lock:
                append_row(csv_path, row)
                done[0] += 1
                flight = f", flight {row.regime}" + (f" {row.rms_3d_m} m" if row.rms_3d_m else "") if row.regime else ""
                fail = f", {row.failed_step}: {row.reason}" if row.failed_step else ""
                print(f"[{done[0]}/{len(todo)}] {row.model}: {row.klass}{flight}{fail} ({row.seconds or 0} s)",
                      file=sys.stderr, flush=True)
    write_page(csv_path, page)
    wall = time.monotonic() - start
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"adopt_survey: {len(todo)} models in {wall:.0f} s wall, {kids.ru_utime + kids.ru_stime:.0f} s CPU "
          f"of their commands, {args.workers} workers, {os.cpu_count()} cores; wrote {page} and {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
