# Written by aapf-bench: gusttrack.yaml, entry 'aapf_tuned' (tuned: 60 trials, best trial 28, training objective 3.67947).
# Its controller block is what the race flew on every aircraft; the scenario is the first test case
# (gust_amplitude/lateral 2 m/s) on zagi. Run it: aapf-run THIS_FILE [--set aircraft=...]
name: gusttrack_aapf_tuned
description: 'AAPF-PID tuned: what it flew in the race gusttrack'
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
controller: {x_form: printed, type: aapf_pid, alpha: 1.74857061046489, beta: 6.1087386866817575, gamma: 0.32382540758030953,
  epsilon: 0.022259328614546603, delta_ix1: 0.006214245814533955, delta_ix2: 0.006693899266794448, delta_iy: 0.008722959203275172,
  delta_iz: 1.0495256234610342, delta_dx1: 4.208511273592885, delta_dx2: 31.770529102350462, delta_dy: 2.091786451119268,
  delta_dz: 0.771085108674986}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 2, length_m: 30, start_s: 50, reverse_s: 70}
metrics: {window_start_s: 40, settling_band_m: 0.5, steady_window_s: 5}
expect: {}
expect_for: {}
