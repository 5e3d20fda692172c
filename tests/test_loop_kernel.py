"""The compiled fused update (harness/sim/_loopkernel.c) gives what the pure-Python path gives,
bit for bit, and the pure path stays the fallback.

- whole runs on JSBSim, the raw logs and the results compared byte for byte with
  ``AAPF_PURE_LOOP=1`` and without: calm, through gusts (the stepper called), a divergence
  (the rules and the lost row), a non-finite setpoint, a formation (the true point apart from
  the known one), and the law's state after each;
- the law alone against :meth:`aapf_pid.NonlinearPID.step` over wide inputs and gains
  (hypothesis), through a kernel whose state read and model are stand-ins, and the same
  refusals with the same messages;
- the switch and the fallback: forced pure, not built, a controller or backend it does not copy.
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from aapf_pid import Gains, NonlinearPID
from harness.config import load_scenario
from harness.sim import loop_kernel
from harness.sim.loop import run_scenario

needs_kernel = pytest.mark.skipif(not loop_kernel.compiled(), reason="the loop kernel is not built here")


def _both(monkeypatch, fly):
    """``fly()`` with the pure path forced, then with the kernel; (pure, compiled)."""
    monkeypatch.setenv(loop_kernel.PURE_ENV, "1")
    pure = fly()
    monkeypatch.setenv(loop_kernel.PURE_ENV, "0")
    return pure, fly()


def _kernel_used(monkeypatch) -> list[bool]:
    used: list[bool] = []
    build = loop_kernel.build

    def spy(*a, **kw):
        k = build(*a, **kw)
        used.append(k is not None)
        return k

    monkeypatch.setattr(loop_kernel, "build", spy)
    return used


def _same_run(a, b):
    assert a.data.tobytes() == b.data.tobytes()
    assert a.divergence == b.divergence
    assert a.columns == b.columns


@needs_kernel
@pytest.mark.parametrize("name, overrides", [
    ("lateral", {}),  # the gusts from 50 s on: the stepper called per sub-step while they change
    ("turn", {"duration_s": 40.0, "controller.x_form": "normalized"}),
    ("lateral", {"divergence.max_error_m": 20.0}),  # lost: the rules and the lost row
    ("lateral", {"controller.gamma": 1e308}),  # an infinite setpoint
])
def test_a_run_is_the_same_bytes_compiled_and_pure(monkeypatch, name, overrides):
    sc = load_scenario(f"scenarios/{name}.yaml", overrides)
    used = _kernel_used(monkeypatch)
    pure, fast = _both(monkeypatch, lambda: run_scenario(sc))
    assert used == [False, True]
    _same_run(pure, fast)
    if "divergence.max_error_m" in overrides:
        assert fast.divergence is not None and "error" in fast.divergence.cause
    if "controller.gamma" in overrides:
        assert fast.divergence is not None and "non-finite setpoint" in fast.divergence.cause


@needs_kernel
def test_a_formation_is_the_same_bytes_compiled_and_pure(monkeypatch):
    from harness.sim.formation import run_formation

    sc = load_scenario("scenarios/formation_v.yaml", {"duration_s": 30.0})
    used = _kernel_used(monkeypatch)
    pure, fast = _both(monkeypatch, lambda: run_formation(sc))
    n = len(used) // 2  # a loop per follower in each flight
    assert n > 1 and used == [False] * n + [True] * n
    assert len(pure.followers) == len(fast.followers) > 1
    for a, b in zip(pure.followers, fast.followers):
        _same_run(a, b)
    assert pure.leader.equals(fast.leader)


# --- the law alone, through a kernel with stand-in state read and model --------------------


class _Stub:
    """The model's stand-ins: a constant state read, setters and a step that record."""

    def __init__(self, values):
        self.values = values
        self.written: list[float] = []
        self.runs = 0

    def getters(self):
        return tuple((lambda v=v: v) for v in self.values)

    def run(self):
        self.runs += 1
        return True


class _Check:
    min_agl_m, max_error_m, stall_mps, slow_since_s = -math.inf, math.inf, -math.inf, None

    def __call__(self, *a):
        return None


class _Calm:
    steady_until_s = math.inf


