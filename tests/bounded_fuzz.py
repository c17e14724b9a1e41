"""Hypothesis fuzzers of strokes and dashes with far-off and huge geometry.

Run by tests/test_bounded.py in a process whose address space is limited
(so a case that eats memory fails with a MemoryError), each example within
CASE_BUDGET seconds of CPU time.  Where the shape is visible, each is
checked against a truth made without bezraster's culling or pen bound:

* far_dashes: a dashed path that leaves the canvas, makes a far-off
  excursion (a cubic out to 1e2..1e14 px and back) and comes back, against
  the two visible parts stroked on their own, the second with its dash
  offset advanced by the excursion's arc length (Bezier.length);
* wide_pens: polylines near or far, with round joins and caps, pens up to
  1e13 wide, dashed or not, against the exact region: points within the
  pen's radius of the (dashed) polyline;
* huge_strokes: any curves, scales, pens, dashes, joins and caps: drawn or
  refused by name within the budget, and where coordinates and pens are
  moderate, equal to the fill of the unculled outline (Path.stroked).
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
from hypothesis import HealthCheck, assume, event, example, given, settings
from hypothesis import strategies as st

import bezraster as br

#: CPU seconds one example may take (it draws two or three strokes).
CASE_BUDGET = 1.5
W, H = 48, 40

SETTINGS = settings(deadline=None, max_examples=60, database=None,
                    derandomize=os.environ.get("CI", "").lower() in ("1", "true", "yes"),
                    suppress_health_check=list(HealthCheck))

#: Refusals by name: too many dashes, the outline budget, and a transform
#: that takes the stroke beyond the supported coordinates (canvas.py).
REFUSALS = ("dashes, over the limit", "MAX_OUTLINE_VERTICES", "beyond the supported range")


def timed(draw):
    """Run draw(); returns its result, asserting it kept to CASE_BUDGET."""
    t0 = time.process_time()
    result = draw()
    spent = time.process_time() - t0
    assert spent < CASE_BUDGET, f"took {spent:.2f} s of CPU"
    return result


def alpha(canvas: br.Canvas) -> np.ndarray:
    return canvas.to_array()[..., 3].astype(int)


def stroked(path, **style) -> np.ndarray | str:
    """The alpha of path stroked on a W x H canvas, or the refusal's text."""
    canvas = br.Canvas(W, H)
    try:
        canvas.stroke(path, "black", **style)
    except ValueError as exc:
        assert any(r in str(exc) for r in REFUSALS), exc
        return str(exc)
    return alpha(canvas)


# --- far_dashes -------------------------------------------------------------

def _far_from_canvas(ctrl: np.ndarray, margin: float, depth: int = 0) -> bool:
    """True when the cubic stays beyond the canvas grown by margin:
    subdivided until every piece's control points lie beyond one side."""
    lo, hi = ctrl.min(axis=0), ctrl.max(axis=0)
    if hi[0] < -margin or hi[1] < -margin or lo[0] > W + margin or lo[1] > H + margin:
        return True
    if depth > 60 or (hi - lo).max() < 1.0:
        return False
    left, right = br.Bezier(ctrl).split(0.5)
    return (_far_from_canvas(left.control_points, margin, depth + 1)
            and _far_from_canvas(right.control_points, margin, depth + 1))


@SETTINGS
@given(ya=st.floats(2, 14), yx=st.floats(-30, 14), yc=st.floats(28, 36),
       out1=st.tuples(st.floats(-1, 1), st.floats(-1, 1)),
       out2=st.tuples(st.floats(-1, 1), st.floats(-1, 1)),
       scale=st.floats(2, 14), width=st.floats(0.5, 4),
       dash=st.tuples(st.floats(0.5, 20), st.floats(0.5, 20)),
       relative=st.booleans(), offset=st.floats(0, 1),
       cap=st.sampled_from(["butt", "round", "square"]),
       join=st.sampled_from(["miter", "round", "bevel"]))
