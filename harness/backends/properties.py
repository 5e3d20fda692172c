"""The one catalog of JSBSim property names used by the project.

Every JSBSim property the harness reads or writes is a :class:`Prop` here, with its
unit, so no property-name string literal appears anywhere else (the adapter
:mod:`harness.backends.jsbsim` and the tests import from this module). Units follow
JSBSim's suffix convention (``-ft``, ``-fps``, ``-rad``, ``-deg``, ``-norm``).

The ``aapf/`` properties are the interface every aircraft's autopilot system file provides
(e.g. ``aircraft/zagi/Systems/zagi_autopilot.xml``), and the ``fcs/`` command properties the
interface of its ``<flight_control>`` section. ``aapf/`` and not JSBSim's customary ``ap/``:
stock models' own autopilots live there (the c172x's declares ``ap/throttle-cmd-norm``), and an
adopted model keeps its own autopilot beside the harness's. Only generic names are here (JSBSim's own, and
the ``aapf/*`` contract of harness/airframes/contract.py); what differs between aircraft (which
properties are its surfaces, its trim constants, its engines and how they start, the gains and
limits of its autopilot that a scenario may tune) is in each aircraft's ``aircraft.yaml``
(:mod:`harness.core.aircraft`) or its XML, not here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Prop:
    """A JSBSim property: its name in the property tree and its unit."""

    name: str
    unit: str
    doc: str = ""

    def __str__(self) -> str:
        return self.name


# ---------------------------------------------------------------- initial conditions
IC_LAT_GEOD = Prop("ic/lat-geod-deg", "deg", "geodetic latitude")
IC_LON = Prop("ic/long-gc-deg", "deg", "longitude")
IC_ALT_SL = Prop("ic/h-sl-ft", "ft", "altitude above mean sea level")
IC_TERRAIN_ELEVATION = Prop("ic/terrain-elevation-ft", "ft", "terrain elevation")
IC_PSI_TRUE = Prop("ic/psi-true-deg", "deg", "true heading")
IC_VT = Prop("ic/vt-fps", "ft/s", "true airspeed")
IC_GAMMA = Prop("ic/gamma-deg", "deg", "flight path angle")
IC_ALPHA = Prop("ic/alpha-deg", "deg", "angle of attack (with the flight path angle: the pitch)")
IC_PHI = Prop("ic/phi-deg", "deg", "roll angle")
IC_BETA = Prop("ic/beta-deg", "deg", "sideslip")
IC_P = Prop("ic/p-rad_sec", "rad/s", "roll rate")
IC_Q = Prop("ic/q-rad_sec", "rad/s", "pitch rate")
IC_R = Prop("ic/r-rad_sec", "rad/s", "yaw rate")

# ---------------------------------------------------------------- integrators (Propagate)
# 0 = none (state frozen); used to start the engines with the airframe frozen.
INTEGRATOR_RATE_ROT = Prop("simulation/integrator/rate/rotational", "enum")
INTEGRATOR_RATE_TRANS = Prop("simulation/integrator/rate/translational", "enum")
INTEGRATOR_POS_ROT = Prop("simulation/integrator/position/rotational", "enum")
INTEGRATOR_POS_TRANS = Prop("simulation/integrator/position/translational", "enum")
INTEGRATORS = (INTEGRATOR_RATE_ROT, INTEGRATOR_RATE_TRANS, INTEGRATOR_POS_ROT, INTEGRATOR_POS_TRANS)
SIM_TIME = Prop("simulation/sim-time-sec", "s")
SIM_RANDOM_SEED = Prop("simulation/randomseed", "int")

# ---------------------------------------------------------------- position and velocity
LAT_GEOD = Prop("position/lat-geod-deg", "deg")
LON = Prop("position/long-gc-deg", "deg")
ALT_SL = Prop("position/h-sl-ft", "ft")
ALT_AGL = Prop("position/h-agl-ft", "ft")
V_NORTH = Prop("velocities/v-north-fps", "ft/s", "ground velocity north")
V_EAST = Prop("velocities/v-east-fps", "ft/s")
V_DOWN = Prop("velocities/v-down-fps", "ft/s")
VT = Prop("velocities/vt-fps", "ft/s", "true airspeed")
VG = Prop("velocities/vg-fps", "ft/s", "ground speed")
P = Prop("velocities/p-rad_sec", "rad/s")
Q = Prop("velocities/q-rad_sec", "rad/s")
R = Prop("velocities/r-rad_sec", "rad/s")
H_DOT = Prop("velocities/h-dot-fps", "ft/s", "climb rate")

# ---------------------------------------------------------------- attitude and aero angles
PHI = Prop("attitude/phi-rad", "rad")
THETA = Prop("attitude/theta-rad", "rad")
PSI = Prop("attitude/psi-rad", "rad", "true heading in [0, 2 pi)")
ALPHA = Prop("aero/alpha-rad", "rad")
BETA = Prop("aero/beta-rad", "rad")
ALPHA_DEG = Prop("aero/alpha-deg", "deg", "a table variable (harness/backends/model_ranges.py)")
BETA_DEG = Prop("aero/beta-deg", "deg", "a table variable (harness/backends/model_ranges.py)")

# ---------------------------------------------------------------- accelerations (trim residuals)
UDOT = Prop("accelerations/udot-ft_sec2", "ft/s^2")
VDOT = Prop("accelerations/vdot-ft_sec2", "ft/s^2")
WDOT = Prop("accelerations/wdot-ft_sec2", "ft/s^2")
PDOT = Prop("accelerations/pdot-rad_sec2", "rad/s^2")
QDOT = Prop("accelerations/qdot-rad_sec2", "rad/s^2")
RDOT = Prop("accelerations/rdot-rad_sec2", "rad/s^2")

# ---------------------------------------------------------------- moments and aero reference
ROLL_MOMENT_PROP = Prop("moments/l-prop-lbsft", "lbf*ft", "propeller torque and gyroscopic roll moment")
QBAR = Prop("aero/qbar-psf", "lbf/ft^2")
WING_AREA = Prop("metrics/Sw-sqft", "ft^2")
WING_SPAN = Prop("metrics/bw-ft", "ft")
WING_CHORD = Prop("metrics/cbarw-ft", "ft")
WEIGHT = Prop("inertia/weight-lbs", "lbf")

# ---------------------------------------------------------------- flight controls (every aircraft)
THROTTLE_CMD = Prop("fcs/throttle-cmd-norm", "0..1", "pilot/trim throttle of engine 0 (throttle_cmd(i): engine i)")
THROTTLE_POS = Prop("fcs/throttle-pos-norm", "0..1", "engine 0's throttle after its FCS (trim + autopilot)")
PITCH_TRIM_CMD = Prop("fcs/pitch-trim-cmd-norm", "-1..1", "trim elevator (1: the declaration's trim.elevator_full_rad)")
ELEVATOR_CMD = Prop("fcs/elevator-cmd-norm", "-1..1")
AILERON_CMD = Prop("fcs/aileron-cmd-norm", "-1..1", "pilot/trim aileron (1: trim.aileron_full_rad, right wing down)")
RUDDER_CMD = Prop("fcs/rudder-cmd-norm", "-1..1")
# JSBSim's own elevator position; which property is an aircraft's elevator, aileron and rudder is
# its declaration's (surfaces:), as both shipped models compute this one it is catalogued for tests.
ELEVATOR_POS = Prop("fcs/elevator-pos-rad", "rad", "elevator position, + trailing edge down")

# ---------------------------------------------------------------- propulsion (engine 0; the functions: engine i)
PROPELLER_RPM = Prop("propulsion/engine/propeller-rpm", "rpm")
THRUST = Prop("propulsion/engine/thrust-lbs", "lbf")
SET_RUNNING = Prop("propulsion/set-running", "engine index", "written -1: JSBSim starts every engine (InitRunning)")
# The pilot's start switches of every engine: the starter, a piston's magnetos (3: both), a
# turbine's fuel cutoff (0: fuel on). A tuple, not three names: JSBSim binds each only where the
# model has an engine of its kind (none on an electric model such as the Zagi).
START_SWITCHES = (Prop("propulsion/starter_cmd", "0/1", "every engine's starter motor (1: cranking)"),
                  Prop("propulsion/magneto_cmd", "0..3", "every piston engine's magnetos (3: both)"),
                  Prop("propulsion/cutoff_cmd", "0/1", "every turbine's fuel cutoff (0: fuel on)"))


def throttle_cmd(engine: int) -> Prop:
    """Engine ``engine``'s pilot/trim throttle (``[0]`` is the node of :data:`THROTTLE_CMD`)."""
    return Prop(f"fcs/throttle-cmd-norm[{engine}]", "0..1", "pilot/trim throttle")


