"""Property tests of bezraster.bezier.Bezier.

References are computed independently of the module under test: the
Bernstein sum with math.comb, PostScript's coefficient formulas written out,
closed-form arc lengths, and dense composite Simpson quadrature of the speed
(scipy is not a dependency).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from bezraster.bezier import Bezier, bernstein_basis

SETTINGS = settings(deadline=None, max_examples=150)

# ---------------------------------------------------------------- strategies

# Magnitudes below 1e-30 become 0: products of such coordinates underflow,
# which says nothing about the geometry.
coord = st.floats(-1.0, 1.0).map(lambda v: 0.0 if abs(v) < 1e-30 else v)
scale = st.sampled_from([1e-3, 1.0, 37.0, 1e4])


@st.composite
def control_points(draw, min_degree=1, max_degree=7):
    degree = draw(st.integers(min_degree, max_degree))
    pts = draw(st.lists(st.tuples(coord, coord), min_size=degree + 1, max_size=degree + 1))
    s = draw(scale)
    return np.array(pts) * s


def extent(p: np.ndarray) -> float:
    """Coordinate scale of a control polygon, for relative tolerances."""
    return max(float(np.abs(p).max()), 1e-300)


# ---------------------------------------------------------------- references

def ref_points(p: np.ndarray, ts) -> np.ndarray:
    """B(t) by the Bernstein sum, independent of de Casteljau."""
    n = len(p) - 1
    t = np.asarray(ts, dtype=float)[:, None]
    out = np.zeros((len(t), 2))
    for i in range(n + 1):
        out += math.comb(n, i) * t ** i * (1 - t) ** (n - i) * p[i]
    return out


def ref_speed(p: np.ndarray, ts) -> np.ndarray:
    """|B'(t)| from the hodograph n (P_{i+1} - P_i) by the Bernstein sum."""
    v = ref_points(len(p[1:]) * (p[1:] - p[:-1]), ts) if len(p) > 2 else \
        np.repeat(((p[1] - p[0]))[None], len(ts), axis=0)
    return np.hypot(v[:, 0], v[:, 1])


def simpson(f, a: float, b: float, intervals: int) -> float:
    """Composite Simpson rule with an even number of intervals."""
    ts = np.linspace(a, b, intervals + 1)
    y = f(ts)
    h = (b - a) / intervals
    return h / 3 * (y[0] + y[-1] + 4 * y[1:-1:2].sum() + 2 * y[2:-1:2].sum())


def quadratic_length(p0, p1, p2) -> float:
    """Closed-form arc length of a quadratic Bezier.

    B'(t) = A + B t with A = 2 (P1 - P0), B = 2 (P0 - 2 P1 + P2), so
    |B'|^2 = a t^2 + b t + c, a = |B|^2, b = 2 A.B, c = |A|^2.  With
    u = t + b / 2a and k^2 = c/a - (b/2a)^2 (> 0 unless the points are
    collinear), the integral of sqrt(a) sqrt(u^2 + k^2) du is
    sqrt(a)/2 [u sqrt(u^2 + k^2) + k^2 asinh(u / k)].
    """
    ax, ay = 2 * (p1[0] - p0[0]), 2 * (p1[1] - p0[1])
    bx, by = 2 * (p0[0] - 2 * p1[0] + p2[0]), 2 * (p0[1] - 2 * p1[1] + p2[1])
    a = bx * bx + by * by
    b = 2 * (ax * bx + ay * by)
    c = ax * ax + ay * ay
    k2 = c / a - (b / (2 * a)) ** 2
    k = math.sqrt(k2)

    def prim(u):
        return 0.5 * math.sqrt(a) * (u * math.sqrt(u * u + k2) + k2 * math.asinh(u / k))

    u0 = b / (2 * a)
    return prim(1 + u0) - prim(u0)


def cross(o, a, b):
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - \
        (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])


# ---------------------------------------------------------------- evaluation

@SETTINGS
@given(control_points())
def test_end_points_are_interpolated_exactly(p):
    b = Bezier(p)
    assert b.point(0.0) == (p[0, 0], p[0, 1])
    assert b.point(1.0) == (p[-1, 0], p[-1, 1])
    ends = b.points([0.0, 1.0])
    assert np.array_equal(ends, p[[0, -1]])


