"""Clips, saved(), layers and masks; Canvas.from_array and _repr_png_.

Independent truths: the clip model is "coverage multiplies coverage", so a
fill under a clip is checked against the product of the two paths' own
coverage masks (bezraster.coverage_mask, exact area), and a canvas-wide
fill under a clip against filling the clip path itself.  Costs are
checked where they are observable: a path under no part of the clip is not
scan converted, the clip and a layer hold memory for their box (or runs),
never the canvas.
"""

from __future__ import annotations

import re
import resource

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster import layers
from bezraster.path import Path

pytestmark = pytest.mark.kernels


@st.composite
def polygons(draw, size=24):
    """Polygons of 3 to 7 vertices, possibly self-crossing."""
    n = draw(st.integers(3, 7))
    coord = st.floats(-4, size + 4)
    path = Path().move_to(draw(coord), draw(coord))
    for _ in range(n - 1):
        path.line_to(draw(coord), draw(coord))
    return path.close()


@st.composite
def simple_polygons(draw, size=24):
    """Polygons that do not cross themselves: vertices in angular order about
    a centre.  (Where a path overlaps itself, coverage is exact only where
    the scan converter detects the overlap, which an edge of the raster, the
    canvas's or a clip box's, can hide: goldens/README.md, "model").)"""
    cx, cy = draw(st.floats(0, size)), draw(st.floats(0, size))
    n = draw(st.integers(3, 7))
    angles = sorted(draw(st.lists(st.floats(0, 6.28), min_size=n, max_size=n, unique=True)))
    radii = draw(st.lists(st.floats(1, size), min_size=n, max_size=n))
    points = [(cx + r * np.cos(a), cy + r * np.sin(a)) for a, r in zip(angles, radii)]
    path = Path().move_to(*points[0])
    for p in points[1:]:
        path.line_to(*p)
    return path.close()


# ------------------------------------------------------------------------ clips
@settings(deadline=None, max_examples=40)
@given(clip=polygons(), rule=st.sampled_from(["nonzero", "evenodd"]))
def test_canvas_wide_fill_under_a_clip_is_the_clip_path_filled(clip, rule):
    a = br.Canvas(24, 24, "white")
    a.clip(clip, fill_rule=rule)
    a.fill(Path.rect(-10, -10, 50, 50), "#2050a0c0")
    b = br.Canvas(24, 24, "white").fill(clip, "#2050a0c0", fill_rule=rule)
    assert np.array_equal(a.to_array(), b.to_array())


@settings(deadline=None, max_examples=40)
@given(first=simple_polygons(), second=simple_polygons(), shape=simple_polygons(),
       rules=st.tuples(st.sampled_from(["nonzero", "evenodd"]),
                       st.sampled_from(["nonzero", "evenodd"])))
def test_nested_clips_multiply_exact_coverage(first, second, shape, rules):
    canvas = br.Canvas(24, 24)
    canvas.clip(first, fill_rule=rules[0])
    canvas.clip(second, fill_rule=rules[1])
    canvas.fill(shape, "white")
    got = canvas.to_premultiplied()[..., 3].astype(float)
    want = (br.coverage_mask(first, 24, 24, rules[0]) * br.coverage_mask(second, 24, 24, rules[1])
            * br.coverage_mask(shape, 24, 24) * 255.0)
    # three 8-bit roundings of products (the kernels') against the float product
    assert np.abs(got - want).max() <= 1.5


def test_aliased_clip_covers_whole_pixels():
    canvas = br.Canvas(16, 16)
    canvas.clip(Path.circle(8, 8, 5.3), antialias=False)
    canvas.fill(Path.rect(0, 0, 16, 16), "black")
    alpha = canvas.to_premultiplied()[..., 3]
    assert set(np.unique(alpha)) == {0, 255}
    assert alpha[8, 8] == 255 and alpha[0, 0] == 0


