"""The optional compiled parts of the harness; everything else is in pyproject.toml.

Each extension is optional: when it does not build (no compiler, no Python headers) the
install goes on without it and the harness runs its pure-Python path, which is also the
reference the tests compare the compiled one with. The floats must come out bit for bit as
the pure path's: no FMA contraction, no -march, no fast-math, and libm's sin and cos called
one by one (GCC would otherwise fuse a sin and a cos of one angle into one sincos call).
"""

from setuptools import Extension, setup

_STRICT_FLOATS = ["-O2", "-ffp-contract=off", "-fno-fast-math", "-fno-builtin-sin", "-fno-builtin-cos"]

EXTENSIONS = [
    # --- the loop's fused update (harness/sim/loop_kernel.py; docs/performance.md) ---
    Extension(
        "harness.sim._loopkernel",
        sources=["harness/sim/_loopkernel.c"],
        depends=["harness/sim/_loopkernel_law.h"],
        extra_compile_args=_STRICT_FLOATS,
        optional=True,
    ),
    # --- end of the loop's fused update ---
    # --- harness.outputs._csvrows: the CSV rows' "%.9g" (harness/outputs/files.py) ---------
    Extension("harness.outputs._csvrows", ["harness/outputs/_csvrows.c"], optional=True),
    # --- end of harness.outputs._csvrows ----------------------------------------------------
]

setup(ext_modules=EXTENSIONS)
