# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/vector_field.yaml
name: ultrastick25e_vector_field
aircraft: ultrastick25e
description: 'vector_field on the ultrastick25e: the common training set, objective and budget'
controller: {type: vector_field}
space:
  controller.chi_inf_deg: {min: 20, max: 85, scale: linear}
  controller.k_path_per_m: {min: 0.01, max: 0.5, scale: log}
  controller.ki_y_radpms: {min: 0.0, max: 0.02, scale: linear}
  controller.turn_lead_s: {min: 0.05, max: 4, scale: log}
  controller.kp_x: {min: 0.05, max: 3, scale: log}
  controller.ki_x: {min: 0.005, max: 1, scale: log}
  controller.kp_z: {min: 0.005, max: 0.5, scale: log}
  controller.ki_z: {min: 0.0005, max: 0.2, scale: log}
start: {controller.chi_inf_deg: 60, controller.k_path_per_m: 0.08, controller.ki_y_radpms: 0.0, controller.turn_lead_s: 1.0,
  controller.kp_x: 0.5, controller.ki_x: 0.1, controller.kp_z: 0.06, controller.ki_z: 0.01}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
