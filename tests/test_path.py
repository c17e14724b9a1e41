"""Path: builder semantics, arrays, constructors, transforms, shapes."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bezraster.path import (CIRCLE_K, CLOSE, CUBIC, LINE, MOVE, QUAD, Path,
                            points_per_verb)


def test_builder_records_verbs_and_points_and_returns_self():
    p = Path()
    assert p.move_to(1, 2) is p
    p.line_to(3, 4).quad_to(5, 6, 7, 8).cubic_to(9, 10, 11, 12, 13, 14).close()
    assert p.verbs.tolist() == [MOVE, LINE, QUAD, CUBIC, CLOSE]
    assert p.points.tolist() == [[1, 2], [3, 4], [5, 6], [7, 8], [9, 10], [11, 12], [13, 14]]
    assert p.verbs.dtype == np.uint8 and p.points.dtype == np.float64
    assert p.points.shape == (7, 2) and p.points.flags.c_contiguous


def test_curve_to_degree_is_number_of_points():
    p = Path().move_to(0, 0)
    p.curve_to([(1, 1)]).curve_to([(1, 2), (3, 4)]).curve_to([(1, 0)] * 3)
    p.curve_to([(1, 0)] * 4).curve_to([(2, 0)] * 7)
    assert p.verbs.tolist() == [MOVE, LINE, QUAD, CUBIC, 4, 7]
    assert len(p.points) == 1 + 1 + 2 + 3 + 4 + 7
    for bad in ([], [(0, 0)] * 255):
        with pytest.raises(ValueError, match="Path.curve_to: got"):
            Path().move_to(0, 0).curve_to(bad)
    with pytest.raises(ValueError, match=r"points\[1\].y=inf is not finite"):
        Path().move_to(0, 0).curve_to([(1, 1), (2, math.inf)])
    with pytest.raises(ValueError, match=r"points\[0\] has 3 coordinates"):
        Path().move_to(0, 0).curve_to([(1, 1, 1)])


@pytest.mark.parametrize("call", [
    lambda p: p.line_to(1, 2), lambda p: p.quad_to(1, 2, 3, 4),
    lambda p: p.cubic_to(1, 2, 3, 4, 5, 6), lambda p: p.curve_to([(1, 2)]),
    lambda p: p.close()])
def test_drawing_without_current_point_is_an_error(call):
    with pytest.raises(ValueError, match="no current point: call move_to first"):
        call(Path())


def test_errors_name_method_and_argument():
    with pytest.raises(ValueError, match=r"Path.cubic_to: x2=nan is not finite"):
        Path().move_to(0, 0).cubic_to(1, 2, math.nan, 3, 4, 5)
    with pytest.raises(ValueError, match=r"Path.move_to: y=-inf is not finite"):
        Path().move_to(0, -math.inf)
    with pytest.raises(TypeError, match=r"Path.line_to: x='3' is not a number"):
        Path().move_to(0, 0).line_to("3", 4)
    with pytest.raises(TypeError, match=r"Path.quad_to: y1=True is not a number"):
        Path().move_to(0, 0).quad_to(0, True, 1, 1)
    # numpy scalars are numbers
    Path().move_to(np.float32(1.5), np.int64(2)).line_to(np.float64(3), 4)


def test_a_failed_call_leaves_the_path_unchanged():
    p = Path().move_to(0, 0).line_to(1, 1)
    with pytest.raises(ValueError):
        p.cubic_to(1, 2, 3, 4, 5, math.nan)
    assert p.verbs.tolist() == [MOVE, LINE] and len(p.points) == 2


def test_after_close_drawing_starts_at_contour_start():
    p = Path().move_to(1, 1).line_to(5, 1).line_to(5, 5).close().line_to(9, 9)
    assert p.verbs.tolist() == [MOVE, LINE, LINE, CLOSE, MOVE, LINE]
    assert p.points[3].tolist() == [1, 1]
    assert p.points[4].tolist() == [9, 9]


def test_close_twice_is_one_close_and_moves_collapse():
    p = Path().move_to(0, 0).line_to(1, 0).close().close()
    assert p.verbs.tolist() == [MOVE, LINE, CLOSE]
    p = Path().move_to(0, 0).move_to(3, 3).line_to(4, 4)
    assert p.verbs.tolist() == [MOVE, LINE] and p.points[0].tolist() == [3, 3]
    p = Path().move_to(0, 0).line_to(1, 1).move_to(7, 7)  # trailing MOVE kept
    assert p.verbs.tolist() == [MOVE, LINE, MOVE] and p.points[-1].tolist() == [7, 7]
    assert Path().move_to(2, 2).close().verbs.tolist() == [MOVE, CLOSE]


def test_arrays_are_cached_read_only_and_refreshed_on_append():
    p = Path().move_to(0, 0).line_to(1, 1)
    v, pts = p.verbs, p.points
    assert p.verbs is v and p.points is pts
    with pytest.raises(ValueError):
        pts[0, 0] = 5
    p.line_to(2, 2)
    assert p.verbs is not v and len(p.points) == 3 and len(pts) == 2
    p.close()
    assert p.verbs.tolist() == [MOVE, LINE, LINE, CLOSE]


def test_from_arrays_round_trip_and_validation():
    p = Path().move_to(0, 0).curve_to([(1, 2), (3, 4), (5, 6), (7, 8)]).close().line_to(1, 1)
    q = Path.from_arrays(p.verbs, p.points)
    assert q == p
    q.line_to(5, 5)  # state resynced: continues the last contour
    assert q.verbs.tolist()[-2:] == [LINE, LINE]
    assert Path.from_arrays([], np.zeros((0, 2))).is_empty()
    mine = np.array(p.points)
    Path.from_arrays(p.verbs, mine)
    mine[0, 0] = 9.0  # the caller's array is copied, not frozen
    cases = [([MOVE, LINE], [[0, 0]], "consume 2 points"),
             ([LINE], [[0, 0]], "no MOVE before it"),
             ([MOVE, CLOSE, LINE], [[0, 0], [1, 1]], r"verbs\[2\]=1 has no MOVE"),
             ([MOVE, CLOSE, CLOSE], [[0, 0]], r"verbs\[2\]=255 has no MOVE"),
             ([MOVE, 300], [[0, 0]], "is not a verb code"),
             ([MOVE], [[0, math.nan]], r"points\[0\]"),
             ([MOVE], [[0, 0, 0]], "shape")]
    for verbs, pts, message in cases:
        with pytest.raises(ValueError, match=message):
            Path.from_arrays(np.array(verbs), np.array(pts, dtype=float))


def test_from_curves_joins_where_curves_meet():
    curves = [[(0, 0), (1, 1)], [(1, 1), (2, 0), (3, 3)], [(3, 3), (4, 4), (5, 4), (6, 0)],
              [(10, 10), (11, 11)]]
    p = Path.from_curves(curves)
    assert p.verbs.tolist() == [MOVE, LINE, QUAD, CUBIC, MOVE, LINE]
    closed = Path.from_curves(curves, closed=True)
    assert closed.verbs.tolist() == [MOVE, LINE, QUAD, CUBIC, CLOSE, MOVE, LINE, CLOSE]
    quintic = Path.from_curves([[(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5)]])
    assert quintic.verbs.tolist() == [MOVE, 5]


def test_from_curves_join_tolerance_is_relative():
    big = 1e6
    near = [[(0, 0), (big, big)], [(big + 1e-4, big), (0, big)]]   # 1e-10 relative
    far = [[(0, 0), (big, big)], [(big + 1e-2, big), (0, big)]]    # 1e-8 relative
    assert Path.from_curves(near).verbs.tolist() == [MOVE, LINE, LINE]
    assert Path.from_curves(far).verbs.tolist() == [MOVE, LINE, MOVE, LINE]
    # joined: the second curve starts exactly at the first one's end
    assert Path.from_curves(near).points[1].tolist() == [big, big]
    small = [[(0, 0), (1e-3, 0)], [(1e-3 + 5e-10, 0), (0, 1)]]     # absolute floor 1e-9
    assert Path.from_curves(small).verbs.tolist() == [MOVE, LINE, LINE]


@pytest.mark.parametrize("curves, message", [
    ([[(0, 0)]], r"curves\[0\] has 1 points"),
    ([[(0, 0), (1, 1)], [(1, 1), (2, math.nan)]], r"curves\[1\]\[1\].y=nan"),
    ([[(0, 0), (1,)]], r"curves\[0\]\[1\] has 1 coordinates"),
])
def test_from_curves_errors(curves, message):
    with pytest.raises(ValueError, match=message):
        Path.from_curves(curves)


finite = st.floats(-1e6, 1e6, allow_nan=False)


@settings(deadline=None, max_examples=60)
@given(st.lists(st.tuples(finite, finite), min_size=2, max_size=30),
       st.tuples(*[st.floats(-10, 10, allow_nan=False)] * 6))
def test_transformed_matches_numpy(pts, m):
    p = Path().move_to(*pts[0])
    for q in pts[1:]:
        p.line_to(*q)
    a, b, c, d, e, f = m
    expected = np.array([[a * x + c * y + e, b * x + d * y + f] for x, y in pts])
    got = p.transformed(m).points
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-6)


def test_transformed_composes():
    rng = np.random.default_rng(7)
    p = Path.circle(3, 4, 5).extend(Path.from_svg("M 0 0 C 10 20 30 40 50 0 Q 1 2 3 4 Z"))
    m1, m2 = rng.normal(size=6), rng.normal(size=6)

    def as3(m):
        a, b, c, d, e, f = m
        return np.array([[a, c, e], [b, d, f], [0, 0, 1]])

    both = as3(m2) @ as3(m1)  # m1 first, then m2
    m12 = (both[0, 0], both[1, 0], both[0, 1], both[1, 1], both[0, 2], both[1, 2])
    np.testing.assert_allclose(p.transformed(m1).transformed(m2).points,
                               p.transformed(m12).points, rtol=1e-12, atol=1e-12)
    assert p.transformed((1, 0, 0, 1, 0, 0)) == p
    assert p.transformed(m1).verbs.tolist() == p.verbs.tolist()


def test_transformed_validates_matrix():
    p = Path.rect(0, 0, 1, 1)
    with pytest.raises(ValueError, match="matrix has 5 entries"):
        p.transformed((1, 0, 0, 1, 0))
    with pytest.raises(ValueError, match=r"matrix\[4\]=nan"):
        p.transformed((1, 0, 0, 1, math.nan, 0))
    with pytest.raises(ValueError, match="overflow"):
        Path.rect(1e300, 0, 1, 1).transformed((1e10, 0, 0, 1, 0, 0))


def test_rect_geometry_and_zero_size():
    p = Path.rect(1, 2, 3, 4)
    assert p.verbs.tolist() == [MOVE, LINE, LINE, LINE, CLOSE]
    assert p.points.tolist() == [[1, 2], [4, 2], [4, 6], [1, 6]]
    assert Path.rect(1, 2, 0, 4).is_empty() and Path.circle(1, 1, 0).is_empty()
    for call in (lambda: Path.rect(0, 0, -1, 1), lambda: Path.circle(0, 0, -1),
                 lambda: Path.ellipse(0, 0, 1, -2)):
        with pytest.raises(ValueError, match="negative"):
            call()


def _on_curve_points(path):
    """Segment end points (MOVE points and every segment's last point)."""
    out, i = [], 0
    for v in path.verbs.tolist():
        n = points_per_verb(v)
        if n:
            out.append(path.points[i + n - 1].tolist())
        i += n
    return out


def test_shapes_follow_skia_point_order():
    skia = pytest.importorskip("skia")
    cases = [(Path.circle(10, 20, 5), lambda s: s.addCircle(10, 20, 5)),
             (Path.ellipse(10, 20, 5, 3), lambda s: s.addOval(skia.Rect(5, 17, 15, 23))),
             (Path.rect(1, 2, 3, 4), lambda s: s.addRect(skia.Rect(1, 2, 4, 6)))]
    for ours, build in cases:
        sk = skia.Path()
        build(sk)
        pts = [(p.x(), p.y()) for p in sk.getPoints(sk.countPoints())]
        verbs = sk.getVerbs()
        # skia's on-curve points: conics and lines end every other / every point
        on = [pts[0]]
        i = 1
        for v in verbs[1:]:
            step = {skia.Path.kLine_Verb: 1, skia.Path.kConic_Verb: 2}.get(v, 0)
            if step:
                on.append(pts[i + step - 1])
                i += step
        mine = _on_curve_points(ours)
        np.testing.assert_allclose(mine[:len(on)], on, atol=1e-12)


def test_circle_radial_error_of_quarter_arcs():
    r = 100.0
    p = Path.circle(0, 0, r)
    t = np.linspace(0, 1, 20001)[:, None]
    worst = 0.0
    for verb, c in p.segments():
        assert verb == CUBIC
        b = ((1 - t) ** 3 * c[0] + 3 * (1 - t) ** 2 * t * c[1]
             + 3 * (1 - t) * t ** 2 * c[2] + t ** 3 * c[3])
        worst = max(worst, float(np.abs(np.hypot(b[:, 0], b[:, 1]) - r).max() / r))
    print(f"\ncircle as 4 cubics (k = {CIRCLE_K:.10f}): max radial error {worst:.4%} of r")
    assert worst < 0.0006
    # A cubic cannot be a circular arc: a figure near zero means broken sampling.
    assert worst > 0.0001
    assert abs(CIRCLE_K - 0.5522847498) < 1e-10


def test_bounds_and_tight_bounds():
    p = Path.from_svg("M 0 0 Q 5 10 10 0")
    assert p.bounds() == (0, 0, 10, 10)
    assert p.tight_bounds() == pytest.approx((0, 0, 10, 5))
    assert Path().bounds() is None and Path().tight_bounds() is None
    assert Path.circle(1, 2, 3).tight_bounds() == pytest.approx((-2, -1, 4, 5))
    assert Path().move_to(3, 4).tight_bounds() == (3, 4, 3, 4)


def test_contours_and_segments():
    p = Path.from_svg("M 0 0 L 4 0 L 4 4 Z M 10 10 Q 11 11 12 10 M 20 20 Z")
    cs = list(p.contours())
    assert [c.closed for c in cs] == [True, False, True]
    assert cs[0].start == (0, 0) and [v for v, _ in cs[0].segments] == [LINE, LINE]
    assert cs[1].segments[0][1].tolist() == [[10, 10], [11, 11], [12, 10]]
    assert cs[2].segments == []
    segs = list(p.segments())
    assert [v for v, _ in segs] == [LINE, LINE, LINE, QUAD]  # closing line included
    assert segs[2][1].tolist() == [[4, 4], [0, 0]]


def test_to_svg_round_trips_and_repr():
    p = Path().move_to(0.1, -2).line_to(3, 1e-7).quad_to(1, 2, 3, 4).cubic_to(1, 2, 3, 4, 5, 6).close()
    assert Path.from_svg(p.to_svg()) == p
    assert p.to_svg(3).startswith("M 0.1 -2 L 3 1e-07")
    assert "Path('M 0.1 -2" in repr(p) and repr(Path()) == "Path()"
    with pytest.raises(ValueError, match="degree 4"):
        Path().move_to(0, 0).curve_to([(1, 1)] * 4).to_svg()


def test_extend_copy_len_eq():
    a = Path.rect(0, 0, 1, 1)
    b = Path().move_to(5, 5).line_to(6, 6)
    c = a.copy().extend(b)
    assert len(c) == len(a) + len(b) and c.verbs.tolist() == a.verbs.tolist() + b.verbs.tolist()
    c.line_to(7, 7)  # continues b's open contour
    assert c.points[-1].tolist() == [7, 7] and len(c.points) == len(a.points) + 3
    d = a.copy()
    d.line_to(9, 9)
    assert d != a and a == Path.rect(0, 0, 1, 1)
    assert Path().move_to(1, 1).extend(b).verbs.tolist() == [MOVE, LINE]  # dangling MOVE dropped
    with pytest.raises(TypeError):
        a.extend("M 0 0")
    e = Path().move_to(0, 0).line_to(1, 1).move_to(2, 2)
    e.extend(e)
    assert e.to_svg() == "M 0 0 L 1 1 M 0 0 L 1 1 M 2 2"


ops = st.one_of(
    st.tuples(st.just("move_to"), finite, finite),
    st.tuples(st.just("line_to"), finite, finite),
    st.tuples(st.just("quad_to"), finite, finite, finite, finite),
    st.tuples(st.just("cubic_to"), *[finite] * 6),
    st.tuples(st.just("close")),
)


@settings(deadline=None, max_examples=100)
@given(st.lists(ops, max_size=40))
def test_any_build_sequence_gives_a_well_formed_path(seq):
    p = Path()
    for name, *args in seq:
        try:
            getattr(p, name)(*args)
        except ValueError as e:
            assert "no current point" in str(e)
    verbs = p.verbs.tolist()
    assert sum(points_per_verb(v) for v in verbs) == len(p.points)
    for i, v in enumerate(verbs):  # every contour starts with MOVE, no MOVE MOVE
        prev = verbs[i - 1] if i else CLOSE
        if prev == CLOSE:
            assert v == MOVE
        if prev == MOVE:
            assert v != MOVE
    assert Path.from_arrays(p.verbs, p.points) == p
