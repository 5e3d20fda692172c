"""The level-flight envelope found by trimming (harness/airframes/envelope.py): the search on
synthetic trims whose edges are known (and the opposite: nothing trims), the Zagi's measured
envelope against its declaration and against a hand check of its top speed, and the CLI."""

from __future__ import annotations

import pytest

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
    assert "brick: no level trim at 150 m anywhere from 1 to 100 m/s" in text
    assert "wdot/alpha at 1-39 m/s; udot/throttle at 40-100 m/s" in text
    assert "fly faster" in text and "fly slower" in text and "\n" not in text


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