def far_dashes(ya, yx, yc, out1, out2, scale, width, dash, relative, offset, cap, join):
    check_far_dashes(ya, yx, yc, out1, out2, scale, width, dash, relative, offset, cap, join)


def check_far_dashes(ya, yx, yc, out1, out2, scale, width, dash, relative, offset, cap, join,
                     assume=assume, event=event):
    """A: a line from inside the top half out past the right edge; E: a
    cubic from there out to 10^scale px and back to beyond the left edge;
    C: a quadratic from there into the bottom half.  A and C are apart and
    E is invisible, so the whole path's dashes are A's and C's, C's offset
    by |A| and the arc length of E (an independent quadrature).  Patterns
    are a few px, or (relative) a few thousandths of E; a pattern making
    over a million dashes must be refused."""
    reach = 2 * width + 3  # the pen's reach with a miter limit of 4, and a margin
    far = 10.0 ** scale
    x_out, x_in = W + reach + 2, -reach - 2
    e = np.array([(x_out, yx), (x_out + far * out1[0], yx + far * out1[1]),
                  (x_in + far * out2[0], yx + far * out2[1]), (x_in, yc + 1)])
    assume(_far_from_canvas(e, reach + 1))
    length_e = br.Bezier(e).length()
    length_a = math.hypot(x_out - 4, yx - ya)
    length_c = br.Bezier([(x_in, yc + 1), (20, yc + 6), (40, yc)]).length()
    pattern = [v * length_e / 4000 for v in dash] if relative else list(dash)
    period = sum(pattern)
    phase = offset * period
    a_path = br.Path().move_to(4, ya).line_to(x_out, yx)
    c_path = br.Path().move_to(x_in, yc + 1).quad_to(20, yc + 6, 40, yc)
    whole = (br.Path().move_to(4, ya).line_to(x_out, yx).cubic_to(*e[1:].ravel().tolist())
             .quad_to(20, yc + 6, 40, yc))
    style = dict(width=width, cap=cap, join=join, dash=pattern)
    got = timed(lambda: stroked(whole, dash_offset=phase, **style))
    dashes = (length_a + length_e + length_c) / period + 2
    assume(not 0.99e6 < dashes < 1.01e6)
    event("refused" if dashes > 1e6 else "compared")
    if dashes > 1e6:
        assert isinstance(got, str) and "dashes, over the limit" in got
        return
    assert not isinstance(got, str), got
    first = stroked(a_path, dash_offset=phase, **style)
    second = stroked(c_path, dash_offset=phase + length_a + length_e, **style)
    assert ((first == 0) | (second == 0)).all()  # apart: their union is their maximum
    assert np.abs(got - np.maximum(first, second)).max() <= 1


# --- wide_pens --------------------------------------------------------------

def dash_pieces(points: np.ndarray, on: float, off: float, phase: float) -> list:
    """The dashes of an open polyline as lists of points (an independent
    dasher: walk the segments through the pattern, which starts ``phase``
    into it; a zero-length dash is two equal points, a dot)."""
    pattern = (on, off)
    i, rem, pos = 0, on, phase
    while pos > 0:  # the interval the phase falls in
        if pos < rem:
            rem -= pos
            break
        pos -= rem
        i ^= 1
        rem = pattern[i]
    pieces, current = [], [points[0]] if i == 0 else None
    for p, q in zip(points[:-1], points[1:]):
        seg, done = float(np.hypot(*(q - p))), 0.0
        while seg - done > rem:
            done += rem
            point = p + (q - p) * (done / seg)
            if i == 0:
                pieces.append(current + [point])
            else:
                current = [point]
            i ^= 1
            rem = pattern[i]
        rem -= seg - done
        if i == 0:
            current.append(q)
    if i == 0:
        pieces.append(current)
    return pieces


