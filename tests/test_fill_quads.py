"""A fill's quadratics (kernels/flatten.py, "Fills"): glyph outlines.

Quadratics are flattened as their degree-elevated cubics, compensated,
the pieces at fixed ends within the tolerance and the stretch between
loosened.  Checked against the exact-area oracle (bezraster.testing.oracle,
independent of the kernels) on random closed quadratic splines, smooth
(TrueType-style, every join smooth) and cornered (every join a corner), to
test_fill_compensation.py's bounds; a wrong compensation fails them; no
more vertices than the same curves given as cubics; and a quadratic
reaching far off the canvas is culled, not cut into a million pieces.
(These held a closed-form quadratic flattener too, taken back:
docs/measurements.md, session 10.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import oracle as o
from bezraster.kernels import flatten as K
from test_fill_compensation import MAX, MEAN, TOL, _errors


def _quad_blob(seed, radius, knots, corners):
    """A closed quadratic spline around a star-shaped random polygon:
    smooth (on-curve points at the edges' midpoints, the polygon's vertices
    as controls) or cornered (on-curve points at the vertices, each
    control pushed out from its edge's midpoint)."""
    rng = np.random.default_rng(seed)
    size = int(math.ceil(2 * radius + 8))
    centre = 4 + radius + rng.uniform(0, 1, 2)
    while True:
        ang = np.sort(rng.uniform(0, 2 * np.pi, knots))
        rad = radius * rng.uniform(0.5, 1.0, knots)
        poly = centre + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
        nxt = np.roll(poly, -1, axis=0)
        if corners:
            mid = (poly + nxt) / 2
            d = nxt - poly
            out = np.column_stack([d[:, 1], -d[:, 0]])  # outward for a counter-clockwise ring
            ctrl = mid + out * rng.uniform(-0.1, 0.35, (knots, 1))
            pts = [poly[0]] + [p for i in range(knots) for p in (ctrl[i], nxt[i])]
        else:
            mid = (poly + nxt) / 2
            pts = [mid[-1]] + [p for i in range(knots) for p in (poly[i], mid[i])]
        verbs = np.array([o.MOVE] + [o.QUAD] * knots + [o.CLOSE], dtype=np.uint8)
        points = np.array(pts)
        if shapely.LinearRing(o.path_rings(verbs, points)[0]).is_simple:
            return verbs, points, size, size


def _as_cubics(verbs, points):
    """The same curves as degree-elevated cubics (the general path)."""
    cv, cp, p = [], [], 0
    for v in verbs:
        if v == o.MOVE:
            cv.append(o.MOVE)
            cp.append(points[p])
            p += 1
        elif v == o.QUAD:
            a, q, b = cp[-1], points[p], points[p + 1]
            cv.append(o.CUBIC)
            cp += [(a + 2 * q) / 3, (2 * q + b) / 3, b]
            p += 2
        else:
            cv.append(v)
    return np.array(cv, dtype=np.uint8), np.array(cp)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), radius=st.floats(2.0, 40.0),
       knots=st.integers(3, 12), corners=st.booleans())
def test_random_quadratic_splines_keep_their_pixel_areas(seed, radius, knots, corners):
    mean, worst = _errors(*_quad_blob(seed, radius, knots, corners))
    assert mean <= MEAN and worst <= MAX, (mean, worst)


@pytest.mark.parametrize("scale", [3.0, 0.0])
def test_a_wrong_compensation_of_quadratics_is_caught(scale):
    cases = [_quad_blob(3, 25.0, 7, False), _quad_blob(4, 30.0, 6, True),
             _quad_blob(5, 18.0, 9, False)]
    failed = 0
    for case in cases:
        assert _errors(*case, 1.0)[0] <= MEAN
        mean, worst = _errors(*case, scale)
        failed += mean > MEAN or worst > MAX
    assert failed == len(cases)


def test_no_more_vertices_than_the_general_path():
    quads = cubics = 0
    for seed in range(40):
        verbs, points, w, h = _quad_blob(seed, 3.0 + seed, 4 + seed % 8, seed % 2 == 1)
        clip = (-1.0, -1.0, w + 1.0, h + 1.0)
        quads += len(K.fill_flatten(verbs, points, TOL, clip)[0])
        cubics += len(K.fill_flatten(*_as_cubics(verbs, points), TOL, clip)[0])
    assert quads <= cubics


def test_curves_far_off_the_canvas_take_the_general_path():
    """A quadratic reaching 1e12 px away would need ~1e6 tol pieces: it is
    culled instead, into a handful of chords."""
    verbs = np.array([o.MOVE, o.QUAD, o.LINE, o.CLOSE], dtype=np.uint8)
    points = np.array([(5.0, 5.0), (1e12, 3e11), (20.0, 30.0), (5.0, 30.0)])
    verts, _ = K.fill_flatten(verbs, points, TOL, (-1.0, -1.0, 41.0, 41.0))
    assert len(verts) < 200
    assert verts[0].tolist() == [5.0, 5.0] and [20.0, 30.0] in verts.tolist()
