# Tuning study (docs/tuning.md), stage 3, x_form normalized: a Latin hypercube in a box of a factor 2
# either way (log scale) around the best set of stage 2 (sweeps/tune_random2.yaml, rounded to
# 3 digits: alpha 1.52, beta 0.113, gamma 0.31, epsilon 1.53, delta_ix1 0.608, delta_ix2 0.00285, delta_iy 0.173, delta_iz 0.00237, delta_dx1 0.918, delta_dx2 0.209, delta_dy 2.68, delta_dz 1.89).
# It refines the set and measures how sensitive the result is to the gains.
# Runs = 4 scenarios x 200 samples = 800; the same samples under every scenario.
#   aapf-sweep sweeps/tune_local_normalized.yaml --out runs/tune_local_normalized.csv --workers 2
name: tune_local_normalized
description: AAPF-PID gains within a factor 2 of the stage-2 best, x_form normalized, four scenarios
base: ../scenarios/lateral.yaml
set:
  controller.type: aapf_pid
  controller.x_form: normalized
cases:
  - label: lateral
    set:
      name: lateral
      duration_s: 100
      leader.segments: &straight []
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
  - label: longitudinal
    set:
      name: longitudinal
      duration_s: 100
      leader.segments: *straight
      gusts:
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: combined
    set:
      name: combined
      duration_s: 100
      leader.segments: *straight
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: turn
    set:
      name: turn
      duration_s: 120
      leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 60, course_rate_deg_s: 6}
      gusts:
        - {direction_ned: [0, 1, 0], amplitude_mps: 4, length_m: 30, start_s: 5}
random:
  n: 200
  seed: 31
  method: lhs
  params:
    controller.alpha: {min: 0.76, max: 3.04, scale: log}
    controller.beta: {min: 0.0565, max: 0.226, scale: log}
    controller.gamma: {min: 0.155, max: 0.62, scale: log}
    controller.epsilon: {min: 0.765, max: 3.06, scale: log}
    controller.delta_ix1: {min: 0.304, max: 1.216, scale: log}
    controller.delta_ix2: {min: 0.001425, max: 0.0057, scale: log}
    controller.delta_iy: {min: 0.0865, max: 0.346, scale: log}
    controller.delta_iz: {min: 0.001185, max: 0.00474, scale: log}
    controller.delta_dx1: {min: 0.459, max: 1.836, scale: log}
    controller.delta_dx2: {min: 0.1045, max: 0.418, scale: log}
    controller.delta_dy: {min: 1.34, max: 5.36, scale: log}
    controller.delta_dz: {min: 0.945, max: 3.78, scale: log}
