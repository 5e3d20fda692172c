"""The aapf/* contract (harness/airframes/contract.py): the shipped aircraft meet it, and a broken
copy lists every missing item at once."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from harness.airframes.contract import contract_problems

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["zagi", "ultrastick25e"])
def test_the_shipped_aircraft_meet_the_contract(name):
    assert contract_problems(ROOT / "aircraft" / name) == []


def test_a_broken_copy_lists_every_missing_item_at_once(tmp_path):
    folder = tmp_path / "aircraft" / "ultrastick25e"
    shutil.copytree(ROOT / "aircraft" / "ultrastick25e", folder)
    autopilot = folder / "Systems" / "ultrastick25e_autopilot.xml"
    text = autopilot.read_text()
    # break the autopilot twice: the engaged switch undeclared, the throttle command renamed
    for old, new in (("> aapf/engage </property>", "> aapf/engaged </property>"),
                     ('name="aapf/throttle-cmd-norm"', 'name="aapf/throttle-command"')):
        assert old in text, old
        text = text.replace(old, new)
    autopilot.write_text(text)
    model = folder / "ultrastick25e.xml"
    text = model.read_text()
    # and the FCS: the rudder command not consumed
    assert text.count("<input> aapf/rudder-cmd-norm </input>") == 1
    model.write_text(text.replace("<input> aapf/rudder-cmd-norm </input>", "<input> aapf/other </input>"))
    problems = contract_problems(folder)
    assert len(problems) == 3, problems
    assert any("does not declare aapf/engage" in p for p in problems)
    assert any("does not compute aapf/throttle-cmd-norm" in p for p in problems)
    assert any("does not consume aapf/rudder-cmd-norm" in p for p in problems)


def test_the_model_side_is_checked_too_and_a_bad_declaration_is_one_line(tmp_path):
    folder = tmp_path / "aircraft" / "zagi"
    shutil.copytree(ROOT / "aircraft" / "zagi", folder)
    model = folder / "zagi.xml"
    text = model.read_text()
    assert '<system file="zagi_autopilot"/>' in text and text.count("<input> aapf/throttle-cmd-norm </input>") == 1
    model.write_text(text.replace('<system file="zagi_autopilot"/>', "")
                     .replace("<input> aapf/throttle-cmd-norm </input>", "<input> fcs/other </input>"))
    problems = contract_problems(folder)
    assert len(problems) == 2, problems
    assert any("autopilot is not included" in p for p in problems)
    assert any("does not consume aapf/throttle-cmd-norm" in p for p in problems)
    # without its autopilot file the declaration itself is refused (harness.core.aircraft): one line
    other = tmp_path / "b" / "aircraft" / "zagi"  # a fresh folder: declarations are cached by path
    shutil.copytree(ROOT / "aircraft" / "zagi", other)
    (other / "Systems" / "zagi_autopilot.xml").unlink()
    problems = contract_problems(other)
    assert len(problems) == 1 and "autopilot.file" in problems[0], problems


def test_a_command_consumed_but_cut_off_from_its_surface_or_throttle_is_named(tmp_path):
    """The FCS graph (harness/airframes/fcs_graph.py): consuming aapf/* is not enough, it must reach
    the declared surface position and every engine's throttle, through any chain of components."""
    folder = tmp_path / "aircraft" / "ultrastick25e"
    shutil.copytree(ROOT / "aircraft" / "ultrastick25e", folder)
    model = folder / "ultrastick25e.xml"
    text = model.read_text()
    # the throttle summer no longer writes the throttle position (JSBSim then copies the pilot's)
    assert text.count("<output> fcs/throttle-pos-norm </output>") == 1
    model.write_text(text.replace("<output> fcs/throttle-pos-norm </output>", "<output> fcs/other </output>"))
    assert contract_problems(folder) == [
        "model ultrastick25e.xml: aapf/throttle-cmd-norm is consumed but does not reach fcs/throttle-pos-norm[0]"]
    # restored, and a second engine: its throttle is reached by nothing
    text = model.read_text().replace("<output> fcs/other </output>", "<output> fcs/throttle-pos-norm </output>")
    start, end = text.index("<engine "), text.index("</engine>") + len("</engine>")
    model.write_text(text[:end] + text[start:end] + text[end:])
    other = tmp_path / "b" / "aircraft" / "ultrastick25e"  # a fresh folder: declarations are cached by path
    shutil.copytree(folder, other)
    assert contract_problems(other) == ["model ultrastick25e.xml: aapf/throttle-cmd-norm is consumed but does not "
                                        "reach fcs/throttle-pos-norm[1]"]
