"""A 20 s point-mass scenario with a lateral gust that starts and reverses, normalized gains
(shared by tests/test_perf_outputs.py and tests/test_perf_stream.py)."""

BASE = {
    "duration_s": 20,
    "leader": {"alt_m": 150, "course_deg": 30, "speed": {"initial_mps": 15, "final_mps": 15}},
    "uav": {"along_track_m": -20, "cross_track_m": -10, "vertical_m": -5, "airspeed_mps": 15},
    "controller": {"alpha": 1, "beta": 1, "gamma": 1, "delta_iy": 0.1, "delta_iz": 0.1, "delta_dy": 1, "delta_dz": 1,
                   "x_form": "normalized"},
    "gusts": [{"direction": "lateral_from_left", "amplitude_mps": 3, "start_s": 5, "reverse_s": 12}],
}
