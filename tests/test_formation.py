"""Formation flight: the datalink model, the formation loop, its outputs.

The datalink tests are pure (no flight model); the loop tests fly the point mass where the
aircraft does not matter (separation, determinism) and the JSBSim Zagi where it does (the
plain run bit for bit, a follower of a leader aircraft settling in its slot).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from harness import api
from harness.backends.point_mass import PointMassConfig, build
from harness.config import ScenarioError, load_scenario, scenario_from_dict
from harness.config.formation import Datalink
from harness.sim.datalink import LeaderState, Link
from harness.sim.formation import run_formation

DT = 1.0 / 40.0


def _circle(t: float, speed: float = 15.0, rate: float = 0.05) -> LeaderState:
    """A leader on a circle through the origin heading north, turning right (analytic)."""
    r = speed / rate
    course = rate * t
    return LeaderState(t, r * math.sin(course), r * (1.0 - math.cos(course)), 150.0 + 0.5 * t, course, speed, rate,
                       0.5)


def _fly_link(cfg: Datalink, seed: int, n: int = 2000) -> np.ndarray:
    link = Link(cfg, seed, DT)
    return np.array([tuple(link.estimate(_circle(k * DT))) for k in range(n)])


NOISY = Datalink(rate_hz=5, latency_s=0.25, position_noise_m=1.0, vertical_noise_m=1.5, velocity_noise_mps=0.2,
                 dropout_probability=0.3, burst_s=1.0, estimator="filter", course_rate="differenced")


def test_exact_link_returns_the_truth_itself() -> None:
    link = Link(Datalink(), 0, DT)
    assert Datalink().exact
    for k in range(5):
        truth = _circle(k * DT)
        assert link.estimate(truth) is truth


def test_noisy_link_is_seeded_and_deterministic() -> None:
    a, b, c = _fly_link(NOISY, 7), _fly_link(NOISY, 7), _fly_link(NOISY, 8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    # ... and noisy: not the truth
    truth = np.array([tuple(_circle(k * DT)) for k in range(len(a))])
    assert np.max(np.abs(a[:, 1] - truth[:, 1])) > 0.5


def test_latency_hold_is_the_state_one_latency_ago() -> None:
    """Messages every update, 0.25 s late, held: the estimate at t is the truth at t - 0.25
    (10 updates), and at the start the briefing (the state at t = 0)."""
    link = Link(Datalink(latency_s=0.25, estimator="hold", rate_hz=40), 0, DT)
    for k in range(100):
        est = link.estimate(_circle(k * DT))
        ref = _circle(max(k - 10, 0) * DT)
        assert (est.north_m, est.east_m, est.alt_m, est.course_rad) == (ref.north_m, ref.east_m, ref.alt_m,
                                                                        ref.course_rad)
        assert est.time_s == k * DT
        assert link.age_s == pytest.approx(min(k, 10) * DT)


def test_extrapolation_is_exact_on_a_circle() -> None:
    """Dead reckoning on the arc (chord rule) recovers the true state on a constant turn,
    whatever the latency and message rate (no noise)."""
    link = Link(Datalink(rate_hz=5, latency_s=0.3, estimator="extrapolate"), 0, DT)
    for k in range(400):
        truth = _circle(k * DT)
        est = link.estimate(truth)
        assert est.north_m == pytest.approx(truth.north_m, abs=1e-9)
        assert est.east_m == pytest.approx(truth.east_m, abs=1e-9)
        assert est.alt_m == pytest.approx(truth.alt_m, abs=1e-9)
        assert est.course_rad == pytest.approx(truth.course_rad, abs=1e-12)


def test_rate_and_dropouts_count_as_configured() -> None:
    """5 Hz for 100 s is 500 messages; independent drops at p = 0.2 lose about a fifth
    (binomial: 3 sigma is 27); bursts of mean 1 s keep the loss rate but lose them in runs."""
    for burst in (0.0, 1.0):
        link = Link(Datalink(rate_hz=5, dropout_probability=0.2, burst_s=burst), 3, DT)
        for k in range(4000):
            link.estimate(_circle(k * DT))
        assert link.sent == 500
        tol = 27 if burst == 0.0 else 60  # bursts: far fewer independent draws
        assert abs(link.dropped - 100) <= tol, (burst, link.dropped)


def test_bursts_make_long_gaps() -> None:
    """Gilbert-Elliott with mean bursts of 2 s (10 messages) gives gaps of more than 1 s that
    independent drops at the same rate almost never do (0.1**5 per message)."""
    def longest_gap(burst: float) -> float:
        link = Link(Datalink(rate_hz=5, dropout_probability=0.1, burst_s=burst, estimator="hold"), 11, DT)
        ages = []
        for k in range(8000):
            link.estimate(_circle(k * DT))
            ages.append(link.age_s)
        return max(ages)

    assert longest_gap(2.0) > 1.0
    assert longest_gap(0.0) < 1.0


# --- the formation loop -------------------------------------------------------------------

def _point_mass(scenario):
    return build(scenario, PointMassConfig())


def _formation(**extra) -> dict:
    raw = {
        "name": "pair", "duration_s": 30, "leader": {"alt_m": 150, "speed": {"initial_mps": 15, "final_mps": 15}},
        "controller": {"type": "linear_pid"}, "metrics": {"window_start_s": 10},
        "followers": [
            {"name": "a", "controller": {"type": "linear_pid"}, "start": {"along_track_m": -20, "cross_track_m": -20},
             "slot": {"along_m": -15, "cross_m": 0}},
            {"name": "b", "controller": {"type": "linear_pid"}, "start": {"along_track_m": -20, "cross_track_m": 20},
             "slot": {"along_m": -15, "cross_m": 0}},
        ],
    }
    raw.update(extra)
    return raw


def test_two_followers_in_one_slot_lose_separation() -> None:
    res = run_formation(scenario_from_dict(_formation()), backend_factory=_point_mass)
    sep = res.separation
    assert sep.loss and sep.loss_pair == ("a", "b")
    assert 0.0 < sep.loss_at_s < 30.0
    assert sep.min_m < 5.0
    # the same pair in separate slots 30 m apart keeps its distance
    raw = _formation()
    raw["followers"][1]["slot"] = {"along_m": -15, "cross_m": 30}
    ok = run_formation(scenario_from_dict(raw), backend_factory=_point_mass)
    assert not ok.separation.loss and ok.separation.min_m > 5.0


def test_noisy_formation_is_deterministic_and_seeded() -> None:
    link = {"rate_hz": 5, "latency_s": 0.2, "position_noise_m": 1, "velocity_noise_mps": 0.2,
            "dropout_probability": 0.2, "burst_s": 0.6}
    raw = _formation(formation={"datalink": link})
    raw["followers"][1]["slot"] = {"along_m": -15, "cross_m": 30}
    one = run_formation(scenario_from_dict(raw), backend_factory=_point_mass)
    two = run_formation(scenario_from_dict(raw), backend_factory=_point_mass)
    three = run_formation(scenario_from_dict({**raw, "seed": 1}), backend_factory=_point_mass)
    for i in range(2):
        a, b = one.followers[i].timeseries, two.followers[i].timeseries
        assert a.equals(b)
        assert not a.equals(three.followers[i].timeseries)
        assert "link_age_s" in a.columns and a["link_age_s"].max() >= 0.2
    assert one.links[0]["dropped"] > 0
    # each follower has its own noise: the two links' seeds differ
    assert one.links[0]["seed"] != one.links[1]["seed"]


def test_exact_link_and_virtual_leader_reproduce_the_plain_run_bit_for_bit() -> None:
    """One follower, zero slot, exact link, virtual leader: the plain run's time series."""
    sc = load_scenario("scenarios/tuned_turn.yaml", {"duration_s": 15, "gusts.0.start_s": 3, "expect": {}})
    plain = api.run(sc)
    raw = sc.canonical_dict()
    raw["followers"] = [{"aircraft": sc.aircraft, "controller": raw["controller"], "start": raw["uav"]}]
    res = api.run(scenario_from_dict(raw))
    a, b = plain.timeseries, res.followers[0].timeseries
    assert list(a.columns) == list(b.columns)
    assert a.to_numpy().tobytes() == b.to_numpy().tobytes()


