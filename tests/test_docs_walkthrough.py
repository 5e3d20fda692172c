"""The walk-throughs of docs/architecture.md (a new controller, wind model, backend and figure
of merit, each one file) are files a contributor pastes as they are printed: each must pass the project's mypy
(``make test`` runs it first), register, and leave the suite green with nothing else added.

The blocks are read from the doc each time, so an edit of the doc or of the API it uses that
breaks a printed file fails here, not in a contributor's hands. The last test installs the four
as a plugin distribution (its entry points, on ``PYTHONPATH`` in a temporary folder: nothing is
written into the repository) and runs the suite's checks that read the registries.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "architecture.md"
KINDS = {  # heading -> (the package the printed path names, the entry-point group of its plugins)
    "### Walk-through: a new controller in one file": ("controllers", "aapf_harness.controllers"),
    "### Walk-through: a new wind model in one file": ("wind", "aapf_harness.wind"),
    "### Walk-through: a new backend in one file": ("backends", "aapf_harness.backends"),
    "### Walk-through: a new figure of merit in one file": ("metrics/extra", "aapf_harness.metrics"),
}
LISTS = {"controllers": "harness.controllers:controller_types", "wind": "harness.wind:wind_types",
         "backends": "harness.backends:backend_types", "metrics/extra": "harness.metrics.extra:metric_names"}
# The checks that read the registries: every controller, wind model, backend and metric conforms,
# is in every listing, summary, sweep, comparison and tune, and the shipped tunes and held-out
# files are still what tools/make_tunes.py writes. (The JSBSim flights of every controller are left out: minutes.)
SUITE = ["tests/test_registries.py", "tests/test_metrics_extra.py", "tests/test_metrics.py",
         "tests/test_baselines_config.py", "tests/test_baselines_loop.py",
         "tests/test_switch_type.py", "tests/test_toy_everywhere.py", "tests/test_wind.py",
         "tests/test_tune.py::test_shipped_tunes_are_valid_and_written_by_make_tunes",
         "tests/test_hostile_inputs.py::test_the_held_out_families_hold_distinct_samples",
         "tests/test_baselines_sweep.py::test_every_controller_on_every_scenario",
         "tests/test_baselines_sweep.py::test_short_sweep_compresses_time_and_leaves_the_file_alone",
         "tests/test_baselines_sweep.py::test_comparison_sweep_runs_at_reduced_size_on_the_point_mass"]


def _walkthrough(heading: str) -> tuple[str, str]:
    """The module name the walk-through gives (``harness/<package>/<name>.py``) and its code."""
    text = DOC.read_text(encoding="utf-8")
    assert heading in text, f"{DOC.name} lost its heading {heading!r}"
    section = text[text.index(heading) + len(heading):]
    section = section[:section.index("\n### ")] if "\n### " in section else section
    package = KINDS[heading][0]
    name = re.search(rf"`harness/{package}/(\w+)\.py`", section)
    code = re.search(r"```python\n(.*?)```", section, re.S)
    assert name and code, f"no module name or no python block after {heading!r}"
    return name.group(1), code.group(1)


def _modules(folder: Path) -> dict[str, Path]:
    """Each walk-through written to ``folder`` as its module: package -> path."""
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for heading, (package, _) in KINDS.items():
        name, code = _walkthrough(heading)
        path = folder / f"{name}.py"
        path.write_text(code, encoding="utf-8")
        out[package] = path
    return out


def test_every_walkthrough_is_found_and_names_its_own_module():
    names = [_walkthrough(h)[0] for h in KINDS]
    assert len(set(names)) == len(names) and all(names)


def test_the_walkthroughs_type_check_as_printed(tmp_path):
    paths = _modules(tmp_path / "src")
    env = dict(os.environ, MYPYPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml"),
                           "--cache-dir", str(tmp_path / "mypy_cache"), "--no-error-summary",
                           *map(str, paths.values())],
                          capture_output=True, text=True, cwd=ROOT, env=env)
    assert done.returncode == 0, done.stdout + done.stderr


def test_the_walkthroughs_register_and_build(tmp_path):
    paths = _modules(tmp_path / "src")
    ctrl, wind, backend = paths["controllers"].stem, paths["wind"].stem, paths["backends"].stem
    metric = paths["metrics/extra"].stem
    probe = (f"import sys; sys.path.insert(0, {str(tmp_path / 'src')!r})\n"
             f"import {ctrl}, {wind}, {backend}, {metric}\n"
             "from harness.controllers import build_controller, controller_spec, controller_types\n"
             "from harness.wind import wind_types\n"
             "from harness.backends import backend_types\n"
             f"spec = controller_spec({ctrl!r})\n"
             "loop = build_controller(spec.config.model_validate({'type': spec.type}))\n"
             f"assert {ctrl!r} in controller_types() and loop.term_names == ('term_heading_rad',)\n"
             f"assert {wind!r} in wind_types() and {backend!r} in backend_types()\n"
             "import numpy as np\n"
             "from harness.metrics.extra import metric_names, metric_specs\n"
             "from harness.metrics.keys import is_summary_key\n"
             f"assert {metric!r} in metric_names() and is_summary_key('rms_bank_rate_dps')\n"
             # roll 0, 2, 6, 6 deg at 0, 1, 2, 4 s: rates 2, 4, 0 deg/s, RMS sqrt(20 / 3)
             "cols = {'time_s': np.array([0, 1, 2, 4.0]), 'roll_deg': np.array([0, 2, 6, 6.0])}\n"
             f"spec = next(s for s in metric_specs() if s.name == {metric!r})\n"
             "got = spec.evaluate(cols.__getitem__, np.ones(4, bool))['rms_bank_rate_dps']\n"
             "assert abs(got - (20 / 3) ** 0.5) < 1e-12, got\n")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr


def _plugin(folder: Path) -> tuple[dict[str, str], dict[str, str]]:
    """The walk-throughs as an installed distribution in ``folder``: their modules and a
    ``.dist-info`` whose entry points the registries' discovery loads. Returns the env that
    puts it on the path and package -> registered type."""
    paths = _modules(folder)
    info = folder / "walkthrough_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: walkthrough-plugin\nVersion: 0.1\n")
    groups = "".join(f"[{group}]\n{paths[package].stem} = {paths[package].stem}\n\n"
                     for package, group in KINDS.values())
    (info / "entry_points.txt").write_text(groups)
    path = os.pathsep.join(p for p in (str(folder), os.environ.get("PYTHONPATH", "")) if p)
    env = dict(os.environ, PYTHONPATH=path)
    return env, {package: path.stem for package, path in paths.items()}


def _status() -> str:
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all", "--", "tunes", "harness", "docs"],
                          capture_output=True, text=True, cwd=ROOT).stdout


@pytest.mark.xdist_group("walkthrough_plugin")
def test_the_walkthroughs_installed_as_a_plugin_keep_the_suite_green(tmp_path):
    env, types = _plugin(tmp_path / "plugin")
    listed = "\n".join(f"from {mod.split(':')[0]} import {mod.split(':')[1]}\n"
                       f"assert {types[package]!r} in {mod.split(':')[1]}(), {mod!r}" for package, mod in LISTS.items())
    found = subprocess.run([sys.executable, "-c", listed], capture_output=True, text=True, cwd=ROOT, env=env)
    assert found.returncode == 0, found.stderr  # discovered through the entry points alone
    before = _status()
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "-p", "no:xdist",
                           "--no-header", *SUITE], capture_output=True, text=True, cwd=ROOT, env=env)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert " passed" in done.stdout and "failed" not in done.stdout
    assert _status() == before  # nothing written into the repository: no tune, result or held-out row
