# aapf-tune tunes/escape_combined.yaml --workers 2: the gains of scenarios/escape_combined.yaml
# (the ablation's goal; the escapes of docs/equations.md section 10), one set for both JSBSim
# aircraft: every training case is flown on each aircraft (escape_combined_training.yaml). The
# objective and sampler are every tune's. The airspeed command, the x integral reset, the
# flight-path pitch and the climb feed-forward are fixed; the wind correction (the triangle or
# the crab alone), both filters, the heading bound and the gains are searched.
# How the start was reached, each run of this file as it then was (every number from the
# study's trials, `aapf-tune ... --out DIR`): 240 trials with the wind correction alone on
# Figure 11, its mirror and turbulence, from the previous shipped set (the first three escapes);
# 300 trials with a turn and a climb added (its trial 116); 300 with the flight-path pitch, the
# bound searched up to 90 deg, none better than the start, which let the trap back in on the
# Zagi at its 83 deg bound ('trapped' in a held-out turn, a turbulence seed and all three
# own-position noise seeds), so the bound is searched up to 45 deg since; 129 with the noise
# cases added (trial 121); 250 with the climb feed-forward (trial 245: on the held-out families
# within 1.5x of the tuned linear PID but for the Ultra Stick's paths, whose turns want a
# smaller epsilon than the Zagi's), this file's start; then this file's 120 trials, with a calm
# right turn added and epsilon searched in 0.4-1.5: its trial 24 is the shipped set.
name: escape_combined
description: 'the combined escapes, one set for both aircraft, on their own training cases'
controller: {type: aapf_pid, x_form: printed, airspeed_command: x_channel, x_integral_reset: zone_change,
  pitch_reference: flight_path, climb_feed_forward: true}
space:
  controller.wind_correction: {choices: [triangle, crab]}
  controller.wind_filter_s: {min: 0.1, max: 3, scale: log}
  controller.flight_path_filter_s: {min: 0.03, max: 2, scale: log}
  controller.heading_offset_limit_deg: {min: 15, max: 45}
  controller.alpha: {min: 0.9, max: 10, scale: log}
  controller.beta: {min: 0.3, max: 30, scale: log}
  controller.gamma: {min: 0.1, max: 5, scale: log}
  controller.epsilon: {min: 0.4, max: 1.5, scale: log}
  controller.delta_ix1: {min: 0.001, max: 0.1, scale: log}
  controller.delta_ix2: {min: 0.001, max: 0.1, scale: log}
  controller.delta_iy: {min: 0.003, max: 1, scale: log}
  controller.delta_iz: {min: 0.06, max: 3, scale: log}
  controller.delta_dx1: {min: 0.3, max: 30, scale: log}
  controller.delta_dx2: {min: 1, max: 200, scale: log}
  controller.delta_dy: {min: 0.5, max: 20, scale: log}
  controller.delta_dz: {min: 0.5, max: 30, scale: log}
start: {controller.wind_correction: triangle, controller.wind_filter_s: 0.12265,
  controller.flight_path_filter_s: 0.44949, controller.heading_offset_limit_deg: 15.0255,
  controller.alpha: 0.98752, controller.beta: 4.62314, controller.gamma: 0.35405,
  controller.epsilon: 0.92691, controller.delta_ix1: 0.01297, controller.delta_ix2: 0.06581,
  controller.delta_iy: 0.00724, controller.delta_iz: 0.08602, controller.delta_dx1: 5.1872,
  controller.delta_dx2: 7.40564, controller.delta_dy: 0.70063, controller.delta_dz: 3.07694}
training: escape_combined_training.yaml
objective:
  metric: rms_error_3d_m
  worst_weight: 0.5
  effort: {rms_heading_setpoint_rate_dps: 0.002, rms_pitch_setpoint_rate_dps: 0.002}
  failure_value: 100
sampler: {type: tpe, seed: 0, startup_trials: 8}
pruner: {type: median, startup_trials: 5, warmup_cases: 2}
trials: 120
