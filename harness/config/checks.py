"""The scenario's checks across fields: what no single field's range can say.

Each raises :class:`~harness.core.base.FieldError` naming the dotted field and its value.
Every check is polynomial in the input. Whether the wind can be flown against is
harness/config/flyable.py. The ranges of single fields are in the models (``harness/config/scenario.py``,
``harness/config/formation.py``) and listed in docs/limits.md.
"""

from __future__ import annotations

import math
from typing import Any

from harness.core.base import FieldError

Scenario = Any  # harness.config.scenario.Scenario, which imports this module

MAX_DURATION_S = 3600.0  # one hour of flight; ``allow_long_run: true`` lifts it to LONG_DURATION_S
LONG_DURATION_S = 86400.0


LOG_COLUMNS = 38  # a log row's values before the controller's terms (harness/sim/log_table.py; a test compares)
MAX_LOG_BYTES = 4 * 2**30  # the raw log is held in memory for the whole flight, 8 bytes a value


def check_duration(s: Scenario) -> None:
    if s.duration_s > MAX_DURATION_S and not s.allow_long_run:
        raise FieldError("duration_s", s.duration_s,
                         f"more than {MAX_DURATION_S:g} s (one hour); set allow_long_run: true to fly up to "
                         f"{LONG_DURATION_S:g} s")
    # Known before the flight: Linux does not refuse the allocation, it runs out of memory later.
    logs = 1 + len(s.followers)
    nbytes = s.n_updates * LOG_COLUMNS * 8 * logs
    if nbytes > MAX_LOG_BYTES:
        raise FieldError("duration_s", s.duration_s,
                         f"the log of duration_s x controller_rate_hz ({s.controller_rate_hz:g} Hz) = "
                         f"{s.n_updates} rows x {LOG_COLUMNS}+ values{f' x {logs} aircraft' if logs > 1 else ''} "
                         f"is {nbytes / 2**30:.1f} GiB, over the bound of {MAX_LOG_BYTES // 2**30} GiB "
                         "(docs/limits.md); lower duration_s or controller_rate_hz")


def check_window(s: Scenario) -> None:
    """A window given as ``window_start_s`` .. ``window_end_s`` holds a controller update.

    A window that starts after the flight (a paper scenario's 40 s flown for 20 s) is not
    refused: the run's summary flags it (``warnings``, harness/metrics/compute.py) and its
    windowed figures are n/a.
    """
    m = s.metrics
    if m.window_end_s is None:
        return
    if m.window_end_s <= m.window_start_s:
        raise FieldError("metrics.window_end_s", m.window_end_s,
                         f"an empty window: must come after window_start_s ({m.window_start_s:g})")
    first = math.ceil(m.window_start_s * s.controller_rate_hz - 1e-9) / s.controller_rate_hz
    if first > m.window_end_s + 1e-9:
        raise FieldError("metrics.window_end_s", m.window_end_s,
                         f"an empty window: no controller update between window_start_s ({m.window_start_s:g}) "
                         f"and it")


def check_expect(s: Scenario) -> None:
    bounds = [(f"expect.{k}", b) for k, b in s.expect.items()]
    bounds += [(f"expect_for.{a}.{k}", b) for a, d in s.expect_for.items() for k, b in d.items()]
    for where, b in bounds:
        if b.min is not None and b.max is not None and b.min > b.max:
            raise FieldError(f"{where}.min", b.min, f"above max ({b.max:g}): no value can meet both")


def check_followers(s: Scenario) -> None:
    """Follower names distinct (each is a folder and a column prefix); links shorter than the flight."""
    from harness.config.formation import follower_label

    seen: dict[str, int] = {}
    for i, f in enumerate(s.followers):
        name = follower_label(f.name, i)
        if name in seen:
            raise FieldError(f"followers.{i}.name", name, f"the name of followers.{seen[name]} too; give each its own")
        seen[name] = i
    if s.navigation.latency_s >= s.duration_s:
        raise FieldError("navigation.latency_s", s.navigation.latency_s,
                         f"no fix would arrive during the flight (duration_s {s.duration_s:g})")
    links = [("formation.datalink", s.formation.datalink)]
    links += [(f"followers.{i}.datalink", f.datalink) for i, f in enumerate(s.followers) if f.datalink is not None]
    if not s.followers:
        return
    for where, link in links:
        if link.latency_s >= s.duration_s:
            raise FieldError(f"{where}.latency_s", link.latency_s,
                             f"no message would arrive during the flight (duration_s {s.duration_s:g})")


def check_tuning(s: Scenario) -> None:
    """``autopilot.tuning`` against the aircraft's declared tunables (name, range)."""
    tuning = s.autopilot.tuning
    if not tuning:
        return
    if not type(s.backend).accepts_tuning:
        key = next(iter(tuning))
        raise FieldError(f"autopilot.tuning.{key}", tuning[key],
                         f"the {s.backend.type} backend has no autopilot properties (set its backend keys instead)")
    from harness.core.aircraft import AircraftError, load_aircraft

    try:
        tunable = load_aircraft(s.aircraft).autopilot.tunable
    except AircraftError:
        return  # the missing aircraft is reported on its own (loading.scenario_from_dict)
    for key, value in tuning.items():
        spec = tunable.get(key)
        if spec is None:
            raise FieldError(f"autopilot.tuning.{key}", value,
                             f"not a tunable property of aircraft {s.aircraft!r} (one of {', '.join(tunable)})")
        if not spec.min <= value <= spec.max:
            raise FieldError(f"autopilot.tuning.{key}", value,
                             f"outside {spec.min:g}-{spec.max:g} {spec.unit} (aircraft/{s.aircraft}/aircraft.yaml)")
