"""Gradients and blend modes: closed forms, Skia on single pixels, argument checks.

The paint goldens (test_paint_goldens.py) compare whole scenes with Skia;
these tests pin the arithmetic on inputs hypothesis chooses:

- a gradient's colour at a pixel centre is the closed form of its
  definition (t by projection or by the two-point circle equation, spread,
  unpremultiplied interpolation between 8-bit stops, rounded and
  premultiplied as Skia's 8-bit pipeline does);
- every blend mode of a flat colour over a flat pixel is Skia's SkBlendMode
  result (to one 8-bit step in the float modes);
- degenerate gradients paint what Skia paints.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.path import Path

skia = pytest.importorskip("skia")
pytestmark = pytest.mark.kernels

SKIA_BLEND = {name: getattr(skia.BlendMode, "k" + "".join(p.capitalize() for p in name.split("-")))
              for name in br.BLEND_MODES if name != "normal"}
SKIA_BLEND["normal"] = skia.BlendMode.kSrcOver
SKIA_TILE = {"pad": skia.TileMode.kClamp, "reflect": skia.TileMode.kMirror,
             "repeat": skia.TileMode.kRepeat}

byte = st.integers(0, 255)


def premul8(r, g, b, a):
    """Skia's premultiplication of 8-bit straight values."""
    return [(c * a + 127) // 255 for c in (r, g, b)] + [a]


def hex_color(rgba) -> str:
    return "#" + "".join(f"{int(v):02x}" for v in rgba)


def skia_pixels(width, height, background, draw):
    surface = skia.Surface(width, height)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    if background is not None:
        bg = np.ascontiguousarray(np.broadcast_to(np.array(background, np.uint8),
                                                  (height, width, 4)))
        canvas.drawImage(skia.Image.fromarray(bg, colorType=skia.kRGBA_8888_ColorType,
                                              alphaType=skia.kPremul_AlphaType), 0, 0)
    draw(canvas)
    return surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType,
                                               alphaType=skia.kPremul_AlphaType).astype(int)


# ------------------------------------------------------------ gradients: closed forms
def stop_colour(stops, t):
    """Straight 8-bit-quantised RGBA at t in [0, 1] (stops implied at 0 and 1)."""
    offsets = [0.0] + [o for o, _ in stops] + [1.0]
    colors = [stops[0][1]] + [c for _, c in stops] + [stops[-1][1]]
    i = max(k for k in range(len(offsets) - 1) if offsets[k] <= t) if t < 1.0 else len(offsets) - 2
    o0, o1 = offsets[i], offsets[i + 1]
    f = (t - o0) / (o1 - o0) if o1 > o0 else 1.0
    return [(colors[i][ch] + f * (colors[i + 1][ch] - colors[i][ch])) / 255.0 for ch in range(4)]


def spread(t, how):
    if how == "repeat":
        return t - math.floor(t)
    if how == "reflect":
        u = t % 2.0
        return 2.0 - u if u > 1.0 else u
    return min(max(t, 0.0), 1.0)


def expected_8bit(rgba):
    """Skia's 8-bit pipeline: round the straight colour, premultiply exactly."""
    r, g, b, a = (int(min(max(v, 0.0), 1.0) * 255 + 0.5) for v in rgba)
    return premul8(r, g, b, a)


stops_strategy = st.lists(st.tuples(byte, byte, byte, byte), min_size=2, max_size=4).map(
    lambda colors: [(i / (len(colors) - 1), c) for i, c in enumerate(colors)])


def near_boundary(t, stops, how) -> bool:
    """Pixels whose exact colour is within 1e-6 of an 8-bit rounding step or a
    stop (where the last bit of t decides, differently in any two renderers)."""
    u = spread(t, how)
    for o, _ in stops:
        if abs(u - o) < 1e-6:
            return True
    return any(abs((v * 255 + 0.5) % 1.0) < 1e-4 or abs((v * 255 + 0.5) % 1.0 - 1) < 1e-4
               for v in stop_colour(stops, u))


@settings(deadline=None, max_examples=40)
@given(stops=stops_strategy, how=st.sampled_from(["pad", "reflect", "repeat"]),
       x0=st.floats(-20, 20), x1=st.floats(24, 60), y=st.floats(-5, 5))