@SETTINGS
@given(control_points(), st.lists(st.floats(0, 1), min_size=1, max_size=20))
def test_points_match_bernstein_sum(p, ts):
    b = Bezier(p)
    got = b.points(ts)
    assert got.shape == (len(ts), 2)
    np.testing.assert_allclose(got, ref_points(p, ts), rtol=0, atol=1e-12 * extent(p) * 2 ** b.degree)
    x, y = b.point(ts[0])
    assert isinstance(x, float) and isinstance(y, float)
    assert (x, y) == tuple(got[0])


@SETTINGS
@given(st.integers(0, 12), st.lists(st.floats(0, 1), min_size=1, max_size=50))
def test_bernstein_basis_is_a_partition_of_unity(degree, ts):
    basis = bernstein_basis(degree, ts)
    assert basis.shape == (len(ts), degree + 1)
    assert (basis >= 0).all()
    np.testing.assert_allclose(basis.sum(axis=1), 1.0, rtol=0, atol=1e-13)


@SETTINGS
@given(control_points(), st.lists(st.floats(0, 1), min_size=1, max_size=20))
def test_bernstein_basis_reproduces_the_curve(p, ts):
    basis = bernstein_basis(len(p) - 1, ts)
    np.testing.assert_allclose(basis @ p, Bezier(p).points(ts), rtol=0,
                               atol=1e-12 * extent(p) * 2 ** (len(p) - 1))


@SETTINGS
@given(control_points(), st.floats(0.01, 0.99))
def test_derivative_is_the_hodograph(p, t):
    b = Bezier(p)
    n = b.degree
    d = b.derivative()
    assert d.degree == max(n - 1, 1)
    # End tangents lie along P0P1 and P(n-1)Pn: B'(0) = n (P1 - P0), B'(1) = n (Pn - Pn-1).
    atol = 1e-12 * extent(p) * n * 2 ** n
    np.testing.assert_allclose(d.point(0.0), n * (p[1] - p[0]), rtol=0, atol=atol)
    np.testing.assert_allclose(d.point(1.0), n * (p[-1] - p[-2]), rtol=0, atol=atol)
    # Against a central difference of the curve itself (independent of the
    # hodograph formula); the error is h^2/6 |B'''| plus rounding / h.
    h = 1e-4
    fd = (np.array(b.point(t + h)) - np.array(b.point(t - h))) / (2 * h)
    third = n * (n - 1) * (n - 2) * 8 * extent(p)  # |B'''| <= n(n-1)(n-2) max|D^3 P|
    np.testing.assert_allclose(d.point(t), fd, rtol=0, atol=h * h / 6 * third + 1e-10 * extent(p))


def test_tangent_direction_at_the_ends():
    p = np.array([(0.0, 0.0), (2.0, 1.0), (5.0, -3.0), (4.0, 4.0)])
    d = Bezier(p).derivative()
    for at, chord in ((0.0, p[1] - p[0]), (1.0, p[3] - p[2])):
        v = np.array(d.point(at))
        assert abs(v[0] * chord[1] - v[1] * chord[0]) < 1e-12
        assert v @ chord > 0


def test_derivative_of_a_line_is_a_constant_curve():
    d = Bezier([(1.0, 2.0), (4.0, -2.0)]).derivative()
    assert d.degree == 1
    np.testing.assert_array_equal(d.control_points, [(3.0, -4.0), (3.0, -4.0)])


@SETTINGS
@given(control_points(), st.floats(0, 1), st.lists(st.floats(0, 1), min_size=1, max_size=10))
def test_split_halves_reproduce_the_curve(p, t, us):
    b = Bezier(p)
    left, right = b.split(t)
    assert left.degree == right.degree == b.degree
    us = np.array(us)
    atol = 1e-12 * extent(p) * 4 ** b.degree
    np.testing.assert_allclose(left.points(us), b.points(t * us), rtol=0, atol=atol)
    np.testing.assert_allclose(right.points(us), b.points(t + (1 - t) * us), rtol=0, atol=atol)
    assert np.array_equal(left.control_points[-1], right.control_points[0])
    assert np.array_equal(left.control_points[0], p[0])
    assert np.array_equal(right.control_points[-1], p[-1])


@SETTINGS
@given(control_points(max_degree=6), st.lists(st.floats(0, 1), min_size=1, max_size=10))
def test_elevate_and_reversed_keep_the_curve(p, ts):
    b = Bezier(p)
    e = b.elevate()
    assert e.degree == b.degree + 1
    ts = np.array(ts)
    atol = 1e-12 * extent(p) * 2 ** b.degree
    np.testing.assert_allclose(e.points(ts), b.points(ts), rtol=0, atol=atol)
    np.testing.assert_allclose(b.reversed().points(1 - ts), b.points(ts), rtol=0, atol=atol)


