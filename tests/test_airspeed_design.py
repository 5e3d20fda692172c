"""The airspeed plant of a slow engine (harness/autopilot/inner_identify.py): an engine lag longer
than the fit's first bound found from a longer record."""

from __future__ import annotations

import numpy as np
import pytest

from harness.autopilot import inner_identify as ii

DT = 1.0 / 120.0
# Camel's throttle response at 36.6 m/s, fitted over a 30 s record
CAMEL = (0.113, 2.65, 7.67)


def _throttle_step(a_v: float, b_v: float, tau_s: float, seconds: float, du: float = 0.1) -> dict[str, np.ndarray]:
    n = int(round(seconds / DT)) + 1
    u = np.r_[0.0, np.full(n - 1, du)]
    x = ii.engine_lagged(u, tau_s, DT)
    v = np.full(n, 36.6)
    for k in range(1, n):
        v[k] = v[k - 1] + DT * (-a_v * (v[k - 1] - 36.6) + b_v * x[k])
    return {"time_s": np.arange(n) * DT, "u": u, "airspeed_mps": v}


def test_a_lag_longer_than_the_bound_is_found_from_a_longer_record():
    short = ii.fit_airspeed(_throttle_step(*CAMEL, 10.0))
    assert ii.engine_lag_bounded(short)  # the first search stops at its bound
    assert short.engine_tau_s == pytest.approx(ii.ENGINE_TAU_MAX_S, rel=1e-6)
    long = ii.fit_airspeed(_throttle_step(*CAMEL, 30.0), (0.01, 30.0))
    assert (long.a_v, long.b_v, long.engine_tau_s) == pytest.approx(CAMEL, rel=1e-4)
    # the opposite data: a propeller's spin-up (c172x's 1.4 s) is inside the bound
    assert not ii.engine_lag_bounded(ii.fit_airspeed(_throttle_step(0.03, 4.4, 1.4, 10.0)))
