# Tuning study (docs/tuning.md), stage 2: a narrowed Latin-hypercube search over the twelve
# AAPF-PID gains, log scales, on the four shipped scenarios (lateral, longitudinal, combined,
# turn) and both x_form readings. The base is scenarios/lateral.yaml; each case sets what makes
# it one of the four scenario files (name, duration, the point's segments, the gusts), as
# sweeps/baselines.yaml does; the start (20 m behind, 10 m left), seed, limits and metrics are
# the same in all four files.
#
# Ranges narrowed after stage 1 (sweeps/tune_random.yaml): the good sets there all had
# gamma < 0.5, delta_dy < 4.5, delta_iy < 0.35; the other gains stayed broad.
# Runs = 4 cases x 2 x_forms x 400 samples = 3200; the same 400 gain sets under every case and
# x_form, so a gain set is scored by its worst figure over the four scenarios.
#
#   aapf-sweep sweeps/tune_random2.yaml --out runs/tune_random2.csv --workers 2
#
# Log scales need min > 0: the lower ends (0.001 for the integral gains) are "off" in practice.
name: tune_random2
description: AAPF-PID gain search (LHS, log scales) on lateral, longitudinal, combined, turn; both x_forms
base: ../scenarios/lateral.yaml
set:
  controller.type: aapf_pid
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
grid:
  controller.x_form: [printed, normalized]
random:
  n: 400
  seed: 2023
  method: lhs
  params:
    controller.alpha: {min: 0.1, max: 10, scale: log}
    controller.beta: {min: 0.1, max: 10, scale: log}
    controller.gamma: {min: 0.03, max: 1, scale: log}
    controller.epsilon: {min: 0.03, max: 3, scale: log}
    controller.delta_ix1: {min: 0.001, max: 3, scale: log}
    controller.delta_ix2: {min: 0.001, max: 3, scale: log}
    controller.delta_iy: {min: 0.001, max: 0.5, scale: log}
    controller.delta_iz: {min: 0.001, max: 3, scale: log}
    controller.delta_dx1: {min: 0.1, max: 100, scale: log}
    controller.delta_dx2: {min: 0.1, max: 100, scale: log}
    controller.delta_dy: {min: 0.1, max: 5, scale: log}
    controller.delta_dz: {min: 0.1, max: 10, scale: log}
