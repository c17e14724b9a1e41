"""Exact coverage where parts of a path overlap, at a cost in proportion to the overlap.

Why accumulation is not always exact
------------------------------------
Area accumulation (scan.py) gives each pixel the integral of the winding
number over it and applies the fill rule to that integral.  Inside one
pixel the winding takes a few integer values; the result is the area of the
filled region exactly when those values are two consecutive integers
(0 and 1, 1 and 2, -1 and 0 ...: min(|v|, 1) and the even-odd triangle wave
both return the filled area then).  It is wrong where a pixel holds, say,
0, 1 and 2 (two parts of the path overlap), or +1 and -1 (a figure eight's
lobes meet): the areas add or cancel instead of uniting.

Where it can be wrong: the groups
---------------------------------
Cut every contour into y-monotone chains (maximal runs of edges all going
down or all going up; a horizontal edge joins the chain before it).  In one
pixel row, each chain that reaches the row is one *entry*: its x-range in
the row (clamped to the canvas as scan.py clips) and its signed height.
Entries whose pixel columns overlap form a *group* (columns are shared
transitively).  No piece of any other entry reaches a group's columns, so:

1. just left of a group, the winding is the same at every height of the
   row: along that vertical line no edge is crossed (chains end inside a
   row only at a vertex shared with another chain of the same group, or
   through a horizontal edge, which belongs to its entry's x-range).  It is
   the accumulated cover there, sum(sign x height) of the entries to the
   left, an integer;
2. a group of one chain splits its pixels into two regions whose windings
   differ by one: accumulation is exact there;
3. a group of two chains of opposite directions that do not cross in the row
   gives windings W, W +- 1, W: exact too (the same two values);
4. so does a group of straight edges through the whole row (rows of a
   zigzag, of hatching) whose x at the row's top and bottom are both in
   the same order (no two cross) and whose windings, W plus the running
   sum of their directions, take only two consecutive values;
5. more generally, a group of at most ORDERED_MAX_CHAINS chains no two of
   which cross, whose windings all lie where the fill rule is linear in
   the winding (two consecutive values, or for nonzero all >= 1 or all
   <= -1): between the heights where chains start or end, the chains
   present keep one order from left to right (none cross), so the windings
   along one horizontal line at each such height are all the group has;
   this clears the strokes of small text (a glyph's stems, serifs and arch
   tops meeting within a pixel) and nested same-direction contours;
6. anything else (a crossing; three or more windings; a bigger group) may
   not be, and is *resolved*.

A crossing is found by comparing the two chains' x at every vertex of
either in the row (x1 - x2 takes both signs); coincident or touching chains
do not count.  Cases 1-4 cost a few comparisons per entry; only resolved
groups cost more, so the work grows with the path's crossings and
near-overlaps, not with its size (case 5 costs the square of its chains,
which are few).  Every group is resolved, whatever its size (a resolved
pixel costs its pieces times its starts and ends, plus its crossings).

Resolving a group: kernels/resolve.py.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .resolve import _resolve_group, _row_pieces, _work

#: Most chains of a group that case 5 of the module notes may clear: it
#: checks every pair for a crossing.
ORDERED_MAX_CHAINS = 8

# Columns of the chains table.
_CONTOUR, _LENGTH, _FIRST, _EDGES, _SIGN = 0, 1, 2, 3, 4
# Columns of the entries table (float64): row, xmin, xmax, signed height,
# chain, first edge, last edge (chain-local edge numbers).
_ROW, _XMIN, _XMAX, _HEIGHT, _CHAIN, _E0, _E1 = 0, 1, 2, 3, 4, 5, 6


@kernel(inline=True)
def _edge_ends(verts, chains, c, j):
    """Vertex indices (from, to) of edge j of chain c."""
    a = chains[c, _CONTOUR]
    m = chains[c, _LENGTH]
    e = (chains[c, _FIRST] + j) % m
    return a + e, a + (e + 1) % m


@kernel
def _direction(dy):
    return 1 if dy > 0.0 else (-1 if dy < 0.0 else 0)


@kernel
def monotone_chains(verts, starts):
    """(chains (k, 5) int64: contour start, contour length, first edge, edge
    count, direction +1 down / -1 up) of closed polylines.

    Each contour is rotated to start where its direction changes, so that no
    chain wraps around its end; horizontal edges join the chain before them.
    A contour with no height makes no chain."""
    total = 0
    for c in range(starts.shape[0] - 1):
        total += starts[c + 1] - starts[c]
    chains = np.empty((total + 1, 5), dtype=np.int64)
    k = 0
    for c in range(starts.shape[0] - 1):
        a = starts[c]
        m = starts[c + 1] - a
        if m < 2:
            continue
        # The first edge whose direction differs from the last nonzero one
        # before it (cyclically).  (Indices wrap by a test, not by % m: a
        # division per edge was most of this pass.)
        last = 0
        for j in range(m - 1, -1, -1):
            d = _direction(verts[a + (j + 1 if j + 1 < m else 0), 1] - verts[a + j, 1])
            if d != 0:
                last = d
                break
        if last == 0:
            continue
        first = -1
        prev = last
        for j in range(m):
            d = _direction(verts[a + (j + 1 if j + 1 < m else 0), 1] - verts[a + j, 1])
            if d != 0 and d != prev:
                first = j
                break
            if d != 0:
                prev = d
        if first < 0:
            continue  # cannot happen for a closed contour with height
        sign = 0
        count = 0
        start = first
        for t in range(m):
            j = first + t if first + t < m else first + t - m
            d = _direction(verts[a + (j + 1 if j + 1 < m else 0), 1] - verts[a + j, 1])
            if d != 0 and d != sign and count > 0:
                chains[k, 0], chains[k, 1], chains[k, 2] = a, m, start
                chains[k, 3], chains[k, 4] = count, sign
                k += 1
                start = j
                count = 0
            if d != 0:
                sign = d
            count += 1
        chains[k, 0], chains[k, 1], chains[k, 2] = a, m, start
        chains[k, 3], chains[k, 4] = count, sign
        k += 1
    return chains[:k]


@kernel(inline=True)
def _x_at(x0, y0, x1, y1, y):
    return x0 + (x1 - x0) * ((y - y0) / (y1 - y0))


@kernel(inline=True)
def _put_entry(entries, n, row, xlo, xhi, h, c, j):
    """Extend entry n - 1 when it is this chain's entry of this row, else start one."""
    if n > 0 and entries[n - 1, _ROW] == row and entries[n - 1, _CHAIN] == c:
        entries[n - 1, _XMIN] = min(entries[n - 1, _XMIN], xlo)
        entries[n - 1, _XMAX] = max(entries[n - 1, _XMAX], xhi)
        entries[n - 1, _HEIGHT] += h
        entries[n - 1, _E1] = j
        return n
    entries[n, _ROW] = row
    entries[n, _XMIN] = xlo
    entries[n, _XMAX] = xhi
    entries[n, _HEIGHT] = h
    entries[n, _CHAIN] = c
    entries[n, _E0] = j
    entries[n, _E1] = j
    return n + 1


