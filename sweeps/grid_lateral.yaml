# A larger gain grid on the lateral gust (scenarios/lateral.yaml): gamma x delta_iy x delta_dy,
# 4 x 4 x 4 = 64 runs. The vertical channel follows the lateral one (delta_iz = delta_iy,
# delta_dz = delta_dy are not varied: they stay at the values set below).
# Run: aapf-sweep sweeps/grid_lateral.yaml --workers 2   (about 64 runs of 100 s flight)
name: grid_lateral
description: gamma x delta_iy x delta_dy on the lateral gust, the other gains as Table 2 PID 3c
base: ../scenarios/lateral.yaml   # relative to this file's folder
set:
  controller.alpha: 10
  controller.beta: 10
  controller.epsilon: 0.3
  controller.delta_iz: 1
  controller.delta_dz: 10
  controller.delta_ix1: 0
  controller.delta_ix2: 0
  controller.delta_dx1: 0
  controller.delta_dx2: 0
grid:
  controller.gamma: [0.1, 1, 3, 10]
  controller.delta_iy: [0, 0.1, 1, 10]
  controller.delta_dy: [0, 0.1, 1, 10]
