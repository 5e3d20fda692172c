"""The point mass fitted to an aircraft (harness/autopilot/identify.py), the declaration's
``point_mass_model`` that holds it, ``backend.like`` that flies it, and ``aapf-aircraft``."""

from __future__ import annotations

import dataclasses
import math
import shutil

import numpy as np
import pytest

from harness.autopilot import identify as I
from harness.backends.point_mass import FakeBackend, PointMassConfig
from harness.cli import aircraft as cli
from harness.core import aircraft as A
from harness.core.base import ConfigError

TRUTH = {"roll_tau_s": 0.15, "pitch_tau_s": 0.25, "airspeed_tau_s": 0.9, "heading_tau_s": 0.7,
         "roll_rate_limit_deg_s": 60.0, "airspeed_rate_limit_mps2": 1.5}


def _fake(params=TRUTH) -> FakeBackend:
    return FakeBackend(sim_rate_hz=I.SIM_RATE_HZ, tau_roll_s=params["roll_tau_s"], tau_pitch_s=params["pitch_tau_s"],
                       tau_airspeed_s=params["airspeed_tau_s"], heading_tau_s=params["heading_tau_s"],
                       roll_rate_limit_radps=math.radians(params["roll_rate_limit_deg_s"]),
                       airspeed_rate_limit_mps2=params["airspeed_rate_limit_mps2"])


def test_the_vectorised_model_is_the_point_mass():
    # simulate() must fly FakeBackend.step's equations: the fit is only as good as that identity.
    flights = I.fly("point mass", backend=_fake())
    p = {**TRUTH, "roll_rate_limit_radps": math.radians(TRUTH["roll_rate_limit_deg_s"])}
    del p["roll_rate_limit_deg_s"]
    for f in (x for fl in flights.values() for x in fl):
        sim = I.simulate({k: np.asarray([v]) for k, v in p.items()}, f, 1.0 / I.SIM_RATE_HZ)
        for sig in ("roll_rad", "pitch_rad", "airspeed_mps"):
            np.testing.assert_allclose(sim[sig][:, 0], getattr(f, sig), rtol=0, atol=1e-9, err_msg=f"{f.name} {sig}")
        np.testing.assert_allclose(I._wrap(sim["heading_rad"][:, 0] - f.heading_rad), 0.0, atol=1e-9)


def test_the_fit_recovers_a_point_mass_it_flew():
    # The model class contains the truth and the flights are noiseless, so the least squares
    # must end on it: every parameter to 1e-6 and the residuals at zero.
    m = I.fit(I.fly("point mass", backend=_fake()), 15.0)
    for k, v in TRUTH.items():
        assert m.params[k] == pytest.approx(v, rel=1e-6), k
    assert max(m.residual.values()) < 1e-6, m.residual


def _objectives(residual):
    """Each channel's fitted sum of squares, up to its number of flights, from the RMS residuals."""
    return {"lateral": residual["roll_deg"] ** 2 + residual["heading_deg"] ** 2,
            "pitch": residual["pitch_deg"] ** 2, "airspeed": residual["airspeed_mps"] ** 2}


def test_the_fit_of_noisy_flights_is_their_least_squares():
    # White noise on every recorded signal: the fit stays near the truth (within 3 %: the pitch
    # lag, from two 3 s flights, moves most, 1.6 % at this seed), its residual is the noise's
    # RMS, and on each channel it is no worse than the truth (one of its candidates).
    rng = np.random.default_rng(7)
    sigma = {"roll_rad": math.radians(0.3), "heading_rad": math.radians(0.3), "pitch_rad": math.radians(0.3),
             "airspeed_mps": 0.1}
    noisy = {ch: [dataclasses.replace(f, **{s: getattr(f, s) + rng.normal(0.0, sd, len(f.roll_rad))
                                            for s, sd in sigma.items()}) for f in fl]
             for ch, fl in I.fly("point mass", backend=_fake()).items()}
    m = I.fit(noisy, 15.0)
    for k, v in TRUTH.items():
        assert m.params[k] == pytest.approx(v, rel=0.03), k
    for key, sd in (("roll_deg", 0.3), ("heading_deg", 0.3), ("pitch_deg", 0.3), ("airspeed_mps", 0.1)):
        assert m.residual[key] == pytest.approx(sd, rel=0.05), key
    at_truth = _objectives(I.residual(noisy, TRUTH))
    for ch, value in _objectives(m.residual).items():
        assert value <= at_truth[ch], ch


def test_fit_log_finds_the_minimum_in_the_logarithms_within_the_bounds():
    def errors(a, b):  # a bowl in log a, log b with its minimum at (0.37, 4.2)
        return np.stack([np.log(a / 0.37), 2.0 * np.log(b / 4.2), np.log(a * b / (0.37 * 4.2))])

    best = I.fit_log(errors, {"a": (0.01, 10.0), "b": (0.1, 50.0)})
    assert best["a"] == pytest.approx(0.37, rel=1e-8) and best["b"] == pytest.approx(4.2, rel=1e-8)
    bounded = I.fit_log(errors, {"a": (0.5, 10.0), "b": (0.1, 50.0)})
    assert bounded["a"] == pytest.approx(0.5, rel=1e-8) and bounded["b"] < 4.2  # b makes up for a


MEASURED = [n for n in A.aircraft_names() if A.load_aircraft(n).point_mass_model is not None]