@kernel
def _entries_bound(verts, chains, row_lo, row_hi):
    """At most how many entries chain_entries makes: a chain is monotone in
    y, so it meets at most the rows its two ends span, plus one entry for a
    horizontal run on a row boundary's far side."""
    size = 1
    for c in range(chains.shape[0]):
        p, _ = _edge_ends(verts, chains, c, 0)
        _, q = _edge_ends(verts, chains, c, chains[c, _EDGES] - 1)
        lo = max(min(verts[p, 1], verts[q, 1]), row_lo)
        hi = min(max(verts[p, 1], verts[q, 1]), row_hi)
        size += int(max(hi - lo, 0.0)) + 3
    return size


@kernel
def chain_entries(verts, chains, row_lo, row_hi):
    """Entries (see the column constants) of every chain in every row of
    [row_lo, row_hi) it reaches, in chain order.  x is not clamped here."""
    entries = np.empty((_entries_bound(verts, chains, row_lo, row_hi), 7))
    n = 0
    for c in range(chains.shape[0]):
        sign = float(chains[c, _SIGN])
        a = chains[c, _CONTOUR]
        end = a + chains[c, _LENGTH]
        q = a + chains[c, _FIRST]
        for j in range(chains[c, _EDGES]):  # edge j runs from vertex p to q
            p = q
            q = p + 1 if p + 1 < end else a
            x0, y0, x1, y1 = verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1]
            if y0 == y1:  # horizontal: its row, unless on a row boundary (then in neither)
                if row_lo <= y0 < row_hi and y0 != math.floor(y0):
                    n = _put_entry(entries, n, math.floor(y0), min(x0, x1), max(x0, x1), 0.0,
                                   c, j)
                continue
            lo = max(min(y0, y1), row_lo)
            hi = min(max(y0, y1), row_hi)
            if hi <= lo:
                continue
            r_first = math.floor(lo)
            r_last = math.ceil(hi) - 1.0
            if r_first == r_last and lo == min(y0, y1) and hi == max(y0, y1):
                # Wholly inside one row (most edges of a finely flattened
                # curve): its ends are its extent there.
                n = _put_entry(entries, n, r_first, min(x0, x1), max(x0, x1), sign * (hi - lo),
                               c, j)
                continue
            rows = int(r_last - r_first) + 1
            for t in range(rows):  # in the chain's direction, so entries stay in order
                row = r_first + t if y1 > y0 else r_last - t
                ya = max(lo, row)
                yb = min(hi, row + 1.0)
                xa = _x_at(x0, y0, x1, y1, ya)
                xb = _x_at(x0, y0, x1, y1, yb)
                n = _put_entry(entries, n, row, min(xa, xb), max(xa, xb), sign * (yb - ya),
                               c, j)
    return entries[:n]


