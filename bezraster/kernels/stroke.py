"""Stroke kernels: flattened centre lines to outlines whose nonzero region is the stroke.

The stroke as a union of pieces
-------------------------------
The stroke of a flattened path is the union of these pieces, all convex
and all wound the same way:

* per chord, its rectangle (the chord swept by the pen's normal segment of
  half-width r), clipped where the chord ends a curve by the half-plane
  behind the curve's true normal there (flatten.py hands the true tangent of
  each curve end beside the points); a clip is used only while it cuts off
  at most half the chord (r tan(angle) <= length / 2), else the rectangle is
  kept whole;
* at a vertex inside a flattened curve, the circular sector between the two
  chords' normals on the outer side (the Minkowski sum with the pen: within
  the flattening tolerance of the curve's stroke); replaced by its miter
  quadrilateral when the miter overshoots the arc by at most ``tol``;
* the same sector between a chord and the true tangent at a curve's end,
  and, where that end's clip was dropped (so the pen turns about the end
  from the chord's normal to the true one), the inner half's sector there
  too (_end_sectors);
* at a vertex between path segments, the user's join on the outer side of
  the turn between the two true tangents: miter quadrilateral (within the
  limit), round sector or bevel triangle;
* at the ends of an open polyline the caps (square: a rectangle, round: a
  half disk), on the true tangents; a polyline of zero length is a dot;
* at a vertex inside a curve whose two chords are too short to cover it,
  the sector the inner half of the normal sweeps there too (the SVG
  definition's region: a thick pen on a tight turn, a near-cusp);
* at a cubic's cusp (flatten.cusp_parameter, Skia's test), a disk, which
  Skia adds there where the SVG definition sweeps nothing;
* dashes are open polylines of their own.

The outline is the chain sum of the pieces' boundaries
------------------------------------------------------
The outline walks each polyline's left side forward and its right side
backward (a closed polyline: two loops), and at every vertex emits, for each
turn between consecutive directions (incoming chord, tangents, outgoing
chord), the part of the pieces' boundaries on that side: on the outer side
of the turn the wedge's arc, miter tip or bevel; on the inner side the path
through the vertex, A -> V -> B, where A and B end the two pieces' end
edges (a clip's corner on the normal line stands for A or B).  Every edge
of a piece's boundary not emitted is shared with a neighbouring piece and
traversed by both in opposite directions.  A miter tip (a wedge within tol
of its arc) stands for the offset corners A and B it replaces only where the
outline's neighbouring point lies on the same offset line, so that the
chains differ by a degenerate triangle: not beside a butt or round cap,
whose edge leaves the offset line at that corner (the straight edge from
the tip across the pen cut off a triangle r wide and r tan(turn / 2) deep).
So, as 1-chains, the outline is
exactly the sum of the pieces' boundaries, and its winding number at any
point is the number of pieces that cover it (all are wound the same way).
Nonzero filling therefore fills exactly the union.

Kites: where pieces overlap at the inner side of a vertex
----------------------------------------------------------
The detour A -> V -> B leaves the two chords' pieces overlapping in the
kite K = (A, V, B, X), X where their offset lines meet.  The outline may
replace the detour by X, which subtracts the closed chain of K: the winding
becomes (pieces covering) - (kites covering).  That is still >= 1 exactly on
the union when every cut kite lies inside both pieces next to its vertex
(tested: all its corners are in both convex pieces): a point in the kites
of a set S of vertices is in the pieces on both sides of each, at least
|S| + 1 of them along a path of pieces; on a closed polyline the count is
only |S| if every vertex's kite contains the point, so when every vertex of
a closed polyline is cut and its vertices lie within two kite radii in x
and in y, the first vertex keeps its detour.  Outside the union no kite
covers anything, so the winding there stays 0.

The argument asks only that each cut region lie in both pieces next to its
vertex, not that it be the whole kite.  At a vertex inside a curve whose
kite is not inside both pieces (a pen wider than about the curvature
radius: A is beyond the next chord's end line, or B before the previous
one's start), the part of the kite in both pieces, Z = K clipped by the
previous chord's start line, the next chord's end line and their clips
there (_partial_cut), is cut instead: the kite lies within both
rectangles' lateral bounds and on the near side of their end lines at V,
so Z lies in both pieces, and the side runs A, Z's boundary away from V, B.
The spike A -> V -> B, r long on each side and crossing every other spike
of a tight fan near the centre line, no longer reaches V; what is left of
it runs from the offset corner to the end lines of the neighbouring
chords.  (The full kite is a special Z; partial cuts count as cuts in the
cycle exception, |X - V| bounding their reach.)

Where the pen is narrower than the curvature, kites are cut at every inner
vertex and the outline does not overlap itself; elsewhere (folds of a thick
pen on a tight curve, 180-degree turns, subpaths and dashes meeting, a path
crossing itself) it does, and the raster core resolves those pixels exactly
(kernels/exact.py).

Arcs (round joins and caps) are polygons of chords of angle phi with
r (1 - cos(phi / 2)) <= tol (arc_steps).  Their interior vertices are not on
the circle but at R = r sqrt(phi / sin(phi)), where each triangle (V, two
vertices) has its sector's area: inscribed chords would lose about
(2/3) tol of area per unit of arc, all on one side, which on a round cap's
edge pixels averages near 2/255; balanced, the errors cancel along the
arc, and the polygon stays within about (2/3) tol of the circle.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel

JOIN_MITER = 0
JOIN_ROUND = 1
JOIN_BEVEL = 2
CAP_BUTT = 0
CAP_ROUND = 1
CAP_SQUARE = 2

# Kinds of turn between consecutive directions at a vertex.
_INTERIOR = 0   # two chords of one flattened curve: a round wedge
_CLIP_IN = 1    # a chord, then the true tangent at its curve's end
_CLIP_OUT = 2   # the true tangent at a curve's start, then its first chord
_JOIN = 3       # two path segments: the user's join

#: Turns with |cross| and 1 - dot below this are straight on.
STRAIGHT = 1e-12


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
    the unit direction m (|u| = r); the end points are the caller's.  The
    vertices are at the radius that gives each chord's triangle the area of
    its sector (module notes)."""
    k = arc_steps(angle, r, tol)
    step = angle / k
    grow = math.sqrt(step / math.sin(step)) if 1e-9 < step < math.pi else 1.0
    if ux * my - uy * mx < 0.0:
        step = -step
    c = math.cos(step)
    s = math.sin(step)
    for _ in range(k - 1):
        ux, uy = ux * c - uy * s, ux * s + uy * c
        n = _put(out, n, vx + grow * ux, vy + grow * uy)
    return n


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
    """A zero-length stroke: a disc (round cap) or an upright square, wound
    as every piece of an outline is (negative shoelace area with y down), so
    that it unites with the others."""
    if cap == CAP_BUTT:
        return n, nc
    nc = _begin(starts, nc, n)
    if cap == CAP_SQUARE:
        n = _put(out, n, x - r, y - r)
        n = _put(out, n, x - r, y + r)
        n = _put(out, n, x + r, y + r)
        return _put(out, n, x + r, y - r), nc
    n = _put(out, n, x + r, y)
    return _arc(out, n, x, y, r, 0.0, 0.0, -1.0, 2.0 * math.pi, r, tol), nc