# ---------------------------------------------------------------- power basis

@SETTINGS
@given(control_points(max_degree=8), st.lists(st.floats(0, 1), min_size=1, max_size=10))
def test_coefficient_round_trip(p, ts):
    b = Bezier(p)
    c = b.coefficients()
    assert c.shape == p.shape
    back = Bezier.from_coefficients(c).control_points
    np.testing.assert_allclose(back, p, rtol=0, atol=1e-9 * extent(p))
    # The power form evaluates to the same curve (Horner, highest first).
    ts = np.array(ts)[:, None]
    horner = np.zeros((len(ts), 2))
    for row in c[::-1]:
        horner = horner * ts + row
    np.testing.assert_allclose(horner, b.points(ts[:, 0]), rtol=0, atol=1e-9 * extent(p))


@SETTINGS
@given(control_points(max_degree=8))
def test_from_coefficients_round_trip(c):
    again = Bezier.from_coefficients(c).coefficients()
    np.testing.assert_allclose(again, c, rtol=0, atol=1e-9 * extent(c))


@SETTINGS
@given(control_points(min_degree=3, max_degree=3))
def test_cubic_coefficients_are_postscripts(p):
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = p
    cx = 3 * (x1 - x0)
    bx = 3 * (x2 - x1) - cx
    ax = x3 - x0 - cx - bx
    cy = 3 * (y1 - y0)
    by = 3 * (y2 - y1) - cy
    ay = y3 - y0 - cy - by
    expected = np.array([(x0, y0), (cx, cy), (bx, by), (ax, ay)])
    np.testing.assert_allclose(Bezier(p).coefficients(), expected, rtol=0, atol=1e-12 * extent(p))
    # ... and the inverse formulas x1 = x0 + cx/3, x2 = x1 + (cx + bx)/3, x3 = x0 + cx + bx + ax.
    inv = np.array([(x0, y0), (x0 + cx / 3, y0 + cy / 3),
                    (x0 + cx / 3 + (cx + bx) / 3, y0 + cy / 3 + (cy + by) / 3),
                    (x0 + cx + bx + ax, y0 + cy + by + ay)])
    np.testing.assert_allclose(Bezier.from_coefficients(expected).control_points, inv,
                               rtol=0, atol=1e-12 * extent(p))


def test_cubic_coefficients_worked_example():
    c = Bezier([(0, 0), (1, 1), (0, 1), (1, 0)]).coefficients()
    np.testing.assert_allclose(c, [(0, 0), (3, 3), (-6, -3), (4, 0)], atol=1e-15)


# ---------------------------------------------------------------- extent

@st.composite
def nearly_quadratic_cubics(draw):
    """Cubics whose derivative's t^2 coefficient is tiny: the a ~ 0 case."""
    q = np.array(draw(st.lists(st.tuples(coord, coord), min_size=3, max_size=3))) * draw(scale)
    c = np.array([q[0], q[0] / 3 + 2 * q[1] / 3, 2 * q[1] / 3 + q[2] / 3, q[2]])
    c[draw(st.integers(0, 3)), draw(st.integers(0, 1))] += draw(st.floats(-1e-9, 1e-9)) * extent(q)
    return c


@SETTINGS
@given(st.one_of(control_points(), nearly_quadratic_cubics()))
def test_bounds_are_tight(p):
    b = Bezier(p)
    xmin, ymin, xmax, ymax = b.bounds()
    samples = 100_001
    pts = ref_points(p, np.linspace(0, 1, samples))
    s = extent(p)
    # Contains every sampled point (rounding slack only).
    eps = 1e-12 * s * 2 ** b.degree
    assert (pts[:, 0] >= xmin - eps).all() and (pts[:, 0] <= xmax + eps).all()
    assert (pts[:, 1] >= ymin - eps).all() and (pts[:, 1] <= ymax + eps).all()
    # Attained: between samples a coordinate passes its extreme by at most
    # |x''| h^2 / 8, and |x''| <= n (n - 1) max |D^2 P| <= n (n - 1) 4 s.
    n = b.degree
    h = 1 / (samples - 1)
    gap = n * (n - 1) * 4 * s * h * h / 8 + eps
    assert pts[:, 0].min() - xmin <= gap and xmax - pts[:, 0].max() <= gap
    assert pts[:, 1].min() - ymin <= gap and ymax - pts[:, 1].max() <= gap


