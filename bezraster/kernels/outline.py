"""Stroke outlines within a budget.

A stroke's outline can be far larger than its path: a million dashes with
round caps of radius 50 are 160 million vertices, and a 1e12 px curve
flattened to 0.01 px is 12 million before it is even offset.  Memory is
bounded by MAX_OUTLINE_VERTICES outline vertices (128 MiB of them), and a
stroke that would need more is refused before it is built, cheaply:

1. the centre line (flattened, culled, dashed) may have at most half the
   budget, since each of its distinct vertices makes at least two outline
   vertices, one a side (kernels/flatten.py stops at that size);
2. before the stroker runs, a lower bound on its outline in closed form:
   two vertices per centre-line vertex, and the arc vertices of every round
   cap and round join (stroke.arc_steps of the cap's half turn or the
   join's turn; every vertex inside a flattened curve is a round join);
3. then the stroker writes into a buffer of at most the budget, and counts
   what does not fit (its usual sizing protocol), which is refused too.

The bound of step 2 is what makes a million round-capped dashes cost
milliseconds to refuse instead of minutes to count.

Pens wider than the canvas
--------------------------
A stroke is the union of pieces each anchored at a point P of the path and
scaled by the pen radius r from P: the normal segment P +- r n, the join
at a corner (a sector, a miter's kite, a bevel's triangle) and the caps.
If every canvas point lies within D of every path point, a piece cut down
to the ball of radius D around P is the same for every r' >= D / c, c the
piece's smallest radial extent over r: 1 for normal segments, sectors,
kites (their far edges are tangent to the unit circle) and caps, cos(t/2)
for a bevel of turn t (and a miter beyond its limit).  So inside the
canvas the stroke with r' = min(r, PEN_SAFETY D / c) is the stroke with
r: a pen of 1e12 around a circle of radius 20 is drawn as one of about 150,
which covers the canvas just the same (bounded_pen).  D is measured from
the control points' box to the canvas corners, both in user space.

A pen so wide that one piece holds the whole canvas
---------------------------------------------------
Each chord's rectangle (half-width r) is one of the stroke's pieces, cut
only by the half-plane behind a curve's true normal where the chord ends a
curve (kernels/stroke.py).  So when the canvas's corners (grown by the cull
margin, in user space) all lie in one chord's rectangle and on the kept
side of each such normal, the convex canvas lies in that piece, hence in
the stroke: every pixel is covered wholly, and the outline may as well be
the canvas's box (covering_piece).  With round joins and round caps the
stroke is also every point within r of the path: such a point's nearest
path point is inside a segment (the point is on its normal there), a
corner (in the join's sector) or an end (in the cap's half disk).  So the
canvas is covered too when its corners lie within r of one vertex.  A pen
of 5e10 along a curve that reaches 1e9 px away made 250,000 pieces, every
one over the whole canvas, which the overlap pass swept in every row: 8 s,
found by tests/bounded_fuzz.py's huge_strokes.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .hairline import hairline_polylines
from .scan import bounds
from .stroke import CAP_ROUND, JOIN_MITER, JOIN_ROUND, arc_steps, stroke_polylines

#: Most vertices of one stroke's outline (float64 pairs: 128 MiB).
MAX_OUTLINE_VERTICES = 1 << 23

#: How much wider than needed a bounded pen is (module notes): a margin for
#: join directions taken from other vertices than bounded_pen's.
PEN_SAFETY = 2.0

#: Refusal codes of the stroke pipeline (fill.stroke_outline).
REFUSED_DASHES = 1    # the pattern would make over max_dashes dashes
REFUSED_CENTRE = 2    # the flattened centre line is over half the budget
REFUSED_OUTLINE = 3   # the outline is over the budget


@kernel
def _turn(ax, ay, bx, by, cx, cy):
    """Angle between the directions a -> b and b -> c."""
    ux, uy = bx - ax, by - ay
    vx, vy = cx - bx, cy - by
    return math.atan2(abs(ux * vy - uy * vx), ux * vx + uy * vy)


@kernel
def _distinct(verts, a, b, eps, idx):
    """Indices of verts[a:b] without repeats within eps (the stroker merges
    those) into idx; returns their count."""
    m = 0
    for i in range(a, b):
        if m == 0 or (abs(verts[i, 0] - verts[idx[m - 1], 0]) > eps
                      or abs(verts[i, 1] - verts[idx[m - 1], 1]) > eps):
            idx[m] = i
            m += 1
    return m


@kernel
def _polyline_lower_bound(verts, corner, a, b, closed, r, join, cap, tol, eps, idx):
    """Outline vertices polyline verts[a:b] makes at least (module notes)."""
    m = _distinct(verts, a, b, eps, idx)
    if m == 1:
        dot = cap == CAP_ROUND and (closed or b - a > 1)
        return arc_steps(2.0 * math.pi, r, tol) if dot else 0
    total = 2 * m
    if not closed and cap == CAP_ROUND:
        total += 2 * (arc_steps(math.pi, r, tol) - 1)
    first, last = (0, m) if closed else (1, m - 1)
    for k in range(first, last):
        v = idx[k]
        if join != JOIN_ROUND and (corner[v] or k == 0):  # a miter or a bevel
            continue
        p = idx[k - 1] if k > 0 else idx[m - 1]
        q = idx[k + 1] if k + 1 < m else idx[0]
        theta = _turn(verts[p, 0], verts[p, 1], verts[v, 0], verts[v, 1], verts[q, 0],
                      verts[q, 1])
        total += arc_steps(theta, r, tol) - 1
    return total


@kernel
def outline_lower_bound(verts, corner, begin, end, closed, r, join, cap, tol, budget):
    """A lower bound on the stroker's outline vertices for these polylines,
    or 0 when a quick upper bound is within ``budget`` already."""
    half = arc_steps(math.pi, r, tol)
    quick = 2 * verts.shape[0] + (verts.shape[0] + 2 * begin.shape[0]) * (half + 2)
    if quick <= budget:
        return 0
    idx = np.empty(verts.shape[0] + 1, dtype=np.int64)
    total = 0
    for i in range(begin.shape[0]):
        if end[i] > begin[i]:
            total += _polyline_lower_bound(verts, corner, begin[i], end[i], closed[i] != 0, r,
                                           join, cap, tol, tol * 1e-3, idx)
    return total


@kernel
def bounded_outline(verts, corner, tangent, begin, end, closed, r, join, cap, limit, tol,
                    hairline, extend, budget):
    """The outline polygons (vertices, contour starts) of the polylines, as
    stroke.stroke_polylines (or hairline.hairline_polylines) make them, and
    0; or nothing and the vertex count found to be over ``budget``."""
    lower = 0
    if not hairline:
        lower = outline_lower_bound(verts, corner, begin, end, closed, r, join, cap, tol,
                                    budget)
        if lower > budget:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), lower
    # Sized by the lower bound when there is one (arcs of a wide pen), so
    # that the stroker runs once rather than counting first.
    size = min(max((8 if hairline else 4) * verts.shape[0] + 64, lower + lower // 8), budget)
    contours = 2 * begin.shape[0] + 2
    while True:
        out = np.empty((size, 2))
        starts = np.empty(contours, dtype=np.int64)
        if hairline:
            n, nc = hairline_polylines(verts, begin, end, closed, extend, out, starts)
        else:
            n, nc = stroke_polylines(verts, corner, tangent, begin, end, closed, r, join, cap,
                                     limit, tol, out, starts)
        if n > budget:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), n
        if n <= size and nc + 1 <= contours:
            return out[:n], starts[:nc + 1], 0
        size = max(size, n)
        contours = max(contours, nc + 1)


@kernel
def _canvas_reach(points, corners):
    """Largest distance from the box of ``points`` to the ``corners``."""
    x0, y0, x1, y1 = bounds(points)
    reach = 0.0
    for k in range(corners.shape[0]):
        cx, cy = corners[k, 0], corners[k, 1]
        reach = max(reach, math.hypot(max(abs(cx - x0), abs(cx - x1)),
                                      max(abs(cy - y0), abs(cy - y1))))
    return reach


@kernel
def _narrowest_join(verts, corner, begin, end, closed, join, limit, eps):
    """The smallest cos(t / 2) over the bevels (and miters beyond the limit)
    of these polylines, t the turn; 1 when there are none."""
    idx = np.empty(verts.shape[0] + 1, dtype=np.int64)
    c = 1.0
    for i in range(begin.shape[0]):
        m = _distinct(verts, begin[i], end[i], eps, idx)
        is_closed = closed[i] != 0
        first, last = (0, m) if is_closed else (1, m - 1)
        for k in range(first, last):
            v = idx[k]
            if not (corner[v] or k == 0):
                continue  # inside a flattened curve: a round join
            p = idx[k - 1] if k > 0 else idx[m - 1]
            q = idx[k + 1] if k + 1 < m else idx[0]
            theta = _turn(verts[p, 0], verts[p, 1], verts[v, 0], verts[v, 1], verts[q, 0],
                          verts[q, 1])
            cos_half = math.cos(0.5 * theta)
            if cos_half <= 1e-12:
                continue  # a full turn back: the bevel has no area
            if join == JOIN_MITER and limit > 1.0 and cos_half * limit >= 1.0:
                continue
            c = min(c, cos_half)
    return c


@kernel
def bounded_pen(points, corners, verts, corner, begin, end, closed, r, join, limit, tol):
    """The pen radius to build the outline with (module notes): r, or less
    when r is far wider than the canvas ``corners`` (user space; none: r)
    are from the path's control ``points``."""
    if corners.shape[0] == 0:
        return r
    reach = _canvas_reach(points, corners)
    if r <= PEN_SAFETY * reach:
        return r
    c = 1.0
    if join != JOIN_ROUND:
        c = _narrowest_join(verts, corner, begin, end, closed, join, limit, tol * 1e-3)
    return min(r, PEN_SAFETY * reach / c)


