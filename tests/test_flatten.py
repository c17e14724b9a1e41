"""Tests of bezraster.flatten.flatten_curve: the flatness guarantee, exact end
points, and segment economy against Wang's formula.

The guarantee is checked as a sampled Hausdorff distance, both ways:
  * curve -> polyline: many curve samples, each at its exact distance to the
    polyline (shapely's STRtree of the segments);
  * polyline -> curve: each vertex at its distance to the curve, found by a
    local minimisation around every dense curve sample that could be the
    nearest (an upper bound: it is the distance to an actual curve point).
Curve points are computed here by de Casteljau, independently of
bezraster.bezier.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.kernels

flatten = pytest.importorskip("bezraster.flatten")
flatten_curve = flatten.flatten_curve

SETTINGS = settings(deadline=None, max_examples=150)


# ---------------------------------------------------------------- references

def curve_points(ctrl: np.ndarray, ts: np.ndarray) -> np.ndarray:
    work = np.broadcast_to(ctrl, (len(ts),) + ctrl.shape)
    t = ts[:, None, None]
    while work.shape[1] > 1:
        work = (1 - t) * work[:, :-1] + t * work[:, 1:]
    return work[:, 0]


def wang_count(ctrl: np.ndarray, tol: float) -> int:
    """Wang's formula: ceil(sqrt(d(d-1)/8 * max_i |P_i - 2P_{i+1} + P_{i+2}| / tol)),
    at least 1 (a flat curve still needs one segment)."""
    d = len(ctrl) - 1
    if d < 2:
        return 1
    second = ctrl[:-2] - 2 * ctrl[1:-1] + ctrl[2:]
    m = float(np.hypot(second[:, 0], second[:, 1]).max())
    return max(1, math.ceil(math.sqrt(d * (d - 1) / 8 * m / tol)))


def curve_to_polyline(samples: np.ndarray, poly: np.ndarray) -> float:
    """Largest distance from a curve sample to the polyline."""
    segments = shapely.linestrings(np.stack([poly[:-1], poly[1:]], axis=1))
    tree = shapely.STRtree(segments)
    _, dist = tree.query_nearest(shapely.points(samples), return_distance=True, all_matches=False)
    return float(dist.max())


def polyline_to_curve(poly: np.ndarray, ctrl: np.ndarray, ts: np.ndarray, samples: np.ndarray) -> float:
    """Largest distance from a polyline vertex to the curve.

    For each vertex v with nearest sample at distance r, the true nearest
    curve point lies within r of v and within half a sample step of some
    sample, so every sample within r + max step of v is a candidate; the
    distance is minimised by golden-section search over each candidate's two
    neighbouring parameter steps.
    """
    tree = shapely.STRtree(shapely.points(samples))
    verts = shapely.points(poly)
    _, near = tree.query_nearest(verts, return_distance=True, all_matches=False)
    step = float(np.hypot(*np.diff(samples, axis=0).T).max())
    which, k = tree.query(verts, predicate="dwithin", distance=near + step + 1e-12)
    lo = ts[np.maximum(k - 1, 0)]
    hi = ts[np.minimum(k + 1, len(ts) - 1)]
    target = poly[which]

    def dist(t):
        return np.hypot(*(curve_points(ctrl, t) - target).T)

    g = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        a = hi - g * (hi - lo)
        b = lo + g * (hi - lo)
        left = dist(a) < dist(b)
        hi = np.where(left, b, hi)
        lo = np.where(left, lo, a)
    best = np.minimum(dist(lo), near[which])
    per_vertex = np.full(len(poly), np.inf)
    np.minimum.at(per_vertex, which, best)
    return float(per_vertex.max())


def check_flattening(ctrl: np.ndarray, tol: float) -> tuple[int, float, float]:
    """Flatten and assert the guarantee; return (segments, d_curve, d_vertices)."""
    ctrl = np.ascontiguousarray(ctrl, dtype=np.float64)
    poly = flatten_curve(ctrl, tol)
    assert poly.ndim == 2 and poly.shape[1] == 2 and len(poly) >= 2
    assert np.isfinite(poly).all()
    # Starts and ends exactly at the end points.
    assert np.array_equal(poly[0], ctrl[0]) and np.array_equal(poly[-1], ctrl[-1])
    segments = len(poly) - 1
    n = min(max(4001, 40 * segments, 10 * wang_count(ctrl, tol) + 1), 200_001)
    ts = np.linspace(0.0, 1.0, n)
    samples = curve_points(ctrl, ts)
    d_curve = curve_to_polyline(samples, poly)
    d_vertices = polyline_to_curve(poly, ctrl, ts, samples)
    # Slack for rounding only (coordinates up to 1e4 -> 1e-6, tolerance >= 0.01).
    slack = 1e-10 * max(1.0, float(np.abs(ctrl).max()))
    assert d_curve <= tol + slack, f"curve sample {d_curve} from the polyline, tol {tol}, ctrl {ctrl.tolist()}"
    assert d_vertices <= tol + slack, f"vertex {d_vertices} from the curve, tol {tol}, ctrl {ctrl.tolist()}"
    return segments, d_curve, d_vertices


# ---------------------------------------------------------------- strategies

# Magnitudes below 1e-30 become 0: subnormal coordinates make GEOS's STRtree
# (used by the checks above) drop geometries; the flattener is not at issue.
unit = st.floats(-1.0, 1.0).map(lambda v: 0.0 if abs(v) < 1e-30 else v)
tolerances = st.floats(0.01, 2.0)
sizes = st.sampled_from([1.0, 10.0, 300.0, 5e3])
offsets = st.tuples(unit, unit).map(lambda xy: (xy[0] * 5e3, xy[1] * 5e3))


@st.composite
def random_curves(draw, degrees=(2, 3)):
    degree = draw(st.sampled_from(degrees))
    pts = np.array(draw(st.lists(st.tuples(unit, unit), min_size=degree + 1, max_size=degree + 1)))
    return pts * draw(sizes) + np.array(draw(offsets))


@st.composite
def cusp_cubics(draw):
    """x'(t0) = y'(t0) = 0: in power form c = -2 b t0 - 3 a t0^2 per axis."""
    t0 = draw(st.floats(0.0, 1.0))
    size = draw(sizes)
    rows = []
    for _ in range(2):
        a, b = draw(unit) * size, draw(unit) * size
        rows.append((0.0, -2 * b * t0 - 3 * a * t0 * t0, b, a))
    (x0, cx, bx, ax), (y0, cy, by, ay) = rows
    p1 = (x0 + cx / 3, y0 + cy / 3)
    p2 = (p1[0] + (cx + bx) / 3, p1[1] + (cy + by) / 3)
    p3 = (x0 + cx + bx + ax, y0 + cy + by + ay)
    return np.array([(x0, y0), p1, p2, p3]) + np.array(draw(offsets))


@st.composite
def loop_cubics(draw):
    """Control polygon crossing itself: P1 beyond P3's side, P2 beyond P0's."""
    w = draw(sizes)
    p = np.array([(0.0, 0.0), (1.3 + 0.7 * draw(unit), 1 + 0.5 * draw(unit)),
                  (-0.3 + 0.7 * draw(unit), 1 + 0.5 * draw(unit)), (1.0, 0.0)]) * w
    angle = draw(st.floats(0, 2 * math.pi))
    rot = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    return p @ rot.T + np.array(draw(offsets))


@st.composite
def near_coincident(draw, degrees=(2, 3)):
    degree = draw(st.sampled_from(degrees))
    base = np.array(draw(offsets))
    spread = 10.0 ** draw(st.integers(-12, -2))
    jitter = np.array(draw(st.lists(st.tuples(unit, unit), min_size=degree + 1, max_size=degree + 1)))
    return base + spread * jitter


@st.composite
def collinear_beyond_ends(draw, degrees=(2, 3)):
    """Points on a line, inner control points allowed beyond the end points
    (the curve runs past an end and turns back), plus an optional tiny bend."""
    degree = draw(st.sampled_from(degrees))
    inner = draw(st.lists(st.floats(-1.5, 2.5), min_size=degree - 1, max_size=degree - 1))
    u = np.array([0.0] + inner + [1.0])
    direction = np.array(draw(st.tuples(unit, unit))) * draw(sizes)
    normal = np.array([-direction[1], direction[0]])
    bend = draw(st.sampled_from([0.0, 1e-9, 1e-6, 1e-3]))
    wiggle = np.array(draw(st.lists(unit, min_size=degree + 1, max_size=degree + 1)))
    return np.array(draw(offsets)) + u[:, None] * direction + (bend * wiggle)[:, None] * normal


quads_and_cubics = st.one_of(
    random_curves(), cusp_cubics(), loop_cubics(), near_coincident(), collinear_beyond_ends())
higher_degree = st.one_of(
    random_curves(degrees=(4, 5)), near_coincident(degrees=(4, 5)), collinear_beyond_ends(degrees=(4, 5)))


# ---------------------------------------------------------------- properties

@SETTINGS
@given(quads_and_cubics, tolerances)
def test_quadratics_and_cubics_are_flat_within_tolerance(ctrl, tol):
    segments, _, _ = check_flattening(ctrl, tol)
    assert segments <= wang_count(ctrl, tol)


@SETTINGS
@given(higher_degree, tolerances)
def test_degree_4_and_5_are_flat_within_tolerance(ctrl, tol):
    segments, _, _ = check_flattening(ctrl, tol)
    assert segments <= wang_count(ctrl, tol)


@pytest.mark.parametrize("ctrl", [
    [(0, 0), (100, 100), (0, 100), (100, 0)],            # cusp at t = 1/2
    [(0, 0), (300, 300), (-200, 300), (100, 0)],         # loop
    [(0, 0), (-50, 0), (150, 0), (100, 0)],              # collinear, beyond both ends
    [(5, 5), (5, 5), (5, 5), (5, 5)],                    # a point
    [(0, 0), (0, 0), (100, 50), (100, 50)],              # coincident control points
    [(0, 0), (40, 0)],                                   # a line
    [(1e4, 1e4), (-1e4, 1e4), (-1e4, -1e4), (1e4, -1e4)],  # big
])
@pytest.mark.parametrize("tol", [0.01, 0.25, 2.0])
def test_special_curves(ctrl, tol):
    ctrl = np.array(ctrl, dtype=float)
    segments, _, _ = check_flattening(ctrl, tol)
    assert segments <= wang_count(ctrl, tol)


def test_the_checks_catch_bad_polylines(monkeypatch):
    """The checker must be able to fail: each wrong polyline is caught by the
    check meant for it."""
    import sys

    this = sys.modules[__name__]
    good = flatten.flatten_curve
    ctrl = np.array([(0.0, 0.0), (100.0, 200.0), (200.0, -100.0), (300.0, 100.0)])
    tol = 0.25
    check_flattening(ctrl, tol)  # the real flattener passes

    def chord_only(c, t):
        return np.array([c[0], c[-1]])

    def spike(c, t):  # out 3 tol from a vertex and back: only the vertex check sees it
        p = good(c, t)
        k = len(p) // 2
        return np.vstack([p[: k + 1], p[k] + (0, 3 * t), p[k:]])

    def nudged_end(c, t):
        p = good(c, t).copy()
        p[-1, 0] = np.nextafter(p[-1, 0], np.inf)
        return p

    def halved(c, t):  # every other vertex: about twice the allowed error
        p = good(c, t)
        return np.vstack([p[:-1:2], p[-1:]])

    for fake, message in ((chord_only, "curve sample"), (spike, "vertex"),
                          (nudged_end, None), (halved, "curve sample")):
        monkeypatch.setattr(this, "flatten_curve", fake)
        with pytest.raises(AssertionError) as caught:
            check_flattening(ctrl, tol)
        if message:
            assert message in str(caught.value), fake.__name__


def test_invalid_input_is_refused():
    with pytest.raises(ValueError):
        flatten_curve(np.array([(0.0, 0.0), (1.0, math.nan)]), 0.1)
    with pytest.raises(ValueError):
        flatten_curve(np.array([(0.0, 0.0)]), 0.1)
    with pytest.raises(ValueError):
        flatten_curve(np.array([(0.0, 0.0), (1.0, 1.0)]), 0.0)


# ---------------------------------------------------------------- economy

ECONOMY_CUBICS = {
    "s-curve": [(0, 0), (100, 200), (200, -100), (300, 100)],
    "arch": [(0, 0), (50, 150), (250, 150), (300, 0)],
    "cusp": [(0, 0), (300, 300), (0, 300), (300, 0)],
    "loop": [(0, 0), (400, 300), (-100, 300), (300, 0)],
    "tight-loop": [(0, 0), (600, 100), (-300, 100), (300, 0)],
    "quarter-circle": [(100, 0), (100, 55.228475), (55.228475, 100), (0, 100)],
    "elevated-parabola": [(0, 0), (100, 200), (200, 200), (300, 0)],
    "elevated-parabola-2": [(0, 0), (33.333333, 66.666667), (133.333333, 100), (200, 0)],
    "nearly-straight": [(0, 0), (100, 1), (200, -1), (300, 0)],
    "straight": [(0, 0), (100, 100), (200, 200), (300, 300)],
    "collinear-beyond": [(0, 0), (-100, 0), (400, 0), (300, 0)],
    "coincident-start": [(0, 0), (0, 0), (300, 200), (300, 0)],
    "coincident-end": [(0, 0), (100, 250), (300, 0), (300, 0)],
    "flat-shoulder": [(0, 0), (10, 0), (290, 300), (300, 300)],
    "hairpin": [(0, 0), (1000, 10), (1000, -10), (0, 0)],
    "wide": [(-1e4, 0), (-3e3, 1e4), (3e3, -1e4), (1e4, 0)],
    "tiny": [(0, 0), (0.5, 1), (1, -1), (1.5, 0)],
    "offset-far": [(9000, 9000), (9100, 9200), (9200, 8800), (9300, 9000)],
    "near-cusp": [(0, 0), (300, 300), (0, 300.5), (300, 0)],
    "spike": [(0, 0), (150, 2000), (150, 2000), (300, 0)],
}
ECONOMY_TOLERANCES = (0.05, 0.25, 1.0)


def test_segment_economy_against_wangs_formula():
    rows, over = [], []
    for name, ctrl in ECONOMY_CUBICS.items():
        ctrl = np.array(ctrl, dtype=float)
        for tol in ECONOMY_TOLERANCES:
            segments, d_curve, d_vertices = check_flattening(ctrl, tol)
            wang = wang_count(ctrl, tol)
            rows.append((name, tol, segments, wang, d_curve, d_vertices))
            if segments > wang:
                over.append((name, tol, segments, wang))
    print(f"\n{'curve':<20} {'tol':>5} {'segments':>8} {'Wang':>6} {'max d(curve)':>13} {'max d(vertex)':>13}")
    for name, tol, segments, wang, d_curve, d_vertices in rows:
        print(f"{name:<20} {tol:>5} {segments:>8} {wang:>6} {d_curve:>13.3g} {d_vertices:>13.3g}")
    total = sum(r[2] for r in rows)
    print(f"{'total':<20} {'':>5} {total:>8} {sum(r[3] for r in rows):>6}")
    assert not over, f"more segments than Wang's bound: {over}"


@SETTINGS
@given(st.one_of(quads_and_cubics, higher_degree), tolerances)
def test_bezier_flatten_is_flatten_curve(ctrl, tol):
    from bezraster.bezier import Bezier

    np.testing.assert_array_equal(Bezier(ctrl).flatten(tol), flatten_curve(ctrl, tol))
