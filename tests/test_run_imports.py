"""``aapf-run`` imports the flight models, never the airframe workshop or the loop design
(:mod:`harness.airframes`, :mod:`harness.autopilot`) nor the numerics only they use
(python-control, SciPy): those are ``aapf-aircraft``'s, and a run should not pay for them at
start-up.

Probed in a fresh interpreter, after what a run does: the command's module, the scenario read,
every backend and controller listed (the registries' discovery run), a flight flown.
"""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WORKSHOP = ("harness.airframes", "harness.autopilot", "control", "scipy")


def _modules_after(code: str) -> list[str]:
    probe = f"import json, sys\n{code}\nprint(json.dumps(sorted(sys.modules)))\n"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(done.stdout.splitlines()[-1])


def _workshop(modules: list[str]) -> list[str]:
    return [m for m in modules if any(m == w or m.startswith(w + ".") for w in WORKSHOP)]


def test_loading_a_scenario_and_listing_the_registries_imports_no_workshop():
    modules = _modules_after(
        "import harness.cli.run\n"
        "from harness.config import load_scenario\n"
        "load_scenario('scenarios/lateral.yaml')\n"
        "from harness.backends import backend_types\n"
        "from harness.controllers import controller_types\n"
        "assert 'point_mass' in backend_types() and 'aapf_pid' in controller_types()\n"
    )
    assert "harness.config.scenario" in modules and "harness.backends.registry" in modules  # the probe ran
    assert _workshop(modules) == []


def test_a_flown_run_imports_no_workshop(tmp_path):
    modules = _modules_after(
        "from harness.cli.run import main\n"
        f"rc = main(['scenarios/lateral.yaml', '--no-plots', '--quiet', '--out', {str(tmp_path / 'run')!r}])\n"
        "assert rc == 0, rc\n"
    )
    assert "harness.backends.jsbsim" in modules  # it flew the JSBSim model
    assert (tmp_path / "run" / "summary.json").is_file()
    assert _workshop(modules) == []


def test_the_probe_sees_a_workshop_import():
    modules = _modules_after("import harness.airframes.contract\nimport harness.autopilot.loop_design\n")
    assert "harness.airframes.contract" in _workshop(modules)
    assert "harness.autopilot.loop_design" in _workshop(modules)
    assert "control" in _workshop(modules)  # the loop design's transfer functions


UNFLOWN = ("baselines.linear_pid", "baselines.pursuit", "baselines.symmetric_apf", "harness.controllers.linear_pid",
           "harness.controllers.pursuit", "harness.controllers.symmetric_apf", "harness.wind.steady",
           "harness.wind.step", "harness.wind.shear", "harness.backends.point_mass", "pandas", "matplotlib",
           "pyarrow", "tqdm")


def test_a_run_imports_only_the_models_it_flies_and_the_listings_find_every_one(tmp_path):
    """The registries name their built-ins and import one when its type is looked up: a lateral
    run (the AAPF-PID, a gust, JSBSim) pays for no other controller, wind model or backend, nor
    for pandas, matplotlib, pyarrow or the progress bar of a quiet run; listing them imports
    them all, in the listings' order."""
    modules = _modules_after(
        "from harness.cli.run import main\n"
        f"rc = main(['scenarios/lateral.yaml', '--no-plots', '--quiet', '--set', 'duration_s=1', '--set', "
        f"'gusts=[]', '--set', 'expect={{}}', '--out', {str(tmp_path / 'run')!r}])\n"
        "assert rc == 0, rc\n"
    )
    assert "harness.controllers.aapf_pid" in modules and "harness.backends.jsbsim" in modules
    assert [m for m in UNFLOWN if m in modules] == []
    listed = subprocess.run(
        [sys.executable, "-c",
         "from harness.backends import backend_types\n"
         "from harness.controllers import controller_types, controller_spec\n"
         "from harness.wind import wind_types\n"
         "controller_spec('pursuit')\n"  # one looked up first keeps its place in the listing
         "print(controller_types()[:4], backend_types()[:2], wind_types()[:4])\n"],
        capture_output=True, text=True, check=True, cwd=ROOT).stdout.strip()
    assert listed == ("('aapf_pid', 'linear_pid', 'symmetric_apf', 'pursuit') ('jsbsim', 'point_mass') "
                      "('one_minus_cosine', 'steady', 'step', 'shear')")
