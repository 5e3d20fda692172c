# The ladder of plants (issue 12, docs/reproduction/plant.md): the same scenario on plants from
# near-ideal to the JSBSim Zagi. `aapf-sweep sweeps/plant_ladder.yaml` flies Figure 11 on each;
# the report (python -m harness.report.plant) flies every claim of harness/metrics/claims.py on
# each, with both x_form readings and both starts, and adds "JSBSim <name> as shipped" for
# every aircraft in aircraft/.
# The Zagi's time constants: roll 0.12 s and airspeed 1.6 s as measured by step responses of
# the JSBSim Zagi (issue 12's independent study), heading 1.2 s = its ap/heading-tau-s (the
# same law: bank command V / (g tau) * heading error); pitch 0.4 s is the point mass default.
name: plant_ladder
description: Figure 11 on the ladder of plants
base: ../scenarios/combined.yaml
cases:
  - label: point mass, near-ideal
    set: {backend.type: point_mass, backend.roll_tau_s: 0.02, backend.pitch_tau_s: 0.02,
          backend.airspeed_tau_s: 0.05, backend.heading_tau_s: 0.05}
  - label: point mass, Zagi time constants
    set: {backend.type: point_mass, backend.roll_tau_s: 0.12, backend.pitch_tau_s: 0.4,
          backend.airspeed_tau_s: 1.6, backend.heading_tau_s: 1.2}
  - label: JSBSim zagi, roll path opened (bank rate limit 10 rad/s)
    set: {aircraft: zagi, autopilot.tuning.ap/roll-cmd-rate-limit-radps: 10}
