# A wind shear: the boundary layer's power law (harness/wind/shear.py), 6 m/s from the west
# at 150 m, 1/7 exponent. The point flies north at 200 m (6.25 m/s of crosswind), descends
# at 2 m/s from 30 s to 110 s down to 40 m (4.97 m/s) and flies on level, so the crosswind
# the UAV crabs against falls by a fifth as it follows. The wind blows from the first step.
# Linear PID: the tuned AAPF-PID of the tuned_*.yaml scenarios, flown on this file, does
# not track it (rms x 54 m, y 22 m, max 112 m; the linear PID's rms are centimetres).
name: shear
description: Descent of the point through a boundary-layer wind shear, 6 m/s from the west at 150 m; linear PID
aircraft: zagi
duration_s: 150
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 200
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
  segments:
    - {type: straight, duration_s: 30}
    - {type: climb, duration_s: 80, vertical_speed_mps: -2}
uav:
  along_track_m: -20
  cross_track_m: -10
  airspeed_mps: 15
controller: {type: linear_pid}
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
wind:
  - {type: shear, speed_mps: 6, height_m: 150, from_deg: 270}
metrics:
  window_start_s: 40
  settling_band_m: 0.5
  steady_window_s: 5
# Regression bounds: measured on the JSBSim Zagi (aapf-run, this file as it is) x 1.3.
expect:
  rms_error_x_m: {max: 0.03}  # measured 0.023
  rms_error_y_m: {max: 0.05}  # measured 0.036
  rms_error_z_m: {max: 0.19}  # measured 0.139
  max_error_3d_m: {max: 1.11}  # measured 0.850