def test_saved_restores_the_clip_and_clips_nest():
    canvas = br.Canvas(20, 10)
    with canvas.saved():
        canvas.clip(Path.rect(0, 0, 10, 10))
        with canvas.saved():
            canvas.clip(Path.rect(5, 0, 10, 10))
            canvas.fill(Path.rect(0, 0, 20, 2), "red")       # x 5..10 only
        canvas.fill(Path.rect(0, 4, 20, 2), "red")           # x 0..10
    canvas.fill(Path.rect(0, 8, 20, 2), "red")               # everywhere
    alpha = canvas.to_premultiplied()[..., 3]
    assert list(alpha[0, [4, 5, 9, 10]]) == [0, 255, 255, 0]
    assert list(alpha[4, [0, 9, 10]]) == [255, 255, 0]
    assert alpha[8].min() == 255
    assert canvas._clip is None


def test_saved_restores_after_an_exception():
    canvas = br.Canvas(8, 8)
    with pytest.raises(RuntimeError):
        with canvas.saved():
            canvas.clip(Path.rect(0, 0, 2, 2))
            raise RuntimeError
    assert canvas._clip is None


def test_empty_clip_draws_nothing():
    canvas = br.Canvas(8, 8)
    canvas.clip(Path.rect(20, 20, 4, 4))            # off the canvas
    canvas.fill(Path.rect(0, 0, 8, 8), "red")
    canvas.stroke(Path.rect(1, 1, 6, 6), "red", width=2)
    with canvas.layer(opacity=0.5):
        canvas.fill(Path.rect(0, 0, 8, 8), "blue")
    assert not canvas.to_array().any()


def test_path_under_no_clip_run_is_not_scan_converted(monkeypatch):
    """In the clip's box but outside its area: the fused kernel returns before
    the scan conversion (its NOTHING code), and nothing changes."""
    codes = []
    real = layers._k.fill_paint

    def spy(*args):
        result = real(*args)
        codes.append(result[0])
        return result
    monkeypatch.setattr(layers._k, "fill_paint", spy)
    canvas = br.Canvas(64, 64)
    canvas.clip(Path.from_svg("M 0 0 H 64 V 64 H 0 Z M 10 10 H 54 V 54 H 10 Z"),
                fill_rule="evenodd")                 # a frame: its hole is in its box
    canvas.fill(Path.circle(32, 32, 5), "red")      # in the hole
    canvas.fill(Path.circle(5, 5, 3), "red")        # on the frame
    assert codes == [layers._k.NOTHING, layers._k.PAINTED]
    assert not canvas.to_array()[20:44, 20:44].any()


def test_clip_memory_is_bounded_by_its_box_not_the_canvas():
    br.Canvas(8, 8).clip(Path.circle(4, 4, 3))  # compile first
    canvas = br.Canvas(8192, 8192)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    canvas.clip(Path.circle(4000, 4000, 30))
    canvas.fill(Path.rect(-100, -100, 9000, 9000), "red")  # a canvas-wide path
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert (after - before) * 1024 < 16 * 2**20  # ru_maxrss is in KiB
    assert canvas._clip.pos.shape[0] < 61 * 8   # runs: a few per row of the circle
    assert tuple(canvas.to_premultiplied()[4000, 4000]) == (255, 0, 0, 255)


def test_clipped_stroke_is_the_stroke_inside_the_clip():
    path = Path.circle(16, 16, 10)
    options = dict(width=3, dash=[5, 2], transform=(1.2, 0.3, 0, 0.9, -2, 1))
    whole = br.Canvas(32, 32, "white").stroke(path, "#a02080", **options).to_array()
    clipped = br.Canvas(32, 32, "white")
    clipped.clip(Path.rect(8, 4, 16, 20))
    clipped.stroke(path, "#a02080", **options)
    assert np.array_equal(clipped.to_array()[4:24, 8:24], whole[4:24, 8:24])
    assert (clipped.to_array()[:, :8] == 255).all()


