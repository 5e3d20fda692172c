# Tuning study (docs/tuning.md), stage 3, x_form printed: a Latin hypercube in a box of a factor 2
# either way (log scale) around the best set of stage 2 (sweeps/tune_random2.yaml, rounded to
# 3 digits: alpha 2.83, beta 4.73, gamma 0.353, epsilon 0.0384, delta_ix1 0.0148, delta_ix2 0.0195, delta_iy 0.00574, delta_iz 0.777, delta_dx1 6.99, delta_dx2 30.6, delta_dy 1.16, delta_dz 2.33).
# It refines the set and measures how sensitive the result is to the gains.
# Runs = 4 scenarios x 200 samples = 800; the same samples under every scenario.
#   aapf-sweep sweeps/tune_local_printed.yaml --out runs/tune_local_printed.csv --workers 2
name: tune_local_printed
description: AAPF-PID gains within a factor 2 of the stage-2 best, x_form printed, four scenarios
base: ../scenarios/lateral.yaml
set:
  controller.type: aapf_pid
  controller.x_form: printed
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
  seed: 32
  method: lhs
  params:
    controller.alpha: {min: 1.415, max: 5.66, scale: log}
    controller.beta: {min: 2.365, max: 9.46, scale: log}
    controller.gamma: {min: 0.1765, max: 0.706, scale: log}
    controller.epsilon: {min: 0.0192, max: 0.0768, scale: log}
    controller.delta_ix1: {min: 0.0074, max: 0.0296, scale: log}
    controller.delta_ix2: {min: 0.00975, max: 0.039, scale: log}
    controller.delta_iy: {min: 0.00287, max: 0.01148, scale: log}
    controller.delta_iz: {min: 0.3885, max: 1.554, scale: log}
    controller.delta_dx1: {min: 3.495, max: 13.98, scale: log}
    controller.delta_dx2: {min: 15.3, max: 61.2, scale: log}
    controller.delta_dy: {min: 0.58, max: 2.32, scale: log}
    controller.delta_dz: {min: 1.165, max: 4.66, scale: log}