# --- one polyline's geometry ---------------------------------------------------------------

@kernel
def _distinct(verts, corner, tangent, a, b, closed, eps, px, py, pc, tg):
    """Copy verts[a:b] without repeated points (within eps) into px, py, pc, tg;
    a repeated point is a corner if either copy is, arrives as the first copy
    and leaves as the last.  Returns the count."""
    m = 0
    for i in range(a, b):
        x = verts[i, 0]
        y = verts[i, 1]
        if m > 0 and abs(x - px[m - 1]) <= eps and abs(y - py[m - 1]) <= eps:
            pc[m - 1] = max(pc[m - 1], corner[i])
            if tangent.shape[0] > 0 and (tangent[i, 2] != 0.0 or tangent[i, 3] != 0.0):
                tg[m - 1, 2] = tangent[i, 2]
                tg[m - 1, 3] = tangent[i, 3]
            continue
        px[m] = x
        py[m] = y
        pc[m] = corner[i]
        for c in range(4):
            tg[m, c] = tangent[i, c] if tangent.shape[0] > 0 else 0.0
        m += 1
    if closed and m > 1 and abs(px[m - 1] - px[0]) <= eps and abs(py[m - 1] - py[0]) <= eps:
        m -= 1  # the closing point is the first one: it arrives as the last copy did
        pc[0] = max(pc[0], pc[m])
        if tg[m, 0] != 0.0 or tg[m, 1] != 0.0:
            tg[0, 0] = tg[m, 0]
            tg[0, 1] = tg[m, 1]
    return m


@kernel(inline=True)
def _chord(px, py, m, k):
    """(j, dx, dy, length) of the chord from point k to the next, j (0 after
    the last: the closing chord).  Inlined: it runs per vertex."""
    j = k + 1 if k + 1 < m else 0
    dx = px[j] - px[k]
    dy = py[j] - py[k]
    return j, dx, dy, math.hypot(dx, dy)


@kernel
def _segments(px, py, m, closed, seg):
    """seg[k] = (unit direction x, y, length) of the m - 1 (closed: m) chords."""
    count = m if closed else m - 1
    for k in range(count):
        _, dx, dy, length = _chord(px, py, m, k)
        seg[k, 0] = dx / length
        seg[k, 1] = dy / length
        seg[k, 2] = length


@kernel(inline=True)
def _clip_ok(cx, cy, tx, ty, length, r, share):
    """Whether the clip of a chord (unit c) by the normal of tangent t cuts
    off at most ``share`` of the chord: r tan(angle) <= share x length (a
    half when the chord's other end may be clipped too, so that the two
    cuts cannot meet inside it; all of it when that end is inside a curve)."""
    cos = cx * tx + cy * ty
    if cos <= 1e-9:
        return False
    return r * abs(cx * ty - cy * tx) <= share * length * cos


@kernel(inline=True)
def _clip_share(pc, v, m, closed):
    """How much of a chord a clip at one end may cut (_clip_ok), v being the
    chord's other end: all of it unless v can be clipped (a corner, or an
    open polyline's end)."""
    if pc[v] == 1 or (not closed and (v == 0 or v == m - 1)):
        return 0.5
    return 1.0


@kernel(inline=True)
def _tangent(tg, k, c, seg, i):
    """Vertex k's true tangent in columns c, c + 1, or chord i's direction."""
    tx, ty = tg[k, c], tg[k, c + 1]
    if tx == 0.0 and ty == 0.0:
        return seg[i, 0], seg[i, 1]
    return tx, ty


#: A join whose two tangents differ by less than this (radians, as |sin|)
#: is a smooth joint (splines, arcs, circles): its vertex is stroked as one
#: inside a curve, since the join it would get spans r x this at most.
SMOOTH_JOIN = 1e-6


