"""Hypothesis strategies for the tracked point's path segments (shared by tests/test_leader.py
and tests/test_path_grid.py): straights, turns by rate and by radius, climbs and orbits."""

from hypothesis import strategies as st

segments = st.lists(st.one_of(
    st.builds(lambda d: {"type": "straight", "duration_s": d}, st.floats(0.1, 40)),
    st.builds(lambda d, r: {"type": "turn", "duration_s": d, "course_rate_deg_s": r},
              st.floats(0.1, 40), st.floats(0.5, 30) | st.floats(-30, -0.5)),
    st.builds(lambda d, v: {"type": "climb", "duration_s": d, "vertical_speed_mps": v},
              st.floats(0.1, 40), st.floats(-10, 10)),
    st.builds(lambda d, r: {"type": "turn", "duration_s": d, "radius_m": r},
              st.floats(0.1, 40), st.floats(60, 3000) | st.floats(-3000, -60)),
    st.builds(lambda n, r: {"type": "orbit", "radius_m": r, "turns": n}, st.floats(0.05, 1), st.floats(60, 300)),
), max_size=4)
