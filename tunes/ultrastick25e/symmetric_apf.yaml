# Written by tools/make_tunes.py ultrastick25e (edit there, not here): aapf-tune ultrastick25e/symmetric_apf.yaml
name: ultrastick25e_symmetric_apf
aircraft: ultrastick25e
description: 'symmetric_apf on the ultrastick25e: the common training set, objective and budget'
controller: {type: symmetric_apf}
space:
  controller.k: {min: 0.2, max: 4, scale: log}
start: {controller.k: 1.0}
training: ../training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 1}
trials: 40
