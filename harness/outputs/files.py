"""Files from a run: the time series (``timeseries.csv`` or ``.parquet``) and ``summary.json``
(I/O lives here, at the edge).

The CSV format is the one ``DataFrame.to_csv(index=False, float_format="%.9g",
lineterminator="\\n")`` writes: a header of the column names, then one line per row, every
value ``"%.9g" % value``, NaN as an empty field. :func:`csv_text` writes the same bytes
without pandas: the values of a block of rows go through one ``%`` operation (CPython's C
formatter, a value costs about 0.1 us instead of about 2 us through pandas' per-value
Python formatter), so a 600 s run's 24,001 rows take about 0.1 s instead of 2 s
(docs/performance.md). The optional C writer (``harness/outputs/_csvrows.c``, built by
setup.py) writes the same bytes in a fifth of that again; ``AAPF_PURE_CSV=1`` forces the pure
one. ``tests/test_perf_outputs.py`` holds the writers to pandas and ``tests/test_csv_rows.py``
the C writer to the pure one, byte for byte.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from harness.sim.loop import RunResult

FORMATS = ("csv", "parquet")
"""Time-series file formats: ``csv`` (the default, text, byte-identical run to run) or
``parquet`` (pyarrow; for loading many runs into pandas)."""

SUFFIX = {"csv": ".csv", "parquet": ".parquet"}

_FLOAT_FORMAT = "%.9g"

_csvrows: ModuleType | None
try:  # the optional C writer (setup.py); without it, or with AAPF_PURE_CSV set, the pure one
    from harness.outputs import _csvrows
except ImportError:
    _csvrows = None
if os.environ.get("AAPF_PURE_CSV"):
    _csvrows = None
_BLOCK_ROWS = 4096  # rows formatted per % operation: bounds the temporary Python floats to a few MB


def csv_header(columns: Sequence[str]) -> str:
    """The header line as pandas writes it (the csv module, minimal quoting)."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(list(columns))
    return buf.getvalue()


def csv_rows_pure(values: np.ndarray) -> bytes:
    """The lines of :func:`csv_text` below its header, as ASCII bytes: rows are formatted
    independently, so the text of a table is the text of its blocks of rows, one after another.
    The reference for the C writer (:func:`csv_rows` uses that one when it is built).

    ``bytes % values`` rather than ``str % values``: the same C formatter, whose digits the
    bytes formatting copies straight into its buffer instead of building a string object per
    value (a tenth fewer instructions), and nothing to encode on the way to the file."""
    rows, width = values.shape
    parts = []
    line = (",".join([_FLOAT_FORMAT] * width) + "\n").encode("ascii")
    if width == 1:
        line_nan = b'""\n'  # the csv module quotes a lone empty field, so a NaN row reads back as a row
    for start in range(0, rows, _BLOCK_ROWS):
        block = values[start:start + _BLOCK_ROWS]
        text = (line * len(block)) % tuple(block.ravel().tolist())
        if width == 1 and b"nan" in text:
            text = text.replace(b"nan\n", line_nan)
        parts.append(text.replace(b"nan", b""))
    return b"".join(parts)


def csv_rows(values: np.ndarray) -> bytes:
    """The lines of :func:`csv_text` below its header (ASCII bytes of a 2-D float64 array):
    by the C writer ``harness.outputs._csvrows`` when it is built and
    ``AAPF_PURE_CSV`` is not set, else by :func:`csv_rows_pure`; the same bytes either way."""
    if _csvrows is None:
        return csv_rows_pure(values)
    return _csvrows.rows(np.ascontiguousarray(values, dtype=np.float64))


def _float_values(columns: Sequence[str], values) -> np.ndarray:
    values = np.asarray(values, dtype=np.float64)
    if values.ndim != 2 or values.shape[1] != len(columns):
        raise ValueError(f"values: expected a 2-D array of {len(columns)} columns, got shape {values.shape}")
    return values


