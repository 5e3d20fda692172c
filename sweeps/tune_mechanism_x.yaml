# Tuning study (docs/tuning.md): why alpha = beta = 10 fails on the Zagi, along-track channel.
# No gusts, the UAV starts on the point; the lateral/vertical channel is the one that works
# (gamma = 1, delta_dy = delta_dz = 3, no integral), so any oscillation is the x channel's own.
# cases: alpha = beta; grid: x_form x delta_dx1 x delta_dx2 (damping in each zone separately).
#   aapf-sweep sweeps/tune_mechanism_x.yaml --out runs/tune_mechanism_x.csv --workers 2
name: tune_mechanism_x
description: x-channel limit cycle vs alpha = beta and the x damping, no gusts, started on the point
base: ../scenarios/lateral.yaml
set:
  gusts: []
  uav.along_track_m: 0
  uav.cross_track_m: 0
  controller: {type: aapf_pid, gamma: 1, epsilon: 0.3, delta_ix1: 0, delta_ix2: 0, delta_iy: 0,
               delta_iz: 0, delta_dy: 3, delta_dz: 3}
  expect: {}
cases:
  - {label: alpha=beta=0.3, set: {controller.alpha: 0.3, controller.beta: 0.3}}
  - {label: alpha=beta=1, set: {controller.alpha: 1, controller.beta: 1}}
  - {label: alpha=beta=2, set: {controller.alpha: 2, controller.beta: 2}}
  - {label: alpha=beta=3, set: {controller.alpha: 3, controller.beta: 3}}
  - {label: alpha=beta=5, set: {controller.alpha: 5, controller.beta: 5}}
  - {label: alpha=beta=10, set: {controller.alpha: 10, controller.beta: 10}}
grid:
  controller.x_form: [printed, normalized]
  controller.delta_dx1: [0, 10]
  controller.delta_dx2: [0, 10]
