"""Stroke geometry: Path.stroked and Canvas.stroke against closed forms.

The outline's nonzero region (computed by the oracle's face/winding code,
independently of the rasterizer) is compared with the exact stroke region
(shapely buffers of the centre line, or closed-form areas): the symmetric
difference must be within the tolerance times the boundary length.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
import shapely
import shapely.ops

import bezraster as br
from oracle import faces_and_windings

pytestmark = pytest.mark.kernels

TOL = 0.01


def region(path: br.Path) -> shapely.Geometry:
    """The nonzero region of a path made of line contours (an outline)."""
    rings = []
    pts = path.points
    i = 0
    ring = []
    for verb in path.verbs.tolist():
        if verb == 0:
            ring = [pts[i]]
            i += 1
        elif verb == 1:
            ring.append(pts[i])
            i += 1
        elif verb == 255:
            rings.append(np.array(ring))
    if not rings:
        return shapely.Polygon()
    faces, windings = faces_and_windings(rings)
    return shapely.unary_union([f for f, w in zip(faces, windings) if w != 0])


def assert_same_region(got: shapely.Geometry, want: shapely.Geometry, tol: float = TOL):
    """Symmetric difference within tol per unit of boundary (both sides)."""
    diff = shapely.symmetric_difference(got, want).area
    allowed = 2.0 * tol * (want.length + got.length) + 1e-9
    assert diff <= allowed, f"symmetric difference {diff:.4g} > {allowed:.4g}"


def line(*points) -> br.Path:
    path = br.Path().move_to(*points[0])
    for p in points[1:]:
        path.line_to(*p)
    return path


@pytest.mark.parametrize("cap, style", [("butt", "flat"), ("square", "square"),
                                        ("round", "round")])
def test_segment_caps_match_buffers(cap, style):
    seg = line((3.0, 4.0), (40.0, 17.5))
    want = shapely.LineString([(3.0, 4.0), (40.0, 17.5)]).buffer(
        2.5, cap_style=style, quad_segs=256)
    assert_same_region(region(seg.stroked(5.0, cap=cap)), want)


def test_segment_areas_closed_form():
    length = math.hypot(37.0, 13.5)
    seg = line((3.0, 4.0), (40.0, 17.5))
    assert region(seg.stroked(6.0, cap="butt")).area == pytest.approx(6.0 * length, rel=1e-9)
    assert region(seg.stroked(6.0, cap="square")).area == pytest.approx(6.0 * (length + 6.0),
                                                                      rel=1e-9)
    assert region(seg.stroked(6.0, cap="round")).area == pytest.approx(
        6.0 * length + math.pi * 9.0, rel=2e-3)


@pytest.mark.parametrize("join, style", [("round", "round"), ("bevel", "bevel"),
                                         ("miter", "mitre")])
def test_polyline_joins_match_buffers(join, style):
    pts = [(5.0, 5.0), (30.0, 8.0), (18.0, 30.0), (45.0, 40.0), (46.0, 10.0)]
    want = shapely.LineString(pts).buffer(3.0, join_style=style, cap_style="flat",
                                          mitre_limit=10.0, quad_segs=256)
    assert_same_region(region(line(*pts).stroked(6.0, join=join, miter_limit=10.0)), want)


def test_miter_limit_boundary():
    # A corner of interior angle alpha has miter ratio 1 / sin(alpha / 2).
    alpha = math.radians(40.0)
    ratio = 1.0 / math.sin(alpha / 2.0)
    pts = [(0.0, 0.0), (50.0, 0.0), (50.0 - 50.0 * math.cos(alpha), 50.0 * math.sin(alpha))]
    path = line(*pts)
    above = region(path.stroked(4.0, miter_limit=ratio * 1.001)).area
    below = region(path.stroked(4.0, miter_limit=ratio * 0.999)).area
    bevel = region(path.stroked(4.0, join="bevel")).area
    tip = 2.0 * 2.0 * ratio  # tip distance from the vertex is r * ratio
    # The miter adds the triangle between the bevel and the tip.
    extra = 0.5 * (2 * 2.0 * math.cos(alpha / 2)) * (tip / 2 - 2.0 * math.sin(alpha / 2))
    assert below == pytest.approx(bevel, abs=1e-9)
    assert above - bevel == pytest.approx(extra, rel=1e-6)


def test_closed_circle_is_an_annulus():
    path = br.Path.circle(0.0, 0.0, 20.0)
    got = region(path.stroked(4.0, tolerance=TOL))
    # Path.circle is four cubics, 0.027% off a circle: compare with the
    # stroke of a fine polygon of that same curve.
    fine = _fine_outline(path)
    want = shapely.Polygon(fine).buffer(2.0, quad_segs=256).difference(
        shapely.Polygon(fine).buffer(-2.0, quad_segs=256))
    assert_same_region(got, want)
    assert got.area == pytest.approx(4.0 * math.pi * 20.0 * 2.0, rel=2e-3)


def _fine_outline(path: br.Path) -> list:
    pts = []
    for contour in path.contours():
        for verb, ctrl in contour.segments:
            pts.extend(br.Bezier(ctrl).points(np.linspace(0, 1, 400, endpoint=False)).tolist())
    return pts


def test_closed_contour_joins_at_start():
    square = br.Path.rect(10.0, 10.0, 30.0, 20.0)
    got = region(square.stroked(4.0, join="miter"))
    want = shapely.box(8.0, 8.0, 42.0, 32.0).difference(shapely.box(12.0, 12.0, 38.0, 28.0))
    assert_same_region(got, want, tol=1e-9)


def test_thick_stroke_on_tight_curve_has_no_holes():
    loop = br.Path.from_svg("M 10 60 C 130 0 -10 0 110 60")
    width = 30.0
    got = region(loop.stroked(width, join="round"))
    centre = shapely.LineString(br.Bezier([(10, 60), (130, 0), (-10, 0), (110, 60)]).points(
        np.linspace(0, 1, 4000)))
    want = centre.buffer(width / 2, cap_style="flat", quad_segs=256)
    assert_same_region(got, want)
    assert isinstance(got, shapely.Polygon) and len(got.interiors) == len(
        shapely.Polygon(want).interiors)


@pytest.mark.parametrize("cap, area", [("butt", 0.0), ("round", math.pi * 16.0),
                                       ("square", 64.0)])
def test_zero_length_subpaths(cap, area):
    # Arcs are polygons with chords within TOL inside the circle: the area
    # lost is less than perimeter * TOL.
    for path in (br.Path().move_to(10, 10).line_to(10, 10),
                 br.Path().move_to(10, 10).close(),
                 br.Path().move_to(10, 10).cubic_to(10, 10, 10, 10, 10, 10)):
        got = region(path.stroked(8.0, cap=cap)).area
        assert area - 2 * math.pi * 4.0 * TOL <= got <= area + 1e-9
    # A lone move draws nothing whatever the cap.
    assert br.Path().move_to(10, 10).stroked(8.0, cap=cap).verbs.size == 0


def test_collinear_controls_beyond_ends_turn_round():
    path = br.Path.from_svg("M 40 40 C 10 40 110 40 80 40")
    got = region(path.stroked(8.0))
    # The curve runs from x = 40 back to its extreme near 29.5, then to the
    # far extreme near 90.5, and back to 80: the stroke is a capsule-like
    # band from the extremes, round where the curve turns.
    xs = br.Bezier([(40, 40), (10, 40), (110, 40), (80, 40)]).points(np.linspace(0, 1, 20001))[:, 0]
    lo, hi = xs.min(), xs.max()
    want = shapely.LineString([(lo, 40), (hi, 40)]).buffer(4.0, quad_segs=256)
    assert_same_region(got, want)


def dash_lengths(path: br.Path) -> list[float]:
    """On-lengths of a dashed straight stroke of width 2, butt caps."""
    return [region(br.Path.from_arrays(*_contour(path, i))).area / 2.0
            for i in range(int(np.count_nonzero(path.verbs == 0)))]


def _contour(path, i):
    verbs = path.verbs
    starts = np.flatnonzero(verbs == 0).tolist() + [verbs.size]
    v = verbs[starts[i]:starts[i + 1]]
    point_index = np.cumsum([0] + [1 if x in (0, 1) else 0 for x in verbs.tolist()])
    return v, path.points[point_index[starts[i]]:point_index[starts[i + 1]]]


def test_dashes_follow_the_pattern():
    seg = line((0.0, 0.0), (100.0, 0.0))
    assert dash_lengths(seg.stroked(2.0, dash=[10, 5])) == pytest.approx([10.0] * 7)
    # Odd patterns repeat: [10, 5, 3] is [10, 5, 3, 10, 5, 3].
    lengths = dash_lengths(seg.stroked(2.0, dash=[10, 5, 3]))
    assert lengths == pytest.approx([10, 3, 5, 10, 3, 5, 10, 3])
    # The offset wraps, both ways.
    a = dash_lengths(seg.stroked(2.0, dash=[10, 5], dash_offset=4))
    assert a == pytest.approx([6.0] + [10.0] * 6)
    assert dash_lengths(seg.stroked(2.0, dash=[10, 5], dash_offset=4 + 15 * 3)) == \
        pytest.approx(a)
    assert dash_lengths(seg.stroked(2.0, dash=[10, 5], dash_offset=4 - 15)) == pytest.approx(a)


def test_dashes_continue_across_segments_and_close():
    # A 40 x 40 square, perimeter 160, dash 30 on 10 off, offset -150
    # (phase 10): on at 0..20, 30..60, 70..100, 110..140 and 150..160, and
    # that last one runs on into the first through the closing corner.
    square = br.Path.rect(0.0, 0.0, 40.0, 40.0)
    dashed = square.stroked(2.0, dash=[30, 10], dash_offset=-150, cap="butt", join="bevel")
    assert int(np.count_nonzero(dashed.verbs == 0)) == 4
    centre = shapely.LineString([(0, 0), (40, 0), (40, 40), (0, 40), (0, 0)])
    pieces = [shapely.ops.substring(centre, a, a + 30) for a in (30, 70, 110)]
    pieces.append(shapely.LineString([(0, 10), (0, 0), (20, 0)]))
    want = shapely.unary_union([p.buffer(1.0, cap_style="flat", join_style="bevel")
                                for p in pieces])
    assert_same_region(region(dashed), want, tol=1e-9)


@pytest.mark.parametrize("width", [1.0, 4.0])
def test_a_last_dash_running_into_the_first_keeps_to_its_buffer(width):
    """A closed contour whose last dash runs on into the first copies the
    first dash's points: nearly the whole flattened circle once more.  The
    dash buffer once held only one copy (an out-of-bounds write under JIT,
    IndexError without it).  Away from the gap the stroke is the undashed one."""
    circle = br.Path.circle(24, 24, 16)
    length = 2 * math.pi * 16
    dashed = br.Canvas(48, 48).stroke(circle, "black", width=width,
                                      dash=[length - 1.0, 0.5]).to_array()[..., 3]
    whole = br.Canvas(48, 48).stroke(circle, "black", width=width).to_array()[..., 3]
    assert dashed.sum() < whole.sum()  # the gap is there
    assert np.array_equal(dashed[:, :20], whole[:, :20])  # the gap is at the right (x = 40)


def test_zero_length_dashes_are_dots():
    seg = line((0.0, 0.0), (100.0, 0.0))
    dots = seg.stroked(4.0, dash=[0, 10], cap="round")
    # Dots at 0, 10, ..., 90: the pattern is "on" at 100 only after the
    # path has ended (Skia draws the same ten).
    assert int(np.count_nonzero(dots.verbs == 0)) == 10
    assert region(dots).area == pytest.approx(10 * math.pi * 4.0, abs=10 * 2 * math.pi * 2 * TOL)
    assert seg.stroked(4.0, dash=[0, 10], cap="butt").verbs.size == 0


@pytest.mark.parametrize("kwargs, message", [
    ({"width": -1}, "width"), ({"width": math.nan}, "width"), ({"width": "3"}, "width='3' is not a number"),
    ({"join": "mitre"}, "join"), ({"cap": "flat"}, "cap"), ({"miter_limit": 0.5}, "miter_limit"),
    ({"dash": [5, -1]}, "dash[1]"), ({"dash": [0, 0]}, "no length"), ({"dash": "5 5"}, "dash"),
    ({"dash": [5, math.inf]}, "dash[1]"), ({"dash_offset": math.nan}, "dash_offset"),
])
def test_bad_style_is_refused_by_name(kwargs, message):
    canvas = br.Canvas(20, 20)
    before = canvas.to_array().copy()
    path = line((1, 1), (15, 15))
    with pytest.raises((ValueError, TypeError), match=message.replace("[", r"\[")):
        canvas.stroke(path, "black", **kwargs)
    with pytest.raises((ValueError, TypeError), match=message.replace("[", r"\[")):
        path.stroked(**{"width": 1.0, **kwargs})
    assert np.array_equal(canvas.to_array(), before)


def test_tiny_dash_pattern_is_refused_quickly():
    path = line((0, 0), (1000, 0))
    canvas = br.Canvas(64, 64)
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="dashes"):
        canvas.stroke(path, "black", width=2, dash=[1e-9, 1e-9])
    assert time.perf_counter() - t0 < 1.0
    assert canvas.to_array().max() == 0


def test_bad_points_and_transforms_are_refused():
    canvas = br.Canvas(32, 32)
    with pytest.raises(ValueError, match="transform"):
        canvas.stroke(line((0, 0), (5, 5)), "black", transform=(1, 0, 0, math.nan, 0, 0))
    with pytest.raises(ValueError, match="range"):
        canvas.stroke(line((0, 0), (5, 5)), "black", transform=(1e300, 0, 0, 1e300, 0, 0))
    with pytest.raises(TypeError, match="Canvas.stroke"):
        canvas.stroke("M 0 0 L 5 5", "black")
    # A singular transform has no area: nothing drawn, no error.
    canvas.stroke(line((0, 0), (5, 5)), "black", width=3, transform=(1, 0, 0, 0, 0, 0))
    assert canvas.to_array().max() == 0


def coverage(canvas: br.Canvas) -> np.ndarray:
    return canvas.to_array()[..., 3].astype(float) / 255.0


def test_hairlines_cover_one_pixel_per_column():
    canvas = br.Canvas(64, 16)
    canvas.stroke(line((4.0, 8.5), (60.0, 8.5)), "black", width=0)
    cov = coverage(canvas)
    assert np.allclose(cov[8, 4:60], 1.0) and cov.sum() == pytest.approx(56.0, abs=0.02)
    # A steep-ish hairline puts one pixel's worth in every column (x-major).
    canvas = br.Canvas(64, 64)
    canvas.stroke(line((2.0, 10.0), (62.0, 40.0)), "black", width=0)
    per_column = coverage(canvas)[:, 2:62].sum(axis=0)
    assert np.allclose(per_column, 1.0, atol=2.5 / 255)


def test_thin_strokes_are_hairlines_with_alpha_scaled():
    canvas = br.Canvas(64, 16)
    canvas.stroke(line((4.0, 8.5), (60.0, 8.5)), "black", width=0.5)
    assert canvas.to_array()[8, 10, 3] == round(0.5 * 255)
    # Through a transform, the device width decides.
    canvas = br.Canvas(64, 16)
    canvas.stroke(line((2.0, 4.25), (30.0, 4.25)), "black", width=0.25, transform=(2, 0, 0, 2, 0, 0))
    assert canvas.to_array()[8, 10, 3] == round(0.5 * 255)


def test_transformed_pen_is_transformed():
    # A circle of radius 10, pen 2, under scale (3, 1.5): an elliptic ring
    # whose area is 3 * 1.5 times the annulus.
    m = (3.0, 0.0, 0.0, 1.5, 64.0, 32.0)
    canvas = br.Canvas(128, 64)
    canvas.stroke(br.Path.circle(0, 0, 10), "black", width=2, transform=m)
    assert coverage(canvas).sum() == pytest.approx(4.5 * 4 * math.pi * 10 * 1, rel=2e-3)
    # The same as filling the user-space outline mapped to the device.
    other = br.Canvas(128, 64)
    other.fill(br.Path.circle(0, 0, 10).stroked(2, tolerance=TOL / 3).transformed(m), "black")
    assert np.abs(coverage(canvas) - coverage(other)).max() <= 2.5 / 255


def test_stroke_matches_fill_of_its_outline():
    path = br.Path.from_svg("M 10 50 C 20 0 60 0 70 50 S 120 100 120 20")
    a = br.Canvas(130, 70)
    a.stroke(path, (0.2, 0.4, 0.8, 0.7), width=7, join="round", cap="square")
    b = br.Canvas(130, 70)
    b.fill(path.stroked(7, join="round", cap="square"), (0.2, 0.4, 0.8, 0.7))
    assert np.array_equal(a.to_array(), b.to_array())


def test_off_canvas_and_huge_strokes_cost_little():
    canvas = br.Canvas(64, 64)
    t0 = time.perf_counter()
    huge = br.Path.from_svg("M -1e12 -1e12 C 1e12 -1e12 -1e12 1e12 1e12 1e12")
    canvas.stroke(huge, "black", width=5)
    canvas.stroke(br.Path.circle(32, 32, 1e9), "black", width=10)
    assert time.perf_counter() - t0 < 1.0


@pytest.mark.parametrize("cap", ["round", "square"])
def test_a_dot_inside_another_stroke_unites_with_it(cap):
    """Every piece of an outline is wound the same way, dots (zero-length
    subpaths, cusps) included: where one lies inside another subpath's stroke
    the union is solid, with no hole where windings of opposite sign cancel."""
    path = br.Path().move_to(5, 10).line_to(35, 10).move_to(20, 10.5).line_to(20, 10.5)
    alpha = br.Canvas(40, 20).stroke(path, "black", width=6, cap=cap).to_premultiplied()[..., 3]
    assert (alpha[8:13, 17:24] == 255).all()


def test_the_free_outline_is_path_stroked():
    """stroke.outline(path, style) takes a display.StrokeStyle and returns the
    arrays Path.stroked wraps; both name their caller in a refusal."""
    from bezraster.display import StrokeStyle
    from bezraster.stroke import outline
    path = br.Path.circle(20, 20, 10).move_to(0, 0).line_to(30, 5)
    style = StrokeStyle(3, join="round", cap="square", dash=[4, 2, 1])
    verbs, points = outline(path, style, tolerance=0.05)
    stroked = path.stroked(3, join="round", cap="square", dash=[4, 2, 1], tolerance=0.05)
    assert verbs.dtype == np.uint8 and len(verbs) > 10
    assert np.array_equal(verbs, stroked.verbs) and np.array_equal(points, stroked.points)
    assert outline(path, StrokeStyle(0))[0].size == 0  # a hairline has no area
    with pytest.raises(ValueError, match="^Path.stroked: join"):
        path.stroked(2, join="mitre")
    with pytest.raises(ValueError, match="^StrokeStyle: join"):
        StrokeStyle(2, join="mitre")
    far = br.Path().move_to(10, 10).cubic_to(1e12, 0, 0, 1e12, 50, 50)
    with pytest.raises(ValueError, match="^stroke.outline: the stroke's"):
        outline(far, StrokeStyle(1))