def test_bounds_of_a_known_cubic_are_inside_the_control_box():
    b = Bezier([(0, 0), (1, 1), (0, 1), (1, 0)])
    # y(t) = 3t - 3t^2 peaks at t = 1/2 with y = 3/4; x(t) = 3t - 6t^2 + 4t^3 is monotone.
    assert b.bounds() == pytest.approx((0.0, 0.0, 1.0, 0.75), abs=1e-15)


@SETTINGS
@given(control_points())
def test_convex_hull(p):
    b = Bezier(p)
    hull = b.convex_hull()
    s = extent(p)
    # Vertices are control points.
    for v in hull:
        assert (np.abs(p - v).max(axis=1) == 0).any()
    expected = shapely.MultiPoint([tuple(q) for q in p]).convex_hull
    if len(hull) >= 3:
        area = 0.5 * np.sum(cross(np.zeros(2), hull, np.roll(hull, -1, axis=0)))
        assert area > 0  # counter-clockwise
        assert area == pytest.approx(expected.area, rel=1e-9, abs=1e-12 * s * s)
        # Every control point and every curve point is inside (cross products).
        inside = np.vstack([p, b.points(np.linspace(0, 1, 501))])
        for a, c in zip(hull, np.roll(hull, -1, axis=0)):
            edge = np.hypot(*(c - a))
            assert (cross(a, c, inside) >= -1e-9 * s * edge).all()
    elif len(hull) == 2:  # collinear control points: the curve stays on the segment
        a, c = hull
        inside = b.points(np.linspace(0, 1, 501))
        assert expected.area <= 1e-9 * s * s
        proj = (inside - a) @ (c - a) / ((c - a) @ (c - a))
        assert (proj >= -1e-9).all() and (proj <= 1 + 1e-9).all()
    else:
        assert len(hull) == 1 and (p == hull[0]).all()


def test_convex_hull_degenerate_cases():
    square = Bezier([(0, 0), (1, 1), (0, 1), (1, 0)]).convex_hull()
    np.testing.assert_array_equal(square, [(0, 0), (1, 0), (1, 1), (0, 1)])
    line = Bezier([(0, 0), (2, 2), (1, 1), (3, 3)]).convex_hull()
    np.testing.assert_array_equal(line, [(0, 0), (3, 3)])
    point = Bezier([(5, 5), (5, 5), (5, 5)]).convex_hull()
    np.testing.assert_array_equal(point, [(5, 5)])


# ---------------------------------------------------------------- arc length

@SETTINGS
@given(st.integers(1, 8), st.tuples(coord, coord), st.tuples(coord, coord), scale)
def test_length_of_a_straight_line(degree, a, c, s):
    a, c = np.array(a) * s, np.array(c) * s
    pts = [a + (c - a) * i / degree for i in range(degree + 1)]
    expected = math.hypot(*(c - a))
    # Rounding the inner control points moves them by ~1e-16 of the coordinates'
    # size, off the line and off even spacing; the length is only defined to
    # 1e-9 when it is well above that (a 1e-18 segment at 1e-3 once failed).
    assume(expected > 1e-6 * max(np.abs(a).max(), np.abs(c).max()))
    assert Bezier(pts).length() == pytest.approx(expected, rel=1e-9, abs=1e-300)


@st.composite
def curved_quadratics(draw):
    q = np.array(draw(st.lists(st.tuples(coord, coord), min_size=3, max_size=3))) * draw(scale)
    # Away from collinear, where the asinh form degenerates (k -> 0).
    assume(abs(cross(q[0], q[1], q[2])) > 1e-3 * extent(q) ** 2)
    return q


@SETTINGS
@given(curved_quadratics())
def test_length_of_a_quadratic_closed_form(q):
    assert Bezier(q).length() == pytest.approx(quadratic_length(*q), rel=1e-9)


@SETTINGS
@given(curved_quadratics())
def test_length_of_an_elevated_quadratic(q):
    cubic = [q[0], q[0] / 3 + 2 * q[1] / 3, 2 * q[1] / 3 + q[2] / 3, q[2]]
    assert Bezier(cubic).length() == pytest.approx(quadratic_length(*q), rel=1e-9)


