"""Hairline kernel: device-space polylines to Skia-style hairline outlines.

Skia draws strokes no wider than a device pixel as anti-aliased hairlines:
each segment covers, in every column it crosses (row, for a steep segment),
one pixel's height (width) centred on the line.  So a hairline is a chain
of parallelograms of unit height along each segment's minor axis, not a
rectangle of width 1 across it: a 45-degree hairline carries 1/sqrt(2) of a
1-px stroke's ink.  Round caps lengthen an open end by pi/8 px (the area of
a half disc of diameter 1), square caps by 1/2 px.

The chain's union is built as one polygon, the same way as a stroke outline
(kernels/stroke.py), with each segment's offset its half-pixel minor-axis
vector on the left of travel.  At a vertex the union's boundary runs from
one parallelogram's corner into the vertex and out to the next one's corner
(the end edges of both pass through it); on the inner side that detour
folds over the shared area, and the fold is cut out at the crossing of the
two offsets (stroke._cut_fold), so no area is wound twice.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .stroke import _begin, _put, search_fold

#: Cap extension of an open hairline end, device px, by cap code (butt,
#: round, square; see stroke.CAP_*).
HAIRLINE_CAP_EXTENSION = np.array([0.0, math.pi / 8.0, 0.5])


@kernel(inline=True)
def _offset(dx, dy):
    """The half-pixel minor-axis vector on the left of travel along d."""
    if abs(dx) >= abs(dy):
        return 0.0, (0.5 if dx > 0.0 else -0.5)
    return (-0.5 if dy > 0.0 else 0.5), 0.0


@kernel(inline=True)
def _vertex(out, n, vx, vy, ax, ay, bx, by, fold, lo):
    """Corner of the segment before, the vertex, corner of the one after;
    a pending fold is searched, and this detour becomes the pending one."""
    if ax == bx and ay == by:
        n = _put(out, n, vx + ax, vy + ay)
    else:
        n = _put(out, n, vx + ax, vy + ay)
        n = _put(out, n, vx, vy)
        n = _put(out, n, vx + bx, vy + by)
    n = search_fold(out, n, fold, lo)
    if not (ax == bx and ay == by) and n <= out.shape[0]:
        fold[0] = n - 3
        fold[1] = n - 1
    return n


@kernel
def _chain(px, py, m, closed, extend, out, n, starts, nc):
    """The outline of one chain of m distinct points."""
    count = m if closed else m - 1
    d = np.empty((count, 2))
    for k in range(count):
        j = k + 1 if k + 1 < m else 0
        length = math.hypot(px[j] - px[k], py[j] - py[k])
        d[k, 0] = (px[j] - px[k]) / length
        d[k, 1] = (py[j] - py[k]) / length
    fold = np.array([-1, 0])
    start = n
    for side in (1.0, -1.0):  # closed: two loops; open: one polygon, both sides
        if closed or side > 0.0:
            nc = _begin(starts, nc, n)
        lo = n
        if closed:
            fold[0] = -1
        else:  # the end edge: it may cut the fold pending from the other side
            e = 0 if side > 0.0 else m - 1
            s = 0 if side > 0.0 else count - 1
            ux, uy = d[s, 0] * side, d[s, 1] * side
            ox, oy = _offset(ux, uy)
            x, y = px[e] - extend * ux, py[e] - extend * uy
            n = _put(out, n, x - ox, y - oy)
            n = _put(out, n, x + ox, y + oy)
            n = search_fold(out, n, fold, start)
            fold[0] = -1
        first = 0 if closed else 1
        last = m if closed else m - 1
        for t in range(first, last):
            k = t if side > 0.0 else m - 1 - t
            if side > 0.0:
                i = k - 1 if k > 0 else m - 1
                ax, ay = _offset(d[i, 0], d[i, 1])
                bx, by = _offset(d[k % count, 0], d[k % count, 1])
            else:
                i = k - 1 if k > 0 else m - 1
                ax, ay = _offset(-d[k % count, 0], -d[k % count, 1])
                bx, by = _offset(-d[i, 0], -d[i, 1])
            n = _vertex(out, n, px[k], py[k], ax, ay, bx, by, fold, lo)
    if not closed and n < out.shape[0]:  # the closing edge, for the last fold
        n = _put(out, n, out[start, 0], out[start, 1])
        n = search_fold(out, n, fold, lo - 2) - 1
    return n, nc


@kernel
def hairline_polylines(verts, begin, end, closed, extend, out, starts):
    """Hairline outlines of polylines verts[begin[i]:end[i]] (device space),
    as stroke.stroke_polylines returns its outlines.  A zero-length polyline
    with caps (extend > 0) is a horizontal run 2 * extend long."""
    longest = 1
    for i in range(begin.shape[0]):
        longest = max(longest, end[i] - begin[i])
    px = np.empty(longest)
    py = np.empty(longest)
    n = 0
    nc = 0
    for i in range(begin.shape[0]):
        m = 0
        for v in range(begin[i], end[i]):
            if m == 0 or verts[v, 0] != px[m - 1] or verts[v, 1] != py[m - 1]:
                px[m] = verts[v, 0]
                py[m] = verts[v, 1]
                m += 1
        is_closed = closed[i] != 0
        if is_closed and m > 1 and px[m - 1] == px[0] and py[m - 1] == py[0]:
            m -= 1
        if m == 1 and extend > 0.0 and (end[i] - begin[i] > 1 or is_closed):
            nc = _begin(starts, nc, n)
            n = _put(out, n, px[0] - extend, py[0] - 0.5)
            n = _put(out, n, px[0] + extend, py[0] - 0.5)
            n = _put(out, n, px[0] + extend, py[0] + 0.5)
            n = _put(out, n, px[0] - extend, py[0] + 0.5)
        elif m >= 2:
            n, nc = _chain(px, py, m, is_closed and m > 2, extend, out, n, starts, nc)
    _begin(starts, nc, n)
    return n, nc


@kernel
def hairline_polylines_sized(verts, begin, end, closed, extend):
    """hairline_polylines into buffers of the right size."""
    size = 8 * verts.shape[0] + 16
    contours = 2 * begin.shape[0] + 2
    while True:
        out = np.empty((size, 2))
        starts = np.empty(contours, dtype=np.int64)
        n, nc = hairline_polylines(verts, begin, end, closed, extend, out, starts)
        if n <= size and nc + 1 <= contours:
            return out[:n], starts[:nc + 1]
        size = max(size, n)
        contours = max(contours, nc + 1)
