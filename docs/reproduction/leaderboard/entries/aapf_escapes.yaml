# Written by aapf-bench: gusttrack.yaml, entry 'aapf_escapes' (tuned: 60 trials, best trial 55, training objective 2.52966).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_aapf_escapes
description: 'AAPF-PID + escapes: what it flew in the race gusttrack'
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
  heading_offset_limit_deg: 27.14021356836475, alpha: 1.957672996100346, beta: 27.13640387865842, gamma: 1.1412401159653776,
  epsilon: 0.6276823280843752, delta_ix1: 0.010289276238438755, delta_ix2: 0.03411504927139146, delta_iy: 0.009180805117228505,
  delta_iz: 1.1565475126769598, delta_dx1: 4.061580690136009, delta_dx2: 158.3925784053825, delta_dy: 0.5880066088620289,
  delta_dz: 2.6884583262805126}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
