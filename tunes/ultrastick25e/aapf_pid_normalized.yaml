# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/aapf_pid_normalized.yaml
name: ultrastick25e_aapf_pid_normalized
aircraft: ultrastick25e
description: 'aapf_pid_normalized on the ultrastick25e: the common training set, objective and budget'
controller: {type: aapf_pid, x_form: normalized}
space:
  controller.alpha: {min: 0.1, max: 30, scale: log}
  controller.beta: {min: 0.03, max: 30, scale: log}
  controller.gamma: {min: 0.01, max: 10, scale: log}
  controller.epsilon: {min: 0.003, max: 10, scale: log}
  controller.delta_ix1: {min: 0.0003, max: 3, scale: log}
  controller.delta_ix2: {min: 0.0003, max: 3, scale: log}
  controller.delta_iy: {min: 0.0003, max: 3, scale: log}
  controller.delta_iz: {min: 0.0003, max: 3, scale: log}
  controller.delta_dx1: {min: 0.03, max: 100, scale: log}
  controller.delta_dx2: {min: 0.03, max: 100, scale: log}
  controller.delta_dy: {min: 0.03, max: 100, scale: log}
  controller.delta_dz: {min: 0.03, max: 100, scale: log}
start: {controller.alpha: 2.089, controller.beta: 0.1936, controller.gamma: 0.2171, controller.epsilon: 2.513, controller.delta_ix1: 0.3834,
  controller.delta_ix2: 0.002648, controller.delta_iy: 0.1284, controller.delta_iz: 0.00387, controller.delta_dx1: 0.5158,
  controller.delta_dx2: 0.3114, controller.delta_dy: 1.998, controller.delta_dz: 2.905}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
