"""The tuned linear PID as a policy: a policy module as a user writes one.

    controller: {type: policy, module: "examples/linear_pid_policy.py:make_policy"}

(a path relative to the working directory, here the repository's root; a module on the Python
path is named ``package.module:make_policy``). ``make_policy(spec)`` is called once per run and
returns the policy, a callable from the observation (``spec.observation_names``, docs/gym.md) to
the action (heading offset [rad], pitch [rad], airspeed [m/s]). This one is the harness's linear
PID with the gains aapf-tune found for the Zagi (tunes/results/zagi/linear_pid/best.yaml), made a
policy by ``harness.controllers.policy.controller_policy``; a trained network would be loaded
here instead, its weights named by ``options`` (``spec.options``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from harness.config import load_scenario
from harness.controllers.policy import ControllerPolicy, PolicySpec, controller_policy

TUNED = Path(__file__).resolve().parent.parent / "tunes" / "results" / "zagi" / "linear_pid" / "best.yaml"
"""aapf-tune's best trial for the linear PID on the Zagi: a scenario whose controller holds the gains."""


def tuned_controller(path: str | Path = TUNED) -> Any:
    """The controller config of a tuned scenario file (default :data:`TUNED`)."""
    return load_scenario(path).controller


def make_policy(spec: PolicySpec) -> ControllerPolicy:
    """The tuned linear PID for ``spec``; ``options: {gains_from: FILE}`` takes another tuned scenario."""
    return controller_policy(tuned_controller(spec.options.get("gains_from", TUNED)), spec)
