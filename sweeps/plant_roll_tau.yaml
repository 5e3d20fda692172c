# A boundary of the Figure 11 result (docs/reproduction/plant.md): the combined gusts
# with the paper's gains on the near-ideal point mass, one inner-loop property varied:
# the roll time constant. Four cases: both x_form readings, both starts (as the file: 20 m behind and
# 10 m left of a point ramping 10 -> 15 m/s; on the point, both at 15 m/s).
# Run: aapf-sweep sweeps/plant_roll_tau.yaml --workers 2   (report: python -m harness.report.plant)
name: plant_roll_tau
description: Figure 11 error against the roll time constant, near-ideal point mass otherwise
base: ../scenarios/combined.yaml
set:
  backend.type: point_mass
  backend.roll_tau_s: 0.02
  backend.pitch_tau_s: 0.02
  backend.airspeed_tau_s: 0.05
  backend.heading_tau_s: 0.05
cases:
  - label: printed, behind
    set: {controller.x_form: printed}
  - label: printed, on the point
    set: {controller.x_form: printed, uav.along_track_m: 0, uav.cross_track_m: 0,
          leader.speed.initial_mps: 15, leader.speed.ramp_s: 0}
  - label: normalized, behind
    set: {controller.x_form: normalized}
  - label: normalized, on the point
    set: {controller.x_form: normalized, uav.along_track_m: 0, uav.cross_track_m: 0,
          leader.speed.initial_mps: 15, leader.speed.ramp_s: 0}
grid:
  backend.roll_tau_s: [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8]
