# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/pursuit.yaml
name: ultrastick25e_pursuit
aircraft: ultrastick25e
description: 'pursuit on the ultrastick25e: the common training set, objective and budget'
controller: {type: pursuit}
space:
  controller.l1_period_s: {min: 3, max: 25, scale: log}
  controller.l1_damping: {min: 0.5, max: 1.2, scale: linear}
  controller.kp_x: {min: 0.05, max: 3, scale: log}
  controller.ki_x: {min: 0.005, max: 1, scale: log}
  controller.kp_z: {min: 0.005, max: 0.5, scale: log}
  controller.ki_z: {min: 0.0005, max: 0.2, scale: log}
  controller.turn_lead_s: {min: 0.05, max: 4, scale: log}
start: {controller.l1_period_s: 8, controller.l1_damping: 0.75, controller.kp_x: 0.5, controller.ki_x: 0.1, controller.kp_z: 0.06,
  controller.ki_z: 0.01, controller.turn_lead_s: 1}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
