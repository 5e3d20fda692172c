"""The speed `tune` designs at where JSBSim's trim does not converge at the one asked.

JSBSim's trim fails at scattered speeds of some models whose neighbours trim (the fokker50 with
its propeller blade held: 76, 77 and 78 m/s fail, 74, 77.84, 79 and 80 m/s converge), so a
design speed that happens to fall on one fails the whole tuning for want of a start. The
design then steps to the nearest speed of :data:`STEPS` (fractions of the speed asked, nearest
first) that trims inside the envelope, and says so; where the asked speed trims nothing moves
(the rule runs only after its trim failed).
"""

from __future__ import annotations

from collections.abc import Callable

STEPS = (0.01, -0.01, 0.02, -0.02)  # the nearby speeds tried, as fractions of the one asked


def nearby_trimmed(airspeed_mps: float, trims: Callable[[float], bool],
                   envelope: tuple[float, float] | None = None) -> tuple[float, str] | None:
    """The first speed [m/s] of :data:`STEPS` around ``airspeed_mps``, whose trim failed, inside
    ``envelope`` (min, max [m/s]) that ``trims``, with a note saying so; None where none does
    (the design then fails at the speed asked with the trim's own message)."""
    lo, hi = envelope if envelope is not None else (0.0, float("inf"))
    for step in STEPS:
        v = round(airspeed_mps * (1.0 + step), 2)
        if lo <= v <= hi and trims(v):
            return v, (f"designed at {v:g} m/s: JSBSim's trim does not converge at {airspeed_mps:g} m/s, "
                       f"{step:+.0%} of it does")
    return None
