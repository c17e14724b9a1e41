"""fontTools pen, bundled font, text layout."""

import os
import time
from math import comb

import numpy as np
import pytest
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.boundsPen import BoundsPen, ControlBoundsPen
from fontTools.pens.recordingPen import RecordingPen
from fontTools.pens.svgPathPen import SVGPathPen
from fontTools.ttLib import TTFont

from bezraster.path import CLOSE, CUBIC, MOVE, QUAD, Path, points_per_verb
from bezraster.pen import PathPen, glyph_path
from bezraster.text import (DEFAULT_FONT, Font, load_font, measure_text, text_path,
                            text_width)

SYSTEM_TTF = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
GLYPHS = ["a", "g", "O", "at", "ampersand", "Aacute", "onehalf", "B", ".notdef"]


def signed_area(path, n=400):
    """Shoelace area of densely sampled contours (CCW positive in y-up)."""
    total = 0.0
    for contour in path.contours():
        pts = [np.array([contour.start])]
        t = np.linspace(0, 1, n)[1:, None]
        for _, c in contour.segments:
            d = len(c) - 1
            pts.append(sum(comb(d, i) * t ** i * (1 - t) ** (d - i) * c[i] for i in range(d + 1)))
        p = np.concatenate(pts)
        x, y = p[:, 0], p[:, 1]
        total += 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    return total


@pytest.fixture(scope="module")
def ttf():
    if not os.path.exists(SYSTEM_TTF):
        pytest.skip("DejaVuSans.ttf not installed")
    return TTFont(SYSTEM_TTF)


