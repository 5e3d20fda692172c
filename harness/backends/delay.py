"""A transport delay of the outer loop's setpoints, for any backend (``backend.setpoint_delay_s``).

The outer loop's heading, pitch and airspeed setpoints reach the wrapped model's autopilot
``delay_s`` later, rounded to whole simulation steps: a setpoint written at step k is applied
just before step k + round(delay_s / dt_s). Until the first delayed setpoint arrives the model
holds the setpoints it had after the trim. It models the latency of a real link (telemetry,
companion computer to autopilot) that the paper's loop does not have; the plant study
(docs/reproduction/plant.md) puts the Figure 11 gains' margin at a few tenths of a second of it.
"""

from __future__ import annotations

from collections import deque

from harness.backends.base import Backend, BackendWrapper, InitialConditions, Limits, TrimReport


class DelayedSetpoints(BackendWrapper):
    """``backend`` with its ``set_setpoints`` delayed by ``delay_s`` seconds (> 0)."""

    def __init__(self, backend: Backend, delay_s: float) -> None:
        if not delay_s > 0.0:
            raise ValueError(f"delay_s must be > 0, got {delay_s!r}")
        super().__init__(backend)
        self.delay_s = float(delay_s)
        self.delay_steps = max(1, int(round(self.delay_s / self.dt_s)))
        self._queue: deque[tuple[int, dict[str, float]]] = deque()
        self._k = 0

    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        self._queue.clear()
        self._k = 0
        return self.inner.initialize(ic, limits)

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
