"""The roll hold's automatic bandwidth from the bank command's rate limit
(harness/autopilot/roll_rule.py): the aileron a reversal of the bank command asks for, and the
fastest loop that keeps it within full command."""

from __future__ import annotations

import math

import pytest

from harness.autopilot import loop_design as ld, roll_rule as rr

# the 737 of the jsbsim package as tune identifies it at 98.3 m/s: a_phi1 1.34 1/s, a_phi2 2.06
# 1/s^2, aileron 0.35 rad at full command, no servo lag, a 120 Hz frame
A1, A2, FULL, DT = 1.34, 2.06, 0.35, 1.0 / 120.0
RATE = 0.5 * A2 * FULL / A1  # the generic autopilot's bank-command rate limit, rad/s
RANGE = math.radians(40.0)
SATURATION = math.sqrt(A2 * FULL / math.radians(15.0))  # Beard & McLain's rule: 1.66 rad/s


def _peak(w: float, rate: float = RATE) -> float:
    return rr.reversal_peak(A1, A2, ld.design_roll(A1, A2, w, 0.9), rate, RANGE, 0.0, DT)


def test_a_slow_loop_asks_for_the_steady_roll_rates_aileron_and_a_faster_one_for_more():
    # a steady roll at the rate R needs the aileron a_phi1 R / a_phi2 (p' = 0): half of full here
    steady = A1 * RATE / A2
    assert steady == pytest.approx(0.5 * FULL)
    slow, fast = _peak(1.2), _peak(4.0)
    assert steady <= slow <= 1.25 * steady  # a slow loop adds little to it
    assert fast > 1.15 * FULL  # a fast one overshoots the aileron at the reversal


def test_the_bandwidth_is_the_fastest_whose_reversal_stays_within_full_aileron():
    w = rr.reversal_bandwidth(A1, A2, 0.9, 10.0, FULL, RATE, RANGE, 0.0, DT, SATURATION)
    assert _peak(w) <= FULL < _peak(1.02 * w)
    # the 737's: twice the saturation rule's (its lateral case tracked at 3.1 m with it, 5.2 m without)
    assert 1.8 * SATURATION < w < 2.3 * SATURATION


def test_never_slower_than_the_saturation_rule():
    # at the full roll rate a steady roll already takes full aileron: no loop keeps within it
    w = rr.reversal_bandwidth(A1, A2, 0.9, 10.0, FULL, 2.0 * RATE, RANGE, 0.0, DT, SATURATION)
    assert w == SATURATION
    # a fast-rolling light aircraft (a_phi1 40 1/s, a_phi2 150 1/s^2): the search stops at its cap
    sat = math.sqrt(150.0 * FULL / math.radians(15.0))
    w = rr.reversal_bandwidth(40.0, 150.0, 0.9, 10.0, FULL, 0.5 * 150.0 * FULL / 40.0, RANGE, 0.0, DT, sat)
    assert w == pytest.approx(rr.CAP * sat)
