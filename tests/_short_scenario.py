"""The short scenario the CLI tests fly: 20 s, a 3 m/s lateral gust at 10 s, the paper's
Figure 11 lateral gains (shared by tests/test_cli.py and tests/test_newuser.py)."""

SHORT = """\
name: short
duration_s: 20
leader: {alt_m: 150, speed: {initial_mps: 15, final_mps: 15}}
uav: {along_track_m: -10, cross_track_m: -5, airspeed_mps: 15}
controller: {alpha: 10, beta: 10, gamma: 1, delta_iy: 1, delta_iz: 1, delta_dy: 10, delta_dz: 10}
gusts:
  - {direction: lateral_from_left, amplitude_mps: 3, length_m: 30, start_s: 10}
metrics: {window_start_s: 5}
"""
