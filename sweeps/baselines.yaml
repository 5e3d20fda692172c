# The AAPF-PID beside the controllers people would pick instead, on the same
# aircraft, gusts, seeds and figures of merit (docs/baselines.md).
#
# 4 scenarios x every registered controller (`controller.type: all`: the AAPF-PID and the
# three baselines today, and any controller added to harness/controllers/ with no edit here).
# The base is scenarios/combined.yaml; each case sets what makes it one of the four scenario
# files (name, duration, the point's segments, the gusts; everything else -- aircraft, seed,
# start, limits, autopilot, metrics -- is the same in all four files). The files' `expect`
# bounds, which are the AAPF-PID's, are dropped.
#
# One gain set per controller for every scenario, as a user would fly it: the AAPF-PID with
# the paper's Figure 11 gains (alpha = beta = gamma = 10, every delta_I = 1, every delta_D = 10:
# the base file's, kept by aapf_pid), every other controller from its own defaults (the switch
# of controller.type drops the base file's AAPF-PID keys: docs/baselines.md, docs/sweeps.md).
# A row's label is its scenario; its controller is the `controller.type` column.
#
#   aapf-sweep sweeps/baselines.yaml --out runs/baselines.csv
#   .venv/bin/python benchmarks/compare_baselines.py runs/baselines.csv     # Markdown table
name: baselines
description: The AAPF-PID against every other registered controller on the lateral, longitudinal, combined and turn scenarios
base: ../scenarios/combined.yaml
set:
  expect: {}   # the scenario files' `expect` bounds are the AAPF-PID's; no pass/fail here
  expect_for: {}
cases:
  # lateral: 5 m/s from the left at 50 s, reversing at 70 s (paper Figure 9)
  - label: lateral
    set:
      name: lateral
      duration_s: 100
      leader.segments: []
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
  # longitudinal: 3 m/s tailwind at 50 s, headwind from 70 s (paper Figure 10)
  - label: longitudinal
    set:
      name: longitudinal
      duration_s: 100
      leader.segments: []
      gusts:
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  # combined: both at once (paper Figure 11)
  - label: combined
    set:
      name: combined
      duration_s: 100
      leader.segments: []
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  # turn: 30 s straight, a 360 deg right turn at 6 deg/s, straight; 4 m/s wind from the west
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
  controller.type: all
