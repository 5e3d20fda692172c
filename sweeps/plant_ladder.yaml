# The ladder of plants (docs/reproduction/plant.md): the same scenario on plants from
# near-ideal to the JSBSim Zagi. `aapf-sweep sweeps/plant_ladder.yaml` flies Figure 11 on each;
# the report (python -m harness.report.plant) flies every claim of harness/metrics/claims.py on
# each, with both x_form readings and both starts, and adds for every aircraft in aircraft/
# "point mass like <name>" (backend: {type: point_mass, like: <name>}: the point mass fitted to its
# JSBSim model by `aapf-aircraft measure <name>`) and "JSBSim <name> as shipped".
# The row below with the Zagi's time constants as measured on the JSBSim Zagi
# (roll 0.12 s, airspeed 1.6 s; heading 1.2 s = aapf/heading-tau-s; pitch: the default 0.4 s).
name: plant_ladder
description: Figure 11 on the ladder of plants
base: ../scenarios/combined.yaml
cases:
  - label: point mass, near-ideal
    set: {backend.type: point_mass, backend.roll_tau_s: 0.02, backend.pitch_tau_s: 0.02,
          backend.airspeed_tau_s: 0.05, backend.heading_tau_s: 0.05}
  - label: point mass, Zagi time constants (issue 12's values)
    set: {backend.type: point_mass, backend.roll_tau_s: 0.12, backend.pitch_tau_s: 0.4,
          backend.airspeed_tau_s: 1.6, backend.heading_tau_s: 1.2}
  - label: JSBSim zagi, roll path opened (bank rate limit 10 rad/s)
    set: {aircraft: zagi, autopilot.tuning.aapf/roll-cmd-rate-limit-radps: 10}
