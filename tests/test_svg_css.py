"""The SVG reader's CSS, colours, units and display list, rule by rule.

The pictures are checked in test_svg_conformance.py; here the values the
reader computes are checked directly: the colour policy against
bezraster.color (one colour for one string), the cascade's order, lengths,
and the display list of what this Canvas may not draw yet (gradients,
clips, masks, blend modes), so that the wiring to the paint API is tested
before the paint API is there.
"""

from __future__ import annotations

import math
import warnings

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bezraster.color import parse_color
from bezraster.svg import (ClipPath, LinearGradientPaint, Mask, RadialGradientPaint, SVGGroup,
                           SVGShape, UnsupportedSVGWarning, parse_svg)
from bezraster.svg.colors import CURRENT, css_color
from bezraster.svg.markers import vertices
from bezraster.svg.units import Viewport, font_size_px, length_px

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def items(body: str, attrs: str = 'width="100" height="100"'):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnsupportedSVGWarning)
        return parse_svg(f"<svg {NS} {attrs}>{body}</svg>").items


def only_shape(body: str, **kw) -> SVGShape:
    (shape,) = [s for s in items(body, **kw) if isinstance(s, SVGShape)]
    return shape


# ------------------------------------------------------------------ colours

component = st.integers(-400, 700)


@settings(deadline=None, max_examples=200)
@given(component, component, component)
def test_css4_rgb_syntax_follows_the_canvas_colour_policy(r, g, b):
    """bezraster.color reads "rgb(r,g,b)" (Pillow, clamped); CSS 4's
    "rgb(r g b)" goes through tinycss2: one colour for both."""
    assert css_color(f"rgb({r} {g} {b})") == parse_color(f"rgb({r},{g},{b})")
    assert css_color(f"rgb({r},{g},{b})") == parse_color(f"rgb({r},{g},{b})")


@settings(deadline=None, max_examples=200)
@given(st.integers(-720, 720), st.integers(-50, 250), st.integers(-50, 250))
def test_css4_hsl_syntax_follows_the_canvas_colour_policy(h, s, l):
    ours = css_color(f"hsl({h} {s}% {l}% / 1)")
    canvas = parse_color(f"hsl({h},{s}%,{l}%)")
    assert max(abs(a - b) for a, b in zip(ours, canvas)) <= 1 / 255 + 1e-9


@pytest.mark.parametrize("text,rgba", [
    ("rgba(0, 0, 255, 0.5)", (0, 0, 1, 0.5)),        # CSS alpha in 0..1, not Pillow's 0..255
    ("rgba(0, 0, 255, 1)", (0, 0, 1, 1)),
    ("hsla(240, 100%, 50%, 25%)", (0, 0, 1, 0.25)),
    ("rgb(0 0 255 / 50%)", (0, 0, 1, 0.5)),
    ("transparent", (0, 0, 0, 0)),
    ("hwb(240 0% 0%)", (0, 0, 1, 1)),
    ("rgb(0 0 255 / 7)", (0, 0, 1, 1)),              # alpha clamped too
])
def test_css4_colours(text, rgba):
    assert css_color(text) == pytest.approx(rgba)


def test_not_colours():
    for text in ("bogus", "#12", "rgb(1, 2)", "lab(50 20 30)", "url(#a)"):
        assert css_color(text) is None, text
    assert css_color(" CurrentColor ") == CURRENT


# ------------------------------------------------------------------ units

@pytest.mark.parametrize("text,px", [("1in", 96), ("2.54cm", 96), ("25.4mm", 96), ("72pt", 96),
                                     ("6pc", 96), ("101.6q", 96), ("2em", 20), ("2ex", 10),
                                     ("50%", 25), (" 7 ", 7), ("1e1", 10)])
def test_lengths(text, px):
    assert length_px(text, 10.0, Viewport(50, 200), "x") == pytest.approx(px)


def test_percentages_by_axis():
    vp = Viewport(30, 40)
    assert length_px("10%", viewport=vp, axis="x") == pytest.approx(3)
    assert length_px("10%", viewport=vp, axis="y") == pytest.approx(4)
    assert length_px("10%", viewport=vp, axis="d") == pytest.approx(0.1 * math.sqrt(1250))