def flightgear_throttle(engine: int) -> Prop:
    """FlightGear's throttle lever of engine ``engine`` (its property tree's, which FlightGear
    copies into :func:`throttle_cmd`; absent in bare JSBSim): a model whose FCS reads it instead of
    the JSBSim command has its reads wired to the harness's throttle (harness/airframes/wiring.py)."""
    return Prop(f"/controls/engines/engine[{engine}]/throttle", "0..1", "FlightGear's throttle lever")


# FlightGear's copies of JSBSim's engine properties into its own tree (its JSBSim interface copies
# them each frame; bare JSBSim has none): the FlightGear name under /engines/engine[i]/ -> JSBSim's
# under propulsion/engine[i]/. A model that reads the copy reads JSBSim's own once adopted.
FLIGHTGEAR_ENGINE_COPIES = {
    "rpm": "engine-rpm", "mp-inhg": "map-inhg", "egt-degf": "egt-degF", "cht-degf": "cht-degF",
    "oil-temperature-degf": "oil-temperature-degF", "oil-pressure-psi": "oil-pressure-psi",
    "fuel-flow-gph": "fuel-flow-rate-gph", "running": "set-running", "thrust_lb": "thrust-lbs",
    "n1": "n1", "n2": "n2",
}
# FlightGear's levers that its JSBSim interface copies into JSBSim's commands, per engine.
FLIGHTGEAR_ENGINE_LEVERS = {"mixture": "fcs/mixture-cmd-norm", "propeller-pitch": "fcs/advance-cmd-norm"}


