# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/aapf_pid_printed.yaml
name: ultrastick25e_aapf_pid_printed
aircraft: ultrastick25e
description: 'aapf_pid_printed on the ultrastick25e: the common training set, objective and budget'
controller: {type: aapf_pid, x_form: printed}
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
start: {controller.alpha: 2.592, controller.beta: 3.2, controller.gamma: 0.3617, controller.epsilon: 0.01954, controller.delta_ix1: 0.009692,
  controller.delta_ix2: 0.01307, controller.delta_iy: 0.008849, controller.delta_iz: 0.6179, controller.delta_dx1: 3.294,
  controller.delta_dx2: 61.47, controller.delta_dy: 2.341, controller.delta_dz: 5.253}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
