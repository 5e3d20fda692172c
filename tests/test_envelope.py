"""The level-flight envelope found by trimming (harness/airframes/envelope.py): the search on
synthetic trims whose edges are known (and the opposite: nothing trims), the Zagi's measured
envelope against its declaration and against a hand check of its top speed, and the CLI."""

from __future__ import annotations

import pytest

from harness.airframes import envelope
from harness.airframes.envelope import EnvelopeError, _Trim, declaration_block, find_envelope, search
from harness.backends.base import InitialConditions
from harness.cli import aircraft as cli
from harness.core.aircraft import load_aircraft


def _fake(lo: float, hi: float, below: str = "wdot/alpha", above: str = "udot/throttle"):
    """Trims between lo and hi; the elevator runs linearly from -1 at lo to -0.2 at hi, the
    throttle from 0.3 to 1 (so the controls run out exactly at the edges)."""
    calls = []

    def trim(v: float) -> _Trim:
        calls.append(v)
        frac = (v - lo) / (hi - lo)
        ok = lo <= v <= hi
        axis = "" if ok else (below if v < lo else above)
        return _Trim(v, ok, axis, 0.3 + 0.7 * frac, -1.0 + 0.8 * frac)

    return trim, calls


def test_search_finds_both_edges_within_the_resolution_and_the_middle_as_cruise():
    trim, calls = _fake(12.34, 30.71)
    env = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05)
    assert 12.34 <= env.min_level_mps <= 12.34 + 0.06 and 30.71 - 0.06 <= env.max_level_mps <= 30.71
    assert env.cruise_mps == pytest.approx((env.min_level_mps + env.max_level_mps) / 2, abs=0.006)
    assert env.min_limited_by.startswith("wdot/alpha at 12.3")
    assert env.max_limited_by.startswith("udot/throttle at 30.7")
    assert len(calls) < 45  # 1..31 m/s scanned, then about 5 bisections per edge
    assert all(trim(v).ok for v in (env.min_level_mps, env.max_level_mps))  # each declared end trims


def test_an_edge_jsbsim_does_not_name_is_the_control_that_runs_out():
    trim, _ = _fake(9.44, 23.56, below="", above="")
    env = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05)
    assert env.min_limited_by.startswith("qdot/elevator") and "extrapolated" in env.min_limited_by
    assert env.max_limited_by.startswith("udot/throttle") and "extrapolated" in env.max_limited_by


def test_nothing_trims_says_which_axis_failed_over_which_speeds_and_what_to_try():
    def trim(v: float) -> _Trim:
        return _Trim(v, False, "wdot/alpha" if v < 40 else "udot/throttle", 0.5, 0.0)

    with pytest.raises(EnvelopeError) as err:
        search(trim, name="brick", altitude_m=150.0, resolution_mps=0.05)
    text = str(err.value)
    assert "brick: no level trim at 150 m anywhere from 1 to 100 m/s, the search's cap" in text
    # the scan's grid: 1 m/s steps to 20 m/s, then 10 % (whole m/s): ... 36, 39, 42, ... 97, 100
    assert "wdot/alpha at 1-39 m/s; udot/throttle at 42-100 m/s" in text
    assert "fly faster" in text and "fly slower" in text and "\n" not in text


def test_a_wing_short_of_lift_up_to_the_cap_is_told_so():
    """Concorde's case: every speed up to the cap fails on the angle of attack."""
    with pytest.raises(EnvelopeError) as err:
        search(lambda v: _Trim(v, False, "wdot/alpha", 0.5, 0.0), name="dart", altitude_m=150.0,
               resolution_mps=0.05, floor_mps=60.0)
    assert ("from 60 to 100 m/s, the search's cap: the harness flies no faster, and dart's wing lacks the lift for "
            "level flight up to it") in str(err.value)


def test_the_scan_from_the_lift_floor_finds_the_ends_of_a_scan_from_1_mps_in_fewer_trims(monkeypatch):
    """The scan starts where a lift coefficient of 3 would hold the weight and steps 10 % above
    20 m/s while nothing trims; each edge is then bisected on whole speeds to the neighbours a
    1 m/s scan would have found, so the ends are the same, speed for speed."""
    import harness.airframes.envelope as envelope

    trim, calls = _fake(47.3, 61.8)
    with monkeypatch.context() as m:
        m.setattr(envelope, "SCAN_STEP_FRACTION", 0.0)  # 1 m/s steps all the way: the plain scan
        from_one = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05)
    failed_one = [v for v in calls if v < 47.3]
    calls.clear()
    from_floor = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05, floor_mps=26.3)
    failed_floor = [v for v in calls if v < 47.3]
    assert (from_floor.min_level_mps, from_floor.max_level_mps) == (from_one.min_level_mps, from_one.max_level_mps)
    # the failed trims below the stall (JSBSim's costly ones): 1, 2, ... 47 against 26, 28, 30, 33, ... 46
    assert calls[:3] == [26.0, 28.0, 30.0] and len(failed_one) >= 47 and len(failed_floor) <= 15, failed_floor


