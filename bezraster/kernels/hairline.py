"""Hairline kernel: device-space polylines to Skia-style hairline outlines.

Skia draws strokes no wider than a device pixel as anti-aliased hairlines:
each segment covers, in every column it crosses (row, for a steep segment),
one pixel's height (width) centred on the line.  So a hairline is a band of
parallelograms of unit height along each segment's minor axis, not a
rectangle of width 1 across it: a 45-degree hairline carries 1/sqrt(2) of a
1-px stroke's ink.  Round caps lengthen an open end by pi/8 px (the area of
a half disc of diameter 1), square caps by 1/2 px.  There are no joins.

The region is the union of the parallelograms, built as in kernels/stroke.py:
the outline walks the left side forward and the right side backward, each
segment offset by its half-pixel minor-axis vector o on the left of travel.
At a vertex where the two segments' offsets agree, their end edges coincide
and the outline passes through the shared corner; where the minor axis
switches, it runs from one parallelogram's corner into the vertex and out to
the next one's corner (A -> V -> B: the end edges of both).  As chains, the
outline is then the sum of the parallelograms' boundaries, so its winding
number counts the parallelograms covering a point and nonzero filling gives
their union: a band along the path, never the area its loops enclose.  Where
the detour's kite (A, V, B and the offset lines' meeting point X) lies in
both parallelograms, X replaces it (the argument of kernels/stroke.py);
what still overlaps (a path crossing itself) is resolved exactly by the
raster core (kernels/exact.py).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .stroke import _begin, _chord, _put

#: Cap extension of an open hairline end, device px, by cap code (butt,
#: round, square; see stroke.CAP_*).
HAIRLINE_CAP_EXTENSION = np.array([0.0, math.pi / 8.0, 0.5])


@kernel(inline=True)
def _offset(dx, dy):
    """The half-pixel minor-axis vector on the left of travel along d.

    At 45 degrees either axis is Skia's look (it compares 26.6 fixed-point
    deltas, so rounding never splits a diagonal); a tie within rounding is
    decided as an exact one, x major, or a dash ending on a pixel corner
    (its start interpolated, dx and dy a rounding apart) would put its
    end's coverage in the other pixel of the tie."""
    if abs(dx) >= abs(dy) - 1e-9 * (abs(dx) + abs(dy)):
        return 0.0, (0.5 if dx > 0.0 else -0.5)
    return (-0.5 if dy > 0.0 else 0.5), 0.0


@kernel
def _pieces(px, py, m, closed, extend, piece):
    """piece[k] = (start x, y, end x, y, offset x, y) of segment k, the open
    ends lengthened by ``extend``."""
    count = m if closed else m - 1
    for k in range(count):
        j, dx, dy, length = _chord(px, py, m, k)
        ux, uy = dx / length, dy / length
        piece[k, 0], piece[k, 1] = px[k], py[k]
        piece[k, 2], piece[k, 3] = px[j], py[j]
        piece[k, 4], piece[k, 5] = _offset(dx, dy)
        if not closed and k == 0:
            piece[k, 0] -= extend * ux
            piece[k, 1] -= extend * uy
        if not closed and k == count - 1:
            piece[k, 2] += extend * ux
            piece[k, 3] += extend * uy
    return count


@kernel(inline=True)
def _in_piece(x, y, piece, k):
    """Whether (x, y) is in parallelogram k: start + a (end - start) + b o,
    0 <= a <= 1, |b| <= 1."""
    ex, ey = piece[k, 2] - piece[k, 0], piece[k, 3] - piece[k, 1]
    ox, oy = piece[k, 4], piece[k, 5]
    det = ex * oy - ey * ox
    if det == 0.0:
        return False
    dx, dy = x - piece[k, 0], y - piece[k, 1]
    a = (dx * oy - dy * ox) / det
    b = (ex * dy - ey * dx) / det
    eps = 1e-9
    return -eps <= a <= 1.0 + eps and abs(b) <= 1.0 + eps


