"""Stroke kernels: flattened centre lines to closed outline polygons.

The outline of one polyline
---------------------------
Walk the polyline forward along its left offset (distance r), turn around
the end with the cap, walk back along the right offset, and cap the start.
Every offset point is r * perp(d) from its vertex, perp the left normal of
the direction of *travel*: going back along the right side is travelling
the reversed segments, whose left normal is the forward right normal.  So
one join routine serves both sides, always building the join on the left
of travel, and one cap routine both ends.

Why filling that polygon with nonzero gives the stroke exactly
--------------------------------------------------------------
Subtract from the outline, segment by segment, the rectangles R_i (left
offset forward, across, right offset back, across).  What is left at each
vertex is either nothing (inner side: the outline goes A -> V -> B through
the vertex V, as the two rectangles' end edges do) or, on the outer side, a
closed wedge V -> A -> (arc, miter tip or bevel) -> B -> V.  Each piece has
the same orientation, so the winding number of every point is the number
of pieces covering it: nonzero fills exactly their union, which is the
stroke.  Overlaps (thick strokes on tight curves, 180-degree turns) add
winding, never holes.

On the inner side the A -> V -> B detour overlaps the two rectangles near
the boundary, where signed-area accumulation would count that area twice
(see scan.py).  Where the two inner offset lines meet within both segments
(each segment less the cut its other end takes), the outline goes through
their intersection instead, which is the union's true boundary:
overlap-free.  Otherwise the detour stays, and the fold it leaves is cut
out afterwards where the two inner offsets cross (_cut_fold); what still
overlaps (subpaths, loops, a pen wider than the curve) is resolved by the
exact cut of kernels/exact.py.

Joins inside a flattened curve
------------------------------
Vertices inside one flattened curve (``corner`` 0) are not corners of the
path: the stroke there is the Minkowski sum of the polyline with a disc,
i.e. a round join, which is within ``tol`` of the true curve's stroke when
the polyline is within ``tol`` of the curve.  A round join is replaced by
its miter point when the miter overshoots the arc by at most ``tol``
(r (1/cos(theta/2) - 1) <= tol, theta the turn): one vertex instead of two
or more.  So a cusp or a collinear cubic's turn-around gets a round end, as
Skia's stroker draws them.

Arcs (round joins and caps) are polygons with chords within ``tol`` of the
circle: a chord of angle phi on radius r deviates r (1 - cos(phi / 2)).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .flatten import TANGENT_STEP

JOIN_MITER = 0
JOIN_ROUND = 1
JOIN_BEVEL = 2
CAP_BUTT = 0
CAP_ROUND = 1
CAP_SQUARE = 2


@kernel(inline=True)
def _put(out, n, x, y):
    """Write a vertex if there is room; the count grows regardless, so the
    caller can size a second attempt exactly."""
    if n < out.shape[0]:
        out[n, 0] = x
        out[n, 1] = y
    return n + 1


@kernel(inline=True)
def _begin(starts, nc, n):
    if nc < starts.shape[0]:
        starts[nc] = n
    return nc + 1


@kernel
def arc_steps(angle, r, tol):
    """Chords for an arc of ``angle`` radians on radius r, each within tol."""
    c = max(-1.0, 1.0 - tol / r)
    step = 2.0 * math.acos(c)
    if step <= 0.0:
        step = 1e-3
    return max(1, int(math.ceil(angle / step - 1e-9)))


@kernel
def _arc(out, n, vx, vy, ux, uy, mx, my, angle, r, tol):
    """Interior vertices of the arc of ``angle`` from V + u, turning towards
    the unit direction m (|u| = r); the end points are the caller's."""
    k = arc_steps(angle, r, tol)
    step = angle / k
    if ux * my - uy * mx < 0.0:
        step = -step
    c = math.cos(step)
    s = math.sin(step)
    for _ in range(k - 1):
        ux, uy = ux * c - uy * s, ux * s + uy * c
        n = _put(out, n, vx + ux, vy + uy)
    return n


