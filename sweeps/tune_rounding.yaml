# Tuning study (docs/tuning.md): how fine the AAPF-PID's sensitivity on the Zagi goes. The
# two shipped gain sets and the printed runner-up of the robustness screen, each with its
# gains rounded to 2, 3, 4 and 6 significant digits and as found (17 digits), on the four
# scenarios: 3 sets x 5 roundings x 4 scenarios = 60 runs. The grid value is a whole
# controller block (the twelve gains, as the label's set and rounding).
#   aapf-sweep sweeps/tune_rounding.yaml --out runs/tune_rounding.csv --workers 2
name: tune_rounding
description: the tuned gain sets rounded to 2-17 digits, four scenarios
base: ../scenarios/lateral.yaml
cases:
  - label: lateral
    set:
      name: lateral
      duration_s: 100
      leader.segments: &straight []
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
  - label: longitudinal
    set:
      name: longitudinal
      duration_s: 100
      leader.segments: *straight
      gusts:
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: combined
    set:
      name: combined
      duration_s: 100
      leader.segments: *straight
      gusts:
        - {direction: lateral_from_left, amplitude_mps: 5, length_m: 30, start_s: 50, reverse_s: 70}
        - {direction: tailwind, amplitude_mps: 3, length_m: 30, start_s: 50, reverse_s: 70}
  - label: turn
    set:
      name: turn
      duration_s: 120
      leader.segments:
        - {type: straight, duration_s: 30}
        - {type: turn, duration_s: 60, course_rate_deg_s: 6}
      gusts:
        - {direction_ned: [0, 1, 0], amplitude_mps: 4, length_m: 30, start_s: 5}
