"""Engines that JSBSim's ``propulsion/set-running`` leaves stopped: the jsbsim package's c182 (a
230 hp piston whose governed propeller sits at its 900 rpm minimum, 80 % of which is the idle
floor below which JSBSim's piston stops) is started by the pilot's sequence the adapter runs for
such an engine (starter, magnetos both, mixture rich, governor at maximum rpm), and the J3Cub,
which set-running starts, never gets the starter (a fake model records every write)."""

from __future__ import annotations

import shutil
from pathlib import Path

from harness.airframes.adopt import GENERIC_AUTOPILOT, adopt, declaration_text
from harness.backends import engines, properties as jp
from harness.backends.jsbsim import JSBSimBackend, package_root
from harness.core.aircraft import DECLARATION, AircraftSpec, Propulsion, Start

ROOT = Path(__file__).resolve().parents[1]


def _adopted(tmp_path: Path, model: str) -> str:
    name = f"s_{model.lower()}"
    (tmp_path / "aircraft").mkdir()
    shutil.copytree(ROOT / "aircraft" / "common", tmp_path / "aircraft" / "common")
    folder, found = adopt(name, f"jsbsim:{model}", tmp_path / "aircraft", package_root(), ROOT / GENERIC_AUTOPILOT)
    (folder / DECLARATION).write_text(declaration_text(name, f"jsbsim:{model}", folder, found,
                                                       f"Systems/{GENERIC_AUTOPILOT.name}"))
    return name


def test_the_c182s_engine_that_set_running_leaves_stopped_is_cranked_and_runs(tmp_path):
    name = _adopted(tmp_path, "c182")
    b = JSBSimBackend(aircraft=name, root_dir=tmp_path)
    assert b.get_property(jp.engine_running(0)) == 1.0
    assert b.get_property(jp.PROPELLER_RPM) > 1000.0  # under power, not the starter's crank
    assert b.get_property(jp.STARTER_CMD) == 0.0  # released once it runs


class _Fake:
    """A model whose engines run from the start (``running``) or only once the starter turns."""

    def __init__(self, running: bool) -> None:
        self.values: dict[str, float] = {jp.engine_running(0).name: 1.0 if running else 0.0}
        self.writes: list[tuple[str, float]] = []

    def model(self) -> engines.Model:
        def set_(p: jp.Prop, v: float) -> None:
            self.writes.append((p.name, v))
            self.values[p.name] = v

        def run() -> None:
            if self.values.get(jp.STARTER_CMD.name) == 1.0:
                self.values[jp.engine_running(0).name] = 1.0

        return engines.Model(lambda p: self.values.get(p.name, 0.0), set_, lambda p: p.name in self.values,
                             run, lambda: None)


def _spec() -> AircraftSpec:
    base = AircraftSpec.model_construct()
    return base.model_copy(update={"name": "fake", "propulsion": Propulsion(engines=("piston",),
                                                                            start=Start(method="set_running"))})


def test_an_engine_set_running_starts_is_never_cranked_and_a_stopped_one_is():
    for running, cranked in ((True, False), (False, True)):
        fake = _Fake(running)
        engines.start_engines(fake.model(), _spec(), 0.5)
        starter = [v for p, v in fake.writes if p == jp.STARTER_CMD.name]
        assert (starter == [1.0, 0.0]) is cranked and (starter == []) is not cranked, fake.writes
        assert fake.values[jp.engine_running(0).name] == 1.0
