# A leader aircraft and three followers line abreast (25 m apart, abeam the leader;
# the outer one flies the linear PID baseline). The leader is a JSBSim Zagi flown along the route by its own route follower
# (harness/config/formation.py, RouteAutopilot); the followers fly the AAPF-PID with the gains
# tuned for the Zagi (scenarios/tuned_turn.yaml) and know the leader through a 10 Hz datalink
# with 100 ms latency, GNSS-like noise and 2 % dropouts, dead-reckoned between messages.
# The route: 30 s straight north, a 180 deg left turn at 3 deg/s, straight; a 2 m/s lateral
# gust from the left at 20 s that every aircraft meets (a headwind in the turn; a right turn
# into the tailwind takes the inner AAPF-PID followers out of their slots: docs/formation.md).
name: formation_line_abreast
description: Line abreast, leader aircraft and three AAPF-PID followers (one linear PID) over a 10 Hz datalink
aircraft: zagi
duration_s: 100
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  type: aircraft
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 15, final_mps: 15}
  segments:
    - {type: straight, duration_s: 30}
    - {type: turn, duration_s: 60, course_rate_deg_s: -3}
controller: &aapf {type: aapf_pid, x_form: printed, alpha: 2.592, beta: 3.2, gamma: 0.3617, epsilon: 0.01954,
                   delta_ix1: 0.009692, delta_ix2: 0.01307, delta_iy: 0.008849, delta_iz: 0.6179,
                   delta_dx1: 3.294, delta_dx2: 61.47, delta_dy: 2.341, delta_dz: 5.253}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
  - {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 20}
metrics:
  window_start_s: 40
formation:
  separation_m: 5
  datalink: &link {rate_hz: 10, latency_s: 0.1, position_noise_m: 0.5, vertical_noise_m: 0.8,
                   velocity_noise_mps: 0.1, dropout_probability: 0.02, estimator: extrapolate}
followers:
  - name: abreast_left
    controller: *aapf
    start: {along_track_m: -15, cross_track_m: -30}
    slot: {cross_m: -25}
  - name: abreast_right
    controller: *aapf
    start: {along_track_m: -15, cross_track_m: 30}
    slot: {cross_m: 25}
  - name: abreast_right_2
    controller: {type: linear_pid}
    start: {along_track_m: -15, cross_track_m: 55}
    slot: {cross_m: 50}
# Regression bounds, each on the worst follower: measured (aapf-run, this file as it is) + 30 %.
expect:
  rms_error_x_m: {max: 1.23}  # measured 0.944
  rms_error_y_m: {max: 1.94}  # measured 1.490
  rms_error_z_m: {max: 0.34}  # measured 0.264
  max_error_3d_m: {max: 5.12}  # measured 3.942
