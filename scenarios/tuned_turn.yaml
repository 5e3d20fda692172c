# Copy of scenarios/turn.yaml (same aircraft, start 20 m behind and 10 m left, gusts, limits,
# metrics) with AAPF-PID gains tuned for the JSBSim Zagi, x_form printed: the best of the
# random search (sweeps/tune_random.yaml, tune_random2.yaml, tune_local_printed.yaml) that
# stays good when its gains are perturbed (sweeps/tune_robust_printed.yaml), rounded to 4
# digits. One gain set for the four tuned_*.yaml scenarios; the study, the method and the
# sensitivity are in docs/tuning.md. expect: the value measured with this file plus max(30 %,
# 0.5 m).
name: tuned_turn
description: Steady 360 deg turn of the point in a 4 m/s crosswind; AAPF-PID gains tuned for the Zagi (docs/tuning.md)
aircraft: zagi
duration_s: 120
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
  segments:
    - {type: straight, duration_s: 30}
    - {type: turn, duration_s: 60, course_rate_deg_s: 6}
uav:
  along_track_m: -20
  cross_track_m: -10
  airspeed_mps: 15
controller:
  type: aapf_pid
  x_form: printed
  alpha: 2.592
  beta: 3.2
  gamma: 0.3617
  epsilon: 0.01954
  delta_ix1: 0.009692
  delta_ix2: 0.01307
  delta_iy: 0.008849
  delta_iz: 0.6179
  delta_dx1: 3.294
  delta_dx2: 61.47
  delta_dy: 2.341
  delta_dz: 5.253
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
  - direction_ned: [0, 1, 0]
    amplitude_mps: 4
    length_m: 30
    start_s: 5
metrics:
  window_start_s: 40
  settling_band_m: 0.5
  steady_window_s: 5
expect:
  rms_error_x_m: {max: 1.43}  # measured 0.926
  rms_error_y_m: {max: 3.32}  # measured 2.549
  rms_error_z_m: {max: 0.84}  # measured 0.331
  max_error_3d_m: {max: 5.52}  # measured 4.243
