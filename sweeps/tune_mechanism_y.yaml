# Tuning study (docs/tuning.md): the lateral channel of the AAPF-PID on the Zagi.
# A steady crosswind from the left (1-cosine build-up from 20 s, never reversed) of 0..5 m/s;
# the x channel is one that works (normalized, alpha = beta = 1, delta_dx1 = delta_dx2 = 10),
# no integral terms, the UAV starts on the point. Figures over 60-100 s (the steady state).
# grid: gamma x crosswind x delta_dy (delta_dz = 3 throughout).
#   aapf-sweep sweeps/tune_mechanism_y.yaml --out runs/tune_mechanism_y.csv --workers 2
name: tune_mechanism_y
description: lateral limit cycle vs gamma, steady crosswind and delta_dy, started on the point
base: ../scenarios/lateral.yaml
set:
  gusts:
    - {direction: lateral_from_left, amplitude_mps: 0, length_m: 30, start_s: 20}
  uav.along_track_m: 0
  uav.cross_track_m: 0
  controller: {type: aapf_pid, x_form: normalized, alpha: 1, beta: 1, epsilon: 0.3,
               delta_ix1: 0, delta_ix2: 0, delta_iy: 0, delta_iz: 0,
               delta_dx1: 10, delta_dx2: 10, delta_dz: 3}
  metrics.window_start_s: 60
  expect: {}
grid:
  controller.gamma: [0.3, 1, 3, 10]
  gusts.0.amplitude_mps: [0.01, 1, 2, 3, 5]
  controller.delta_dy: [0, 1, 3, 10]
