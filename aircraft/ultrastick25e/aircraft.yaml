# Per-aircraft declaration read by the harness (schema: docs/aircraft.md, "aircraft.yaml").
name: ultrastick25e
description: Ultra Stick 25e electric trainer (1.79 kg, 1.26 m span), UMN OpenFlight AVL model, ailerons/elevator/rudder
sources:
  - "University of Minnesota UAV Laboratory, OpenFlight, UASLab/OpenFlight: Simulation/Config/UltraStick25e/ParamDef_UltraStick25e.m (AVL aerodynamic tables, mass properties, APC 12x6E / E-flite Power 25 wind-tunnel data, actuator models)"
  - "A. Dorobantu, A. Murch, B. Mettler, G. Balas, System Identification for Small, Low-Cost, Fixed-Wing Unmanned Aircraft, Journal of Aircraft 50(4), 2013"
trim:
  # JSBSim do_trim mode 1: with a rudder the full trim zeroes all six axes (checked at 10, 15 and
  # 20 m/s: at 15 m/s aileron 0.0196 and rudder 0.0019 normalised, phi -0.02 deg, and 60 s
  # hands-off afterwards within 0.03 deg of roll). The tables of docs/aircraft.md come from
  # this mode; the longitudinal trim + aileron torque trim gives the same figures to their
  # printed precision (cl_da below is for that path).
  mode: full
  propeller_torque: none    # the full trim balances the propeller torque itself
  cl_da_per_rad: 0.2184     # Cl_daL - Cl_daR at 15 m/s (source tables; 0.203 at 10 m/s, 0.221 at 20 m/s)
  aileron_full_rad: 0.4363  # 25 deg servo limit
  elevator_full_rad: 0.4363
surfaces:
  aileron_pos: fcs/effective-aileron-pos-rad
  elevator_pos: fcs/elevator-pos-rad
  rudder_pos: fcs/rudder-pos-rad
autopilot:
  file: Systems/ultrastick25e_autopilot.xml
  tunable:   # properties a user may set after trim; defaults and design notes in the autopilot file
    aapf/heading-tau-s: {unit: s, min: 0.5, max: 5.0, doc: "heading loop time constant (K_psi = Va/(g tau)); below 0.8 s a 90 deg step overshoots"}
    aapf/roll-cmd-rate-limit-radps: {unit: rad/s, min: 0.1, max: 2.5, doc: "bank-command rate limit; above 2.0 the bank overshoots its limit at 10 m/s"}
    aapf/roll-kp: {unit: rad/rad, min: 0.2, max: 1.5, doc: "aileron per rad of bank error at 15 m/s (scaled with 1/qbar)"}
    aapf/roll-kd-s: {unit: s, min: 0.0, max: 0.1, doc: "aileron per rad/s of Euler roll rate at 15 m/s (scaled with 1/qbar)"}
    aapf/roll-ki: {unit: 1/s, min: 0.0, max: 2.0, doc: "roll integrator (active within 5 deg of the command)"}
    aapf/roll-guard-gain: {unit: rad/rad, min: 0.0, max: 2.0, doc: "aileron per rad of bank beyond (roll limit - 1 deg); 3 limit-cycles with the servo"}
    aapf/pitch-kp: {unit: rad/rad, min: 0.3, max: 2.5, doc: "elevator per rad of pitch error at 15 m/s (scaled with 1/qbar)"}
    aapf/pitch-kd-s: {unit: s, min: 0.0, max: 0.2, doc: "elevator per rad/s of Euler pitch rate at 15 m/s (scaled with 1/qbar)"}
    aapf/pitch-ki: {unit: 1/s, min: 0.0, max: 4.0, doc: "pitch integrator (frozen while the elevator is saturated)"}
    aapf/airspeed-kp: {unit: 1/(m/s), min: 0.05, max: 1.0, doc: "power fraction per m/s of airspeed error"}
    aapf/airspeed-ki: {unit: 1/m, min: 0.0, max: 1.0, doc: "airspeed integrator (frozen while the throttle is saturated)"}
    aapf/yaw-damper-gain-s: {unit: s, min: 0.0, max: 0.6, doc: "rudder per rad/s of washed-out yaw rate at 15 m/s (scaled with 1/qbar)"}
    aapf/yaw-damper-washout-s: {unit: s, min: 0.3, max: 5.0, doc: "yaw-damper washout time constant"}
    aapf/sideslip-to-rudder-gain: {unit: rad/rad, min: 0.0, max: 1.5, doc: "rudder per rad of sideslip at 15 m/s (scaled with 1/qbar)"}
    aapf/sideslip-to-rudder-ki: {unit: 1/s, min: 0.0, max: 2.0, doc: "sideslip integrator (frozen while the rudder is saturated)"}
envelope:
  # Written by `aapf-aircraft envelope ultrastick25e`: the speeds at which this model trims level
  # (harness/airframes/envelope.py). Scenario speeds outside them are refused, or adapted with
  # speeds: adapt (docs/limits.md). Measure again rather than edit: tests/test_envelope.py compares.
  min_level_mps: 9.47
  max_level_mps: 23.53
  cruise_mps: 16.5   # the middle of the two
  altitude_m: 150
  found_by: "find_envelope: level trims at 150 m from 1 m/s up, ends bisected to 0.05 m/s (harness/airframes/envelope.py)"
  min_limited_by: "qdot/elevator at 9.44 m/s (extrapolated: JSBSim named no axis)"
  max_limited_by: "udot/throttle at 23.56 m/s"
point_mass_model:
  # Written by `aapf-aircraft measure ultrastick25e` (harness/autopilot/identify.py): the point mass fitted to
  # this model's step responses; `backend: {type: point_mass, like: ultrastick25e}` flies it.
  # Measure again rather than edit: tests/test_identify.py re-measures and compares.
  measured_at_mps: 15
  roll_tau_s: 0.09353   # roll time constant [s]
  roll_rate_limit_deg_s: 107.3   # bank-command rate limit [deg/s]
  heading_tau_s: 0.6415   # heading time constant [s]
  pitch_tau_s: 0.1427   # pitch time constant [s]
  airspeed_tau_s: 1.08   # airspeed time constant [s]
  airspeed_rate_limit_mps2: 1.942   # airspeed rate limit [m/s^2]
  residual: {roll_deg: 1.04, heading_deg: 1.56, pitch_deg: 0.238, airspeed_mps: 0.553}   # RMS of the fit's error per signal [deg, m/s]