@SETTINGS
@given(control_points(min_degree=2, max_degree=6))
def test_length_against_dense_simpson_on_smooth_curves(p):
    speed = ref_speed(p, np.linspace(0, 1, 1001))
    assume(speed.min() > 0.05 * speed.max())  # smooth: far from any cusp
    coarse = simpson(lambda t: ref_speed(p, t), 0, 1, 2 ** 15)
    fine = simpson(lambda t: ref_speed(p, t), 0, 1, 2 ** 17)
    assert abs(coarse - fine) <= 1e-11 * fine  # the reference has converged
    assert Bezier(p).length() == pytest.approx(fine, rel=1e-9)


@st.composite
def turning_back_curves(draw):
    """Collinear control points in any order: the curve runs back and forth
    along a line, and its speed has kinks where it turns."""
    degree = draw(st.integers(2, 6))
    u = np.array(draw(st.lists(coord, min_size=degree + 1, max_size=degree + 1)))
    origin = np.array(draw(st.tuples(coord, coord)))
    direction = np.array(draw(st.tuples(coord, coord)))
    assume(np.hypot(*direction) > 1e-3)
    s = draw(scale)
    return (origin + u[:, None] * direction) * s


@SETTINGS
@given(turning_back_curves())
@example(np.array([[0.0, 0.0], [0.0, 4.92127736e-05], [0.0, -6.82411194e-05], [0.0, 0.000147638321]]))
def test_length_of_a_curve_turning_back_on_a_line(p):
    # Along the line the length is the total variation of the position:
    # the sum of |steps| between the turning points (roots of the derivative).
    origin, far = p[0], p[np.argmax(np.hypot(*(p - p[0]).T))]
    axis = far - origin
    assume(np.hypot(*axis) > 0)
    axis = axis / np.hypot(*axis)
    u = (p - origin) @ axis
    n = len(u) - 1
    coeffs = [math.comb(n, j) * sum((-1) ** (j - i) * math.comb(j, i) * u[i] for i in range(j + 1))
              for j in range(n + 1)]  # power basis, lowest first
    turns = [r.real for r in np.roots(np.polyder(coeffs[::-1]))
             if abs(r.imag) < 1e-9 and 0 < r.real < 1] if n > 1 else []
    ts = np.array(sorted([0.0, 1.0] + turns))
    pos = np.polyval(coeffs[::-1], ts)
    expected = float(np.abs(np.diff(pos)).sum())
    assert Bezier(p).length() == pytest.approx(expected, rel=1e-9, abs=1e-12 * extent(p))


def test_length_at_a_cusp():
    p = np.array([(0.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, 0.0)])
    assert ref_speed(p, [0.5])[0] < 1e-15  # the cusp: B'(1/2) = 0
    length = Bezier(p).length()
    assert math.isfinite(length)
    assert length == pytest.approx(simpson(lambda t: ref_speed(p, t), 0, 1, 2 ** 18), rel=1e-6)


@st.composite
def cusp_cubics(draw):
    """Cubics with B'(t0) = 0 built in the power basis: x' = c + 2 b t + 3 a t^2
    vanishes at t0 when c = -2 b t0 - 3 a t0^2 (same t0 for y)."""
    t0 = draw(st.floats(0.05, 0.95))
    s = draw(scale)
    rows = []
    for _ in range(2):
        a, b, x0 = (draw(coord) * s for _ in range(3))
        rows.append((x0, -2 * b * t0 - 3 * a * t0 * t0, b, a))
    (x0, cx, bx, ax), (y0, cy, by, ay) = rows
    x1, y1 = x0 + cx / 3, y0 + cy / 3
    x2, y2 = x1 + (cx + bx) / 3, y1 + (cy + by) / 3
    p = np.array([(x0, y0), (x1, y1), (x2, y2), (x0 + cx + bx + ax, y0 + cy + by + ay)])
    assume(np.abs(np.diff(p, axis=0)).max() > 1e-3 * s)
    return p, t0


@SETTINGS
@given(cusp_cubics())
def test_length_at_a_cusp_anywhere(case):
    p, t0 = case
    # The reference splits at the known cusp, so each side is smooth.
    ref = (simpson(lambda t: ref_speed(p, t), 0, t0, 2 ** 16)
           + simpson(lambda t: ref_speed(p, t), t0, 1, 2 ** 16))
    length = Bezier(p).length()
    assert math.isfinite(length)
    assert length == pytest.approx(ref, rel=1e-6)


