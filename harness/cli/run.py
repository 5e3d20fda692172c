"""``aapf-run SCENARIO.yaml``: fly one scenario, write its data, figures and summary.

Exit codes: 0 ok; 1 the run diverged or an ``expect`` bound failed; 2 bad input; 130 Ctrl-C.

The output folder (default ``runs/<scenario name>``, or ``runs/<name>-<8 hex of the scenario
hash>`` when ``--set`` changes it) is refused if it holds files already, unless ``--force``;
the run is written into a temporary sibling folder renamed into place when complete, so a
folder holds one whole run or none (never a truncated CSV, never an earlier run's PNGs).
"""

from __future__ import annotations

import argparse
import gc
import math
import sys
import time
from pathlib import Path

from harness.cli import replay
from harness.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, OneLineParser, interruptible

PROG = "aapf-run"
PAPER_SCENARIOS = ("lateral", "longitudinal", "combined", "high_gain")
"""scenarios/<name>.yaml that fly the paper's own gains (tens of metres on this aircraft)."""
REPORT = "docs/reproduction/README.md"
NA_NOTE = ("n/a: not measurable in this run: a settling time whose error never settled in the band, "
           "or an overshoot with no gust change in the window")


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog=PROG, description="Fly an AAPF-PID position-tracking scenario on JSBSim.")
    p.add_argument("scenario", type=Path, nargs="?", help="scenario YAML file")
    p.add_argument("--list", dest="listing", choices=LISTINGS, default=None,
                   help="print the registered controllers, backends or aircraft, each with its summary, and exit")
    p.add_argument("--out", type=Path, default=None,
                   help="output folder (default runs/<scenario name>, or runs/<name>-<hash> with --set)")
    p.add_argument("--force", action="store_true", help="replace an output folder that holds files already")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario value by dotted path, e.g. controller.gamma=10 (repeatable)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--format", dest="fmt", choices=("csv", "parquet"), default="csv",
                   help="time series file: timeseries.csv (default) or timeseries.parquet (pyarrow)")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary table")
    replay.add_arguments(p)  # --acmi, --flightgear, --realtime (harness/cli/replay.py)
    return p


LISTINGS = ("controllers", "backends", "aircraft")


def listing(what: str) -> str:
    """``--list controllers|backends|aircraft``: one line each, name and summary, read from the
    registries and the aircraft declarations (a new one is listed with no other edit)."""
    if what == "aircraft":
        from harness.core.aircraft import AircraftError, aircraft_names, load_aircraft

        rows = []
        for name in aircraft_names():
            try:
                rows.append((name, load_aircraft(name).description))
            except AircraftError as err:
                rows.append((name, f"(bad declaration: {err})"))
    elif what == "controllers":
        from harness.controllers import controller_spec, controller_types

        rows = [(name, controller_spec(name).summary) for name in controller_types(adapters=True)]
    else:
        from harness.backends import backend_spec, backend_types

        rows = []
        for name in backend_types():
            spec = backend_spec(name)
            also = f" (also: {', '.join(spec.aliases)})" if spec.aliases else ""
            rows.append((name, spec.summary + also))
    width = max((len(n) for n, _ in rows), default=0)
    return "\n".join(f"{n:<{width}}  {text}".rstrip() for n, text in rows)


def table_keys() -> tuple[str, ...]:
    """The figures printed after a run (harness.metrics.names marks them)."""
    from harness.metrics.keys import console_keys

    return console_keys()


def _is_na(v) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))


def format_table(summary: dict) -> str:
    rows = [(k, summary[k]) for k in table_keys() if k in summary]
    width = max(len(k) for k, _ in rows) if rows else 10
    lines = [f"{'figure':<{width}}  value", f"{'-' * width}  ---------"]
    for k, v in rows:
        text = "n/a" if _is_na(v) else f"{v:.4g}"
        lines.append(f"{k:<{width}}  {text}")
    if any(_is_na(v) for _, v in rows):
        lines.append(NA_NOTE)
    return "\n".join(lines)


def status_words(result) -> str:
    """``ok``, ``diverged at 18.20 s: <cause>`` or ``expect failed: <bounds>``."""
    if result.divergence is not None:
        return f"diverged at {result.divergence.time_s:.2f} s: {result.divergence.cause}"
    failures = result.summary["expect_failures"]
    if failures:
        return "expect failed: " + "; ".join(failures)
    return "ok"