@kernel(inline=True)
def _inner_join(out, n, vx, vy, nax, nay, nbx, nby, eix, eiy, eox, eoy, len_in, len_out,
                r, tol, corner):
    """The inner side of a join: the intersection of the offset lines of the
    segments ei and eo (the chords either side; at a corner, past the
    tangent stubs) when both can hold the cut, else through the vertex."""
    dot = min(1.0, max(-1.0, eix * eox + eiy * eoy))
    if eix * eoy - eiy * eox >= 0.0 and dot > -1.0 + 1e-9:
        back = r * math.sqrt((1.0 - dot) / (1.0 + dot))
        if back <= min(len_in, len_out):
            k = r / (1.0 + dot)
            return _put(out, n, vx + (-eiy - eoy) * k, vy + (eix + eox) * k)
    # A tangent stub (kernels/flatten.py _insert_tangent_vertices) next to a
    # chord: the boundary runs from the stub's offset point along the
    # chord's offset line, which it meets within r (1/cos - 1).
    stub = 1.5 * TANGENT_STEP * tol
    if not corner and len_in <= stub < len_out:
        return _put(out, n, vx + r * nax, vy + r * nay)
    if not corner and len_out <= stub < len_in:
        return _put(out, n, vx + r * nbx, vy + r * nby)
    n = _put(out, n, vx + r * nax, vy + r * nay)
    n = _put(out, n, vx, vy)
    return _put(out, n, vx + r * nbx, vy + r * nby)


@kernel
def _join(out, n, vx, vy, dix, diy, dox, doy, eix, eiy, eox, eoy, len_in, len_out, r, join,
          limit, tol, corner, backward):
    """The outline at vertex V between travel directions di and do (unit),
    on the left of travel; see the module notes.  ei, eo and the lengths
    are the segments the inner side is cut from (see _inner_join).
    ``backward``: this is the return pass; at an exact 180-degree turn (no
    side is inner) the join is built on the outward pass only, since both
    passes building it would wind its area twice, which area accumulation
    cannot clamp at the edge."""
    nax, nay = -diy, dix
    nbx, nby = -doy, dox
    cross = dix * doy - diy * dox
    dot = min(1.0, max(-1.0, dix * dox + diy * doy))
    if dot >= 1.0 - 1e-12:  # straight on: both offsets are the same point
        return _put(out, n, vx + r * nax, vy + r * nay)
    if cross > 0.0 or (cross == 0.0 and backward):  # turning left: the inner side
        return _inner_join(out, n, vx, vy, nax, nay, nbx, nby, eix, eiy, eox, eoy,
                           len_in, len_out, r, tol, corner)
    cos_half = math.sqrt(0.5 * (1.0 + dot))
    if corner:
        round_join = join == JOIN_ROUND
        miter = join == JOIN_MITER and limit > 1.0 and cos_half * limit >= 1.0
    else:
        round_join = True
        miter = cos_half > 0.0 and r * (1.0 / cos_half - 1.0) <= tol
    if miter:
        k = r / (1.0 + dot)
        return _put(out, n, vx + (nax + nbx) * k, vy + (nay + nby) * k)
    n = _put(out, n, vx + r * nax, vy + r * nay)
    if round_join:
        mx, my = dix - dox, diy - doy
        m = math.hypot(mx, my)
        theta = math.atan2(abs(cross), dot)
        n = _arc(out, n, vx, vy, r * nax, r * nay, mx / m, my / m, theta, r, tol)
    return _put(out, n, vx + r * nbx, vy + r * nby)


@kernel
def _cap(out, n, ex, ey, dx, dy, r, cap, tol):
    """Vertices of a cap at end E with outward unit direction d, between
    E + r perp(d) (already written) and E - r perp(d) (written next)."""
    px, py = -dy * r, dx * r
    if cap == CAP_SQUARE:
        n = _put(out, n, ex + px + r * dx, ey + py + r * dy)
        n = _put(out, n, ex - px + r * dx, ey - py + r * dy)
    elif cap == CAP_ROUND:
        n = _arc(out, n, ex, ey, px, py, dx, dy, math.pi, r, tol)
    return n


@kernel
def _dot(out, n, starts, nc, x, y, r, cap, tol):
    """A zero-length stroke: a disc (round cap) or an upright square."""
    if cap == CAP_BUTT:
        return n, nc
    nc = _begin(starts, nc, n)
    if cap == CAP_SQUARE:
        n = _put(out, n, x - r, y - r)
        n = _put(out, n, x + r, y - r)
        n = _put(out, n, x + r, y + r)
        return _put(out, n, x - r, y + r), nc
    n = _put(out, n, x + r, y)
    return _arc(out, n, x, y, r, 0.0, 0.0, 1.0, 2.0 * math.pi, r, tol), nc