def test_linear_gradient_is_its_closed_form(stops, how, x0, x1, y):
    g = br.LinearGradient((x0, y), (x1, y + 3.0), [(o, hex_color(c)) for o, c in stops], how)
    canvas = br.Canvas(64, 4).fill(Path.rect(0, 0, 64, 4), g)
    got = canvas.to_premultiplied().astype(int)
    vx, vy = x1 - x0, 3.0
    for py in range(4):
        for px in range(64):
            t = ((px + 0.5 - x0) * vx + (py + 0.5 - y) * vy) / (vx * vx + vy * vy)
            if near_boundary(t, stops, how):
                continue
            want = expected_8bit(stop_colour(stops, spread(t, how)))
            assert list(got[py, px]) == want, (px, py, t)


@settings(deadline=None, max_examples=30)
@given(stops=stops_strategy, how=st.sampled_from(["pad", "reflect", "repeat"]),
       cx=st.floats(10, 50), cy=st.floats(2, 14), r=st.floats(3, 40))
def test_concentric_radial_gradient_is_its_closed_form(stops, how, cx, cy, r):
    g = br.RadialGradient((cx, cy), r, [(o, hex_color(c)) for o, c in stops], spread=how)
    got = br.Canvas(64, 16).fill(Path.rect(0, 0, 64, 16), g).to_premultiplied().astype(int)
    for py in range(16):
        for px in range(64):
            t = math.hypot(px + 0.5 - cx, py + 0.5 - cy) / r
            if near_boundary(t, stops, how):
                continue
            assert list(got[py, px]) == expected_8bit(stop_colour(stops, spread(t, how)))


def conical_t(p, focal, fr, center, r):
    """The largest t whose circle passes through p with a radius >= 0 (None if none)."""
    dx, dy, dr = center[0] - focal[0], center[1] - focal[1], r - fr
    qx, qy = p[0] - focal[0], p[1] - focal[1]
    a = dx * dx + dy * dy - dr * dr
    b = qx * dx + qy * dy + fr * dr
    c = qx * qx + qy * qy - fr * fr
    roots = [c / (2 * b)] if abs(a) < 1e-12 and b else []
    if abs(a) >= 1e-12 and b * b - a * c >= 0:
        root = math.sqrt(b * b - a * c)
        roots = [(b + root) / a, (b - root) / a]
    valid = [t for t in roots if fr + t * dr >= 0]
    return max(valid) if valid else None


@settings(deadline=None, max_examples=30)
@given(stops=stops_strategy, how=st.sampled_from(["pad", "reflect", "repeat"]),
       fx=st.floats(0, 64), fy=st.floats(0, 16), fr=st.floats(0, 6),
       cx=st.floats(0, 64), cy=st.floats(0, 16), r=st.floats(4, 30))
def test_two_point_radial_gradient_is_its_closed_form(stops, how, fx, fy, fr, cx, cy, r):
    """Focal point and radius anywhere (inside, outside: the cone); float
    pipeline, so the check allows one 8-bit step of Skia's float rounding."""
    if math.hypot(cx - fx, cy - fy) < 0.01:
        return  # concentric: the test above
    g = br.RadialGradient((cx, cy), r, [(o, hex_color(c)) for o, c in stops], focal=(fx, fy),
                          focal_radius=fr, spread=how)
    got = br.Canvas(64, 16).fill(Path.rect(0, 0, 64, 16), g).to_premultiplied().astype(int)
    for py in range(16):
        for px in range(64):
            t = conical_t((px + 0.5, py + 0.5), (fx, fy), fr, (cx, cy), r)
            if t is None:
                assert list(got[py, px]) == [0, 0, 0, 0]
                continue
            if near_boundary(t, stops, how):
                continue
            rgba = stop_colour(stops, spread(t, how))
            want = [rgba[ch] * rgba[3] * 255 for ch in range(3)] + [rgba[3] * 255]
            assert np.abs(got[py, px] - np.array(want)).max() <= 1, (px, py, t)


