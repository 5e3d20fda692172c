"""A figure's pixels written as a PNG file by zlib, without Pillow's encoder.

Pillow picks a PNG filter for every row by trying four of them on it (``None``, ``Up``,
``Sub``, ``Paeth``) before zlib compresses the result: for a figure of the run that choice
was two thirds of the PNG's cost, and the PNG a third of the whole figure's (docs/performance.md).
The figures are mostly flat colour, and unfiltered rows compress as well (the files come out
a few per cent smaller at zlib level 3), so :func:`png_bytes` writes every row unfiltered
and compresses the image in one zlib call. The pixels are matplotlib's own RGBA buffer, the
same a ``savefig`` to PNG hands Pillow; the text and resolution chunks are the ones
matplotlib writes (its ``Software`` entry, the dots per inch as pixels per metre), so a
reader sees the same image, size and metadata (tests/test_outputs_png.py decodes both).
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_ZLIB_LEVEL = 3  # deflate's fast path (levels 1-3 cost the same); level 3 gives the smallest files of the three


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_bytes(rgba: np.ndarray, dpi: float, text: dict[str, str] | None = None) -> bytes:
    """The PNG file of an 8-bit RGBA image (``rgba``: height x width x 4, uint8).

    ``dpi``: dots per inch, stored as pixels per metre (``pHYs``), rounded as Pillow does;
    ``text``: ``tEXt`` entries (Latin-1), in order."""
    rgba = np.asarray(rgba)
    if rgba.ndim != 3 or rgba.shape[2] != 4 or rgba.dtype != np.uint8:
        raise ValueError(f"rgba: expected a height x width x 4 uint8 array, got {rgba.dtype} {rgba.shape}")
    height, width = rgba.shape[:2]
    if height < 1 or width < 1:
        raise ValueError(f"rgba: expected at least one pixel, got shape {rgba.shape}")
    if not dpi > 0:
        raise ValueError(f"dpi: expected a positive number, got {dpi!r}")
    rows = np.empty((height, 1 + 4 * width), dtype=np.uint8)
    rows[:, 0] = 0  # filter type None on every row
    rows[:, 1:] = rgba.reshape(height, 4 * width)
    per_metre = int(dpi / 0.0254 + 0.5)
    parts = [_SIGNATURE, _chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))]
    for key, value in (text or {}).items():
        parts.append(_chunk(b"tEXt", key.encode("latin-1") + b"\0" + value.encode("latin-1")))
    parts.append(_chunk(b"pHYs", struct.pack(">IIB", per_metre, per_metre, 1)))
    parts.append(_chunk(b"IDAT", zlib.compress(rows.data, _ZLIB_LEVEL)))  # the array's own buffer: no copy
    parts.append(_chunk(b"IEND", b""))
    return b"".join(parts)


class _Pixels:
    """The file ``savefig(format="rgba")`` writes to: it keeps the renderer's buffer that
    matplotlib hands to ``write``, a view, where a ``BytesIO`` would copy its megabytes."""

    view: memoryview | None = None

    def write(self, data) -> int:
        self.view = memoryview(data)
        return self.view.nbytes

    def seek(self, offset: int, whence: int = 0) -> int:  # matplotlib takes an object with it for a file
        raise OSError("not seekable")


def save_figure_png(fig, path: Path, dpi: float) -> Path:
    """``fig.savefig(path, dpi=dpi)`` to PNG: matplotlib draws at ``dpi`` as for its own PNG,
    this module writes the file (see the module)."""
    import matplotlib

    pixels = _Pixels()
    fig.savefig(pixels, format="rgba", dpi=dpi)
    height, width = fig.canvas.buffer_rgba().shape[:2]  # the renderer that has just drawn it
    assert pixels.view is not None, "savefig wrote no pixels"
    rgba = np.frombuffer(pixels.view, dtype=np.uint8).reshape(height, width, 4)
    software = f"Matplotlib version{matplotlib.__version__}, https://matplotlib.org/"  # as matplotlib's PNGs
    Path(path).write_bytes(png_bytes(rgba, dpi, {"Software": software}))
    return Path(path)
