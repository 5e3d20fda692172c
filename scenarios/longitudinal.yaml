# Paper, Section 5.2 and Figure 10: a tailwind 1-cosine gust of 3 m/s from 50 s, turning
# into a headwind at 70 s; the point flies north at 15 m/s.
# Gains: Table 3 row PID 3c (alpha = beta = 1, delta_Ix = 1, delta_Dx = 10) with the
# lateral settings of Table 3 (gamma = 10; lateral I and D as in Figure 9(3c)).
name: longitudinal
description: Tailwind gust at 50 s turning into a headwind at 70 s (paper Figure 10, PID 3c)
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
  # The start: 20 m behind and 10 m left of a point that ramps 10 -> 15 m/s in 2 s, a catch-up
  # the harness chose because the paper does not state its start. Its figures' errors begin
  # near zero, as a start on the point at speed gives (--set uav.along_track_m=0 --set
  # uav.cross_track_m=0 --set leader.speed.initial_mps=15 --set leader.speed.ramp_s=0). The
  # catch-up winds up the gated integrals before the gusts; docs/reproduction/plant.md flies
  # every claim from both starts.
  along_track_m: -20
  cross_track_m: -10
  airspeed_mps: 15
controller:
  type: aapf_pid
  x_form: printed
  alpha: 1
  beta: 1
  gamma: 10
  epsilon: 0.3
  delta_ix1: 1
  delta_ix2: 1
  delta_iy: 1
  delta_iz: 1
  delta_dx1: 10
  delta_dx2: 10
  delta_dy: 10
  delta_dz: 10
limits: {roll_deg: 30, pitch_deg: 15, airspeed_min_mps: 10, airspeed_max_mps: 20}
gusts:
  - direction: tailwind
    amplitude_mps: 3
    length_m: 30
    start_s: 50
    reverse_s: 70
metrics:
  window_start_s: 40
  settling_band_m: 0.5
  steady_window_s: 5
# Regression bounds: measured on the JSBSim Zagi (aapf-run, this file as it is) plus 30 %.
# The paper's gains limit-cycle on this aircraft (docs/reproduction, docs/tuning.md), hence
# bounds of tens of metres; they guard against a change that makes it worse, or a divergence.
expect:
  rms_error_x_m: {max: 30}
  rms_error_y_m: {max: 56}
  rms_error_z_m: {max: 6}
  max_error_3d_m: {max: 107}
# The Ultra Stick 25e flying this scenario (--set aircraft=ultrastick25e): its own measured
# bounds, 1.3x the worse of the two x_form readings (docs/reproduction/aircraft.md). E_x runs
# away there: the ahead trap of eq. 16-18 (docs/reproduction/plant.md).
expect_for:
  ultrastick25e:
    rms_error_x_m: {max: 362}
    rms_error_y_m: {max: 14}
    rms_error_z_m: {max: 1.2}
    max_error_3d_m: {max: 442}