@pytest.fixture(scope="module")
def otf(ttf, tmp_path_factory):
    """A CFF (cubic) font made from DejaVu's outlines: the machine has no OTF."""
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.t2CharStringPen import T2CharStringPen
    gs = ttf.getGlyphSet()
    names = [".notdef", "a", "O", "g", "ampersand"]
    charstrings, metrics = {}, {}
    for name in names:
        pen = T2CharStringPen(gs[name].width, gs)
        gs[name].draw(pen)  # quadratics become cubics (exactly, then rounded)
        charstrings[name] = pen.getCharString()
        metrics[name] = (gs[name].width, 0)
    fb = FontBuilder(2048, isTTF=False)
    fb.setupGlyphOrder(names)
    fb.setupCharacterMap({ord("a"): "a", ord("O"): "O", ord("g"): "g", ord("&"): "ampersand"})
    fb.setupCFF("TestCFF", {"FullName": "TestCFF"}, charstrings, {})
    fb.setupHorizontalMetrics(metrics)
    fb.setupHorizontalHeader(ascent=1901, descent=-483)
    fb.setupNameTable({"familyName": "TestCFF", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    out = tmp_path_factory.mktemp("font") / "test.otf"
    fb.save(str(out))
    return TTFont(str(out))


@pytest.mark.parametrize("name", GLYPHS)
def test_pen_matches_fonttools_pens_on_truetype(ttf, name):
    gs = ttf.getGlyphSet()
    ours = glyph_path(gs, name)
    # The same glyph through fontTools' SVG pen and our SVG parser: identical.
    svg = SVGPathPen(gs)
    gs[name].draw(svg)
    assert Path.from_svg(svg.getCommands()) == ours
    # Control box exact, tight box and area against fontTools' analytic pens.
    cb = ControlBoundsPen(gs)
    gs[name].draw(cb)
    assert ours.bounds() == cb.bounds
    tb = BoundsPen(gs)
    gs[name].draw(tb)
    np.testing.assert_allclose(ours.tight_bounds(), tb.bounds, atol=1e-6)
    area = AreaPen(gs)
    gs[name].draw(area)
    assert signed_area(ours) == pytest.approx(area.value, rel=1e-5)
    assert CUBIC not in ours.verbs.tolist()  # TrueType: lines and quadratics only
    assert (QUAD in ours.verbs.tolist()) == (name not in ("Aacute", ".notdef"))


@pytest.mark.parametrize("name", ["a", "O", "ampersand"])
def test_pen_keeps_every_on_curve_point_in_order(ttf, name):
    gs = ttf.getGlyphSet()
    rec = RecordingPen()
    gs[name].draw(rec)
    recorded = []
    for op, args in rec.value:
        if op in ("moveTo", "lineTo", "curveTo", "qCurveTo") and args[-1] is not None:
            recorded.append(tuple(map(float, args[-1])))
    ours, i = [], 0
    path = glyph_path(gs, name)
    for v in path.verbs.tolist():  # segment ends: on-curve points, implied ones too
        n = points_per_verb(v)
        if n:
            ours.append(tuple(path.points[i + n - 1]))
        i += n
    it = iter(ours)
    assert all(p in it for p in recorded)  # a subsequence, in order
    assert path.verbs.tolist().count(CLOSE) == sum(op == "closePath" for op, _ in rec.value)


@pytest.mark.parametrize("name", ["a", "O", "g", "ampersand"])
def test_pen_on_cff_cubics(otf, name):
    gs = otf.getGlyphSet()
    ours = glyph_path(gs, name)
    assert CUBIC in ours.verbs.tolist() and QUAD not in ours.verbs.tolist()
    area, tb = AreaPen(gs), BoundsPen(gs)
    gs[name].draw(area)
    gs[name].draw(tb)
    assert signed_area(ours) == pytest.approx(area.value, rel=1e-5)
    np.testing.assert_allclose(ours.tight_bounds(), tb.bounds, atol=1e-6)


def test_pen_transform_and_target_path(ttf):
    gs = ttf.getGlyphSet()
    m = (0.5, 0.1, -0.2, -0.5, 10, 20)
    pen = PathPen(gs, transform=m)
    gs["g"].draw(pen)
    np.testing.assert_allclose(pen.path.points, glyph_path(gs, "g").transformed(m).points,
                               rtol=0, atol=1e-9)
    target = Path.rect(0, 0, 1, 1)
    pen = PathPen(gs, path=target)
    gs["a"].draw(pen)
    assert pen.path is target and target.verbs.tolist()[:5] == [MOVE, 1, 1, 1, CLOSE]
    with pytest.raises(ValueError, match="PathPen: matrix has 2 entries"):
        PathPen(gs, transform=(1, 2))


def test_pen_open_contours_and_components():
    pen = PathPen()
    pen.moveTo((0, 0))
    pen.lineTo((10, 0))
    pen.qCurveTo((20, 0), (20, 10), (10, 20))  # implied on-curve (20, 5)
    pen.endPath()
    pen.moveTo((5, 5))
    pen.curveTo((6, 6), (7, 6), (8, 5))
    pen.closePath()
    p = pen.path
    assert p.verbs.tolist() == [MOVE, 1, QUAD, QUAD, MOVE, CUBIC, CLOSE]
    assert p.points[3].tolist() == [20, 5]
    # a TrueType contour without on-curve points
    pen = PathPen()
    pen.qCurveTo((0, 0), (10, 0), (10, 10), (0, 10), None)
    pen.closePath()
    assert pen.path.verbs.tolist() == [MOVE, QUAD, QUAD, QUAD, QUAD, CLOSE]


# ---------------------------------------------------------------- bundled font

def test_bundled_font_is_small_and_has_the_figure_glyphs():
    size = os.path.getsize(DEFAULT_FONT)
    print(f"\nbundled font: {size / 1024:.1f} KB")
    assert size < 200 * 1024
    font = load_font()
    needed = "P₀P₁P₂P₃tθ±×−≤≥°→←·…′″αβγΔπ²³¹⁰ⁿ∈∑∫√∞≈≠éèüñçÉ'\"%"
    missing = [c for c in needed if ord(c) not in font.cmap]
    assert not missing
    assert ".notdef" in font.advances and font.outline(".notdef")[0].size > 0
    assert font.kerning.get(("A", "V"), 0) < 0
    license_file = os.path.join(os.path.dirname(DEFAULT_FONT), "DejaVu-LICENSE.txt")
    text = open(license_file, encoding="utf-8").read()
    assert "Bitstream Vera Fonts Copyright" in text and "Arev Fonts Copyright" in text


def test_bundled_subset_keeps_dejavu_metrics(ttf):
    font = load_font()
    for ch in "AaWθ≤":
        name = ttf.getBestCmap()[ord(ch)]
        assert font.advances[font.glyph_name(ch)] == ttf["hmtx"][name][0]
        np.testing.assert_array_equal(font.outline(font.glyph_name(ch))[1],
                                      glyph_path(ttf.getGlyphSet(), name).points * (1, -1))


def test_font_and_outlines_are_cached():
    assert load_font() is load_font()
    f = load_font()
    assert f.outline("A")[1] is f.outline("A")[1]
    assert load_font(SYSTEM_TTF) is load_font(SYSTEM_TTF)
    assert isinstance(load_font(SYSTEM_TTF), Font)


# ----------------------------------------------------------------- text layout

def test_advances_add_up_with_and_without_kerning():
    f, size = load_font(), 24.0
    s = size / f.units_per_em
    adv = {c: f.advances[f.glyph_name(c)] for c in "AVB"}
    assert text_width("AB", size, kerning=False) == pytest.approx((adv["A"] + adv["B"]) * s)
    kern = f.kerning[("A", "V")]
    assert text_width("AV", size) == pytest.approx((adv["A"] + adv["V"] + kern) * s)
    assert text_width("AV", size) < text_width("AV", size, kerning=False)
    assert text_width("", size) == 0


def test_glyphs_are_placed_at_their_pen_positions():
    f, size, x, y = load_font(), 30.0, 5.0, 40.0
    s = size / f.units_per_em
    p = text_path("Hi", size, x, y, kerning=False)
    h = Path.from_arrays(*f.outline("H")).transformed((s, 0, 0, s, x, y))
    i = Path.from_arrays(*f.outline("i")).transformed(
        (s, 0, 0, s, x + f.advances["H"] * s, y))
    np.testing.assert_allclose(p.points, np.concatenate([h.points, i.points]), atol=1e-9)
    assert p.verbs.tolist() == h.verbs.tolist() + i.verbs.tolist()
    # y down: capitals rise above the baseline
    assert p.bounds()[1] < y and p.bounds()[3] == pytest.approx(y)


@pytest.mark.parametrize("anchor, expect", [("start", 0.0), ("middle", -0.5), ("end", -1.0)])
def test_anchor_moves_each_line_by_its_width(anchor, expect):
    size, x = 20.0, 100.0
    width = text_width("Wave", size)
    base = text_path("Wave", size, 0, 50)
    moved = text_path("Wave", size, x, 50, anchor=anchor)
    np.testing.assert_allclose(moved.points, base.points + (x + expect * width, 0), atol=1e-9)
    box = measure_text("Wave", size, x, 50, anchor=anchor).box
    assert box[0] == pytest.approx(x + expect * width)
    if anchor == "middle":
        assert (box[0] + box[2]) / 2 == pytest.approx(x)


def test_baselines_place_the_block():
    f, size, y = load_font(), 40.0, 100.0
    s = size / f.units_per_em
    asc, desc = f.ascender * s, -f.descender * s
    top = measure_text("Hx", size, 0, y, baseline="top").box
    bottom = measure_text("Hx", size, 0, y, baseline="bottom").box
    central = measure_text("Hx", size, 0, y, baseline="central").box
    assert top[1] == pytest.approx(y) and top[3] == pytest.approx(y + asc + desc)
    assert bottom[3] == pytest.approx(y)
    assert (central[1] + central[3]) / 2 == pytest.approx(y)
    ink = measure_text("x", size, 0, y, baseline="middle").ink  # x spans 0..x-height
    assert (ink[1] + ink[3]) / 2 == pytest.approx(y, abs=0.02 * size)
    alpha = measure_text("x", size, 0, y).ink
    assert alpha[3] == pytest.approx(y, abs=0.01 * size)


def test_multiple_lines():
    size = 20.0
    m = measure_text("ab\nlonger line", size, 10, 50, anchor="middle")
    one = measure_text("ab", size, 10, 50)
    assert m.line_height == pytest.approx(one.line_height)
    assert m.box[3] - m.box[1] == pytest.approx(one.box[3] - one.box[1] + m.line_height)
    assert m.advance == pytest.approx(text_width("longer line", size))
    assert (m.box[0] + m.box[2]) / 2 == pytest.approx(10)
    p = text_path("a\na", size, 0, 0, line_height=2.0)
    first, second = np.split(p.points, 2)
    np.testing.assert_allclose(second - first, np.tile((0, 2 * size), (len(first), 1)))
    central = measure_text("a\nb\nc", size, 0, 0, baseline="central").box
    assert (central[1] + central[3]) / 2 == pytest.approx(0)


def test_missing_glyphs_draw_notdef_and_never_crash():
    f, size = load_font(), 10.0
    s = size / f.units_per_em
    for ch in ["☃", "中", "\U0001F600", "\x00", "\u200b\u0301"]:
        p = text_path(ch, size)
        assert not p.is_empty()  # .notdef (a box) at least
        assert np.isfinite(p.points).all()
    notdef = text_path("☃", size)
    expected = Path.from_arrays(*f.outline(".notdef")).transformed((s, 0, 0, s, 0, 0))
    assert notdef == expected
    assert text_width("☃", size) == pytest.approx(f.advances[".notdef"] * s)
    assert text_path(" \t ", size).is_empty()
    assert measure_text("   ", size).ink is None


def test_text_errors():
    for kwargs, exc, message in [
            (dict(size=0), ValueError, "size=0.0 must be > 0"),
            (dict(size=float("nan")), ValueError, "size=nan is not finite"),
            (dict(anchor="center"), ValueError, "anchor='center', expected one of start"),
            (dict(baseline="hanging"), ValueError, "baseline='hanging'"),
            (dict(font=3), TypeError, "font must be")]:
        args = dict(size=10)
        args.update(kwargs)
        with pytest.raises(exc, match=message):
            text_path("a", **args)
    with pytest.raises(TypeError, match="text must be a str"):
        text_path(b"a", 10)


def test_layout_of_2000_glyphs_is_fast():
    text = ("Bezier P0 P1 t=0.5 θ ± ≤ ≥ " * 80)[:2000]
    text_path(text, 12)  # warm the outline cache
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        p = text_path(text, 12, 3, 40)
        best = min(best, time.perf_counter() - t0)
    print(f"\n2000 glyphs: {best * 1e3:.1f} ms, {len(p.points)} points")
    assert best < 0.050
    assert p.verbs.tolist().count(MOVE) > 1000
