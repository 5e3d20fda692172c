# Written by aapf-bench: gusttrack.yaml, entry 'linear_pid_air' (tuned: 60 trials, best trial 53, training objective 0.525864).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_linear_pid_air
description: 'linear PID + air data: what it flew in the race gusttrack'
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
controller: {type: linear_pid, wind_correction: triangle, pitch_reference: flight_path, kp_x: 0.7500562120380971,
  kp_y: 1.2139728208488032, kp_z: 0.523545414819683, ki_x: 0.09182544544176865, ki_y: 0.9144682363769884, ki_z: 0.22548348150732958,
  kd_x: 0.686964453864385, kd_y: 2.0455649196209147, kd_z: 1.2986551960734625, wind_filter_s: 0.10245099431275909,
  flight_path_filter_s: 0.10092664939655528}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
