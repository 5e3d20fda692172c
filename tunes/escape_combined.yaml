# aapf-tune tunes/escape_combined.yaml --workers 2: the gains of scenarios/escape_combined.yaml
# (issue 21's goal), one set for both JSBSim aircraft at once: every training case is flown on
# each aircraft (escape_combined_training.yaml), so one trial scores the set on both; the
# objective and sampler are every tune's. The escapes stay fixed; the heading bound is searched.
# Started from the previous shipped set (the Zagi's hand-tuned printed gains, delta_iy 0.1,
# heading bound 60 deg); its trial 117 of 220 is the shipped set (scenarios/escape_combined.yaml).
name: escape_combined
description: 'the combined escapes'' gains, one set for both aircraft, on the common training cases'
controller: {type: aapf_pid, x_form: printed, airspeed_command: x_channel, x_integral_reset: zone_change}
space:
  controller.heading_offset_limit_deg: {min: 20, max: 90}
  controller.alpha: {min: 1.05, max: 10, scale: log}
  controller.beta: {min: 0.3, max: 30, scale: log}
  controller.gamma: {min: 0.1, max: 5, scale: log}
  controller.epsilon: {min: 0.003, max: 1, scale: log}
  controller.delta_ix1: {min: 0.001, max: 0.1, scale: log}
  controller.delta_ix2: {min: 0.001, max: 0.1, scale: log}
  controller.delta_iy: {min: 0.01, max: 1, scale: log}
  controller.delta_iz: {min: 0.06, max: 3, scale: log}
  controller.delta_dx1: {min: 0.3, max: 30, scale: log}
  controller.delta_dx2: {min: 1, max: 200, scale: log}
  controller.delta_dy: {min: 0.5, max: 20, scale: log}
  controller.delta_dz: {min: 0.5, max: 30, scale: log}
start: {controller.heading_offset_limit_deg: 60, controller.alpha: 2.592, controller.beta: 3.2,
  controller.gamma: 0.3617, controller.epsilon: 0.01954, controller.delta_ix1: 0.009692,
  controller.delta_ix2: 0.01307, controller.delta_iy: 0.1, controller.delta_iz: 0.6179,
  controller.delta_dx1: 3.294, controller.delta_dx2: 61.47, controller.delta_dy: 2.341,
  controller.delta_dz: 5.253}
training: escape_combined_training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 2}
trials: 220