@kernel
def _segments(px, py, m, closed, sx, sy, sl):
    """Unit directions and lengths of the m - 1 (closed: m) segments."""
    count = m if closed else m - 1
    for k in range(count):
        j = k + 1 if k + 1 < m else 0
        dx = px[j] - px[k]
        dy = py[j] - py[k]
        length = math.hypot(dx, dy)
        sx[k] = dx / length
        sy[k] = dy / length
        sl[k] = length


@kernel
def _inner_cuts(sx, sy, m, closed, r, bk):
    """bk[k]: how far back along both segments the inner offset lines meet
    at vertex k, r tan(theta / 2) (0 at open ends).  A segment can take the
    inner intersection at one end only if both ends' cuts fit in it, so the
    joins are given each segment's length less the cut at its other end."""
    for k in range(m):
        if not closed and (k == 0 or k == m - 1):
            bk[k] = 0.0
            continue
        i = k - 1 if k > 0 else m - 1
        dot = min(1.0, sx[i] * sx[k] + sy[i] * sy[k])
        bk[k] = r * math.sqrt((1.0 - dot) / (1.0 + dot)) if dot > -1.0 + 1e-9 else math.inf


@kernel(inline=True)
def _before(k, m, closed, sl, pc, stub):
    """The segment the inner side at vertex k is cut from on the way in:
    the one ending at k, or at a corner the chord before its tangent stub."""
    i = k - 1 if k > 0 else m - 1
    if pc[k] and sl[i] <= stub and (closed or i > 0):
        i = i - 1 if i > 0 else m - 1
    return i


@kernel(inline=True)
def _after(k, m, closed, sl, pc, stub):
    """The segment the inner side at vertex k is cut from on the way out."""
    last = m - 1 if closed else m - 2
    i = k
    if pc[k] and sl[i] <= stub and (closed or i < last):
        i = i + 1 if i < m - 1 else 0
    return i


@kernel(inline=True)
def _vertex_join(px, py, pc, sx, sy, sl, bk, m, closed, k, backward, r, join, limit, tol,
                 out, n):
    """The join at vertex k, on the outward pass or the return pass."""
    i = k - 1 if k > 0 else m - 1
    stub = 1.5 * TANGENT_STEP * tol
    a = _before(k, m, closed, sl, pc, stub)
    b = _after(k, m, closed, sl, pc, stub)
    cut_a = sl[a] - bk[a]
    cut_b = sl[b] - bk[b + 1 if b + 1 < m else 0]
    if backward:
        return _join(out, n, px[k], py[k], -sx[k], -sy[k], -sx[i], -sy[i], -sx[b], -sy[b],
                     -sx[a], -sy[a], cut_b, cut_a, r, join, limit, tol, pc[k], True)
    return _join(out, n, px[k], py[k], sx[i], sy[i], sx[k], sy[k], sx[a], sy[a], sx[b], sy[b],
                 cut_a, cut_b, r, join, limit, tol, pc[k], False)


#: How many outline vertices either side of an inner pivot are searched
#: for the fold's crossing (see _cut_fold).
FOLD_WINDOW = 96


@kernel
def _crossing(ax, ay, bx, by, cx, cy, dx, dy):
    """Parameter t on AB where segments AB and CD cross, or -1."""
    rx, ry = bx - ax, by - ay
    sx, sy = dx - cx, dy - cy
    den = rx * sy - ry * sx
    if den == 0.0:
        return -1.0
    qx, qy = cx - ax, cy - ay
    t = (qx * sy - qy * sx) / den
    u = (qx * ry - qy * rx) / den
    if 0.0 < t <= 1.0 and 0.0 <= u < 1.0:
        return t
    return -1.0


@kernel
def _loop_area(out, i, j, x, y):
    """Signed area (shoelace) of the loop X, out[i], ..., out[j], X.  The
    outline keeps the stroke's body on the right of travel (perp_left is
    (-dy, dx)), so the body and a fold over it have negative area."""
    area = 0.0
    px, py = x, y
    for v in range(i, j + 1):
        area += px * out[v, 1] - out[v, 0] * py
        px, py = out[v, 0], out[v, 1]
    area += px * y - x * py
    return 0.5 * area