@kernel(inline=True)
def _directions(k, m, closed, pc, tg, seg, r, dirs, kinds):
    """The directions at vertex k in travel order (incoming chord, true
    tangents at a corner or an end, outgoing chord) into dirs[k], the kind of
    each turn between them into kinds[k]; returns how many directions.  A
    clip that would cut off more than half its chord becomes an interior
    turn, and so does a smooth joint (SMOOTH_JOIN).  A vertex inside a curve
    (two chords, one round turn) returns 0 and is left to _interior_side."""
    has_in = closed or k > 0
    has_out = closed or k < m - 1
    i = k - 1 if k > 0 else m - 1
    corner = pc[k] == 1 or not has_in or not has_out
    if corner and has_in and has_out:
        ax, ay = _tangent(tg, k, 0, seg, i)
        bx, by = _tangent(tg, k, 2, seg, k)
        corner = not (abs(ax * by - ay * bx) <= SMOOTH_JOIN and ax * bx + ay * by > 0.0)
    q = 0
    if has_in:
        dirs[k, q, 0], dirs[k, q, 1] = seg[i, 0], seg[i, 1]
        q += 1
    if corner:
        if has_in:
            tx, ty = _tangent(tg, k, 0, seg, i)
            dirs[k, q, 0], dirs[k, q, 1] = tx, ty
            share = _clip_share(pc, i, m, closed)
            ok = _clip_ok(seg[i, 0], seg[i, 1], tx, ty, seg[i, 2], r, share)
            kinds[k, q - 1] = _CLIP_IN if ok else _INTERIOR
            q += 1
        if has_out:
            tx, ty = _tangent(tg, k, 2, seg, k)
            if has_in:
                kinds[k, q - 1] = _JOIN
            dirs[k, q, 0], dirs[k, q, 1] = tx, ty
            q += 1
            dirs[k, q, 0], dirs[k, q, 1] = seg[k, 0], seg[k, 1]
            j = k + 1 if k + 1 < m else 0
            share = _clip_share(pc, j, m, closed)
            ok = _clip_ok(seg[k, 0], seg[k, 1], tx, ty, seg[k, 2], r, share)
            kinds[k, q - 1] = _CLIP_OUT if ok else _INTERIOR
            q += 1
    else:
        q = 0  # inside a curve: the fast path (_interior_side), no directions stored
    return q


@kernel(inline=True)
def _reverse(dirs, kinds, k, q, back_dirs, back_kinds):
    """The directions and turns of vertex k travelled backward, into
    back_dirs[0] and back_kinds[0]."""
    for i in range(q):
        back_dirs[0, i, 0] = -dirs[k, q - 1 - i, 0]
        back_dirs[0, i, 1] = -dirs[k, q - 1 - i, 1]
    for i in range(q - 1):
        kind = kinds[k, q - 2 - i]
        if kind == _CLIP_IN:
            kind = _CLIP_OUT
        elif kind == _CLIP_OUT:
            kind = _CLIP_IN
        back_kinds[0, i] = kind


# --- what one side of a vertex emits ---------------------------------------------------------

@kernel(inline=True)
def _straight(ax, ay, bx, by):
    return abs(ax * by - ay * bx) <= STRAIGHT and ax * bx + ay * by > 0.0


@kernel(inline=True)
def _wedge(out, n, vx, vy, ax, ay, bx, by, kind, first, last, r, join, limit, tol):
    """The outer side of a turn from a to b at V: a miter tip (replacing A
    when the turn is the vertex's first, and standing for B when its last,
    as the tip is on the offset lines), an arc, or a bevel; then B."""
    nax, nay = -ay, ax
    nbx, nby = -by, bx
    cross = ax * by - ay * bx
    dot = min(1.0, max(-1.0, ax * bx + ay * by))
    cos_half = math.sqrt(0.5 * (1.0 + dot))
    if kind == _JOIN:
        round_join = join == JOIN_ROUND
        miter = join == JOIN_MITER and limit > 1.0 and cos_half * limit >= 1.0
    else:
        round_join = True
        miter = cos_half > 0.0 and r * (1.0 / cos_half - 1.0) <= tol
    if miter:
        k = r / (1.0 + dot)
        if first:
            n -= 1
        n = _put(out, n, vx + (nax + nbx) * k, vy + (nay + nby) * k)
        if last:
            return n
    elif round_join:
        mx, my = ax - bx, ay - by
        mm = math.hypot(mx, my)
        theta = math.atan2(abs(cross), dot)
        n = _arc(out, n, vx, vy, r * nax, r * nay, mx / mm, my / mm, theta, r, tol)
    return _put(out, n, vx + r * nbx, vy + r * nby)


@kernel
def _side(out, n, vx, vy, dirs, kinds, k, q, backward, r, join, limit, tol, tips):
    """The outline on the left of travel at vertex V (module notes), for the
    directions dirs[k, :q] and turns kinds[k]: from the incoming chord's
    offset line to the outgoing one's.  ``tips``: bit 0, a miter tip may
    replace A (the point before A is on A's offset line); bit 1, it may
    stand for B (the point after B is on B's): not next to a butt or round
    cap, whose edge leaves the offset line at A or B (module notes)."""
    first = -1
    last = -1
    for i in range(q - 1):
        if not _straight(dirs[k, i, 0], dirs[k, i, 1], dirs[k, i + 1, 0], dirs[k, i + 1, 1]):
            if first < 0:
                first = i
            last = i
    n = _put(out, n, vx - r * dirs[k, 0, 1], vy + r * dirs[k, 0, 0])
    junction = False  # the last point is the junction a clip into a tangent left
    for i in range(max(first, 0), last + 1):
        ax, ay = dirs[k, i, 0], dirs[k, i, 1]
        bx, by = dirs[k, i + 1, 0], dirs[k, i + 1, 1]
        if _straight(ax, ay, bx, by):
            continue
        cross = ax * by - ay * bx
        kind = kinds[k, i]
        if cross < 0.0 or (cross == 0.0 and not backward):  # the outer side: a wedge
            n = _wedge(out, n, vx, vy, ax, ay, bx, by, kind, i == first and (tips & 1) != 0,
                       i == last and (tips & 2) != 0, r, join, limit, tol)
            junction = False
        elif kind == _CLIP_IN:  # the chord's offset line meets the tangent's normal, then B
            s = r / (ax * bx + ay * by)
            if 0 < n <= out.shape[0]:
                out[n - 1, 0] = vx - s * by
                out[n - 1, 1] = vy + s * bx
            n = _put(out, n, vx - r * by, vy + r * bx)
            junction = True
        elif kind == _CLIP_OUT:  # the tangent's normal meets the chord's offset line
            s = r / (ax * bx + ay * by)
            if junction:  # straight on from a clip in: B was only a junction
                n -= 1
            n = _put(out, n, vx - s * ay, vy + s * ax)
            junction = False
        else:  # the inner side of an interior turn or a join: through the vertex
            n = _put(out, n, vx, vy)
            n = _put(out, n, vx - r * by, vy + r * bx)
            junction = False
    return n


