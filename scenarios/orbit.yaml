# A loiter: the point flies north for 10 s, then two full turns right on a 150 m circle
# (an orbit by arc length: the radius holds through the speed ramp and at any speed; the
# centre is 150 m to the right of where the orbit begins), then straight on, in a steady
# 4 m/s wind from the west, so the UAV's bank and airspeed vary around the ground circle.
# The gains are those of the four tuned_*.yaml scenarios (docs/tuning.md); the start, the
# limits and the metrics those of scenarios/turn.yaml, the window inside the orbit.
name: orbit
description: Loiter of the point on a 150 m circle, two turns right, in a 4 m/s west wind; tuned AAPF-PID
aircraft: zagi
duration_s: 150
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
  segments:
    - {type: straight, duration_s: 10}
    - {type: orbit, radius_m: 150, direction: right, turns: 2}
uav:
  along_track_m: -20
  cross_track_m: -10
  airspeed_mps: 15
controller:
  type: aapf_pid
  x_form: printed
  alpha: 2.592
  beta: 3.2
  gamma: 0.3617
  epsilon: 0.01954
  delta_ix1: 0.009692
  delta_ix2: 0.01307
  delta_iy: 0.008849
  delta_iz: 0.6179
  delta_dx1: 3.294
  delta_dx2: 61.47
  delta_dy: 2.341
  delta_dz: 5.253
wind:
  - {type: steady, speed_mps: 4, from_deg: 270}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
metrics:
  window_start_s: 40
  window_end_s: 130
  settling_band_m: 0.5
  steady_window_s: 5
# Regression bounds: measured on the JSBSim Zagi (aapf-run, this file as it is) x 1.3.
# The linear PID (--set controller.type=linear_pid) tracks it closer: rms x 0.55, y 0.56 m.
expect:
  rms_error_x_m: {max: 0.99}  # measured 0.759
  rms_error_y_m: {max: 3.28}  # measured 2.516
  rms_error_z_m: {max: 0.67}  # measured 0.509
  max_error_3d_m: {max: 6.31}  # measured 4.851
