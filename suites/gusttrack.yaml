# The shipped race of aapf-bench (docs/benchmark.md): every controller of the project, each tuned
# with the same budget on the same training flights, then flown on 30 held-out test cases in 8
# families on both JSBSim aircraft, with per-gain perturbations and own-position noise.
#
#   aapf-bench suites/gusttrack.yaml --out runs/bench      (about 40 min on 2 cores; --resume)
#
# The committed result: docs/reproduction/leaderboard/ (make leaderboard).
name: gusttrack
description: the paper's gust tracking, every controller with one budget, 30 held-out cases
aircraft: [zagi, ultrastick25e]

# Starts: each entry's stated or best earlier gains (the registered tunings' starts; the two escape
# entries start from the shipped scenarios/escape_combined.yaml set, itself the end of about 1,340
# earlier trials on a training set holding Figure 11: a head start the page states).
entries:
  - name: aapf_paper
    label: AAPF-PID, paper gains
    information: none
    untuned: paper
    controller: {type: aapf_pid, x_form: printed, alpha: 10, beta: 10, gamma: 10, epsilon: 0.3, delta_ix1: 1,
                 delta_ix2: 1, delta_iy: 1, delta_iz: 1, delta_dx1: 10, delta_dx2: 10, delta_dy: 10, delta_dz: 10}
  - name: aapf_tuned
    label: AAPF-PID tuned
    information: none
    controller: {type: aapf_pid}
    tuning: aapf_pid_printed
  - name: aapf_escapes
    label: AAPF-PID + escapes
    information: none
    start_note: &head_start >-
      the gains of scenarios/escape_combined.yaml, the end of about 1,340 earlier trials on a training set
      holding Figure 11 (a head start over every other entry)
    controller: &escapes {type: aapf_pid, x_form: printed, airspeed_command: x_channel,
                          x_integral_reset: zone_change, climb_feed_forward: true}
    space: &escape_space
      controller.heading_offset_limit_deg: {min: 15, max: 45}
      controller.alpha: {min: 0.9, max: 10, scale: log}
      controller.beta: {min: 0.3, max: 30, scale: log}
      controller.gamma: {min: 0.1, max: 5, scale: log}
      controller.epsilon: {min: 0.3, max: 1.5, scale: log}
      controller.delta_ix1: {min: 0.001, max: 0.1, scale: log}
      controller.delta_ix2: {min: 0.001, max: 0.1, scale: log}
      controller.delta_iy: {min: 0.003, max: 1, scale: log}
      controller.delta_iz: {min: 0.03, max: 3, scale: log}
      controller.delta_dx1: {min: 0.3, max: 30, scale: log}
      controller.delta_dx2: {min: 1, max: 200, scale: log}
      controller.delta_dy: {min: 0.3, max: 20, scale: log}
      controller.delta_dz: {min: 0.3, max: 30, scale: log}
    start: &escape_start
      controller.heading_offset_limit_deg: 16.276
      controller.alpha: 0.998761
      controller.beta: 7.08071
      controller.gamma: 0.894337
      controller.epsilon: 0.567545
      controller.delta_ix1: 0.0265866
      controller.delta_ix2: 0.0760671
      controller.delta_iy: 0.0114262
      controller.delta_iz: 0.0719957
      controller.delta_dx1: 5.44713
      controller.delta_dx2: 13.3504
      controller.delta_dy: 0.75818
      controller.delta_dz: 0.664864
  - name: aapf_escapes_air
    label: AAPF-PID + escapes + air data
    information: wind_triangle+flight_path
    start_note: *head_start
    controller: {<<: *escapes, wind_correction: triangle, pitch_reference: flight_path}
    space:
      <<: *escape_space
      controller.wind_filter_s: {min: 0.1, max: 3, scale: log}
      controller.flight_path_filter_s: {min: 0.03, max: 2, scale: log}
    start:
      <<: *escape_start
      controller.wind_filter_s: 0.302429
      controller.flight_path_filter_s: 0.49789
  - name: linear_pid
    label: linear PID
    information: none
    controller: {type: linear_pid}
    tuning: linear_pid
  - name: linear_pid_air
    label: linear PID + air data
    information: wind_triangle+flight_path
    controller: {type: linear_pid, wind_correction: triangle, pitch_reference: flight_path}
    tuning: linear_pid
    space:
      controller.wind_filter_s: {min: 0.1, max: 3, scale: log}
      controller.flight_path_filter_s: {min: 0.03, max: 2, scale: log}
    start: {controller.wind_filter_s: 0.3, controller.flight_path_filter_s: 0.5}
  - name: symmetric_apf
    label: symmetric APF
    information: none
    controller: {type: symmetric_apf}
    tuning: symmetric_apf
  - name: pursuit
    label: L1 pursuit
    information: none
    controller: {type: pursuit}
    tuning: pursuit
  # Nelson et al. 2007 as published: the field commands a course. Its crab_correction (the UAV's
  # heading less its ground course added) reads the wind's crab, so it is off here, where the
  # information is none; the cross-track integral (ki_y, searched) holds a crosswind instead.
  - name: vector_field
    label: vector field
    information: none
    controller: {type: vector_field, crab_correction: false}
    tuning: vector_field