def distances(points: np.ndarray, pieces: list) -> np.ndarray:
    """For each point, its distance to the nearest segment (or single point)
    of the pieces: (n, number of segments)."""
    out = []
    for piece in pieces:
        piece = np.asarray(piece, dtype=float)
        pairs = zip(piece[:-1], piece[1:]) if len(piece) > 1 else [(piece[0], piece[0])]
        for a, b in pairs:
            d = b - a
            dd = float(d @ d)
            t = np.zeros(len(points)) if dd == 0 else np.clip((points - a) @ d / dd, 0, 1)
            near = a + t[:, None] * d
            out.append(np.hypot(*(points - near).T))
    return np.array(out).T


@SETTINGS
@given(points=st.lists(st.tuples(st.floats(-60, 110), st.floats(-60, 100)), min_size=2,
                       max_size=4),
       far=st.one_of(st.none(), st.tuples(st.floats(-1, 1), st.floats(-1, 1),
                                          st.floats(3, 12))),
       log_width=st.floats(0.2, 13), dash=st.one_of(st.none(), st.tuples(
           st.floats(0, 40), st.floats(0.5, 40), st.floats(0, 1))))
def wide_pens(points, far, log_width, dash):
    """Round joins and caps: the stroke is every point within the pen's
    radius r of the (dashed) polyline, exactly (pens from 1.6: thinner
    ones are hairlines).  A pixel whose corners are
    all within r - 0.02 of one segment (tol 0.01: arcs are chords inside
    the circle) must be full, one whose centre is over r + 0.72 from all of
    them empty.  Far polylines (a vertex out to 1e12) with a pen reaching
    back to the canvas put the pen's edge across it; with a pen over 1e5
    their round arcs may be over the outline budget, then refused."""
    pts = np.array(points, dtype=float)
    r = 0.5 * 10.0 ** log_width
    if far is not None:
        u = np.array(far[:2]) / max(np.hypot(*far[:2]), 1e-9)
        pts[-1] = pts[-2] + u * 10.0 ** far[2]
        r = np.hypot(*(pts[-1] - (W / 2, H / 2))) * (1 + 0.002 * (log_width / 13 - 0.5))
    path = br.Path().move_to(*pts[0])
    for p in pts[1:]:
        path.line_to(*p)
    style = dict(width=2 * r, join="round", cap="round")
    if dash is not None and far is None:  # (far dashes: far_dashes)
        style.update(dash=[dash[0], dash[1]], dash_offset=dash[2] * (dash[0] + dash[1]))
        pieces = dash_pieces(pts, dash[0], dash[1], style["dash_offset"])
    else:
        pieces = [list(pts)]
    got = timed(lambda: stroked(path, **style))
    event("refused" if isinstance(got, str) else "far" if far is not None else "near")
    if isinstance(got, str):
        assert r > 1e5 and "MAX_OUTLINE_VERTICES" in got, got
        return
    if not pieces:
        assert got.max() == 0
        return
    ys, xs = np.mgrid[0:H + 1, 0:W + 1]
    corner_d = distances(np.column_stack([xs.ravel(), ys.ravel()]).astype(float), pieces)
    corner_d = corner_d.reshape(H + 1, W + 1, -1)
    full = ((corner_d[:-1, :-1] <= r - 0.02) & (corner_d[1:, :-1] <= r - 0.02)
            & (corner_d[:-1, 1:] <= r - 0.02) & (corner_d[1:, 1:] <= r - 0.02)).any(axis=2)
    ys, xs = np.mgrid[0:H, 0:W]
    centre_d = distances(np.column_stack([xs.ravel(), ys.ravel()]) + 0.5, pieces).min(axis=1)
    empty = (centre_d > r + 0.72).reshape(H, W)
    assert (got[full] == 255).all(), f"{(got[full] != 255).sum()} full pixels not full"
    assert (got[empty] == 0).all(), f"{(got[empty] != 0).sum()} empty pixels not empty"


# --- huge_strokes -----------------------------------------------------------