def test_the_shipped_aircraft_are_measured():
    # an aircraft added to aircraft/ without a point_mass_model is not re-measured below
    assert {"zagi", "ultrastick25e"} <= set(MEASURED)


@pytest.mark.parametrize("name", MEASURED)
def test_the_declaration_holds_what_the_model_measures(name):
    """Re-measure on JSBSim (the flights and the fit as `aapf-aircraft measure` does them): the
    declaration must hold what it writes today, each parameter to 2 %, and fly the measured
    flights within 0.05 % of the fit's least squares on each channel; a changed autopilot or
    model fails here until it is measured again.

    2 %, not the 4 digits written: the lateral flights set the roll lag loosely. On the Zagi the
    least squares' lateral objective rises 0.009 % with the lag 1 % lower and 0.17 % with it 5 %
    lower (the other two re-fitted), and the declaration (from a zoomed grid search) has the
    lag 1.46 % above the least squares' at 0.011 % more of the objective (every other
    parameter of both aircraft within 0.5 %)."""
    declared = A.load_aircraft(name).point_mass_model
    assert declared is not None, f"aapf-aircraft measure {name}"
    _, low, high = I.measured_speeds(A.load_aircraft(name).envelope)
    flights = I.fly(name, declared.measured_at_mps, airspeed_range_mps=(low, high))
    m = I.fit(flights, declared.measured_at_mps)
    for k, v in declared.backend_keys().items():
        assert m.params[k] == pytest.approx(v, rel=0.02), k
    fitted, held = _objectives(m.residual), _objectives(I.residual(flights, declared.backend_keys()))
    for ch, value in fitted.items():
        assert held[ch] <= value * (1.0 + 5e-4), ch


def test_like_takes_the_declared_point_mass_and_explicit_keys_win():
    declared = A.load_aircraft("ultrastick25e").point_mass_model
    c = PointMassConfig.model_validate({"type": "point_mass", "like": "ultrastick25e", "roll_tau_s": 0.5})
    assert c.roll_tau_s == 0.5
    assert c.roll_rate_limit_deg_s == declared.roll_rate_limit_deg_s
    assert c.airspeed_tau_s == declared.airspeed_tau_s and c.heading_tau_s == declared.heading_tau_s
    plain = PointMassConfig.model_validate({"type": "point_mass"})
    assert plain.like is None and plain.roll_rate_limit_deg_s is None  # the default model is unchanged
    assert "like" not in plain.model_dump()  # unset, not written: point-mass scenarios keep their hash
    again = PointMassConfig.model_validate(c.model_dump())
    assert again == c and again.model_dump()["like"] == "ultrastick25e"


def test_like_names_the_field_on_bad_input(monkeypatch):
    from harness.config import load_scenario

    with pytest.raises(ConfigError, match=r"^backend\.like: must be one of .*got 'nosuch'$"):
        load_scenario("scenarios/combined.yaml", {"backend.type": "point_mass", "backend.like": "nosuch"})
    spec = A.load_aircraft("zagi")
    monkeypatch.setattr(A, "load_aircraft", lambda name, root=None: spec.model_copy(update={"point_mass_model": None}))
    with pytest.raises(ConfigError, match=r"backend\.like: .*no point_mass_model \(aapf-aircraft measure zagi"):
        load_scenario("scenarios/combined.yaml", {"backend.type": "point_mass", "backend.like": "zagi"})


def test_measure_writes_only_its_section(tmp_path):
    src = A.project_root() / "aircraft" / "zagi"
    dst = tmp_path / "aircraft" / "zagi"
    (dst / "Systems").mkdir(parents=True)
    shutil.copy(src / "aircraft.yaml", dst)
    (dst / "zagi.xml").write_text("<fdm_config/>")
    (dst / "Systems" / "zagi_autopilot.xml").write_text("<system/>")
    original = (dst / "aircraft.yaml").read_text()
    head = original[:original.index("point_mass_model:")]
    params = {k: 1.0 for k, *_ in cli.ROWS} | {"airspeed_rate_limit_mps2": None}
    block = cli.declaration_block("zagi", params, {"roll_deg": 0.5}, 15.0)
    A.replace_section("zagi", "point_mass_model", block, root=tmp_path)
    text = (dst / "aircraft.yaml").read_text()
    assert text == head + block  # everything before the section, comments included, untouched
    model = A.load_aircraft("zagi", tmp_path).point_mass_model
    assert model.roll_tau_s == 1.0 and model.airspeed_rate_limit_mps2 is None
    A.replace_section("zagi", "point_mass_model", block, root=tmp_path)
    assert (dst / "aircraft.yaml").read_text() == text  # idempotent
    with pytest.raises(A.AircraftError):  # a block that does not validate is not left in the file
        A.replace_section("zagi", "point_mass_model", "point_mass_model: {roll_tau_s: -1}\n", root=tmp_path)
    assert (dst / "aircraft.yaml").read_text() == text


def test_cli_list_and_bad_input(capsys):
    assert cli.main(["list"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert [ln.split()[0] for ln in out] == list(A.aircraft_names())
    assert all("point mass: roll" in ln for ln in out)
    zagi = next(ln for ln in out if ln.startswith("zagi "))
    assert zagi.endswith("; envelope 9.22-24.03 m/s, cruise 16.62]")  # its declaration's
    assert cli.main(["measure", "nosuch"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "NAME: no such aircraft" in err[0]
    with pytest.raises(SystemExit) as e:
        cli.main([])
    assert e.value.code == 2
