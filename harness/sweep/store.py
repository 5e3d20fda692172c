"""The durable CSV store of a sweep: one fsynced line per run, a lock against two writers, torn-line repair."""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.sweep.spec import SweepError
from harness.sweep.worker import _one_line

# --- the CSV ---------------------------------------------------------------------------------


def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)  # repr: shortest text that reads back the same float
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return _one_line(v, 10_000)
    return json.dumps(v, separators=(",", ":"), sort_keys=True, default=str)


def format_line(columns: Sequence[str], row: Mapping[str, Any]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _parse_line(line: str) -> list[str] | None:
    try:
        rows = list(csv.reader(io.StringIO(line)))
    except csv.Error:
        return None
    return rows[0] if len(rows) == 1 else None


@dataclass
class CsvState:
    """What an existing sweep CSV holds: its header, raw lines by run_id, and what was dropped."""

    header: list[str]
    lines: dict[str, str]  # run_id -> the raw line (with its newline), in file order
    status: dict[str, str]
    dropped_torn: bool = False


def read_csv_rows(path: Path, columns: Sequence[str] | None = None, repair: bool = False) -> CsvState:
    """Read a sweep CSV. A last line without its newline (a kill mid-write) is torn: dropped,
    and with ``repair`` cut off the file. Any other malformed line is an error."""
    data = path.read_bytes()
    dropped = False
    if data and not data.endswith(b"\n"):
        cut = data.rfind(b"\n") + 1
        data = data[:cut]
        dropped = True
        if repair:
            with open(path, "r+b") as f:
                f.truncate(cut)
                f.flush()
                os.fsync(f.fileno())
    text = data.decode("utf-8", errors="replace")
    raw_lines = text.splitlines(keepends=True)
    if not raw_lines:
        return CsvState(header=list(columns or []), lines={}, status={}, dropped_torn=dropped)
    header = _parse_line(raw_lines[0])
    if header is None:
        raise SweepError(f"{path}: line 1: not a CSV header")
    if columns is not None and header != list(columns):
        raise SweepError(f"{path}: the CSV has other columns than this sweep (another sweep, or the sweep changed); "
                         "use --force to start again or another --out")
    i_id, i_status = header.index("run_id"), header.index("status")
    lines: dict[str, str] = {}
    status: dict[str, str] = {}
    for n, line in enumerate(raw_lines[1:], start=2):
        fields = _parse_line(line)
        if fields is None or len(fields) != len(header):
            raise SweepError(f"{path}: line {n}: malformed row ({len(fields or [])} fields, header has {len(header)})")
        rid = fields[i_id]
        if rid not in lines:  # the first row of a run id wins; there should be no second
            lines[rid] = line
            status[rid] = fields[i_status]
    return CsvState(header=header, lines=lines, status=status, dropped_torn=dropped)


class _Lock:
    """An exclusive advisory lock on the CSV while a sweep writes it (POSIX; no-op elsewhere)."""

    def __init__(self, path: Path):
        self.path = path
        self.fd: int | None = None

    def __enter__(self):
        try:
            import fcntl
        except ImportError:
            return self
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(self.fd)
            self.fd = None
            raise SweepError(f"{self.path}: another sweep is writing this CSV") from None
        return self

    def __exit__(self, *exc):
        if self.fd is not None:
            os.close(self.fd)  # closing releases the lock
            self.fd = None


class CsvAppender:
    """Append rows, one write + flush + fsync per row, so a kill leaves every finished row."""

    def __init__(self, path: Path, columns: Sequence[str]):
        self.path, self.columns = path, list(columns)
        self.f = open(path, "a", encoding="utf-8", newline="")

    def write_header(self) -> None:
        self._write(format_line(self.columns, {c: c for c in self.columns}))

    def append(self, row: Mapping[str, Any]) -> None:
        self._write(format_line(self.columns, row))

    def _write(self, line: str) -> None:
        self.f.write(line)
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def _write_timeseries(df, path: Path) -> None:
    from harness.outputs.files import timeseries_to_csv

    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        timeseries_to_csv(df, tmp)
        os.replace(tmp, path)  # a whole file under its name, or none
    except BaseException:  # Ctrl-C mid-write included: no half file left under a temporary name
        tmp.unlink(missing_ok=True)
        raise