# ----------------------------------------------------------------------- layers
def test_layer_opacity_composites_the_group_once():
    """Overlapping opaque shapes in a half-opaque group show no double-dark overlap."""
    canvas = br.Canvas(30, 10, "white")
    with canvas.layer(opacity=0.5):
        canvas.fill(Path.rect(0, 0, 20, 10), "#ff0000")
        canvas.fill(Path.rect(10, 0, 20, 10), "#ff0000")
    row = canvas.to_array()[5]
    # Skia's sprite blitter: white x (256 - 255 x 129 / 256) / 256 = 126 (skia-python too)
    assert (row == row[0]).all() and tuple(row[0]) == (255, 126, 126, 255)


def test_layer_without_effect_is_the_drawing_itself():
    path = Path.circle(12.3, 11.8, 8.4)
    a = br.Canvas(24, 24, "#336699").fill(path, "#ff800080")
    b = br.Canvas(24, 24, "#336699")
    with b.layer():
        b.fill(path, "#ff800080")
    assert np.abs(a.to_array().astype(int) - b.to_array().astype(int)).max() <= 1


def test_layer_blend_mode_blends_the_group_not_its_shapes():
    canvas = br.Canvas(10, 10, "#808080")
    with canvas.layer(blend="multiply"):
        canvas.fill(Path.rect(0, 0, 10, 10), "#ff0000")
        canvas.fill(Path.rect(0, 0, 10, 10), "#00ff00")  # normal inside: covers the red
    assert tuple(canvas.to_array()[5, 5]) == (0, 128, 0, 255)


def test_clip_inside_a_layer_ends_with_it_and_the_outer_clip_applies_once():
    canvas = br.Canvas(20, 20)
    canvas.clip(Path.circle(10, 10, 6.4))
    with canvas.layer():
        canvas.clip(Path.rect(0, 0, 10, 20))
        canvas.fill(Path.rect(0, 0, 20, 20), "white")
    assert canvas._clip.box[2] > 10       # the outer clip again
    direct = br.Canvas(20, 20)
    direct.clip(Path.circle(10, 10, 6.4))
    direct.clip(Path.rect(0, 0, 10, 20))
    direct.fill(Path.rect(0, 0, 20, 20), "white")
    assert np.abs(canvas.to_premultiplied().astype(int)
                  - direct.to_premultiplied().astype(int)).max() <= 1


def test_layer_dropped_when_its_block_raises():
    canvas = br.Canvas(8, 8)
    canvas.clip(Path.rect(0, 0, 4, 4))
    clip = canvas._clip
    with pytest.raises(KeyError):
        with canvas.layer(opacity=0.5):
            canvas.fill(Path.rect(0, 0, 8, 8), "red")
            raise KeyError
    assert canvas._layers == () and canvas._clip is clip
    assert not canvas.to_array().any()


def test_nested_layers_multiply_their_opacities():
    canvas = br.Canvas(4, 4)
    with canvas.layer(opacity=0.5):
        with canvas.layer(opacity=0.5):
            canvas.fill(Path.rect(0, 0, 4, 4), "white")
    assert abs(int(canvas.to_premultiplied()[0, 0, 3]) - 64) <= 1


def test_layer_memory_follows_what_is_drawn():
    br.Canvas(8, 8).fill(Path.circle(4, 4, 3), "red", blend="screen")  # compile first
    canvas = br.Canvas(8192, 8192)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with canvas.layer(opacity=0.5):
        canvas.fill(Path.circle(4000, 4000, 30), "red")
        canvas.fill(Path.circle(4100, 4050, 30), "red")
        assert canvas._layers[-1].pixels.size < 400 * 400
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert (after - before) * 1024 < 16 * 2**20
    assert tuple(canvas.to_premultiplied()[4000, 4000]) == (128, 0, 0, 128)


# ------------------------------------------------------------------------ masks
def test_path_mask_is_its_coverage():
    mask = Path.circle(10, 10, 6.3)
    canvas = br.Canvas(20, 20)
    with canvas.layer(mask=mask):
        canvas.fill(Path.rect(0, 0, 20, 20), "white")
    got = canvas.to_premultiplied()[..., 3].astype(float)
    assert np.abs(got - br.coverage_mask(mask, 20, 20) * 255).max() <= 1