@kernel
def covering_piece(verts, tangent, begin, end, r, join, cap, corners):
    """Whether one chord's piece of these polylines holds all ``corners``,
    or (round joins and caps) one vertex's disk (module notes); False when
    there are no corners."""
    if corners.shape[0] == 0:
        return False
    disks = join == JOIN_ROUND and cap == CAP_ROUND
    for i in range(begin.shape[0]):
        for v in range(begin[i], end[i]):
            if disks and _disk_holds(verts[v, 0], verts[v, 1], r, corners):
                return True
            if v + 1 < end[i] and _chord_holds(verts, tangent, v, v + 1, r, corners):
                return True
    return False


@kernel(inline=True)
def _disk_holds(x, y, r, corners):
    for k in range(corners.shape[0]):
        if not math.hypot(corners[k, 0] - x, corners[k, 1] - y) <= r:
            return False
    return True


@kernel(inline=True)
def _chord_holds(verts, tangent, v, w, r, corners):
    dx = verts[w, 0] - verts[v, 0]
    dy = verts[w, 1] - verts[v, 1]
    length = math.hypot(dx, dy)
    if not length > 0.0:
        return False
    ux = dx / length
    uy = dy / length
    cut = tangent.shape[0] > 0
    for k in range(corners.shape[0]):
        px = corners[k, 0] - verts[v, 0]
        py = corners[k, 1] - verts[v, 1]
        along = px * ux + py * uy
        if not (0.0 <= along <= length and abs(py * ux - px * uy) <= r):
            return False
        # The half-planes behind a curve's true normal at either end.
        if cut and px * tangent[v, 2] + py * tangent[v, 3] < 0.0:
            return False
        if cut and ((corners[k, 0] - verts[w, 0]) * tangent[w, 0]
                    + (corners[k, 1] - verts[w, 1]) * tangent[w, 1]) > 0.0:
            return False
    return True


