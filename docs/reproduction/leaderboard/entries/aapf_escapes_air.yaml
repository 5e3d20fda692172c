# Written by aapf-bench: gusttrack.yaml, entry 'aapf_escapes_air' (tuned: 60 trials, best trial 0, training objective 0.742061).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_aapf_escapes_air
description: 'AAPF-PID + escapes + air data: what it flew in the race gusttrack'
aircraft: zagi
duration_s: 100
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
uav: {along_track_m: -20, cross_track_m: -10, airspeed_mps: 15}
controller: {type: aapf_pid, x_form: printed, airspeed_command: x_channel, x_integral_reset: zone_change, climb_feed_forward: true,
  wind_correction: triangle, pitch_reference: flight_path, heading_offset_limit_deg: 16.276, alpha: 0.998761, beta: 7.08071,
  gamma: 0.894337, epsilon: 0.567545, delta_ix1: 0.0265866, delta_ix2: 0.0760671, delta_iy: 0.0114262, delta_iz: 0.0719957,
  delta_dx1: 5.44713, delta_dx2: 13.3504, delta_dy: 0.75818, delta_dz: 0.664864, wind_filter_s: 0.302429, flight_path_filter_s: 0.49789}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
