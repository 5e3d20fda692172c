"""A controller added to the registry appears everywhere with no other edit: ``aapf-run --list``,
a sweep grid over ``controller.type``, the baseline comparison of the report and of the
benchmark, the tune files, and the held-out evaluation once its tune's result is committed.

The toy is declared here through the public registration only, inside a ``with`` block, as a
contributor's module would declare it; nothing else in the repository names it.
"""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path
from typing import Any, Literal

import pytest

from harness.cli.run import listing
from harness.config import read_yaml
from harness.controllers import (
    Command,
    ControllerConfig,
    ControllerSpec,
    TrackingInput,
    controller_types,
    registered_controller,
)
from harness.core.base import NonNegFloat
from harness.sweep import expand, sweep_from_dict

ROOT = Path(__file__).resolve().parent.parent
# Discovery first, as any listing does: the toy then registers after the package's own modules
# (vector_field), as a contributor's plugin would, whichever test of the session runs first.
controller_types()


class ToyConfig(ControllerConfig):
    type: Literal["toy_everywhere"] = "toy_everywhere"
    k_rad_per_m: NonNegFloat = 0.05


class ToyLoop:
    term_names = ("term_toy_heading_rad",)

    def __init__(self, config: ToyConfig, limits: Any = None) -> None:
        self.k = config.k_rad_per_m

    def reset(self) -> None:
        pass

    def update(self, inp: TrackingInput) -> Command:
        ex, ey, _ = inp.error_m
        heading = max(-0.5, min(0.5, self.k * ey))
        return Command(heading, 0.0, min(20.0, max(10.0, inp.leader_speed_mps + 0.2 * ex)), (heading,))


TOY = ControllerSpec(type="toy_everywhere", config=ToyConfig, build=ToyLoop, summary="a toy cross-track law")


def _module(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_listed_and_in_a_controller_type_grid():
    with registered_controller(TOY):
        lines = listing("controllers").splitlines()  # the laws in registration order, then the adapters (policy)
        assert lines[len(controller_types()) - 1].split() == ["toy_everywhere", "a", "toy", "cross-track", "law"]
        assert [ln.split()[0] for ln in lines[len(controller_types()):]] == ["policy"]
        base = str(ROOT / "scenarios" / "lateral.yaml")
        for grid in ("all", ["aapf_pid", "toy_everywhere"]):
            runs = expand(sweep_from_dict({"base": base, "grid": {"controller.type": grid}}))
            toy = [r for r in runs if r.scenario.controller.type == "toy_everywhere"]
            assert len(toy) == 1 and toy[0].scenario.controller == ToyConfig()
    assert "toy_everywhere" not in listing("controllers")


def test_in_the_baseline_comparison_of_the_report_and_of_the_benchmark(tmp_path):
    """sweeps/baselines.yaml flown as the report flies it (short, on the point mass): a toy row."""
    from harness.report.paper.build import baselines_table

    bench = _module(ROOT / "benchmarks" / "compare_baselines.py", "compare_baselines_toy")
    with registered_controller(TOY):
        data = bench.short_sweep(read_yaml(ROOT / "sweeps" / "baselines.yaml", what="sweep"), 5.0)
        md = baselines_table(tmp_path, workers=0, backend="point_mass", data=data)
        rows = [ln.split(" | ")[0].lstrip("| ") for ln in md.splitlines()[2:]]
        assert rows == list(controller_types())  # the toy last, as registered
        toy = md.splitlines()[-1]
        assert toy.startswith("| toy_everywhere | ") and toy.count("(") == 4  # a figure in every scenario
        table = bench.read_rows(tmp_path / "baselines.csv")
        assert {c for _, c in table} == set(controller_types())
        lines = bench.markdown(table, "rms_error_3d_m").splitlines()
        assert lines[-1].startswith("| toy_everywhere | ")
        assert bench.controller_for("toy_everywhere") == {"type": "toy_everywhere"}  # the ahead table flies it too


def test_in_the_tunes_and_the_held_out_evaluation(tmp_path):
    from harness.tune.spec import tune_from_dict

    sys.path.insert(0, str(ROOT / "tools"))
    try:
        make_tunes = _module(ROOT / "tools" / "make_tunes.py", "make_tunes_toy")
    finally:
        sys.path.remove(str(ROOT / "tools"))
    committed = make_tunes.heldout("zagi")
    tuned = [r for r in committed["controllers"] if r.get("tuned")]
    with registered_controller(TOY):
        tunes = make_tunes.tunes("zagi")
        body = tunes["toy_everywhere"]
        # Declared no search: one over its positive defaults, a decade either side, from the default.
        assert body["controller"] == {"type": "toy_everywhere"}
        assert body["space"] == {"controller.k_rad_per_m": {"min": pytest.approx(0.005), "max": pytest.approx(0.5),
                                                            "scale": "log"}}
        assert body["start"] == {"controller.k_rad_per_m": 0.05}
        tune = tune_from_dict(body, root=ROOT / "tunes" / "zagi")  # every training case validated with it
        assert tune.cases and tune.scenario_for(tune.cases[0], tune.start_params()).controller.type == "toy_everywhere"
        # Its held-out rows wait for its tune's result: the committed evaluation is left as it is ...
        assert make_tunes.heldout("zagi") == committed
        # ... until the result is there (here in a copy of the results folder with the toy's added).
        results = tmp_path / "results"
        shutil.copytree(ROOT / "tunes" / "results" / "zagi", results / "zagi")
        (results / "zagi" / "toy_everywhere").mkdir()
        (results / "zagi" / "toy_everywhere" / "best.yaml").write_text("{}\n")
        rows = make_tunes.heldout("zagi", results)["controllers"]
        labels = [r["label"] for r in rows]
        before = [r["label"] for r in committed["controllers"][:-len(tuned)]]
        assert labels == [*before, "toy_everywhere, stated defaults", *(r["label"] for r in tuned), "toy_everywhere"]
        assert rows[-1] == {"label": "toy_everywhere", "scenario": "../results/zagi/toy_everywhere/best.yaml",
                            "tuned": True}
    assert "toy_everywhere" not in make_tunes.tunes("zagi")
