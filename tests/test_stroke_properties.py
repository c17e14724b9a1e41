"""Property tests of strokes on generated paths, against independent exact regions.

The paths are random self-crossing polylines and cubic chains, stroked with
every join and cap, with and without dashes, at widths 0.1 to 40 (device px,
opaque black on a transparent canvas, so alpha is coverage). The truth is
tests/stroke_reference.py: shapely buffers for polylines, the SVG definition
(swept normals) for curves, Skia's hairline model (unit-height parallelograms)
for widths <= 1; each pixel's exact coverage is the area of the region in it.

Errors are in 1/255: the mean over the pixels the outline passes through
(exact coverage strictly inside (0, 1)) and the max over every pixel. The
bounds are the issue's accuracy targets (mean <= 1, max <= 8) for curves and
are tighter for polylines, where nothing is approximated but round arcs;
test_bounds_reject_wrong_strokes shows renders a little wrong fail them.

The issue's reproducers are here too: a bow-tie and a looped cubic at widths
1 and 0.5 (both filled their loops: thousands of pixels off Skia's by more
than 64/255), and a width-20 polyline with round joins and caps (whole round
joins were missing).  All of these but test_bounds_reject_wrong_strokes fail
on the stroker before its rebuild (a83a74f).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, Phase, assume, example, given, settings
from hypothesis import strategies as st

import bezraster as br
import stroke_reference as ref

pytestmark = pytest.mark.kernels

W = H = 96
#: Polylines: only round joins and caps are approximated (chords within the
#: 0.01 px flattening tolerance: at most 2.6/255 in a pixel) and the output is
#: rounded to 8 bits (0.5/255, on every pixel an edge halves exactly).
POLYLINE_MAX = 3.2
POLYLINE_MEAN = 1.0
#: Curves: the issue's targets.
CURVE_MAX = 8.0
CURVE_MEAN = 1.0
#: The mean is a figure over many pixels: a shape with fewer edge pixels than
#: this (a dot, a retraced stub) is held to the max bound only.
MEAN_MIN_PIXELS = 50

JOINS = ("miter", "round", "bevel")
CAPS = ("butt", "round", "square")
SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
#: For a known miss (a non-strict xfail): its failing examples are not
#: shrunk, which took five minutes of CI for an answer already documented.
KNOWN_MISS = settings(SETTINGS, phases=(Phase.explicit, Phase.reuse, Phase.generate))


# --- paths -----------------------------------------------------------------------------------

def polyline_path(points, closed: bool) -> br.Path:
    path = br.Path().move_to(*points[0])
    for p in points[1:]:
        path.line_to(*p)
    return path.close() if closed else path


def cubic_path(start, controls, closed: bool = False) -> br.Path:
    path = br.Path().move_to(*start)
    for i in range(0, len(controls), 3):
        path.cubic_to(*controls[i], *controls[i + 1], *controls[i + 2])
    return path.close() if closed else path


def render(path: br.Path, width: float, **style) -> np.ndarray:
    canvas = br.Canvas(W, H)
    canvas.stroke(path, (0.0, 0.0, 0.0, 1.0), width=width, **style)
    return canvas.to_premultiplied()[..., 3] / 255.0


def skia_render(path: br.Path, width: float, size=(W, H), join="miter", cap="butt",
                miter_limit=4.0, dash=None, dash_offset=0.0) -> np.ndarray:
    import skia
    paint = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style, StrokeWidth=width,
                       Color4f=skia.Color4f(0, 0, 0, 1), StrokeMiter=miter_limit,
                       StrokeJoin=getattr(skia.Paint, f"k{join.title()}_Join"),
                       StrokeCap=getattr(skia.Paint, f"k{cap.title()}_Cap"))
    if dash:
        pattern = list(dash) * (2 if len(dash) % 2 else 1)
        paint.setPathEffect(skia.DashPathEffect.Make(pattern, dash_offset))
    surface = skia.Surface(*size)
    surface.getCanvas().clear(skia.ColorTRANSPARENT)
    surface.getCanvas().drawPath(ref.skia_path(path.verbs, path.points), paint)
    return surface.makeImageSnapshot().toarray()[..., 3] / 255.0


# --- strategies --------------------------------------------------------------------------------

coordinate = st.floats(8.0, 88.0, allow_nan=False)
point = st.tuples(coordinate, coordinate)


@st.composite
def polylines(draw, min_points=3, max_points=7):
    pts = draw(st.lists(point, min_size=min_points, max_size=max_points))
    assume(all(math.dist(a, b) > 1.0 for a, b in zip(pts, pts[1:])))
    return pts


@st.composite
def cubic_chains(draw):
    start = draw(point)
    controls = draw(st.lists(point, min_size=3, max_size=9).filter(lambda c: len(c) % 3 == 0))
    return start, controls


dashes = st.one_of(st.none(), st.tuples(
    st.lists(st.floats(1.0, 24.0), min_size=1, max_size=4), st.floats(-30.0, 30.0)))
styles = st.fixed_dictionaries({"join": st.sampled_from(JOINS), "cap": st.sampled_from(CAPS),
                                "miter_limit": st.floats(1.0, 8.0)})


def _self_crossing(points, closed: bool) -> bool:
    pts = list(points) + ([points[0]] if closed else [])
    return not shapely.LineString(pts).is_simple


def within(got: dict, max_bound: float, mean_bound: float) -> bool:
    return got["max"] <= max_bound and (got["mean"] <= mean_bound
                                        or got["edge_pixels"] < MEAN_MIN_PIXELS)


def _style_args(style: dict, dash) -> dict:
    args = dict(style)
    if dash is not None:
        args["dash"], args["dash_offset"] = list(dash[0]), dash[1]
    return args


# --- true strokes ------------------------------------------------------------------------------

@SETTINGS
@given(pts=polylines(), closed=st.booleans(), width=st.floats(1.05, 40.0), style=styles,
       dash=dashes)
def test_self_crossing_polylines_match_the_buffer(pts, closed, width, style, dash):
    assume(_self_crossing(pts, closed))
    args = _style_args(style, dash)
    region = ref.polyline_region(pts, closed, width, style["join"], style["cap"],
                                 style["miter_limit"], *(dash or (None, 0.0)))
    got = ref.error_stats(render(polyline_path(pts, closed), width, **args),
                          ref.coverage(region, W, H))
    assert within(got, POLYLINE_MAX, POLYLINE_MEAN), got


@pytest.mark.xfail(strict=False, reason=(
    "issue 9, open: on loops and cusps smaller than the pen (a cubic whose loop is 1-2 px "
    "across at width 2), where the pen's radius exceeds the curve's radius of curvature at "
    "an open end or a dash end, the end clip is dropped and a sliver shows (CI mode, "
    "session 10: a dashed round-capped chain at width 11.9, edge mean 1.148, max 7.7; "
    "before, 8.9/255 undashed, 21/255 dashed), up to 132/255 measured at width 28.6 "
    "(docs/strokes.md); dash ends also sit up to the flattening's length deficit off the "
    "arc. The issue's target domain is held by "
    "test_random_self_crossing_round_strokes_meet_the_accuracy_target"))
@KNOWN_MISS
@given(chain=cubic_chains(), width=st.floats(1.5, 24.0), style=styles, dash=dashes)
def test_self_crossing_cubics_match_the_swept_normals(chain, width, style, dash):
    start, controls = chain
    path = cubic_path(start, controls)
    fine = ref.sampled_polylines(path.verbs, path.points, 0.05)[0][0]
    assume(not shapely.LineString(fine).is_simple)
    region = ref.curve_region(path.verbs, path.points, width, style["join"], style["cap"],
                              style["miter_limit"], *(dash or (None, 0.0)))
    got = ref.error_stats(render(path, width, **_style_args(style, dash)),
                          ref.coverage(region, W, H))
    assert within(got, CURVE_MAX, CURVE_MEAN), got


def test_random_self_crossing_round_strokes_meet_the_accuracy_target():
    """The issue's accuracy target, as it defines it: random self-crossing
    cubic chains stroked with round joins and caps at widths 1.5-24, against
    the exact region; the mean of the per-case edge means <= 1/255, every
    pixel <= 8/255, and both below Skia's (seeded: tests/stroke_accuracy.py
    prints the same figures for more cases; 100 cases measured 0.52 and 3.4
    against Skia's 15.1 and 127)."""
    import stroke_accuracy
    figures = stroke_accuracy.exact_region_figures(40, np.random.default_rng(9))
    ours, skia = figures["bezraster"], figures["skia"]
    assert ours["mean"] <= 1.0 and ours["max"] <= CURVE_MAX, figures
    assert ours["mean"] < skia["mean"] and ours["max"] < skia["max"], figures