def paper_note(path: Path, scenario, regime: str = "tracking") -> str | None:
    """For a paper scenario flown with the paper's gains and not tracking: say that its regime
    is the measured result of those gains here, not a fault of the run.

    Decided from the scenario that flies (``scenario``, every ``--set`` applied): the note is
    printed when its controller and flight model are the file's own, whatever the overrides' spelling."""
    from harness.config import ScenarioError, load_scenario
    from harness.core.aircraft import project_root

    try:
        in_repo = path.resolve().parent == (project_root() / "scenarios").resolve()
    except OSError:
        return None
    if not in_repo or path.stem not in PAPER_SCENARIOS or regime == "tracking":
        return None
    try:
        own = load_scenario(path)
        if (own.controller, own.backend) != (scenario.controller, scenario.backend):
            return None
    except ScenarioError:
        return None
    return (f"note: this run is {regime} (docs/metrics.md, 'Regime'): the measured result of the paper's gains "
            f"on this aircraft, not a fault of the run; {REPORT} compares them with the paper, "
            f"and scenarios/tuned_{path.stem}.yaml flies the same case with gains tuned for it.")


def default_out(scenario, overrides: list[str]) -> Path:
    """runs/<name>; with --set, runs/<name>-<8 hex of the scenario hash> so variants do not collide."""
    name = scenario.name if not overrides else f"{scenario.name}-{scenario.hash()[:8]}"
    return Path("runs") / name


def main(argv: list[str] | None = None) -> int:
    t0 = time.perf_counter()
    # The start-up (imports, the configuration's models, the flight model) allocates much and
    # frees little: the collector is off until the flight starts (in _fly), which runs with it.
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if args.listing is not None:
            print(listing(args.listing))
            return EXIT_OK
        if args.scenario is None:
            parser.error("the following arguments are required: scenario (or --list controllers|backends|aircraft)")
        return interruptible(PROG, lambda: _with_plotter(args, t0, was_enabled))
    finally:
        if was_enabled:
            gc.enable()
        if argv is None:  # the command itself: what is left goes at the exit, whose collections
            gc.freeze()  # would otherwise walk every object of the start-up (about 70 M instructions)


def _with_plotter(args: argparse.Namespace, t0: float, gc_enabled: bool = True) -> int:
    """Fork the plotting process first (harness.outputs.background): matplotlib loads on the
    other core while this one reads the scenario, loads the model and flies."""
    args.gc_enabled = gc_enabled
    if args.no_plots:
        return _main(args, t0, None)
    # The plotting process needs numpy, pydantic and the scenario's models too: imported here,
    # before the fork, they are imported once for both (this process needs them next anyway).
    import harness.api  # noqa: F401
    from harness.outputs import background

    plotter = background.start()
    try:
        return _main(args, t0, plotter)
    finally:
        plotter.cancel()  # nothing to draw after bad input or an error; a no-op after finish()


def _csv_stream(folder: Path, fmt: str):
    """The CSV writer that works while the run flies (harness.outputs.stream), where it can."""
    from harness.outputs import stream

    return stream.CsvStream(folder / "timeseries.csv") if fmt == "csv" and stream.available() else None


class _Bar:
    """The progress bar on a terminal (tqdm, imported only then)."""

    def __init__(self, scenario) -> None:
        from tqdm import tqdm

        self._bar = tqdm(total=scenario.n_updates, unit="upd", desc=scenario.name, delay=0.5, leave=False,
                         file=sys.stderr)

    def progress(self, done: int, total: int) -> None:
        self._bar.update(done - self._bar.n)

    def close(self) -> None:
        self._bar.close()


def _progress_bar(scenario, quiet: bool) -> _Bar | None:
    """None with ``--quiet`` or when stderr is not a terminal: tqdm would draw nothing then."""
    try:
        tty = sys.stderr.isatty()
    except (AttributeError, ValueError):  # replaced or closed stderr
        tty = False
    return None if quiet or not tty else _Bar(scenario)


class _TooLong(Exception):
    """The run's arrays do not fit in memory (bad input: duration_s)."""


class _BadPolicy(Exception):
    """The run's policy module gave what cannot be flown (bad input: controller.module)."""


def _err(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr)


def _main(args: argparse.Namespace, t0: float, plotter) -> int:
    from harness.config import ScenarioError, load_scenario, parse_override
    from harness.outputs.owned import OutputRefused, claim_folder

    try:
        overrides = [parse_override(text) for text in args.overrides]
        notes: list[str] = []
        scenario = load_scenario(args.scenario, overrides, notes)
    except ScenarioError as err:
        _err(str(err))
        return EXIT_BAD_INPUT
    if scenario.followers and any(k == "controller" or k.startswith("controller.") for k, _ in overrides):
        notes.append("controller: a formation's followers fly their own controllers (set "
                     "followers.N.controller.KEY); the top-level controller is not flown")
    if (problem := replay.check(args, scenario)) is not None:
        _err(problem)
        return EXIT_BAD_INPUT
    for note in notes:  # e.g. the keys a controller.type switch dropped
        print(f"{PROG}: note: {note}", file=sys.stderr)
    out_dir = args.out if args.out is not None else default_out(scenario, args.overrides)
    try:
        # Claimed now, before anything flies: a second run into the folder is refused here.
        with claim_folder(out_dir, args.force) as claim:
            if scenario.followers:  # a formation: its own runner and outputs (harness/cli/formation.py)
                from harness.cli.formation import run_formation_cli

                if plotter is not None:
                    plotter.cancel()  # a formation draws its own figures
                return run_formation_cli(scenario, claim, plots=not args.no_plots, quiet=args.quiet,
                                         acmi=args.acmi)
            return _fly(args, t0, plotter, scenario, claim)
    except OutputRefused as err:
        _err(str(err))
        return EXIT_BAD_INPUT


