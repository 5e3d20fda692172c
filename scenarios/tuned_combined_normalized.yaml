# Copy of scenarios/combined.yaml (same aircraft, start 20 m behind and 10 m left, gusts,
# limits, metrics) with AAPF-PID gains tuned for the JSBSim Zagi, x_form normalized: the best
# of the random search (sweeps/tune_random.yaml, tune_random2.yaml,
# tune_local_normalized.yaml) that stays good when its gains are perturbed
# (sweeps/tune_robust_normalized.yaml), rounded to 4 digits. One gain set for the four
# tuned_*_normalized.yaml scenarios; the study, the method and the sensitivity are in
# docs/tuning.md. expect: the value measured with this file plus max(30 %, 0.5 m).
name: tuned_combined_normalized
description: Lateral and longitudinal gusts together (paper Figure 11); AAPF-PID gains tuned for the Zagi (docs/tuning.md)
aircraft: zagi
duration_s: 100
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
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
  - direction: lateral_from_left
    amplitude_mps: 5
    length_m: 30
    start_s: 50
    reverse_s: 70
  - direction: tailwind
    amplitude_mps: 3
    length_m: 30
    start_s: 50
    reverse_s: 70
metrics:
  window_start_s: 40
  settling_band_m: 0.5
  steady_window_s: 5
expect:
  rms_error_x_m: {max: 2.31}  # measured 1.772
  rms_error_y_m: {max: 3.32}  # measured 2.550
  rms_error_z_m: {max: 1.72}  # measured 1.215
  max_error_3d_m: {max: 8.15}  # measured 6.265
