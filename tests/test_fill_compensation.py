"""Area-compensated flattening for fills (kernels/flatten.py, "Fills").

Property: on random smooth closed cubic shapes and circles, the fill's
polygon gives every pixel its exact area (bezraster.testing.oracle: shapely
on a 1e-4 px sampling of the curves, independent of the kernels) within
mean 1/255 over the outline's pixels and 3/255 at worst.  The same check
fails when the compensation is wrong: vertices moved by 2s instead of 2s/3
(s the sagitta; ``scale`` 3) or not at all (``scale`` 0, the loosened
chords left inside the curve).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import oracle as o
from bezraster.kernels import flatten as K
from bezraster.path import Path

TOL = 0.01  # the default tolerance
MEAN, MAX = 1.0, 3.0  # in 1/255


def _polygon_coverage(verbs, points, width, height, scale):
    """Coverage of the fill's polygon with the shifts times ``scale``."""
    import bezraster as br
    clip = np.array([-1.0, -1.0, width + 1.0, height + 1.0])
    loose = (K.FILL_SAGITTA * TOL, K.FILL_AREA * TOL, 0.0, float(scale))
    verts, starts = K.flatten_fill(verbs, np.ascontiguousarray(points), TOL, clip, True, loose)
    pv, pp = [], []
    for a, b in zip(starts[:-1], starts[1:]):
        pv += [o.MOVE] + [o.LINE] * (b - a - 1) + [o.CLOSE]
        pp.append(verts[a:b])
    poly = Path.from_arrays(np.array(pv, dtype=np.uint8), np.vstack(pp))
    return br.coverage_mask(poly, width, height, "nonzero", True, TOL)


def _errors(verbs, points, width, height, scale=1.0):
    exact = o.exact_coverage(verbs, points, width, height)
    err = (_polygon_coverage(verbs, points, width, height, scale) - exact) * 255
    edge = (exact > o.EDGE_EPS) & (exact < 1 - o.EDGE_EPS)
    return float(np.abs(err[edge]).mean()), float(np.abs(err).max())


def _blob(seed, radius, knots):
    rng = np.random.default_rng(seed)
    c = 2 + radius + rng.uniform(0, 1, 2)
    verbs, points = o.random_blob(rng, c, radius, knots)
    size = int(math.ceil(2 * radius + 5))
    return verbs, points, size, size


def _ellipse(rx, ry, fx, fy):
    k = 4.0 / 3.0 * (math.sqrt(2.0) - 1.0)
    cx, cy = 2 + rx + fx, 2 + ry + fy
    pts = [(cx + rx, cy), (cx + rx, cy + k * ry), (cx + k * rx, cy + ry), (cx, cy + ry),
           (cx - k * rx, cy + ry), (cx - rx, cy + k * ry), (cx - rx, cy),
           (cx - rx, cy - k * ry), (cx - k * rx, cy - ry), (cx, cy - ry),
           (cx + k * rx, cy - ry), (cx + rx, cy - k * ry), (cx + rx, cy)]
    verbs = np.array([o.MOVE] + [o.CUBIC] * 4 + [o.CLOSE], dtype=np.uint8)
    return verbs, np.array(pts), int(2 * rx + 6), int(2 * ry + 6)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), radius=st.floats(3.0, 40.0),
       knots=st.integers(4, 10))
def test_random_blobs_keep_their_pixel_areas(seed, radius, knots):
    mean, worst = _errors(*_blob(seed, radius, knots))
    assert mean <= MEAN and worst <= MAX, (mean, worst)


@settings(max_examples=25, deadline=None)
@given(rx=st.floats(1.5, 60.0), ry=st.floats(1.5, 60.0), fx=st.floats(0, 1),
       fy=st.floats(0, 1))
def test_ellipses_keep_their_pixel_areas(rx, ry, fx, fy):
    mean, worst = _errors(*_ellipse(rx, ry, fx, fy))
    assert mean <= MEAN and worst <= MAX, (mean, worst)


@pytest.mark.parametrize("scale", [3.0, 0.0])
def test_a_wrong_compensation_is_caught(scale):
    """Shifts of 2s (scale 3) or none (scale 0) fail the same bounds."""
    cases = [_blob(7, 20.0, 6), _blob(11, 35.0, 8), _ellipse(30.0, 17.0, 0.3, 0.6)]
    failed = 0
    for case in cases:
        assert _errors(*case, 1.0)[0] <= MEAN
        mean, worst = _errors(*case, scale)
        failed += mean > MEAN or worst > MAX
    assert failed == len(cases)


def test_fills_use_the_compensated_polygon():
    """What the rasterizer fills is flatten_fill's polygon at scale 1."""
    import bezraster as br
    verbs, points, w, h = _ellipse(20.0, 9.0, 0.25, 0.5)
    got = br.coverage_mask(o.as_br_path(verbs, points), w, h, "nonzero", True, TOL)
    np.testing.assert_allclose(got, _polygon_coverage(verbs, points, w, h, 1.0), atol=1e-12)


