"""A transport delay of the outer loop's setpoints, for any backend (``backend.setpoint_delay_s``).

The outer loop's heading, pitch and airspeed setpoints reach the wrapped model's autopilot
``delay_s`` later, rounded to whole simulation steps: a setpoint written at step k is applied
just before step k + round(delay_s / dt_s). Until the first delayed setpoint arrives the model
holds the setpoints it had after the trim. It models the latency of a real link (telemetry,
companion computer to autopilot) that the paper's loop does not have; the issue's measurements
put the Figure 11 gains' margin at a few tenths of a second of it.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from typing import Any

from harness.backends.base import AircraftState, Backend, InitialConditions, Limits, TrimReport


class DelayedSetpoints:
    """``backend`` with its ``set_setpoints`` delayed by ``delay_s`` seconds (> 0)."""

    def __init__(self, backend: Backend, delay_s: float) -> None:
        if not delay_s > 0.0:
            raise ValueError(f"delay_s must be > 0, got {delay_s!r}")
        self.inner = backend
        self.dt_s = backend.dt_s
        self.delay_s = float(delay_s)
        self.delay_steps = max(1, int(round(self.delay_s / self.dt_s)))
        self._queue: deque[tuple[int, dict[str, float]]] = deque()
        self._k = 0

    def __getattr__(self, name: str) -> Any:  # extras of the wrapped model (get_property, fail_at_s, ...)
        return getattr(self.inner, name)

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        self._queue.clear()
        self._k = 0
        return self.inner.initialize(ic, limits)

    def apply_tuning(self, values: Mapping[str, float]) -> None:
        self.inner.apply_tuning(values)  # type: ignore[attr-defined]

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        self._queue.append((self._k + self.delay_steps,
                            {"heading_rad": heading_rad, "pitch_rad": pitch_rad, "airspeed_mps": airspeed_mps}))

    def _release(self) -> None:
        q = self._queue
        while q and q[0][0] <= self._k:
            self.inner.set_setpoints(**q.popleft()[1])

    def step(self) -> None:
        self._release()
        self.inner.step()
        self._k += 1

    def step_many(self, n: int) -> None:
        for _ in range(int(n)):
            self.step()

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        self.inner.set_gust_ned_mps(north_mps, east_mps, down_mps)

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        self.inner.set_turbulence(kind=kind, windspeed_20ft_mps=windspeed_20ft_mps, severity=severity, seed=seed)

    def state(self) -> AircraftState:
        return self.inner.state()

    def state_values(self) -> tuple[float, ...]:
        return self.inner.state_values()

    def versions(self) -> dict[str, str]:
        return self.inner.versions()
