"""Cost of one NonlinearPID.update in microseconds (timeit, best of several repeats).

    .venv/bin/python benchmarks/bench_controller.py [--number N] [--repeat R]

Cases: P-only and full-PID gains, each with the error rate given and with ``None``
(finite difference), on a straight and on a turning point. Inputs cycle over a small set
of errors on both sides of the point so both zones and the gate are exercised.
"""

from __future__ import annotations

import argparse
import itertools
import platform
import sys
import timeit

from aapf_pid import Gains, NonlinearPID

P_ONLY = Gains(alpha=10.0, beta=10.0, gamma=1.0, epsilon=0.3)
FULL = Gains(alpha=10.0, beta=10.0, gamma=10.0, epsilon=0.3,
             delta_ix1=1.0, delta_ix2=1.0, delta_iy=1.0, delta_iz=1.0,
             delta_dx1=10.0, delta_dx2=10.0, delta_dy=10.0, delta_dz=10.0)  # fmt: skip
ERRORS = [(1.2, -0.4, 0.3), (-0.8, 0.6, -0.2), (0.3, 2.0, 0.1), (-2.5, -1.1, 0.05)]
RATES = [(0.1, -0.2, 0.05), (-0.3, 0.1, 0.0), (0.2, 0.4, -0.1), (-0.1, -0.3, 0.02)]


def bench(gains: Gains, with_rate: bool, course_rate: float, number: int, repeat: int) -> float:
    ctrl = NonlinearPID(gains, x_form="printed")
    update = ctrl.update
    cases = itertools.cycle(list(zip(ERRORS, RATES if with_rate else [None] * len(ERRORS), strict=False)))
    nxt = cases.__next__

    def one() -> None:
        e, rate = nxt()
        update(e, rate, leader_speed_mps=15.0, leader_course_rate_radps=course_rate, dt_s=0.02)

    def loop_only() -> None:  # the cost of the harness around update, subtracted below
        e, rate = nxt()

    best = min(timeit.repeat(one, number=number, repeat=repeat))
    base = min(timeit.repeat(loop_only, number=number, repeat=repeat))
    return (best - base) / number * 1e6


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--number", type=int, default=100_000, help="calls per repeat")
    parser.add_argument("--repeat", type=int, default=7, help="repeats (the best is kept)")
    args = parser.parse_args(argv)
    print(f"# {platform.python_implementation()} {platform.python_version()} on {platform.machine()}, "
          f"best of {args.repeat} x {args.number} calls")  # fmt: skip
    print(f"{'gains':<8} {'error_rate':<12} {'psi_L_dot':<10} {'us/update':>9}")
    for (name, gains), with_rate, course_rate in itertools.product(
        [("P-only", P_ONLY), ("full PID", FULL)], [True, False], [0.0, 0.1]
    ):
        cost = bench(gains, with_rate, course_rate, args.number, args.repeat)
        rate_label = "given" if with_rate else "None (diff)"
        print(f"{name:<8} {rate_label:<12} {course_rate:<10} {cost:>9.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
