# Per-aircraft declaration read by the harness (schema: docs/aircraft.md, "aircraft.yaml").
name: zagi
description: Zagi flying wing (1.56 kg, 1.42 m span), Beard and McLain Table E.1, elevons, no rudder
sources:
  - "R. W. Beard and T. W. McLain, Small Unmanned Aircraft: Theory and Practice, Princeton University Press, 2012, Appendix E, Table E.1 (Zagi flying wing) and Chapter 4"
trim:
  mode: longitudinal        # no rudder: JSBSim's full trim cannot zero the yaw axis
  propeller_torque: aileron # cancel moments/l-prop-lbsft with aileron trim using cl_da
  cl_da_per_rad: 0.1682     # Beard Table E.1 Cl_delta_a
  aileron_full_rad: 0.5236  # 30 deg differential (zagi.xml, channel roll)
  elevator_full_rad: 0.7854 # 45 deg (zagi.xml, channel pitch)
surfaces:
  aileron_pos: fcs/effective-aileron-pos-rad
  elevator_pos: fcs/elevator-pos-rad
  rudder_pos: null
autopilot:
  file: Systems/zagi_autopilot.xml
  tunable:   # properties a user may set after trim; defaults and design notes in the autopilot file
    aapf/heading-tau-s: {unit: s, min: 0.8, max: 5.0, doc: "heading loop time constant (K_psi = Va/(g tau)); 1.2 s keeps it 8x below the roll loop"}
    aapf/roll-cmd-rate-limit-radps: {unit: rad/s, min: 0.1, max: 20.0, doc: "bank-command rate limit"}
    aapf/roll-kp: {unit: rad/rad, min: 0.3, max: 3.0, doc: "aileron per rad of bank error at 15 m/s (scaled with 1/qbar)"}
    aapf/roll-kd-s: {unit: s, min: 0.0, max: 0.3, doc: "aileron per rad/s of Euler roll rate at 15 m/s (scaled with 1/qbar)"}
    aapf/roll-ki: {unit: 1/s, min: 0.0, max: 1.0, doc: "roll integrator (active within 5 deg of the command)"}
    aapf/roll-guard-gain: {unit: rad/rad, min: 0.0, max: 5.0, doc: "aileron per rad of bank beyond (roll limit - 1 deg)"}
    aapf/sideslip-to-roll-gain: {unit: rad/rad, min: 0.0, max: 2.0, doc: "bank command per rad of sideslip (dutch-roll damping through the velocity vector)"}
    aapf/pitch-kp: {unit: rad/rad, min: 0.5, max: 3.0, doc: "elevator per rad of pitch error at 15 m/s (scaled with 1/qbar)"}
    aapf/pitch-kd-s: {unit: s, min: 0.0, max: 0.6, doc: "elevator per rad/s of Euler pitch rate at 15 m/s (scaled with 1/qbar)"}
    aapf/pitch-ki: {unit: 1/s, min: 0.0, max: 2.0, doc: "pitch integrator (frozen while the elevator is saturated)"}
    aapf/airspeed-kp: {unit: 1/(m/s), min: 0.05, max: 1.0, doc: "throttle per m/s of airspeed error"}
    aapf/airspeed-ki: {unit: 1/m, min: 0.0, max: 1.0, doc: "airspeed integrator (frozen while the throttle is saturated)"}
envelope:
  # Written by `aapf-aircraft envelope zagi`: the speeds at which this model trims level
  # (harness/airframes/envelope.py). Scenario speeds outside them are refused, or adapted with
  # speeds: adapt (docs/limits.md). Measure again rather than edit: tests/test_envelope.py compares.
  min_level_mps: 9.22
  max_level_mps: 24.03
  cruise_mps: 16.62   # the middle of the two
  altitude_m: 150
  found_by: "find_envelope: level trims at 150 m from 1 m/s up, ends bisected to 0.05 m/s (harness/airframes/envelope.py)"
  min_limited_by: "wdot/alpha at 9.19 m/s"
  max_limited_by: "udot/throttle at 24.06 m/s"
point_mass_model:
  # Written by `aapf-aircraft measure zagi` (harness/autopilot/identify.py): the point mass fitted to
  # this model's step responses; `backend: {type: point_mass, like: zagi}` flies it.
  # Measure again rather than edit: tests/test_identify.py re-measures and compares.
  measured_at_mps: 15
  roll_tau_s: 0.2234   # roll time constant [s]
  roll_rate_limit_deg_s: 48.95   # bank-command rate limit [deg/s]
  heading_tau_s: 1.057   # heading time constant [s]
  pitch_tau_s: 0.2701   # pitch time constant [s]
  airspeed_tau_s: 0.9386   # airspeed time constant [s]
  airspeed_rate_limit_mps2: 1.527   # airspeed rate limit [m/s^2]
  residual: {roll_deg: 1.21, heading_deg: 3.13, pitch_deg: 0.243, airspeed_mps: 0.342}   # RMS of the fit's error per signal [deg, m/s]
