# Written by aapf-tune from tunes/ultrastick25e/aapf_pid_printed.yaml: the best trial (20) of study
# 'ultrastick25e_aapf_pid_printed', objective 2.64704 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: ultrastick25e_aapf_pid_printed_best
description: best of aapf-tune ultrastick25e_aapf_pid_printed (trial 20, objective 2.64704)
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
controller: {type: aapf_pid, x_form: printed, alpha: 2.700321511805472, beta: 6.780695970772222, gamma: 1.04507464529499,
  epsilon: 0.04274518271011782, delta_ix1: 0.0018850653781120313, delta_ix2: 0.0007001878561495231, delta_iy: 0.0011933254289064395,
  delta_iz: 0.10427322664819076, delta_dx1: 1.8447453015410815, delta_dx2: 22.53940879433077, delta_dy: 2.250364784212684,
  delta_dz: 0.1335584854190636}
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
