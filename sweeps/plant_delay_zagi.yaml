# A boundary of the Figure 11 result (docs/reproduction/plant.md): the combined gusts
# with the paper's gains on the point mass with the Zagi's time constants (measured on the JSBSim Zagi, as
# the row of sweeps/plant_ladder.yaml), one inner-loop property varied: the setpoint transport
# delay. Four cases: both x_form readings, both starts (as the file: 20 m behind and 10 m left
# of a point ramping 10 -> 15 m/s; on the point, both at 15 m/s).
# Run: aapf-sweep sweeps/plant_delay_zagi.yaml --workers 2   (report: python -m harness.report.plant)
name: plant_delay_zagi
description: Figure 11 error against the setpoint transport delay, point mass with the Zagi's time constants
base: ../scenarios/combined.yaml
set:
  backend.type: point_mass
  backend.roll_tau_s: 0.12
  backend.pitch_tau_s: 0.4
  backend.airspeed_tau_s: 1.6
  backend.heading_tau_s: 1.2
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
  backend.setpoint_delay_s: [0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5]