def test_gradient_transform_maps_gradient_space():
    """A gradient transform of a 90 degree turn makes a horizontal gradient vertical."""
    stops = [(0, "black"), (1, "white")]
    turned = br.LinearGradient((0, 0), (16, 0), stops, transform=(0, 1, -1, 0, 0, 0))
    vertical = br.LinearGradient((0, 0), (0, 16), stops)
    a = br.Canvas(16, 16).fill(Path.rect(0, 0, 16, 16), turned).to_array()
    b = br.Canvas(16, 16).fill(Path.rect(0, 0, 16, 16), vertical).to_array()
    assert np.array_equal(a, b)


def test_fill_transform_maps_the_gradient_with_the_path():
    g = br.LinearGradient((0, 0), (8, 0), [(0, "red"), (1, "blue")], spread="repeat")
    direct = br.Canvas(32, 8).fill(Path.rect(0, 0, 32, 8),
                                   br.LinearGradient((0, 0), (16, 0), [(0, "red"), (1, "blue")],
                                                     spread="repeat"))
    scaled = br.Canvas(32, 8).fill(Path.rect(0, 0, 16, 4), g, transform=(2, 0, 0, 2, 0, 0))
    assert np.abs(direct.to_array().astype(int) - scaled.to_array().astype(int)).max() <= 1


# ---------------------------------------------------------------- degenerate gradients
@pytest.mark.parametrize("how", ["pad", "reflect", "repeat"])
@pytest.mark.parametrize("kind", ["linear", "radial"])
def test_degenerate_gradient_paints_what_skia_paints(kind, how):
    colors = ["#ff0000", "#00ff0080", "#0000ff"]
    stops = list(zip([0.0, 0.4, 1.0], colors))
    if kind == "linear":
        ours = br.LinearGradient((5, 5), (5, 5), stops, how)
        shader = skia.GradientShader.MakeLinear([skia.Point(5, 5), skia.Point(5, 5)],
                                                [0xFFFF0000, 0x8000FF00, 0xFF0000FF],
                                                [0.0, 0.4, 1.0], SKIA_TILE[how])
    else:
        ours = br.RadialGradient((5, 5), 0.0, stops, spread=how)
        shader = skia.GradientShader.MakeRadial(skia.Point(5, 5), 0.0,
                                                [0xFFFF0000, 0x8000FF00, 0xFF0000FF],
                                                [0.0, 0.4, 1.0], SKIA_TILE[how])
    got = br.Canvas(8, 8).fill(Path.rect(0, 0, 8, 8), ours).to_premultiplied().astype(int)

    def draw(canvas):
        paint = skia.Paint()
        paint.setShader(shader)
        canvas.drawRect(skia.Rect(0, 0, 8, 8), paint)
    want = skia_pixels(8, 8, None, draw)
    assert np.abs(got - want).max() <= 1


def test_single_stop_is_a_flat_colour():
    g = br.LinearGradient((0, 0), (10, 0), [(0.3, "#12345678")])
    a = br.Canvas(8, 8).fill(Path.rect(0, 0, 8, 8), g).to_array()
    b = br.Canvas(8, 8).fill(Path.rect(0, 0, 8, 8), "#12345678").to_array()
    assert np.array_equal(a, b)


def test_singular_gradient_transform_paints_nothing():
    g = br.LinearGradient((0, 0), (10, 0), [(0, "red"), (1, "blue")],
                          transform=(1, 2, 2, 4, 0, 0))
    assert not br.Canvas(8, 8).fill(Path.rect(0, 0, 8, 8), g).to_array().any()


# ---------------------------------------------------------------------- blend modes
@settings(deadline=None, max_examples=25)
@given(mode=st.sampled_from(list(br.BLEND_MODES)),
       src=st.tuples(byte, byte, byte, byte),
       dst=st.lists(st.tuples(byte, byte, byte, byte), min_size=8, max_size=8))
