"""Tests for bezraster.shapes: hand-made examples of every kind, and random
cubics checked against independent numerical evidence (sampled curvature
signs, polyline self-crossing by shapely)."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString

import bezraster as br
from bezraster.shapes import classify_cubic, cusp, inflections, self_intersection

ARCH = [(0, 0), (30, 100), (70, 100), (100, 0)]
ONE_BEND = [(0, 0), (30, 100), (70, -100), (100, 0)]  # a x b = 0: linear inflection equation
CUSP = [(0, 0), (100, 100), (0, 100), (100, 0)]
LOOP = [(0, 0), (120, 100), (-20, 100), (100, 0)]
TWO_BENDS = [(0, 0), (80, 100), (20, 100), (100, 0)]  # between the arch and the cusp
COLLINEAR = [(0, 0), (10, 5), (-4, -2), (30, 15)]


def bezier_point(points, t):
    """De Casteljau, independent of the power form used by shapes."""
    p = np.asarray(points, dtype=float)
    t = np.asarray(t, dtype=float)[..., None]
    while len(p) > 1:
        p = [(1 - t) * p[i] + t * p[i + 1] for i in range(len(p) - 1)]
    return p[0]


def sampled_cross(points, n=4001):
    """B' x B'' from central finite differences of sampled points, t in [0,1]
    (the polynomial extends past the ends, so the differences stay central)."""
    h = 1e-4
    t = np.linspace(0.0, 1.0, n)
    pm, p0, pp = (bezier_point(points, t + d) for d in (-h, 0.0, h))
    d1 = (pp - pm) / (2 * h)
    d2 = (pp - 2 * p0 + pm) / (h * h)
    return d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]


def sign_changes(values, rel):
    """Sign changes of values, ignoring those with |v| <= rel * max|v|."""
    keep = values[np.abs(values) > rel * np.max(np.abs(values))]
    return int(np.count_nonzero(np.diff(np.sign(keep)) != 0))


def polyline_crosses_itself(points, n=3001):
    line = LineString(bezier_point(points, np.linspace(0.0, 1.0, n)))
    return not line.is_simple


def cross_at(points, t):
    """B' x B'' at t by central differences (independent of the formulas)."""
    return sampled_cross_at(points, np.array([t]))[0]


def sampled_cross_at(points, t):
    h = 1e-5
    pm, p0, pp = (bezier_point(points, t + d) for d in (-h, 0.0, h))
    d1 = (pp - pm) / (2 * h)
    d2 = (pp - 2 * p0 + pm) / (h * h)
    return d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]


# --- hand-made examples -------------------------------------------------------

@pytest.mark.parametrize("points, kind", [
    (ARCH, "arch"), (ONE_BEND, "one bend"), (CUSP, "cusp"), (LOOP, "loop"),
    (TWO_BENDS, "two bends"), (COLLINEAR, "collinear"),
    ([(5, 5)] * 4, "collinear"),
])
def test_hand_made_examples(points, kind):
    assert classify_cubic(points) == kind


def test_hand_made_examples_agree_with_independent_checks():
    for points, n_infl in [(ARCH, 0), (ONE_BEND, 1), (TWO_BENDS, 2), (LOOP, 0)]:
        assert sign_changes(sampled_cross(points), 1e-6) == n_infl
        assert len(inflections(points)) == n_infl
    assert polyline_crosses_itself(LOOP)
    for points in (ARCH, ONE_BEND, TWO_BENDS):
        assert not polyline_crosses_itself(points)


def test_one_bend_is_the_symmetric_midpoint():
    assert inflections(ONE_BEND) == [pytest.approx(0.5, abs=1e-15)]


def test_two_bends_values():
    # 14 t^2 - 14 t + 3 = 0 for TWO_BENDS (hand-derived): t = 1/2 -+ sqrt(28)/28
    r = math.sqrt(28) / 28
    assert inflections(TWO_BENDS) == pytest.approx([0.5 - r, 0.5 + r], abs=1e-14)


def test_cusp_parameter_and_speed():
    t = cusp(CUSP)
    assert t == pytest.approx(0.5, abs=1e-12)
    d = br.Bezier(CUSP).derivative().point(t)
    assert math.hypot(*d) <= 1e-9 * 100
    for points in (ARCH, ONE_BEND, LOOP, TWO_BENDS):
        assert cusp(points) is None


def test_loop_parameters_meet():
    t1, t2 = self_intersection(LOOP)
    assert 0 <= t1 < t2 <= 1
    assert np.allclose(bezier_point(LOOP, t1), bezier_point(LOOP, t2), atol=1e-9)
    for points in (ARCH, ONE_BEND, TWO_BENDS, CUSP):
        assert self_intersection(points) is None


def test_stationary_end_is_not_a_cusp_shape():
    points = [(0, 0), (0, 0), (70, 100), (100, 0)]
    assert cusp(points) == 0.0
    assert classify_cubic(points) == "arch"


def test_near_cusp_tolerance():
    eps = 1e-6  # control point moved by 1e-8 of the size: loop side / bend side
    loop_side = [(0, 0), (100 + eps, 100), (0 - eps, 100), (100, 0)]
    bend_side = [(0, 0), (100 - eps, 100), (0 + eps, 100), (100, 0)]
    assert classify_cubic(loop_side) == "loop"
    assert classify_cubic(bend_side) == "two bends"
    assert classify_cubic(loop_side, tol=1e-6) == "cusp"
    assert classify_cubic(bend_side, tol=1e-6) == "cusp"