@pytest.mark.parametrize("mode", ["luminance", "alpha"])
def test_canvas_mask_by_luminance_or_alpha(mode):
    mask = br.Canvas(4, 1)
    for x, color in enumerate(["#ffffff", "#ff000080", "#00ff00", "#00000000"]):
        mask.fill(Path.rect(x, 0, 1, 1), color)
    canvas = br.Canvas(4, 1)
    with canvas.layer(mask=mask, mask_mode=mode):
        canvas.fill(Path.rect(0, 0, 4, 1), "white")
    alpha = canvas.to_premultiplied()[0, :, 3].astype(int)
    premul = mask.to_premultiplied()[0].astype(float)
    lum = premul[:, :3] @ np.array([0.2126, 0.7152, 0.0722])
    want = premul[:, 3] if mode == "alpha" else lum
    assert np.abs(alpha - want).max() <= 1


def test_mask_arguments_are_checked():
    canvas = br.Canvas(4, 4)
    with pytest.raises(ValueError, match="mask_mode"):
        with canvas.layer(mask=br.Canvas(4, 4), mask_mode="lum"):
            pass
    with pytest.raises(TypeError, match="Canvas.layer: mask"):
        with canvas.layer(mask="circle"):
            pass
    for bad in (1.5, -0.1, float("nan")):
        with pytest.raises(ValueError, match="opacity"):
            with canvas.layer(opacity=bad):
                pass
    with pytest.raises(TypeError, match="opacity"):
        with canvas.layer(opacity="half"):
            pass


# ------------------------------------------------------------ from_array, PNG
def test_from_array_round_trips_straight_rgba():
    canvas = br.Canvas(16, 16, "#20406080").fill(Path.circle(8, 8, 5.5), "#ff800040")
    again = br.Canvas.from_array(canvas.to_array())
    assert np.array_equal(again.to_premultiplied(), canvas.to_premultiplied())


def test_from_array_draws_in_place_on_premultiplied_rgba():
    pixels = np.zeros((8, 8, 4), dtype=np.uint8)
    canvas = br.Canvas.from_array(pixels, premultiplied=True)
    canvas.fill(Path.rect(0, 0, 4, 8), "red")
    assert tuple(pixels[3, 3]) == (255, 0, 0, 255) and tuple(pixels[3, 5]) == (0, 0, 0, 0)


def test_from_array_accepts_rgb_and_floats():
    rgb = np.full((2, 3, 3), 0.5)
    canvas = br.Canvas.from_array(rgb)
    assert canvas.width == 3 and canvas.height == 2
    assert tuple(canvas.to_array()[0, 0]) == (128, 128, 128, 255)


@pytest.mark.parametrize("array, message", [
    ([[0, 0, 0, 0]], "numpy array"),
    (np.zeros((4, 4)), "(H, W, 4) or (H, W, 3)"),
    (np.zeros((4, 4, 2)), "(H, W, 4) or (H, W, 3)"),
    (np.full((2, 2, 4), 1.5), "0..1"),
    (np.full((2, 2, 4), np.nan), "0..1"),
    (np.zeros((2, 2, 4), dtype=np.int32), "uint8 or float"),
    (np.zeros((0, 4, 4), dtype=np.uint8), "height"),
])
def test_from_array_refuses_bad_input(array, message):
    with pytest.raises((TypeError, ValueError), match=re.escape(message)):
        br.Canvas.from_array(array)


def test_from_array_refuses_an_invalid_premultiplied_array():
    pixels = np.zeros((2, 2, 4), dtype=np.uint8)
    pixels[0, 0] = (200, 0, 0, 100)
    with pytest.raises(ValueError, match="exceeds its alpha"):
        br.Canvas.from_array(pixels, premultiplied=True)


def test_repr_png_is_the_image():
    import io

    from PIL import Image
    canvas = br.Canvas(12, 7, "#ff000080").fill(Path.circle(6, 3, 2), "blue")
    image = Image.open(io.BytesIO(canvas._repr_png_()))
    assert image.size == (12, 7)
    assert np.array_equal(np.asarray(image.convert("RGBA")), canvas.to_array())
