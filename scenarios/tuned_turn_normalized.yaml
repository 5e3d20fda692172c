# Copy of scenarios/turn.yaml (same aircraft, start 20 m behind and 10 m left, gusts, limits,
# metrics) with AAPF-PID gains tuned for the JSBSim Zagi, x_form normalized: the best of the
# random search (sweeps/tune_random.yaml, tune_random2.yaml, tune_local_normalized.yaml) that
# stays good when its gains are perturbed (sweeps/tune_robust_normalized.yaml), rounded to 4
# digits. One gain set for the four tuned_*_normalized.yaml scenarios; the study, the method
# and the sensitivity are in docs/tuning.md. expect: the value measured with this file plus
# max(30 %, 0.5 m).
name: tuned_turn_normalized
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
  x_form: normalized
  alpha: 2.089
  beta: 0.1936
  gamma: 0.2171
  epsilon: 2.513
  delta_ix1: 0.3834
  delta_ix2: 0.002648
  delta_iy: 0.1284
  delta_iz: 0.00387
  delta_dx1: 0.5158
  delta_dx2: 0.3114
  delta_dy: 1.998
  delta_dz: 2.905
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
  rms_error_x_m: {max: 2.31}  # measured 1.774
  rms_error_y_m: {max: 2.98}  # measured 2.292
  rms_error_z_m: {max: 2.06}  # measured 1.555
  max_error_3d_m: {max: 12.27}  # measured 9.435
