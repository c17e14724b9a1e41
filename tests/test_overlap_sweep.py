"""The resolution sweep of kernels/resolve.py where it works hardest: many
pieces crossing inside one pixel, and groups of thousands of pieces.

Against tests/oracle.py's exact region (shapely faces and winding numbers),
or for unions of boxes against shapely's union, within the 8-bit rounding
of the truth (0.5/255) plus float noise, as tests/test_exact_overlaps.py.
"""

from __future__ import annotations

import numba
import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import bezraster as br
from oracle import exact_coverage
from test_exact_overlaps import polygon_path

pytestmark = pytest.mark.kernels

W, H = 40, 32
POLYGON_MAX = 0.5 + 1e-6   # 1/255: 8-bit rounding


def alpha(path: br.Path, rule: str) -> np.ndarray:
    return br.Canvas(W, H).fill(path, (0, 0, 0, 1), fill_rule=rule).to_premultiplied()[..., 3]


@settings(max_examples=30, deadline=None)
@given(corner=st.tuples(st.floats(-3.0, 34.0), st.floats(-2.0, 27.0)),
       size=st.floats(0.3, 5.0),
       contours=st.lists(st.lists(st.tuples(st.floats(0.0, 1.0), st.floats(0.0, 1.0)),
                                  min_size=3, max_size=40), min_size=1, max_size=3),
       rule=st.sampled_from(["nonzero", "evenodd"]))
def test_tangles_within_a_few_pixels_are_exact(corner, size, contours, rule):
    """Polygons of up to 40 vertices in a box a few pixels wide: dozens of
    pieces and hundreds of crossings per pixel (the sweep's swaps, its
    heap, starts and ends at shared vertices), sometimes across x = 0."""
    scaled = [[(corner[0] + size * u, corner[1] + size * v) for u, v in c] for c in contours]
    path = polygon_path(scaled)
    truth = exact_coverage(path.verbs, path.points, W, H, rule)
    assert np.abs(alpha(path, rule) / 255.0 - truth).max() * 255.0 <= POLYGON_MAX


def union_coverage(boxes) -> np.ndarray:
    """Exact area of the union of polygons in every pixel (shapely)."""
    union = shapely.unary_union(boxes)
    x0, y0, x1, y1 = union.bounds
    truth = np.zeros((H, W))
    for r in range(max(int(y0), 0), min(int(np.ceil(y1)), H)):
        for c in range(max(int(x0), 0), min(int(np.ceil(x1)), W)):
            truth[r, c] = union.intersection(shapely.box(c, r, c + 1, r + 1)).area
    return truth


def group_sizes(path: br.Path) -> list[int]:
    """Pieces of every group the exact pass resolves."""
    from bezraster.flatten import flatten_path
    from bezraster.kernels import exact
    verts, starts = flatten_path(path.verbs, path.points, 0.01)
    chains = exact.monotone_chains(verts, starts)
    entries = exact.chain_entries(verts, chains, 0.0, float(H))
    order, row_start, r0 = exact._rows_order(entries, float(W))
    groups = exact._unsafe_groups(verts, chains, entries, order, row_start, r0, float(W), False)
    sizes = []
    for row, first, last, _, _ in groups:
        _, k = exact._group_pieces(verts, chains, entries, order, int(first), int(last), row,
                                   float(W), np.empty((64, 5)))
        sizes.append(k)
    return sizes


@pytest.mark.skipif(numba.core.config.DISABLE_JIT,
                    reason="thousands of pieces a row take minutes as plain Python; the "
                           "tangles run the same code")
@pytest.mark.parametrize("turn", [0.0, 2e-4], ids=["shifted", "turning"])
def test_a_group_of_thousands_of_pieces_is_exact(turn):
    """2,100 squares a few thousandths of a pixel apart (turning: each also
    turned a little more about its corner, so that their sides cross): the
    rows' groups hold thousands of pieces, more than the 2048 that the pass
    once left to plain accumulation (which is off by up to a pixel's
    coverage at the union's sides, checked below)."""
    boxes = []
    for i in range(2100):
        x, y, a = 6.3 + 0.0011 * i, 5.2 + 0.0007 * i, turn * i
        c, s = np.cos(a), np.sin(a)
        boxes.append([(x + 20 * u * c - 18 * v * s, y + 20 * u * s + 18 * v * c)
                      for u, v in ((0, 0), (1, 0), (1, 1), (0, 1))])
    path = polygon_path(boxes)
    assert max(group_sizes(path)) > 2048
    truth = union_coverage([shapely.Polygon(b) for b in boxes])
    assert np.abs(alpha(path, "nonzero") / 255.0 - truth).max() * 255.0 <= POLYGON_MAX
    assert np.abs(accumulated(path) - truth).max() * 255.0 > 100.0


def accumulated(path: br.Path) -> np.ndarray:
    """Coverage from the cells alone (nonzero, no resolution)."""
    from bezraster.flatten import flatten_path
    from bezraster.kernels.scan import cells_to_spans, polylines_to_cells
    verts, starts = flatten_path(path.verbs, path.points, 0.01)
    cells = polylines_to_cells(verts, starts, float(W), float(H), True)
    pos, cov, _, _ = cells_to_spans(cells, float(W), False, np.zeros(0))
    mask = np.zeros((H, W))
    for (row, x0, x1), c in zip(pos, cov):
        mask[row, x0:x1] = c
    return mask
