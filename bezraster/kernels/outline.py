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
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .hairline import hairline_polylines
from .stroke import CAP_ROUND, JOIN_ROUND, arc_steps, stroke_polylines

#: Most vertices of one stroke's outline (float64 pairs: 128 MiB).
MAX_OUTLINE_VERTICES = 1 << 23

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
def _polyline_lower_bound(verts, corner, a, b, closed, r, join, cap, tol, eps, idx):
    """Outline vertices polyline verts[a:b] makes at least (module notes)."""
    m = 0
    for i in range(a, b):  # distinct vertices, as the stroker merges them
        if m == 0 or (abs(verts[i, 0] - verts[idx[m - 1], 0]) > eps
                      or abs(verts[i, 1] - verts[idx[m - 1], 1]) > eps):
            idx[m] = i
            m += 1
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
def bounded_outline(verts, corner, begin, end, closed, r, join, cap, limit, tol, hairline,
                    extend, budget):
    """The outline polygons (vertices, contour starts) of the polylines, as
    stroke.stroke_polylines (or hairline.hairline_polylines) make them, and
    0; or nothing and the vertex count found to be over ``budget``."""
    if not hairline:
        lower = outline_lower_bound(verts, corner, begin, end, closed, r, join, cap, tol,
                                    budget)
        if lower > budget:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), lower
    size = min((8 if hairline else 4) * verts.shape[0] + 64, budget)
    contours = 2 * begin.shape[0] + 2
    while True:
        out = np.empty((size, 2))
        starts = np.empty(contours, dtype=np.int64)
        if hairline:
            n, nc = hairline_polylines(verts, begin, end, closed, extend, out, starts)
        else:
            n, nc = stroke_polylines(verts, corner, begin, end, closed, r, join, cap, limit,
                                     tol, out, starts)
        if n > budget:
            return np.empty((0, 2)), np.zeros(1, dtype=np.int64), n
        if n <= size and nc + 1 <= contours:
            return out[:n], starts[:nc + 1], 0
        size = max(size, n)
        contours = max(contours, nc + 1)