#: Longest row that _rows_order sorts by insertion (a glyph's rows hold a
#: few entries); longer ones are merge sorted.
_INSERTION_MAX = 32


@kernel
def _rows_order(entries, width):
    """Order of the entries that can touch a pixel, by row then by xmin
    (ties in entry order): (order, row_start, first_row).

    A stable counting sort by row, then each row sorted by xmin: by
    insertion when it is short (a glyph's rows hold three or four entries),
    else by a stable merge sort.  (A second counting sort by pixel column
    first cost more than this on a page of text, measured; np.argsort of
    every row, more than making the entries.)  Entries whose clamped xmin is
    not left of the canvas's right edge cannot touch a pixel and are left
    out."""
    n = entries.shape[0]
    buf = np.empty(3 * n, dtype=np.int64)  # one allocation, carved in three
    keep, rk, order = buf[:n], buf[n:2 * n], buf[2 * n:]
    m = 0
    r0 = 1 << 62
    r1 = -1
    for i in range(n):
        if min(max(entries[i, _XMIN], 0.0), width) < width:
            keep[m] = i
            r = int(entries[i, _ROW])
            rk[m] = r
            m += 1
            r0 = min(r0, r)
            r1 = max(r1, r)
    if m == 0:
        return keep[:0], np.zeros(1, dtype=np.int64), 0
    counts = np.zeros(2 * (r1 - r0 + 2), dtype=np.int64)
    row_start = counts[:r1 - r0 + 2]
    fill = counts[r1 - r0 + 2:]
    for t in range(m):
        row_start[rk[t] - r0 + 1] += 1
    for r in range(r1 - r0 + 1):
        row_start[r + 1] += row_start[r]
    fill[:] = row_start
    for t in range(m):
        r = rk[t] - r0
        order[fill[r]] = keep[t]
        fill[r] += 1
    for r in range(r1 - r0 + 1):
        s, e = row_start[r], row_start[r + 1]
        if e - s <= _INSERTION_MAX:
            for i in range(s + 1, e):
                u = order[i]
                key = entries[u, _XMIN]
                k = i - 1
                while k >= s and entries[order[k], _XMIN] > key:
                    order[k + 1] = order[k]
                    k -= 1
                order[k + 1] = u
        else:
            part = order[s:e].copy()
            by_x = np.argsort(entries[part, _XMIN], kind="mergesort")
            for i in range(e - s):
                order[s + i] = part[by_x[i]]
    return order[:m], row_start, r0