def csv_text(columns: Sequence[str], values: np.ndarray) -> str:
    """The CSV text of a float table (rows x columns), as pandas' ``to_csv`` with ``%.9g``.

    ``"%.9g" % v`` writes NaN as ``nan`` and nothing else as ``nan`` (``inf`` and ``-inf``
    stay as they are, as in pandas; no column name reaches the body), so removing ``nan``
    leaves the empty field pandas writes for a missing value.
    """
    return csv_header(columns) + csv_rows(_float_values(columns, values)).decode("ascii")


def _float_table(timeseries) -> tuple[tuple[str, ...], np.ndarray] | None:
    """(columns, values) of a DataFrame whose columns are all float64, else None."""
    if not all(dt == np.float64 for dt in timeseries.dtypes):
        return None
    return tuple(str(c) for c in timeseries.columns), timeseries.to_numpy(dtype=np.float64)


def timeseries_to_csv(timeseries, path: Path, columns: Sequence[str] | None = None) -> None:
    """The one CSV format of a time series (``aapf-run`` and ``aapf-sweep --keep-timeseries``).

    ``timeseries``: a DataFrame, or a float array with ``columns``. A fixed float format and
    line ending make the file byte-identical run to run."""
    if columns is not None:
        table: tuple[Sequence[str], np.ndarray] | None = (columns, timeseries)
    else:
        table = _float_table(timeseries)
    if table is None:  # not all float: pandas' own writer (the format it defines)
        timeseries.to_csv(path, index=False, float_format=_FLOAT_FORMAT, lineterminator="\n")
        return
    names, values = table
    values = _float_values(names, values)
    with open(path, "wb") as f:  # the text is ASCII below a UTF-8 header: written as bytes, as the stream does
        f.write(csv_header(names).encode("utf-8"))
        f.write(csv_rows(values))


def timeseries_to_parquet(timeseries, path: Path, columns: Sequence[str] | None = None) -> None:
    """The time series as Parquet (pyarrow): float64 columns, no index, zstd, one row group.

    Deterministic for one pyarrow version (the file records it): the same run gives the same bytes.
    ``pandas.read_parquet(path)`` gives back the frame ``aapf-run`` holds, every value exact."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    if columns is not None:
        values = np.asarray(timeseries, dtype=np.float64)
        table = pa.table({str(c): values[:, i] for i, c in enumerate(columns)})
    else:
        table = pa.Table.from_pandas(timeseries, preserve_index=False)
    pq.write_table(table, path, compression="zstd", row_group_size=max(1, table.num_rows),
                   write_statistics=False, store_schema=True)


def write_timeseries_file(timeseries, path: Path, fmt: str = "csv", columns: Sequence[str] | None = None) -> Path:
    """Write a time series in ``fmt`` (one of :data:`FORMATS`) to ``path``."""
    if fmt == "csv":
        timeseries_to_csv(timeseries, path, columns)
    elif fmt == "parquet":
        timeseries_to_parquet(timeseries, path, columns)
    else:
        raise ValueError(f"format: expected one of {', '.join(FORMATS)}, got {fmt!r}")
    return path


def _clean(obj):
    """JSON has no NaN: write null instead, recursively."""
    if isinstance(obj, float):
        return None if not math.isfinite(obj) else obj
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def write_timeseries(result: RunResult, path: Path, fmt: str = "csv") -> Path:
    """The run's time series from its array (no pandas for CSV)."""
    return write_timeseries_file(result.data, path, fmt, columns=result.columns)


def summary_for_file(result: RunResult) -> dict:
    summary = dict(result.summary)
    summary.pop("wall_s", None)  # wall time differs run to run; it is printed, not stored
    return _clean(summary)


def write_summary(result: RunResult, path: Path) -> Path:
    path.write_text(json.dumps(summary_for_file(result), indent=2, sort_keys=False) + "\n")
    return path


def write_run(result: RunResult, out_dir: Path, fmt: str = "csv") -> dict[str, Path]:
    """``timeseries.csv`` (or ``timeseries.parquet`` with ``fmt="parquet"``) and ``summary.json``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    return {
        "timeseries": write_timeseries(result, out_dir / f"timeseries{SUFFIX[fmt]}", fmt),
        "summary": write_summary(result, out_dir / "summary.json"),
    }