@kernel(inline=True)
def _interior_point(vx, vy, ax, ay, bx, by, backward, r, tol):
    """(True, x, y) when _interior_side emits the single vertex (x, y) (a
    straight joint, or an outer side whose miter tip is within tol), else
    (False, 0, 0); from scalars, so that the common vertex passes no array
    to an inlined helper (they pay reference counts at every call)."""
    if _straight(ax, ay, bx, by):
        return True, vx - r * ay, vy + r * ax
    cross = ax * by - ay * bx
    if not (cross < 0.0 or (cross == 0.0 and not backward)):
        return False, 0.0, 0.0
    dot = min(1.0, max(-1.0, ax * bx + ay * by))
    cos_half = math.sqrt(0.5 * (1.0 + dot))
    if not (cos_half > 0.0 and r * (1.0 / cos_half - 1.0) <= tol):
        return False, 0.0, 0.0
    f = r / (1.0 + dot)
    return True, vx + (-ay - by) * f, vy + (ax + bx) * f


@kernel(inline=True)
def _interior_side(out, n, vx, vy, ax, ay, bx, by, backward, r, tol):
    """_side for a vertex inside a curve, travelling from chord a to chord b:
    the round wedge (its miter tip when within tol) or the path through V."""
    cross = ax * by - ay * bx
    if _straight(ax, ay, bx, by):
        return _put(out, n, vx - r * ay, vy + r * ax)
    if cross < 0.0 or (cross == 0.0 and not backward):
        n = _put(out, n, vx - r * ay, vy + r * ax)
        return _wedge(out, n, vx, vy, ax, ay, bx, by, _INTERIOR, True, True, r, 0, 1.0, tol)
    n = _put(out, n, vx - r * ay, vy + r * ax)
    n = _put(out, n, vx, vy)
    return _put(out, n, vx - r * by, vy + r * bx)


# --- kites -------------------------------------------------------------------------------------

@kernel(inline=True)
def _in_piece(x, y, j, m, px, py, seg, clips, r):
    """Whether (x, y) is in chord j's piece: its rectangle, less the clips at
    its ends (clips[j] = start tangent or 0, then end tangent or 0)."""
    k = j + 1 if j + 1 < m else 0
    dx = x - px[j]
    dy = y - py[j]
    eps = 1e-9 * (r + seg[j, 2])
    s = dx * seg[j, 0] + dy * seg[j, 1]
    t = dy * seg[j, 0] - dx * seg[j, 1]
    if s < -eps or s > seg[j, 2] + eps or abs(t) > r + eps:
        return False
    if dx * clips[j, 0] + dy * clips[j, 1] < -eps:
        return False
    return (x - px[k]) * clips[j, 2] + (y - py[k]) * clips[j, 3] <= eps


@kernel(inline=True)
def _piece_clips(k, q, dirs, kinds, m, clips):
    """Record vertex k's clips in the pieces of the chords either side."""
    if q >= 2 and kinds[k, 0] == _CLIP_IN:
        i = k - 1 if k > 0 else m - 1
        clips[i, 2] = dirs[k, 1, 0]
        clips[i, 3] = dirs[k, 1, 1]
    if q >= 2 and kinds[k, q - 2] == _CLIP_OUT:
        clips[k, 0] = dirs[k, q - 2, 0]
        clips[k, 1] = dirs[k, q - 2, 1]


@kernel(inline=True)
def _in_both(x, y, a, k, m, px, py, seg, clips, r):
    return (_in_piece(x, y, a, m, px, py, seg, clips, r)
            and _in_piece(x, y, k, m, px, py, seg, clips, r))


@kernel
def _kite(k, m, px, py, seg, clips, dirs, kinds, j, q, backward, r, join, limit, tol, work):
    """The kite cut at vertex k on the left of travel for the directions
    dirs[j, :q], or (False, 0, 0): only where every turn on that side is
    inner, the two chords' offset lines meet, and the kite's corners lie in
    both chords' pieces."""
    for i in range(q - 1):
        ax, ay = dirs[j, i, 0], dirs[j, i, 1]
        bx, by = dirs[j, i + 1, 0], dirs[j, i + 1, 1]
        if not _straight(ax, ay, bx, by) and ax * by - ay * bx <= 0.0:
            return False, 0.0, 0.0
    ux, uy = dirs[j, 0, 0], dirs[j, 0, 1]
    wx, wy = dirs[j, q - 1, 0], dirs[j, q - 1, 1]
    dot = ux * wx + uy * wy
    if dot <= -1.0 + 1e-9 or ux * wy - uy * wx <= 0.0:
        return False, 0.0, 0.0
    f = r / (1.0 + dot)
    xx = px[k] + (-uy - wy) * f
    xy = py[k] + (ux + wx) * f
    a = k - 1 if k > 0 else m - 1
    if not _in_both(xx, xy, a, k, m, px, py, seg, clips, r):
        return False, 0.0, 0.0
    if q == 2:  # inside a curve: A and B, the inner offset corners
        if not (_in_both(px[k] - r * uy, py[k] + r * ux, a, k, m, px, py, seg, clips, r)
                and _in_both(px[k] - r * wy, py[k] + r * wx, a, k, m, px, py, seg, clips, r)):
            return False, 0.0, 0.0
        return True, xx, xy
    count = _side(work, 0, px[k], py[k], dirs, kinds, j, q, backward, r, join, limit, tol, 3)
    if count > work.shape[0]:
        return False, 0.0, 0.0
    for i in range(count):
        if not _in_both(work[i, 0], work[i, 1], a, k, m, px, py, seg, clips, r):
            return False, 0.0, 0.0
    return True, xx, xy


