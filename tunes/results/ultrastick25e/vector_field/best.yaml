# Written by aapf-tune from tunes/ultrastick25e/vector_field.yaml: the best trial (9) of study
# 'ultrastick25e_vector_field', objective 2.22945 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: ultrastick25e_vector_field_best
description: best of aapf-tune ultrastick25e_vector_field (trial 9, objective 2.22945)
aircraft: ultrastick25e
duration_s: 60
sim_rate_hz: 120
controller_rate_hz: 40
seed: 1
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
uav: {along_track_m: -20, cross_track_m: -10, airspeed_mps: 15}
controller: {type: vector_field, chi_inf_deg: 56.35191625625741, k_path_per_m: 0.26618490840842257, ki_y_radpms: 0.0066262137531051405,
  turn_lead_s: 0.4969872408421409, kp_x: 2.512289016746862, ki_x: 0.021933157990739097, kp_z: 0.3773632526041672,
  ki_z: 0.013636114817331863}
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
