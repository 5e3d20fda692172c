# Issue 8: the AAPF-PID beside the controllers people would pick instead, on the same
# aircraft, gusts, seeds and figures of merit (docs/baselines.md).
#
# 4 scenarios x 4 controllers = 16 cases. The base is scenarios/lateral.yaml; each case sets
# what makes it one of the four scenario files (name, duration, the point's segments, the
# gusts; everything else -- aircraft, seed, start, limits, autopilot, metrics -- is the same
# in all four files) and the controller. The files' `expect` bounds, which are the AAPF-PID's,
# are dropped. The lateral, longitudinal and combined gusts are those of
# scenarios/{lateral,longitudinal,combined}.yaml, the turn those of scenarios/turn.yaml.
#
# One gain set per controller for every scenario, as a user would fly it: the AAPF-PID with
# the paper's Figure 11 gains (alpha = beta = gamma = 10, every delta_I = 1, every delta_D = 10,
# the gains of scenarios/combined.yaml and turn.yaml); the baselines with their tuned
# defaults (baselines/*.py, docs/baselines.md).
#
#   aapf-sweep sweeps/baselines.yaml --out runs/baselines.csv
#   .venv/bin/python benchmarks/compare_baselines.py runs/baselines.csv     # Markdown table
name: baselines
description: AAPF-PID vs linear PID, symmetric APF and L1 pursuit on the lateral, longitudinal, combined and turn scenarios
base: ../scenarios/lateral.yaml
set:
  expect: {}   # the scenario files' `expect` bounds are the AAPF-PID's; no pass/fail here
  expect_for: {}
cases:
  # --- lateral: 5 m/s from the left at 50 s, reversing at 70 s (paper Figure 9)
  - label: lateral / aapf_pid
    set:
      name: lateral
      duration_s: 100
      leader.segments: &straight []
      gusts: &lateral_gusts
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
      controller: &aapf_pid {type: aapf_pid, x_form: printed, alpha: 10, beta: 10, gamma: 10, epsilon: 0.3,
                             delta_ix1: 1, delta_ix2: 1, delta_iy: 1, delta_iz: 1,
                             delta_dx1: 10, delta_dx2: 10, delta_dy: 10, delta_dz: 10}
  - label: lateral / linear_pid
    set: {name: lateral, duration_s: 100, leader.segments: *straight, gusts: *lateral_gusts,
          controller: &linear_pid {type: linear_pid}}
  - label: lateral / symmetric_apf
    set: {name: lateral, duration_s: 100, leader.segments: *straight, gusts: *lateral_gusts,
          controller: &symmetric_apf {type: symmetric_apf}}
  - label: lateral / pursuit
    set: {name: lateral, duration_s: 100, leader.segments: *straight, gusts: *lateral_gusts,
          controller: &pursuit {type: pursuit}}
  # --- longitudinal: 3 m/s tailwind at 50 s, headwind from 70 s (paper Figure 10)
  - label: longitudinal / aapf_pid
    set:
      name: longitudinal
      duration_s: 100
      leader.segments: *straight
      gusts: &longitudinal_gusts
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
      controller: *aapf_pid
  - label: longitudinal / linear_pid
    set: {name: longitudinal, duration_s: 100, leader.segments: *straight, gusts: *longitudinal_gusts,
          controller: *linear_pid}
  - label: longitudinal / symmetric_apf
    set: {name: longitudinal, duration_s: 100, leader.segments: *straight, gusts: *longitudinal_gusts,
          controller: *symmetric_apf}
  - label: longitudinal / pursuit
    set: {name: longitudinal, duration_s: 100, leader.segments: *straight, gusts: *longitudinal_gusts,
          controller: *pursuit}
  # --- combined: both at once (paper Figure 11)
  - label: combined / aapf_pid
    set:
      name: combined
      duration_s: 100
      leader.segments: *straight
      gusts: &combined_gusts
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
      controller: *aapf_pid
  - label: combined / linear_pid
    set: {name: combined, duration_s: 100, leader.segments: *straight, gusts: *combined_gusts,
          controller: *linear_pid}
  - label: combined / symmetric_apf
    set: {name: combined, duration_s: 100, leader.segments: *straight, gusts: *combined_gusts,
          controller: *symmetric_apf}
  - label: combined / pursuit
    set: {name: combined, duration_s: 100, leader.segments: *straight, gusts: *combined_gusts,
          controller: *pursuit}
  # --- turn: 30 s straight, a 360 deg right turn at 6 deg/s, straight; 4 m/s wind from the west
  - label: turn / aapf_pid
    set:
      name: turn
      duration_s: 120
      leader.segments: &turn_segments
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 60, course_rate_deg_s: 6}
      gusts: &turn_gusts
        - {direction_ned: [0, 1, 0], amplitude_mps: 4, length_m: 30, start_s: 5}
      controller: *aapf_pid
  - label: turn / linear_pid
    set: {name: turn, duration_s: 120, leader.segments: *turn_segments, gusts: *turn_gusts,
          controller: *linear_pid}
  - label: turn / symmetric_apf
    set: {name: turn, duration_s: 120, leader.segments: *turn_segments, gusts: *turn_gusts,
          controller: *symmetric_apf}
  - label: turn / pursuit
    set: {name: turn, duration_s: 120, leader.segments: *turn_segments, gusts: *turn_gusts,
          controller: *pursuit}
