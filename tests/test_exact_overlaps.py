"""Exact coverage where a path overlaps itself (kernels/exact.py), on generated paths.

Self-crossing polygons, overlapping subpaths, contours nested within a pixel
of each other, retraced edges and paths hanging off the canvas, under both
fill rules, against tests/oracle.py's exact region (shapely faces and
winding numbers). Polygons have no flattening error, so every pixel must be
within the 8-bit rounding of the truth (0.5/255) plus float noise; curves
are held to the same against the polygon they are flattened to. Plain accumulation misses these by up to 255/255 (a +1 and a -1 lobe
cancelling, two coincident edges counted twice).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from oracle import exact_coverage

pytestmark = pytest.mark.kernels

W, H = 40, 32
POLYGON_MAX = 0.5 + 1e-6   # 1/255: 8-bit rounding

#: Coordinates below 1e-100 in size are taken as 0: the oracle's GEOS noding
#: loses a lobe at such products (measured: a corner at (1e-246, 1e-257)
#: for (0, 0) gave pixel (0, 0) 0/255 instead of 63.75, which it gives at
#: (1e-30, 1e-40) and at (0, 0); bezraster drew 64 in every case).
coordinate = st.floats(-6.0, 46.0, allow_nan=False).map(lambda v: v if abs(v) >= 1e-100 else 0.0)
point = st.tuples(coordinate, coordinate)


def polygon_path(contours) -> br.Path:
    path = br.Path()
    for pts in contours:
        path.move_to(*pts[0])
        for p in pts[1:]:
            path.line_to(*p)
        path.close()
    return path


def error(path: br.Path, rule: str) -> float:
    alpha = br.Canvas(W, H).fill(path, (0, 0, 0, 1), fill_rule=rule).to_premultiplied()[..., 3]
    return float(np.abs(alpha / 255.0 - exact_coverage(path.verbs, path.points, W, H, rule)).max()
                 * 255.0)


@settings(max_examples=60, deadline=None)
@given(contours=st.lists(st.lists(point, min_size=3, max_size=9), min_size=1, max_size=3),
       rule=st.sampled_from(["nonzero", "evenodd"]))
def test_self_crossing_polygons_are_exact(contours, rule):
    assert error(polygon_path(contours), rule) <= POLYGON_MAX


@settings(max_examples=40, deadline=None)
@given(start=point, controls=st.lists(point, min_size=6, max_size=12).filter(
    lambda c: len(c) % 3 == 0), rule=st.sampled_from(["nonzero", "evenodd"]))
def test_self_crossing_cubics_are_exact(start, controls, rule):
    """Against the polygon the curve is flattened to (bezraster.flatten_path
    with fill: the polygon the raster core is given), within rounding: the overlap cut
    adds no error of its own.  Against the curve itself this held to
    3.1/255 once, with the flattening error taken as at most 2.6/255; a
    pixel the curve crosses over 1.5 px of its length has 2.67 (measured),
    which is the flattener's business (tests/test_flatten.py), not the cut's."""
    from bezraster.flatten import flatten_path
    path = br.Path().move_to(*start)
    for i in range(0, len(controls), 3):
        path.cubic_to(*controls[i], *controls[i + 1], *controls[i + 2])
    path.close()
    verts, starts = flatten_path(path.verbs, path.points, br.DEFAULT_TOLERANCE,
                                 (-1.0, -1.0, W + 1.0, H + 1.0), fill=True)
    chords = polygon_path([verts[a:b] for a, b in zip(starts[:-1], starts[1:]) if b - a > 0])
    alpha = br.Canvas(W, H).fill(path, (0, 0, 0, 1), fill_rule=rule).to_premultiplied()[..., 3]
    truth = exact_coverage(chords.verbs, chords.points, W, H, rule)
    assert np.abs(alpha / 255.0 - truth).max() * 255.0 <= POLYGON_MAX


@settings(max_examples=40, deadline=None)
@given(x=st.floats(2.0, 20.0), y=st.floats(2.0, 14.0), size=st.floats(3.0, 16.0),
       shift=st.tuples(st.floats(-0.9, 0.9), st.floats(-0.9, 0.9)), same=st.booleans(),
       rule=st.sampled_from(["nonzero", "evenodd"]))
def test_nested_and_offset_contours_within_a_pixel_are_exact(x, y, size, shift, same, rule):
    """Two squares less than a pixel apart, wound the same way or not: no edge
    need cross another for a pixel to hold windings 0, 1 and 2."""
    a = [(x, y), (x + size, y), (x + size, y + size), (x, y + size)]
    b = [(px + shift[0], py + shift[1]) for px, py in a]
    assert error(polygon_path([a, b if same else b[::-1]]), rule) <= POLYGON_MAX


@pytest.mark.parametrize("rule", ["nonzero", "evenodd"])
def test_known_overlaps_are_exact(rule):
    figure_eight = [(5.3, 5.2), (35.1, 27.4), (35.1, 5.2), (5.3, 27.4)]  # +1 and -1 lobes
    retraced = [(3.3, 4.1), (30.7, 20.2), (3.3, 4.1), (30.7, 20.2)]  # coincident edges
    off_left = [(-10, 5), (25, 30), (25, 5), (-10, 30)]              # crossing beyond x = 0
    for contours in ([figure_eight], [retraced, figure_eight], [off_left]):
        assert error(polygon_path(contours), rule) <= POLYGON_MAX


@pytest.mark.parametrize("contours, least", [
    ([[(5.3, 5.2), (35.1, 27.4), (35.1, 5.2), (5.3, 27.4)]], 10.0),   # figure eight: 15
    ([[(4.2, 4.2), (20.2, 4.2), (20.2, 20.2), (4.2, 20.2)],
      [(4.7, 4.7), (20.7, 4.7), (20.7, 20.7), (4.7, 20.7)]], 40.0),   # windings 0, 1, 2: 51
], ids=["figure-eight", "offset-squares"])
def test_plain_accumulation_would_fail_these(contours, least):
    """The cases above are not exact by accident: the cells alone (no
    resolution) are off on them by at least ``least`` (measured in the
    comments), where the pipeline is within POLYGON_MAX."""
    from bezraster.flatten import flatten_path
    from bezraster.kernels.scan import cells_to_spans, polylines_to_cells
    path = polygon_path(contours)
    verts, starts = flatten_path(path.verbs, path.points, 0.01)
    cells = polylines_to_cells(verts, starts, float(W), float(H), True)
    pos, cov, _, _ = cells_to_spans(cells, float(W), False, np.zeros(0))
    mask = np.zeros((H, W))
    for (row, x0, x1), c in zip(pos, cov):
        mask[row, x0:x1] = c
    truth = exact_coverage(path.verbs, path.points, W, H, "nonzero")
    assert np.abs(mask - truth).max() * 255 > least
    assert error(path, "nonzero") <= POLYGON_MAX


def test_polylines_wholly_left_of_the_canvas_change_nothing():
    """A closed polyline wholly left of the raster winds nothing on it: the
    pixels are those of the path without it, and the 3000 of them below are
    dropped before the exact pass (scan.without_left_polylines), which would
    otherwise see them as one group of 6000 pieces stacked on column 0."""
    import time
    from bezraster.kernels.scan import without_left_polylines
    shape = br.Path().move_to(2, 3).cubic_to(30, -5, 40, 40, 4, 30).close()
    crowd = br.Path.from_svg(shape.to_svg() + " M -60 2 L -1 2 L -1 38 L -60 38 Z" * 3000)
    alone, crowded = br.Canvas(48, 40), br.Canvas(48, 40)
    alone.fill(shape, "black")
    crowded.fill(crowd, "black")
    start = time.process_time()
    crowded.fill(crowd, "black")
    spent = time.process_time() - start
    alone.fill(shape, "black")
    assert np.array_equal(alone.to_array(), crowded.to_array())
    verts = np.array([[0.0, 0.0], [-1.0, 0.0], [-1.0, 1.0], [0.5, 0.0], [0.5, 1.0], [2.0, 1.0]])
    kept, starts = without_left_polylines(verts, np.array([0, 3, 6]))
    assert kept.tolist() == verts[3:].tolist() and starts.tolist() == [0, 3]
    assert spent < 1.0, f"{spent:.2f} s of CPU for 3000 squares off the canvas"
