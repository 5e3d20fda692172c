"""The closed loop against JSBSim's own speed, measured side by side in one process.

    .venv/bin/python benchmarks/bench_loop.py                 # scenarios/lateral.yaml, 7 repeats
    .venv/bin/python benchmarks/bench_loop.py --repeat 11 --scenario scenarios/turn.yaml

Prints:

- bare JSBSim stepping, the floor: the same aircraft loaded and trimmed the way the loop does
  it (``JSBSimBackend`` constructed and initialised), then ``fdm.run()`` in a Python loop for
  the number of steps the scenario takes; steps per second;
- the full ``aapf-run`` loop without plots, ``harness.sim.loop.run_scenario`` on the same
  scenario (gusts included), with the initialisation (ICs and trim) timed apart, and its ratio
  to bare stepping;
- the controller's cost per update, alone and through the harness adapter, on the inputs of
  the run itself;
- the logging cost: packing the rows, then building the time series frame;
- the real-time factor of each scenario in ``scenarios/`` (simulated seconds per wall second
  of ``run_scenario``, backend construction included, no files written);
- peak memory of one run, in a fresh subprocess: Python allocations (tracemalloc) and the
  maximum resident set size before and after the run;
- start-up cost: constructing the backend (loading the model, spinning the propeller up) and
  initialising it (ICs and trim).

Bare and loop alternate, ``--repeat`` times each; the best and the median are printed (the
best is the least disturbed by other work on the machine; the median says how noisy it was).
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import statistics
import struct
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def _setup(scenario):
    from harness.sim.loop import backend_limits, initial_conditions, leader_trajectory, make_backend

    backend = make_backend(scenario)
    _, traj = leader_trajectory(scenario)
    return backend, initial_conditions(scenario, traj), backend_limits(scenario)


def n_steps(scenario) -> int:
    """Steps ``run_scenario`` takes: ``steps_per_update`` after every update but the last."""
    return (scenario.n_updates - 1) * scenario.steps_per_update


def bare_seconds(scenario) -> float:
    """``fdm.run()`` in a loop on a model loaded and trimmed as the loop does it."""
    backend, ic, limits = _setup(scenario)
    backend.initialize(ic, limits)
    run = backend._fdm.run  # the raw binding: the floor
    steps = n_steps(scenario)
    t0 = time.perf_counter()
    for _ in range(steps):
        run()
    return time.perf_counter() - t0


def loop_seconds(scenario, cold: bool = True) -> tuple[float, float, object]:
    """(run_scenario wall without the initialisation, the initialisation, the result).

    ``cold``: the leader's trajectory computed in the run, as in one ``aapf-run``; else taken
    from the per-process cache, as for the second and later runs of a sweep.
    """
    from harness.sim import loop as simulation
    from harness.sim.loop import make_backend, run_scenario

    if cold:
        simulation._leader_trajectory.cache_clear()
    else:
        simulation.leader_trajectory(scenario)
    backend = make_backend(scenario)
    init = backend.initialize
    spent = []

    def timed_initialize(ic, limits):  # an instance attribute: no cost on any other call
        t0 = time.perf_counter()
        try:
            return init(ic, limits)
        finally:
            spent.append(time.perf_counter() - t0)

    backend.initialize = timed_initialize
    t0 = time.perf_counter()
    result = run_scenario(scenario, backend=backend)
    wall = time.perf_counter() - t0
    return wall - spent[0], spent[0], result


def controller_us(scenario, result, repeat: int) -> tuple[float, float, float]:
    """us per update: the control law alone, through the adapter, and the adapter with its input."""
    from harness.controllers import TrackingInput, build_controller

    df = result.timeseries
    dt = 1.0 / scenario.controller_rate_hz
    rows = list(zip(df.error_x_m, df.error_y_m, df.error_z_m, df.error_rate_x_mps, df.error_rate_y_mps,
                    df.error_rate_z_mps, df.leader_speed_mps, df.airspeed_mps, strict=False))
    inputs = [TrackingInput((ex, ey, ez), (dx, dy, dz), v, 0.0, (v, 0.0, 0.0), va, dt, 0.0, 0.0)
              for ex, ey, ez, dx, dy, dz, v, va in rows]
    ctrl = build_controller(scenario.controller)
    update = ctrl.update
    law = getattr(ctrl, "_pid", None)  # the AAPF-PID itself, when the adapter wraps one

    def best(fn) -> float:
        times = []
        for _ in range(repeat):
            ctrl.reset()
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        return min(times) / len(inputs) * 1e6

    def via_adapter():
        for inp in inputs:
            update(inp)

    def with_input():
        for ex, ey, ez, dx, dy, dz, v, va in rows:
            update(TrackingInput((ex, ey, ez), (dx, dy, dz), v, 0.0, (v, 0.0, 0.0), va, dt, 0.0, 0.0))

    alone = float("nan")
    if law is not None:
        law_update = law.update

        def law_only():
            for inp in inputs:
                law_update(inp.error_m, inp.error_rate_mps, leader_speed_mps=inp.leader_speed_mps,
                           leader_course_rate_radps=inp.leader_course_rate_radps, dt_s=inp.dt_s)

        def reset_law():
            law.reset()
            law_only()

        alone = best(reset_law)
    return alone, best(via_adapter), best(with_input)


def logging_cost(scenario, result, repeat: int) -> tuple[float, float]:
    """(us per row to pack it into the preallocated log, ms to build the frame from the log)."""
    import numpy as np
    import pandas as pd

    from harness.backends import STATE_FIELDS
    from harness.sim import loop as sim
    from harness.sim.log_table import BASE_COLUMNS, LOOP_FIELDS, timeseries_array

    n = len(result.timeseries)
    n_terms = len(result.timeseries.columns) - len(BASE_COLUMNS)
    width = len(STATE_FIELDS) + len(LOOP_FIELDS) + n_terms
    fmt = struct.Struct(f"{width}d")
    row = tuple(float(i) for i in range(width))
    buf = bytearray(fmt.size * n)
    pack_into, size = fmt.pack_into, fmt.size
    _, traj = sim.leader_trajectory(scenario)
    pack, frame = [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for k in range(n):
            pack_into(buf, k * size, *row)
        pack.append(time.perf_counter() - t0)
        log = np.frombuffer(buf, dtype=np.float64).reshape(n, width)
        t0 = time.perf_counter()
        columns = tuple(result.timeseries.columns)
        pd.DataFrame(timeseries_array(log, traj, scenario.controller_rate_hz, columns), columns=list(columns),
                     copy=False)
        frame.append(time.perf_counter() - t0)
    return min(pack) / n * 1e6, min(frame) * 1e3


def startup_ms(scenario, repeat: int) -> tuple[float, float]:
    """(construct: load + propeller spin-up, initialise: ICs + trim), median ms."""
    from harness.sim.loop import make_backend

    construct, init = [], []
    _, ic, limits = _setup(scenario)
    for _ in range(repeat):
        t0 = time.perf_counter()
        backend = make_backend(scenario)
        t1 = time.perf_counter()
        backend.initialize(ic, limits)
        t2 = time.perf_counter()
        construct.append(t1 - t0)
        init.append(t2 - t1)
    return statistics.median(construct) * 1e3, statistics.median(init) * 1e3


def real_time_factors(repeat: int) -> list[tuple[str, float, float]]:
    """(name, duration, best simulated s per wall s) for every scenario file."""
    from harness.config import load_scenario
    from harness.sim.loop import run_scenario

    out = []
    for path in sorted((ROOT / "scenarios").glob("*.yaml")):
        sc = load_scenario(path)
        walls = []
        for _ in range(max(1, repeat // 2)):
            t0 = time.perf_counter()
            run_scenario(sc)
            walls.append(time.perf_counter() - t0)
        out.append((sc.name, sc.duration_s, sc.duration_s / min(walls)))
    return out


def memory_child(scenario_path: str) -> None:
    """Run once in this (fresh) process; print peak figures as JSON."""
    import tracemalloc

    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.perf_counter()
    import jsbsim  # noqa: F401

    from harness.config import load_scenario
    from harness.sim.loop import make_backend, run_scenario

    import_s = time.perf_counter() - t0
    sc = load_scenario(scenario_path)
    t0 = time.perf_counter()
    backend = make_backend(sc)
    first_construct_s = time.perf_counter() - t0
    rss_ready = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    tracemalloc.start()
    run_scenario(sc, backend=backend)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss_after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(json.dumps({"tracemalloc_peak_b": peak, "maxrss_start_kb": rss0, "maxrss_ready_kb": rss_ready,
                      "maxrss_after_kb": rss_after, "import_s": import_s, "first_construct_s": first_construct_s}))


def memory(scenario_path: str) -> dict:
    out = subprocess.run([sys.executable, __file__, "--memory-child", scenario_path], check=True,
                         capture_output=True, text=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(ROOT / "scenarios" / "lateral.yaml"))
    p.add_argument("--repeat", type=int, default=7, help="repeats of each measurement (best and median kept)")
    p.add_argument("--json", type=Path, default=None, help="also write the figures to this JSON file")
    p.add_argument("--memory-child", default=None, help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.memory_child:
        memory_child(args.memory_child)
        return 0

    from harness.backends.jsbsim import JSBSimBackend
    from harness.config import load_scenario

    sc = load_scenario(args.scenario)
    steps = n_steps(sc)
    mem = memory(args.scenario)  # first, in a fresh process, before this one warms up
    bare, loop, warm, init = [], [], [], []
    result = None
    bare_seconds(sc), loop_seconds(sc)  # warm-up (imports, caches)
    for _ in range(args.repeat):
        bare.append(bare_seconds(sc))
        lp, ini, result = loop_seconds(sc)
        loop.append(lp)
        init.append(ini)
        warm.append(loop_seconds(sc, cold=False)[0])
    ctrl_alone, ctrl_adapter, ctrl_input = controller_us(sc, result, args.repeat)
    pack_us, frame_ms = logging_cost(sc, result, args.repeat)
    construct_ms, init_ms = startup_ms(sc, args.repeat)
    rtf = real_time_factors(args.repeat)

    b_best, l_best = min(bare), min(loop)
    b_med, l_med = statistics.median(bare), statistics.median(loop)
    whole_best = min(lp + ini for lp, ini in zip(loop, init, strict=False))
    figures = {
        "scenario": sc.name, "aircraft": sc.aircraft, "sim_rate_hz": sc.sim_rate_hz,
        "controller_rate_hz": sc.controller_rate_hz, "duration_s": sc.duration_s, "steps": steps,
        "updates": sc.n_updates, "repeat": args.repeat,
        "bare_steps_per_s": steps / b_best, "loop_steps_per_s": steps / l_best,
        "ratio_best": l_best / b_best, "ratio_median": l_med / b_med,
        "ratio_with_init_best": whole_best / (b_best + min(init)),
        "loop_cached_leader_steps_per_s": steps / min(warm), "ratio_cached_leader_best": min(warm) / b_best,
        "ratio_cached_leader_median": statistics.median(warm) / b_med,
        "controller_law_us": ctrl_alone, "controller_adapter_us": ctrl_adapter,
        "controller_adapter_with_input_us": ctrl_input,
        "log_pack_us_per_row": pack_us, "log_frame_ms": frame_ms,
        "real_time_factor": {name: f for name, _, f in rtf},
        "construct_ms": construct_ms, "initialize_ms": init_ms,
        "memory": mem,
        "python": platform.python_version(), "jsbsim": JSBSimBackend.jsbsim_version, "machine": platform.machine(),
    }
    per_update_us = (l_best - b_best) / sc.n_updates * 1e6
    print(f"bench_loop: {sc.name} on {sc.aircraft}, {sc.sim_rate_hz:g} Hz, controller {sc.controller_rate_hz:g} Hz, "
          f"{sc.duration_s:g} s = {steps} steps, {sc.n_updates} updates; best (median) of {args.repeat}")
    print(f"  bare JSBSim stepping      {steps / b_best:10,.0f} steps/s  {b_best * 1e3:7.1f} ms "
          f"({b_med * 1e3:.1f})")
    print(f"  full loop (run_scenario)  {steps / l_best:10,.0f} steps/s  {l_best * 1e3:7.1f} ms "
          f"({l_med * 1e3:.1f})  without the {min(init) * 1e3:.1f} ms initialisation")
    print(f"  ratio loop / bare         {l_best / b_best:10.3f}            (median {l_med / b_med:.3f}; "
          f"{per_update_us:.1f} us of harness per update; with the initialisation on both sides "
          f"{figures['ratio_with_init_best']:.3f})")
    print(f"  same, leader cached       {steps / min(warm):10,.0f} steps/s  {min(warm) * 1e3:7.1f} ms "
          f"({statistics.median(warm) * 1e3:.1f})  ratio {min(warm) / b_best:.3f} (median "
          f"{statistics.median(warm) / b_med:.3f}): a sweep's second and later runs of one point")
    print(f"  controller per update     {ctrl_alone:10.2f} us law alone, {ctrl_adapter:.2f} us through the "
          f"adapter, {ctrl_input:.2f} us with the TrackingInput built")
    print(f"  logging                   {pack_us:10.2f} us per row packed, {frame_ms:.2f} ms to build the "
          f"{len(result.timeseries)}-row frame")
    for name, dur, f in rtf:
        print(f"  real-time factor          {f:10.0f} x   {name} ({dur:g} s, backend construction included)")
    print(f"  peak memory of one run    {mem['tracemalloc_peak_b'] / 1e6:10.2f} MB Python allocations "
          f"(tracemalloc); maxrss {mem['maxrss_ready_kb'] / 1024:.1f} MiB ready -> "
          f"{mem['maxrss_after_kb'] / 1024:.1f} MiB after the run")
    print(f"  start-up                  {construct_ms:10.2f} ms construct (load + propeller spin-up), "
          f"{init_ms:.2f} ms initialise (ICs + trim); first in a process {mem['first_construct_s'] * 1e3:.1f} ms, "
          f"imports {mem['import_s'] * 1e3:.0f} ms")
    print(f"  (Python {figures['python']}, JSBSim {figures['jsbsim']}, {figures['machine']})")
    if args.json is not None:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
