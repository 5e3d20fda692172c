"""The C writer of the CSV rows (``harness.outputs._csvrows``) against the pure one, byte for byte.

The pure path (:func:`harness.outputs.files.csv_rows_pure`, CPython's ``%.9g``) is the
reference; the C one rounds most values in its own integer arithmetic, so it is fed every
kind of double: random bit patterns (NaN payloads, subnormals, every exponent), its own
range's edges (powers of ten and their neighbours, the fixed/exponent switch at 1e-4, the
carry to 1e9), and exact ties at the tenth digit, which round half to even.
"""

import os
import subprocess
import sys

import numpy as np
import pytest
from _point_mass_scenario import BASE
from hypothesis import given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.config import scenario_from_dict
from harness.outputs import files

try:  # imported directly: the tests compare it whether or not AAPF_PURE_CSV is set
    from harness.outputs import _csvrows as _c
except ImportError:
    _c = None
built = pytest.mark.skipif(_c is None, reason="the optional C writer is not built here")


def _both(values) -> tuple[bytes, bytes]:
    values = np.ascontiguousarray(values, dtype=np.float64)
    return _c.rows(values), files.csv_rows_pure(values)


def _same(values):
    fast, pure = _both(values)
    if fast != pure:  # name the first value that differs, not a 100 kB diff
        for a, b in zip(fast.split(b"\n"), pure.split(b"\n")):
            assert a == b
    assert fast == pure


any_float = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True, width=64)
its_range = st.floats(min_value=1e-15, max_value=2e9).flatmap(lambda x: st.sampled_from([x, -x]))


@built
@settings(max_examples=400, deadline=None)
@given(values=st.integers(1, 5).flatmap(
    lambda w: hnp.arrays(np.float64, st.tuples(st.integers(0, 40), st.just(w)),
                         elements=st.one_of(any_float, its_range))))
def test_any_table_is_the_pure_bytes(values):
    _same(values)


@built
@settings(max_examples=200, deadline=None)
@given(st.integers(10**9, 10**10 - 1), st.integers(-24, 12))
def test_ties_and_near_ties_at_the_tenth_digit(digits, exponent):
    x = float(digits) * 10.0**exponent  # ten significant digits: the ninth rounds on the tenth
    near = [np.nextafter(x, 0.0), x, np.nextafter(x, np.inf)]
    _same(np.array(near + [-v for v in near]).reshape(-1, 1))


@built
def test_exact_ties_round_half_to_even():
    ties = [100000000.5, 100000001.5, 1234567885.0, 1234567895.0, 0.5, 2.5, 999999999.5]
    fast, pure = _both(np.array(ties).reshape(-1, 1))
    assert fast == pure == b"100000000\n100000002\n1.23456788e+09\n1.2345679e+09\n0.5\n2.5\n1e+09\n"


@built
def test_random_bit_patterns_and_the_range_edges():
    rng = np.random.default_rng(7)
    _same(rng.integers(0, 2**64, size=40_000, dtype=np.uint64).view(np.float64).reshape(-1, 4))
    powers = np.array([10.0**k for k in range(-20, 20)])
    edges = np.concatenate([powers, np.nextafter(powers, 0.0), np.nextafter(powers, np.inf),
                            powers * (1 - 5e-10), powers * (1 + 5e-10), -powers])
    _same(edges.reshape(-1, 1))
    _same(np.array([[9.99999999e-5, 9.999999995e-5, 1e-4, 999999999.4, 999999999.6,
                     1e-14, 9.99999999e-15, 0.0, -0.0, np.inf, -np.inf, np.nan]]))


@built
def test_nan_rows_and_columns():
    one = np.array([[np.nan], [1.5], [-np.nan], [np.nan]])
    assert _both(one) == (b'""\n1.5\n""\n""\n',) * 2  # a lone empty field is quoted
    assert _both(np.array([[np.nan, 2.0], [3.0, np.nan]])) == (b",2\n3,\n",) * 2
    assert _both(np.zeros((0, 3))) == (b"",) * 2


@built
def test_a_run_and_a_strided_array():
    res = api.run(scenario_from_dict(BASE), backend=FakeBackend())
    _same(res.data)
    strided = res.data[::3, ::2]
    assert files.csv_rows(strided) == files.csv_rows_pure(np.ascontiguousarray(strided))


@built
def test_what_the_c_writer_refuses():
    with pytest.raises(TypeError, match="2-D float64"):
        _c.rows(np.zeros(4))
    with pytest.raises(TypeError, match="2-D float64"):
        _c.rows(np.zeros((2, 2), dtype=np.float32))
    with pytest.raises(ValueError, match="contiguous"):
        _c.rows(np.zeros((4, 4))[:, ::2])  # numpy refuses the buffer; csv_rows makes it contiguous first


def test_the_switch_forces_the_pure_writer():
    code = "from harness.outputs import files; print(files._csvrows is None)"
    env = dict(os.environ)
    for value, pure in (("1", "True"), ("", str(_c is None))):
        env["AAPF_PURE_CSV"] = value
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        assert out.stdout.strip() == pure