def test_font_sizes():
    assert font_size_px("150%", 10) == 15 and font_size_px("larger", 10) == 12
    assert font_size_px("x-large", 10) == 24 and font_size_px("-1px", 10) is None


# ------------------------------------------------------------------ cascade

def fill_of(body: str):
    return only_shape(body).fill


def test_cascade_order():
    green = (0.0, 128 / 255, 0.0, 1.0)
    rect = '<rect width="10" height="10" {}/>'
    assert fill_of('<style>rect { fill: green }</style>' + rect.format('fill="red"')) == green
    assert fill_of('<style>rect { fill: red }</style>'
                   + rect.format('style="fill: green"')) == green
    assert fill_of('<style>rect { fill: green !important }</style>'
                   + rect.format('style="fill: red"')) == green
    assert fill_of('<style>rect { fill: red !important }</style>'
                   + rect.format('style="fill: green !important"')) == green
    assert fill_of('<style>#a { fill: green } .b.c { fill: red }</style>'
                   + rect.format('id="a" class="b c"')) == green
    assert fill_of(rect.format('style="fill: green; fill: nonsense"')) == green
    assert fill_of(f'<g fill="green">{rect.format(chr(32) + "fill=" + chr(34) + "#zz" + chr(34))}'
                   '</g>') == green


def test_inheritance_and_keywords():
    shape = only_shape('<g stroke="blue" stroke-width="3" opacity="0.5"><rect width="10" '
                       'height="10" stroke-width="inherit" stroke="initial" opacity="inherit"/>'
                       '</g>')
    assert shape.stroke is None  # initial: none
    group = only_group = items('<g opacity="0.5"><rect width="10" height="10" '
                               'opacity="inherit"/><rect width="1" height="1"/></g>')[0]
    assert isinstance(only_group, SVGGroup) and group.opacity == 0.5
    assert group.items[0].fill[3] == 0.5  # opacity inherited explicitly, folded into the paint


def test_em_is_computed_where_declared():
    shape = only_shape('<g font-size="10" stroke-width="2em"><rect font-size="40" width="1em" '
                       'height="1" stroke="black"/></g>')
    assert shape.stroke_style["width"] == 20 and shape.path.bounds()[2] == 40


# ------------------------------------------------------------------ display list

STOPS = '<stop offset="0" stop-color="blue"/><stop offset="1" stop-color="red"/>'


def test_object_bounding_box_gradient_maps_the_unit_square_onto_the_box():
    paint = only_shape(f'<linearGradient id="g" x1="0.25">{STOPS}</linearGradient>'
                       '<rect x="10" y="20" width="40" height="10" fill="url(#g)"/>').fill
    assert isinstance(paint, LinearGradientPaint)
    assert paint.start == (0.25, 0.0) and paint.end == (1.0, 0.0)
    assert paint.transform == (40.0, 0.0, 0.0, 10.0, 10.0, 20.0)
    assert paint.stops == ((0.0, (0.0, 0.0, 1.0, 1.0)), (1.0, (1.0, 0.0, 0.0, 1.0)))


def test_radial_gradient_inherits_along_href_and_keeps_its_focus():
    paint = only_shape(f'<linearGradient id="a" gradientUnits="userSpaceOnUse" '
                       f'spreadMethod="repeat" gradientTransform="translate(1 2)">{STOPS}'
                       '</linearGradient><radialGradient id="b" href="#a" cx="20" r="10" '
                       'fx="25" fr="2"/><rect width="50" height="50" fill="url(#b)" '
                       'fill-opacity="0.5"/>').fill
    assert isinstance(paint, RadialGradientPaint)
    assert paint.center == (20.0, 50.0) and paint.radius == 10.0  # cy: 50% of 100
    assert paint.focal == (25.0, 50.0) and paint.focal_radius == 2.0
    assert paint.spread == "repeat" and paint.transform == (1.0, 0.0, 0.0, 1.0, 1.0, 2.0)
    assert [c[3] for _, c in paint.stops] == [0.5, 0.5]  # fill-opacity scales the stops