def _kernel(pid, stub, buf, last=10**6):
    from harness.sim import _loopkernel  # type: ignore[attr-defined]

    setters = (stub.written.append, stub.written.append, stub.written.append, stub.run)
    consts = (0.0, 1.0, 0.0, 1.0, 1.0, math.nan, 180.0 / math.pi, -math.inf, math.inf, -math.inf, 0.0, 0.0,
              2.0 * math.pi, 0.025)
    callbacks = (_Check(), _Check().__call__, lambda t, c: None, lambda t, e: str(e), _Calm(), None, buf)
    return _loopkernel.Kernel(stub.getters(), setters, consts, pid._printed, pid._k, pid.accumulators_ms,
                              (pid, pid.step, math.hypot, math.atan2, math.cos), callbacks, 3, last)


gain = st.one_of(st.just(0.0), st.floats(1e-3, 1e4))
coord = st.floats(-2000.0, 2000.0)
point = st.tuples(coord, coord, coord, st.floats(-10.0, 10.0), st.floats(0.0, 40.0), st.floats(-0.5, 0.5),
                  st.floats(-5.0, 5.0))


@needs_kernel
@settings(max_examples=120, deadline=None)
@given(alpha=st.floats(1e-3, 1e4), others=st.lists(gain, min_size=11, max_size=11),
       x_form=st.sampled_from(["printed", "normalized"]), seq=st.lists(point, min_size=1, max_size=6),
       state=st.lists(st.floats(-300.0, 300.0), min_size=21, max_size=21))
def test_the_kernels_law_is_step_bit_for_bit(alpha, others, x_form, seq, state):
    names = [n for n in Gains.field_names() if n != "alpha"]
    gains = Gains(alpha=alpha, **dict(zip(names, others)))
    mine, twin = NonlinearPID(gains, x_form), NonlinearPID(gains, x_form)
    row = struct.Struct(f"{loop_kernel._loopkernel.WIDTH}d")
    buf = bytearray(row.size * len(seq))
    stub = _Stub(state)
    kernel = _kernel(mine, stub, buf)
    for k, (pn, pe, pa, course, speed, rate, vz) in enumerate(seq):
        assert kernel.update(k, k * 0.025, pn, pe, pa, course, speed, rate, vz, None) is None
        logged = row.unpack_from(buf, k * row.size)
        ex, ey, ez, rx, ry, rz = logged[25:31]
        expect = twin.step(ex, ey, ez, rx, ry, rz, speed, rate, 0.025)
        assert np.array(logged[38:]).tobytes() == np.array(expect, dtype=float).tobytes()
        heading_sp = (course + expect[3]) % (2.0 * math.pi)
        assert logged[31:35] == (heading_sp, expect[4], expect[5], expect[3])
    kernel.sync()
    assert mine.accumulators_ms == twin.accumulators_ms and mine._prev == twin._prev
    assert stub.runs == 3 * len(seq)


@needs_kernel
@pytest.mark.parametrize("bad", [dict(speed=-1.0), dict(pn=math.inf), dict(rate=math.nan),
                                 dict(pn=1.7e308, pa=1.7e308)])
def test_the_kernel_refuses_what_step_refuses_with_the_same_message(bad):
    kw = dict(pn=10.0, pe=5.0, pa=1.0, course=0.3, speed=15.0, rate=0.01, vz=0.0) | bad
    mine = NonlinearPID(Gains())
    buf = bytearray(8 * 72)
    kernel = _kernel(mine, _Stub([1.0] * 21), buf)
    with pytest.raises(ValueError) as by_kernel:
        kernel.update(0, 0.0, kw["pn"], kw["pe"], kw["pa"], kw["course"], kw["speed"], kw["rate"], kw["vz"], None)
    with pytest.raises(ValueError) as by_step:  # the same inputs as the kernel's error
        c, s = math.cos(kw["course"]), math.sin(kw["course"])
        dn, de = kw["pn"] - 1.0, kw["pe"] - 1.0
        ex, ey = c * dn + s * de, -s * dn + c * de
        dvn, dve = kw["speed"] * c - 1.0, kw["speed"] * s - 1.0
        NonlinearPID(Gains()).step(ex, ey, kw["pa"] - 1.0, c * dvn + s * dve + kw["rate"] * ey,
                                   -s * dvn + c * dve - kw["rate"] * ex, kw["vz"] + 1.0, kw["speed"], kw["rate"], 0.025)
    assert str(by_kernel.value) == str(by_step.value)
    assert mine.accumulators_ms == (0.0, 0.0, 0.0)  # no state changed


