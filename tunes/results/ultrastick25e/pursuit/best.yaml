# Written by aapf-tune from tunes/ultrastick25e/pursuit.yaml: the best trial (32) of study
# 'ultrastick25e_pursuit', objective 4.03122 over 4 training cases; the scenario is
# the first training case (lateral 5 m/s). Run it: aapf-run THIS_FILE
name: ultrastick25e_pursuit_best
description: best of aapf-tune ultrastick25e_pursuit (trial 32, objective 4.03122)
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
controller: {type: pursuit, l1_period_s: 5.672458062100126, l1_damping: 0.781341718676483, kp_x: 0.7604510310235847,
  ki_x: 0.024632018462343443, kp_z: 0.12963119337996834, ki_z: 0.0015695579180790738, turn_lead_s: 2.1307122684085353}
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