@kernel(inline=True)
def _closed_form_kite(vx, vy, ux, uy, lu, wx, wy, lw, unclipped, r):
    """The kite cut at a vertex inside a curve, turning from chord u (length
    lu) to chord w (length lw), where it is decided from scalars (an inlined
    helper with array arguments pays their reference counts at every
    vertex): (side, x, y) as _interior_kite returns them, or side 2 when its
    containment tests must decide."""
    cross = ux * wy - uy * wx
    dot = ux * wx + uy * wy
    if cross == 0.0 or dot <= -1.0 + 1e-9 or _straight(ux, uy, wx, wy):
        return 0.0, 0.0, 0.0
    if dot > 0.0 and r * abs(cross) <= min(lu, lw) and unclipped:
        # In closed form, for unclipped chords turning by phi < 90 degrees:
        # A is r sin(phi) along chord w's piece and r cos(phi) from its
        # line (B likewise in chord u's), and X is r tan(phi / 2) <=
        # r sin(phi) back along both; so all three are in the pieces.
        side = 1.0 if cross > 0.0 else -1.0
        f = side * r / (1.0 + dot)
        return side, vx + (-uy - wy) * f, vy + (ux + wx) * f
    return 2.0, 0.0, 0.0


@kernel(inline=True)
def _interior_kite(k, m, px, py, seg, clips, r):
    """The kite cut at vertex k inside a curve where _closed_form_kite left
    it to the containment tests (side 2): (side 1 left, -1 right or 0 for
    none, x, y).  A and B (the inner offset corners) are corners of their
    own chords' pieces, so X in both pieces, A in the next and B in the
    previous decide it."""
    a = k - 1 if k > 0 else m - 1
    ux, uy = seg[a, 0], seg[a, 1]
    wx, wy = seg[k, 0], seg[k, 1]
    side = 1.0 if ux * wy - uy * wx > 0.0 else -1.0
    f = side * r / (1.0 + ux * wx + uy * wy)
    xx = px[k] + (-uy - wy) * f
    xy = py[k] + (ux + wx) * f
    if not (_in_both(xx, xy, a, k, m, px, py, seg, clips, r)
            and _in_piece(px[k] - side * r * uy, py[k] + side * r * ux, k, m, px, py, seg,
                          clips, r)
            and _in_piece(px[k] - side * r * wy, py[k] + side * r * wx, a, m, px, py, seg,
                          clips, r)):
        return 0.0, 0.0, 0.0
    return side, xx, xy


@kernel(inline=True)
def _clip_half_plane(src, m, dst, vx, vy, dx, dy, c):
    """The convex polygon src[:m] cut to the half-plane (P - V) . d >= c, into
    dst; returns its vertex count (Sutherland-Hodgman)."""
    k = 0
    for i in range(m):
        j = i + 1 if i + 1 < m else 0
        fi = (src[i, 0] - vx) * dx + (src[i, 1] - vy) * dy - c
        fj = (src[j, 0] - vx) * dx + (src[j, 1] - vy) * dy - c
        if fi >= 0.0:
            dst[k, 0] = src[i, 0]
            dst[k, 1] = src[i, 1]
            k += 1
        if (fi > 0.0 and fj < 0.0) or (fi < 0.0 and fj > 0.0):
            t = fi / (fi - fj)
            dst[k, 0] = src[i, 0] + t * (src[j, 0] - src[i, 0])
            dst[k, 1] = src[i, 1] + t * (src[j, 1] - src[i, 1])
            k += 1
    return k


@kernel
def _partial_cut(out, n, k, m, px, py, seg, clips, ux, uy, wx, wy, r, buf):
    """The inner side at vertex k inside a curve whose kite cannot be cut
    whole: the kite (V, A, X, B) less what lies outside either chord's piece,
    Z (module notes), is cut, so the side runs A, Z's boundary away from V,
    B instead of A, V, B.  Travelling from chord u to chord w (unit
    directions; either way along the polyline), Z is the kite clipped by the
    far end line of each chord's piece and by its clip there; the kite
    itself lies within both pieces' lateral bounds and on the near side of
    their end lines at V, so Z lies in both pieces."""
    a = k - 1 if k > 0 else m - 1
    j = k + 1 if k + 1 < m else 0
    vx, vy = px[k], py[k]
    side = 1.0 if ux * wy - uy * wx > 0.0 else -1.0
    ax, ay = vx - side * r * uy, vy + side * r * ux
    bx, by = vx - side * r * wy, vy + side * r * wx
    f = side * r / (1.0 + ux * wx + uy * wy)
    src = buf[0]
    dst = buf[1]
    src[0, 0], src[0, 1] = vx, vy
    src[1, 0], src[1, 1] = ax, ay
    src[2, 0], src[2, 1] = vx + (-uy - wy) * f, vy + (ux + wx) * f
    src[3, 0], src[3, 1] = bx, by
    c = 4
    for plane in range(4):
        if plane == 0:  # chord a's start line, at vertex a
            ox, oy, dx, dy = px[a], py[a], seg[a, 0], seg[a, 1]
        elif plane == 1:  # chord k's end line, at vertex j
            ox, oy, dx, dy = px[j], py[j], -seg[k, 0], -seg[k, 1]
        elif plane == 2:  # chord a's clip at its start
            ox, oy, dx, dy = px[a], py[a], clips[a, 0], clips[a, 1]
        else:  # chord k's clip at its end
            ox, oy, dx, dy = px[j], py[j], -clips[k, 2], -clips[k, 3]
        if dx == 0.0 and dy == 0.0:
            continue
        if (vx - ox) * dx + (vy - oy) * dy <= 0.0:  # V must stay Z's first corner
            c = 0
            break
        c = _clip_half_plane(src, c, dst, ox, oy, dx, dy, 0.0)
        src, dst = dst, src
    n = _put(out, n, ax, ay)
    if c < 3:  # nothing to cut: the path through V
        n = _put(out, n, vx, vy)
        return _put(out, n, bx, by)
    lx, ly = ax, ay
    for i in range(1, c):
        if src[i, 0] != lx or src[i, 1] != ly:
            n = _put(out, n, src[i, 0], src[i, 1])
            lx, ly = src[i, 0], src[i, 1]
    if bx != lx or by != ly:
        n = _put(out, n, bx, by)
    return n


