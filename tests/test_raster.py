"""Scan conversion: exact area, fill rules, clipping, robustness, limits.

Polygons need no flattening, so their coverage can be checked against the
exact area of polygon ∩ pixel square (shapely) to rounding precision.
"""

from __future__ import annotations

import math
import resource

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.path import Path

pytestmark = pytest.mark.kernels
SETTINGS = settings(deadline=None, max_examples=60,
                    suppress_health_check=[HealthCheck.too_slow])


def polygon_path(points) -> Path:
    path = Path().move_to(*points[0])
    for p in points[1:]:
        path.line_to(*p)
    return path.close()


def exact_coverage(polygon: shapely.Polygon, width: int, height: int) -> np.ndarray:
    """Area of the polygon inside each pixel square."""
    ys, xs = np.mgrid[0:height, 0:width]
    boxes = shapely.box(xs.ravel(), ys.ravel(), xs.ravel() + 1, ys.ravel() + 1)
    return shapely.area(shapely.intersection(polygon, boxes)).reshape(height, width)


# A star-shaped polygon (vertices sorted by angle) is simple: its exact
# coverage is the shapely area, and the rasterizer must reproduce it.
star_polygons = st.builds(
    lambda cx, cy, radii, angles: [
        (cx + r * math.cos(a), cy + r * math.sin(a)) for r, a in zip(radii, sorted(angles))],
    st.floats(8, 24), st.floats(8, 24),
    st.lists(st.floats(0.5, 12), min_size=8, max_size=8),
    st.lists(st.floats(0, 2 * math.pi), min_size=8, max_size=8, unique=True),
)


@SETTINGS
@given(star_polygons)
def test_simple_polygon_coverage_is_exact_area(points):
    poly = shapely.Polygon(points)
    assume(poly.is_valid and poly.area > 0.5)
    mask = br.coverage_mask(polygon_path(points), 32, 32)
    assert np.abs(mask - exact_coverage(poly, 32, 32)).max() < 1e-9


@SETTINGS
@given(star_polygons, st.booleans())
def test_orientation_does_not_matter(points, evenodd):
    rule = "evenodd" if evenodd else "nonzero"
    forward = br.coverage_mask(polygon_path(points), 32, 32, rule)
    backward = br.coverage_mask(polygon_path(points[::-1]), 32, 32, rule)
    assert np.abs(forward - backward).max() < 1e-9


def test_fractional_rectangle_edges():
    mask = br.coverage_mask(Path.rect(2.25, 1.5, 3.5, 2.0), 8, 6)
    assert mask[1, 2] == pytest.approx(0.75 * 0.5)
    assert mask[2, 3] == pytest.approx(1.0)
    assert mask[3, 5] == pytest.approx(0.75 * 0.5)
    assert mask.sum() == pytest.approx(3.5 * 2.0)


def nested_squares(windings: int, same_direction: bool) -> Path:
    """Squares inside each other; each adds one to the winding number."""
    path = Path()
    for i in range(windings):
        lo, hi = 2 + 2 * i, 30 - 2 * i
        pts = [(lo, lo), (hi, lo), (hi, hi), (lo, hi)]
        if not same_direction and i % 2:
            pts = pts[::-1]
        path.move_to(*pts[0])
        for p in pts[1:]:
            path.line_to(*p)
        path.close()
    return path


def test_evenodd_is_a_triangle_wave_of_winding():
    # Centre of 3 same-direction squares: winding 3, full under both rules;
    # the ring between squares 2 and 3 has winding 2: empty under even-odd.
    path = nested_squares(3, same_direction=True)
    nz = br.coverage_mask(path, 32, 32, "nonzero")
    eo = br.coverage_mask(path, 32, 32, "evenodd")
    assert nz[16, 16] == 1.0 and eo[16, 16] == 1.0  # winding 3
    assert nz[5, 16] == 1.0 and eo[5, 16] == 0.0    # winding 2
    assert nz[3, 16] == 1.0 and eo[3, 16] == 1.0    # winding 1


def test_opposite_contour_is_a_hole_under_nonzero():
    path = nested_squares(2, same_direction=False)
    nz = br.coverage_mask(path, 32, 32, "nonzero")
    assert nz[16, 16] == 0.0 and nz[3, 16] == 1.0


