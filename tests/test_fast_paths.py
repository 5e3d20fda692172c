"""The loop's fast paths give what the plain paths give, bit for bit.

- :meth:`aapf_pid.NonlinearPID.step` (positional floats in, a plain tuple out) against
  :meth:`~aapf_pid.NonlinearPID.update`, over wide inputs and whole sequences (its state);
- the fused update of :class:`harness.sim.pipeline.UavLoop` (used with the exact own state)
  against its two halves ``act(k, controller.update(sense(k, ...)))`` on the real JSBSim
  model, through gusts, and against a controller without an ``error_law``;
- ``fly`` against ``set_setpoints`` then ``step_many``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from aapf_pid import Gains, NonlinearPID
from harness.backends import STATE_FIELDS
from harness.backends.point_mass import FakeBackend
from harness.config import load_scenario, scenario_from_dict
from harness.controllers import build_controller
from harness.sim.loop import backend_limits, initial_conditions, leader_trajectory
from harness.sim.pipeline import UavLoop

gain = st.one_of(st.just(0.0), st.floats(1e-3, 1e4))
value = st.floats(-500.0, 500.0)
inputs = st.tuples(value, value, value, st.floats(-50.0, 50.0), st.floats(-50.0, 50.0), st.floats(-50.0, 50.0),
                   st.floats(0.0, 30.0), st.floats(-0.5, 0.5))


@settings(max_examples=150, deadline=None)
@given(alpha=st.floats(1e-3, 1e4), others=st.lists(gain, min_size=11, max_size=11),
       x_form=st.sampled_from(["printed", "normalized"]), seq=st.lists(inputs, min_size=1, max_size=6))
def test_step_is_update_bit_for_bit(alpha, others, x_form, seq):
    names = [n for n in Gains.field_names() if n != "alpha"]
    gains = Gains(alpha=alpha, **dict(zip(names, others, strict=True)))
    a, b = NonlinearPID(gains, x_form), NonlinearPID(gains, x_form)
    for ex, ey, ez, rx, ry, rz, speed, rate in seq:
        out = a.update((ex, ey, ez), (rx, ry, rz), leader_speed_mps=speed, leader_course_rate_radps=rate, dt_s=0.025)
        flat = b.step(ex, ey, ez, rx, ry, rz, speed, rate, 0.025)
        assert type(flat) is tuple
        assert flat == tuple(out.terms().values())  # the logged terms, in TERM_NAMES order
        assert [type(v) for v in flat] == [type(v) for v in out[0] + out[1:]]  # the flags stay bools
        assert a.accumulators_ms == b.accumulators_ms


@pytest.mark.parametrize("bad", [dict(dt_s=0.0), dict(dt_s=math.nan), dict(leader_speed_mps=-1.0),
                                 dict(ex=math.inf), dict(ry=math.nan), dict(rate=math.inf), dict(ex=1e308, ey=1e308)])
def test_step_refuses_what_update_refuses_with_the_same_message(bad):
    kw = dict(ex=1.0, ey=2.0, ez=0.5, rx=0.1, ry=0.2, rz=0.0, leader_speed_mps=15.0, rate=0.0, dt_s=0.025) | bad
    a, b = NonlinearPID(Gains()), NonlinearPID(Gains())
    with pytest.raises(ValueError) as by_update:
        a.update((kw["ex"], kw["ey"], kw["ez"]), (kw["rx"], kw["ry"], kw["rz"]),
                 leader_speed_mps=kw["leader_speed_mps"], leader_course_rate_radps=kw["rate"], dt_s=kw["dt_s"])
    with pytest.raises(ValueError) as by_step:
        b.step(*kw.values())
    assert str(by_step.value) == str(by_update.value)
    assert b.accumulators_ms == (0.0, 0.0, 0.0)  # no state changed


def _fly(scenario, backend, halves: bool, controller=None):
    path, traj = leader_trajectory(scenario)
    limits = backend_limits(scenario)
    controller = controller or build_controller(scenario.controller, limits)
    uav = UavLoop(scenario, backend, controller, initial_conditions(scenario, traj), limits, path.course_rad)
    dt = 1.0 / scenario.controller_rate_hz
    for k in range(scenario.n_updates):
        args = (k, k * dt, float(traj.north_m[k]), float(traj.east_m[k]), float(traj.alt_m[k]),
                float(traj.course_rad[k]), float(traj.speed_mps[k]), float(traj.course_rate_radps[k]),
                float(traj.vertical_speed_mps[k]), None)
        if halves:
            inp = uav.sense(*args)
            cause = uav.cause if inp is None else uav.act(k, controller.update(inp))
        else:
            cause = uav.update(*args)
        if cause is not None:
            return uav.log(k + 1).copy(), cause
    return uav.log(scenario.n_updates).copy(), None


# the raw log's columns the fused update does not read on JSBSim (time_s, p, q, r: NaN there)
UNREAD = [STATE_FIELDS.index(f) for f in ("time_s", "p_radps", "q_radps", "r_radps")]


def _same(a, b, unread=()):
    assert a.shape == b.shape
    keep = [i for i in range(a.shape[1]) if i not in unread]
    a, b = a[:, keep], b[:, keep]
    assert ((a == b) | (np.isnan(a) & np.isnan(b))).all()


def test_the_fused_update_is_its_two_halves_on_jsbsim_through_gusts():
    from harness.backends.jsbsim import JSBSimBackend

    sc = load_scenario("scenarios/combined.yaml", {"duration_s": 80.0})  # gusts from 50 s on
    assert sc.gusts
    make = lambda: JSBSimBackend(aircraft=sc.aircraft, sim_rate_hz=sc.sim_rate_hz)  # noqa: E731
    fused, cause = _fly(sc, make(), halves=False)
    halves, cause_h = _fly(sc, make(), halves=True)
    _same(fused, halves, UNREAD)
    assert np.isnan(fused[:, UNREAD]).all() and np.isfinite(halves[:, UNREAD]).all()
    assert cause == cause_h


def test_the_loop_read_is_the_state_read_less_time_and_the_body_rates():
    from harness.backends.jsbsim import JSBSimBackend

    sc = load_scenario("scenarios/combined.yaml")
    path, traj = leader_trajectory(sc)
    be = JSBSimBackend(aircraft=sc.aircraft, sim_rate_hz=sc.sim_rate_hz)
    be.initialize(initial_conditions(sc, traj), backend_limits(sc))
    for _ in range(3):
        be.fly(0.4, 0.05, 16.0, 7)
        full, loop = be.state_values(), be.loop_values()
        assert len(loop) == len(full) == len(STATE_FIELDS)
        assert [v for i, v in enumerate(loop) if i not in UNREAD] == [v for i, v in enumerate(full) if i not in UNREAD]
        assert all(math.isnan(loop[i]) for i in UNREAD) and full[16] != 0.0  # the rates exist, unread


class _NoFastPath:
    """The AAPF-PID adapter without its error_law: the loop calls ``update``."""

    def __init__(self, inner):
        self._inner, self.term_names = inner, inner.term_names

    def reset(self):
        self._inner.reset()

    def update(self, inp):
        return self._inner.update(inp)


FAKE = {
    "duration_s": 30,
    "leader": {"alt_m": 150, "course_deg": 30, "speed": {"initial_mps": 12, "final_mps": 15, "ramp_s": 3},
               "segments": [{"type": "straight", "duration_s": 10}, {"type": "turn", "duration_s": 15,
                                                                     "course_rate_deg_s": 4}]},
    "uav": {"along_track_m": -20, "cross_track_m": -10, "vertical_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1,
                   "delta_dz": 1},
    "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 5, "length_m": 30, "start_s": 8.01,
               "reverse_s": 14.017}],
}


def test_the_error_law_is_the_controllers_update_in_the_loop():
    sc = scenario_from_dict(FAKE)
    fast, cause = _fly(sc, FakeBackend(), halves=False)
    slow, cause_s = _fly(sc, FakeBackend(), halves=False,
                         controller=_NoFastPath(build_controller(sc.controller, backend_limits(sc))))
    assert build_controller(sc.controller, backend_limits(sc)).error_law is not None
    _same(fast, slow)
    assert cause == cause_s


def test_fly_is_set_setpoints_then_step_many():
    from harness.backends.jsbsim import JSBSimBackend

    sc = load_scenario("scenarios/lateral.yaml")
    path, traj = leader_trajectory(sc)
    a, b = (JSBSimBackend(aircraft=sc.aircraft, sim_rate_hz=sc.sim_rate_hz) for _ in range(2))
    for be in (a, b):
        be.initialize(initial_conditions(sc, traj), backend_limits(sc))
    for heading, pitch, air in ((0.3, 0.05, 16.0), (6.0, -0.02, 13.0)):
        a.fly(heading, pitch, air, 3)
        b.set_setpoints(heading_rad=heading, pitch_rad=pitch, airspeed_mps=air)
        b.step_many(3)
        assert a.state_values() == b.state_values()