@kernel
def _kite(vx, vy, piece, a, b, sign):
    """The point X where the offset lines of pieces a (arriving) and b
    (leaving) meet on one side (sign 1 left, -1 right), if the kite A, V, B,
    X lies in both; else (False, 0, 0)."""
    ax, ay = vx + sign * piece[a, 4], vy + sign * piece[a, 5]
    bx, by = vx + sign * piece[b, 4], vy + sign * piece[b, 5]
    ux, uy = piece[a, 2] - piece[a, 0], piece[a, 3] - piece[a, 1]
    wx, wy = piece[b, 2] - piece[b, 0], piece[b, 3] - piece[b, 1]
    den = ux * wy - uy * wx
    if den == 0.0:
        return False, 0.0, 0.0
    t = ((bx - ax) * wy - (by - ay) * wx) / den
    xx, xy = ax + t * ux, ay + t * uy
    for k in (a, b):
        if not (_in_piece(ax, ay, piece, k) and _in_piece(bx, by, piece, k)
                and _in_piece(vx, vy, piece, k) and _in_piece(xx, xy, piece, k)):
            return False, 0.0, 0.0
    return True, xx, xy


@kernel
def _plan(px, py, m, closed, piece, kite):
    """kite[k] = (side: 1 left, -1 right, 0 none, x, y) at each vertex where
    the minor axis switches (the cycle exception of kernels/stroke.py)."""
    for k in range(m):
        kite[k, 0] = 0.0
    all_cut = closed
    reach = 0.0
    for k in range(0 if closed else 1, m if closed else m - 1):  # no cut at an open end
        a = k - 1 if k > 0 else m - 1
        if piece[a, 4] == piece[k, 4] and piece[a, 5] == piece[k, 5]:
            all_cut = False
            continue
        for side in (1.0, -1.0):
            ok, x, y = _kite(px[k], py[k], piece, a, k, side)
            if ok:
                kite[k, 0], kite[k, 1], kite[k, 2] = side, x, y
                reach = max(reach, math.hypot(x - px[k], y - py[k]) + 1.0)
                break
        if kite[k, 0] == 0.0:
            all_cut = False
    if all_cut and (px[:m].max() - px[:m].min() <= 2.0 * reach
                    and py[:m].max() - py[:m].min() <= 2.0 * reach):
        kite[0, 0] = 0.0


@kernel
def _vertex(out, n, k, m, closed, piece, kite, side, vx, vy):
    """One side (1 left forward, -1 right backward) of vertex k."""
    if kite[k, 0] == side:
        return _put(out, n, kite[k, 1], kite[k, 2])
    a = k - 1 if k > 0 else m - 1
    first, second = (a, k) if side > 0.0 else (k, a)
    ax, ay = piece[first, 4] * side, piece[first, 5] * side
    bx, by = piece[second, 4] * side, piece[second, 5] * side
    n = _put(out, n, vx + ax, vy + ay)
    if ax != bx or ay != by:
        n = _put(out, n, vx, vy)
        n = _put(out, n, vx + bx, vy + by)
    return n


@kernel
def _chain(px, py, m, closed, extend, piece, kite, out, n, starts, nc):
    """The outline of one chain of m distinct points."""
    count = _pieces(px, py, m, closed, extend, piece)
    _plan(px, py, m, closed, piece, kite)
    nc = _begin(starts, nc, n)
    if not closed:  # the start edge of the first (lengthened) parallelogram
        n = _put(out, n, piece[0, 0] - piece[0, 4], piece[0, 1] - piece[0, 5])
        n = _put(out, n, piece[0, 0] + piece[0, 4], piece[0, 1] + piece[0, 5])
    for k in range(m):
        if closed or 0 < k < m - 1:
            n = _vertex(out, n, k, m, closed, piece, kite, 1.0, px[k], py[k])
    if closed:
        nc = _begin(starts, nc, n)
    else:  # the end edge of the last one
        e = count - 1
        n = _put(out, n, piece[e, 2] + piece[e, 4], piece[e, 3] + piece[e, 5])
        n = _put(out, n, piece[e, 2] - piece[e, 4], piece[e, 3] - piece[e, 5])
    for t in range(m):
        k = m - 1 - t
        if closed or 0 < k < m - 1:
            n = _vertex(out, n, k, m, closed, piece, kite, -1.0, px[k], py[k])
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
    piece = np.empty((longest, 6))
    kite = np.empty((longest, 3))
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
            nc = _begin(starts, nc, n)  # wound as the parallelograms are
            n = _put(out, n, px[0] - extend, py[0] - 0.5)
            n = _put(out, n, px[0] - extend, py[0] + 0.5)
            n = _put(out, n, px[0] + extend, py[0] + 0.5)
            n = _put(out, n, px[0] + extend, py[0] - 0.5)
        elif m >= 2:
            n, nc = _chain(px, py, m, is_closed, extend, piece, kite, out, n, starts, nc)
    _begin(starts, nc, n)
    return n, nc
