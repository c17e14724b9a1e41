"""Banded paths get the exact overlap corrections of one-pass paths (issue 9).

A path over scan.BAND_CELLS cells is converted in bands of rows
(kernels/bands.py); each band adds exact.py's corrections for its rows,
after a screen (bands._row_clear) that clears the rows where accumulation
is exact already.  Here a banded render (bands forced small through
banded_spans' band and slice arguments) must equal the one-pass render of
the same polylines, which resolves every group (fill.resolved_spans), on
paths that overlap themselves.  The two differ only in the order of their
float additions (a dense band buffer against one pass's dense or sorted
sweep; the same cells and the same corrections), so any pixel may differ
by rounding only: 1e-12 on values of at most a few units.  Plain
accumulation is off by up to a whole pixel on these (a +1 and a -1 lobe
cancelling; two discs' areas adding at their edges).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.kernels import bands, fill, scan
from test_exact_overlaps import polygon_path

W, H = 40.0, 30.0
ROUNDING = 1e-12


def mask_of(pos, cov, width, height):
    """The spans as a mask (each pixel in at most one span)."""
    mask = np.zeros(int(height) * int(width))
    lens = pos[:, 2] - pos[:, 1]
    flat = (np.repeat(pos[:, 0] * int(width) + pos[:, 1] - (np.cumsum(lens) - lens), lens)
            + np.arange(lens.sum()))
    assert np.unique(flat).shape[0] == flat.shape[0], "spans overlap"
    mask[flat] = np.repeat(cov, lens)
    return mask.reshape(int(height), int(width))


def one_pass(verts, starts, width, height, evenodd):
    cells = scan.polylines_to_cells(verts, starts, width, height, True)
    pos, cov, _ = fill.resolved_spans(verts, starts, cells, width, height, evenodd, True,
                                      np.zeros(0))
    return mask_of(pos, cov, width, height)


def banded(verts, starts, width, height, evenodd, band, slice_entries):
    bound = scan.cell_bound(verts, starts, width, height)
    pos, cov, _ = bands.banded_spans(verts, starts, width, height, evenodd, True, bound, band,
                                     slice_entries, np.zeros((1, 1), dtype=np.uint32), 0, True,
                                     np.zeros(0))
    return mask_of(pos, cov, width, height)


def polylines(path, width=W, height=H):
    return fill.fill_polylines(path.verbs, path.points, width, height, 0.01)


def assert_banded_is_one_pass(path, evenodd, band, slice_entries):
    verts, starts = polylines(path)
    expected = one_pass(verts, starts, W, H, evenodd)
    got = banded(verts, starts, W, H, evenodd, band, slice_entries)
    assert np.abs(got - expected).max() <= ROUNDING


coordinate = st.floats(-5.0, 45.0, allow_nan=False)
point = st.tuples(coordinate, coordinate)
bands_ = st.integers(1, 9)
slices = st.sampled_from([0, 1, 7, 40])  # 0: bands.EXACT_ENTRIES
settings_ = settings(deadline=None, max_examples=40,  # derandomized under CI (conftest)
                     suppress_health_check=[HealthCheck.too_slow])


@pytest.mark.kernels
@settings_
@given(contours=st.lists(st.lists(point, min_size=3, max_size=12), min_size=1, max_size=3),
       evenodd=st.booleans(), band=bands_, slice_entries=slices)
def test_self_crossing_polylines(contours, evenodd, band, slice_entries):
    assert_banded_is_one_pass(polygon_path(contours), evenodd, band, slice_entries)


@pytest.mark.kernels
@settings_
@given(discs=st.lists(st.tuples(st.floats(0.0, 40.0), st.floats(0.0, 30.0),
                                st.floats(0.3, 14.0), st.booleans()), min_size=2, max_size=4),
       evenodd=st.booleans(), band=bands_, slice_entries=slices)
def test_overlapping_discs_in_one_path(discs, evenodd, band, slice_entries):
    """Circles of one path, some drawn the other way round (mirrored in
    their own horizontal diameter)."""
    path = br.Path()
    for x, y, r, backwards in discs:
        circle = br.Path.circle(x, y, r)
        path.extend(circle.transformed((1, 0, 0, -1, 0, 2 * y)) if backwards else circle)
    assert_banded_is_one_pass(path, evenodd, band, slice_entries)


@pytest.mark.kernels
@settings_
@given(cx=st.floats(8.0, 32.0), cy=st.floats(6.0, 24.0), a=st.floats(2.0, 18.0),
       b=st.floats(1.0, 12.0), turn=st.floats(0.0, math.pi), evenodd=st.booleans(),
       band=bands_, slice_entries=slices)
def test_figure_eights(cx, cy, a, b, turn, evenodd, band, slice_entries):
    """A lemniscate polygon: a +1 and a -1 lobe meeting at a crossing."""
    t = np.linspace(0.0, 2.0 * math.pi, 97)[:-1]
    x, y = a * np.sin(t), b * np.sin(t) * np.cos(t)
    c, s = math.cos(turn), math.sin(turn)
    pts = list(zip(cx + c * x - s * y, cy + s * x + c * y))
    assert_banded_is_one_pass(polygon_path([pts]), evenodd, band, slice_entries)


def test_plain_accumulation_would_fail_this():
    """Two rectangles of one path, drawn in opposite directions, sharing
    pixel column 20 (x 20.25 to 20.5 in both): there its pixels hold
    windings +1, 0 and -1, 3/4 covered, which plain accumulation makes
    |1/4 - 1/2| = 1/4.  A one-row band must give the exact 3/4."""
    path = polygon_path([[(10, 5), (20.5, 5), (20.5, 25), (10, 25)],
                         [(20.25, 5), (20.25, 25), (30, 25), (30, 5)]])
    verts, starts = polylines(path)
    exact = one_pass(verts, starts, W, H, False)
    assert np.abs(exact[5:25, 20] - 0.75).max() <= ROUNDING
    cells = scan.polylines_to_cells(verts, starts, W, H, True)
    pos, cov, _, _ = scan.cells_to_spans(cells, W, False, np.zeros(0))
    assert np.abs(mask_of(pos, cov, W, H)[5:25, 20] - 0.25).max() <= ROUNDING
    for evenodd in (False, True):
        expected = one_pass(verts, starts, W, H, evenodd)
        assert np.abs(banded(verts, starts, W, H, evenodd, 1, 0) - expected).max() <= ROUNDING


def disc_ring(side, count, radius):
    """``count`` discs of one path on a circle, each overlapping its neighbours."""
    path = br.Path()
    for k in range(count):
        t = 2 * math.pi * k / count
        path.extend(br.Path.circle(side / 2 + 0.35 * side * math.cos(t),
                                   side / 2 + 0.35 * side * math.sin(t), radius))
    return path


def test_a_genuinely_big_self_overlapping_path_is_exact():
    """Over the real thresholds: 400 discs of radius 150 on 2048 x 2048, each
    overlapping many others (cell bound over BAND_CELLS, so fill_path bands
    it).  Its coverage mask, summed, is the area of the union of the discs'
    polygons (shapely, independent of bezraster), and row by row equals the
    one-pass render of the same polylines."""
    side = 2048
    path = disc_ring(side, 400, 150.0)
    verts, starts = polylines(path, float(side), float(side))
    assert scan.cell_bound(verts, starts, float(side), float(side)) > bands.BAND_CELLS
    mask = br.coverage_mask(path, side, side)
    cells = scan.polylines_to_cells(verts, starts, float(side), float(side), True)
    pos, cov, _ = fill.resolved_spans(verts, starts, cells, float(side), float(side), False,
                                      True, np.zeros(0))
    assert np.abs(mask - mask_of(pos, cov, side, side)).max() <= 1e-9
    from shapely.geometry import Polygon
    from shapely.ops import unary_union
    union = unary_union([Polygon(verts[a:b]) for a, b in zip(starts[:-1], starts[1:])])
    assert abs(mask.sum() - union.area) <= 1e-6 * union.area