@kernel
def _cut_fold(out, lo, a, j_from, n):
    """Remove the fold an inner pivot leaves (see the module notes).

    out[a], out[a + 1], out[a + 2] are the pivot's A, V, B.  The outline
    before A (edges ending at out[lo + 1 .. a]) and after B (edges from
    out[j_from ..], j_from >= a + 2) run along the two inner offsets, which
    cross where the stroke's true inner boundary turns.  At the first
    crossing, the loop between is cut out and replaced by the crossing
    point: that loop winds the region the two segments' rectangles share a
    second time, which nonzero filling does not need and area accumulation
    would count twice at the boundary.  Returns (n, cut)."""
    if n > out.shape[0]:
        return n, False
    for j in range(j_from, n - 1):
        cx, cy, dx, dy = out[j, 0], out[j, 1], out[j + 1, 0], out[j + 1, 1]
        for i in range(a, lo, -1):
            t = _crossing(out[i - 1, 0], out[i - 1, 1], out[i, 0], out[i, 1], cx, cy, dx, dy)
            if t < 0.0:
                continue
            x = out[i - 1, 0] + t * (out[i, 0] - out[i - 1, 0])
            y = out[i - 1, 1] + t * (out[i, 1] - out[i - 1, 1])
            if _loop_area(out, i, j, x, y) >= 0.0:
                continue  # wound against the body: not a fold, keep it
            out[i, 0] = x
            out[i, 1] = y
            for v in range(j + 1, n):
                out[i + 1 + v - (j + 1), 0] = out[v, 0]
                out[i + 1 + v - (j + 1), 1] = out[v, 1]
            return i + 1 + n - (j + 1), True
    return n, False


@kernel(inline=True)
def _pass_join(px, py, pc, sx, sy, sl, bk, m, closed, k, backward, r, join, limit, tol,
               out, n, pass_start, fold):
    """_vertex_join, then fold removal: ``fold`` holds (A's index, first
    after-edge not yet searched) of the pending inner pivot, or (-1, 0)."""
    n0 = n
    n = _vertex_join(px, py, pc, sx, sy, sl, bk, m, closed, k, backward, r, join, limit,
                     tol, out, n)
    n = search_fold(out, n, fold, pass_start)
    if (n - n0 >= 3 and n <= out.shape[0] and out[n - 2, 0] == px[k]
            and out[n - 2, 1] == py[k]):  # an inner pivot A, V, B
        fold[0] = n - 3
        fold[1] = n - 1
    return n


@kernel(inline=True)
def search_fold(out, n, fold, lo):
    """Search the pending fold, ``fold`` = (A's index, first after-edge not
    yet searched) or (-1, 0) for none, against the edges written since, no
    further back than ``lo``; a cut, or a fold left too far behind, ends it."""
    if fold[0] >= 0:
        a = fold[0]
        n, cut = _cut_fold(out, max(lo, a - FOLD_WINDOW), a, fold[1], n)
        if cut or n - a > FOLD_WINDOW:
            fold[0] = -1
        else:
            fold[1] = max(n - 1, a + 2)
    return n


@kernel(inline=True)
def _end_fold(out, start, n, fold):
    """Search a pending fold against the edges written since, then close it."""
    n = search_fold(out, n, fold, start)
    fold[0] = -1
    return n


@kernel
def _stroke_open(px, py, pc, m, sx, sy, sl, bk, r, join, cap, limit, tol, out, n, starts, nc):
    """One polygon: the start cap, the left offset forward, the end cap, the
    right offset back.  A fold is searched over its own side and the cap
    before it (a short dash's cap can cut it), never the other side."""
    nc = _begin(starts, nc, n)
    fold = np.array([-1, 0])
    start = n
    n = _put(out, n, px[0] + r * sy[0], py[0] - r * sx[0])
    n = _cap(out, n, px[0], py[0], -sx[0], -sy[0], r, cap, tol)
    n = _put(out, n, px[0] - r * sy[0], py[0] + r * sx[0])
    for k in range(1, m - 1):
        n = _pass_join(px, py, pc, sx, sy, sl, bk, m, False, k, False, r, join, limit, tol,
                       out, n, start, fold)
    e = m - 1
    end_cap = n
    n = _put(out, n, px[e] - r * sy[e - 1], py[e] + r * sx[e - 1])
    n = _cap(out, n, px[e], py[e], sx[e - 1], sy[e - 1], r, cap, tol)
    n = _put(out, n, px[e] + r * sy[e - 1], py[e] - r * sx[e - 1])
    n = _end_fold(out, start, n, fold)
    for k in range(m - 2, 0, -1):
        n = _pass_join(px, py, pc, sx, sy, sl, bk, m, False, k, True, r, join, limit, tol,
                       out, n, end_cap, fold)
    if n < out.shape[0]:  # the closing edge, present while the last fold is searched
        n = _put(out, n, out[start, 0], out[start, 1])
        n = _end_fold(out, end_cap, n, fold) - 1
    return n, nc


