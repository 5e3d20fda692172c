# Written by tools/make_tunes.py ultrastick25e (edit there, not here): the held-out evaluation,
#   aapf-tune --evaluate tunes/ultrastick25e/heldout.yaml
name: ultrastick25e_heldout
aircraft: ultrastick25e
description: 'The ultrastick25e: the paper''s gains, the hand-tuned and stated sets and every aapf-tune result,
  on gusts, paths and turbulence seeds no tune was trained on.'
base: ../../scenarios/lateral.yaml
set:
  name: heldout
  duration_s: 100
  leader.segments: []
  metrics.window_start_s: 40
families:
  gusts:
    cases:
    - label: lateral 3 m/s, 60 m
      set:
        gusts:
        - {direction: lateral_from_left, amplitude_mps: 3, length_m: 60, start_s: 50, reverse_s: 70}
    - label: lateral 7 m/s from the right, 15 m
      set:
        gusts:
        - {direction: lateral_from_right, amplitude_mps: 7, length_m: 15, start_s: 50, reverse_s: 70}
    - label: headwind 4 m/s, 60 m
      set:
        gusts:
        - {direction: headwind, amplitude_mps: 4, length_m: 60, start_s: 50, reverse_s: 70}
    - label: right 4 m/s + headwind 2 m/s, 100 m
      set:
        gusts:
        - {direction: lateral_from_right, amplitude_mps: 4, length_m: 100, start_s: 50, reverse_s: 70}
        - {direction: headwind, amplitude_mps: 2, length_m: 100, start_s: 50, reverse_s: 70}
  paths:
    cases:
    - label: right turn 6 deg/s, 4 m/s crosswind
      set:
        duration_s: 120
        leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 60, course_rate_deg_s: 6}
        gusts:
        - direction_ned: [0, 1, 0]
          amplitude_mps: 4
          length_m: 30
          start_s: 5
    - label: left turn 8 deg/s, calm
      set:
        duration_s: 120
        leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 45, course_rate_deg_s: -8}
        gusts: []
    - label: climb 1.5 m/s then descent 1 m/s
      set:
        duration_s: 120
        leader.segments:
        - {type: straight, duration_s: 30}
        - {type: climb, duration_s: 30, vertical_speed_mps: 1.5}
        - {type: straight, duration_s: 15}
        - {type: climb, duration_s: 30, vertical_speed_mps: -1}
        gusts: []
  turbulence:
    seeds: 20
    cases:
    - label: milspec 7.5 m/s, severity 4
      set:
        gusts: []
        turbulence: {kind: milspec, windspeed_20ft_mps: 7.5, severity: 4}
controllers:
- label: AAPF-PID, paper Fig. 11 gains
  controller: {type: aapf_pid, x_form: printed, alpha: 10, beta: 10, gamma: 10, epsilon: 0.3, delta_ix1: 1, delta_ix2: 1,
    delta_iy: 1, delta_iz: 1, delta_dx1: 10, delta_dx2: 10, delta_dy: 10, delta_dz: 10}
- label: linear_pid, stated defaults
  controller: {type: linear_pid}
- label: symmetric_apf, stated defaults
  controller: {type: symmetric_apf}
- label: pursuit, stated defaults
  controller: {type: pursuit}
- label: vector_field, stated defaults
  controller: {type: vector_field}
- {label: AAPF-PID printed, scenario: ../results/ultrastick25e/aapf_pid_printed/best.yaml, tuned: true}
- {label: AAPF-PID normalized, scenario: ../results/ultrastick25e/aapf_pid_normalized/best.yaml, tuned: true}
- {label: linear_pid, scenario: ../results/ultrastick25e/linear_pid/best.yaml, tuned: true}
- {label: symmetric_apf, scenario: ../results/ultrastick25e/symmetric_apf/best.yaml, tuned: true}
- {label: pursuit, scenario: ../results/ultrastick25e/pursuit/best.yaml, tuned: true}
- {label: vector_field, scenario: ../results/ultrastick25e/vector_field/best.yaml, tuned: true}
