"""The shipped scenarios' hashes, pinned.

A scenario's hash (:meth:`harness.config.scenario.Scenario.hash`) is the sha256 of its
canonical JSON: the validated scenario with every default filled in, keys sorted, no
whitespace, and without the keys a model lists in ``omit_at_default`` while they hold their
default (:class:`harness.core.base.OmitAtDefault`; ``navigation`` at its default is left out
the same way, in ``Scenario.canonical_dict``). A sweep's run id is made of it
(:func:`harness.sweep.expand.run_id_for`), and so is every run's ``scenario_hash`` in
summary.json. So a change that moves one of these values makes every committed study that
flies that scenario (the sweeps, the tunes' trials, the report's resumed runs) stop
resuming, silently: each of its runs looks new and is flown again. The usual cause is a new
configuration key whose default is dumped: list it in its model's ``omit_at_default``.

A change that is meant to move a hash (a scenario file edited, a default that changes the
flight) updates the value here, and says in its commit why the committed studies are to be
flown again. `.venv/bin/python tests/test_scenario_hashes.py` prints today's table.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from harness.config import load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = {p.stem: p for p in sorted((ROOT / "scenarios").glob("*.yaml"))}

GOLDEN = {
    "combined": "8ac8a95cccb145974a637a5840f8579b84212269f1e05830edb4af841e257b79",
    "escape_combined": "a97d1db86256a248c13bc579818249803fad4b0f004387d024ca99ce237c7175",
    "formation_echelon": "35d9008182549560d7208eceae3523c2653bf079357d5c10afc1992c89a5873a",
    "formation_line_abreast": "f2ec0dfbd16355f5421ca2ac0b2ccf6adff18cbe77164fe4287c49adf42d097d",
    "formation_study": "31a823989681014c9afc68f2a24af35343f9740b45c06b9610e0a8a81c6bdffd",
    "formation_v": "64b7682cfd123324327ec538ac4177b0015034fef53effc8c6098246726f157c",
    "high_gain": "2a40b75027d18ee045ccbbff39cd9a1f1bccaeeaeff236e81b189b941d615408",
    "lateral": "065a16d25b579fcc318f71785f55d3613a9c244bcea22a51f4b279512c45318f",
    "longitudinal": "9cf3b471c4d3624ab8178460a04d4330e49b3ef871ca7ad1b2c1ff7a2acba24c",
    "orbit": "f72667a7b5cf7554d552d9e7cecc8ce3d980bd8153ad33b63fc22c4e7147f9b0",
    "shear": "9bbf38b858a3b415d349cea8ac355f2f61285c13458c0dab209d9812dc5cbb72",
    "tuned_combined": "0a9d3e100cae1a902a4605296621a00cb596448222e933234e746a97b406727b",
    "tuned_combined_normalized": "40b036f9f2341153ed2f93442ef2be72e2c684ae2c92179fbb2d996895d366e8",
    "tuned_lateral": "b8e33dec388ac7bb62b4c8f3a53e89c53029139f3d3785d190cd1670ba1e1a74",
    "tuned_lateral_normalized": "272d7cfa31818f7db8c68f033095e40f2cf2f0d503fab80f5ab6b8391d33e5b6",
    "tuned_longitudinal": "947efffd0e405e2c5e177773617cba8bbedefcd042a6e641a5bc85cfb0c9df11",
    "tuned_longitudinal_normalized": "f67c86d29b3c8f129589f03ae3e6591c3cd15921d2acf2a68dd3b7867006ccb0",
    "tuned_turn": "6a4829767bd32499a3c82a300b5b72ca42880055ac682358ee6a1d548e395553",
    "tuned_turn_normalized": "887ab1275335b864fd3cb739ad7a9628639b4c63d60382d80a0f643ad6087c0a",
    "turn": "c5bf95c0a11c03639f662dcb6432a52d890f0aed5875058b551bac31ab77d5fe",
}


def test_every_shipped_scenario_is_pinned():
    assert sorted(GOLDEN) == sorted(SCENARIOS), "a scenario added or removed: add or drop its row of GOLDEN"


@pytest.mark.parametrize("name", sorted(GOLDEN))
def test_the_hash_of_a_shipped_scenario_is_unchanged(name):
    assert load_scenario(SCENARIOS[name]).hash() == GOLDEN[name], (
        f"scenarios/{name}.yaml hashes differently: committed studies that fly it stop resuming "
        "(a new key at its default belongs in its model's omit_at_default)")


def golden_table() -> str:
    """Today's values, as the rows of :data:`GOLDEN`."""
    return "\n".join(f'    "{name}": "{load_scenario(path).hash()}",' for name, path in SCENARIOS.items())


if __name__ == "__main__":
    print(golden_table())
