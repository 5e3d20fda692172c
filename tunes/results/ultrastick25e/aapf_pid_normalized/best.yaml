# Written by aapf-tune from tunes/ultrastick25e/aapf_pid_normalized.yaml: the best trial (37) of study
# 'ultrastick25e_aapf_pid_normalized', objective 3.12857 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: ultrastick25e_aapf_pid_normalized_best
description: best of aapf-tune ultrastick25e_aapf_pid_normalized (trial 37, objective 3.12857)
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
controller: {type: aapf_pid, x_form: normalized, alpha: 0.6229290181937746, beta: 0.3904728758128611, gamma: 0.24374161689501894,
  epsilon: 0.5873686028027683, delta_ix1: 0.2699538276464405, delta_ix2: 0.0010413501789587332, delta_iy: 1.3422535866031875,
  delta_iz: 0.6624393494029087, delta_dx1: 0.11050297389004717, delta_dx2: 0.18610712352952472, delta_dy: 2.537940900414781,
  delta_dz: 1.046280790930538}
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