def _fly(args: argparse.Namespace, t0: float, plotter, scenario, claim) -> int:
    from harness import api
    from harness.controllers.policy import PolicyError
    from harness.outputs.owned import shown

    out_dir, tmp = claim.final, claim.tmp
    bar = _progress_bar(scenario, args.quiet)
    progress = None if bar is None else bar.progress

    from harness.sim.loop import make_backend

    try:
        backend = make_backend(scenario)  # only loading the model here: its errors are bad input
    except (FileNotFoundError, ValueError, RuntimeError) as err:
        if bar is not None:
            bar.close()
        reason = " ".join(str(err).split())  # JSBSim's messages span lines; ours is one
        _err(f"aircraft: cannot load {scenario.aircraft!r}: {reason}")
        return EXIT_BAD_INPUT
    backend = replay.attach(backend, args)  # as it was unless --flightgear / --realtime
    try:
        if plotter is not None:  # drawn in forked processes while this one flies
            plotter.begin(scenario, tmp)
        stream = _csv_stream(tmp, args.fmt)
        if getattr(args, "gc_enabled", True):
            gc.enable()  # the flight and what follows with the collector, as they always ran
        try:
            try:
                with replay.streaming(args, lambda line: print(f"{PROG}: {line}", file=sys.stderr)):
                    result = api.run(scenario, backend=backend, progress=progress, log_sink=stream)
            except MemoryError:  # the log and the point's samples are allocated up front, for every update
                raise _TooLong from None
            except PolicyError as err:  # a policy module that cannot fly (controller.type: policy): bad input
                raise _BadPolicy(str(err)) from None
            finally:
                if bar is not None:
                    bar.close()
            if stream is None:
                paths = api.write(result, tmp, plots=False, fmt=args.fmt)
            else:
                from harness.outputs.files import write_summary

                summary_path = write_summary(result, tmp / "summary.json")  # while the writer finishes
                if stream.wait():  # timeseries.csv written as the run flew
                    paths = {"timeseries": stream.path, "summary": summary_path}
                else:  # the writer failed: written here, so its error is this command's
                    paths = api.write(result, tmp, plots=False, fmt=args.fmt)
        except BaseException:  # bad input, an error, Ctrl-C: the helpers stop before the folder goes
            if stream is not None:
                stream.cancel()
            if plotter is not None:
                plotter.cancel()
            raise
        if plotter is not None:
            paths.update(plotter.finish(result))
        if args.acmi is not None:
            paths.update(replay.write_recording(result, tmp, args.acmi))
        claim.commit()  # a whole run under out_dir, or none
    except _BadPolicy as err:
        _err(str(err))
        return EXIT_BAD_INPUT
    except _TooLong:
        _err(f"duration_s: {scenario.n_updates} updates at {scenario.controller_rate_hz:g} Hz "
             f"need more memory than there is, got {scenario.duration_s!r}")
        return EXIT_BAD_INPUT
    except OSError as err:
        _err(f"--out: cannot write {shown(out_dir)} ({err.strerror})")
        return EXIT_BAD_INPUT
    summary = result.summary
    status = status_words(result)
    from harness.metrics.validity import warning_line

    extrapolated = warning_line(summary)
    if extrapolated:  # even with --quiet: a result from extrapolated data is never silent
        print(f"{PROG}: {extrapolated}", file=sys.stderr)
    if not args.quiet:
        flown_s = result.divergence.time_s if result.divergence is not None else scenario.duration_s
        print(format_table(summary))
        print(f"regime: {summary['regime']} (docs/metrics.md, \"Regime\")")
        print(f"status: {status}")
        print(f"wrote {out_dir}/: {', '.join(p.name for p in paths.values())}")
        paper = paper_note(args.scenario, scenario, summary["regime"])
        if paper:
            print(paper)
        print(f"flew {flown_s:.1f} s of {scenario.duration_s:g} s in {result.wall_s:.1f} s "
              f"({flown_s / max(result.wall_s, 1e-9):.0f}x real time); {time.perf_counter() - t0:.1f} s wall "
              f"for the whole command")
    for warning in summary.get("warnings", ()):
        print(f"{PROG}: warning: {warning}", file=sys.stderr)
    if status != "ok":
        print(f"{PROG}: {status}", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
