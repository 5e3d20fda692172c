# The datalink study. The formation of scenarios/formation_study.yaml (one follower
# per controller, the same slot at four heights, the same messages for all four) flown over
# links of message rate x latency (the grid) for six kinds of link (the cases): no noise,
# GNSS-like noise (1 m horizontal, 1.5 m vertical, 0.1 m/s, 1-sigma per axis), three times
# that, the same 1 m noise held instead of dead-reckoned, and the 1 m noise with the course
# rate differenced from the received courses instead of sent, and the 1 m noise with 20 % of
# the messages lost in bursts of 1 s on average. 6 x 4 x 3 = 72 runs of 80 s,
# each with four followers; plus the exact link as the reference, added by the driver.
#
#   .venv/bin/python -m harness.report.formation sweeps/formation_datalink.yaml \
#       --csv runs/formation_datalink.csv --out docs/reproduction   # the CSV, the plots, formation.md
name: formation_datalink
description: Datalink rate, latency and noise against the AAPF-PID and the baselines in formation
base: ../scenarios/formation_study.yaml
set:
  expect: {}   # the base file's bounds are for the exact link; no pass/fail here
cases:
  - label: no noise
    set: {formation.datalink.estimator: extrapolate}
  - label: noise 1 m
    set: {formation.datalink.position_noise_m: 1.0, formation.datalink.vertical_noise_m: 1.5,
          formation.datalink.velocity_noise_mps: 0.1}
  - label: noise 3 m
    set: {formation.datalink.position_noise_m: 3.0, formation.datalink.vertical_noise_m: 4.5,
          formation.datalink.velocity_noise_mps: 0.3}
  - label: noise 1 m, hold
    set: {formation.datalink.position_noise_m: 1.0, formation.datalink.vertical_noise_m: 1.5,
          formation.datalink.velocity_noise_mps: 0.1, formation.datalink.estimator: hold}
  - label: noise 1 m, differenced rate
    set: {formation.datalink.position_noise_m: 1.0, formation.datalink.vertical_noise_m: 1.5,
          formation.datalink.velocity_noise_mps: 0.1, formation.datalink.course_rate: differenced}
  - label: noise 1 m, dropouts
    set: {formation.datalink.position_noise_m: 1.0, formation.datalink.vertical_noise_m: 1.5,
          formation.datalink.velocity_noise_mps: 0.1, formation.datalink.dropout_probability: 0.2,
          formation.datalink.burst_s: 1.0}
grid:
  formation.datalink.rate_hz: [2, 5, 10, 20]
  formation.datalink.latency_s: [0.0, 0.2, 0.5]
