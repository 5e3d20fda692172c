"""The outer loop's time scale measured on the model (harness/autopilot/outer_tune.py): the ladder
against hand-derived values, the choice rule fed data on both sides of each of its clauses, the
stop at the first rung that does not track, and the experiment's document validating as a
scenario with the gains at the rung's scale."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, strategies as st

from harness.autopilot import outer_tune as ot


def test_the_ladder_steps_down_by_a_fifth_to_one():
    assert ot.ladder(4.604) == [4.604, 3.683, 2.947, 2.357, 1.886, 1.509, 1.207, 1.0]
    assert ot.ladder(1.25) == [1.25, 1.0] and ot.ladder(1.0) == [1.0] and ot.ladder(0.7) == [1.0]
    assert ot.ladder(math.nan) == [1.0]


def R(s: float, rms: float, regime: str = "tracking") -> ot.Rung:
    return ot.Rung(s, regime, rms)


def test_the_smallest_error_is_chosen_where_every_rung_tracks():
    assert ot.choose([R(3.0, 6.0), R(2.4, 4.0), R(1.9, 3.0), R(1.0, 3.5)]).time_scale == 1.9
    assert ot.choose([R(3.0, 6.0), R(2.4, 4.0), R(1.0, 3.0)]).time_scale == 1.0  # the floor: no limit cycle below


def test_the_fastest_that_tracks_beside_a_limit_cycle_is_left_out():
    rungs = [R(2.9, 5.2), R(2.3, 3.9), R(1.9, 3.5), R(1.5, 19.9, "limit_cycle")]
    assert ot.choose(rungs).time_scale == 2.3  # 1.9 has the smaller error but borders the limit cycle
    assert ot.choose(rungs[:3]).time_scale == 1.9  # without the limit cycle it is chosen
    assert ot.choose([R(2.9, 5.2), R(2.3, 30.0, "diverged")]).time_scale == 2.9  # one tracked: kept
    assert ot.choose([R(2.9, math.nan)]) is None and ot.choose([R(2.9, 9.0, "limit_cycle")]) is None


@given(st.lists(st.tuples(st.floats(0.1, 50.0), st.booleans()), min_size=1, max_size=8))
def test_the_choice_tracks_and_never_borders_a_failure(flights):
    rungs = [R(10.0 * 0.8 ** i, rms, "tracking" if ok else "limit_cycle") for i, (rms, ok) in enumerate(flights)]
    chosen, tracked = ot.choose(rungs), [r for r in rungs if r.tracks]
    if not tracked:
        assert chosen is None
        return
    assert chosen.tracks
    fastest = min(r.time_scale for r in tracked)
    if len(tracked) > 1 and any(not r.tracks and r.time_scale < fastest for r in rungs):
        assert chosen.time_scale > fastest
    else:
        assert chosen.rms_3d_m == min(r.rms_3d_m for r in tracked)


def test_measure_stops_at_the_first_rung_that_does_not_track():
    flown: list[float] = []

    def flight(name: str, s: float) -> ot.Rung:
        flown.append(s)
        return R(s, 2.0 * s) if s > 1.5 else R(s, 40.0, "limit_cycle")

    chosen, rungs = ot.measure("x", 3.0, flight)
    assert flown == [3.0, 2.4, 1.92, 1.536, 1.229] and len(rungs) == 5
    assert chosen.time_scale == 1.92  # 1.536 borders the limit cycle at 1.229


def test_a_loop_too_slow_at_the_top_goes_on_down_the_ladder():
    def flight(name: str, s: float) -> ot.Rung:  # a slow oscillation at s_max, a limit cycle below 1.5
        return R(s, 30.0, "limit_cycle") if s > 2.5 or s < 1.5 else R(s, s)

    chosen, rungs = ot.measure("x", 3.0, flight)
    assert [r.time_scale for r in rungs] == [3.0, 2.4, 1.92, 1.536, 1.229]
    assert chosen.time_scale == 1.92  # the slow failure at 3 does not count as a border
    assert ot.choose([R(3.0, 30.0, "limit_cycle"), R(2.4, 4.0)]).time_scale == 2.4


@pytest.mark.parametrize("s", [1.0, 2.5])
def test_the_experiment_is_a_valid_scenario_with_the_gains_at_the_rungs_scale(s):
    from harness.config import scenario_from_dict
    from harness.controllers.registry import controller_spec

    spec = controller_spec("linear_pid")
    defaults = {k: spec.config.model_fields[k].default for k in spec.time_powers}
    doc = ot.experiment("zagi", s, defaults, spec.time_powers)
    scenario = scenario_from_dict(doc)
    c = scenario.controller
    assert c.kp_y == pytest.approx(2.0 / s) and c.ki_x == pytest.approx(0.5 / s ** 2)
    assert c.kd_y == 1.0 and scenario.gusts[0].amplitude_mps == ot.GUST_MPS
    assert scenario.duration_s == ot.EXPERIMENT_DURATION_S


def test_the_lateral_damping_is_kept_while_it_lowers_the_error():
    flown: list[tuple[float, float]] = []

    def flight(name: str, s: float, kd: float) -> ot.Rung:  # more damping tracks faster, best at kd 2
        flown.append((kd, s))
        if s < 2.4 / kd:
            return R(s, 50.0, "limit_cycle")
        return R(s, s if kd == 2.0 else 1.2 * s + 1.0)

    kd, best, ladders = ot.measure_damping("x", R(2.0, 3.0), flight)
    # kd 2: 1.28 borders the limit cycle at 1.024, so 1.6; kd 3 from there: 2.2 m at best
    assert kd == 2.0 and best.time_scale == 1.6 and [k for k, _ in ladders] == [2.0, 3.0]
    assert flown[0] == (2.0, 2.0) and flown[4] == (3.0, 1.6)  # each ladder from the rung chosen before it
    assert ot.measure_damping("x", R(2.0, 1.0), flight)[0] == 1.0  # no gain lowers 1 m by 5 %
    block = ot.outer_loop_block(R(2.0, 3.0), [R(2.0, 3.0)], 2.4, (kd, best, ladders))
    assert "  linear_pid:\n    kd_y: 2\n    time_scale_y: 1.6\n" in block
    assert "linear_pid" not in ot.outer_loop_block(R(2.0, 3.0), [R(2.0, 3.0)], 2.4, (1.0, R(2.0, 3.0), []))


def test_the_lateral_time_scale_is_kept_while_it_lowers_the_error_by_five_percent():
    flown: list[float] = []

    def flight(name: str, s_y: float) -> ot.Rung:  # best at 2.257 (the Camel's), worse beyond
        flown.append(s_y)
        return R(s_y, {2.257: 5.02, 1.805: 5.33}.get(s_y, 9.0))

    best, rungs = ot.measure_lateral("x", R(2.821, 5.78), flight)
    assert best.time_scale == 2.257 and flown == [2.257, 1.805]  # 1.805 worse: stop there
    block = ot.outer_loop_block(R(2.821, 5.78), [R(2.821, 5.78)], 5.29, (1.0, R(2.821, 5.78), []), (best, rungs))
    assert "  linear_pid:\n    kd_y: 1\n    time_scale_y: 2.257\n" in block
    assert "s_y = 2.257 5.02 m, 1.805 5.33 m" in block
    # a rung that lowers the error by less than 5 % is not kept, nor one that does not track
    assert ot.measure_lateral("x", R(2.821, 5.2), flight)[0].time_scale == 2.821
    assert ot.measure_lateral("x", R(2.821, 5.78), lambda n, s: R(s, 1.0, "limit_cycle"))[0].time_scale == 2.821
    unchanged = ot.measure_lateral("x", R(2.821, 5.2), flight)
    assert "linear_pid" not in ot.outer_loop_block(R(2.821, 5.2), [R(2.821, 5.2)], 5.29, (1.0, R(2.821, 5.2), []),
                                                   unchanged)
    assert ot.measure_lateral("x", R(1.0, 5.0), flight) == (R(1.0, 5.0), [])  # nothing faster than 1
    # a ladder that improves at every rung down to its floor finds no edge: the common scale stays
    # (the L410's: 1.49 2.45 m, 1.192 1.63 m, 1 1.44 m, and a 104 m limit cycle in the lateral case)
    l410 = {1.192: 1.63, 1.0: 1.44}
    best, rungs = ot.measure_lateral("x", R(1.49, 2.45), lambda n, s: R(s, l410[s]))
    assert best == R(1.49, 2.45) and [r.time_scale for r in rungs] == [1.192, 1.0]
    # the same ladder with its last rung worse keeps the one before it
    l410[1.0] = 1.9
    assert ot.measure_lateral("x", R(1.49, 2.45), lambda n, s: R(s, l410[s]))[0] == R(1.192, 1.63)


def test_the_experiment_flies_the_lateral_gains_at_their_own_scale():
    from harness.controllers.registry import controller_spec

    spec = controller_spec("linear_pid")
    defaults = {k: spec.config.model_fields[k].default for k in spec.time_powers}
    doc = ot.experiment("zagi", 2.0, defaults, spec.time_powers, {"kd_y": 1.0}, time_scale_y=1.6)
    c = doc["controller"]
    assert c["kp_y"] == pytest.approx(defaults["kp_y"] / 1.6) and c["kp_x"] == pytest.approx(defaults["kp_x"] / 2.0)
    assert ot.experiment("zagi", 2.0, defaults, spec.time_powers)["controller"]["kp_y"] == pytest.approx(
        defaults["kp_y"] / 2.0)


def test_the_speed_feedback_rises_while_the_margin_rises_and_the_error_falls():
    errors = {4.0: 8.41, 5.0: 6.5, 6.25: 5.54, 7.81: 5.81}
    flown: list[float] = []

    def flight(name: str, kd_x: float) -> ot.Rung:
        flown.append(kd_x)
        return R(2.821, errors.get(kd_x, 9.0))

    rising = lambda kd: kd  # noqa: E731  the model's margin rising throughout
    kd, rungs = ot.measure_speed_feedback("x", 4.0, flight, rising)
    assert kd == 6.25 and flown == [4.0, 5.0, 6.25, 7.81]  # 7.81 worse than 6.25: stop
    flown.clear()
    peak = lambda kd: -abs(kd - 5.0)  # noqa: E731  the margin falls above 5
    assert ot.measure_speed_feedback("x", 4.0, flight, peak)[0] == 5.0 and flown == [4.0, 5.0]
    # the first rung lowers the error by less than 5 %, or the default does not track: the default
    assert ot.measure_speed_feedback("x", 4.0, lambda n, k: R(2.821, 8.41 if k == 4.0 else 8.2), rising)[0] == 4.0
    untracked = ot.measure_speed_feedback("x", 4.0, lambda n, k: R(2.821, 50.0, "limit_cycle"), rising)
    assert untracked[0] == 4.0 and len(untracked[1]) == 1


def test_the_experiment_starts_behind_the_point_where_asked():
    doc = ot.experiment("zagi", 2.0, {"kp_x": 2.0}, {"kp_x": -1}, along_track_m=ot.ALONG_TRACK_START_M)
    assert doc["uav"]["along_track_m"] == -20.0
    assert ot.experiment("zagi", 2.0, {"kp_x": 2.0}, {"kp_x": -1})["uav"]["along_track_m"] == 0.0