@kernel
def _breakpoints(verts, chains, entries, e, row, out):
    """(y, x) of chain entry e's vertices inside the row and its crossings of
    the row's top and bottom, in the chain's order; returns the count."""
    c = int(entries[e, _CHAIN])
    n = 0
    j0 = int(entries[e, _E0])
    q, _ = _edge_ends(verts, chains, c, j0)
    a = chains[c, _CONTOUR]
    end = a + chains[c, _LENGTH]
    for j in range(j0, int(entries[e, _E1]) + 1):  # edge j from vertex p to q
        p = q
        q = p + 1 if p + 1 < end else a
        x0, y0, x1, y1 = verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1]
        if y0 == y1 or (row <= min(y0, y1) and max(y0, y1) <= row + 1.0):
            ya, yb = y0, y1  # wholly in the row: no clamping
            xa, xb = x0, x1
        else:
            ya = min(max(y0, row), row + 1.0)
            yb = min(max(y1, row), row + 1.0)
            xa = _x_at(x0, y0, x1, y1, ya)
            xb = _x_at(x0, y0, x1, y1, yb)
        if n == 0 or out[n - 1, 0] != ya or out[n - 1, 1] != xa:
            out[n, 0] = ya
            out[n, 1] = xa
            n += 1
        out[n, 0] = yb
        out[n, 1] = xb
        n += 1
    return n


@kernel(inline=True)
def _x_of(points, n, y, upward, k):
    """x of a monotone polyline points[:n] at y (scanning from index k), the
    last one at y where it runs horizontally; (x, found, k)."""
    while k + 1 < n:
        ya, yb = points[k, 0], points[k + 1, 0]
        inside = ya <= y <= yb if not upward else yb <= y <= ya
        if inside:
            if ya == yb:
                return points[k + 1, 1], True, k
            return _x_at(points[k, 1], ya, points[k + 1, 1], yb, y), True, k
        k += 1
    return 0.0, False, k


@kernel(inline=True)
def _sides(a, na, up_a, b, nb, up_b):
    """(pos, neg): whether x_a - x_b is > 0, < 0 at some vertex of a within
    b's y extent, a's vertices visited in b's direction of travel (one half
    of _cross; b - a is the exact negation of a - b, so the other half is
    this with a and b swapped).  Inlined: it runs per vertex."""
    pos = False
    neg = False
    k = 0
    for t in range(na):
        i = t if up_a == up_b else na - 1 - t
        x, ok, found = _x_of(b, nb, a[i, 0], up_b, k)
        if ok:
            k = found
            d = a[i, 1] - x
            pos = pos or d > 0.0
            neg = neg or d < 0.0
    return pos, neg


@kernel
def _cross(a, na, b, nb):
    """Whether two y-monotone polylines (y, x) cross: x_a - x_b takes both
    signs at the vertices of either (touching does not count).

    Each side's vertices are visited in the other's direction of travel, so
    the search for the other's x resumes where it stopped: linear in
    na + nb (a search that does not find y leaves the place unchanged)."""
    up_a = a[na - 1, 0] < a[0, 0]
    up_b = b[nb - 1, 0] < b[0, 0]
    pos_a, neg_a = _sides(a, na, up_a, b, nb, up_b)
    pos_b, neg_b = _sides(b, nb, up_b, a, na, up_a)  # signs of x_b - x_a
    return (pos_a or neg_b) and (neg_a or pos_b)


@kernel
def _safe_pair(verts, chains, entries, e, f, row, work_a, work_b):
    """Case 3 of the module notes: two chains of opposite directions that do
    not cross in the row."""
    if chains[int(entries[e, _CHAIN]), _SIGN] == chains[int(entries[f, _CHAIN]), _SIGN]:
        return False
    if entries[e, _XMAX] <= entries[f, _XMIN] or entries[f, _XMAX] <= entries[e, _XMIN]:
        return True  # x ranges meet at most in a point (a y-extremum's two sides)
    na = _breakpoints(verts, chains, entries, e, row, work_a)
    nb = _breakpoints(verts, chains, entries, f, row, work_b)
    return not _cross(work_a, na, work_b, nb)


