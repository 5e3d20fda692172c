# Issue 21's goal: one named escape set with its gains, flying the paper's Figure 11 case
# (scenarios/combined.yaml: the lateral 5 m/s and longitudinal 3 m/s gusts at once, both from
# 50 s, both reversing at 70 s) on both JSBSim airframes as shipped (--set aircraft=... only).
# The escapes (docs/equations.md section 10): the airspeed setpoint from the along-track
# channel alone, the x integral restarted when the UAV crosses the point, the heading offset
# bounded (here at 28.9 deg, searched). The gains: trial 117 of 220 of aapf-tune
# tunes/escape_combined.yaml (Figure 11 and one turbulence seed, each on both aircraft),
# started from the previous set (the Zagi's hand-tuned printed gains with delta_iy 0.1 and a
# 60 deg bound: Figure 11 RMS 3-D / maximum 2.56 / 6.00 m on the Zagi, 2.76 / 3.98 m on the
# Ultra Stick). This set: 1.96 / 3.44 m and 1.75 / 2.99 m, and with every gain scaled by
# 0.99-1.01 it stays within 1.93-2.04 / 3.30-3.63 m and 1.72-1.80 / 2.86-3.01 m. Held out, its
# mean RMS 3-D is lower than the previous set's in every family on both aircraft but the Ultra
# Stick's own-position noise (2.18x the tuned linear PID against 1.94x) and turbulence (3.65x
# against 3.62x). Trials that flew Figure 11 as well or better (trial 134: 2.01 / 2.96 m and
# 1.79 / 2.71 m) tripled the held-out gust error. docs/reproduction/ablation.md says how close
# this set comes to the goal, and what limits it.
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
  heading_offset_limit_deg: 28.89487
  alpha: 1.60328
  beta: 0.42601
  gamma: 0.67826
  epsilon: 0.00878
  delta_ix1: 0.03212
  delta_ix2: 0.03933
  delta_iy: 0.15366
  delta_iz: 1.29589
  delta_dx1: 7.85067
  delta_dx2: 54.92969
  delta_dy: 1.6543
  delta_dz: 3.62282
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
  rms_error_x_m: {max: 0.62}
  rms_error_y_m: {max: 2.47}
  rms_error_z_m: {max: 0.21}
  rms_error_3d_m: {max: 2.55}
  max_error_3d_m: {max: 4.47}
expect_for:
  ultrastick25e:
    rms_error_x_m: {max: 0.5}
    rms_error_y_m: {max: 2.18}
    rms_error_z_m: {max: 0.44}
    rms_error_3d_m: {max: 2.28}
    max_error_3d_m: {max: 3.88}
