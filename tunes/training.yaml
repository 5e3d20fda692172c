# The training set every tune file names (tunes/<aircraft>/*.yaml, `training: ../training.yaml`):
# the same cases, seeds and objective for every controller and aircraft, so the tuned gains
# are compared on equal terms. Short (60 s) so a tune fits a laptop; the held-out evaluation
# (tunes/<aircraft>/heldout.yaml) flies other gusts, paths and turbulence seeds.
# The aircraft is set by the tune file (`aircraft:`), the controller by the trial.
base: ../scenarios/lateral.yaml
set:
  name: train
  duration_s: 60
  expect: {}          # the base file's bounds are the paper's AAPF-PID's
  metrics.window_start_s: 20
cases:
  - label: lateral 5 m/s
    set:
      gusts: [{direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}]
  - label: tailwind 3 m/s
    set:
      gusts: [{direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 25, reverse_s: 40}]
  - label: combined
    set:
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 25, reverse_s: 40}
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 25, reverse_s: 40}
  - label: turbulence
    set:
      gusts: []
      turbulence: {kind: milspec, windspeed_20ft_mps: 5, severity: 3}
seeds: [1]