@kernel
def _safe_strips(verts, chains, entries, order, first, last, row, wind):
    """Case 4 of the module notes: every entry of the group is one edge
    through the whole row, their x at the row's top and at its bottom are
    both in the entries' order (so no two cross), and the windings between
    them take two consecutive values.  Linear in the group's entries."""
    top = -math.inf
    bottom = -math.inf
    w = wind
    low = wind
    high = wind
    for i in range(first, last):
        e = order[i]
        if entries[e, _E0] != entries[e, _E1] or abs(entries[e, _HEIGHT]) != 1.0:
            return False
        p, q = _edge_ends(verts, chains, int(entries[e, _CHAIN]), int(entries[e, _E0]))
        x0, y0, x1, y1 = verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1]
        xt = _x_at(x0, y0, x1, y1, row)
        xb = _x_at(x0, y0, x1, y1, row + 1.0)
        if xt < top or xb < bottom:
            return False
        top = xt
        bottom = xb
        w += entries[e, _HEIGHT]
        low = min(low, w)
        high = max(high, w)
        if high - low > 1.0:
            return False
    return True


@kernel(inline=True)
def _column(x, width):
    return math.floor(min(max(x, 0.0), width))


@kernel
def _group_pieces(verts, chains, entries, order, first, last, row, width, pieces):
    """The pieces of entries order[first:last] in the row; (pieces, count),
    the buffer grown when needed."""
    while True:
        k = 0
        for i in range(first, last):
            e = order[i]
            c = int(entries[e, _CHAIN])
            for j in range(int(entries[e, _E0]), int(entries[e, _E1]) + 1):
                p, q = _edge_ends(verts, chains, c, j)
                k = _row_pieces(verts[p, 0], verts[p, 1], verts[q, 0], verts[q, 1], row,
                                width, pieces, k)
        if k <= pieces.shape[0]:
            return pieces, k
        pieces = np.empty((2 * k, 5))


@kernel
def resolve_overlaps(verts, starts, cells, width, height, evenodd):
    """``cells`` (scan.polylines_to_cells of these closed polylines) with the
    corrections of every group where accumulation may be wrong appended
    (module notes): their sum is the exact area of the filled region in
    every pixel.  Returns ``cells`` itself when no group needs it."""
    fixes = overlap_fixes(verts, starts, width, 0.0, height, evenodd)
    if fixes.shape[0] == 0:
        return cells
    return np.concatenate((cells, fixes))


@kernel(inline=True)
def _linear_between(lo, hi, evenodd):
    """Whether the fill rule is linear in the winding over [lo, hi], so that
    accumulating the winding's integral gives the filled area exactly."""
    if hi - lo <= 1.0:
        return True
    return not evenodd and (lo >= 1.0 or hi <= -1.0)


@kernel(inline=True)
def _ends_linear(chains, entries, order, first, k, wind, evenodd, ws):
    """False when, in some strip between the heights ws[0, :2 k + 2], the
    winding left of the group (wind) and right of the chains present (wind
    plus their directions) already span values where the fill rule is not
    linear: whatever their order, _safe_ordered's windings include both."""
    lo = wind
    hi = wind
    for s in range(2 * k + 1):
        if ws[0, s + 1] - ws[0, s] <= 1e-12:
            continue
        y = 0.5 * (ws[0, s] + ws[0, s + 1])
        w = wind
        for a in range(k):
            if ws[3, a] < y < ws[4, a]:
                w += chains[int(entries[order[first + a], _CHAIN]), _SIGN]
        lo = min(lo, w)
        hi = max(hi, w)
        if not _linear_between(lo, hi, evenodd):
            return False
    return True


