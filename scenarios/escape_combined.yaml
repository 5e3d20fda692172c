# The ablation's goal: one named escape set with its gains, flying the paper's Figure 11 case
# (scenarios/combined.yaml: the lateral 5 m/s and longitudinal 3 m/s gusts at once, both from
# 50 s, both reversing at 70 s) on both JSBSim airframes as shipped (--set aircraft=... only).
# The escapes (docs/equations.md section 10): the airspeed setpoint from the along-track
# channel alone; the x integral restarted when the UAV crosses the point; eq. 16 read as the
# ground track, bounded at 16.3 deg, and the heading and airspeed through the wind triangle
# with a wind estimated from ground velocity, true airspeed and heading (0.30 s filter); eq. 17
# read as a flight path angle, the pitch the estimated angle of attack added (0.50 s filter);
# the point's climb rate added to V_z. The gains: trial 24 of aapf-tune
# tunes/escape_combined.yaml (fourteen training cases, seven on each aircraft, none of the
# held-out ones), rounded to six digits. Measured with aapf-run on this file: Figure 11 RMS
# 3-D / maximum 0.502 / 2.47 m on the Zagi, 0.358 / 1.96 m on the Ultra Stick (unrounded, the
# Zagi's were 0.577 / 2.68 m: docs/reproduction/ablation.md flies every gain scaled by
# 0.99-1.01 to show the spread). How it compares on the held-out families, with the tuned
# linear PID plain and given the same air data, and what it owes to each escape:
# docs/reproduction/ablation.md ("The goal").
name: escape_combined
description: Figure 11's gusts, the AAPF-PID with the combined escapes and one gain set for both aircraft
aircraft: zagi
duration_s: 100
sim_rate_hz: 120
controller_rate_hz: 40
seed: 0
leader:
  alt_m: 150
  course_deg: 0
  speed: {initial_mps: 10, final_mps: 15, ramp_s: 2}
uav:
  along_track_m: -20
  cross_track_m: -10
  airspeed_mps: 15
controller:
  type: aapf_pid
  x_form: printed
  airspeed_command: x_channel
  x_integral_reset: zone_change
  pitch_reference: flight_path
  climb_feed_forward: true
  heading_offset_limit_deg: 16.276
  wind_correction: triangle
  wind_filter_s: 0.302429
  flight_path_filter_s: 0.49789
  alpha: 0.998761
  beta: 7.08071
  gamma: 0.894337
  epsilon: 0.567545
  delta_ix1: 0.0265866
  delta_ix2: 0.0760671
  delta_iy: 0.0114262
  delta_iz: 0.0719957
  delta_dx1: 5.44713
  delta_dx2: 13.3504
  delta_dy: 0.75818
  delta_dz: 0.664864
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
  - direction: lateral_from_left
    amplitude_mps: 5
    length_m: 30
    start_s: 50
    reverse_s: 70
  - direction: tailwind
    amplitude_mps: 3
    length_m: 30
    start_s: 50
    reverse_s: 70
metrics:
  window_start_s: 40
  settling_band_m: 0.5
  steady_window_s: 5
# Regression bounds (the CI check, tests/test_scenarios.py): measured with aapf-run on this file
# as it is, on each aircraft, plus 30 %. The goal's own bounds (RMS 3-D under 1 m, maximum
# under 3 m) are judged in docs/reproduction/ablation.md, from the runs.
expect:
  rms_error_x_m: {max: 0.4}
  rms_error_y_m: {max: 0.5}
  rms_error_z_m: {max: 0.14}
  rms_error_3d_m: {max: 0.65}
  max_error_3d_m: {max: 3.21}
expect_for:
  ultrastick25e:
    rms_error_x_m: {max: 0.23}
    rms_error_y_m: {max: 0.39}
    rms_error_z_m: {max: 0.12}
    rms_error_3d_m: {max: 0.47}
    max_error_3d_m: {max: 2.55}