@kernel
def _inner_sector(out, n, starts, nc, vx, vy, ux, uy, lu, wx, wy, lw, cut_u, cut_w, r, tol):
    """The sector the inner half of the pen's normal sweeps at a vertex inside
    a curve, turning from chord u (length lu) to chord w (length lw), as a
    contour of its own when the two chords' rectangles do not cover it
    (chords shorter than r sin(turn / 2): a thick pen on a tight turn or a
    near-cusp).  An arc point at angle a from u's normal is in u's rectangle
    when r sin(a) <= lu and in w's when r sin(turn - a) <= lw.

    Only the part beyond both rectangles is emitted: the sector less the
    half-planes where it is inside u's rectangle ((P - V) . u >= -lu, u's
    start line; when ``cut_u``, that is when u's piece is not clipped there)
    and w's ((P - V) . w <= lw).  The union is the same, but the piece no
    longer reaches V, where the chords' detours and the neighbouring
    sectors all meet: the sectors of consecutive vertices are disjoint
    (one lies beyond (P - V) . w >= lw, the next behind (P - V) . w <= 0),
    and the exact pass has far fewer overlapping chains to resolve."""
    cross = ux * wy - uy * wx
    if cross == 0.0:
        # Straight back: no side is inner (the outward pass drew the half
        # disk beyond V, as Skia strokes a curve through its turning point).
        return n, nc
    dot = ux * wx + uy * wy
    theta = math.atan2(abs(cross), dot)
    covered = True
    for i in range(9):
        a = theta * i / 8.0
        if r * math.sin(a) > lu and r * math.sin(theta - a) > lw:
            covered = False
    if covered:
        return n, nc
    side = 1.0 if cross > 0.0 else -1.0
    ax, ay = -side * r * uy, side * r * ux  # A - V and B - V: the inner offset corners
    bx, by = -side * r * wy, side * r * wx
    size = arc_steps(theta, r, tol) + 6
    poly = np.empty((3 * size, 2))
    m = _put(poly, 0, vx, vy)
    if ax * by - ay * bx > 0.0:  # wound as the pieces are: V, B, arc back to A
        m = _put(poly, m, vx + bx, vy + by)
        m = _arc(poly, m, vx, vy, bx, by, ax / r, ay / r, theta, r, tol)
        m = _put(poly, m, vx + ax, vy + ay)
    else:
        m = _put(poly, m, vx + ax, vy + ay)
        m = _arc(poly, m, vx, vy, ax, ay, bx / r, by / r, theta, r, tol)
        m = _put(poly, m, vx + bx, vy + by)
    src = poly[:size]
    if cut_u:
        m = _clip_half_plane(src, m, poly[size:2 * size], vx, vy, -ux, -uy, lu)
        src = poly[size:2 * size]
    if cut_w and m > 0:
        m = _clip_half_plane(src, m, poly[2 * size:], vx, vy, wx, wy, lw)
        src = poly[2 * size:]
    if m < 3:
        return n, nc
    nc = _begin(starts, nc, n)
    for i in range(m):
        n = _put(out, n, src[i, 0], src[i, 1])
    return n, nc


@kernel
def _end_sectors(out, n, starts, nc, k, m, closed, px, py, seg, q, dirs, kinds, clips, r, tol):
    """The inner sectors of the interior turns at a corner or an end, k: a
    chord and its curve's true tangent there whose clip was dropped (it
    would cut off more than _clip_share of the chord).  The pen's normal
    turns about V from the chord's to the curve's true normal, on both sides:
    the outer side's wedge is the outline's (_side), the inner side's sector
    is this piece (without it a thick pen on a tight curve leaves a crack
    beyond the curve's centre of curvature, between the last inner sector
    inside the curve and the end's true normal).  A tangent has no rectangle
    of its own: its length is 0 and nothing of the sector is cut for it."""
    has_in = closed or k > 0
    has_out = closed or k < m - 1
    a = k - 1 if k > 0 else m - 1
    for i in range(q - 1):
        if kinds[k, i] != _INTERIOR:
            continue
        ux, uy = dirs[k, i, 0], dirs[k, i, 1]
        wx, wy = dirs[k, i + 1, 0], dirs[k, i + 1, 1]
        if _straight(ux, uy, wx, wy):
            continue
        lu = 0.0
        lw = 0.0
        cut_u = False
        cut_w = False
        if i == 0 and has_in:  # from the incoming chord
            lu = seg[a, 2]
            cut_u = clips[a, 0] == 0.0 and clips[a, 1] == 0.0
        if i + 1 == q - 1 and has_out:  # into the outgoing chord
            lw = seg[k, 2]
            cut_w = clips[k, 2] == 0.0 and clips[k, 3] == 0.0
        n, nc = _inner_sector(out, n, starts, nc, px[k], py[k], ux, uy, lu, wx, wy, lw, cut_u,
                              cut_w, r, tol)
    return n, nc