def test_a_floor_that_already_trims_walks_down_to_the_edge():
    trim, calls = _fake(12.34, 30.71)
    env = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05, floor_mps=15.0)
    assert 12.34 <= env.min_level_mps <= 12.40 and calls[:4] == [15.0, 14.0, 13.0, 12.0]


def test_the_cap_is_said_not_silent():
    trim, _ = _fake(40.0, 180.0)
    env = search(trim, name="fast", altitude_m=150.0, resolution_mps=0.05)
    assert env.max_level_mps == 100.0
    assert env.max_limited_by.startswith("100 m/s, the search's cap (the harness flies no faster), trims")


def test_the_top_end_names_the_control_at_its_end_never_fly_faster():
    trim, _ = _fake(12.34, 30.71)  # the throttle reaches 1 at the top
    env = search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05)
    assert "udot/throttle at 30.7" in env.max_limited_by and "the throttle at full" in env.max_limited_by

    def alpha_gap(v: float) -> _Trim:  # the angle of attack's iteration gives up; throttle and elevator inside
        ok = 12.34 <= v <= 30.71
        return _Trim(v, ok, "" if ok else "wdot/alpha", 0.6, -0.2, 4.0)

    flaky = search(alpha_gap, name="fake", altitude_m=150.0, resolution_mps=0.05)
    assert "wdot/alpha at 30.7" in flaky.max_limited_by and "not the throttle nor the elevator" in flaky.max_limited_by
    assert "faster" not in flaky.max_limited_by


def test_a_declared_end_that_does_not_trim_moves_inwards_until_one_does():
    """A trim's convergence is not monotone at an edge: the rounded end is trimmed again and
    moved inwards 0.01 m/s at a time until it trims, so `check` trims it."""
    trim, _ = _fake(12.34, 30.71)

    def flaky(v: float) -> _Trim:
        t = trim(v)
        return t if round(v, 3) not in (30.68, 30.67) else _Trim(v, False, "wdot/alpha", t.throttle, t.elevator)

    env = search(flaky, name="fake", altitude_m=150.0, resolution_mps=0.05)
    assert env.max_level_mps == 30.66 and flaky(env.max_level_mps).ok  # 30.6875 trimmed: 30.68, 30.67 do not


def test_a_single_trimmed_speed_is_no_envelope_and_one_line():
    trim, _ = _fake(30.0, 30.004)
    with pytest.raises(EnvelopeError) as err:
        search(trim, name="pin", altitude_m=150.0, resolution_mps=0.05)
    assert "pin: trims level at 150 m only at 30.00-30.00 m/s, no range of speeds to fly" in str(err.value)
    assert "\n" not in str(err.value)


def test_the_zagis_declared_envelope_is_what_find_envelope_measures():
    declared = load_aircraft("zagi").envelope
    assert declared is not None, "aapf-aircraft envelope zagi"
    env = find_envelope("zagi")
    assert (env.min_level_mps, env.max_level_mps, env.cruise_mps) == (
        declared.min_level_mps, declared.max_level_mps, declared.cruise_mps)
    assert env.min_limited_by.startswith("wdot/alpha") and env.max_limited_by.startswith("udot/throttle")


def test_the_zagis_top_speed_against_a_hand_check(zagi, paper_limits):
    """Hand check of the top end: level flight ends where the trimmed throttle reaches 1. The
    trims at 23 and 24 m/s (throttle 0.920 and 0.997 at 150 m, docs/aircraft_results.md's rise of about
    0.08 per m/s) put that speed at 24 + (1 - 0.997) / 0.077 = 24.04 m/s by linear
    interpolation; the declared max_level_mps (rounded down to 0.01) is within the search's
    0.05 m/s of it, and a trim 0.1 m/s above it fails on udot, the throttle's axis."""
    t23, t24 = (zagi.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, v), paper_limits).throttle
                for v in (23.0, 24.0))
    v_full = 24.0 + (1.0 - t24) / (t24 - t23)
    assert v_full == pytest.approx(24.04, abs=0.01)
    top = load_aircraft("zagi").envelope.max_level_mps
    assert abs(top - v_full) <= 0.06
    above = zagi.initialize(InitialConditions(52.0, 21.0, 150.0, 0.0, top + 0.1), paper_limits)
    assert not above.ok and above.axis == "udot/throttle"


def test_the_block_round_trips_through_the_declaration(tmp_path):
    import yaml

    from harness.core.aircraft import Envelope

    env = Envelope(min_level_mps=9.22, max_level_mps=24.03, cruise_mps=16.62, found_by='a "quoted" way',
                   min_limited_by="wdot/alpha at 9.19 m/s", max_limited_by="udot/throttle at 24.06 m/s")
    back = Envelope.model_validate(yaml.safe_load(declaration_block("zagi", env))["envelope"])
    assert back == env


