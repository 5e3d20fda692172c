# Written by aapf-tune from tunes/zagi/vector_field.yaml: the best trial (19) of study
# 'zagi_vector_field', objective 4.37411 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: zagi_vector_field_best
description: best of aapf-tune zagi_vector_field (trial 19, objective 4.37411)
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
controller: {type: vector_field, chi_inf_deg: 32.81483922048598, k_path_per_m: 0.05791612701256068, ki_y_radpms: 0.006802217056164592,
  turn_lead_s: 1.9398841581514286, kp_x: 0.7408594633079316, ki_x: 0.30693361518771484, kp_z: 0.24885559075045724,
  ki_z: 0.1111098045622999}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
metrics: {window_start_s: 20, settling_band_m: 0.5, steady_window_s: 5}
expect_for:
  ultrastick25e:
    rms_error_x_m: {max: 254}
    rms_error_y_m: {max: 1}
    rms_error_z_m: {max: 0.3}
    max_error_3d_m: {max: 342}
