"""``autopilot.design:`` of ``aircraft.yaml``: what ``aapf-aircraft tune`` designs the generic
autopilot's inner loops for (docs/aircraft.md, "Tuning the generic autopilot"). Every key is
optional; the defaults are documented at each field, and a bandwidth left null is found from the
airframe (the surface's saturation rule of Beard & McLain sec. 6.1, lowered until the margins hold).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from harness.core.base import ConfigModel, PositiveFloat

Damping = PositiveFloat
Separation = PositiveFloat


class RollDesign(ConfigModel):
    bandwidth_radps: PositiveFloat | None = None  # null: full aileron at saturation_error_deg, capped
    damping: Damping = 0.9
    saturation_error_deg: PositiveFloat = 15.0  # Beard & McLain's e_max: the bank error of full aileron
    # the bank-command rate limit as a fraction of the steady roll rate at full aileron
    bank_rate_fraction: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5


class PitchDesign(ConfigModel):
    bandwidth_radps: PositiveFloat | None = None
    damping: Damping = 0.7
    saturation_error_deg: PositiveFloat = 15.0


class HeadingDesign(ConfigModel):
    separation: Separation = 10.0  # roll loop's bandwidth / heading loop's (Beard & McLain: 5-10)
    bank_range_deg: PositiveFloat = 40.0  # tau at least the time the bank command takes for +-this


class AirspeedDesign(ConfigModel):
    bandwidth_radps: PositiveFloat | None = None  # the crossover; null: the pitch loop's / separation, lowered
    separation: Separation = 10.0
    zero_ratio: Annotated[float, Field(ge=1.0, le=20.0)] = 4.0  # the PI's zero this many times below the crossover


class YawDesign(ConfigModel):
    damping: Damping = 0.7  # the dutch roll's, with the yaw damper
    stiffening: Annotated[float, Field(ge=1.0, le=5.0)] = 1.2  # dutch-roll frequency raised by the sideslip feedback
    washout_s: PositiveFloat = 1.0
    # where the rudder stops short of its slope's deflection (a clip before its scale), the sideslip
    # [deg] at which the sideslip gain alone reaches the stop: Beard & McLain's saturation rule,
    # k_beta = dr_max / e_beta_max, as the gain's floor
    stop_sideslip_deg: PositiveFloat = 2.5


class MarginsRequired(ConfigModel):
    phase_deg: PositiveFloat = 45.0
    gain_db: PositiveFloat = 6.0


class AutopilotDesign(ConfigModel):
    """The design targets of every inner loop; ``integrator_ratio``: each integrator's zero
    this many times below its loop's bandwidth; ``max_overshoot``: of the verifying step
    responses, as a fraction of the step; ``max_settle_s``: the latest a verifying pitch or airspeed
    step may settle (the heading steps' time is the turn's, at the bank limit)."""

    roll: RollDesign = RollDesign()
    pitch: PitchDesign = PitchDesign()
    heading: HeadingDesign = HeadingDesign()
    airspeed: AirspeedDesign = AirspeedDesign()
    yaw: YawDesign = YawDesign()
    margins: MarginsRequired = MarginsRequired()
    integrator_ratio: PositiveFloat = 10.0
    max_overshoot: PositiveFloat = 0.25
    max_settle_s: PositiveFloat = 20.0  # a pitch or airspeed step settling later (into 5 %) is refused