# --- whole polylines -----------------------------------------------------------------------

@kernel
def _plan(px, py, pc, tg, m, closed, seg, r, join, limit, tol, q, dirs, kinds, clips, kite,
          back_dirs, back_kinds, work):
    """Directions and turns of every vertex, the pieces' clips, and the kite
    cuts (kite[k] = (side: 1 left, -1 right, 0 none, x, y))."""
    clips[:m] = 0.0
    for k in range(m):
        if pc[k] != 1 and (closed or 0 < k < m - 1):
            q[k] = 0  # inside a curve, as _directions finds (and no clips)
            continue
        q[k] = _directions(k, m, closed, pc, tg, seg, r, dirs, kinds)
        _piece_clips(k, q[k], dirs, kinds, m, clips)
    all_cut = closed
    reach = 0.0
    for k in range(m):
        kite[k, 0] = 0.0
        if not closed and (k == 0 or k == m - 1):
            continue
        if q[k] == 0:
            a = k - 1 if k > 0 else m - 1
            unclipped = (clips[a, 0] == 0.0 and clips[a, 1] == 0.0 and clips[a, 2] == 0.0
                         and clips[a, 3] == 0.0 and clips[k, 0] == 0.0 and clips[k, 1] == 0.0
                         and clips[k, 2] == 0.0 and clips[k, 3] == 0.0)
            side, x, y = _closed_form_kite(px[k], py[k], seg[a, 0], seg[a, 1], seg[a, 2],
                                           seg[k, 0], seg[k, 1], seg[k, 2], unclipped, r)
            if side == 2.0:  # not decided in closed form
                side, x, y = _interior_kite(k, m, px, py, seg, clips, r)
            if side != 0.0:
                kite[k, 0], kite[k, 1], kite[k, 2] = side, x, y
                if closed:
                    reach = max(reach, math.hypot(x - px[k], y - py[k]) + r)
                continue
            cross = seg[a, 0] * seg[k, 1] - seg[a, 1] * seg[k, 0]
            dot = seg[a, 0] * seg[k, 0] + seg[a, 1] * seg[k, 1]
            if cross != 0.0 and dot > -1.0 + 1e-9 and not _straight(seg[a, 0], seg[a, 1],
                                                                    seg[k, 0], seg[k, 1]):
                # The kite's part in both pieces is cut (_partial_cut): within
                # the kite, so |X - V| bounds its reach too.
                kite[k, 0] = 2.0 if cross > 0.0 else -2.0
                if closed:
                    reach = max(reach, r * math.sqrt(2.0 / (1.0 + dot)) + r)
            else:
                all_cut = False
            continue
        ok, x, y = _kite(k, m, px, py, seg, clips, dirs, kinds, k, q[k], False, r, join,
                         limit, tol, work)
        side = 1.0
        if not ok:
            _reverse(dirs, kinds, k, q[k], back_dirs, back_kinds)
            ok, x, y = _kite(k, m, px, py, seg, clips, back_dirs, back_kinds, 0, q[k], True, r,
                             join, limit, tol, work)
            side = -1.0
        if ok:
            kite[k, 0], kite[k, 1], kite[k, 2] = side, x, y
            reach = max(reach, math.hypot(x - px[k], y - py[k]) + r)
        else:
            all_cut = False
    if all_cut and m > 0:
        # The cycle exception of the module notes: keep one detour unless two
        # kites are too far apart to share a point.
        if (px[:m].max() - px[:m].min() <= 2.0 * reach
                and py[:m].max() - py[:m].min() <= 2.0 * reach):
            kite[0, 0] = 0.0


@kernel(inline=True)
def _emit(out, n, k, m, px, py, seg, q, dirs, kinds, kite, backward, r, join, limit, tol,
          back_dirs, back_kinds, tips):
    """One side of vertex k: the kite's point, or the pieces' boundary."""
    if kite[k, 0] == (-1.0 if backward else 1.0):
        return _put(out, n, kite[k, 1], kite[k, 2])
    if q[k] == 0:
        a = k - 1 if k > 0 else m - 1
        if backward:
            return _interior_side(out, n, px[k], py[k], -seg[k, 0], -seg[k, 1], -seg[a, 0],
                                  -seg[a, 1], True, r, tol)
        return _interior_side(out, n, px[k], py[k], seg[a, 0], seg[a, 1], seg[k, 0], seg[k, 1],
                              False, r, tol)
    if not backward:
        return _side(out, n, px[k], py[k], dirs, kinds, k, q[k], False, r, join, limit, tol,
                     tips)
    _reverse(dirs, kinds, k, q[k], back_dirs, back_kinds)
    return _side(out, n, px[k], py[k], back_dirs, back_kinds, 0, q[k], True, r, join, limit,
                 tol, tips)