def test_half_covered_pixel_of_double_winding_is_exact():
    # Two identical squares: winding 2 inside.  Area accumulation would give
    # a half-covered edge pixel the value 2 * 0.5 = 1: fully covered under
    # nonzero (too dark), and the peak of the even-odd triangle wave (a
    # visible ring where even-odd leaves nothing; Skia and FreeType draw
    # that).  The overlap is found (a winding above 1) and the region cut
    # exactly (kernels/exact.py): half covered, and empty.
    square = [(4.5, 4), (12.5, 4), (12.5, 12), (4.5, 12)]
    path = polygon_path(square).extend(polygon_path(square))
    nz = br.coverage_mask(path, 16, 16, "nonzero")
    assert nz[8, 4] == pytest.approx(0.5) and nz[8, 8] == pytest.approx(1.0)
    eo = br.coverage_mask(path, 16, 16, "evenodd")
    assert np.abs(eo).max() <= 1e-9


def test_aliased_fill_samples_pixel_centres():
    points = [(3.2, 2.7), (27.9, 5.1), (19.4, 28.6), (6.1, 20.2)]
    mask = br.coverage_mask(polygon_path(points), 32, 32, antialias=False)
    assert set(np.unique(mask)) <= {0.0, 1.0}
    poly = shapely.Polygon(points)
    ys, xs = np.mgrid[0:32, 0:32]
    inside = shapely.contains_xy(poly, xs + 0.5, ys + 0.5)
    assert np.array_equal(mask == 1.0, inside)


def test_edges_left_of_canvas_keep_their_cover():
    # A triangle that pokes out of the left edge, crossing x = 0 both ways.
    points = [(-20.0, 2.0), (14.0, 9.0), (-6.0, 15.0)]
    mask = br.coverage_mask(polygon_path(points), 16, 16)
    shifted = [(x + 32, y) for x, y in points]
    reference = br.coverage_mask(polygon_path(shifted), 64, 16)[:, 32:48]
    assert np.abs(mask - reference).max() < 1e-9


@pytest.mark.parametrize("offset", [(-1e9, 0), (0, -1e9), (1e9, 0), (0, 1e9)])
def test_far_away_geometry_is_culled_not_subdivided(offset):
    """A huge circle mostly off canvas flattens to few vertices."""
    from bezraster.flatten import flatten_path
    dx, dy = offset
    r = 1e9
    path = Path.circle(8 + dx + math.copysign(r, -dx) if dx else 8,
                       8 + dy + math.copysign(r, -dy) if dy else 8, r)
    verts, _ = flatten_path(path.verbs, path.points, 0.01, (-1, -1, 17, 17))
    assert len(verts) < 2000
    mask = br.coverage_mask(path, 16, 16)
    assert 0.0 <= mask.min() and mask.max() <= 1.0


def test_huge_shape_covers_the_canvas_fully():
    mask = br.coverage_mask(Path.circle(50, 50, 1e12), 16, 16)
    assert np.array_equal(mask, np.ones((16, 16)))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 1e300])
def test_bad_coordinates_raise_and_name_the_point(bad):
    path = Path.from_arrays(np.array([0, 1, 1, 255], np.uint8),
                            np.array([[1.0, 1.0], [5.0, 1.0], [5.0, 5.0]]))
    pts = path.points.copy()
    pts[2, 1] = bad
    broken = type("P", (), {"verbs": path.verbs, "points": pts})()
    canvas = br.Canvas(8, 8)
    with pytest.raises(ValueError, match="point 2"):
        canvas.fill(broken, "black")
    assert not canvas.to_array().any()  # nothing drawn


