"""One per-update pipeline (harness.sim.pipeline) for the plain run and every follower.

On the point mass (fast; the JSBSim case of the formation is in tests/test_formation.py):
a plain run is a formation of one follower of a virtual leader through an exact link from a
zero slot, bit for bit; the navigation seam (``own_state``) is the exact state when absent
and when it hands the state back, and a biased own position moves the UAV by the bias.
"""

from __future__ import annotations

import numpy as np
from _point_mass_scenario import BASE

from harness import api
from harness.backends.point_mass import FakeBackend, PointMassConfig, build
from harness.config import scenario_from_dict
from harness.controllers import build_controller
from harness.sim.formation import run_formation
from harness.sim.log_table import timeseries_array
from harness.sim.loop import backend_limits, fly_route, initial_conditions, leader_trajectory, run_scenario
from harness.sim.pipeline import UavLoop


def _fly(raw: dict, own_state=None) -> tuple[np.ndarray, UavLoop]:
    sc = scenario_from_dict(raw)
    path, traj = leader_trajectory(sc)
    limits = backend_limits(sc)
    uav = UavLoop(sc, FakeBackend(), build_controller(sc.controller, limits), initial_conditions(sc, traj), limits,
                  path.course_rad, own_state=own_state)
    rows = fly_route(uav, traj, sc.controller_rate_hz)
    return timeseries_array(uav.log(rows), traj, sc.controller_rate_hz, uav.columns), uav


def test_the_plain_run_is_a_formation_of_one_follower_of_a_virtual_leader() -> None:
    """Gusts starting and reversing between samples, the normalized AAPF-PID: the same bits."""
    sc = scenario_from_dict(BASE)
    plain = run_scenario(sc, backend=FakeBackend())
    raw = sc.canonical_dict()
    raw["followers"] = [{"aircraft": sc.aircraft, "controller": raw["controller"], "start": raw["uav"]}]
    res = run_formation(scenario_from_dict(raw), backend_factory=lambda s: build(s, PointMassConfig()))
    follower = res.followers[0]
    assert follower.columns == plain.columns
    assert follower.data.tobytes() == plain.data.tobytes()
    assert follower.divergence == plain.divergence is None


def test_the_exact_own_state_is_the_default_bit_for_bit() -> None:
    """``own_state`` handing back the state (itself, or an equal copy) takes the general
    branch (the true error computed apart from the controller's) and gives the same bits."""
    exact, _ = _fly(BASE)
    assert exact.tobytes() == api.run(scenario_from_dict(BASE), backend=FakeBackend()).data.tobytes()
    for own in (lambda t, st: st, lambda t, st: tuple(st)):
        same, _ = _fly(BASE, own)
        assert same.tobytes() == exact.tobytes()


def test_a_biased_own_position_moves_the_uav_by_the_bias() -> None:
    """The UAV believes it is 5 m further north than it is (a GNSS bias). The controller
    drives the error it knows, so the true error settles 5 m more northward: on a route due
    north, 5 m more along track (the point's x axis is north) and no more across. The error
    the controller was given is the true one minus the bias's x component, to rounding."""
    raw = {**BASE, "duration_s": 40, "gusts": [], "leader": {**BASE["leader"], "course_deg": 0}}
    bias = 5.0
    exact, _ = _fly(raw)
    biased, uav = _fly(raw, lambda t, st: (st[0], st[1] + bias, *st[2:]))
    cols = list(uav.columns)
    ex, ey = cols.index("error_x_m"), cols.index("error_y_m")
    tail = slice(-400, None)  # the last 10 s at 40 Hz
    shift_x = float(np.mean(biased[tail, ex]) - np.mean(exact[tail, ex]))
    shift_y = float(np.mean(biased[tail, ey]) - np.mean(exact[tail, ey]))
    assert abs(shift_x - bias) < 0.25, shift_x
    assert abs(shift_y) < 0.25, shift_y
    assert abs(uav.known_error[0] - (biased[-1, ex] - bias)) < 1e-9
    assert abs(uav.known_error[1] - biased[-1, ey]) < 1e-9
