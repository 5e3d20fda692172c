"""The loop's compiled fused update (optional): when :class:`harness.sim.pipeline.UavLoop`
flies it, and what it is given.

``harness/sim/_loopkernel.c`` (built by ``setup.py`` when the install can compile it) is the
pipeline's fused update with :meth:`aapf_pid.NonlinearPID.step` in one C call per update:
the state read through the backend's node getters, the error in the point's axes and its
rate, the divergence rules' common case, the law, the setpoints, the row written into the
log's buffer and the sub-steps, every float the same as the pure-Python path's (which stays
the fallback and the reference: tests/test_loop_kernel.py compares them bit for bit). Its
rare paths call back into Python: the divergence rules, a lost run's record, the gust
stepped sub-step by sub-step, a flight-model error.

It is used only where it is exact by construction: the exact own state, the paper's law
itself as the controller's error law, the plain divergence rules, the JSBSim backend's own
node paths, 72 doubles a row. ``AAPF_PURE_LOOP=1`` in the environment forces the pure path
(read when a loop is built); :func:`compiled` says whether the extension was built.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from typing import Any

from aapf_pid import NonlinearPID
from harness.sim.divergence import DivergenceCheck
from harness.wind import WindModel

try:
    from harness.sim import _loopkernel  # type: ignore[attr-defined]
except ImportError:  # not built (no compiler at install): the pure path
    _loopkernel = None

PURE_ENV = "AAPF_PURE_LOOP"
"""Set to 1 (or yes, true, on) to fly the pure-Python update even where the kernel is built."""


def compiled() -> bool:
    """Whether the compiled update was built and imports."""
    return _loopkernel is not None


def forced_pure() -> bool:
    """Whether ``AAPF_PURE_LOOP`` asks for the pure-Python update."""
    return os.environ.get(PURE_ENV, "").strip().lower() in ("1", "yes", "true", "on")


def _exact_backend(backend: Any) -> bool:
    """The JSBSim backend's own node paths (a subclass that overrides one of them is not)."""
    from harness.backends.jsbsim_io import NodeIO

    cls = type(backend)
    return isinstance(backend, NodeIO) and all(
        getattr(cls, name) is getattr(NodeIO, name) for name in ("set_setpoints", "fly", "loop_values"))


def _paper_law(law: Any) -> NonlinearPID | None:
    """The NonlinearPID whose own ``step`` ``law`` is, or None."""
    pid = getattr(law, "__self__", None)
    if type(pid) is NonlinearPID and getattr(law, "__func__", None) is NonlinearPID.step:
        return pid
    return None


def build(backend: Any, law: Any, check: Any, wind: WindModel, advance: Callable[..., Any], buf: Any, width: int,
          steps: int, dt_c: float, pitch_offset: float, last: int, on_lost: Callable[[float, str], None],
          on_error: Callable[[float, BaseException], str]) -> Any:
    """The compiled update for these parts, or None where the pure path must fly (not built,
    forced pure, or a part the kernel does not copy exactly)."""
    if _loopkernel is None or forced_pure() or width != _loopkernel.WIDTH or type(check) is not DivergenceCheck:
        return None
    pid = _paper_law(law)
    if pid is None or not _exact_backend(backend):
        return None
    getters, setters, frame = backend.kernel_parts()
    lat0, m_lat, lon0, m_lon, ft, deg_per_rad = frame
    consts = (lat0, m_lat, lon0, m_lon, ft, math.nan, deg_per_rad, check.min_agl_m, check.max_error_m,
              check.stall_mps, (steps - 1) * backend.dt_s, pitch_offset, 2.0 * math.pi, dt_c)
    # the law's constants and state are NonlinearPID's own slots: the kernel is a copy of its step
    funcs = (pid, law, math.hypot, math.atan2, math.cos)
    callbacks = (check, check.__call__, on_lost, on_error, wind, advance, buf)
    return _loopkernel.Kernel(getters, setters, consts, pid._printed, pid._k, pid.accumulators_ms, funcs,
                              callbacks, steps, last)