def test_clip_path_in_the_display_list():
    group, = items('<clipPath id="c" clipPathUnits="objectBoundingBox" clip-path="url(#d)">'
                   '<rect width="0.5" height="1" clip-rule="evenodd"/><circle r="1"/></clipPath>'
                   '<clipPath id="d"><rect width="5" height="5"/></clipPath>'
                   '<g transform="translate(3 4)"><rect x="10" y="10" width="20" height="40" '
                   'clip-path="url(#c)"/></g>')
    assert isinstance(group, SVGGroup) and isinstance(group.clip, ClipPath)
    first, second = group.clip.shapes
    assert first.fill_rule == "evenodd" and second.fill_rule == "nonzero"
    assert first.transform == (20.0, 0.0, 0.0, 40.0, 13.0, 14.0)  # box, then translate
    assert group.clip.clip.shapes[0].transform == (1.0, 0.0, 0.0, 1.0, 3.0, 4.0)


def test_mask_and_blend_in_the_display_list():
    group, = items('<mask id="m" style="mask-type: alpha"><rect width="5" height="5" '
                   'fill="white"/></mask><g style="mix-blend-mode: multiply; isolation: '
                   'isolate" mask="url(#m)"><rect width="10" height="10"/></g>')
    assert isinstance(group.mask, Mask) and group.mask.mode == "alpha"
    assert group.blend == "multiply" and group.isolate
    (region,) = group.mask.region.shapes
    assert region.path.bounds() == pytest.approx((-1.0, -1.0, 11.0, 11.0))  # -10%, 120%
    shape = only_shape('<rect width="10" height="10" style="mix-blend-mode: screen"/>')
    assert shape.blend == "screen"  # one shape, one paint: blend= on the fill itself


def test_paint_order_splits_a_shape():
    a, b = items('<rect width="10" height="10" fill="red" stroke="blue" paint-order="stroke"/>')
    assert a.stroke is not None and a.fill is None and b.fill is not None and b.stroke is None
    (c,) = items('<rect width="10" height="10" fill="red" stroke="blue" '
                 'paint-order="fill markers"/>')
    assert c.fill is not None and c.stroke is not None  # fill then stroke: one shape


# ------------------------------------------------------------------ markers

def test_marker_vertices_of_an_open_and_a_closed_subpath():
    from bezraster.path import parse_svg_path
    ends = []
    path = parse_svg_path("M 0 0 L 10 0 A 5 5 0 0 1 10 10 L 0 10 M 20 0 l 10 0 l 0 10 z",
                          command_ends=ends)
    got = [(round(x, 6), round(y, 6), round(a % 360, 6)) for x, y, a in vertices(path, ends)]
    assert got[:4] == [(0, 0, 0), (10, 0, 0), (10, 10, 180), (0, 10, 180)]  # the arc: one
    assert got[4:] == [(20, 0, 292.5), (30, 0, 45), (30, 10, 157.5), (20, 0, 292.5)]


@pytest.mark.parametrize("shape,bounds", [
    ("inset(10%)", (14, 22, 46, 54)),                     # 10% of 40 wide, of 40 tall
    ("inset(5px 10px)", (20, 23, 40, 53)),
    ("circle(10px at left top)", (0, 8, 20, 28)),
    ("circle(closest-side at 30px 10px) view-box", (20, 0, 40, 20)),
    ("ellipse(20% 10% at 50% 50%)", (22, 34, 38, 42)),
    ("polygon(evenodd, 0 0, 100% 0, 0 100%)", (10, 18, 50, 58)),
    ("path('M 0 0 L 5 5 L 0 5 Z')", (10, 18, 15, 23)),
])
def test_css_basic_shapes_in_their_reference_box(shape, bounds):
    group, = items(f'<rect x="10" y="18" width="40" height="40" style="clip-path: {shape}"/>')
    (clip,) = group.clip.shapes
    assert clip.path.bounds() == pytest.approx(bounds, abs=1e-9)
    assert clip.fill_rule == ("evenodd" if "evenodd" in shape else "nonzero")


def test_invalid_basic_shapes_are_dropped_declarations():
    for shape in ("circle(-5px)", "inset()", "polygon(1px)", "star(5)", "circle(1px) bogus-box"):
        (shape_item,) = items(f'<rect width="4" height="4" style="clip-path: {shape}"/>')
        assert isinstance(shape_item, SVGShape), shape  # no clip: as if not given
