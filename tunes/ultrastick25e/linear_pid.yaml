# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/linear_pid.yaml
name: ultrastick25e_linear_pid
aircraft: ultrastick25e
description: 'linear_pid on the ultrastick25e: the common training set, objective and budget'
controller: {type: linear_pid}
space:
  controller.kp_x: {min: 0.1, max: 6, scale: log}
  controller.kp_y: {min: 0.1, max: 6, scale: log}
  controller.kp_z: {min: 0.1, max: 6, scale: log}
  controller.ki_x: {min: 0.01, max: 3, scale: log}
  controller.ki_y: {min: 0.01, max: 3, scale: log}
  controller.ki_z: {min: 0.01, max: 3, scale: log}
  controller.kd_x: {min: 0.1, max: 20, scale: log}
  controller.kd_y: {min: 0.1, max: 20, scale: log}
  controller.kd_z: {min: 0.1, max: 20, scale: log}
start: {controller.kp_x: 2, controller.ki_x: 0.5, controller.kd_x: 4, controller.kp_y: 2, controller.ki_y: 0.5,
  controller.kd_y: 1, controller.kp_z: 2, controller.ki_z: 0.5, controller.kd_z: 1}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