grid:
  controller:
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 2.6, "beta": 3.2, "gamma": 0.36, "epsilon": 0.02, "delta_ix1": 0.0097, "delta_ix2": 0.013, "delta_iy": 0.0088, "delta_iz": 0.62, "delta_dx1": 3.3, "delta_dx2": 61.0, "delta_dy": 2.3, "delta_dz": 5.3}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 2.59, "beta": 3.2, "gamma": 0.362, "epsilon": 0.0195, "delta_ix1": 0.00969, "delta_ix2": 0.0131, "delta_iy": 0.00885, "delta_iz": 0.618, "delta_dx1": 3.29, "delta_dx2": 61.5, "delta_dy": 2.34, "delta_dz": 5.25}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 2.592, "beta": 3.2, "gamma": 0.3617, "epsilon": 0.01954, "delta_ix1": 0.009692, "delta_ix2": 0.01307, "delta_iy": 0.008849, "delta_iz": 0.6179, "delta_dx1": 3.294, "delta_dx2": 61.47, "delta_dy": 2.341, "delta_dz": 5.253}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 2.59211, "beta": 3.19961, "gamma": 0.361737, "epsilon": 0.0195369, "delta_ix1": 0.0096916, "delta_ix2": 0.0130715, "delta_iy": 0.00884885, "delta_iz": 0.617895, "delta_dx1": 3.29427, "delta_dx2": 61.4686, "delta_dy": 2.34078, "delta_dz": 5.2534}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 2.59211059925567, "beta": 3.1996110527288, "gamma": 0.36173669662580765, "epsilon": 0.019536891382227275, "delta_ix1": 0.009691600752108506, "delta_ix2": 0.013071521305131928, "delta_iy": 0.008848851653999637, "delta_iz": 0.6178948992576867, "delta_dx1": 3.294274553523297, "delta_dx2": 61.46856130869405, "delta_dy": 2.3407845107975045, "delta_dz": 5.253399579090103}
    - {"type": "aapf_pid", "x_form": "normalized", "alpha": 2.1, "beta": 0.19, "gamma": 0.22, "epsilon": 2.5, "delta_ix1": 0.38, "delta_ix2": 0.0026, "delta_iy": 0.13, "delta_iz": 0.0039, "delta_dx1": 0.52, "delta_dx2": 0.31, "delta_dy": 2.0, "delta_dz": 2.9}
    - {"type": "aapf_pid", "x_form": "normalized", "alpha": 2.09, "beta": 0.194, "gamma": 0.217, "epsilon": 2.51, "delta_ix1": 0.383, "delta_ix2": 0.00265, "delta_iy": 0.128, "delta_iz": 0.00387, "delta_dx1": 0.516, "delta_dx2": 0.311, "delta_dy": 2.0, "delta_dz": 2.91}
    - {"type": "aapf_pid", "x_form": "normalized", "alpha": 2.089, "beta": 0.1936, "gamma": 0.2171, "epsilon": 2.513, "delta_ix1": 0.3834, "delta_ix2": 0.002648, "delta_iy": 0.1284, "delta_iz": 0.00387, "delta_dx1": 0.5158, "delta_dx2": 0.3114, "delta_dy": 1.998, "delta_dz": 2.905}
    - {"type": "aapf_pid", "x_form": "normalized", "alpha": 2.08934, "beta": 0.193588, "gamma": 0.217085, "epsilon": 2.51331, "delta_ix1": 0.383428, "delta_ix2": 0.00264849, "delta_iy": 0.128425, "delta_iz": 0.00386959, "delta_dx1": 0.515775, "delta_dx2": 0.311441, "delta_dy": 1.99766, "delta_dz": 2.90502}
    - {"type": "aapf_pid", "x_form": "normalized", "alpha": 2.089335466391174, "beta": 0.19358761554489923, "gamma": 0.21708456916658264, "epsilon": 2.5133103531422147, "delta_ix1": 0.3834279980845264, "delta_ix2": 0.0026484894148941125, "delta_iy": 0.1284246429398056, "delta_iz": 0.0038695913347841586, "delta_dx1": 0.5157750287160914, "delta_dx2": 0.31144103052348077, "delta_dy": 1.9976550369391783, "delta_dz": 2.9050155290931112}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 3.2, "beta": 4.4, "gamma": 0.34, "epsilon": 0.023, "delta_ix1": 0.028, "delta_ix2": 0.018, "delta_iy": 0.0041, "delta_iz": 0.9, "delta_dx1": 4.8, "delta_dx2": 36.0, "delta_dy": 1.4, "delta_dz": 4.2}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 3.2, "beta": 4.37, "gamma": 0.344, "epsilon": 0.0229, "delta_ix1": 0.0284, "delta_ix2": 0.0182, "delta_iy": 0.00408, "delta_iz": 0.899, "delta_dx1": 4.79, "delta_dx2": 35.7, "delta_dy": 1.4, "delta_dz": 4.21}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 3.195, "beta": 4.367, "gamma": 0.3441, "epsilon": 0.02292, "delta_ix1": 0.02844, "delta_ix2": 0.01822, "delta_iy": 0.004084, "delta_iz": 0.8994, "delta_dx1": 4.793, "delta_dx2": 35.73, "delta_dy": 1.4, "delta_dz": 4.205}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 3.19516, "beta": 4.36719, "gamma": 0.344093, "epsilon": 0.022919, "delta_ix1": 0.0284405, "delta_ix2": 0.0182233, "delta_iy": 0.00408409, "delta_iz": 0.899368, "delta_dx1": 4.79274, "delta_dx2": 35.726, "delta_dy": 1.39959, "delta_dz": 4.20522}
    - {"type": "aapf_pid", "x_form": "printed", "alpha": 3.195155036393249, "beta": 4.36719200969301, "gamma": 0.3440932402103862, "epsilon": 0.02291895375420898, "delta_ix1": 0.02844054491015374, "delta_ix2": 0.01822326909667824, "delta_iy": 0.004084094490215193, "delta_iz": 0.8993676412257223, "delta_dx1": 4.79274025771672, "delta_dx2": 35.725981680026045, "delta_dy": 1.399589578265177, "delta_dz": 4.205224372857699}