near = st.tuples(st.floats(-20, 70), st.floats(-20, 60))
segment = st.tuples(st.integers(1, 3), st.lists(near, min_size=3, max_size=3),
                    st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.booleans()),
                             min_size=3, max_size=3))


@SETTINGS
@given(subpaths=st.lists(st.tuples(near, st.lists(segment, min_size=1, max_size=3),
                                   st.booleans()), min_size=1, max_size=2),
       scale=st.floats(0, 14), log_width=st.floats(-1, 13),
       dash=st.one_of(st.none(), st.tuples(st.floats(-4, 12), st.floats(-4, 12),
                                           st.floats(0, 1))),
       join=st.sampled_from(["miter", "round", "bevel"]),
       cap=st.sampled_from(["butt", "round", "square"]),
       turn=st.one_of(st.none(), st.tuples(st.floats(0, 6.3), st.floats(-2, 2))))
# 3131 dashes 100 px wide, all left of the canvas: clipped onto column 0 they
# made one overlap group of 6262 pieces a row, 8 s of CPU, until polylines
# wholly left of the raster were dropped (scan.without_left_polylines).
@example(subpaths=[((0.0, 0.0), [(1, [(0.0, 0.0)] * 3, [(-0.5, 0.0, True)] + [(0, 0, False)] * 2),
                                 (1, [(0.0, 0.0)] * 3, [(0.0, 0.0, False)] * 3)], False),
                   ((0.0, 0.0), [(1, [(0.0, 0.0)] * 3, [(0.0, 0.0, False)] * 3)], False)],
         scale=5.5, log_width=2.0, dash=(2.0, 0.0, 0.0), join="miter", cap="butt",
         turn=None)
def huge_strokes(subpaths, scale, log_width, dash, join, cap, turn):
    """Lines, quadratics and cubics whose points are pushed out by up to
    10^scale px (14: 1e14), pens from 0.1 to 1e13, patterns from 1e-4 to
    1e12, any join and cap, a rotation and scale: drawn, or refused for too
    many dashes or the outline budget, within the budget of time (and of
    memory: the process's limit).  With coordinates within 1e4, a pen from
    1.5 to 40 and no transform (neither culled far nor bounded wide), the
    stroke must be the fill of its unculled outline, Path.stroked: culling
    only replaces curves beyond the canvas and the pen's reach by chords,
    which changes no winding inside the canvas; 1/255 is rounding."""
    path = br.Path()
    for start, segments, closed in subpaths:
        path.move_to(*start)
        for degree, points, pushes in segments:
            pts = [(x + 10.0 ** scale * dx if out else x, y + 10.0 ** scale * dy if out else y)
                   for (x, y), (dx, dy, out) in zip(points[:degree], pushes)]
            (path.line_to if degree == 1 else path.quad_to if degree == 2
             else path.cubic_to)(*[v for p in pts for v in p])
        if closed:
            path.close()
    width = 10.0 ** log_width
    style = dict(width=width, join=join, cap=cap)
    if dash is not None:
        pattern = [10.0 ** dash[0], 10.0 ** dash[1]]
        style.update(dash=pattern, dash_offset=dash[2] * sum(pattern))
    if turn is not None:
        c, s_, k = math.cos(turn[0]), math.sin(turn[0]), 10.0 ** turn[1]
        style["transform"] = (k * c, k * s_, -k * s_, k * c, W / 2, H / 2)
    got = timed(lambda: stroked(path, **style))
    moderate = (np.abs(path.points).max() <= 1e4 and 1.5 <= width <= 40 and turn is None)
    event("refused" if isinstance(got, str) else "compared" if moderate else "drawn")
    if not moderate or isinstance(got, str):
        return
    canvas = br.Canvas(W, H)
    outline_style = {k: v for k, v in style.items() if k != "transform"}
    canvas.fill(path.stroked(**outline_style), "black")
    assert np.abs(got - alpha(canvas)).max() <= 1


FUZZERS = {"far_dashes": far_dashes, "wide_pens": wide_pens, "huge_strokes": huge_strokes}