@kernel
def _outline(px, py, seg, m, closed, q, dirs, kinds, kite, clips, r, join, cap, limit, tol, out,
             n, starts, nc, back_dirs, back_kinds, buf):
    """The outline of one polyline: open, one polygon (start cap, left side
    forward, end cap, right side back); closed, the two sides as loops."""
    nc = _begin(starts, nc, n)
    start = n
    if not closed:
        tx, ty = dirs[0, 0, 0], dirs[0, 0, 1]
        n = _put(out, n, px[0] + r * ty, py[0] - r * tx)
        n = _cap(out, n, px[0], py[0], -tx, -ty, r, cap, tol)
    for side in range(2):  # the left side forward, then the right side back
        backward = side == 1
        if backward:
            if closed:
                nc = _begin(starts, nc, n)
            else:
                e = m - 1
                tx, ty = dirs[e, q[e] - 1, 0], dirs[e, q[e] - 1, 1]
                n = _cap(out, n, px[e], py[e], tx, ty, r, cap, tol)
        for t in range(m):
            k = m - 1 - t if backward else t
            if kite[k, 0] == (-1.0 if backward else 1.0):  # the kite's point stands for the side
                if n < out.shape[0]:
                    out[n, 0] = kite[k, 1]
                    out[n, 1] = kite[k, 2]
                n += 1
                continue
            if q[k] != 0:  # a corner or an end: the pieces' boundary, through the arrays
                # Beside a butt or round cap a miter tip must not skip the
                # offset corner the cap's edge starts from: the straight edge
                # from the tip across the pen would cut off a triangle r wide
                # and r tan(turn / 2) deep (r x half a chord's turn: 2.5 px
                # at r = 315), leaving a crack inside the stroke.  The first
                # point of an open outline is that corner at the start.
                tips = 3
                if not closed and cap != CAP_SQUARE:
                    if k == (m - 1 if backward else 0):
                        tips = 2
                    elif k == m - 1:
                        tips = 1
                n = _emit(out, n, k, m, px, py, seg, q, dirs, kinds, kite, backward, r, join,
                          limit, tol, back_dirs, back_kinds, tips)
                continue
            # Inside a curve, from plain numbers (array helpers pay reference counts per
            # vertex): travelling from chord u to chord w.
            a = k - 1 if k > 0 else m - 1
            if backward:
                ux, uy, wx, wy = -seg[k, 0], -seg[k, 1], -seg[a, 0], -seg[a, 1]
            else:
                ux, uy, wx, wy = seg[a, 0], seg[a, 1], seg[k, 0], seg[k, 1]
            if kite[k, 0] == (-2.0 if backward else 2.0):
                n = _partial_cut(out, n, k, m, px, py, seg, clips, ux, uy, wx, wy, r, buf)
                continue
            one, x, y = _interior_point(px[k], py[k], ux, uy, wx, wy, backward, r, tol)
            if one:
                if n < out.shape[0]:
                    out[n, 0] = x
                    out[n, 1] = y
                n += 1
                continue
            n = _interior_side(out, n, px[k], py[k], ux, uy, wx, wy, backward, r, tol)
    if not closed and n <= out.shape[0] and n - start > 1:
        if out[n - 1, 0] == out[start, 0] and out[n - 1, 1] == out[start, 1]:
            n -= 1  # back at the first point
    return n, nc


@kernel
def stroke_polylines(verts, corner, tangent, begin, end, closed, r, join, cap, limit, tol,
                     out, starts):
    """Outline polygons of polylines verts[begin[i]:end[i]] (``closed`` per
    polyline; ``tangent`` as flatten.flatten_path gives it, or (0, 4)).
    Writes as much as fits into ``out`` and ``starts`` and returns (vertex
    count, contour count); when either is larger than its buffer, call again
    with buffers of that size."""
    longest = 1
    for i in range(begin.shape[0]):
        longest = max(longest, end[i] - begin[i])
    px = np.empty(longest)
    py = np.empty(longest)
    pc = np.empty(longest, dtype=np.uint8)
    tg = np.empty((longest, 4))
    seg = np.empty((longest, 3))
    q = np.empty(longest, dtype=np.int64)
    dirs = np.empty((longest, 4, 2))
    kinds = np.empty((longest, 3), dtype=np.int64)
    clips = np.empty((longest, 4))
    kite = np.empty((longest, 3))
    back_dirs = np.empty((1, 4, 2))
    back_kinds = np.empty((1, 3), dtype=np.int64)
    work = np.empty((64, 2))
    buf = np.empty((2, 12, 2))
    eps = tol * 1e-3
    n = 0
    nc = 0
    for i in range(begin.shape[0]):
        is_closed = closed[i] != 0
        m = _distinct(verts, corner, tangent, begin[i], end[i], is_closed, eps, px, py, pc, tg)
        if m == 0:
            continue
        if m == 1:
            if is_closed or end[i] - begin[i] > 1:  # a zero-length stroke
                n, nc = _dot(out, n, starts, nc, px[0], py[0], r, cap, tol)
            continue
        _segments(px, py, m, is_closed, seg)
        _plan(px, py, pc, tg, m, is_closed, seg, r, join, limit, tol, q, dirs, kinds, clips,
              kite, back_dirs, back_kinds, work)
        n, nc = _outline(px, py, seg, m, is_closed, q, dirs, kinds, kite, clips, r, join, cap,
                         limit, tol, out, n, starts, nc, back_dirs, back_kinds, buf)
        for k in range(m):
            if pc[k] == 2:  # a cubic's cusp (flatten.cusp_parameter): a dot, as Skia draws
                n, nc = _dot(out, n, starts, nc, px[k], py[k], r, CAP_ROUND, tol)
            if q[k] != 0:
                n, nc = _end_sectors(out, n, starts, nc, k, m, is_closed, px, py, seg, q[k],
                                     dirs, kinds, clips, r, tol)
            elif abs(kite[k, 0]) != 1.0:  # no kite, or a partial cut: the sector is a piece
                a = k - 1 if k > 0 else m - 1
                if not _straight(seg[a, 0], seg[a, 1], seg[k, 0], seg[k, 1]):
                    cut_u = clips[a, 0] == 0.0 and clips[a, 1] == 0.0
                    cut_w = clips[k, 2] == 0.0 and clips[k, 3] == 0.0
                    n, nc = _inner_sector(out, n, starts, nc, px[k], py[k], seg[a, 0],
                                          seg[a, 1], seg[a, 2], seg[k, 0], seg[k, 1],
                                          seg[k, 2], cut_u, cut_w, r, tol)
    _begin(starts, nc, n)
    return n, nc