@kernel
def _stroke_closed(px, py, pc, m, sx, sy, sl, bk, r, join, limit, tol, out, n, starts, nc):
    """Two loops: the left offset forward and the right offset backward.

    Each loop starts at a vertex inside a flattened curve where it can
    (a join there is one point), so that the corner where the contour
    closes has edges on both sides for its fold to be cut against."""
    pc[0] = 1  # where the contour closes is always a corner
    first = 0
    for k in range(m):
        if not pc[k]:
            first = k
            break
    fold = np.array([-1, 0])
    nc = _begin(starts, nc, n)
    start = n
    for t in range(m):
        k = (first + t) % m
        n = _pass_join(px, py, pc, sx, sy, sl, bk, m, True, k, False, r, join, limit, tol,
                       out, n, start, fold)
    nc = _begin(starts, nc, n)
    fold[0] = -1
    start = n
    for t in range(m):
        k = (first - t) % m
        n = _pass_join(px, py, pc, sx, sy, sl, bk, m, True, k, True, r, join, limit, tol,
                       out, n, start, fold)
    return n, nc


@kernel
def _distinct(verts, corner, a, b, closed, eps, px, py, pc):
    """Copy verts[a:b] without repeated points (within eps) into px, py, pc;
    a repeated point keeps the corner flag of either copy.  Returns the count."""
    m = 0
    for i in range(a, b):
        x = verts[i, 0]
        y = verts[i, 1]
        if m > 0 and abs(x - px[m - 1]) <= eps and abs(y - py[m - 1]) <= eps:
            pc[m - 1] = max(pc[m - 1], corner[i])
            continue
        px[m] = x
        py[m] = y
        pc[m] = corner[i]
        m += 1
    if closed and m > 1 and abs(px[m - 1] - px[0]) <= eps and abs(py[m - 1] - py[0]) <= eps:
        m -= 1
    return m


@kernel
def stroke_polylines(verts, corner, begin, end, closed, r, join, cap, limit, tol, out, starts):
    """Outline polygons of polylines verts[begin[i]:end[i]] (``closed`` per
    polyline).  Writes as much as fits into ``out`` and ``starts`` and
    returns (vertex count, contour count); when either is larger than its
    buffer, call again with buffers of that size."""
    longest = 1
    for i in range(begin.shape[0]):
        longest = max(longest, end[i] - begin[i])
    work = np.empty((6, longest))  # one allocation: thousands of tiny strokes
    px, py, sx, sy, sl, bk = work[0], work[1], work[2], work[3], work[4], work[5]
    pc = np.empty(longest, dtype=np.uint8)
    eps = tol * 1e-3
    n = 0
    nc = 0
    for i in range(begin.shape[0]):
        is_closed = closed[i] != 0
        m = _distinct(verts, corner, begin[i], end[i], is_closed, eps, px, py, pc)
        if m == 0:
            continue
        if m == 1:
            if is_closed or end[i] - begin[i] > 1:  # a zero-length stroke
                n, nc = _dot(out, n, starts, nc, px[0], py[0], r, cap, tol)
            continue
        _segments(px, py, m, is_closed, sx, sy, sl)
        _inner_cuts(sx, sy, m, is_closed, r, bk)
        if is_closed:
            n, nc = _stroke_closed(px, py, pc, m, sx, sy, sl, bk, r, join, limit, tol,
                                   out, n, starts, nc)
        else:
            n, nc = _stroke_open(px, py, pc, m, sx, sy, sl, bk, r, join, cap, limit, tol,
                                 out, n, starts, nc)
    _begin(starts, nc, n)
    return n, nc


@kernel
def stroke_polylines_sized(verts, corner, begin, end, closed, r, join, cap, limit, tol):
    """stroke_polylines into buffers of the right size.

    Returns (vertices (n, 2), contour_starts (contours + 1,)).
    """
    size = 4 * verts.shape[0] + 64
    contours = 2 * begin.shape[0] + 2
    while True:
        out = np.empty((size, 2))
        starts = np.empty(contours, dtype=np.int64)
        n, nc = stroke_polylines(verts, corner, begin, end, closed, r, join, cap, limit,
                                 tol, out, starts)
        if n <= size and nc + 1 <= contours:
            return out[:n], starts[:nc + 1]
        size = max(size, n)
        contours = max(contours, nc + 1)

