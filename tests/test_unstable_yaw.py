"""A statically unstable dutch roll's yaw loop (harness/autopilot/inner_design.py): its stiffening
raised until the margins hold, a stable one's left as declared."""

from __future__ import annotations

from harness.autopilot import inner_identify as ii
from harness.autopilot.inner_design import GA, design_loops
from harness.core.autopilot_design import AutopilotDesign


def _plants(n_beta: float) -> ii.Plants:
    # XB-70 at 89.8 m/s, as tune identified it (its yaw with the roll held)
    return ii.Plants(89.81, 150.0, 4869.6, 1 / 120, ii.Actuator(0.35, 0.0), ii.Actuator(0.3, 0.0),
                     ii.Actuator(0.2774, 0.00829), ii.RollPlant(3.63, 4.65, 1.0), ii.PitchPlant(10.5, 8.67, -3.16, 1.0),
                     ii.YawPlant(-0.246, n_beta, -0.244, -0.405, 0.995), None)


def _yaw(n_beta: float):
    loops, gains, problems = design_loops(_plants(n_beta), AutopilotDesign())
    return next(lp for lp in loops if lp.loop == "yaw"), gains, problems


def test_an_unstable_dutch_rolls_stiffening_is_raised_until_the_margins_hold():
    yaw, gains, problems = _yaw(-1.75)
    assert yaw.ok and not [p for p in problems if p.startswith("yaw")]
    assert "unstable" in yaw.design and "stiffened 1.5 times" in yaw.design
    assert yaw.margins.phase_margin_deg >= 45.0 and yaw.margins.closed_loop_stable
    # the opposite data: the stable airframe (B747's weathercock) keeps the declared stiffening
    stable, stable_gains, _ = _yaw(0.36)
    assert stable.ok and "unstable" not in stable.design
    assert stable_gains[GA.SIDESLIP_KP.name] < gains[GA.SIDESLIP_KP.name]
