"""aapf_pid is the pure control law: importing it pulls in no harness, simulator or I/O stack."""

import json
import subprocess
import sys

FORBIDDEN = ("harness", "jsbsim", "yaml", "matplotlib", "pandas", "pydantic")


def test_import_pulls_in_nothing_forbidden():
    code = (
        "import json, sys\n"
        "import aapf_pid, aapf_pid.gains, aapf_pid.field, aapf_pid.controller\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    modules = json.loads(done.stdout)
    assert "aapf_pid.controller" in modules  # the probe did import the package
    bad = sorted(m for m in modules if m.split(".")[0] in FORBIDDEN)
    assert bad == [], f"aapf_pid imported {bad}"


def test_public_api_names():
    import aapf_pid

    for name in ("Gains", "NonlinearPID", "ControllerOutput", "X_FORMS", "TERM_NAMES", "wrap_angle_rad",
                 "potential", "potential_gradient", "velocity_field", "equilibrium_error_x_m"):  # fmt: skip
        assert hasattr(aapf_pid, name), name
    assert set(aapf_pid.__all__) <= set(dir(aapf_pid))