def test_follower_of_a_straight_leader_aircraft_settles_in_its_slot(tmp_path) -> None:
    """A JSBSim Zagi leader flying straight in calm air; a follower started 12 m off its
    slot (20 m behind, 15 m right) has settled by 40 s: steady to within 0.3 m (1 sigma per
    axis) over the last 10 s, within 0.3 m of the slot across and vertically and within
    1.5 m along (the tuned AAPF-PID's steady along-track error, as behind the virtual point:
    scenarios/tuned_turn.yaml's rms_error_x_m bound)."""
    sc = load_scenario("scenarios/formation_v.yaml", {
        "duration_s": 50, "gusts": [], "leader.segments": [], "formation.datalink": {},
        "followers": [{"name": "wing", "controller": load_scenario("scenarios/formation_v.yaml").controller
                       .model_dump(), "start": {"along_track_m": -30, "cross_track_m": 8},
                       "slot": {"along_m": -20, "cross_m": 15}}],
    })
    res = api.run(sc)
    assert res.status == "ok" and res.scenario.leader.type == "aircraft"
    df = res.followers[0].timeseries
    tail = df[df["time_s"] >= 40.0]
    for axis, bound in (("x", 1.5), ("y", 0.3), ("z", 0.3)):
        e = tail[f"error_{axis}_m"]
        assert float(e.std()) < 0.3 and abs(float(e.mean())) < bound, (axis, e.mean(), e.std())
    assert float(np.hypot(df["error_x_m"].iloc[0], df["error_y_m"].iloc[0])) > 10.0
    # the outputs: per-follower folder, the formation's summary with its followers list
    paths = api.write(res, tmp_path, plots=False)
    assert (tmp_path / "follower_1" / "timeseries.csv").exists() and paths["leader"].exists()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["followers"][0]["name"] == "wing"
    assert summary["min_separation_m"] > 5.0 and summary["loss_of_separation"] is False
    assert summary["followers"][0]["figures"]["rms_error_3d_m"] > 0.0