def test_fewer_vertices_than_chords_within_tol():
    verbs, points, w, h = _ellipse(40.0, 25.0, 0.0, 0.0)
    clip = np.array([-1.0, -1.0, w + 1.0, h + 1.0])
    plain, _ = K.flatten_fill(verbs, points, TOL, clip, False, (TOL, 0.0, 0.0, 0.0))
    fill, _ = K.fill_flatten(verbs, points, TOL, clip)
    assert len(fill) < 0.8 * len(plain)


def test_corners_stay_put_and_smooth_joins_move_out():
    """Curve ends at corners are vertices as given; a smooth join of two
    curves moves outward like a vertex inside a curve."""
    verbs = np.array([o.MOVE, o.QUAD, o.QUAD, o.CLOSE], dtype=np.uint8)
    points = np.array([(2.0, 2.0), (30.0, 2.0), (30.0, 16.0), (30.0, 30.0), (2.0, 30.0)])
    clip = np.array([-1.0, -1.0, 41.0, 41.0])
    verts, _ = K.fill_flatten(verbs, points, TOL, clip)
    assert verts[0].tolist() == [2.0, 2.0] and verts[-1].tolist() == [2.0, 30.0]
    join = verts[np.argmin(np.abs(verts[:, 1] - 16.0))]
    assert abs(join[1] - 16.0) < TOL and 30.0 < join[0] < 30.0 + TOL * K.FILL_SAGITTA
    plain, _ = K.flatten_fill(verbs, points, TOL, clip, True, (TOL, 1e-9, 0.0, 0.0))
    assert [30.0, 16.0] in plain.tolist()  # the same vertex, unmoved


def _loose_count_by_pow(x0, y0, x1, y1, x2, y2, x3, y3, tol, loose):
    """_loose_count as first written: the cube root by pow."""
    ux, uy = 3.0 * x1 - 2.0 * x0 - x3, 3.0 * y1 - 2.0 * y0 - y3
    vx, vy = 3.0 * x2 - x0 - 2.0 * x3, 3.0 * y2 - y0 - 2.0 * y3
    d2 = (max(ux * ux, vx * vx) + max(uy * uy, vy * vy)) / 16.0
    if d2 <= tol * tol:
        return 1
    l2 = (x3 - x0) ** 2 + (y3 - y0) ** 2
    if d2 <= loose[0] * loose[0] and d2 * l2 <= loose[1] * loose[1]:
        return 1
    ax, ay = x0 - 2.0 * x1 + x2, y0 - 2.0 * y1 + y2
    bx, by = x1 - 2.0 * x2 + x3, y1 - 2.0 * y2 + y3
    m = 0.75 * math.sqrt(max(ax * ax + ay * ay, bx * bx + by * by))
    fine = math.sqrt(m / tol)
    p = (math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2) + math.sqrt((x2 - x1) ** 2 + (y2 - y1) ** 2)
         + math.sqrt((x3 - x2) ** 2 + (y3 - y2) ** 2))
    c = min(fine, max(math.sqrt(m / loose[0]), (m * p / loose[1]) ** (1.0 / 3.0)))
    return 1000000000 if c > 1e9 else max(1, int(math.ceil(c)))


def test_loose_counts_are_the_cube_roots_pow_gives():
    """_loose_count finds ceil of the cube root by comparing with cubes; the
    counts (and so the vertices) are those of pow, at every scale."""
    rng = np.random.default_rng(5)
    loose = (K.FILL_SAGITTA * TOL, K.FILL_AREA * TOL, 0.0, 1.0)
    for scale in (0.05, 1.0, 13.0, 300.0, 1e5, 1e9):
        for pts in rng.uniform(0.0, scale, (4000, 8)):
            assert (K._loose_count(*pts, TOL, loose)
                    == _loose_count_by_pow(*pts, TOL, loose)), (scale, pts)


def test_cube_comparisons_defer_to_pow_at_a_cube():
    """Where x is a cube within the margin, _ceil_cbrt_between says 0 (ask
    pow); just beyond the margin it decides."""
    assert K._ceil_cbrt_between(27.0, 1.0, 9.0) == 0.0
    assert K._ceil_cbrt_between(27.0 * (1 + 1e-9), 1.0, 9.0) == 4.0
    assert K._ceil_cbrt_between(27.0 * (1 - 1e-9), 1.0, 9.0) == 3.0
    assert K._ceil_cbrt_between(1e6, 1.0, 9.0) == 9.0  # capped by hi
    assert K._ceil_cbrt_between(2.0, 5.0, 9.0) == 5.0  # raised to lo
    assert K._ceil_cbrt_between(1e12, 1.0, 1e6) == 0.0  # too many cubes: pow
