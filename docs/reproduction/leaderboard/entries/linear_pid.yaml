# Written by aapf-bench: gusttrack.yaml, entry 'linear_pid' (tuned: 60 trials, best trial 51, training objective 0.891309).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_linear_pid
description: 'linear PID: what it flew in the race gusttrack'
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
controller: {type: linear_pid, kp_x: 2.753442450021792, kp_y: 2.1293561243261787, kp_z: 0.9797352014884119, ki_x: 1.5036519892896147,
  ki_y: 1.3409910560116551, ki_z: 0.34314252953512947, kd_x: 12.579290033451153, kd_y: 1.9314057929532296, kd_z: 0.5938025478490522}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
