"""The airframes survey's rules (harness/report/airframes.py), each fed both ways: the class of a
model from its facts, the tracking rule, the goal sentence, the counts, and the page as a pure
function of the rows; the facts read from real models of the jsbsim package; the survey's CSV
round trip and its error line (benchmarks/adopt_survey.py)."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import pytest

from harness.backends.jsbsim import package_root
from harness.report import airframes as af

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import adopt_survey  # noqa: E402  (benchmarks/adopt_survey.py: the runner)

sys.path.remove(str(ROOT / "benchmarks"))

PROP = af.Facts(engines=("piston",), thrusters=("propeller",), wing_area_m2=16.0)
JET = af.Facts(engines=("turbine",), thrusters=("direct",), wing_area_m2=27.0)


def test_a_propeller_aircraft_is_targeted_whatever_its_trim():
    assert af.classify(PROP) == (af.TARGETED, "propeller aircraft")
    assert af.classify(PROP, 150.0)[0] == af.TARGETED
    assert not af.needs_trim(PROP)


def test_a_jet_is_targeted_only_when_it_trims_at_or_below_the_class_top():
    assert af.needs_trim(JET)
    assert af.classify(JET, 62.3)[0] == af.TARGETED
    assert af.classify(JET, af.CLASS_TOP_MPS)[0] == af.TARGETED
    assert af.classify(JET, af.CLASS_TOP_MPS + 0.01)[0] == af.REFUSED
    assert af.classify(JET, None) == (af.REFUSED, "jet: trims level nowhere at or below 100 m/s")
    electric = af.Facts(engines=("electric",), thrusters=("direct",), wing_area_m2=4.4)
    assert af.classify(electric, None)[1].startswith("thrust without a propeller:")


@pytest.mark.parametrize("facts, word", [
    (af.Facts(wing_area_m2=16.0), "no engine"),
    (af.Facts(engines=("rocket",), thrusters=("nozzle",), wing_area_m2=18.0), "rocket"),
    (af.Facts(engines=("piston",), thrusters=("propeller",), buoyant=True, wing_area_m2=6.0), "airship"),
    (af.Facts(engines=("electric",), thrusters=("rotor",), wing_area_m2=1.5), "rotorcraft"),
    (af.Facts(engines=("brushless_dc_motor",) * 4, thrusters=("propeller",) * 4), "no wing area"),
    (af.Facts(engines=("turboprop",), thrusters=("propeller",), wing_area_m2=31.0, gear_pitch_deg=80.0),
     "tail-sitter"),
])
def test_what_the_harness_refuses_by_design_each_with_its_reason(facts, word):
    klass, reason = af.classify(facts, 20.0)  # trimming does not rescue a refusal by what the model is
    assert klass == af.REFUSED and word in reason
    assert not af.needs_trim(facts)


def test_the_facts_come_from_the_models_xml():
    pkg = package_root()
    cub = af.read_facts(pkg / "aircraft" / "J3Cub" / "J3Cub.xml", pkg)
    assert cub.engines == ("piston",) and cub.thrusters == ("propeller",) and not cub.buoyant
    assert cub.wing_area_m2 == pytest.approx(178.5 * af.FT2_TO_M2)
    t6 = af.read_facts(pkg / "aircraft" / "t6texan2" / "t6texan2.xml", pkg)
    assert t6.engines == ("turbine",) and t6.thrusters == ("direct",)  # a turboprop modelled as direct thrust
    assert af.classify(af.read_facts(pkg / "aircraft" / "SGS" / "SGS.xml", pkg))[0] == af.REFUSED
    zlt = af.read_facts(pkg / "aircraft" / "ZLT-NT" / "ZLT-NT.xml", pkg)
    assert zlt.buoyant and af.classify(zlt)[1].startswith("airship")
    pogo = af.read_facts(pkg / "aircraft" / "pogo-jsbsim" / "pogo-jsbsim.xml", pkg)
    assert pogo.gear_pitch_deg == 80.0 and af.classify(pogo)[1].startswith("tail-sitter")
    # opposite data: a gear pitched less than the rule's 60 deg (or none) keeps a propeller aircraft
    assert cub.gear_pitch_deg == 0.0
    assert af.classify(dataclasses.replace(pogo, gear_pitch_deg=59.0)) == (af.TARGETED, "propeller aircraft")


def _row(model="m", regime="tracking", rms="1.0", klass=af.TARGETED, **kw):
    return af.Row(model, klass, "propeller aircraft", adopted="yes", regime=regime, rms_3d_m=rms, **kw)


def test_tracking_is_the_regime_and_the_rms_bound_together():
    assert af.tracks(_row(rms="5.0"))
    assert not af.tracks(_row(rms="5.01"))
    assert not af.tracks(_row(regime="limit_cycle", rms="1.0"))
    assert not af.tracks(_row(regime="", rms=""))


def test_the_goal_sentence_says_met_or_not_from_the_counts():
    assert af.goal_sentence(8, 10) == "8 of 10 targeted models track (80%); the goal is 80%: met."
    assert af.goal_sentence(7, 10) == "7 of 10 targeted models track (70%); the goal is 80%: not met."
    assert "No surveyed model is targeted" in af.goal_sentence(0, 0)


def test_the_page_is_a_function_of_the_rows_and_counts_only_the_targeted():
    rows = [_row("a"), _row("b", regime="limit_cycle", rms="300", failed_step="flight", reason="regime limit_cycle"),
            _row("c", rms="2", tuned="yes", flyable="yes", envelope="20.0-40.0 m/s"),
            af.Row("glider", af.REFUSED, "no engine: nothing to hold the airspeed with")]
    page = af.render(rows)
    assert page == af.render(list(reversed(rows)))
    assert "2 of 3 targeted models track (67%); the goal is 80%: not met." in page
    assert "| `tune` writes gains | 1 of 3 |" in page and "| `new` adopts | 3 of 3 |" in page
    assert "| glider | no engine: nothing to hold the airspeed with |" in page
    assert "| b | yes |  |  |  | limit_cycle 300 m | no | flight: regime limit_cycle |" in page
    assert "| d | yes |  |  |  | diverged | no |" in af.render([_row("d", regime="diverged", rms="")])
    flipped = af.render([_row("a"), _row("b"), _row("c"), rows[3]])
    assert "3 of 3 targeted models track (100%); the goal is 80%: met." in flipped


def test_the_csv_round_trips_and_the_error_line_is_the_commands(tmp_path):
    path = tmp_path / "airframes.csv"
    rows = [_row("a", reason="x, with a comma | and a bar"), af.Row("g", af.REFUSED, "no engine")]
    for r in rows:
        af.append_row(path, r)
    assert af.read_rows(path) == rows
    assert af.read_rows(tmp_path / "none.csv") == []
    tb = "Traceback (most recent call last):\n  File x\nValueError: b_v must be positive"
    assert adopt_survey.first_line(tb) == "traceback: ValueError: b_v must be positive"
    assert adopt_survey.first_line("aapf-run: note: speeds\naapf-run: trim failed at 0 s\n") == \
        "aapf-run: trim failed at 0 s"


def test_the_survey_writes_rows_as_they_finish_resumes_and_refuses_bad_input(tmp_path, capsys):
    # models the class rule refuses from their XML alone: no command runs
    assert adopt_survey.main(["--models", "SGS,J246", "--out", str(tmp_path)]) == 0
    rows = af.read_rows(tmp_path / "airframes.csv")
    assert sorted(r.model for r in rows) == ["J246", "SGS"]
    assert {r.klass for r in rows} == {af.REFUSED}
    page = (tmp_path / "airframes.md").read_text()
    assert "| SGS | no engine" in page and "| J246 | rocket engine" in page
    assert "[1/2]" in capsys.readouterr().err
    assert adopt_survey.main(["--models", "SGS,ball", "--out", str(tmp_path), "--resume"]) == 0
    assert "1 models to survey (2 rows kept)" in capsys.readouterr().err
    assert len(af.read_rows(tmp_path / "airframes.csv")) == 3
    assert adopt_survey.main(["--models", "SGS", "--out", str(tmp_path)]) == 0  # rerun: SGS replaced, not doubled
    assert sorted(r.model for r in af.read_rows(tmp_path / "airframes.csv")) == ["J246", "SGS", "ball"]
    assert adopt_survey.main(["--models", "J3Cubb", "--out", str(tmp_path)]) == 2
    assert adopt_survey.main(["--workers", "0", "--out", str(tmp_path)]) == 2
    assert "--models: no model 'J3Cubb'" in capsys.readouterr().err


def test_a_step_that_outlasts_its_limit_is_reported_as_a_timeout(tmp_path):
    rc, _, line = adopt_survey._step("aircraft", ["list"], tmp_path, 0.01)
    assert rc is None and line == "timeout: no answer within 0.01 s"
