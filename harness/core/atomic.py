"""Files written whole: to a temporary sibling (``.<stem>.tmp-<pid><suffix>``, the suffix kept
so matplotlib and pyarrow still see the format), then renamed over the name, so a reader, a
Ctrl-C or a full disk never leaves a truncated file under the real name. Here, below every
package that writes (the run outputs, :mod:`harness.outputs.owned`; the aircraft declarations,
:mod:`harness.core.aircraft`), so that all of them share the one path."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path


def tmp_name(path: Path) -> Path:
    return path.with_name(f".{path.stem}.tmp-{os.getpid()}{path.suffix}")


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yield a temporary sibling of ``path`` to write; renamed over ``path`` when the block
    ends, removed on any exception (Ctrl-C and a full disk included)."""
    path = Path(path)
    tmp = tmp_name(path)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


def write_bytes(path: Path, data: bytes) -> Path:
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
    return path


def write_text(path: Path, text: str) -> Path:
    return write_bytes(path, text.encode("utf-8"))
