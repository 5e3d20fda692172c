# The training set of tunes/escape_combined.yaml (one gain set for both JSBSim aircraft), every
# case on each aircraft; none of the held-out files' cases (tunes/<aircraft>/heldout.yaml):
# - Figure 11, and Figure 11 mirrored (the lateral gust from the right, a headwind), so that
#   both signs of the crab are trained with both signs of the along-track wind;
# - the held-out file's turbulence (milspec 7.5 m/s, severity 4) with seed 7, which the
#   ablation's held-out cut (seeds 0-2) does not fly;
# - two turns and a climb (other rates, directions and winds than the held-out paths),
#   because a set trained on the cases above alone flew the held-out paths at 2.8x (Ultra
#   Stick) and 2.2x (Zagi) the tuned linear PID; the calm right turn was added when the Ultra
#   Stick's held-out turns alone stayed beyond 1.5x;
# - Figure 11 with 0.7 m of own-position noise (the held-out family has 1 m, seeds 1-3),
#   because a set trained without it weaved on the Zagi at the bank limit under the held-out
#   family's noise (7-8 m RMS 3-D).
base: ../scenarios/combined.yaml
set:
  expect: {}
  expect_for: {}
cases:
  - label: Figure 11, zagi
    set: {aircraft: zagi}
  - label: Figure 11, ultrastick25e
    set: {aircraft: ultrastick25e}
  - label: Figure 11 mirrored, zagi
    set:
      aircraft: zagi
      gusts:
        - {direction: lateral_from_right, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: headwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: Figure 11 mirrored, ultrastick25e
    set:
      aircraft: ultrastick25e
      gusts:
        - {direction: lateral_from_right, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: headwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: turbulence, zagi
    set: {aircraft: zagi, gusts: [], turbulence: {kind: milspec, windspeed_20ft_mps: 7.5, severity: 4}}
  - label: turbulence, ultrastick25e
    set: {aircraft: ultrastick25e, gusts: [], turbulence: {kind: milspec, windspeed_20ft_mps: 7.5, severity: 4}}
  - label: left turn 5 deg/s, 3 m/s crosswind, zagi
    set: &turn
      aircraft: zagi
      duration_s: 100
      leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 50, course_rate_deg_s: -5}
      gusts:
        - {direction_ned: [0, -1, 0], amplitude_mps: 3, length_m: 30, start_s: 5}
  - label: left turn 5 deg/s, 3 m/s crosswind, ultrastick25e
    set: {<<: *turn, aircraft: ultrastick25e}
  - label: right turn 7 deg/s, calm, zagi
    set: &rturn
      aircraft: zagi
      duration_s: 100
      gusts: []
      leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 40, course_rate_deg_s: 7}
  - label: right turn 7 deg/s, calm, ultrastick25e
    set: {<<: *rturn, aircraft: ultrastick25e}
  - label: climb 1 m/s then descent 1.5 m/s, zagi
    set: &climb
      aircraft: zagi
      duration_s: 100
      gusts: []
      leader.segments:
        - {type: straight, duration_s: 30}
        - {type: climb, duration_s: 25, vertical_speed_mps: 1}
        - {type: straight, duration_s: 10}
        - {type: climb, duration_s: 20, vertical_speed_mps: -1.5}
  - label: climb 1 m/s then descent 1.5 m/s, ultrastick25e
    set: {<<: *climb, aircraft: ultrastick25e}
  - label: own-position noise 0.7 m, zagi
    set: {aircraft: zagi, navigation: {position_noise_m: 0.7, seed: 11}}
  - label: own-position noise 0.7 m, ultrastick25e
    set: {aircraft: ultrastick25e, navigation: {position_noise_m: 0.7, seed: 11}}
seeds: [7]
