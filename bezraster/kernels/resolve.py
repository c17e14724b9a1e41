"""The resolution of a group of exact.py (its module notes): the exact area
of the filled region in each of the group's pixels, as correction cells.

Resolving a group
-----------------
The group's pieces (its chains' edges clipped to the row, as scan.py clips
them) are cut at every integer x into pieces within one pixel column.  The
winding entering column c from the left is the group's W plus the steps the
pieces of columns left of c make (a short profile in y, reduced: below), so
each pixel is resolved from its own pieces alone.

In a pixel, a sweep from the row's top to its bottom keeps the pieces that
reach the current height in x order.  Between two events (a piece starting
or ending, a step of the entering winding, two neighbouring pieces
crossing) the order is fixed, so the filled length of the horizontal line,
sum(verdict left - verdict right) x over the pieces plus the verdict at the
pixel's right side, is linear in y (x is linear along a piece) and is
integrated exactly.  A crossing swaps two neighbours: only the winding
between them changes, so its cost is constant (Bentley-Ottmann: crossings
of neighbours only, from a heap); a start or end rebuilds the order, which
is almost sorted already.  A pixel of k pieces with X crossings costs
about k times its starts and ends plus X log k, not the k^2 pair tests and
k (k + X) re-sorts of cutting it into sub-strips.  No group is too big: the
buffers hold the group's pieces once (a few per piece), and big batches of
starts are sorted by np.argsort.

The entering winding, reduced (the work bound on tangles)
--------------------------------------------------------
A piece that runs along a pixel's left side (x = c all along: an edge
left of the canvas moved onto x = 0, or a vertical edge on a pixel line)
has no area inside the pixel: it only steps the winding entering it, so it
joins the profile before the pixel is swept, not the sweep.  And the
profile need not hold the winding itself, only what decides the verdicts:
if R pieces remain (of this column and those right of it) that have not
joined the profile, every winding in those pixels is w + d with w the
profile's value and |d| <= R.  Under nonzero, a w >= R + 1 gives w + d >= 1
wherever d is, and so does R + 1 itself (likewise <= -R - 1): the profile's
values are clamped to [-(R + 1), R + 1].  Under even-odd only the parity of
w + d matters, so the values are taken mod 2.  The clamp commutes with the
steps that follow (clamping w + d1 to the smaller bound R' + 1, R' = R -
the pieces of d1, gives the same as clamping the clamped value plus d1), so
the reduced profile keeps every verdict of every pixel right of it, while
steps where the winding stays beyond the bound vanish.  The accumulated
value each pixel is compared with is the true one, carried as a number
(W plus the signed heights of the pieces left of the pixel).  Thousands of
pieces beyond the canvas's left edge (the dashes of a pen wider than the
canvas) thus cost a sort of their heights and a few profile steps, not a
sweep of thousands of pieces per pixel.  What the sweep still pays for is
the pieces inside a pixel and their crossings: a scribble of thousands of
segments within a few pixels has no bound but its crossings.

Cost: reference counts, not arithmetic
--------------------------------------
A perf profile of the resolution of bench c (13,366 groups, 57,808 pixels
of 1-4 pieces mostly) put a quarter of its time in NRT_incref/decref: a row
view of a work buffer (fw[2]) and every array passed to a helper that stays
a call pay an atomic increment and decrement, per pixel and per event.  So
the per-pixel and per-column helpers and the heap's are inlined, and the
work buffers are indexed by row (fw[6, j]), never sliced into views.  The
arithmetic is the same, in the same order: the pixels are identical.

Pixels filled throughout
------------------------
Deep inside a thick pen most resolved pixels (96% of those of a width-30
stroke sweep scene, measured) need no correction: the pen's pieces overlap
on every side and the winding is >= 1 everywhere in them.  Such a pixel
is told by a bound, before any sweep (_one_signed, nonzero only): at
height y the windings of the pixel are wl(y) (the entering winding) plus
the signs of some of the pieces present at y (those left of the point: a
piece is straight, so a horizontal line meets it once), hence at least
wl(y) minus the count of downward-stepping pieces (sign -1) present at y.
If that is >= 1 on every stretch of positive height, every point but a
set of no area has a winding >= 1: the filled area is 1, and the
accumulated value, the integral of the winding, is >= 1, so accumulation
is right and no sweep is needed (likewise <= -1 with the upward pieces).
The profile's reduced values keep this: a value clamped to R + 1 (R >= the
pixel's own pieces) passes the bound as the true one does, and one
clamped to -(R + 1) fails it as the true one does.  The bound costs a
pass over the profile (any stretch below 1 says no at once) and, when
that does not settle it, a sort of those pieces' ends; it is tried only
where the accumulated value is near 1 or more.  It cleared 76% of the
sweeps of s-round-round-30 (s-<join>-<cap>-<width>, the bench's stroke
sweep), 36% of s-miter-butt-6's, 11% at width 1.5.

Each pixel whose accumulated value (the group's W, the entering profile and
its pieces' cells, recomputed here from the same pieces) does not already
give its exact area gets one cell of no cover whose area is the difference:
the running value right of the pixel is untouched, so pixels right of the
group see exactly what accumulation gave them.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .scan import _row_piece, _x_at, apply_fill_rule, downward

#: A pixel whose accumulated coverage is within this of its exact area gets
#: no correction: the two differ by the rounding of their sums only.
ROUNDING = 1e-12

#: A pixel is tried for a winding bounded away from 0 (_one_signed) when its
#: accumulated value is at least 1 less this (it is >= 1 when it is filled
#: throughout, up to rounding); the gate only saves the try elsewhere.
FILLED_GATE = 1e-3

#: A start of more pieces than this at one height sorts them by np.argsort
#: rather than by insertion (a group of thousands of pieces through a row).
INSERTION_MAX = 32


@kernel
def _row_pieces(x0, y0, x1, y1, row, width, pieces, n):
    """The part of an edge in pixel row ``row``, clipped as scan.add_edge clips
    (cut at x = 0 and x = width; left of 0 moved onto it, right of width
    dropped), as pieces (xa, ya, xb, yb, sign) with row-local ya < yb."""
    if y0 == y1:
        return n
    x0, y0, x1, y1, sign = downward(x0, y0, x1, y1)
    lo = max(y0, row)
    hi = min(y1, row + 1.0)
    if hi <= lo:
        return n
    ca = hi
    cb = hi
    if x0 * x1 < 0.0:
        ca = min(max(y0 + (y1 - y0) * ((0.0 - x0) / (x1 - x0)), lo), hi)
    if (x0 - width) * (x1 - width) < 0.0:
        cb = min(max(y0 + (y1 - y0) * ((width - x0) / (x1 - x0)), lo), hi)
    if cb < ca:
        ca, cb = cb, ca
    ya = lo
    for yb in (ca, cb, hi):
        if yb <= ya:
            continue
        xa = _x_at(x0, y0, x1, y1, ya)
        xb = _x_at(x0, y0, x1, y1, yb)
        xm = 0.5 * (xa + xb)
        if xm < width:
            if xm <= 0.0:
                xa = xb = 0.0
            if n < pieces.shape[0]:
                pieces[n, 0] = min(max(xa, 0.0), width)
                pieces[n, 1] = ya - row
                pieces[n, 2] = min(max(xb, 0.0), width)
                pieces[n, 3] = yb - row
                pieces[n, 4] = sign
            n += 1
        ya = yb
    return n


@kernel(inline=True)
def _verdict(w, evenodd):
    """The fill rule on a winding number (a whole number: sums of +-1)."""
    if evenodd:
        return (int(w) & 1) == 1
    return w != 0.0


@kernel(inline=True)
def _sort_rows(kb, kr, vb, vr, m):
    """Sort kb[kr, :m] ascending, carrying vb[vr, :m]; insertion sort, as the
    orders change little from one sub-strip to the next."""
    for i in range(1, m):
        k = kb[kr, i]
        v = vb[vr, i]
        j = i - 1
        while j >= 0 and kb[kr, j] > k:
            kb[kr, j + 1] = kb[kr, j]
            vb[vr, j + 1] = vb[vr, j]
            j -= 1
        kb[kr, j + 1] = k
        vb[vr, j + 1] = v


@kernel(inline=True)
def _put_cut(cut, col, m, xa, ya, xb, yb, sign):
    if yb > ya:
        cut[m, 0], cut[m, 1], cut[m, 2], cut[m, 3], cut[m, 4] = xa, ya, xb, yb, sign
        col[m] = int(math.floor(0.5 * (xa + xb)))
        m += 1
    return m


@kernel(inline=True)
def _by_column(pieces, k, col0, col1, cut, col, out, count):
    """The pieces cut at every integer x into pieces within one pixel column,
    into out[:m], column c's being out[count[c - col0]:count[c - col0 + 1]]
    (a piece's column is that of its middle, as scan._row_piece assigns it);
    ``cut`` and ``col`` are scratch.  The buffers must hold sum(|dx| + 2)
    rows and col1 - col0 + 2 columns.  Returns m."""
    m = 0
    for p in range(k):
        xa, ya, xb, yb, sign = pieces[p, 0], pieces[p, 1], pieces[p, 2], pieces[p, 3], pieces[p, 4]
        x0, y0 = xa, ya
        if xb > xa:
            x = math.floor(xa) + 1.0
            while x < xb:
                y = min(max(ya + (yb - ya) * ((x - xa) / (xb - xa)), y0), yb)
                m = _put_cut(cut, col, m, x0, y0, x, y, sign)
                x0, y0 = x, y
                x += 1.0
        elif xb < xa:
            x = math.ceil(xa) - 1.0
            while x > xb:
                y = min(max(ya + (yb - ya) * ((x - xa) / (xb - xa)), y0), yb)
                m = _put_cut(cut, col, m, x0, y0, x, y, sign)
                x0, y0 = x, y
                x -= 1.0
        m = _put_cut(cut, col, m, x0, y0, xb, yb, sign)
    columns = col1 - col0 + 1
    count[:columns + 1] = 0
    for i in range(m):
        count[min(max(col[i], col0), col1) - col0 + 1] += 1
    for c in range(columns):
        count[c + 1] += count[c]
    for i in range(m):  # a counting sort by column, using col as the fill pointers
        col[i] = min(max(col[i], col0), col1) - col0
    for i in range(m):
        c = col[i]
        out[count[c]] = cut[i]
        count[c] += 1
    for c in range(columns, 0, -1):  # count[c] now ends column c: shift back to starts
        count[c] = count[c - 1]
    count[0] = 0
    return m


@kernel(inline=True)
def _reduce(w, bound, evenodd):
    """A winding number w for which every w + d with |d| < bound has the
    same verdict (module notes: the entering winding, reduced)."""
    if evenodd:
        return float(int(w) & 1)
    return min(max(w, -bound), bound)


@kernel(inline=True)
def _profile_add(fw, pb, base, pieces, a, b, bound, evenodd):
    """The winding entering the next column: the current profile (base
    before its first step, fw[2] the heights, fw[3] the winding from each
    on) plus the steps of the pieces pieces[a:b] (their sign over their
    height), merged in place, every value reduced (_reduce) by ``bound``;
    fw[4] and fw[5] are scratch.  Returns (count, base)."""
    m = 0
    for p in range(a, b):
        fw[4, m], fw[5, m] = pieces[p, 1], pieces[p, 4]
        fw[4, m + 1], fw[5, m + 1] = pieces[p, 3], -pieces[p, 4]
        m += 2
    if m > INSERTION_MAX:
        by = np.argsort(fw[4, :m], kind="mergesort")
        sy = fw[4, :m][by]
        sv = fw[5, :m][by]
        fw[4, :m] = sy
        fw[5, :m] = sv
    else:
        _sort_rows(fw, 4, fw, 5, m)
    # Merge the old steps (deltas from prof_v) and the new ones, from the end
    # of the buffers (they hold 2 (b - a) + pb more) so nothing is overwritten.
    total = pb + m
    i = pb - 1
    j = m - 1
    t = total - 1
    while t >= 0:
        if j < 0 or (i >= 0 and fw[2, i] >= fw[4, j]):
            fw[2, t] = fw[2, i]
            fw[3, t] = fw[3, i] - (fw[3, i - 1] if i > 0 else base)
            i -= 1
        else:
            fw[2, t] = fw[4, j]
            fw[3, t] = fw[5, j]
            j -= 1
        t -= 1
    # Deltas to values, equal heights merged, reduced, steps of no change dropped.
    out = 0
    value = base  # the sums of the old values and the new steps, then reduced
    base = _reduce(base, bound, evenodd)
    t = 0
    while t < total:
        y = fw[2, t]
        while t < total and fw[2, t] == y:
            value += fw[3, t]
            t += 1
        v = _reduce(value, bound, evenodd)
        if v != (fw[3, out - 1] if out > 0 else base):
            fw[2, out] = y
            fw[3, out] = v
            out += 1
    return out, base


@kernel(inline=True)
def _cross_y(pc, p, q, y):
    """The height in [y, hi) where piece p, left of piece q at y, and q swap
    (hi the first of their ends), y when they are out of order already
    (rounding), inf when they do not swap.  pc rows: x = pc[0] + pc[1] y."""
    hi = min(pc[p, 3], pc[q, 3])
    db = (pc[p, 0] + pc[p, 1] * hi) - (pc[q, 0] + pc[q, 1] * hi)
    if not db > 0.0:
        return math.inf
    da = (pc[p, 0] + pc[p, 1] * y) - (pc[q, 0] + pc[q, 1] * y)
    if da >= 0.0:
        return y
    return y + (hi - y) * (-da / (db - da))


@kernel(inline=True)
def _push(heap, hn, y, p, q):
    """Add (y, p, q) to the binary min-heap heap[:hn] (rows y, p, q)."""
    i = hn
    while i > 0:
        up = (i - 1) >> 1
        if heap[up, 0] <= y:
            break
        heap[i, 0], heap[i, 1], heap[i, 2] = heap[up, 0], heap[up, 1], heap[up, 2]
        i = up
    heap[i, 0], heap[i, 1], heap[i, 2] = y, p, q
    return hn + 1


@kernel(inline=True)
def _pop(heap, hn):
    """Remove the least row of heap[:hn]; returns the new count."""
    n = hn - 1
    y, p, q = heap[n, 0], heap[n, 1], heap[n, 2]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= n:
            break
        if c + 1 < n and heap[c + 1, 0] < heap[c, 0]:
            c += 1
        if heap[c, 0] >= y:
            break
        heap[i, 0], heap[i, 1], heap[i, 2] = heap[c, 0], heap[c, 1], heap[c, 2]
        i = c
    heap[i, 0], heap[i, 1], heap[i, 2] = y, p, q
    return n


@kernel(inline=True)
def _refill(pc, iw, na, y, heap):
    """The heap of the crossings of the pieces now neighbours only (its
    stale rows dropped when it is full)."""
    hn = 0
    for t in range(na - 1):
        yc = _cross_y(pc, iw[1, t], iw[1, t + 1], y)
        if yc < 2.0:
            hn = _push(heap, hn, yc, iw[1, t], iw[1, t + 1])
    return hn


@kernel(inline=True)
def _column_area(colp, a, b, c, wind, acc, pb, evenodd, pc, iw, fw, heap):
    """(exact filled area, accumulated value) of the pixel of column c whose
    pieces are colp[a:b], the winding entering it wind, then fw[3, i] from
    fw[2, i] on (i < pb), and acc the accumulated value of its entering
    winding alone (module notes).  pc (k, 5), iw (5, k) and heap (> 4 k, 3)
    are work buffers, and fw's rows 6 to 8 (rows of iw and fw, not views of
    them: module notes, "Cost")."""
    k = b - a
    for j in range(k):
        p = a + j
        xa = colp[p, 0] - c
        xb = colp[p, 2] - c
        ya = colp[p, 1]
        yb = colp[p, 3]
        dy = yb - ya
        m = (xb - xa) / dy if dy > 0.0 else 0.0
        pc[j, 0] = xa - m * ya
        pc[j, 1] = m
        pc[j, 2] = ya
        pc[j, 3] = yb
        pc[j, 4] = colp[p, 4]
        acc += colp[p, 4] * dy * (1.0 - 0.5 * (xa + xb))  # its cell's area, as scan.py's
        fw[6, j] = ya
        iw[0, j] = j
    if k > INSERTION_MAX:
        by = np.argsort(fw[6, :k], kind="mergesort")
        for j in range(k):
            iw[0, j] = by[j]
            fw[6, j] = pc[by[j], 2]
    else:
        _sort_rows(fw, 6, iw, 0, k)
    na = 0
    nxt = 0
    ip = 0
    wl = wind
    y = 0.0
    area = 0.0
    al = 0.0  # filled length = al + be y
    be = 0.0
    hn = 0
    while True:
        # Rebuild at y: ended pieces out, starting ones in, by x at y.
        for t in range(na - 1):
            iw[3, iw[1, t]] = iw[1, t + 1]
        if na > 0:
            iw[3, iw[1, na - 1]] = -1
        kept = 0
        for t in range(na):
            if pc[iw[1, t], 3] > y:
                iw[1, kept] = iw[1, t]
                kept += 1
        na = kept
        first_new = na
        while nxt < k and fw[6, nxt] <= y:
            j = iw[0, nxt]
            nxt += 1
            if pc[j, 3] > y and pc[j, 3] > pc[j, 2]:
                iw[1, na] = j
                iw[3, j] = -2
                na += 1
        while ip < pb and fw[2, ip] <= y:
            wl = fw[3, ip]
            ip += 1
        for t in range(na):
            fw[8, t] = pc[iw[1, t], 0] + pc[iw[1, t], 1] * y
        if na - first_new > INSERTION_MAX:
            by = np.argsort(fw[8, :na], kind="mergesort")
            moved = iw[1, :na][by]
            for t in range(na):
                iw[1, t] = moved[t]
        else:
            for i in range(first_new, na):  # insertion: the kept ones are in order
                kx = fw[8, i]
                v = iw[1, i]
                j = i - 1
                while j >= 0 and (fw[8, j] > kx or (fw[8, j] == kx and pc[iw[1, j], 1] > pc[v, 1])):
                    fw[8, j + 1] = fw[8, j]
                    iw[1, j + 1] = iw[1, j]
                    j -= 1
                fw[8, j + 1] = kx
                iw[1, j + 1] = v
        w = wl
        vin = 1.0 if _verdict(w, evenodd) else 0.0
        al = 0.0
        be = 0.0
        ny = 1.0
        for t in range(na):
            j = iw[1, t]
            iw[2, j] = t
            w += pc[j, 4]
            fw[7, t] = w
            vout = 1.0 if _verdict(w, evenodd) else 0.0
            iw[4, t] = int(vin - vout)
            al += (vin - vout) * pc[j, 0]
            be += (vin - vout) * pc[j, 1]
            vin = vout
            ny = min(ny, pc[j, 3])
        al += vin
        if nxt < k:
            ny = min(ny, fw[6, nxt])
        if ip < pb:
            ny = min(ny, fw[2, ip])
        if hn + na > heap.shape[0]:
            hn = 0
            for t in range(na):
                iw[3, iw[1, t]] = -2
        for t in range(na - 1):  # pairs that were not neighbours before
            if iw[3, iw[1, t]] != iw[1, t + 1]:
                yc = _cross_y(pc, iw[1, t], iw[1, t + 1], y)
                if yc < 2.0:
                    hn = _push(heap, hn, yc, iw[1, t], iw[1, t + 1])
        # Crossings of neighbours before the next start or end.
        while hn > 0 and heap[0, 0] < ny:
            yc = heap[0, 0]
            p = int(heap[0, 1])
            q = int(heap[0, 2])
            hn = _pop(heap, hn)
            i = iw[2, p]
            if i + 1 >= na or iw[1, i] != p or iw[1, i + 1] != q:
                continue  # stale: no longer neighbours
            yc = max(yc, y)
            area += (yc - y) * (al + be * 0.5 * (y + yc))
            y = yc
            w = fw[7, i - 1] if i > 0 else wl
            vl = 1.0 if _verdict(w, evenodd) else 0.0
            vr = 1.0 if _verdict(fw[7, i + 1], evenodd) else 0.0
            al -= iw[4, i] * pc[p, 0] + iw[4, i + 1] * pc[q, 0]
            be -= iw[4, i] * pc[p, 1] + iw[4, i + 1] * pc[q, 1]
            w += pc[q, 4]
            vm = 1.0 if _verdict(w, evenodd) else 0.0
            fw[7, i] = w
            iw[4, i] = int(vl - vm)
            iw[4, i + 1] = int(vm - vr)
            iw[1, i] = q
            iw[1, i + 1] = p
            iw[2, q] = i
            iw[2, p] = i + 1
            al += iw[4, i] * pc[q, 0] + iw[4, i + 1] * pc[p, 0]
            be += iw[4, i] * pc[q, 1] + iw[4, i + 1] * pc[p, 1]
            if hn + 2 > heap.shape[0]:
                hn = _refill(pc, iw, na, y, heap)
                continue
            if i > 0:
                yc = _cross_y(pc, iw[1, i - 1], q, y)
                if yc < 2.0:
                    hn = _push(heap, hn, yc, iw[1, i - 1], q)
            if i + 2 < na:
                yc = _cross_y(pc, p, iw[1, i + 2], y)
                if yc < 2.0:
                    hn = _push(heap, hn, yc, p, iw[1, i + 2])
        area += (ny - y) * (al + be * 0.5 * (y + ny))
        y = ny
        if y >= 1.0:
            return area, acc


@kernel
def _resolve_group(pieces, k, wind, row, col0, col1, width, evenodd, cells, n, cut, col, colp,
                   count, fw, iw, pc, heap):
    """Correction cells (module notes) of one group: pieces[:k] its pieces,
    ``wind`` the winding on its left, columns col0 to col1; ``cut`` to
    ``heap`` are work buffers, big enough (see _work).  Returns (cells, n)."""
    _by_column(pieces, k, col0, col1, cut, col, colp, count)
    if n + col1 - col0 + 1 > cells.shape[0]:
        grown = np.empty((2 * (n + col1 - col0 + 1) + 64, 4))
        grown[:n] = cells[:n]
        cells = grown
    pb = 0
    base = float(wind)  # the entering winding above the profile's first step
    entering = float(wind)  # its accumulated value (integral over the row)
    left = count[col1 - col0 + 1]  # pieces not yet in the profile
    for c in range(col1 - col0 + 1):
        a, b = count[c], count[c + 1]
        x = float(col0 + c)
        inner = _left_side_first(colp, a, b, x, cut)
        if inner > a:  # steps of the entering winding, not pieces of the pixel
            for p in range(a, inner):
                entering += colp[p, 4] * (colp[p, 3] - colp[p, 1])
            left -= inner - a
            pb, base = _profile_add(fw, pb, base, colp, a, inner, left + 1.0, evenodd)
        if x < width:
            if inner < b or pb > 0:
                acc = entering  # as _column_area adds it up, in the same order
                for p in range(inner, b):
                    xa = colp[p, 0] - x
                    xb = colp[p, 2] - x
                    acc += colp[p, 4] * (colp[p, 3] - colp[p, 1]) * (1.0 - 0.5 * (xa + xb))
                if (not evenodd and abs(acc) >= 1.0 - FILLED_GATE
                        and _one_signed(colp, inner, b, base, pb, fw, 1.0 if acc > 0.0 else -1.0)):
                    area = 1.0  # filled throughout (_one_signed): no sweep
                else:
                    area, acc = _column_area(colp, inner, b, x, base, entering, pb, evenodd, pc,
                                             iw, fw, heap)
            else:
                area = 1.0 if _verdict(base, evenodd) else 0.0
                acc = entering
            if abs(apply_fill_rule(acc, evenodd) - area) > ROUNDING:
                cells[n, 0] = x
                cells[n, 1] = row
                cells[n, 2] = 0.0
                cells[n, 3] = area - acc
                n += 1
        if inner < b and c < col1 - col0:  # no pieces, or no column right of it: no new steps
            for p in range(inner, b):
                entering += colp[p, 4] * (colp[p, 3] - colp[p, 1])
            left -= b - inner
            pb, base = _profile_add(fw, pb, base, colp, inner, b, left + 1.0, evenodd)
    return cells, n


@kernel(inline=True)
def _one_signed(colp, a, b, base, pb, fw, sgn):
    """Whether, under nonzero, every point of the pixel (pieces colp[a:b],
    entering winding base then fw[3, i] from fw[2, i] on, i < pb) has
    sgn x winding >= 1, from a bound (module notes, "Pixels filled
    throughout"); fw's rows 4 and 5 are scratch.  False is no verdict."""
    # The least entering value on a stretch of some height: below 1, the
    # pixel's left edge there has a winding below 1 (no sort needed to say no).
    least = sgn * base if pb == 0 or fw[2, 0] > 0.0 else math.inf
    for i in range(pb):
        if (fw[2, i + 1] if i + 1 < pb else 1.0) > fw[2, i]:
            least = min(least, sgn * fw[3, i])
    if least < 1.0:
        return False
    m = 0  # the pieces that step sgn x winding down: (height, change of the bound)
    for p in range(a, b):
        if sgn * colp[p, 4] < 0.0:
            fw[4, m] = colp[p, 1]
            fw[5, m] = -1.0
            fw[4, m + 1] = colp[p, 3]
            fw[5, m + 1] = 1.0
            m += 2
    if least - 0.5 * m >= 1.0:
        return True  # even with all of them at every height
    if m > INSERTION_MAX:
        by = np.argsort(fw[4, :m], kind="mergesort")
        sy = fw[4, :m][by]
        sv = fw[5, :m][by]
        fw[4, :m] = sy
        fw[5, :m] = sv
    else:
        _sort_rows(fw, 4, fw, 5, m)
    low = 0.0  # minus the count of those pieces present
    wl = sgn * base
    i = 0
    j = 0
    y = 0.0
    while True:  # the stretches between heights where either changes
        ny = 1.0
        if i < m:
            ny = min(ny, fw[4, i])
        if j < pb:
            ny = min(ny, fw[2, j])
        if ny > y and wl + low < 1.0:
            return False
        if ny >= 1.0:
            return True
        y = ny
        while i < m and fw[4, i] == y:
            low += fw[5, i]
            i += 1
        while j < pb and fw[2, j] == y:
            wl = sgn * fw[3, j]
            j += 1


@kernel(inline=True)
def _left_side_first(colp, a, b, x, scratch):
    """Move the pieces of colp[a:b] that run along the line x (the pixel's
    left side) to its front, keeping both parts' order; returns where the
    others start.  Such a piece only steps the winding entering the pixel."""
    on = 0
    for p in range(a, b):
        if colp[p, 0] == x and colp[p, 2] == x:
            on += 1
    if on == 0:
        return a
    i = a
    j = 0
    for p in range(a, b):
        if colp[p, 0] == x and colp[p, 2] == x:
            colp[i] = colp[p]
            i += 1
        else:
            scratch[j] = colp[p]
            j += 1
    for p in range(j):
        colp[i + p] = scratch[p]
    return a + on


@kernel
def _work(pieces, k, col0, col1, cut, col, colp, count, fw, iw, pc, heap):
    """The work buffers of _resolve_group, grown to fit this group."""
    rows = 4
    for p in range(k):
        rows += int(abs(pieces[p, 2] - pieces[p, 0])) + 2
    if rows > cut.shape[0]:
        size = max(rows, 2 * cut.shape[0])
        cut = np.empty((size, 5))
        colp = np.empty((size, 5))
        col = np.empty(size, dtype=np.int64)
        pc = np.empty((size, 5))
        iw = np.empty((5, size), dtype=np.int64)
        heap = np.empty((4 * size + 4, 3))
    if col1 - col0 + 2 > count.shape[0]:
        count = np.empty(max(col1 - col0 + 2, 2 * count.shape[0]), dtype=np.int64)
    if 2 * rows + 4 > fw.shape[1]:
        fw = np.empty((9, max(2 * rows + 4, 2 * fw.shape[1])))
    return cut, col, colp, count, fw, iw, pc, heap