# --- thin strokes --------------------------------------------------------------------------

def _thin_case(path: br.Path, closed: bool, width: float, cap: str, dash):
    """(bezraster alpha, exact model coverage, ink bound) of a thin stroke."""
    polys = ref.sampled_polylines(path.verbs, path.points)
    if dash is not None:
        polys = [(d, False) for p, c in polys
                 for d in ref.dashed_polylines(p, c, dash[0], dash[1])]
    alpha = render(path, width, cap=cap, **({} if dash is None else
                                            {"dash": list(dash[0]), "dash_offset": dash[1]}))
    exact = ref.coverage(ref.hairline_region(polys, cap), W, H) * ref.hairline_alpha(width)
    return alpha, exact, ref.thin_band_bound(polys, width, cap)


def test_a_thin_dash_ending_on_a_pixel_corner_follows_the_model():
    """Found by a random run: a 1 px dash of a width-1 hairline ending on the
    pixel corner (9, 16) after a 135-degree turn; its start interpolated, dx
    and dy were a rounding apart and its end's 26/255 went to the pixel right
    of the corner, where the model's tie puts it above."""
    alpha, exact, _ = _thin_case(polyline_path([(8.0, 8.0), (8.0, 17.0), (9.0, 16.0)], False),
                                 False, 1.0, "butt", ([1.0], 0.0))
    got = ref.error_stats(alpha, exact)
    assert within(got, POLYLINE_MAX, POLYLINE_MEAN), got


