"""May one JSBSim model serve many runs? Only as far as it reproduces a fresh start exactly.

Scenario A is flown on a freshly constructed backend; then B and A are flown one after the
other on one backend object; A's time series must be byte-identical both times, whatever B
was (other initial conditions, turbulence, a divergence mid-flight, a failed trim).

- The default ``JSBSimBackend`` loads the model afresh in every ``initialize`` after the
  first: reusing the *object* is exact (the first test). It saves nothing measurable (the
  load is most of the construction), so the harness builds a backend per run.
- Reusing the *loaded model* (JSBSim's ``reset_to_initial_conditions(0)``, then the propeller
  spin-up and the usual ICs and trim on the same ``FGFDMExec``) would save the XML load
  (about 3 ms a run) but is not exact with JSBSim 1.3.3: the initial-condition object keeps
  the previous run's position, attitude and wind residue, the spin-up then runs at another
  latitude, and A's trim differs in the last bits (airspeed 7e-15 m/s): 9e-11 at most over
  the lateral run, a different flight (1.8e4 in ``term_vel_x``) with turbulence. So reuse
  is not enabled; the second test records that, as an expected failure, and will say so
  (XPASS) if a JSBSim release ever makes the reset exact.
"""

from __future__ import annotations

import pytest

from harness.backends import engines
from harness.backends.jsbsim import JSBSimBackend
from harness.config import load_scenario
from harness.sim.loop import run_scenario

A_SCENARIOS = {
    "lateral gusts": ("scenarios/lateral.yaml", {}),
    "combined gusts + turbulence": ("scenarios/combined.yaml", {
        "turbulence.kind": "milspec", "turbulence.windspeed_20ft_mps": 5.0, "turbulence.severity": 3, "seed": 4}),
}
B_SCENARIOS = {
    "turn": ("scenarios/turn.yaml", {"duration_s": 40}),
    "other initial conditions": ("scenarios/lateral.yaml", {
        "duration_s": 30, "uav.airspeed_mps": 12.0, "leader.alt_m": 300.0, "leader.course_deg": 135.0,
        "uav.heading_offset_deg": 40.0, "gusts": []}),
    "turbulence": ("scenarios/longitudinal.yaml", {
        "duration_s": 30, "turbulence.kind": "tustin", "turbulence.windspeed_20ft_mps": 8.0,
        "turbulence.severity": 5, "seed": 9, "gusts": []}),
    "diverged mid-flight": ("scenarios/lateral.yaml", {  # at 6.2 s
        "divergence.max_error_m": 5.0, "uav.along_track_m": -3.0, "uav.cross_track_m": -1.0}),
    # 4 m/s is outside the Zagi's envelope, so refused at load (docs/limits.md): set after validation
    "untrimmable": ("scenarios/lateral.yaml", {"duration_s": 5, "gusts": []},
                    {"uav": {"airspeed_mps": 4.0}, "limits": {"airspeed_min_mps": 2.0}}),
}


def _scenario(spec):
    path, overrides, *after = spec
    sc = load_scenario(path, overrides)
    for part, values in (after[0] if after else {}).items():
        sc = sc.model_copy(update={part: getattr(sc, part).model_copy(update=values)})
    return sc


def _fingerprint(result):
    frame = result.timeseries
    return (tuple(frame.columns), frame.to_numpy().tobytes(), result.trim, result.divergence)


@pytest.fixture(scope="module")
def fresh():
    """A's results on a freshly constructed backend (the reference)."""
    out = {}
    for name, spec in A_SCENARIOS.items():
        sc = _scenario(spec)
        out[name] = _fingerprint(run_scenario(sc, backend=JSBSimBackend(aircraft=sc.aircraft,
                                                                       sim_rate_hz=sc.sim_rate_hz)))
    return out


def _fly_b(backend, b_name):
    res = run_scenario(_scenario(B_SCENARIOS[b_name]), backend=backend)
    if b_name == "diverged mid-flight":
        assert res.status == "diverged" and res.timeseries.time_s.iloc[-1] > 1.0, res.divergence
    if b_name == "untrimmable":
        assert not res.trim.ok
    return res


def _assert_a_as_fresh(fresh, backend, b_name, before_a=lambda backend: None):
    for a_name, spec in A_SCENARIOS.items():
        before_a(backend)
        got = _fingerprint(run_scenario(_scenario(spec), backend=backend))
        ref = fresh[a_name]
        assert got[0] == ref[0]
        assert got[2] == ref[2], f"{a_name} after {b_name}: trim differs"
        assert got[1] == ref[1], f"{a_name} after {b_name}: time series differ"
        assert got[3] == ref[3]


@pytest.mark.parametrize("b_name", list(B_SCENARIOS))
def test_a_after_b_on_the_same_backend_object_is_byte_identical(fresh, b_name):
    backend = JSBSimBackend()
    _fly_b(backend, b_name)
    _assert_a_as_fresh(fresh, backend, b_name)


@pytest.mark.xfail(reason="JSBSim 1.3.3's reset_to_initial_conditions is not a fresh start (module docstring)",
                   strict=False)
def test_a_after_b_on_a_reset_model_would_be_byte_identical(fresh):
    backend = JSBSimBackend()
    fdm = backend._fdm

    def reset_instead_of_load(b):  # the reuse that is not enabled: same FGFDMExec, reset, spin-up
        b._fdm.reset_to_initial_conditions(0)
        engines.start_engines(b._model, b.spec, b.dt_s)
        b._fresh = True  # so initialize does not load the model again

    for b_name in B_SCENARIOS:
        _fly_b(backend, b_name)
        _assert_a_as_fresh(fresh, backend, b_name, before_a=reset_instead_of_load)
        assert backend._fdm is fdm
