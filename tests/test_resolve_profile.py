"""The entering winding of kernels/resolve.py, reduced (its module notes):
pieces along a pixel's left side (edges left of the canvas, moved onto
x = 0; vertical edges on pixel lines) step the profile instead of being
swept, and the profile's values are clamped (nonzero) or taken mod 2
(even-odd).  Checked against shapely (the union of same-wound boxes) and
against tests/oracle.py's faces and winding numbers, within the 8-bit
rounding of the truth, as tests/test_overlap_sweep.py."""

from __future__ import annotations

import numba
import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from oracle import exact_coverage
from test_exact_overlaps import polygon_path
from test_overlap_sweep import POLYGON_MAX, H, W, alpha, union_coverage

pytestmark = pytest.mark.kernels

# x of a box's left side: far left of the canvas (moved onto x = 0), on a
# pixel line, or anywhere.
LEFT = st.one_of(st.floats(-1e4, -1.0), st.integers(-3, 30).map(float), st.floats(-3.0, 30.0))
BOX = st.tuples(LEFT, st.floats(0.05, 12.0), st.floats(-2.0, 30.0), st.floats(0.05, 6.0))


def boxes_of(specs):
    out = []
    for x0, dx, y0, dy in specs:
        x1 = max(x0, 0.0) + dx if x0 < 0.0 else x0 + dx
        out.append([(x0, y0), (x1, y0), (x1, y0 + dy), (x0, y0 + dy)])
    return out


@settings(max_examples=30, deadline=None)
@given(specs=st.lists(BOX, min_size=2, max_size=60))
def test_same_wound_boxes_reaching_left_of_the_canvas_unite(specs):
    """Nonzero: the union of the boxes, however many pile up on x = 0."""
    boxes = boxes_of(specs)
    truth = union_coverage([shapely.Polygon(b) for b in boxes])
    assert np.abs(alpha(polygon_path(boxes), "nonzero") / 255.0 - truth).max() * 255.0 \
        <= POLYGON_MAX


@settings(max_examples=30, deadline=None)
@given(specs=st.lists(st.tuples(BOX, st.booleans()), min_size=2, max_size=30),
       slant=st.floats(-0.8, 0.8), rule=st.sampled_from(["nonzero", "evenodd"]))
def test_mixed_windings_on_the_left_side_are_exact(specs, slant, rule):
    """Boxes wound either way (windings of both signs, parities that the
    even-odd reduction keeps), every other one sheared so that its sides
    cross the others' inside the pixels right of x = 0."""
    contours = []
    for i, ((x0, dx, y0, dy), reverse) in enumerate(specs):
        box = boxes_of([(x0, dx, y0, dy)])[0]
        if i % 2:
            box = [(x + slant * (y - y0), y) if x >= 0.0 else (x, y) for x, y in box]
        contours.append(box[::-1] if reverse else box)
    path = polygon_path(contours)
    truth = exact_coverage(path.verbs, path.points, W, H, rule)
    assert np.abs(alpha(path, rule) / 255.0 - truth).max() * 255.0 <= POLYGON_MAX


@pytest.mark.skipif(numba.core.config.DISABLE_JIT,
                    reason="thousands of boxes take minutes as plain Python; the hypothesis "
                           "cases above run the same code")
def test_thousands_of_boxes_left_of_the_canvas_are_steps_not_pieces():
    """3,000 boxes from far left of the canvas into its first pixels, each
    at its own heights: column 0's pixels get thousands of pieces on x = 0.
    Exact, and quick (the pieces are steps of the entering winding)."""
    rng = np.random.default_rng(5)
    boxes = []
    for _ in range(3000):
        y0 = rng.uniform(-1.0, H)
        x1 = rng.uniform(0.2, 3.0)
        boxes.append([(-5e3, y0), (x1, y0), (x1 + rng.uniform(-0.5, 0.5), y0 + 0.7),
                      (-5e3, y0 + 0.7)])
    path = polygon_path(boxes)
    truth = union_coverage([shapely.Polygon(b) for b in boxes])
    assert np.abs(alpha(path, "nonzero") / 255.0 - truth).max() * 255.0 <= POLYGON_MAX
