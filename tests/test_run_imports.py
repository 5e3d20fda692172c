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
