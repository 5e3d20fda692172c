"""The yaw plant of ``aapf-aircraft tune`` seen from the rudder command where the model's FCS
feeds the yaw rate and the sideslip back to the rudder (its own yaw damper, as the A320's)."""

from __future__ import annotations

import numpy as np
import pytest

from harness.autopilot import inner_identify as ii, yaw_fcs

DT = 1.0 / 120.0
V_MPS = 96.0
YB, NB, NR, NDR = -0.175, 1.01, -0.032, -2.32  # the A320's bare airframe at its cruise, as tune fits it


def _doublet_record(rudder) -> ii.Record:
    """A 3 s rudder-command doublet of 0.1 on the bare yaw plant (wings level), the rudder
    ``rudder(u, r, beta)``, integrated as the fit's increments."""
    n = 360
    u = np.array([0.1 if k * DT < 0.5 else (-0.1 if k * DT < 1.0 else 0.0) for k in range(n + 1)])
    u[0] = 0.0
    beta, r, dr = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
    for k in range(n + 1):
        dr[k] = rudder(u[k], r[k], beta[k])
        if k < n:
            beta[k + 1] = beta[k] + DT * (YB * beta[k] - r[k])
            r[k + 1] = r[k] + DT * (NB * beta[k] + NR * r[k] + NDR * dr[k])
    zeros = np.zeros(n + 1)
    return {"time_s": np.arange(n + 1) * DT, "u": u, "r_radps": r, "beta_rad": beta, "rudder_rad": dr,
            "p_radps": zeros, "roll_rad": zeros}


def test_a_rudder_that_follows_the_command_leaves_the_plant_as_fitted():
    rec = _doublet_record(lambda u, r, b: 0.436 * u)
    assert yaw_fcs.rudder_feedback(rec, ii.Actuator(0.436, 0.0)) is None


def test_the_models_own_yaw_damper_is_folded_into_the_plant_the_command_drives():
    # the A320's rudder sum: 0.436 rad per unit of (pedals + 2 r - 5 beta)
    g_u, g_r, g_b = 0.436, 0.436 * 2.0, -0.436 * 5.0
    rec = _doublet_record(lambda u, r, b: g_u * u + g_r * r + g_b * b)
    bare = ii.fit_yaw(rec, V_MPS)
    assert (bare.n_beta, bare.n_r, bare.n_dr) == pytest.approx((NB, NR, NDR), rel=1e-6)
    # the actuator a command step measured with the damper pulling the rudder back
    fb = yaw_fcs.rudder_feedback(rec, ii.Actuator(0.068, 0.172))
    assert fb is not None
    assert (fb.per_command_rad, fb.per_r_s, fb.per_beta, fb.tau_s) == pytest.approx((g_u, g_r, g_b, 0.0), abs=1e-6)
    plant, actuator = yaw_fcs.fold(bare, fb)
    # r' = (N_b + N_dr g_b) beta + (N_r + N_dr g_r) r + N_dr g_u u: the damper's stiffness and damping
    assert plant.n_beta == pytest.approx(NB + NDR * g_b) and plant.n_r == pytest.approx(NR + NDR * g_r)
    assert plant.n_r < 50.0 * NR and plant.n_dr == bare.n_dr and plant.y_beta == bare.y_beta
    assert actuator == ii.Actuator(pytest.approx(g_u), 0.0)


def test_a_rudder_the_state_does_not_explain_either_is_left_alone():
    rng = np.random.default_rng(3)
    rec = _doublet_record(lambda u, r, b: 0.436 * u)
    rec["rudder_rad"] = rec["rudder_rad"] + 0.05 * rng.standard_normal(len(rec["u"]))
    assert yaw_fcs.rudder_feedback(rec, ii.Actuator(0.436, 0.0)) is None