def flightgear_engine_copies(engine: int) -> dict[str, str]:
    """FlightGear property -> the JSBSim property it copies (or is copied into), for engine ``engine``."""
    out = {f"/engines/engine[{engine}]/{fg}": f"propulsion/engine[{engine}]/{js}"
           for fg, js in FLIGHTGEAR_ENGINE_COPIES.items()}
    out.update({f"/controls/engines/engine[{engine}]/{fg}": f"{js}[{engine}]"
                for fg, js in FLIGHTGEAR_ENGINE_LEVERS.items()})
    return out


def propeller_rpm(engine: int) -> Prop:
    """The rpm of engine ``engine``'s propeller (absent where its thruster is no propeller)."""
    return Prop(f"propulsion/engine[{engine}]/propeller-rpm", "rpm")


def engine_running(engine: int) -> Prop:
    """JSBSim's running flag of engine ``engine`` (1: running)."""
    return Prop(f"propulsion/engine[{engine}]/set-running", "0/1")


def engine_n1(engine: int) -> Prop:
    """A turbine's or turboprop's gas-generator speed (absent for a piston or a motor)."""
    return Prop(f"propulsion/engine[{engine}]/n1", "%")


def engine_power(engine: int) -> Prop:
    """The shaft power of engine ``engine`` (a piston's or a turboprop's; absent for a turbine)."""
    return Prop(f"propulsion/engine[{engine}]/power-hp", "hp")


def mixture_cmd(engine: int) -> Prop:
    """Engine ``engine``'s mixture lever (a piston engine's; 1 full rich)."""
    return Prop(f"fcs/mixture-cmd-norm[{engine}]", "0..1", "mixture lever")


def advance_cmd(engine: int) -> Prop:
    """Engine ``engine``'s propeller lever: a governor's rpm, minrpm at 0 to maxrpm at 1."""
    return Prop(f"fcs/advance-cmd-norm[{engine}]", "0..1", "propeller lever")


def constant_speed_mode(engine: int) -> Prop:
    """1: engine ``engine``'s variable-pitch propeller is governed; 0: its blade angle is held."""
    return Prop(f"propulsion/engine[{engine}]/constant-speed-mode", "0/1")


def blade_angle(engine: int) -> Prop:
    """Engine ``engine``'s propeller blade angle (held where the constant-speed mode is 0)."""
    return Prop(f"propulsion/engine[{engine}]/blade-angle", "deg")


GEAR_CMD = Prop("gear/gear-cmd-norm", "0..1", "landing gear lever, 1 down")
GEAR_POS = Prop("gear/gear-pos-norm", "0..1", "landing gear position, 1 down")


# ---------------------------------------------------------------- trim
DO_SIMPLE_TRIM = Prop("simulation/do_simple_trim", "mode")