# One budget for every tuned entry (the suite has no per-entry budget key).
budget:
  trials: 60
  objective:
    metric: rms_error_3d_m
    worst_weight: 0.5
    effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
    failure_value: 100
  sampler: {type: tpe, seed: 0, startup_trials: 8}
  pruner: {type: median, startup_trials: 5, warmup_cases: 4}

# Training: six cases, each flown on both aircraft (12 flights a trial). Figure 11 is here, so
# no test case is Figure 11 and no figure of it is a result.
training:
  base: ../scenarios/combined.yaml
  set: {name: train}
  seeds: [7]
  cases:
    - label: Figure 11
    - label: Figure 11 mirrored
      set:
        gusts:
          - {direction: lateral_from_right, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
          - {direction: headwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
    - label: turbulence 7.5 m/s, severity 4
      set: {gusts: [], turbulence: {kind: milspec, windspeed_20ft_mps: 7.5, severity: 4}}
    - label: left turn 5 deg/s, 3 m/s crosswind
      set:
        leader.segments:
          - {type: straight, duration_s: 30}
          - {type: turn, duration_s: 50, course_rate_deg_s: -5}
        gusts: [{direction_ned: [0, -1, 0], amplitude_mps: 3, length_m: 30, start_s: 5}]
    - label: climb 1 m/s then descent 1.5 m/s
      set:
        gusts: []
        leader.segments:
          - {type: straight, duration_s: 30}
          - {type: climb, duration_s: 25, vertical_speed_mps: 1}
          - {type: straight, duration_s: 10}
          - {type: climb, duration_s: 20, vertical_speed_mps: -1.5}
    - label: start 60 m behind, 30 m left, calm
      set: {gusts: [], uav.along_track_m: -60, uav.cross_track_m: -30}

# The held-out split: 30 cases in 8 families, each on both aircraft, none a training flight
# (aapf-bench refuses a suite where one is).
test:
  base: ../scenarios/combined.yaml
  set: {name: test, gusts: [], metrics.window_start_s: 40}
  bounds:
    capture: {capture_time_s: 60}   # a join-up is judged by its time, not by an RMS from 0 s
  families:
    gust_amplitude:
      cases:
        - label: lateral 2 m/s
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}]}
        - label: lateral 4 m/s
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 4, length_m: 30, start_s: 50, reverse_s: 70}]}
        - label: lateral 7 m/s
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 7, length_m: 30, start_s: 50, reverse_s: 70}]}
    gust_direction:
      cases:
        - label: from the right 5 m/s
          set: {gusts: [{direction: lateral_from_right, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}]}
        - label: headwind 4 m/s
          set: {gusts: [{direction: headwind, amplitude_mps: 4, length_m: 30, start_s: 50, reverse_s: 70}]}
        - label: tailwind 3 m/s
          set: {gusts: [{direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}]}
        - label: from the front left 4 m/s
          set: {gusts: [{direction_ned: [-0.7071, 0.7071, 0], amplitude_mps: 4, length_m: 30, start_s: 50,
                         reverse_s: 70}]}
        - label: lateral 3 m/s + tailwind 2 m/s
          set:
            gusts:
              - {direction: lateral_from_left, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
              - {direction: tailwind, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
    gust_length:
      cases:
        - label: lateral 5 m/s, 10 m
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 5, length_m: 10, start_s: 50, reverse_s: 70}]}
        - label: lateral 5 m/s, 60 m
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 5, length_m: 60, start_s: 50, reverse_s: 70}]}
        - label: lateral 5 m/s, 150 m
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 5, length_m: 150, start_s: 50, reverse_s: 75}]}
    steady_wind:
      cases:
        - label: steady crosswind 4 m/s
          set: {gusts: [{direction: lateral_from_left, amplitude_mps: 4, length_m: 30, start_s: 5}]}
        - label: steady crosswind 3 m/s + headwind gust 3 m/s
          set:
            gusts:
              - {direction: lateral_from_right, amplitude_mps: 3, length_m: 30, start_s: 5}
              - {direction: headwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
        - label: steady headwind 4 m/s + lateral gust 3 m/s
          set:
            gusts:
              - {direction: headwind, amplitude_mps: 4, length_m: 30, start_s: 5}
              - {direction: lateral_from_left, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
    turbulence:
      seeds: [0, 1, 2]
      cases:
        - label: milspec 7.5 m/s, severity 4
          set: {turbulence: {kind: milspec, windspeed_20ft_mps: 7.5, severity: 4}}
    turbulence_light:
      cases:
        - label: milspec 5 m/s, severity 3
          set: {turbulence: {kind: milspec, windspeed_20ft_mps: 5, severity: 3}}
    turns:
      cases:
        - label: right turn 6 deg/s, 4 m/s crosswind
          set:
            duration_s: 120
            leader.segments:
              - {type: straight, duration_s: 30}
              - {type: turn, duration_s: 60, course_rate_deg_s: 6}
            gusts: [{direction_ned: [0, 1, 0], amplitude_mps: 4, length_m: 30, start_s: 5}]
        - label: left turn 8 deg/s, calm
          set:
            duration_s: 120
            leader.segments:
              - {type: straight, duration_s: 30}
              - {type: turn, duration_s: 45, course_rate_deg_s: -8}
        - label: right turn 4 deg/s, lateral gust 3 m/s
          set:
            duration_s: 120
            leader.segments:
              - {type: straight, duration_s: 40}
              - {type: turn, duration_s: 60, course_rate_deg_s: 4}
            gusts: [{direction: lateral_from_left, amplitude_mps: 3, length_m: 30, start_s: 60, reverse_s: 85}]
    climbs:
      cases:
        - label: climb 1.5 m/s then descent 1 m/s
          set:
            duration_s: 120
            leader.segments:
              - {type: straight, duration_s: 30}
              - {type: climb, duration_s: 30, vertical_speed_mps: 1.5}
              - {type: straight, duration_s: 15}
              - {type: climb, duration_s: 30, vertical_speed_mps: -1}
        - label: descent 2 m/s
          set:
            leader.segments:
              - {type: straight, duration_s: 40}
              - {type: climb, duration_s: 25, vertical_speed_mps: -2}
        - label: updraft 1.5 m/s
          set: {gusts: [{direction_ned: [0, 0, -1], amplitude_mps: 1.5, length_m: 30, start_s: 50, reverse_s: 70}]}
    capture:
      cases:
        - label: 150 m behind
          set: &capture {duration_s: 150, metrics.window_start_s: 0, uav.along_track_m: -150, uav.cross_track_m: 0}
        - label: 300 m behind
          set: {<<: *capture, uav.along_track_m: -300}
        - label: 200 m ahead
          set: {<<: *capture, uav.along_track_m: 200}
        - label: 150 m abeam left
          set: {<<: *capture, uav.along_track_m: 0, uav.cross_track_m: -150}
        - label: 250 m abeam right
          set: {<<: *capture, uav.along_track_m: 0, uav.cross_track_m: 250}
        - label: 100 m behind, 100 m right
          set: {<<: *capture, uav.along_track_m: -100, uav.cross_track_m: 100}

bounds: {rms_error_3d_m: 1.0, max_error_3d_m: 3.0}

robustness:
  samples: 20
  spread: 0.1
  seed: 0
  cases: &perturbed
    - gust_length/lateral 5 m/s, 60 m
    - steady_wind/steady crosswind 3 m/s + headwind gust 3 m/s
    - turns/right turn 6 deg/s, 4 m/s crosswind

sensing:
  levels_m: [0.5, 1.0]
  seeds: [1, 2]
  cases: *perturbed

bootstrap: 2000
seed: 0
