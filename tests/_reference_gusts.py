"""``GustField.advance`` as it was before the constant-phase shortcut, kept as an oracle.

Every gust is evaluated on every call. tests/test_perf_gusts.py checks the optimised field
against it bit for bit, and tests/test_perf_loop.py's reference loop flies it.
"""

from __future__ import annotations

from harness.wind.one_minus_cosine import gust_unit_vector_ned, one_minus_cosine, reversal


class ReferenceGusts:
    def __init__(self, gusts, course_at_s):
        self._g = [dict(g=g, phase=0, dist=0.0, unit=None) for g in gusts]
        self._course_at_s = course_at_s
        self.active = bool(self._g)

    def advance(self, time_s, dt_s, airspeed_mps):
        n = e = d = 0.0
        step_m = max(airspeed_mps, 0.0) * dt_s
        for s in self._g:
            g = s["g"]
            if time_s + 1e-12 < g.start_s:
                continue
            if s["phase"] == 0:
                s["phase"], s["dist"] = 1, 0.0
                s["unit"] = gust_unit_vector_ned(g.direction, g.direction_ned, self._course_at_s(g.start_s))
            elif s["phase"] == 1 and g.reverse_s is not None and time_s + 1e-12 >= g.reverse_s:
                s["phase"], s["dist"] = 2, 0.0
            if s["phase"] == 1:
                v = one_minus_cosine(s["dist"], g.amplitude_mps, g.length_m)
            else:
                v = reversal(s["dist"], g.amplitude_mps, g.length_m)
            s["dist"] += step_m
            u = s["unit"]
            n += v * u[0]
            e += v * u[1]
            d += v * u[2]
        return n, e, d
