# Written by aapf-tune from tunes/zagi/aapf_pid_normalized.yaml: the best trial (32) of study
# 'zagi_aapf_pid_normalized', objective 5.37239 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: zagi_aapf_pid_normalized_best
description: best of aapf-tune zagi_aapf_pid_normalized (trial 32, objective 5.37239)
aircraft: zagi
duration_s: 60
sim_rate_hz: 120
controller_rate_hz: 40
seed: 1
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
uav: {along_track_m: -20, cross_track_m: -10, airspeed_mps: 15}
controller: {type: aapf_pid, x_form: normalized, alpha: 0.1908075793580764, beta: 0.07141934674518816, gamma: 0.0978582732725142,
  epsilon: 1.9804739784589434, delta_ix1: 0.26286911979828376, delta_ix2: 0.007529390647547556, delta_iy: 0.2823030484996562,
  delta_iz: 0.00048538342208344663, delta_dx1: 0.15536712579652745, delta_dx2: 0.08683547074779688, delta_dy: 3.547320065511137,
  delta_dz: 3.476366696908316}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
metrics: {window_start_s: 20, settling_band_m: 0.5, steady_window_s: 5}