def test_canvas_size_limits():
    with pytest.raises(ValueError, match="over the limit"):
        br.Canvas(100000 // 2, 100000 // 2)
    with pytest.raises(ValueError):
        br.Canvas(0, 10)
    with pytest.raises(TypeError):
        br.Canvas(10.5, 10)


def test_small_path_on_huge_canvas_allocates_nothing_canvas_sized():
    br.Canvas(8, 8).fill(Path.circle(4, 4, 3), "red")  # compile first: LLVM is big
    canvas = br.Canvas(8192, 8192, background="white")  # touches every page
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    canvas.fill(Path.circle(4000, 4000, 30), "red")
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert (after - before) * 1024 < 16 * 2**20  # ru_maxrss is in KiB
    assert tuple(canvas.to_premultiplied()[4000, 4000]) == (255, 0, 0, 255)


# --- Robustness: random paths never crash, hang or leave [0, 1] ---------

coordinate = st.one_of(
    st.floats(-40, 80), st.floats(-1e12, 1e12),
    st.sampled_from([0.0, 1e-12, -1e-12, 16.0, 16.5, 1e12]))


@st.composite
def random_paths(draw, coordinate=coordinate):
    path = Path()
    for _ in range(draw(st.integers(1, 6))):
        path.move_to(draw(coordinate), draw(coordinate))
        for _ in range(draw(st.integers(0, 12))):
            degree = draw(st.sampled_from([1, 1, 2, 3, 3, 4]))
            pts = [(draw(coordinate), draw(coordinate)) for _ in range(degree)]
            if draw(st.booleans()):  # repeated points
                pts = [pts[0]] * degree
            path.curve_to(pts)
        if draw(st.booleans()):
            path.close()
    return path


@SETTINGS
@given(random_paths(), st.sampled_from(["nonzero", "evenodd"]), st.booleans())
def test_random_paths_stay_in_unit_range(path, rule, antialias):
    mask = br.coverage_mask(path, 24, 24, rule, antialias)
    assert np.isfinite(mask).all()
    assert mask.min() >= 0.0 and mask.max() <= 1.0


on_canvas = st.one_of(st.floats(-100, 100), st.sampled_from([0.0, 0.5, 1e-9, 17.25]))


@SETTINGS
@given(random_paths(on_canvas), st.integers(-5, 5), st.integers(-5, 5))
def test_integer_translation_shifts_pixels(path, dx, dy):
    # Drawn into the middle of a canvas big enough that nothing leaves it.
    m = 128
    base = br.coverage_mask(path.transformed((1, 0, 0, 1, m, m)), 2 * m + 16, 2 * m + 16)
    moved = br.coverage_mask(path.transformed((1, 0, 0, 1, m + dx, m + dy)),
                             2 * m + 16, 2 * m + 16)
    expected = np.roll(np.roll(base, dy, axis=0), dx, axis=1)
    assert np.abs(moved - expected).max() < 1e-6


def test_thousands_of_segments():
    rng = np.random.default_rng(3)
    path = Path().move_to(50, 50)
    for _ in range(3000):
        path.cubic_to(*rng.uniform(-20, 120, 6))
    mask = br.coverage_mask(path.close(), 100, 100, "evenodd")
    assert 0.0 <= mask.min() and mask.max() <= 1.0


def _spans_to_mask(spans, width, height):
    mask = np.zeros((height, width))
    for (row, x0, x1), c in zip(*spans):
        mask[row, x0:x1] = c
    return mask


@SETTINGS
@given(random_paths(on_canvas), st.booleans(), st.booleans())
def test_dense_and_sorted_sweeps_agree(path, evenodd, antialias):
    """The two ways from cells to spans (chosen by density) give one image."""
    from bezraster.flatten import flatten_path
    from bezraster.kernels import scan
    verts, starts = flatten_path(path.verbs, path.points, 0.01, (-1, -1, 41, 33))
    cells = scan.polylines_to_cells(verts, starts, 40.0, 32.0, antialias)
    sorted_spans = scan.sweep(cells, *scan.cells_by_row(cells), 40.0, evenodd)[:2]
    dense_spans = scan.sweep_dense(cells, 40.0, evenodd, np.zeros(0))[:2]
    # Both sum the same cells in another order, so values agree to rounding
    # (1e-12 here); both drop coverage below MIN_COVERAGE, and rounding may
    # put a value just under that cutoff in one sweep and just over it in
    # the other, hence the bound of cutoff plus rounding.
    assert np.abs(_spans_to_mask(sorted_spans, 40, 32)
                  - _spans_to_mask(dense_spans, 40, 32)).max() < scan.MIN_COVERAGE + 1e-12
