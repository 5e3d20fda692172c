# Written by aapf-tune from tunes/zagi/aapf_pid_printed.yaml: the best trial (0) of study
# 'zagi_aapf_pid_printed', objective 3.66156 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: zagi_aapf_pid_printed_best
description: best of aapf-tune zagi_aapf_pid_printed (trial 0, objective 3.66156)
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
controller: {type: aapf_pid, x_form: printed, alpha: 2.592, beta: 3.2, gamma: 0.3617, epsilon: 0.01954, delta_ix1: 0.009692,
  delta_ix2: 0.01307, delta_iy: 0.008849, delta_iz: 0.6179, delta_dx1: 3.294, delta_dx2: 61.47, delta_dy: 2.341,
  delta_dz: 5.253}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
metrics: {window_start_s: 20, settling_band_m: 0.5, steady_window_s: 5}