# ---------------------------------------------------------------- wind and turbulence
GUST_NORTH = Prop("atmosphere/gust-north-fps", "ft/s", "user gust, air-mass velocity north")
GUST_EAST = Prop("atmosphere/gust-east-fps", "ft/s")
GUST_DOWN = Prop("atmosphere/gust-down-fps", "ft/s")
WIND_NORTH = Prop("atmosphere/wind-north-fps", "ft/s", "steady wind")
WIND_EAST = Prop("atmosphere/wind-east-fps", "ft/s")
WIND_DOWN = Prop("atmosphere/wind-down-fps", "ft/s")
TOTAL_WIND_NORTH = Prop("atmosphere/total-wind-north-fps", "ft/s", "steady + gust + turbulence")
TOTAL_WIND_EAST = Prop("atmosphere/total-wind-east-fps", "ft/s")
TOTAL_WIND_DOWN = Prop("atmosphere/total-wind-down-fps", "ft/s")
TURB_TYPE = Prop("atmosphere/turb-type", "enum", "0 none, 3 Milspec, 4 Tustin")
TURB_WINDSPEED_20FT = Prop("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", "ft/s")
TURB_SEVERITY = Prop("atmosphere/turbulence/milspec/severity", "0..7")
ATMOSPHERE_RANDOM_SEED = Prop("atmosphere/randomseed", "int")
TURB_TYPE_CODES = {"none": 0, "milspec": 3, "tustin": 4}

# ---------------------------------------------------------------- autopilot (every aircraft's autopilot file)
AP_ENGAGE = Prop("aapf/engage", "0/1", "0: outputs zero, integrators reset")
AP_HEADING_SETPOINT = Prop("aapf/heading-setpoint-deg", "deg", "true heading, any value")
AP_PITCH_SETPOINT = Prop("aapf/pitch-setpoint-deg", "deg")
AP_AIRSPEED_SETPOINT = Prop("aapf/airspeed-setpoint-mps", "m/s", "true airspeed")
AP_ROLL_LIMIT = Prop("aapf/roll-limit-deg", "deg")
AP_PITCH_LIMIT = Prop("aapf/pitch-limit-deg", "deg")
AP_AIRSPEED_MIN = Prop("aapf/airspeed-min-mps", "m/s")
AP_AIRSPEED_MAX = Prop("aapf/airspeed-max-mps", "m/s")
AP_ROLL_CMD = Prop("aapf/roll-cmd-rad", "rad", "roll command after the limit")
AP_PITCH_CMD = Prop("aapf/pitch-cmd-rad", "rad", "pitch command after the limit")
AP_AIRSPEED_CMD = Prop("aapf/airspeed-cmd-mps", "m/s", "airspeed command after the limits")
AP_HEADING_ERROR = Prop("aapf/heading-error-rad", "rad", "wrapped to (-pi, pi]")
# The shipped autopilots' gains and limits (aapf/roll-kp, aapf/heading-tau-s, ...) are their own:
# declared with unit and range in their aircraft.yaml (autopilot.tunable), not catalogued here.


