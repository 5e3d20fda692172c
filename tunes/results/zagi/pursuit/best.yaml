# Written by aapf-tune from tunes/zagi/pursuit.yaml: the best trial (26) of study
# 'zagi_pursuit', objective 3.40423 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: zagi_pursuit_best
description: best of aapf-tune zagi_pursuit (trial 26, objective 3.40423)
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
controller: {type: pursuit, l1_period_s: 10.79026253726789, l1_damping: 0.9395454629830711, kp_x: 1.7089159556371878,
  ki_x: 0.01489839284674644, kp_z: 0.11276843064464998, ki_z: 0.0068141161109233125, turn_lead_s: 2.4029322298797307}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
- {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
metrics: {window_start_s: 20, settling_band_m: 0.5, steady_window_s: 5}