@SETTINGS
@given(pts=polylines(), closed=st.booleans(), width=st.floats(0.1, 1.0),
       cap=st.sampled_from(CAPS), dash=dashes)
def test_thin_polylines_are_bands_never_regions(pts, closed, width, cap, dash):
    alpha, exact, bound = _thin_case(polyline_path(pts, closed), closed, width, cap, dash)
    slack = np.count_nonzero(alpha) * 0.5 / 255
    assert alpha.sum() <= bound + slack, (alpha.sum(), bound)
    got = ref.error_stats(alpha, exact)
    assert within(got, POLYLINE_MAX, POLYLINE_MEAN), got


@SETTINGS
@given(chain=cubic_chains(), width=st.floats(0.1, 1.0), cap=st.sampled_from(CAPS))
@example(chain=((8, 16), [(8, 16), (8, 16), (9, 17)]), width=1.0, cap="butt")  # a 45° tie
def test_thin_cubics_are_bands_never_regions(chain, width, cap):
    path = cubic_path(*chain)
    alpha, exact, bound = _thin_case(path, False, width, cap, None)
    slack = np.count_nonzero(alpha) * 0.5 / 255
    assert alpha.sum() <= bound + slack, (alpha.sum(), bound)
    got = ref.error_stats(alpha, exact)
    assert within(got, CURVE_MAX, CURVE_MEAN), got


# --- the reproducers ---------------------------------------------------------------

BOW_TIE = br.Path().move_to(10, 10).line_to(110, 110).line_to(110, 10).line_to(10, 110).close()
LOOPED_CUBIC = br.Path().move_to(10, 100).cubic_to(150, 0, -30, 0, 110, 100)


@pytest.mark.parametrize("path", [BOW_TIE, LOOPED_CUBIC], ids=["bow-tie", "looped cubic"])
@pytest.mark.parametrize("width", [1.0, 0.5])
def test_thin_self_crossing_strokes_draw_as_skia(path, width):
    """Skia's look: off Skia's render by no more than Skia is off the hairline
    model, give or take the golden metric's 10/255 (tests/golden_support.py);
    on main both loops were filled (2552 and 305 pixels more than 64/255 off)."""
    canvas = br.Canvas(120, 120)
    canvas.stroke(path, (0.0, 0.0, 0.0, 1.0), width=width)
    ours = canvas.to_premultiplied()[..., 3] / 255.0
    skia = skia_render(path, width, size=(120, 120))
    model = ref.coverage(ref.hairline_region(ref.sampled_polylines(path.verbs, path.points),
                                             "butt"), 120, 120) * ref.hairline_alpha(width)
    excess = np.maximum(0.0, np.abs(ours - skia) - np.abs(skia - model)) * 255
    assert excess.max() <= 10.0, f"{np.count_nonzero(excess > 10)} pixels beyond Skia's own error"
    assert ours.sum() <= 1.05 * skia.sum(), "more ink than Skia: a loop filled"


ROUND_POLYLINE = [(16, 54), (47, 54), (52, 73), (75, 27), (76, 66), (57, 58)]


def test_wide_self_crossing_polyline_matches_the_buffer():
    region = shapely.LineString(ROUND_POLYLINE).buffer(10.0, quad_segs=ref.QUAD_SEGS)
    alpha = render(polyline_path(ROUND_POLYLINE, False), 20.0, join="round", cap="round")
    got = ref.error_stats(alpha, ref.coverage(region, W, H))
    assert within(got, POLYLINE_MAX, POLYLINE_MEAN), got


# --- the bounds have teeth -------------------------------------------------------------------

def test_bounds_reject_wrong_strokes():
    """A render a little wrong fails: width x 1.05, a quarter-pixel shift, the
    other join, a thin loop filled."""
    exact = ref.coverage(shapely.LineString(ROUND_POLYLINE).buffer(10.0, quad_segs=512), W, H)
    path = polyline_path(ROUND_POLYLINE, False)
    wrong = [render(path, 21.0, join="round", cap="round"),
             render(path.transformed((1, 0, 0, 1, 0.25, 0)), 20.0, join="round", cap="round"),
             render(path, 20.0, join="miter", cap="round")]
    for alpha in wrong:
        got = ref.error_stats(alpha, exact)
        assert not within(got, POLYLINE_MAX, POLYLINE_MEAN), got
    bow = polyline_path([(20, 20), (76, 76), (76, 20), (20, 76)], True)
    polys = ref.sampled_polylines(bow.verbs, bow.points)
    filled = br.Canvas(W, H).fill(bow, (0, 0, 0, 1)).to_premultiplied()[..., 3] / 255.0
    assert filled.sum() > ref.thin_band_bound(polys, 1.0, "butt") * 1.5
