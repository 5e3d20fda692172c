# Written by aapf-tune from tunes/zagi/linear_pid.yaml: the best trial (32) of study
# 'zagi_linear_pid', objective 1.80979 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: zagi_linear_pid_best
description: best of aapf-tune zagi_linear_pid (trial 32, objective 1.80979)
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
controller: {type: linear_pid, kp_x: 3.5776793028852847, kp_y: 2.0351429684280404, kp_z: 5.305386336867534, ki_x: 0.13933581174282242,
  ki_y: 0.8491156488571411, ki_z: 0.80074071825381, kd_x: 2.0542207386153675, kd_y: 2.6626352116439076, kd_z: 0.4897695548128514}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
metrics: {window_start_s: 20, settling_band_m: 0.5, steady_window_s: 5}
