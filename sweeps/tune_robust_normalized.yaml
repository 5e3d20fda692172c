# Tuning study (docs/tuning.md): sensitivity of the shipped x_form normalized gain set
# (scenarios/tuned_*_normalized.yaml). Every gain drawn at once, log-uniform within a factor 1.25
# either way of the shipped value (Latin hypercube), on the four scenarios.
# Runs = 4 scenarios x 50 samples = 200.
#   aapf-sweep sweeps/tune_robust_normalized.yaml --out runs/tune_robust_normalized.csv --workers 2
name: tune_robust_normalized
description: the shipped normalized AAPF-PID gains perturbed by up to 25 %, four scenarios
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
  n: 50
  seed: 500
  method: lhs
  params:
    controller.alpha: {min: 1.6712, max: 2.61125, scale: log}
    controller.beta: {min: 0.15488, max: 0.242, scale: log}
    controller.gamma: {min: 0.17368, max: 0.271375, scale: log}
    controller.epsilon: {min: 2.0104, max: 3.14125, scale: log}
    controller.delta_ix1: {min: 0.30672, max: 0.47925, scale: log}
    controller.delta_ix2: {min: 0.0021184, max: 0.00331, scale: log}
    controller.delta_iy: {min: 0.10272, max: 0.1605, scale: log}
    controller.delta_iz: {min: 0.003096, max: 0.0048375, scale: log}
    controller.delta_dx1: {min: 0.41264, max: 0.64475, scale: log}
    controller.delta_dx2: {min: 0.24912, max: 0.38925, scale: log}
    controller.delta_dy: {min: 1.5984, max: 2.4975, scale: log}
    controller.delta_dz: {min: 2.324, max: 3.63125, scale: log}