@kernel
def _safe_ordered(verts, chains, entries, order, first, last, row, wind, evenodd, bp, nb, ws):
    """Case 5 of the module notes.  ``bp`` (ORDERED_MAX_CHAINS, m, 2), ``nb``
    and ``ws`` (5, 2 ORDERED_MAX_CHAINS + 2) are work buffers, m as for
    _breakpoints.

    When the entries' x ranges, in order, meet at most in points, no two
    cross and their order is the same at every height: only their ends in
    y are needed (from their first and last edges), not their vertices."""
    k = last - first
    if k > ORDERED_MAX_CHAINS:
        return False
    apart = True
    for a in range(k - 1):
        apart = apart and entries[order[first + a], _XMAX] <= entries[order[first + a + 1], _XMIN]
    for a in range(k):  # y extents from the first and last edges (_breakpoints' ends)
        e = order[first + a]
        c = int(entries[e, _CHAIN])
        p, _ = _edge_ends(verts, chains, c, int(entries[e, _E0]))
        _, q = _edge_ends(verts, chains, c, int(entries[e, _E1]))
        ya = min(max(verts[p, 1], row), row + 1.0)
        yb = min(max(verts[q, 1], row), row + 1.0)
        ws[3, a] = min(ya, yb)
        ws[4, a] = max(ya, yb)
    # Heights where the set of chains present changes, the row's ends included.
    ws[0, 0] = row
    ws[0, 1] = row + 1.0
    for a in range(k):
        ws[0, 2 + 2 * a] = ws[3, a]
        ws[0, 3 + 2 * a] = ws[4, a]
    for i in range(1, 2 * k + 2):  # insertion sort: a few values
        v = ws[0, i]
        j = i - 1
        while j >= 0 and ws[0, j] > v:
            ws[0, j + 1] = ws[0, j]
            j -= 1
        ws[0, j + 1] = v
    if not _ends_linear(chains, entries, order, first, k, wind, evenodd, ws):
        return False
    if not apart:
        for a in range(k):
            nb[a] = _breakpoints(verts, chains, entries, order[first + a], row, bp[a])
        for a in range(k):
            for b in range(a + 1, k):
                if _cross(bp[a], nb[a], bp[b], nb[b]):
                    return False
    lo = wind
    hi = wind
    for s in range(2 * k + 1):
        if ws[0, s + 1] - ws[0, s] <= 1e-12:
            continue
        y = 0.5 * (ws[0, s] + ws[0, s + 1])
        m = 0
        for a in range(k):
            if ws[3, a] < y < ws[4, a]:
                if apart:
                    ws[1, m] = a
                else:
                    ws[1, m], _, _ = _x_of(bp[a], nb[a], y, bp[a, nb[a] - 1, 0] < bp[a, 0, 0], 0)
                ws[2, m] = chains[int(entries[order[first + a], _CHAIN]), _SIGN]
                m += 1
        for i in range(1, m):  # by x, carrying the steps
            v = ws[1, i]
            d = ws[2, i]
            j = i - 1
            while j >= 0 and ws[1, j] > v:
                ws[1, j + 1] = ws[1, j]
                ws[2, j + 1] = ws[2, j]
                j -= 1
            ws[1, j + 1] = v
            ws[2, j + 1] = d
        w = wind
        for t in range(m):
            w += ws[2, t]
            lo = min(lo, w)
            hi = max(hi, w)
        if not _linear_between(lo, hi, evenodd):
            return False
    return True