class GENERIC_AP:  # noqa: N801 - a namespace of Props, not a type
    """The generic autopilot's (aircraft/common/generic_autopilot.xml) airframe description and
    the gains ``aapf-aircraft tune`` sets (harness/autopilot/inner_tune.py). A class, not
    module-level Props: tests/test_aircraft.py looks every module-level Prop up on the Zagi,
    whose own autopilot has not all of them."""

    AILERON_FULL = Prop("aapf/aileron-full-rad", "rad", "deflection at normalised command 1")
    ELEVATOR_FULL = Prop("aapf/elevator-full-rad", "rad")
    RUDDER_FULL = Prop("aapf/rudder-full-rad", "rad")
    AILERON_SIGN = Prop("aapf/aileron-sign", "+-1", "-1 where + aileron rolls left wing down")
    ELEVATOR_SIGN = Prop("aapf/elevator-sign", "+-1", "-1 where + elevator is nose up")
    RUDDER_SIGN = Prop("aapf/rudder-sign", "+-1", "-1 where + rudder is nose right")
    HAS_RUDDER = Prop("aapf/has-rudder", "0/1")
    AILERON_FF_BETA = Prop("aapf/aileron-ff-beta-gain", "rad/rad", "aileron per rad of sideslip, -Cl_beta/Cl_da")
    AILERON_FF_R = Prop("aapf/aileron-ff-r-gain", "rad", "aileron per unit r b/(2V), -Cl_r/Cl_da")
    RUDDER_FF_P = Prop("aapf/rudder-ff-p-gain", "rad", "rudder per unit p b/(2V)")
    RUDDER_FF_R = Prop("aapf/rudder-ff-r-gain", "rad", "rudder per unit r_turn b/(2V)")
    RUDDER_FF_ACCEL = Prop("aapf/rudder-ff-accel-s2", "s^2", "rudder per rad/s^2 of turn-rate spin-up")
    HEADING_TAU = Prop("aapf/heading-tau-s", "s", "heading loop time constant, K_psi = Va/(g tau)")
    ROLL_RATE_LIMIT = Prop("aapf/roll-cmd-rate-limit-radps", "rad/s", "bank-command rate limit")
    ROLL_KP = Prop("aapf/roll-kp", "rad/rad")
    ROLL_KD = Prop("aapf/roll-kd-s", "s")
    ROLL_KI = Prop("aapf/roll-ki", "1/s")
    PITCH_KP = Prop("aapf/pitch-kp", "rad/rad")
    PITCH_KD = Prop("aapf/pitch-kd-s", "s")
    PITCH_KI = Prop("aapf/pitch-ki", "1/s")
    AIRSPEED_KP = Prop("aapf/airspeed-kp", "1/(m/s)")
    AIRSPEED_KI = Prop("aapf/airspeed-ki", "1/m")
    QBAR_REF = Prop("aapf/qbar-ref-pa", "Pa", "dynamic pressure at which the gains hold (scaling 1)")
    YAW_DAMPER = Prop("aapf/yaw-damper-gain-s", "s", "rudder per rad/s of washed-out yaw rate")
    YAW_WASHOUT = Prop("aapf/yaw-damper-washout-s", "s")
    SIDESLIP_KP = Prop("aapf/sideslip-to-rudder-gain", "rad/rad")
    SIDESLIP_KI = Prop("aapf/sideslip-to-rudder-ki", "1/s")
    ELEVATOR_FF_DCL = Prop("aapf/elevator-ff-dcl-gain", "rad", "elevator per unit of lift coefficient needed")
    ELEVATOR_FF_Q = Prop("aapf/elevator-ff-q-gain", "rad", "elevator per unit q_turn c/(2V)")
    SIDESLIP_TO_ROLL = Prop("aapf/sideslip-to-roll-gain", "rad/rad", "bank command per rad of sideslip (rudderless)")


# The autopilot's outputs the airframe's <flight_control> sums into its surfaces and throttle
# (the contract: harness/airframes/contract.py); increments on the trimmed pilot commands.
AP_AILERON_CMD = Prop("aapf/aileron-cmd-norm", "-1..1")
AP_ELEVATOR_CMD = Prop("aapf/elevator-cmd-norm", "-1..1")
# Only where the airframe has a rudder, so in a tuple: not every model has it (tests/test_aircraft.py
# looks every module-level Prop up on the Zagi, which has none).
RUDDER_ONLY = (Prop("aapf/rudder-cmd-norm", "-1..1", "only where the airframe has a rudder"),)
AP_THROTTLE_CMD = Prop("aapf/throttle-cmd-norm", "-1..1")
# The generic autopilot's elevator + aileron and elevator - aileron, for a flying wing whose FCS
# does not mix (aircraft/common/generic_autopilot.xml); a tuple for the same reason as RUDDER_ONLY.
GENERIC_ELEVONS = (Prop("aapf/elevon-left-cmd-norm", "-1..1", "elevator + aileron"),
                   Prop("aapf/elevon-right-cmd-norm", "-1..1", "elevator - aileron"))

# ---------------------------------------------------------------- wiring of an adopted model
# `aapf-aircraft new` writes Systems/aapf_wiring.xml into a model it adopts: the sum of each pilot
# command and the autopilot's increment on it, which the model's files then read in place of the
# pilot command (harness/airframes/wiring.py). Only adopted models have these, so they are names
# made from the pilot command's, not module-level Props (every one of those exists on the Zagi).
NAMESPACE = "aapf/"  # every property the harness owns (its autopilots, the wiring) lies under it
WIRING_PREFIX = NAMESPACE + "wiring/"


def wired_name(pilot: str, engine: int | None = None) -> str:
    """The wiring's sum for pilot command ``pilot`` (``fcs/aileron-cmd-norm`` ->
    ``aapf/wiring/aileron-cmd-norm``; a throttle gets its engine's index: ``-0``, ``-1``...)."""
    base = WIRING_PREFIX + pilot.split("/", 1)[-1].split("[", 1)[0]
    return base if engine is None else f"{base}-{engine}"


# ---------------------------------------------------------------- unit conversions
FT_PER_M = 1.0 / 0.3048
M_PER_FT = 0.3048
N_M_PER_LBF_FT = 1.3558179483314004
N_PER_LBF = 4.4482216152605
