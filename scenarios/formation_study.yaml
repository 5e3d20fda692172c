# The datalink study's formation (sweeps/formation_datalink.yaml varies its link):
# four followers of the virtual point, one per controller (the AAPF-PID with the gains tuned
# for the Zagi, and the three baselines with their defaults), each in the same horizontal slot
# 20 m behind the point and 25 m above the one before, so that every controller meets the same
# horizontal problem and the same noise: the link's seed is fixed, so all four receive the
# same messages. The route: 20 s north, a 90 deg left turn at 3 deg/s, straight; a 2 m/s
# lateral gust from the left at 15 s. The figures are over 20-80 s.
name: formation_study
description: One follower per controller behind the virtual point, the same slot at four heights
aircraft: zagi
duration_s: 80
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 15, final_mps: 15}
  segments:
    - {type: straight, duration_s: 20}
    - {type: turn, duration_s: 30, course_rate_deg_s: -3}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
  - {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 15}
metrics:
  window_start_s: 20
formation:
  separation_m: 5
  datalink: {seed: 16, estimator: extrapolate}
followers:
  - name: aapf_pid
    controller: {type: aapf_pid, x_form: printed, alpha: 2.592, beta: 3.2, gamma: 0.3617, epsilon: 0.01954,
                 delta_ix1: 0.009692, delta_ix2: 0.01307, delta_iy: 0.008849, delta_iz: 0.6179,
                 delta_dx1: 3.294, delta_dx2: 61.47, delta_dy: 2.341, delta_dz: 5.253}
    start: {along_track_m: -25, cross_track_m: -3}
    slot: {along_m: -20}
  - name: linear_pid
    controller: {type: linear_pid}
    start: {along_track_m: -25, cross_track_m: -3, vertical_m: 25}
    slot: {along_m: -20, vertical_m: 25}
  - name: symmetric_apf
    controller: {type: symmetric_apf}
    start: {along_track_m: -25, cross_track_m: -3, vertical_m: 50}
    slot: {along_m: -20, vertical_m: 50}
  - name: pursuit
    controller: {type: pursuit}
    start: {along_track_m: -25, cross_track_m: -3, vertical_m: 75}
    slot: {along_m: -20, vertical_m: 75}
# Regression bounds, each on the worst follower: measured (aapf-run, this file as it is) + 30 %.
expect:
  rms_error_x_m: {max: 2.26}  # measured 1.737
  rms_error_y_m: {max: 2.08}  # measured 1.600
  rms_error_z_m: {max: 0.58}  # measured 0.447
  max_error_3d_m: {max: 4.28}  # measured 3.291
