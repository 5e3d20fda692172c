"""A reloaded model is built after the previous one is released (harness/backends/jsbsim.py
`_load`): built while a model that had flown still lived, the fokker50's frozen engine start ran
to NaN accelerations, and every trim after the first on the same backend failed."""

from __future__ import annotations

from pathlib import Path

import jsbsim

import harness.backends.jsbsim as adapter
from harness.backends.base import InitialConditions, Limits

ROOT = Path(__file__).resolve().parent.parent


def test_each_reload_builds_its_model_with_the_previous_one_released(monkeypatch):
    real = jsbsim.FGFDMExec
    backend = adapter.JSBSimBackend(aircraft="zagi")
    alive_at_build: list[bool] = []

    def built(*args):
        alive_at_build.append("_fdm" in vars(backend) or "_model" in vars(backend))
        return real(*args)

    monkeypatch.setattr(adapter.jsbsim, "FGFDMExec", built)
    limits = Limits(roll_limit_rad=0.5, pitch_limit_rad=0.3, airspeed_min_mps=10.0, airspeed_max_mps=20.0)
    first = backend.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, 15.0), limits)
    second = backend.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, 15.0), limits)
    assert alive_at_build == [False]  # the second initialize reloaded, with nothing of the first alive
    assert first.ok and second.ok
    assert (second.throttle, second.pitch_rad) == (first.throttle, first.pitch_rad)


def test_a_dropped_backend_is_gone_before_the_next_model_is_built():
    import gc
    import weakref

    gc.disable()  # the cyclic collector runs only where the adapter calls it
    try:
        dropped = adapter.JSBSimBackend(aircraft="zagi")
        gone = weakref.ref(dropped)
        del dropped
        assert gone() is not None  # a reference cycle: refcounting alone does not free it
        adapter.JSBSimBackend(aircraft="zagi")
        assert gone() is None
    finally:
        gc.enable()


def test_the_first_backend_freezes_what_came_before_it_and_not_itself():
    """Each build's full collection walks only what came after the process's first backend
    (everything alive before it, the imports mostly, is frozen once); that first backend
    itself, dropped, is collected at the next build like any other. In a fresh process: this
    one may have built its first backend already."""
    import subprocess
    import sys

    code = ("import gc, weakref\n"
            "import harness.backends.jsbsim as adapter\n"
            "before = gc.get_freeze_count()\n"
            "first = adapter.JSBSimBackend(aircraft='zagi')\n"
            "frozen = gc.get_freeze_count()\n"
            "gone = weakref.ref(first)\n"
            "gc.disable()\n"
            "del first\n"
            "adapter.JSBSimBackend(aircraft='zagi')\n"
            "print(before, frozen, gc.get_freeze_count(), gone() is None)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    before, frozen, after, collected = out.stdout.split()
    assert int(before) == 0 and int(frozen) > 10_000 and int(after) == int(frozen)  # frozen once
    assert collected == "True"
