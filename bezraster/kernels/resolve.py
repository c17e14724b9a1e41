"""The resolution of a group of exact.py (its module notes): the exact area
of the filled region in each of the group's pixels, as correction cells.

Resolving a group
-----------------
The group's pieces (its chains' edges clipped to the row, as scan.py clips
them) are cut into sub-strips at every piece end and every crossing of two
pieces.  Inside a sub-strip no two pieces cross, so sorted by x they split
it into trapezoids of constant winding, starting from W on the left.  A
piece is a boundary of the filled region where the fill rule's verdict
changes across it; those parts are emitted as cells of unit weight (+1 into
the region, -1 out of it), whose accumulation is the exact area of the
region in each pixel.  The group's own accumulated cells are cancelled by
the same pieces emitted with the opposite sign, and two shift cells move
the running value from W to verdict(W) at the group's first column and back
to the true winding after its last: pixels right of the group see exactly
what accumulation gave them.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .scan import _row_piece, _x_at, downward

#: Most pieces of one resolved group (module notes): the cut checks every
#: pair of pieces in a pixel column for a crossing, so a group of k pieces
#: costs up to k^2 / 2 in time and memory (60,000 segments of a zigzag in a
#: 32 x 8 canvas made groups of some 20,000: gigabytes).  Bigger groups keep
#: the accumulated cells.
MAX_GROUP_PIECES = 2048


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
def _piece_x(pieces, p, y):
    """x of piece p at row-local height y."""
    ya, yb = pieces[p, 1], pieces[p, 3]
    if yb <= ya:
        return pieces[p, 0]
    return pieces[p, 0] + (pieces[p, 2] - pieces[p, 0]) * ((y - ya) / (yb - ya))


@kernel(inline=True)
def _verdict(w, evenodd):
    """The fill rule on a winding number (a whole number: sums of +-1)."""
    if evenodd:
        return (int(w) & 1) == 1
    return w != 0.0


@kernel(inline=True)
def _sort_by(keys, values, m):
    """Sort keys[:m] ascending, carrying values[:m]; insertion sort, as the
    orders change little from one sub-strip to the next."""
    for i in range(1, m):
        k = keys[i]
        v = values[i]
        j = i - 1
        while j >= 0 and keys[j] > k:
            keys[j + 1] = keys[j]
            values[j + 1] = values[j]
            j -= 1
        keys[j + 1] = k
        values[j + 1] = v


@kernel(inline=True)
def _put_cut(cut, col, m, xa, ya, xb, yb, sign):
    if yb > ya:
        cut[m, 0], cut[m, 1], cut[m, 2], cut[m, 3], cut[m, 4] = xa, ya, xb, yb, sign
        col[m] = int(math.floor(0.5 * (xa + xb)))
        m += 1
    return m


@kernel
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


@kernel
def _events(pieces, a, b, profile_y, pb, events):
    """Sub-strip boundaries of pieces[a:b] in one pixel column: 0, 1, every
    piece end, every step of the winding entering from the left, and every
    crossing of two pieces.  Returns (events, count), sorted, grown as needed."""
    k = b - a
    need = 2 * k + pb + 2 + k * (k - 1) // 2
    if need > events.shape[0]:
        events = np.empty(2 * need)
    e = 0
    events[e] = 0.0
    events[e + 1] = 1.0
    e += 2
    for i in range(pb):
        events[e] = profile_y[i]
        e += 1
    for p in range(a, b):
        events[e] = pieces[p, 1]
        events[e + 1] = pieces[p, 3]
        e += 2
        for q in range(p + 1, b):
            lo = max(pieces[p, 1], pieces[q, 1])
            hi = min(pieces[p, 3], pieces[q, 3])
            if hi <= lo:
                continue
            da = _piece_x(pieces, p, lo) - _piece_x(pieces, q, lo)
            db = _piece_x(pieces, p, hi) - _piece_x(pieces, q, hi)
            if da * db < 0.0:  # they swap order: a crossing
                events[e] = lo + (hi - lo) * (da / (da - db))
                e += 1
    for i in range(1, e):  # insertion sort: columns hold few events, mostly in order
        v = events[i]
        j = i - 1
        while j >= 0 and events[j] > v:
            events[j + 1] = events[j]
            j -= 1
        events[j + 1] = v
    return events, e


@kernel(inline=True)
def _put_shift(cells, n, col, row, delta):
    """A cell that shifts the running value of the row by delta from column col
    on (a vertical piece on the column's left edge: area = cover)."""
    cells[n, 0] = col
    cells[n, 1] = row
    cells[n, 2] = delta
    cells[n, 3] = delta
    return n + 1


@kernel
def _profile_add(fw, pb, pieces, a, b):
    """The winding steps entering the next column: the current ones (fw[2]
    the heights, fw[3] the value from each on, 0 before the first) plus the
    pieces pieces[a:b] (their sign over their height), merged, in place;
    fw[4] and fw[5] are scratch.  Returns the new count."""
    ys, dv = fw[4], fw[5]
    m = 0
    for p in range(a, b):
        ys[m], dv[m] = pieces[p, 1], pieces[p, 4]
        ys[m + 1], dv[m + 1] = pieces[p, 3], -pieces[p, 4]
        m += 2
    _sort_by(ys, dv, m)
    prof_y, prof_v = fw[2], fw[3]
    # Merge the old steps (deltas from prof_v) and the new ones, from the end
    # of the buffers (they hold 2 (b - a) + pb more) so nothing is overwritten.
    total = pb + m
    i = pb - 1
    j = m - 1
    t = total - 1
    while t >= 0:
        if j < 0 or (i >= 0 and prof_y[i] >= ys[j]):
            prof_y[t] = prof_y[i]
            prof_v[t] = prof_v[i] - (prof_v[i - 1] if i > 0 else 0.0)
            i -= 1
        else:
            prof_y[t] = ys[j]
            prof_v[t] = dv[j]
            j -= 1
        t -= 1
    # Deltas to values, equal heights merged, steps of no change dropped.
    out = 0
    value = 0.0
    t = 0
    while t < total:
        y = prof_y[t]
        while t < total and prof_y[t] == y:
            value += prof_v[t]
            t += 1
        if value != (prof_v[out - 1] if out > 0 else 0.0):
            prof_y[out] = y
            prof_v[out] = value
            out += 1
    return out


@kernel(inline=True)
def _profile_at(fw, pb, y):
    value = 0.0
    for i in range(pb):
        if fw[2, i] > y:
            break
        value = fw[3, i]
    return value


@kernel
def _resolve_group(pieces, k, wind, wind_out, row, col0, col1, width, evenodd, cells, n,
                   events, cut, col, colp, count, fw, iw):
    """Correction cells for one group (module notes), one pixel column at a
    time: the winding entering a column from the left is the group's plus
    the steps the pieces to its left make (a short profile in y), so each
    column's sub-strips involve only its own pieces.  Emits unit cells of the
    filled region's boundary, cancels the group's accumulated cells, and
    shifts from the winding ``wind`` on its left to its verdict and, after
    col1, from the verdict of ``wind_out`` back to it.  ``events`` to
    ``iw`` are work buffers, big enough (see _work).  Returns (cells, n,
    events)."""
    m = _by_column(pieces, k, col0, col1, cut, col, colp, count)
    pb = 0
    xs, starts_y = fw[0], fw[1]
    ids, by_start = iw[0], iw[1]
    if n + 4 + 2 * k + 2 * m > cells.shape[0]:
        grown = np.empty((2 * (n + 4 + 2 * k + 2 * m) + 64, 4))
        grown[:n] = cells[:n]
        cells = grown
    n = _put_shift(cells, n, col0, row, (1.0 if _verdict(wind, evenodd) else 0.0) - wind)
    for c in range(col1 - col0 + 1):
        a, b = count[c], count[c + 1]
        if a == b and pb == 0:
            continue
        events, e = _events(colp, a, b, fw[2], pb, events)
        if n + (b - a) * e + 4 > cells.shape[0]:
            grown = np.empty((2 * (n + (b - a) * e) + 64, 4))
            grown[:n] = cells[:n]
            cells = grown
        # The column's pieces by start; the active ones kept in x order from
        # one sub-strip to the next (an order changes only where pieces cross).
        for p in range(a, b):
            starts_y[p - a] = colp[p, 1]
            by_start[p - a] = p
        _sort_by(starts_y, by_start, b - a)
        nxt = 0
        active = 0
        for s in range(e - 1):
            y0 = events[s]
            y1 = events[s + 1]
            if y1 - y0 <= 1e-12:
                continue
            ym = 0.5 * (y0 + y1)
            kept = 0
            for t in range(active):
                if colp[ids[t], 3] >= ym:
                    ids[kept] = ids[t]
                    kept += 1
            active = kept
            while nxt < b - a and starts_y[nxt] <= ym:
                p = by_start[nxt]
                nxt += 1
                if colp[p, 3] >= ym and colp[p, 3] > colp[p, 1]:
                    ids[active] = p
                    active += 1
            for t in range(active):
                xs[t] = _piece_x(colp, ids[t], ym)
            _sort_by(xs, ids, active)
            w = wind + _profile_at(fw, pb, ym)
            inside = _verdict(w, evenodd)
            for t in range(active):
                p = ids[t]
                w += colp[p, 4]
                now = _verdict(w, evenodd)
                if now != inside:
                    n = _row_piece(_piece_x(colp, p, y0), y0, _piece_x(colp, p, y1), y1, row,
                                   1.0 if now else -1.0, width, cells, n)
                inside = now
        pb = _profile_add(fw, pb, colp, a, b)
    for p in range(k):
        n = _row_piece(pieces[p, 0], pieces[p, 1], pieces[p, 2], pieces[p, 3], row,
                       -pieces[p, 4], width, cells, n)
    if col1 + 1.0 < width:
        out = 1.0 if _verdict(wind_out, evenodd) else 0.0
        n = _put_shift(cells, n, col1 + 1.0, row, wind_out - out)
    return cells, n, events


@kernel
def _work(pieces, k, col0, col1, cut, col, colp, count, fw, iw):
    """The work buffers of _resolve_group, grown to fit this group."""
    rows = 4
    for p in range(k):
        rows += int(abs(pieces[p, 2] - pieces[p, 0])) + 2
    if rows > cut.shape[0]:
        size = max(rows, 2 * cut.shape[0])
        cut = np.empty((size, 5))
        colp = np.empty((size, 5))
        col = np.empty(size, dtype=np.int64)
    if col1 - col0 + 2 > count.shape[0]:
        count = np.empty(max(col1 - col0 + 2, 2 * count.shape[0]), dtype=np.int64)
    if 2 * rows + 4 > fw.shape[1]:
        size = max(2 * rows + 4, 2 * fw.shape[1])
        fw = np.empty((6, size))
        iw = np.empty((2, size), dtype=np.int64)
    return cut, col, colp, count, fw, iw
