"""matplotlib's Agg text drawn with less repeated work, for the plotting process.

Two things matplotlib's Agg renderer redoes for every piece of text, measured under callgrind
on a run's figures (docs/performance.md), and the same results reached once:

- the font's height metrics: every text layout (each label, each time its extent is asked
  for and again when it is drawn) finds the font file for its properties and reads the
  font's ``OS/2``, ``hhea`` and ``head`` tables; :func:`install` gives the renderer the hook
  ``Text._get_layout`` asks first (``_get_font_height_metrics``), answering from a cache of
  the same computation per font properties and dots per inch;
- the font files of a text's properties: every layout and every draw asks the font manager
  for them again (a copy of the properties per family, then ``findfont``, whose cache key
  re-reads five ``rcParams`` lists); the answer is kept per font properties, as the font
  manager's own cache would give it while the ``font.*`` settings stay as the plotting
  process imports them (it never changes them);
- each glyph: before rendering it, ``_draw_text_glyphs_and_boxes`` sets the font's size
  (FreeType resets the size, and the TrueType hinting program runs again on the next glyph)
  and builds its rotation matrix with numpy. The size is set once per font in a piece of
  text, and the matrix built once; every glyph still gets its own transform, so each is
  rendered from the same state as before.

The PNGs are the same bytes (tests/test_perf_outputs.py draws with and without them).
"""

from __future__ import annotations

import math
from typing import Any


def _font_height_metrics(self, fontprops) -> tuple[Any, Any, Any]:
    """(min ascent, min descent, line gap) in pixels, as ``Text._get_layout`` computes them
    without the hook (None, None, None when the font has neither table: it then measures)."""
    key = (hash(fontprops), self.dpi)  # matplotlib's own equality of font properties; they are mutable
    found = _HEIGHTS.get(key)
    if found is None:
        from matplotlib.font_manager import fontManager, get_font

        found = (None, None, None)
        font: Any = get_font(fontManager._find_fonts_by_props(fontprops))  # the tables as plain dicts
        for table_name, gap_key, ascent_key, descent_key in (
                ("OS/2", "sTypoLineGap", "sTypoAscender", "sTypoDescender"), ("hhea", "lineGap", "ascent", "descent")):
            table = font.get_sfnt_table(table_name)
            if table is None:
                continue
            scale = 1 / font.get_sfnt_table("head")["unitsPerEm"] * fontprops.get_size_in_points() * self.dpi / 72
            found = (table[ascent_key] * scale, -table[descent_key] * scale, table[gap_key] * scale)
            break
        _HEIGHTS[key] = found
    return found


_HEIGHTS: dict[tuple[int, float], tuple[Any, Any, Any]] = {}


def _memo_find_fonts(find):
    """``FontManager._find_fonts_by_props`` answering again from what it answered (a new list
    each time, as the original's)."""
    found: dict[tuple, list] = {}

    def find_fonts_by_props(self, prop, fontext="ttf", directory=None, fallback_to_default=True,
                            rebuild_if_missing=True):
        from matplotlib.font_manager import FontProperties

        if not isinstance(prop, FontProperties):
            return find(self, prop, fontext, directory, fallback_to_default, rebuild_if_missing)
        key = (id(self), hash(prop), fontext, directory, fallback_to_default, rebuild_if_missing)
        paths = found.get(key)
        if paths is None:
            paths = found[key] = find(self, prop, fontext, directory, fallback_to_default, rebuild_if_missing)
        return list(paths)

    return find_fonts_by_props


def _draw_text_glyphs_and_boxes(self, gc, x, y, angle, glyphs, boxes):
    # matplotlib's own method (backend_agg, 3.11), the size set and the matrix built once.
    import matplotlib as mpl
    import numpy as np
    from matplotlib.backends.backend_agg import get_hinting_flag
    from matplotlib.ft2font import RenderMode
    from matplotlib.path import Path

    cos = math.cos(math.radians(angle))
    sin = math.sin(math.radians(angle))
    load_flags = get_hinting_flag()
    sized: dict[int, float] = {}
    matrices: dict[tuple[float, float], Any] = {}
    mode = RenderMode.NORMAL if gc.get_antialiased() else RenderMode.MONO
    for font, size, glyph_index, slant, extend, dx, dy in glyphs:  # dy is upwards.
        if sized.get(id(font)) != size:
            font.set_size(size, self.dpi)
            sized[id(font)] = size
        matrix = matrices.get((slant, extend))
        if matrix is None:
            matrix = matrices[(slant, extend)] = (
                0x10000 * np.array([[cos, -sin], [sin, cos]]) @ [[extend, extend * slant], [0, 1]]).round().astype(int)
        font._set_transform(
            matrix,
            [round(0x40 * (x + dx * cos - dy * sin)),
             round(0x40 * (self.height - y + dx * sin + dy * cos))]  # FreeType's y is upwards
        )
        bitmap = font._render_glyph(glyph_index, load_flags, mode)
        buffer = bitmap.buffer
        if not gc.get_antialiased():
            buffer *= 0xff
        self._renderer.draw_text_image(buffer, bitmap.left, int(self.height) - bitmap.top + buffer.shape[0], 0, gc)

    rgba = gc.get_rgb()
    if len(rgba) == 3 or gc.get_forced_alpha():
        rgba = rgba[:3] + (gc.get_alpha(),)
    gc1 = self.new_gc()
    gc1.set_linewidth(0)
    gc1.set_snap(gc.get_snap())
    for dx, dy, w, h in boxes:  # dy is upwards.
        if gc1.get_snap() in [None, True]:
            if w < 1:  # thin bars grown symmetrically, so that they do not disappear
                dx -= (1 - w) / 2
                w = 1
            if h < 1:
                dy -= (1 - h) / 2
                h = 1
        corners = [(dx, dy), (dx + w, dy), (dx + w, dy + h), (dx, dy + h)]
        path = Path._create_closed(corners)  # type: ignore[attr-defined]
        self._renderer.draw_path(gc1, path, mpl.transforms.Affine2D().rotate_deg(angle).translate(x, self.height - y),
                                 rgba)
    gc1.restore()


def install() -> None:
    """Give this process's Agg renderer and font manager the shortcuts above."""
    from matplotlib.backends.backend_agg import RendererAgg
    from matplotlib.font_manager import FontManager

    if getattr(RendererAgg, "_get_font_height_metrics", None) is _font_height_metrics:
        return  # installed already
    find = _memo_find_fonts(FontManager._find_fonts_by_props)
    FontManager._find_fonts_by_props = find  # type: ignore[method-assign]
    RendererAgg._get_font_height_metrics = _font_height_metrics  # type: ignore[attr-defined]
    RendererAgg._draw_text_glyphs_and_boxes = _draw_text_glyphs_and_boxes  # type: ignore[method-assign]