def test_bad_follower_input_is_one_line_naming_the_field() -> None:
    raw = _formation()
    raw["followers"][0]["slot"] = {"along": 3}
    with pytest.raises(ScenarioError, match=r"^followers\.0\.slot\.along: unknown key"):
        scenario_from_dict(raw)
    raw = _formation()
    raw["followers"][1]["aircraft"] = "nope"
    with pytest.raises(ScenarioError, match=r"^followers\.1\.aircraft: no such aircraft"):
        scenario_from_dict(raw)
    with pytest.raises(ScenarioError, match=r"latency_s"):
        scenario_from_dict(_formation(formation={"datalink": {"latency_s": -1}}))


def test_filter_estimator_smooths_position_noise() -> None:
    """On a steady turn with 2 m position noise at 10 Hz, the alpha filter (tau 0.5 s: each
    message weighs 1 - exp(-0.2) = 0.18) leaves well under the raw noise, which dead reckoning
    passes on whole (its RMS error is about 2 m per axis)."""
    def rms_error(estimator: str) -> float:
        cfg = Datalink(rate_hz=10, position_noise_m=2.0, estimator=estimator, filter_tau_s=0.5)
        link = Link(cfg, 5, DT)
        err = []
        for k in range(4000):
            truth = _circle(k * DT)
            est = link.estimate(truth)
            if k > 200:
                err.append(math.hypot(est.north_m - truth.north_m, est.east_m - truth.east_m))
        return float(np.sqrt(np.mean(np.square(err))))

    raw, filt = rms_error("extrapolate"), rms_error("filter")
    assert 2.4 < raw < 3.3  # sqrt(2) * 2 m, horizontal
    assert filt < 0.5 * raw
