# The harness's declaration of the Zagi: what the generic JSBSim adapter needs to know about
# this airframe and its autopilot (harness/config/aircraft.py validates it on load).
name: zagi
description: Zagi flying wing (Beard & McLain, Table E.1), elevons, no rudder, 200 W electric motor
sources:
  - "R. W. Beard, T. W. McLain, Small Unmanned Aircraft: Theory and Practice, Princeton, 2012, Table E.1"
trim:
  # No rudder: JSBSim's full trim cannot zero the yaw axis, so trim longitudinally ...
  mode: longitudinal
  # ... and cancel the propeller's roll torque with the aileron: da = -L_prop / (Cl_da qbar S b).
  propeller_torque: aileron
  cl_da_per_rad: 0.1682          # Beard & McLain Table E.1
  aileron_full_rad: 0.5236       # fcs/aileron-cmd-norm = 1 (zagi.xml, channel roll)
  elevator_full_rad: 0.7854      # fcs/elevator-cmd-norm = 1 (zagi.xml, channel pitch)
surfaces:
  aileron_pos: fcs/effective-aileron-pos-rad   # half the elevon difference
  elevator_pos: fcs/elevator-pos-rad           # the elevon mean
  rudder_pos: null
autopilot:
  file: Systems/zagi_autopilot.xml
  # What a user may set after the trim (autopilot.tuning in a scenario), with sane ranges.
  tunable:
    ap/heading-tau-s: {unit: s, min: 0.2, max: 10.0, doc: "heading-hold time constant (roll command = V/(g tau) * heading error)"}
    ap/roll-cmd-rate-limit-radps: {unit: rad/s, min: 0.1, max: 20.0, doc: "rate limit of the bank command"}
    ap/sideslip-to-roll-gain: {unit: rad/rad, min: 0.0, max: 5.0, doc: "dutch-roll damping: bank command per rad of sideslip"}
    ap/roll-guard-gain: {unit: "1", min: 0.0, max: 10.0, doc: "gain of the aileron guard near the roll limit"}
    ap/roll-kp: {unit: rad/rad, min: 0.1, max: 5.0, doc: "roll hold: aileron per rad of roll error"}
    ap/roll-kd-s: {unit: s, min: 0.0, max: 1.0, doc: "roll hold: aileron per rad/s of roll rate"}
    ap/roll-ki: {unit: 1/s, min: 0.0, max: 5.0, doc: "roll hold: integral gain"}
    ap/pitch-kp: {unit: rad/rad, min: 0.1, max: 10.0, doc: "pitch hold: elevator per rad of pitch error"}
    ap/pitch-kd-s: {unit: s, min: 0.0, max: 2.0, doc: "pitch hold: elevator per rad/s of pitch rate"}
    ap/pitch-ki: {unit: 1/s, min: 0.0, max: 5.0, doc: "pitch hold: integral gain"}
    ap/airspeed-kp: {unit: 1/(m/s), min: 0.0, max: 2.0, doc: "airspeed hold: throttle per m/s of error"}
    ap/airspeed-ki: {unit: 1/m, min: 0.0, max: 2.0, doc: "airspeed hold: integral gain"}
