# Written by aapf-bench: gusttrack.yaml, entry 'pursuit' (tuned: 60 trials, best trial 50, training objective 2.7482).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_pursuit
description: 'L1 pursuit: what it flew in the race gusttrack'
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
controller: {type: pursuit, l1_period_s: 7.750908486960364, l1_damping: 1.0427323238754467, kp_x: 2.1815296180229993,
  ki_x: 0.006832503852603224, kp_z: 0.046257775400953514, ki_z: 0.005438040286299108, turn_lead_s: 1.2305043832164728}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
