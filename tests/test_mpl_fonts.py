"""harness.outputs.mpl_fonts: the remembered font scores answer as matplotlib's own.

The scores are fed every kind of value they take (CSS names, numbers as int, float and
numeric strings, unknown names, unhashable lists), and the font manager finds the same file
for a spread of properties with and without them.
"""

import itertools

import pytest

pytest.importorskip("matplotlib")

from matplotlib.font_manager import FontManager, FontProperties, fontManager  # noqa: E402

from harness.outputs import mpl_fonts  # noqa: E402

STRETCHES = ["normal", "condensed", "ultra-expanded", "semi-extended", 100, 500, 900.0, "700", "no-such", True]
WEIGHTS = ["normal", "regular", "bold", "light", "black", 100, 400, 380, 700.0, "heavy", "extra bold"]


def _originals():
    return {name: getattr(getattr(FontManager, name), "__wrapped__", getattr(FontManager, name))
            for name in ("score_stretch", "score_weight")}


def test_remembered_scores_are_the_originals_for_every_pair():
    originals = _originals()
    for name, values in (("score_stretch", STRETCHES), ("score_weight", WEIGHTS)):
        remembered = mpl_fonts._remembered(originals[name])
        for _ in range(2):  # the first answer computed, the second remembered
            for a, b in itertools.product(values, repeat=2):
                try:
                    want = originals[name](fontManager, a, b)
                except (KeyError, ValueError) as err:  # an unknown weight name raises: so must the copy
                    with pytest.raises(type(err)):
                        remembered(fontManager, a, b)
                    continue
                got = remembered(fontManager, a, b)
                assert got == want and type(got) is type(want), (name, a, b)
    stretch = mpl_fonts._remembered(originals["score_stretch"])
    assert stretch(fontManager, "normal", "condensed") == pytest.approx(0.2)
    with pytest.raises(TypeError):  # unhashable: passed through to the original, which refuses a list
        stretch(fontManager, ["normal"], "normal")


def test_the_font_manager_finds_the_same_files(monkeypatch):
    props = [FontProperties(family=f, style=s, weight=w, stretch=t, size=z)
             for f, s, w, t, z in itertools.product(
                 ["sans-serif", "serif", "monospace", "DejaVu Sans", "STIXGeneral", "cursive"],
                 ["normal", "italic", "oblique"], ["normal", "bold", 200, 600], ["normal", "condensed"], [10.0])]

    def found():
        fontManager._findfont_cached.cache_clear()
        return [fontManager.findfont(p, fallback_to_default=True) for p in props]

    for name, original in _originals().items():
        monkeypatch.setattr(FontManager, name, original)
    before = found()
    mpl_fonts.install()
    assert hasattr(FontManager.score_stretch, "__wrapped__") and hasattr(FontManager.score_weight, "__wrapped__")
    mpl_fonts.install()  # once: not wrapped twice
    assert not hasattr(FontManager.score_stretch.__wrapped__, "__wrapped__")
    assert found() == before
    fontManager._findfont_cached.cache_clear()