@kernel(inline=True)
def _side(x, y, width, height):
    """1 above the canvas, 2 below, 3 right of it, else 0."""
    if y < 0.0:
        return 1
    if y > height:
        return 2
    if x > width:
        return 3
    return 0


@kernel
def shed_outside(verts, starts, width, height):
    """The polygons without the vertices inside runs beyond one side of the
    canvas (above, below or right of it).  Edges wholly beyond those sides
    make no cells (scan.add_edge), and so does the chord that replaces such
    a run, which lies beyond the same side: the cells are unchanged, and a
    wide pen's arcs far off the canvas cost one pass instead of several.
    Left of the canvas edges still wind the rows they cross: kept."""
    kept = _shed(verts, starts, width, height, np.empty((0, 2)), starts)
    if kept == verts.shape[0]:
        return verts, starts
    out = np.empty((kept, 2))
    out_starts = np.empty(starts.shape[0], dtype=np.int64)
    _shed(verts, starts, width, height, out, out_starts)
    return out, out_starts


@kernel
def _shed(verts, starts, width, height, out, out_starts):
    """shed_outside's pass: writes the kept vertices and contour starts when
    ``out`` has room for them; returns how many are kept."""
    write = out.shape[0] > 0
    m = 0
    for c in range(starts.shape[0] - 1):
        if write:
            out_starts[c] = m
        a = starts[c]
        b = starts[c + 1]
        last = _side(verts[b - 1, 0], verts[b - 1, 1], width, height) if b > a else 0
        for i in range(a, b):
            side = _side(verts[i, 0], verts[i, 1], width, height)
            j = i + 1 if i + 1 < b else a
            if (side != 0 and side == last and i + 1 < b
                    and side == _side(verts[j, 0], verts[j, 1], width, height)):
                continue
            if write:
                out[m, 0] = verts[i, 0]
                out[m, 1] = verts[i, 1]
            m += 1
            last = side
    if write:
        out_starts[starts.shape[0] - 1] = m
    return m