def test_cli_envelope_dry_run_prints_and_bad_input_is_one_line(capsys):
    assert cli.main(["envelope", "zagi", "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert "zagi: level flight at 150 m from 9.22 m/s" in out and "wrote" not in out
    assert cli.main(["envelope", "zagi", "--altitude", "-5"]) == 2
    assert cli.main(["envelope", "no_such", "--dry-run"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "--altitude" in err[0] and "no such aircraft" in err[1]


def test_progress_is_told_every_trim():
    trim, calls = _fake(12.34, 30.71)
    seen: list[tuple[float, bool, int]] = []
    search(trim, name="fake", altitude_m=150.0, resolution_mps=0.05, progress=lambda v, ok, n: seen.append((v, ok, n)))
    assert [v for v, _, _ in seen] == calls and [n for _, _, n in seen] == list(range(1, len(calls) + 1))
    assert [ok for _, ok, _ in seen] == [12.34 <= v <= 30.71 for v in calls]


def test_the_advice_past_the_cruise_never_says_fly_faster():
    """A trim that fails above the cruise on the angle of attack (c310's gap at 52.5 m/s) is
    told to fly slower; the throttle below it, to fly faster."""
    from harness.backends.trim_axes import failure_message, what_to_try

    top = failure_message("wdot/alpha", airspeed_mps=52.5, alt_m=150.0, mode="full", said="", side="high")
    assert "fly slower" in top and "faster" not in top
    assert "fly faster" in what_to_try("udot/throttle", "low") and "fly slower" in what_to_try("udot/throttle", "high")
    assert what_to_try("wdot/alpha") == what_to_try("wdot/alpha", "low")  # unknown side: as before


def _gapped(gap: tuple[float, float], axis: str = "wdot/alpha", throttle: float = 0.67):
    """The c310's trims as measured: level from 47.2 to 92.5 m/s but JSBSim's trim failing inside,
    over ``gap``, naming ``axis``, with the throttle at ``throttle`` there (the top: the throttle at full)."""
    def trim(v: float) -> _Trim:
        if gap[0] <= v <= gap[1]:
            return _Trim(v, False, axis, 0.5, 0.0)
        if not 47.2 <= v <= 92.5:
            return _Trim(v, False, "wdot/alpha" if v < 47.2 else "udot/throttle", 0.5, 0.0)
        return _Trim(v, True, "", throttle if v < gap[0] else 0.7 + 0.3 * (v - 57) / 35.5, -0.1)

    return trim


def test_a_trim_that_fails_inside_with_the_controls_to_spare_is_looked_past():
    env = search(_gapped((50.5, 56.5)), name="c310", altitude_m=150.0, resolution_mps=0.05)
    assert env.min_level_mps == pytest.approx(47.2, abs=0.06) and env.max_level_mps == pytest.approx(92.5, abs=0.06)
    assert "did not converge at 51-56 m/s" in env.found_by and env.max_limited_by.startswith("udot/throttle")


@pytest.mark.parametrize("axis, throttle", [("udot/throttle", 0.67), ("qdot/elevator", 0.67), ("wdot/alpha", 0.97)])
def test_a_failure_at_a_control_or_with_a_control_at_its_end_ends_the_run(axis, throttle):
    env = search(_gapped((50.5, 56.5), axis, throttle), name="c310", altitude_m=150.0, resolution_mps=0.05)
    assert env.max_level_mps == pytest.approx(50.5, abs=0.06) and "did not converge" not in env.found_by


def test_a_gap_wider_than_the_tries_ends_the_run():
    # GAP_TRIES failed whole speeds are bridged (the test above), one more is not
    env = search(_gapped((50.5, 51.5 + envelope.GAP_TRIES)), name="c310", altitude_m=150.0, resolution_mps=0.05)
    assert env.max_level_mps == pytest.approx(50.5, abs=0.06)
def test_engines_stopped_by_the_trim_at_the_first_speeds_end_the_search_in_three_trims():
    tried: list[float] = []

    def stopped(v: float) -> _Trim:
        tried.append(v)
        return _Trim(v, False, "udot/throttle", 0.5, 0.0, stopped=True)

    with pytest.raises(EnvelopeError, match=r"engines stopped in JSBSim's trim at each of the first 3 speeds"):
        search(stopped, name="b314", altitude_m=150.0, resolution_mps=0.05, floor_mps=27.0)
    assert tried == [27.0, 29.0, 31.0]
    # opposite data: engines that stop only below the stall, then run, give the envelope
    fake, _ = _fake(30.0, 60.0)

    def low_stops(v: float) -> _Trim:
        t = fake(v)
        return t if v >= 29.0 else _Trim(v, False, "wdot/alpha", 0.5, 0.0, stopped=True)

    env = search(low_stops, name="x", altitude_m=150.0, resolution_mps=0.05, floor_mps=27.0)
    assert env.min_level_mps == pytest.approx(30.0, abs=0.06) and env.max_level_mps == pytest.approx(60.0, abs=0.06)
