"""The PNG writer of the run's figures: the file's structure by hand, and the same image,
size and metadata as matplotlib's own PNG of the same figure, decoded by Pillow."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from harness import api
from harness.backends.point_mass import FakeBackend
from harness.outputs import plots
from harness.outputs.png import png_bytes

ROOT = Path(__file__).resolve().parent.parent


def _chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    out, i = [], 8
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        assert crc == zlib.crc32(kind + body), kind
        out.append((kind, body))
        i += 12 + n
    return out


def test_a_two_by_three_image_by_hand(tmp_path):
    rgba = np.arange(2 * 3 * 4, dtype=np.uint8).reshape(2, 3, 4) * 10
    data = png_bytes(rgba, 110.0, {"Software": "test"})
    chunks = _chunks(data)
    assert [k for k, _ in chunks] == [b"IHDR", b"tEXt", b"pHYs", b"IDAT", b"IEND"]
    assert chunks[0][1] == struct.pack(">IIBBBBB", 3, 2, 8, 6, 0, 0, 0)  # width, height, 8-bit RGBA
    assert chunks[1][1] == b"Software\0test"
    assert chunks[2][1] == struct.pack(">IIB", 4331, 4331, 1)  # 110 / 0.0254 = 4330.7 pixels a metre
    rows = zlib.decompress(chunks[3][1])
    assert rows == b"".join(b"\0" + bytes(rgba[r].ravel()) for r in range(2))  # unfiltered rows
    (tmp_path / "a.png").write_bytes(data)
    with Image.open(tmp_path / "a.png") as im:
        assert im.mode == "RGBA" and im.size == (3, 2)
        assert np.array_equal(np.asarray(im), rgba)
        assert im.info["Software"] == "test"


@pytest.mark.parametrize("bad", [np.zeros((2, 3, 3), np.uint8), np.zeros((2, 3, 4), np.float64),
                                 np.zeros((0, 3, 4), np.uint8)])
def test_not_an_rgba_image_is_refused(bad):
    with pytest.raises(ValueError, match="^rgba: "):
        png_bytes(bad, 100.0)


def test_a_dpi_that_is_not_positive_is_refused():
    with pytest.raises(ValueError, match="^dpi: "):
        png_bytes(np.zeros((1, 1, 4), np.uint8), 0.0)


def test_the_figures_are_matplotlibs_own_png_decoded(tmp_path):
    """Each figure of a run written by this module and by matplotlib's ``savefig`` (Pillow's
    encoder): the same pixels, size, resolution and ``Software`` text."""
    sc = api.load(ROOT / "scenarios" / "lateral.yaml", {"duration_s": 80, "expect": {}})
    res = api.run(sc, backend=FakeBackend(sim_rate_hz=sc.sim_rate_hz))
    ours = plots.write_plots(res, tmp_path / "ours")
    assert sorted(ours) == ["errors", "field", "track"]
    figures = {"errors": plots.errors_axes(res), "track": plots.track_axes(res)}
    for name, path in ours.items():
        theirs = tmp_path / f"theirs-{name}.png"
        if name == "field":  # drawn and saved in one function: matplotlib's writer put back for it
            from unittest import mock

            def savefig(fig, p, dpi):
                fig.savefig(p, dpi=dpi)
                return p

            with mock.patch.object(plots, "save_figure_png", savefig):
                plots.field_figure(sc.controller, sc.leader.speed.final_mps, theirs)
        else:
            figures[name].savefig(theirs, dpi=plots._DPI)
        with Image.open(path) as a, Image.open(theirs) as b:
            assert a.mode == b.mode == "RGBA", name
            assert a.size == b.size, name
            assert a.info == b.info, name
            assert np.array_equal(np.asarray(a), np.asarray(b)), name
        assert path.read_bytes() != theirs.read_bytes()  # another encoding of the same image