def test_every_blend_mode_is_skias(mode, src, dst):
    """A flat colour blended onto 8 different pixels against Skia's SkBlendMode
    (coverage, at edges, is the paint goldens' part)."""
    background = np.array([premul8(*d) for d in dst], dtype=np.uint8)[None].repeat(2, axis=0)
    canvas = br.Canvas.from_array(background.copy(), premultiplied=True)
    canvas.fill(Path.rect(0, 0, 8, 2), hex_color(src), blend=mode)
    got = canvas.to_premultiplied().astype(int)

    def draw(c):
        paint = skia.Paint(Color=skia.ColorSetARGB(src[3], src[0], src[1], src[2]))
        paint.setBlendMode(SKIA_BLEND[mode])
        c.drawRect(skia.Rect(0, 0, 8, 2), paint)
    want = skia_pixels(8, 2, None, lambda c: (c.drawImage(skia.Image.fromarray(
        np.ascontiguousarray(background), colorType=skia.kRGBA_8888_ColorType,
        alphaType=skia.kPremul_AlphaType), 0, 0), draw(c)))
    assert np.abs(got - want).max() <= 1, (mode, src)


def test_normal_blend_is_the_fast_path_to_the_bit():
    path = Path.circle(10.3, 9.7, 7.2)
    a = br.Canvas(20, 20, "#336699").fill(path, "#ff800080")
    b = br.Canvas(20, 20, "#336699").fill(path, "#ff800080", blend="multiply")
    c = br.Canvas(20, 20, "#336699")
    c.clip(Path.rect(-5, -5, 40, 40))  # open everywhere: the paint path, no change
    c.fill(path, "#ff800080")
    assert np.array_equal(a.to_array(), c.to_array())
    assert not np.array_equal(a.to_array(), b.to_array())


def test_blend_applies_to_strokes():
    path = Path().move_to(2, 10).line_to(18, 10)
    a = br.Canvas(20, 20, "#808080").stroke(path, "#ff0000", width=4)
    b = br.Canvas(20, 20, "#808080").stroke(path, "#ff0000", width=4, blend="screen")
    assert tuple(a.to_array()[10, 10]) == (255, 0, 0, 255)
    assert tuple(b.to_array()[10, 10]) == (255, 128, 128, 255)  # screen: 1 - (1-s)(1-d)


# ---------------------------------------------------------------- argument checks
@pytest.mark.parametrize("make, message", [
    (lambda: br.LinearGradient((0, 0), (1, 0), []), "stops must not be empty"),
    (lambda: br.LinearGradient((0, 0), (1, 0), [(0.5, "red"), (0.2, "blue")]), "must not decrease"),
    (lambda: br.LinearGradient((0, 0), (1, 0), [(1.5, "red")]), "offset must be in 0..1"),
    (lambda: br.LinearGradient((0, 0), (1, 0), [(0, "nocolor")]), "stops[0] color"),
    (lambda: br.LinearGradient((0, 0), (1, 0), [(0, "red")], spread="mirror"), "spread"),
    (lambda: br.LinearGradient((0, float("nan")), (1, 0), [(0, "red")]), "start[1] must be finite"),
    (lambda: br.LinearGradient((0, 0), (1, 0), [(0, "red")], transform=(1, 0, 0)), "6"),
    (lambda: br.RadialGradient((0, 0), -1, [(0, "red")]), "radius must be >= 0"),
    (lambda: br.RadialGradient((0, 0), 1, [(0, "red")], focal_radius=-2), "focal_radius"),
    (lambda: br.RadialGradient((0, 0), 1, [(0, "red")], focal=(1,)), "focal must be a point"),
    (lambda: br.Canvas(4, 4).fill(Path.rect(0, 0, 2, 2), "red", blend="add"),
     "blend must be one of"),
    (lambda: br.Canvas(4, 4).stroke(Path.rect(0, 0, 2, 2), "red", blend=None),
     "blend must be one of"),
    (lambda: br.Canvas(4, 4).fill(Path.rect(0, 0, 2, 2), "nocolor", blend="screen"),
     "Canvas.fill: 'nocolor' is not a color"),
])
def test_bad_paint_arguments_are_refused_by_name(make, message):
    with pytest.raises((ValueError, TypeError)) as info:
        make()
    assert message in str(info.value)


def test_bad_point_is_named_on_the_paint_path():
    g = br.LinearGradient((0, 0), (1, 0), [(0, "red"), (1, "blue")])
    path = Path().move_to(0, 0).line_to(2e15, 3).line_to(1, 1).close()
    with pytest.raises(ValueError, match="point 1"):
        br.Canvas(8, 8).fill(path, g)