@kernel
def _unsafe_groups(verts, chains, entries, order, row_start, r0, width, evenodd):
    """The groups of every row that cases 1-4 of the module notes do not
    clear, as rows (row, first, last, winding on the left, winding on the
    right) of positions in ``order``; a group of two chains is tried by
    case 3 before case 5 (cheaper), any other by case 5 first (it clears
    text's groups; case 4, hatching's).

    This is the loop over every entry of the path, so it holds no array that
    it reassigns: numba counts references of such loop-carried arrays at
    every iteration, which cost more than the loop's own work (measured: a
    200-vertex blob's pass took 60 us with the resolution inside the loop,
    never run, against 23 us without it)."""
    longest = 1
    for i in range(entries.shape[0]):
        longest = max(longest, int(entries[i, _E1] - entries[i, _E0]) + 1)
    bp = np.empty((ORDERED_MAX_CHAINS + 2, 2 * longest + 2, 2))  # one allocation for three
    work_a = bp[ORDERED_MAX_CHAINS]
    work_b = bp[ORDERED_MAX_CHAINS + 1]
    nb = np.empty(ORDERED_MAX_CHAINS, dtype=np.int64)
    ws = np.empty((5, 2 * ORDERED_MAX_CHAINS + 2))
    groups = np.empty((order.shape[0], 5))  # only the rows written are touched
    g = 0
    for r in range(row_start.shape[0] - 1):
        row = float(r0 + r)
        wind = 0.0
        i = row_start[r]
        end = row_start[r + 1]
        while i < end:
            first = i
            col1 = _column(entries[order[i], _XMAX], width)
            height_sum = entries[order[i], _HEIGHT]
            i += 1
            while i < end and _column(entries[order[i], _XMIN], width) <= col1:
                col1 = max(col1, _column(entries[order[i], _XMAX], width))
                height_sum += entries[order[i], _HEIGHT]
                i += 1
            count_in = i - first
            safe = count_in == 1
            crossed = False
            if count_in == 2:
                # _safe_pair's first verdicts, here: most pairs (a stem's two
                # sides) are settled by them, and a call with arrays costs
                # atomic reference counting of each.
                e, f = order[first], order[first + 1]
                opposite = (chains[int(entries[e, _CHAIN]), _SIGN]
                            != chains[int(entries[f, _CHAIN]), _SIGN])
                safe = opposite and (entries[e, _XMAX] <= entries[f, _XMIN]
                                     or entries[f, _XMAX] <= entries[e, _XMIN])
                if opposite and not safe:
                    safe = _safe_pair(verts, chains, entries, e, f, row, work_a, work_b)
                    crossed = not safe  # then case 5 would find the same crossing
            # Case 5 before case 4 (either clears a group): it is the one
            # that clears the groups of text.
            if not safe and not crossed:
                safe = _safe_ordered(verts, chains, entries, order, first, i, row,
                                     float(round(wind)), evenodd, bp, nb, ws)
            if not safe and count_in > 2:
                safe = _safe_strips(verts, chains, entries, order, first, i, row, round(wind))
            if not safe:
                groups[g, 0] = row
                groups[g, 1] = first
                groups[g, 2] = i
                groups[g, 3] = round(wind)
                groups[g, 4] = round(wind + height_sum)
                g += 1
            wind += height_sum
    return groups[:g]


@kernel
def overlap_fixes(verts, starts, width, row_lo, row_hi, evenodd):
    """The correction cells of resolve_overlaps in the rows [row_lo, row_hi)
    only (integers)."""
    return chain_fixes(verts, monotone_chains(verts, starts), width, row_lo, row_hi, evenodd)


@kernel
def chain_fixes(verts, chains, width, row_lo, row_hi, evenodd):
    """overlap_fixes given the monotone chains (kernels/bands.py passes those
    that reach a band, in contour order)."""
    if chains.shape[0] < 2:
        return np.empty((0, 4))
    entries = chain_entries(verts, chains, row_lo, row_hi)
    order, row_start, r0 = _rows_order(entries, width)
    groups = _unsafe_groups(verts, chains, entries, order, row_start, r0, width, evenodd)
    fixes = np.empty((0, 4))
    if groups.shape[0] == 0:
        return fixes
    pieces = np.empty((64, 5))
    cut = np.empty((256, 5))
    colp = np.empty((256, 5))
    col = np.empty(256, dtype=np.int64)
    count = np.empty(64, dtype=np.int64)
    fw = np.empty((9, 512))
    iw = np.empty((5, 256), dtype=np.int64)
    pc = np.empty((256, 5))
    heap = np.empty((4 * 256 + 4, 3))
    n = 0
    for t in range(groups.shape[0]):
        row = groups[t, 0]
        first = int(groups[t, 1])
        last = int(groups[t, 2])
        col0 = int(_column(entries[order[first], _XMIN], width))
        col1 = int(_column(entries[order[first], _XMAX], width))
        for i in range(first + 1, last):
            col1 = max(col1, int(_column(entries[order[i], _XMAX], width)))
        pieces, k = _group_pieces(verts, chains, entries, order, first, last, row, width,
                                  pieces)
        cut, col, colp, count, fw, iw, pc, heap = _work(pieces, k, col0, col1, cut, col, colp,
                                                        count, fw, iw, pc, heap)
        fixes, n = _resolve_group(pieces, k, int(groups[t, 3]), row, col0, col1, width, evenodd,
                                  fixes, n, cut, col, colp, count, fw, iw, pc, heap)
    return fixes[:n]