@SETTINGS
@given(st.one_of(control_points(), cusp_cubics().map(lambda c: c[0])), st.floats(0, 1))
def test_t_at_length_round_trip(p, fraction):
    b = Bezier(p)
    total = b.length()
    assume(total > 1e-9 * extent(p))
    s = fraction * total
    t = b.t_at_length(s)
    assert 0.0 <= t <= 1.0
    assert b.split(t)[0].length() == pytest.approx(s, rel=0, abs=1e-9 * total)


@SETTINGS
@given(st.one_of(control_points(max_degree=5), cusp_cubics().map(lambda c: c[0])))
def test_equal_arc_length_steps_are_equal_along_the_curve(p):
    b = Bezier(p)
    total = b.length()
    assume(total > 1e-9 * extent(p))
    steps = 20
    ts = [b.t_at_length(total * (k / steps)) for k in range(steps + 1)]
    assert ts[0] == 0.0 and ts[-1] == 1.0
    assert all(t1 >= t0 for t0, t1 in zip(ts, ts[1:]))
    # Independent cumulative arc length: trapezoid rule on a dense grid.
    grid = np.linspace(0, 1, 2 ** 18 + 1)
    speed = ref_speed(p, grid)
    cumulative = np.concatenate([[0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(grid))])
    along = np.interp(ts, grid, cumulative)
    np.testing.assert_allclose(np.diff(along), total / steps, rtol=1e-3)


def test_t_at_length_limits():
    b = Bezier([(0, 0), (3, 4), (6, 0)])
    total = b.length()
    assert b.t_at_length(0.0) == 0.0
    assert b.t_at_length(total) == 1.0
    # Symmetric curve: half the length is reached at t = 1/2.
    assert b.t_at_length(total / 2) == pytest.approx(0.5, abs=1e-12)
    for bad in (-1e-3, total * 1.001, math.nan):
        with pytest.raises(ValueError):
            b.t_at_length(bad)
    assert Bezier([(1, 1), (1, 1)]).t_at_length(0.0) == 0.0


# ---------------------------------------------------------------- input errors

@pytest.mark.parametrize("bad, index", [
    ([(0, 0), (1, math.nan)], "1"),
    ([(math.inf, 0), (1, 1)], "0"),
    ([(0, 0), (1, 1), (2, -math.inf)], "2"),
])
def test_non_finite_points_are_refused_by_index(bad, index):
    with pytest.raises(ValueError, match=f"control point {index} .*not finite"):
        Bezier(bad)


@pytest.mark.parametrize("bad", [
    [(0, 0)], [], [0, 1, 2, 3], [(0, 0, 0), (1, 1, 1)], [[(0, 0), (1, 1)], [(2, 2), (3, 3)]],
    np.zeros((4, 1)),
])
def test_wrong_shapes_are_refused(bad):
    with pytest.raises(ValueError):
        Bezier(bad)


def test_non_numbers_are_refused():
    with pytest.raises(TypeError):
        Bezier([("a", 0), (1, 1)])
    with pytest.raises(TypeError):
        Bezier([(0, 0), (1, None)])


def test_other_bad_arguments():
    b = Bezier([(0, 0), (1, 1), (2, 0)])
    with pytest.raises(ValueError):
        b.point(math.nan)
    with pytest.raises(ValueError):
        b.points([0.5, math.inf])
    with pytest.raises(ValueError):
        b.split(1.5)
    with pytest.raises(ValueError):
        b.length(tolerance=0)
    with pytest.raises(ValueError):
        Bezier.from_coefficients([(0, 0), (1, math.nan)])


def test_control_points_are_a_read_only_copy():
    src = np.array([(0.0, 0.0), (1.0, 2.0), (3.0, 1.0)])
    b = Bezier(src)
    src[1] = (100.0, 100.0)
    assert b.control_points[1].tolist() == [1.0, 2.0]
    assert b.control_points.dtype == np.float64
    with pytest.raises(ValueError):
        b.control_points[0, 0] = 5.0
    assert b.degree == 2
    assert "Bezier" in repr(b)


def test_flatten_delegates_to_the_flattener():
    pytest.importorskip("bezraster.flatten")
    b = Bezier([(0, 0), (10, 20), (30, 20), (40, 0)])
    poly = b.flatten(0.1)
    assert poly.ndim == 2 and poly.shape[1] == 2 and len(poly) > 2
    assert np.array_equal(poly[0], [0, 0]) and np.array_equal(poly[-1], [40, 0])
