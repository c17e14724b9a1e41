"""kernels/simple.py's screen: it may say "no correction needed" only where
accumulation is exact, and where it says so the fill's pixels are those of
the exact overlap pass.

The truth is exact.py's pass: where the screen says yes, the coverage of
the accumulated cells must equal the coverage of the corrected ones.  The
same check run on a deliberately wrong screen (one that always says yes)
must fail on the overlapping paths below: it is what would catch a screen
that is wrong.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bezraster.kernels import exact as E
from bezraster.kernels import fill as F
from bezraster.kernels import scan as S
from bezraster.kernels.simple import no_overlap
from bezraster.path import Path

pytestmark = pytest.mark.kernels

SIZE = 24


def _polylines(path, size=SIZE):
    verts, starts = F.fill_polylines(path.verbs, path.points, float(size), float(size), 0.01)
    return S.without_left_polylines(verts, starts)


def _screen(verts, starts, size=SIZE):
    ok, _ = no_overlap(verts, starts, float(size), float(size), np.zeros((0, 16), dtype=np.int64),
                       np.empty((4096, 6)))
    return ok


def _coverage(cells, evenodd, size=SIZE):
    img = np.zeros((size, size))
    pos, cov, _, _ = S.cells_to_spans(cells, float(size), evenodd, np.zeros(0))
    for (r, x0, x1), c in zip(pos, cov):
        img[r, x0:x1] = c
    return img


def _violation(screen, path, evenodd=False, size=SIZE):
    """True when ``screen`` says the path needs no correction but the exact
    pass changes its coverage."""
    verts, starts = _polylines(path, size)
    if not screen(verts, starts, size):
        return False
    cells = S.polylines_to_cells(verts, starts, float(size), float(size), True)
    fixed = E.resolve_overlaps(verts, starts, cells, float(size), float(size), evenodd)
    return not np.allclose(_coverage(cells, evenodd, size), _coverage(fixed, evenodd, size),
                           rtol=0.0, atol=1e-9)


def _poly(*contours):
    p = Path()
    for pts in contours:
        p.move_to(*pts[0])
        for q in pts[1:]:
            p.line_to(*q)
        p.close()
    return p


def _box(x0, y0, x1, y1, ccw=False):
    pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return pts[::-1] if ccw else pts


# Paths where accumulation is wrong somewhere (three windings or +1/-1 in a pixel).
OVERLAPPING = {
    "figure eight": _poly([(2.3, 2.2), (12.7, 12.6), (12.4, 2.1), (2.2, 12.8)]),
    "boxes overlapping, one direction": _poly(_box(2.3, 2.3, 9.6, 9.6), _box(6.4, 6.2, 14.7, 14.3)),
    "nested within a pixel, one direction": _poly(_box(2.3, 2.3, 14.6, 14.6),
                                                  _box(2.6, 2.7, 9.7, 9.6)),
    "two stems overlapping in a pixel": _poly(_box(3.2, 2.0, 3.6, 12.0),
                                              _box(3.4, 2.0, 3.8, 12.0)),
    "a loop inside a row": _poly([(2.5, 2.5), (9.5, 2.6), (4.0, 2.9), (4.5, 2.2),
                                  (5.0, 8.5)]),
}

# Paths the screen must clear (one run per pixel, or two that step back).
SIMPLE = {
    "box": _poly(_box(2.3, 2.7, 14.6, 11.2)),
    "triangle": _poly([(8.2, 3.1), (15.7, 12.4), (2.3, 13.8)]),
    "box with a hole": _poly(_box(2.3, 2.3, 14.6, 14.6), _box(5.2, 5.3, 9.7, 9.6, ccw=True)),
    "two boxes in one pixel column": _poly(_box(2.3, 2.2, 5.2, 9.4), _box(5.6, 3.1, 9.1, 12.3)),
}


@pytest.mark.parametrize("name", sorted(OVERLAPPING))
def test_overlapping_paths_are_refused(name):
    verts, starts = _polylines(OVERLAPPING[name])
    assert not _screen(verts, starts)


@pytest.mark.parametrize("name", sorted(SIMPLE))
def test_simple_paths_are_cleared(name):
    verts, starts = _polylines(SIMPLE[name])
    assert _screen(verts, starts)
    assert not _violation(_screen, SIMPLE[name])


@pytest.mark.parametrize("name", sorted(OVERLAPPING))
def test_a_wrong_screen_is_caught(name):
    """The check the random paths below go through fails a screen that
    claims every path is simple: each overlapping path is a violation."""
    def wrong(verts, starts, size):
        return True
    assert _violation(wrong, OVERLAPPING[name], evenodd=False) or \
        _violation(wrong, OVERLAPPING[name], evenodd=True)
    assert not _violation(_screen, OVERLAPPING[name])


_coord = st.floats(-3.0, SIZE + 3.0, allow_nan=False).map(lambda v: round(v * 8) / 8)


@st.composite
def _paths(draw):
    p = Path()
    for _ in range(draw(st.integers(1, 3))):
        pts = draw(st.lists(st.tuples(_coord, _coord), min_size=3, max_size=7))
        p.move_to(*pts[0])
        for k, q in enumerate(pts[1:]):
            if draw(st.booleans()):
                p.line_to(*q)
            else:
                c = draw(st.tuples(_coord, _coord))
                p.quad_to(*c, *q)
        p.close()
    return p


@settings(max_examples=300, deadline=None)
@given(_paths(), st.booleans())
def test_cleared_paths_need_no_correction(path, evenodd):
    assert not _violation(_screen, path, evenodd)
    verts, starts = _polylines(path)
    if _screen(verts, starts):  # and the exact pass, too, would add nothing
        assert E.overlap_fixes(verts, starts, float(SIZE), 0.0, float(SIZE), evenodd).shape[0] == 0


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.floats(2, 20), st.floats(2, 20), st.floats(0.3, 6),
                          st.booleans()), min_size=1, max_size=4))
def test_cleared_circles_need_no_correction(circles):
    p = Path()
    for cx, cy, r, ccw in circles:
        k = 0.5522847498 * r
        s = -1.0 if ccw else 1.0
        p.move_to(cx + r, cy)
        p.cubic_to(cx + r, cy + s * k, cx + k, cy + s * r, cx, cy + s * r)
        p.cubic_to(cx - k, cy + s * r, cx - r, cy + s * k, cx - r, cy)
        p.cubic_to(cx - r, cy - s * k, cx - k, cy - s * r, cx, cy - s * r)
        p.cubic_to(cx + k, cy - s * r, cx + r, cy - s * k, cx + r, cy)
        p.close()
    for evenodd in (False, True):
        assert not _violation(_screen, p, evenodd)