@pytest.mark.parametrize("bad, exc, words", [
    ([(0, 0), (1, 1), (2, 2)], ValueError, "exactly 4"),
    ([(0, 0), (1, 1), (2, 2), (3, math.nan)], ValueError, "not finite"),
    ([(0, 0), (1, 1), (2, 2), (math.inf, 3)], ValueError, "not finite"),
    ([(0, 0, 0)] * 4, ValueError, "shape"),
    ([("a", 0)] * 4, TypeError, "numbers"),
])
def test_invalid_input(bad, exc, words):
    for fn in (classify_cubic, inflections, self_intersection, cusp):
        with pytest.raises(exc, match=words):
            fn(bad)


def test_invalid_tol():
    with pytest.raises(ValueError, match="tol"):
        classify_cubic(ARCH, tol=-1)
    with pytest.raises(TypeError, match="tol"):
        classify_cubic(ARCH, tol="x")


# --- random curves against independent checks ---------------------------------

coord = st.floats(-100, 100, allow_nan=False, allow_infinity=False)
cubic = st.lists(st.tuples(coord, coord), min_size=4, max_size=4)


def well_conditioned_curvature(points):
    """The sampled sign-change count does not depend on the noise threshold
    (no near-double root of the curvature, no root hugging an end)."""
    cross = sampled_cross(points)
    big = np.max(np.abs(cross))
    return (big > 0 and abs(cross[0]) > 1e-3 * big and abs(cross[-1]) > 1e-3 * big
            and sign_changes(cross, 1e-9) == sign_changes(cross, 1e-3))


def not_near_degenerate(points):
    p = np.asarray(points, dtype=float)
    size = np.max(np.ptp(p, axis=0))
    return size > 1.0 and not classify_cubic(points, tol=1e-3) in ("collinear", "cusp")


@settings(deadline=None, max_examples=300)
@given(cubic)
def test_inflection_count_matches_sampled_curvature(points):
    assume(not_near_degenerate(points))
    assume(well_conditioned_curvature(points))
    assert len(inflections(points)) == sign_changes(sampled_cross(points), 1e-9)


@settings(deadline=None, max_examples=300)
@given(cubic)
def test_inflections_are_sign_changes(points):
    assume(not_near_degenerate(points))
    for t in inflections(points):
        assume(0.01 < t < 0.99)
        lo, hi = sampled_cross_at(points, np.array([t - 1e-3, t + 1e-3]))
        assume(max(abs(lo), abs(hi)) > 1e-6 * max(1.0, np.max(np.abs(sampled_cross(points, 201)))))
        assert lo * hi < 0


@settings(deadline=None, max_examples=300)
@given(cubic)
def test_self_intersection_matches_polyline(points):
    assume(not_near_degenerate(points))
    found = self_intersection(points)
    # Independent of the closed form: near an end or tiny loops the polyline
    # check is unreliable, so skip crossings of the sampled curve that touch
    # the first/last 1% and curves whose loop (if any) spans under 2%.
    p = np.asarray(points, dtype=float)
    size = np.max(np.ptp(p, axis=0))
    ends = bezier_point(points, np.array([0.0, 1.0]))
    sample = bezier_point(points, np.linspace(0, 1, 2001))
    near_start = np.hypot(*(sample[40:] - ends[0]).T).min() < 0.01 * size
    near_end = np.hypot(*(sample[:-40] - ends[1]).T).min() < 0.01 * size
    assume(not near_start and not near_end)
    if found is not None:
        t1, t2 = found
        assume(t2 - t1 > 0.02)
        assert np.allclose(bezier_point(points, t1), bezier_point(points, t2),
                           atol=1e-7 * size)
    assert (found is not None) == polyline_crosses_itself(points)


@settings(deadline=None, max_examples=200)
@given(cubic)
def test_classification_matches_independent_evidence(points):
    assume(not_near_degenerate(points))
    assume(well_conditioned_curvature(points))
    kind = classify_cubic(points)
    if kind == "loop":
        t1, t2 = self_intersection(points)
        assume(t2 - t1 > 0.02 and t1 > 0.01 and t2 < 0.99)
        assert polyline_crosses_itself(points)
        return
    n = sign_changes(sampled_cross(points), 1e-9)
    assert kind == ("arch", "one bend", "two bends")[n]


@settings(deadline=None, max_examples=200)
@given(cubic, st.floats(-20, 20), st.floats(0, 2 * math.pi),
       st.tuples(coord, coord))
def test_classification_is_similarity_invariant(points, log2_scale, angle, shift):
    assume(not_near_degenerate(points))
    assume(well_conditioned_curvature(points))
    found = self_intersection(points)
    assume(found is None or (found[0] > 1e-6 and found[1] < 1 - 1e-6))
    c, s = math.cos(angle), math.sin(angle)
    k = 2.0 ** log2_scale
    moved = [(k * (c * x - s * y) + shift[0] * k, k * (s * x + c * y) + shift[1] * k)
             for x, y in points]
    assert classify_cubic(moved) == classify_cubic(points)
    assert inflections(moved) == pytest.approx(inflections(points), abs=1e-7)


def test_random_cubics_cover_every_common_kind():
    # Guards the property tests against vacuity: random cubics do produce
    # arches, one and two bends, and loops.
    rng = np.random.default_rng(1)
    kinds = {classify_cubic(rng.uniform(-100, 100, (4, 2))) for _ in range(2000)}
    assert {"arch", "one bend", "two bends", "loop"} <= kinds


def test_reexported():
    assert br.classify_cubic is classify_cubic