@needs_kernel
def test_a_failing_step_is_the_runs_divergence_and_an_interrupt_is_not():
    from harness.sim import _loopkernel  # type: ignore[attr-defined]

    pid, twin = NonlinearPID(Gains()), NonlinearPID(Gains())
    seen = []

    def run(exc):
        def raising():
            raise exc
        return raising

    for exc in (RuntimeError("the model blew up"), KeyboardInterrupt()):
        stub = _Stub([1.0] * 21)
        setters = (stub.written.append, stub.written.append, stub.written.append, run(exc))
        consts = (0.0, 1.0, 0.0, 1.0, 1.0, math.nan, 180.0 / math.pi, -math.inf, math.inf, -math.inf, 0.0, 0.0,
                  2.0 * math.pi, 0.025)
        on_error = lambda t, e: seen.append((t, e)) or f"flight model error: {e}"  # noqa: E731
        buf = bytearray(8 * 72)
        kernel = _loopkernel.Kernel(stub.getters(), setters, consts, pid._printed, pid._k, pid.accumulators_ms,
                                    (pid, pid.step, math.hypot, math.atan2, math.cos),
                                    (_Check(), _Check().__call__, lambda t, c: None, on_error, _Calm(), None, buf),
                                    3, 10)
        args = (0, 0.5, 10.0, 5.0, 1.0, 0.3, 15.0, 0.0, 0.0, None)
        if isinstance(exc, Exception):
            assert kernel.update(*args) == "flight model error: the model blew up"
            assert seen == [(0.5, exc)]
            assert stub.written[2] == struct.unpack_from("72d", buf)[33]  # the row logged before the step
        else:
            with pytest.raises(KeyboardInterrupt):
                kernel.update(*args)
            assert len(seen) == 1  # not a divergence
        twin.reset()
        ex, ey, ez, rx, ry, rz = struct.unpack_from("72d", buf)[25:31]
        twin.step(ex, ey, ez, rx, ry, rz, 15.0, 0.0, 0.025)
        assert pid.accumulators_ms == twin.accumulators_ms  # the law's state written back on the way out
        pid.reset()


# --- the switch and the fallback ------------------------------------------------------------


def test_forced_pure_and_not_built_fly_the_pure_path(monkeypatch):
    sc = load_scenario("scenarios/turn.yaml", {"duration_s": 6.0})
    used = _kernel_used(monkeypatch)
    monkeypatch.setenv(loop_kernel.PURE_ENV, "1")
    assert loop_kernel.forced_pure()
    forced = run_scenario(sc)
    monkeypatch.setenv(loop_kernel.PURE_ENV, "0")
    monkeypatch.setattr(loop_kernel, "_loopkernel", None)  # as when the build failed
    assert not loop_kernel.compiled() and not loop_kernel.forced_pure()
    unbuilt = run_scenario(sc)
    assert used == [False, False]
    _same_run(forced, unbuilt)


@needs_kernel
def test_the_kernel_flies_only_what_it_copies(monkeypatch):
    monkeypatch.setenv(loop_kernel.PURE_ENV, "0")
    used = _kernel_used(monkeypatch)
    run_scenario(load_scenario("scenarios/turn.yaml", {"duration_s": 6.0}))
    run_scenario(load_scenario("scenarios/turn.yaml", {"duration_s": 6.0, "controller.error_rate": "difference"}))
    run_scenario(load_scenario("scenarios/turn.yaml", {"duration_s": 6.0, "backend.type": "point_mass"}))
    assert used == [True, False, False]


def test_the_environment_switch_reads_the_usual_spellings(monkeypatch):
    for value, pure in [("1", True), ("yes", True), (" TRUE ", True), ("on", True), ("0", False), ("", False),
                        ("no", False)]:
        monkeypatch.setenv(loop_kernel.PURE_ENV, value)
        assert loop_kernel.forced_pure() is pure
