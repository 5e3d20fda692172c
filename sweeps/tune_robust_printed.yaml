# Tuning study (docs/tuning.md): sensitivity of the shipped x_form printed gain set
# (scenarios/tuned_*.yaml). Every gain drawn at once, log-uniform within a factor 1.25
# either way of the shipped value (Latin hypercube), on the four scenarios.
# Runs = 4 scenarios x 50 samples = 200.
#   aapf-sweep sweeps/tune_robust_printed.yaml --out runs/tune_robust_printed.csv --workers 2
name: tune_robust_printed
description: the shipped printed AAPF-PID gains perturbed by up to 25 %, four scenarios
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
  n: 50
  seed: 501
  method: lhs
  params:
    controller.alpha: {min: 2.0736, max: 3.24, scale: log}
    controller.beta: {min: 2.56, max: 4, scale: log}
    controller.gamma: {min: 0.28936, max: 0.452125, scale: log}
    controller.epsilon: {min: 0.015632, max: 0.024425, scale: log}
    controller.delta_ix1: {min: 0.0077536, max: 0.012115, scale: log}
    controller.delta_ix2: {min: 0.010456, max: 0.0163375, scale: log}
    controller.delta_iy: {min: 0.0070792, max: 0.0110612, scale: log}
    controller.delta_iz: {min: 0.49432, max: 0.772375, scale: log}
    controller.delta_dx1: {min: 2.6352, max: 4.1175, scale: log}
    controller.delta_dx2: {min: 49.176, max: 76.8375, scale: log}
    controller.delta_dy: {min: 1.8728, max: 2.92625, scale: log}
    controller.delta_dz: {min: 4.2024, max: 6.56625, scale: log}
