# Paper, Table 2 and Figure 9: the nine gain sets under the lateral gust (scenarios/lateral.yaml).
# Gains as decoded in docs/equations.md ("Gains used in the paper"); P 1a's gamma is
# 0.01 as Table 2 prints it (the text says 0.1). Longitudinal channel P only: every delta_x = 0.
# Every row sets all twelve gains, so the table does not depend on the gains of the base file.
name: table2
description: Table 2 (lateral gusts), rows P 1a ... PID 3c
base: ../scenarios/lateral.yaml   # relative to this file's folder
cases:
  - label: P 1a
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 0.01, controller.epsilon: 0.3,
          controller.delta_iy: 0, controller.delta_iz: 0, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: P 1b
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 0, controller.delta_iz: 0, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: P 1c
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_iy: 0, controller.delta_iz: 0, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PI 2a
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 0.1, controller.delta_iz: 0.1, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PI 2b
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PI 2c
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 10, controller.delta_iz: 10, controller.delta_dy: 0, controller.delta_dz: 0,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PID 3a
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 0.1, controller.delta_dz: 0.1,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PID 3b
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 1, controller.delta_dz: 1,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
  - label: PID 3c
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 1, controller.epsilon: 0.3,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0}
