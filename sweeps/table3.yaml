# Paper, Table 3 and Figure 10: the nine gain sets under the longitudinal gust
# (scenarios/longitudinal.yaml). Gains as decoded in docs/equations.md. The
# lateral channel: gamma = 10 as Table 3 prints it, with the lateral I and D of Table 2's
# PID 3c as the text says (delta_iy = delta_iz = 1, delta_dy = delta_dz = 10).
# Every row sets all twelve gains, so the table does not depend on the gains of the base file.
name: table3
description: Table 3 (longitudinal gusts), rows P 1a ... PID 3c
base: ../scenarios/longitudinal.yaml   # relative to this file's folder
cases:
  - label: P 1a
    set: {controller.alpha: 0.1, controller.beta: 0.1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: P 1b
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: P 1c
    set: {controller.alpha: 10, controller.beta: 10, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 0, controller.delta_ix2: 0, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PI 2a
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 0.1, controller.delta_ix2: 0.1, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PI 2b
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 1, controller.delta_ix2: 1, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PI 2c
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 10, controller.delta_ix2: 10, controller.delta_dx1: 0, controller.delta_dx2: 0,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PID 3a
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 1, controller.delta_ix2: 1, controller.delta_dx1: 0.1, controller.delta_dx2: 0.1,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PID 3b
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 1, controller.delta_ix2: 1, controller.delta_dx1: 1, controller.delta_dx2: 1,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
  - label: PID 3c
    set: {controller.alpha: 1, controller.beta: 1, controller.gamma: 10, controller.epsilon: 0.3,
          controller.delta_ix1: 1, controller.delta_ix2: 1, controller.delta_dx1: 10, controller.delta_dx2: 10,
          controller.delta_iy: 1, controller.delta_iz: 1, controller.delta_dy: 10, controller.delta_dz: 10}
