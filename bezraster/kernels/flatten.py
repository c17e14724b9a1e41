"""Flattening kernels: Bezier pieces to polylines by adaptive de Casteljau.

How a curve is cut
------------------
A piece is emitted as its chord when one of two bounds says the chord is
within ``tol`` of the curve (both bound the *parametric* distance
|B(t) - L(t)|, L the chord at the same t, which is at least the geometric
distance between curve and chord):

* the tight cubic bound (R. Willcocks): with u = 3 P1 - 2 P0 - P3 and
  v = 3 P2 - P0 - 2 P3,  |B - L|^2 <= (max(ux², vx²) + max(uy², vy²)) / 16;
  for a quadratic B - L = 2t(1-t)(P1 - (P0+P2)/2), so |B - L| <= |P0-2P1+P2|/4.
* Wang's formula: n = ceil(sqrt(d(d-1)/8 * M / tol)) uniform pieces, M the
  largest second difference |P_i - 2 P_{i+1} + P_{i+2}|, are within tol.

When neither bound allows the chord, the piece is split by de Casteljau at
t = floor(n/2)/n, n its Wang count.  Second differences of a sub-piece over
[0, t] shrink by t², so its Wang count is at most floor(n/2), and the right
piece's at most n - floor(n/2): by induction the total is never more than
Wang's n for the whole curve, and usually fewer, because the tight bound
stops flat stretches early.

Culling
-------
A piece whose control points (hence the piece, by the convex hull property)
lie wholly above, below, left or right of the clip box is emitted as its
chord, without further subdivision.  For area coverage that is exact: what a
curve contributes to the pixels right of it depends, row by row, only on the
signed count of its crossings with that row, which a continuous curve shares
with its chord; above, below or right of the box nothing is contributed at
all.  So coordinates of 1e12 cost a few dozen splits, not 1e12 segments.
Dashes need the length a culled piece stands for: with ``lengths`` given
(a float array beside the output, all zero), the vertex that ends a culled
piece gets the piece's arc length there (kernels/arclength.py).

Fills: chords that keep the curve's area
-----------------------------------------
A chord inside a convex arc loses the arc's segment: for a piece of chord
length L and sagitta s, 2/3 s L (a parabola's segment), all of it on one
side.  Coverage sees areas, not distances, so for fills (fill_flatten) the
chords are moved to straddle the arc: each chord's signed area against its
piece, A = 3/20 (a x b + a x c + 2 b x c) for the piece's control points
relative to its start (a, b, c; 1/2 the integral of B x B'), asks for the
chord to move by h = A / L along its normal, and a vertex is moved by the
sum of its two chords' A n L over the sum of their L^2 (a weighted mean,
so that a short chord beside a long one does not halve the long one's
shift; L^2 rather than L saves a square root per chord).  For a parabolic piece h = 2/3 s: the vertices move out by 2s/3 and
the chords cross the arc at a third of the way from each end (a circle's
equal-area polygon, vertices at R (1 + theta^2 / 12)).  The error left
along a chord, s (1/3 - 4 u^2) for u in [-1/2, 1/2], integrates to zero;
over any stretch of outline it is at most 0.064 s L in absolute value at
each end of the stretch, where chords lying inside lose up to 2/3 s L per
chord.  So a pixel's area error is bounded by about s L, not by s alone,
and a compensated chord may be longer: a piece is emitted as its chord if
it is within ``tol`` (as without compensation), or within FILL_SAGITTA
tol with s L <= FILL_AREA tol px^2 (_loose_count; for uniform pieces
n^3 >= 3 M P / 4 K, M the largest second difference, P the control
polygon's length).  Measured against the exact-area oracle (see
docs/measurements.md): glyph vertices -34%, mean error halved.

Vertices that stay put: a curve's ends at corners (moving them would move
the corner, and the lines beside it), contour starts, and the ends of
culled pieces (their chords are exact: see Culling; they add no shift).
The pieces that end there are held to ``tol`` (and cut off as one Wang
piece of it, so that the rest of the curve may be loose); at a smooth join
of two curves (SMOOTH_SINE) the shared vertex moves like an inner one.
Vertices are moved in place as the chord after them is emitted, so adjacent
chords still share them and contours stay closed (kernels/exact.py relies
on both).  Strokes, hairlines, dashes and flatten_curve keep vertices on
the curve: the stroker needs on-curve points and true tangents.

Depth is capped at MAX_DEPTH; at the cap the chord is emitted whatever its
error (reached only by pathological input, e.g. 1e300 coordinates).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel
from .arclength import bezier_length

MAX_DEPTH = 48
_STACK = MAX_DEPTH + 2
#: A path whose output would exceed the buffer makes the kernel return -1
#: and the caller retries with a larger one (see bezraster/flatten.py).
OVERFLOW = -1


@kernel
def _wang_count(xs, ys, tol):
    """Wang's formula: uniform pieces needed for chords within ``tol``."""
    d = xs.shape[0] - 1
    m2 = 0.0
    for i in range(d - 1):
        ddx = xs[i] - 2.0 * xs[i + 1] + xs[i + 2]
        ddy = ys[i] - 2.0 * ys[i + 1] + ys[i + 2]
        m2 = max(m2, ddx * ddx + ddy * ddy)
    n = math.sqrt(d * (d - 1) / 8.0 * math.sqrt(m2) / tol)
    if n > 1e9:
        return 1000000000
    return max(1, int(math.ceil(n)))


@kernel
def _cubic_wang_count(x0, y0, x1, y1, x2, y2, x3, y3, tol):
    ax = x0 - 2.0 * x1 + x2
    ay = y0 - 2.0 * y1 + y2
    bx = x1 - 2.0 * x2 + x3
    by = y1 - 2.0 * y2 + y3
    m = math.sqrt(max(ax * ax + ay * ay, bx * bx + by * by))
    n = math.sqrt(0.75 * m / tol)
    if n > 1e9:
        return 1000000000
    return max(1, int(math.ceil(n)))


@kernel
def _cubic_is_flat(x0, y0, x1, y1, x2, y2, x3, y3, tol):
    """The tight chord-distance bound (quadratics arrive degree-elevated)."""
    ux = 3.0 * x1 - 2.0 * x0 - x3
    uy = 3.0 * y1 - 2.0 * y0 - y3
    vx = 3.0 * x2 - x0 - 2.0 * x3
    vy = 3.0 * y2 - y0 - 2.0 * y3
    return (max(ux * ux, vx * vx) + max(uy * uy, vy * vy)) <= 16.0 * tol * tol


@kernel
def _box(clip):
    """The clip box (xmin, ymin, xmax, ymax) as a tuple: the per-curve kernels
    take it by value, as an array argument costs each call an atomic
    increment and decrement of its reference count."""
    return clip[0], clip[1], clip[2], clip[3]


@kernel
def _box_outside(x0, y0, x1, y1, x2, y2, x3, y3, clip):
    """True when the control points lie wholly beyond one clip edge."""
    return (max(max(x0, x1), max(x2, x3)) < clip[0]
            or max(max(y0, y1), max(y2, y3)) < clip[1]
            or min(min(x0, x1), min(x2, x3)) > clip[2]
            or min(min(y0, y1), min(y2, y3)) > clip[3])


#: Wang counts up to this are emitted as uniform pieces (see flatten_cubic).
UNIFORM_MAX = 8


@kernel
def _emit_uniform(ax, ay, bx, by, cx, cy, dx, dy, count, out, n):
    """The cubic at t = i / count, i = 1..count (the last point exactly)."""
    # Power basis: B(t) = a0 + t (a1 + t (a2 + t a3)).
    a1x, a1y = 3.0 * (bx - ax), 3.0 * (by - ay)
    a2x, a2y = 3.0 * (cx - 2.0 * bx + ax), 3.0 * (cy - 2.0 * by + ay)
    a3x, a3y = dx - ax + 3.0 * (bx - cx), dy - ay + 3.0 * (by - cy)
    step = 1.0 / count
    for i in range(1, count):
        t = i * step
        out[n, 0] = ax + t * (a1x + t * (a2x + t * a3x))
        out[n, 1] = ay + t * (a1y + t * (a2y + t * a3y))
        n += 1
    out[n, 0] = dx
    out[n, 1] = dy
    return n + 1


@kernel(inline=True)
def _chord_shift(x0, y0, x1, y1, x2, y2, x3, y3, out, carry, row, tol, scale):
    """A cubic piece's chord, row - 1 to row, is emitted: move vertex row -
    1, if movable (carry[3]), by the sum of its two chords' area x outward
    normal x length over the sum of their squared lengths (see "Fills"
    above).  Returns the new carry (a 4-tuple): this chord's share for
    vertex row, marked movable."""
    ax, ay = x1 - x0, y1 - y0
    bx, by = x2 - x0, y2 - y0
    cx, cy = x3 - x0, y3 - y0
    # Signed area between the piece and its chord, 1/2 int B x B' (Q0 = 0).
    area = 0.15 * ((ax * by - ay * bx) + (ax * cy - ay * cx) + 2.0 * (bx * cy - by * cx))
    # Weights L^2 (not L: no square root; a long chord beside a short one
    # counts the more, as it should): sum of A c_perp over sum of L^2.
    l2 = cx * cx + cy * cy
    if area * area > tol * tol * l2:  # guards folded pieces: |A| <= tol L
        area = math.copysign(tol * math.sqrt(l2), area)
    sx, sy = area * cy, -area * cx
    if carry[3] != 0.0 and carry[2] + l2 > 0.0:
        w = scale / (carry[2] + l2)
        out[row - 1, 0] += (carry[0] + sx) * w
        out[row - 1, 1] += (carry[1] + sy) * w
    return sx, sy, l2, 1.0


@kernel
def _emit_compensated(ax, ay, bx, by, cx, cy, dx, dy, count, out, n, carry, tol, scale):
    """_emit_uniform, each piece's chord compensated (_chord_shift; the
    piece's controls from its ends' points and derivatives).  ``carry``:
    _chord_shift's, a tuple (an array would cost the call reference
    counting); returns (n, the new carry)."""
    a1x, a1y = 3.0 * (bx - ax), 3.0 * (by - ay)
    a2x, a2y = 3.0 * (cx - 2.0 * bx + ax), 3.0 * (cy - 2.0 * by + ay)
    a3x, a3y = dx - ax + 3.0 * (bx - cx), dy - ay + 3.0 * (by - cy)
    step = 1.0 / count
    px, py = ax, ay
    gx, gy = a1x * step / 3.0, a1y * step / 3.0  # B'(t) step / 3 at the piece's start
    for i in range(1, count + 1):
        t = i * step
        if i == count:
            qx, qy = dx, dy
        else:
            qx = ax + t * (a1x + t * (a2x + t * a3x))
            qy = ay + t * (a1y + t * (a2y + t * a3y))
        hx = (a1x + t * (2.0 * a2x + 3.0 * t * a3x)) * step / 3.0
        hy = (a1y + t * (2.0 * a2y + 3.0 * t * a3y)) * step / 3.0
        out[n, 0] = qx
        out[n, 1] = qy
        carry = _chord_shift(px, py, px + gx, py + gy, qx - hx, qy - hy, qx, qy, out, carry, n,
                             tol, scale)
        n += 1
        px, py, gx, gy = qx, qy, hx, hy
    return n, carry


@kernel(inline=True)
def _de_casteljau(x0, y0, x1, y1, x2, y2, x3, y3, t):
    """A cubic split at t: the left half's inner controls (ab, p), the point
    m, and the right half's inner controls (q, cd)."""
    abx, aby = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
    bcx, bcy = x1 + t * (x2 - x1), y1 + t * (y2 - y1)
    cdx, cdy = x2 + t * (x3 - x2), y2 + t * (y3 - y2)
    px, py = abx + t * (bcx - abx), aby + t * (bcy - aby)
    qx, qy = bcx + t * (cdx - bcx), bcy + t * (cdy - bcy)
    mx, my = px + t * (qx - px), py + t * (qy - py)
    return abx, aby, px, py, mx, my, qx, qy, cdx, cdy


@kernel
def _culled_length(lengths, n, ax, ay, bx, by, cx, cy, dx, dy, tol):
    """Record the arc length of a culled cubic at its end vertex n."""
    if lengths.shape[0] > 0:
        lengths[n] = bezier_length(np.array([ax, bx, cx, dx]), np.array([ay, by, cy, dy]),
                                   LENGTH_TOLERANCE * tol)


#: Culled pieces are measured to this fraction of the flattening tolerance.
LENGTH_TOLERANCE = 0.01


@kernel(inline=True)
def _push(stack, sp, ax, ay, bx, by, cx, cy, dx, dy, depth, ends):
    """Put a cubic and its depth on flatten_cubic's stack at sp; sp + 1.
    Inlined: it runs per split."""
    stack[sp, 0], stack[sp, 1] = ax, ay
    stack[sp, 2], stack[sp, 3] = bx, by
    stack[sp, 4], stack[sp, 5] = cx, cy
    stack[sp, 6], stack[sp, 7] = dx, dy
    stack[sp, 8] = depth
    stack[sp, 9] = ends
    return sp + 1


@kernel
def _loose_count(x0, y0, x1, y1, x2, y2, x3, y3, tol, loose):
    """How many uniform pieces a compensated piece needs (1: it is flat):
    each within loose[0] of the curve with sagitta x length at most
    loose[1] ("Fills" above), or within tol, whichever needs fewer."""
    ux = 3.0 * x1 - 2.0 * x0 - x3
    uy = 3.0 * y1 - 2.0 * y0 - y3
    vx = 3.0 * x2 - x0 - 2.0 * x3
    vy = 3.0 * y2 - y0 - 2.0 * y3
    d2 = (max(ux * ux, vx * vx) + max(uy * uy, vy * vy)) / 16.0
    if d2 <= tol * tol:
        return 1
    l2 = (x3 - x0) ** 2 + (y3 - y0) ** 2
    if d2 <= loose[0] * loose[0] and d2 * l2 <= loose[1] * loose[1]:
        return 1
    # Wang: uniform pieces within tol need n^2 >= 3 M / 4 tol (M the
    # largest second difference); pieces of a uniform n have sagitta <=
    # 3 M / 4 n^2 and length <= P / n (P the control polygon's length), so
    # sagitta x length <= area needs n^3 >= 3 M P / 4 area.
    ax, ay = x0 - 2.0 * x1 + x2, y0 - 2.0 * y1 + y2
    bx, by = x1 - 2.0 * x2 + x3, y1 - 2.0 * y2 + y3
    m = 0.75 * math.sqrt(max(ax * ax + ay * ay, bx * bx + by * by))
    fine = math.sqrt(m / tol)
    p = (math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2) + math.sqrt((x2 - x1) ** 2 + (y2 - y1) ** 2)
         + math.sqrt((x3 - x2) ** 2 + (y3 - y2) ** 2))
    a = math.sqrt(m / loose[0])
    x = m * p / loose[1]
    if fine <= 1e6:
        k = _ceil_cbrt_between(x, math.ceil(a), math.ceil(fine))
        if k > 0.0:
            return max(1, int(k))
    c = min(fine, max(a, x ** (1.0 / 3.0)))
    return 1000000000 if c > 1e9 else max(1, int(math.ceil(c)))


@kernel
def _ceil_cbrt_between(x, lo, hi):
    """ceil(min(hi, max(lo, b))) for b = x ** (1/3) as pow computes it, lo
    and hi whole numbers, by comparing x with cubes (pow was a tenth of a
    glyph's flattening); 0 when a cube is too close to x to tell, or more
    than a few would be needed (the caller then calls pow).  pow's result
    is within 1e-13 of the true cube root, far inside the 1e-10 margin."""
    if lo >= hi:
        return hi
    k = lo
    while k < hi:  # is b > k?
        if k > lo + 8.0:
            return 0.0
        cube = k * k * k
        if x > cube * (1.0 + 1e-10):
            k += 1.0
        elif x < cube * (1.0 - 1e-10):
            return k
        else:
            return 0.0
    return k


@kernel
def flatten_cubic(x0, y0, x1, y1, x2, y2, x3, y3, tol, clip, stack, out, n, lengths, shift,
                  loose):
    """_flatten_cubic as a call (split_cubic, flatten_quad, ...)."""
    return _flatten_cubic(x0, y0, x1, y1, x2, y2, x3, y3, tol, clip, stack, out, n, lengths,
                          shift, loose)


@kernel(inline=True)
def _flatten_cubic(x0, y0, x1, y1, x2, y2, x3, y3, tol, clip, stack, out, n, lengths, shift,
                   loose):
    """Append a cubic's polyline (start point excluded) to ``out`` from row n.

    Inlined into flatten_path_with, which calls it per curve (a call
    counts the references of its four arrays: a tenth of a 13 px glyph's
    flattening, measured), and into flatten_cubic for the other callers.

    ``stack``: scratch (MAX_DEPTH + 2, 10); ``lengths``: see the module
    notes (empty: not measured).  ``shift``: the (4,) carry of
    _chord_shift, or (0,); when given, pieces that do
    not end at the cubic's own ends (which stay put) may be held to
    ``loose`` (see _loose_count) instead of ``tol`` ("Fills" above).
    Returns the new row count, or OVERFLOW when ``out`` is full.
    """
    # Column 9: bit 0, the piece starts at the cubic's start; bit 1, it
    # ends at its end (kept only when compensating).
    compensate = shift.shape[0] > 0
    # The carry as a tuple while the cubic is flattened (_emit_compensated).
    carry = (shift[0], shift[1], shift[2], shift[3]) if compensate else (0.0, 0.0, 0.0, 0.0)
    sp = _push(stack, 0, x0, y0, x1, y1, x2, y2, x3, y3, 0.0, loose[2] if compensate else 0.0)
    cap = out.shape[0]
    while sp > 0:
        sp -= 1
        ax, ay = stack[sp, 0], stack[sp, 1]
        bx, by = stack[sp, 2], stack[sp, 3]
        cx, cy = stack[sp, 4], stack[sp, 5]
        dx, dy = stack[sp, 6], stack[sp, 7]
        depth = stack[sp, 8]
        ends = int(stack[sp, 9])
        count = 1
        culled = _box_outside(ax, ay, bx, by, cx, cy, dx, dy, clip)
        if depth >= MAX_DEPTH or culled:
            pass
        elif compensate and ends == 0:
            count = _loose_count(ax, ay, bx, by, cx, cy, dx, dy, tol, loose)
        elif not _cubic_is_flat(ax, ay, bx, by, cx, cy, dx, dy, tol):
            count = _cubic_wang_count(ax, ay, bx, by, cx, cy, dx, dy, tol)
        if ends != 0 and count > (3 if ends == 3 else 2):
            # (Fewer cut pieces could not beat count uniform ones.)
            # Cut off the end piece, Wang-flat within tol; the rest may be
            # held to loose.
            t = 1.0 / count if ends & 1 else 1.0 - 1.0 / count
            abx, aby, ux, uy, mx, my, vx, vy, cdx, cdy = _de_casteljau(ax, ay, bx, by, cx, cy,
                                                                       dx, dy, t)
            sp = _push(stack, sp, mx, my, vx, vy, cdx, cdy, dx, dy, depth + 1.0, ends & 2)
            sp = _push(stack, sp, ax, ay, abx, aby, ux, uy, mx, my, depth + 1.0, ends & 1)
            continue
        if count <= UNIFORM_MAX:
            # Wang's count is small: its uniform pieces are within tol, and
            # evaluating them directly is cheaper than splitting further.
            if n + count > cap:
                return OVERFLOW
            if compensate and not culled:
                n, carry = _emit_compensated(ax, ay, bx, by, cx, cy, dx, dy, count, out, n,
                                             carry, max(tol, loose[0]), loose[3])
                continue
            if culled:
                _culled_length(lengths, n, ax, ay, bx, by, cx, cy, dx, dy, tol)
            carry = (carry[0], carry[1], carry[2], 0.0)  # a culled chord's ends stay put
            n = _emit_uniform(ax, ay, bx, by, cx, cy, dx, dy, count, out, n)
            continue
        # de Casteljau at t = floor(count / 2) / count.
        t = (count // 2) / count
        abx, aby, ux, uy, mx, my, vx, vy, cdx, cdy = _de_casteljau(ax, ay, bx, by, cx, cy, dx,
                                                                   dy, t)
        # Right piece below the left so that the left comes out first.
        sp = _push(stack, sp, mx, my, vx, vy, cdx, cdy, dx, dy, depth + 1.0, 0.0)
        sp = _push(stack, sp, ax, ay, abx, aby, ux, uy, mx, my, depth + 1.0, 0.0)
    if compensate:
        shift[0], shift[1], shift[2], shift[3] = carry
    return n


@kernel
def flatten_quad(x0, y0, x1, y1, x2, y2, tol, clip, stack, out, n, lengths, shift, loose):
    """A quadratic as its degree-elevated cubic: the same curve, and the same
    Wang count (the cubic's second differences are a third of the
    quadratic's, and d(d-1)/8 goes from 1/4 to 3/4)."""
    return flatten_cubic(x0, y0, (x0 + 2.0 * x1) / 3.0, (y0 + 2.0 * y1) / 3.0,
                         (2.0 * x1 + x2) / 3.0, (2.0 * y1 + y2) / 3.0, x2, y2,
                         tol, clip, stack, out, n, lengths, shift, loose)


@kernel
def _outside(xs, ys, clip):
    return (xs.max() < clip[0] or ys.max() < clip[1]
            or xs.min() > clip[2] or ys.min() > clip[3])


@kernel
def _split(xs, ys, t, left_x, left_y, right_x, right_y):
    """de Casteljau split of any degree at t into two control polygons."""
    d = xs.shape[0] - 1
    wx = xs.copy()
    wy = ys.copy()
    for level in range(d + 1):
        left_x[level] = wx[0]
        left_y[level] = wy[0]
        right_x[d - level] = wx[d - level]
        right_y[d - level] = wy[d - level]
        for i in range(d - level):
            wx[i] = wx[i] + t * (wx[i + 1] - wx[i])
            wy[i] = wy[i] + t * (wy[i + 1] - wy[i])


@kernel
def flatten_high_degree(xs, ys, tol, clip, out, n, lengths):
    """The same subdivision for degree >= 4 (Wang's count only); rare."""
    k = xs.shape[0]
    stack_x = np.empty((_STACK, k))
    stack_y = np.empty((_STACK, k))
    depth = np.zeros(_STACK, dtype=np.int64)
    for i in range(k):  # loops, not row assignment (which compiles numba's
        stack_x[0, i] = xs[i]  # broadcasting check and its error messages)
        stack_y[0, i] = ys[i]
    sp = 1
    lx, ly, rx, ry = np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    while sp > 0:
        sp -= 1
        px = stack_x[sp].copy()
        py = stack_y[sp].copy()
        dep = depth[sp]
        count = 1
        culled = _outside(px, py, clip)
        if dep < MAX_DEPTH and not culled:
            count = _wang_count(px, py, tol)
        if count <= 1:
            if n >= out.shape[0]:
                return OVERFLOW
            if culled and lengths.shape[0] > 0:
                lengths[n] = bezier_length(px, py, LENGTH_TOLERANCE * tol)
            out[n, 0] = px[k - 1]
            out[n, 1] = py[k - 1]
            n += 1
            continue
        _split(px, py, (count // 2) / count, lx, ly, rx, ry)
        for i in range(k):
            stack_x[sp, i] = rx[i]
            stack_y[sp, i] = ry[i]
            stack_x[sp + 1, i] = lx[i]
            stack_y[sp + 1, i] = ly[i]
        depth[sp] = dep + 1
        depth[sp + 1] = dep + 1
        sp += 2
    return n


@kernel
def flatten_bezier(xs, ys, tol, clip, out, n, lengths):
    """Append one Bezier's polyline (start point excluded); see flatten_path."""
    d = xs.shape[0] - 1
    if d == 1:
        if n >= out.shape[0]:
            return OVERFLOW
        out[n, 0] = xs[1]
        out[n, 1] = ys[1]
        return n + 1
    stack = np.empty((_STACK, 10))
    box = _box(clip)
    if d == 2:
        return flatten_quad(xs[0], ys[0], xs[1], ys[1], xs[2], ys[2], tol, box, stack, out, n,
                            lengths, np.zeros(0), (tol, 0.0, 0.0, 0.0))
    if d == 3:
        return flatten_cubic(xs[0], ys[0], xs[1], ys[1], xs[2], ys[2], xs[3], ys[3],
                             tol, box, stack, out, n, lengths, np.zeros(0), (tol, 0.0, 0.0, 0.0))
    return flatten_high_degree(xs, ys, tol, box, out, n, lengths)


@kernel
def _roots_in_unit(c0, c1, c2, cuts, k):
    """Append the roots in (0, 1) of the quadratic with Bernstein coefficients
    c0, c1, c2 to cuts[k:]; returns the new count."""
    a = c0 - 2.0 * c1 + c2
    b = 2.0 * (c1 - c0)
    c = c0
    if a == 0.0:
        if b != 0.0 and 0.0 < -c / b < 1.0:
            cuts[k] = -c / b
            k += 1
        return k
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return k
    root = math.sqrt(disc)
    q = -0.5 * (b + (root if b >= 0.0 else -root))  # the stable pair of roots
    for t in (q / a, c / q if q != 0.0 else -1.0):
        if 0.0 < t < 1.0:
            cuts[k] = t
            k += 1
    return k


@kernel
def split_cubic(x0, y0, x1, y1, x2, y2, x3, y3, tol, clip, stack, out, n, axes, cuts,
                lengths, shift, loose):
    """flatten_cubic, after cutting the cubic where a . B'(t) = 0 for each row
    a of ``axes`` (B'(t) is a quadratic: at most two cuts per row)."""
    k = 0
    for i in range(axes.shape[0]):
        ax, ay = axes[i, 0], axes[i, 1]
        k = _roots_in_unit(ax * (x1 - x0) + ay * (y1 - y0), ax * (x2 - x1) + ay * (y2 - y1),
                           ax * (x3 - x2) + ay * (y3 - y2), cuts, k)
    if k == 0:
        return flatten_cubic(x0, y0, x1, y1, x2, y2, x3, y3, tol, clip, stack, out, n, lengths,
                             shift, loose)
    cuts[:k].sort()
    done = 0.0
    for i in range(k + 1):
        t = cuts[i] if i < k else 1.0
        if t - done <= 1e-12:
            continue
        # Split off [done, t] of the original: (t - done) / (1 - done) of what is left.
        u = (t - done) / (1.0 - done) if i < k else 1.0
        abx, aby, px, py, mx, my, qx, qy, cdx, cdy = _de_casteljau(x0, y0, x1, y1, x2, y2,
                                                                   x3, y3, u)
        if i == k:
            mx, my = x3, y3
        n = flatten_cubic(x0, y0, abx, aby, px, py, mx, my, tol, clip, stack, out, n, lengths,
                          shift, loose)
        if n < 0:
            return n
        x0, y0, x1, y1, x2, y2 = mx, my, qx, qy, cdx, cdy
        done = t
    return n


@kernel(inline=True)
def _same_side(ax, ay, bx, by, px, py, qx, qy):
    """Whether P and Q lie on the same side of line AB (or on it)."""
    lx, ly = bx - ax, by - ay
    return (lx * (py - ay) - ly * (px - ax)) * (lx * (qy - ay) - ly * (qx - ax)) >= 0.0


@kernel(inline=True)
def _speed2(x0, y0, x1, y1, x2, y2, x3, y3, t):
    """|B'(t) / 3|^2 of a cubic."""
    u = 1.0 - t
    dx = u * u * (x1 - x0) + 2.0 * u * t * (x2 - x1) + t * t * (x3 - x2)
    dy = u * u * (y1 - y0) + 2.0 * u * t * (y2 - y1) + t * t * (y3 - y2)
    return dx * dx + dy * dy


#: Samples of the speed searched for a cusp's minimum (then refined).
CUSP_SAMPLES = 32


@kernel
def cusp_parameter(x0, y0, x1, y1, x2, y2, x3, y3):
    """t in (0, 1) where a cubic has a cusp as Skia's stroker finds one
    (SkFindCubicCusp: its control legs cross and its derivative nearly
    vanishes, |B'/3|^2 below 1e-8 of the summed squared legs), or -1.
    Skia draws a circle of the pen's radius there; so does bezraster."""
    if (x0 == x1 and y0 == y1) or (x2 == x3 and y2 == y3):
        return -1.0
    if (_same_side(x2, y2, x3, y3, x0, y0, x1, y1)
            or _same_side(x0, y0, x1, y1, x2, y2, x3, y3)):
        return -1.0
    precision = 1e-8 * ((x1 - x0) ** 2 + (y1 - y0) ** 2 + (x2 - x1) ** 2 + (y2 - y1) ** 2
                        + (x3 - x2) ** 2 + (y3 - y2) ** 2)
    prev = _speed2(x0, y0, x1, y1, x2, y2, x3, y3, 0.0)
    here = _speed2(x0, y0, x1, y1, x2, y2, x3, y3, 1.0 / CUSP_SAMPLES)
    for i in range(1, CUSP_SAMPLES):
        nxt = _speed2(x0, y0, x1, y1, x2, y2, x3, y3, (i + 1.0) / CUSP_SAMPLES)
        if here <= prev and here <= nxt:  # a minimum near t = i / n: golden section
            lo, hi = (i - 1.0) / CUSP_SAMPLES, (i + 1.0) / CUSP_SAMPLES
            for _ in range(48):
                a = lo + 0.381966 * (hi - lo)
                b = lo + 0.618034 * (hi - lo)
                if (_speed2(x0, y0, x1, y1, x2, y2, x3, y3, a)
                        < _speed2(x0, y0, x1, y1, x2, y2, x3, y3, b)):
                    hi = b
                else:
                    lo = a
            t = 0.5 * (lo + hi)
            if 0.0 < t < 1.0 and _speed2(x0, y0, x1, y1, x2, y2, x3, y3, t) < precision:
                return t
        prev, here = here, nxt
    return -1.0


@kernel
def _cusp_halves(x0, y0, x1, y1, x2, y2, x3, y3, t, tol, clip, stack, out, n, axes, cuts,
                 corner, lengths, shift, loose):
    """A cubic flattened in two halves split at its cusp t, the vertex at the
    cusp marked 2 in ``corner`` (kernels/stroke.py draws a dot there)."""
    abx, aby, px, py, mx, my, qx, qy, cdx, cdy = _de_casteljau(x0, y0, x1, y1, x2, y2, x3, y3,
                                                               t)
    n = split_cubic(x0, y0, abx, aby, px, py, mx, my, tol, clip, stack, out, n, axes, cuts,
                    lengths, shift, loose)
    if n < 0:
        return n
    corner[n - 1] = 2
    return split_cubic(mx, my, qx, qy, cdx, cdy, x3, y3, tol, clip, stack, out, n, axes, cuts,
                       lengths, shift, loose)


@kernel
def flatten_path(verbs, points, tol, clip, out, starts, corner, closed, tangent, axes,
                 lengths, shift, loose):
    """flatten_path_with, its work buffers made here."""
    return flatten_path_with(verbs, points, tol, clip, out, starts, corner, closed, tangent,
                             axes, lengths, shift, loose, np.empty((_STACK, 10)),
                             np.empty(2 * axes.shape[0] + 2))


@kernel
def flatten_path_with(verbs, points, tol, clip, out, starts, corner, closed, tangent, axes,
                      lengths, shift, loose, stack, cuts):
    """Flatten a whole path (verb codes of bezraster.path) into ``out``.

    Writes vertices into ``out`` (cap, 2) and contour start rows into
    ``starts`` (len(verbs) + 1): contour i is out[starts[i]:starts[i + 1]].
    Returns (vertex count, contour count), or (OVERFLOW, 0) when ``out`` is
    too small.  Contours are left open; filling closes them implicitly.

    For the stroker: ``corner`` (cap,) uint8, all zero on entry, gets 1 at
    every vertex that ends a path segment (where the user's join applies;
    the other vertices are interior to a flattened curve), and ``closed``
    (len(verbs) + 1,) gets 1 for each contour that ends with CLOSE.  With
    tangents wanted (strokes), a cubic with a cusp (cusp_parameter) is
    flattened in two halves and the vertex at the cusp gets 2.

    ``tangent`` (cap, 4), all zero on entry, or (0, 4) when not wanted: at
    the vertices where a curve starts or ends, the curve's true unit tangent
    there (columns 0-1: arriving, 2-3: leaving).  Caps and corner joins are
    built on these rather than on the first and last chords, which are off
    by half a chord's turn (0.3 px at the corners of a 12 px pen); zero
    means "the chord's own direction" (lines, and vertices inside curves).

    ``axes`` (k, 2), usually (0, 2): quadratics and cubics are first cut where
    a . B'(t) = 0 for a row a (see split_cubic), so that no chord straddles
    those directions (hairlines: where the device-space tangent is at 45
    degrees and the minor axis switches).

    ``lengths``: the arc lengths of culled pieces (module notes), or empty.

    ``shift`` (4,), all zero on entry, or (0,): fills only; the vertices
    inside curves and at smooth joins of two curves are moved, as their
    second chord is emitted, so that each chord keeps its piece's area
    ("Fills" in the module notes; _chord_shift's carry).

    ``stack`` (MAX_DEPTH + 2, 10) and ``cuts`` (2 len(axes) + 2,): work
    buffers (fills pass pooled ones: kernels/fill.py).
    """
    box = _box(clip)
    n_contours = 0
    n = 0
    p = 0
    cx = 0.0
    cy = 0.0
    cap = out.shape[0]
    want = tangent.shape[0] > 0
    compensate = shift.shape[0] > 0
    joined = False  # (compensating) the segment before ends smoothly into this one
    for iv in range(verbs.shape[0]):
        verb = verbs[iv]
        if verb == 0:  # MOVE
            cx = points[p, 0]
            cy = points[p, 1]
            p += 1
            if n >= cap:
                return OVERFLOW, 0
            starts[n_contours] = n
            closed[n_contours] = 0
            n_contours += 1
            out[n, 0] = cx
            out[n, 1] = cy
            corner[n] = 1
            n += 1
            if compensate:
                shift[3] = 0.0
            continue
        if verb == 255:  # CLOSE: filling closes contours anyway
            closed[n_contours - 1] = 1
            continue
        p0 = p
        n0 = n
        ends = 0.0
        smooth = False
        if compensate and (verb == 2 or verb == 3):
            # Which ends stay put: any but a smooth join of two curves.
            k = int(verb)
            after = verbs[iv + 1] if iv + 1 < verbs.shape[0] else 0
            smooth = (after == 2 or after == 3) and _same_direction(
                points[p + k - 2, 0], points[p + k - 2, 1], points[p + k - 1, 0],
                points[p + k - 1, 1], points[p + k, 0], points[p + k, 1])
            ends = (0.0 if joined else 1.0) + (0.0 if smooth else 2.0)
        joined = smooth
        if verb == 1:
            x, y = points[p, 0], points[p, 1]
            p += 1
            if n >= cap:
                return OVERFLOW, 0
            out[n, 0] = x
            out[n, 1] = y
            n += 1
        elif verb == 2 or verb == 3:
            if verb == 2:  # as its degree-elevated cubic (flatten_quad)
                qx, qy = points[p, 0], points[p, 1]
                x, y = points[p + 1, 0], points[p + 1, 1]
                x1, y1 = (cx + 2.0 * qx) / 3.0, (cy + 2.0 * qy) / 3.0
                x2, y2 = (2.0 * qx + x) / 3.0, (2.0 * qy + y) / 3.0
                p += 2
            else:
                x, y = points[p + 2, 0], points[p + 2, 1]
                x1, y1, x2, y2 = points[p, 0], points[p, 1], points[p + 1, 0], points[p + 1, 1]
                p += 3
            t = cusp_parameter(cx, cy, x1, y1, x2, y2, x, y) if want and verb == 3 else -1.0
            if t > 0.0:  # flatten the two halves; the cusp's vertex is marked 2
                n = _cusp_halves(cx, cy, x1, y1, x2, y2, x, y, t, tol, box, stack, out, n,
                                 axes, cuts, corner, lengths, shift, loose)
            elif axes.shape[0] == 0:
                # split_cubic would cut nowhere: flattening here directly
                # saves a call that increments and decrements the reference
                # counts of its eight arrays (a quarter of a glyph's flattening).
                n = _flatten_cubic(cx, cy, x1, y1, x2, y2, x, y, tol, box, stack, out, n,
                                   lengths, shift, (loose[0], loose[1], ends, loose[3]))
            else:
                n = split_cubic(cx, cy, x1, y1, x2, y2, x, y, tol, box, stack, out, n, axes,
                                cuts, lengths, shift, (loose[0], loose[1], ends, loose[3]))
        else:  # a Bezier of degree `verb` >= 4
            k = int(verb) + 1
            xs = np.empty(k)
            ys = np.empty(k)
            xs[0] = cx
            ys[0] = cy
            for i in range(1, k):
                xs[i] = points[p, 0]
                ys[i] = points[p, 1]
                p += 1
            x, y = xs[k - 1], ys[k - 1]
            n = flatten_high_degree(xs, ys, tol, box, out, n, lengths)
        if n < 0:
            return OVERFLOW, 0
        if want and verb >= 2:
            _end_tangents(cx, cy, points, p0, p - p0, tangent, n0, n)
        corner[n - 1] = 1
        if compensate:
            shift[3] = 1.0 if smooth else 0.0  # may the next chord move this vertex?
        cx = x
        cy = y
    starts[n_contours] = n
    return n, n_contours


@kernel
def _same_direction(px, py, ex, ey, nx, ny):
    """Whether P -> E and E -> N point the same way within SMOOTH_SINE: at
    a join of two curves, P the first's last control point, E its end, N
    the second's first control point.  (Numbers, not the point array: an
    array argument costs each call reference counting.)"""
    ax, ay = ex - px, ey - py
    bx, by = nx - ex, ny - ey
    cross = ax * by - ay * bx
    return (ax * bx + ay * by > 0.0
            and cross * cross <= SMOOTH_SINE ** 2 * (ax * ax + ay * ay) * (bx * bx + by * by))


#: Joins turning by less than this (sine) count as smooth for compensation.
SMOOTH_SINE = 0.02


@kernel
def _end_tangents(x0, y0, points, first, count, tangent, n0, n):
    """Record a curve's unit tangents: leaving its start (out[n0 - 1], the
    vertex that ends the previous segment) and arriving at its end
    (out[n - 1]).  A curve whose control points all coincide has none."""
    t0x, t0y = _end_tangent(x0, y0, points, first, count, False)
    if t0x == 0.0 and t0y == 0.0:
        return
    t1x, t1y = _end_tangent(x0, y0, points, first, count, True)
    tangent[n0 - 1, 2] = t0x
    tangent[n0 - 1, 3] = t0y
    tangent[n - 1, 0] = t1x
    tangent[n - 1, 1] = t1y


@kernel
def _end_tangent(x0, y0, points, first, count, reverse):
    """Unit tangent at the start of the curve (x0, y0), points[first:first +
    count] (reverse: at its end, pointing into the curve's end), or (0, 0)
    when every control point coincides."""
    if reverse:
        ex, ey = points[first + count - 1, 0], points[first + count - 1, 1]
        for k in range(count - 2, -2, -1):
            px = x0 if k < 0 else points[first + k, 0]
            py = y0 if k < 0 else points[first + k, 1]
            d = math.hypot(ex - px, ey - py)
            if d > 0.0:
                return (ex - px) / d, (ey - py) / d
        return 0.0, 0.0
    for k in range(count):
        d = math.hypot(points[first + k, 0] - x0, points[first + k, 1] - y0)
        if d > 0.0:
            return (points[first + k, 0] - x0) / d, (points[first + k, 1] - y0) / d
    return 0.0, 0.0


@kernel(inline=True)
def _vertex_tangent(verts, corner, tangent, a, b, closed, v, arriving):
    """A unit tangent estimate at vertex v of the polyline verts[a:b]: the
    curve's own (``tangent``) where known, the bisector of the two chords at
    a vertex inside a flattened curve (within O(turn^2) of the curve's),
    else the chord on the side asked for (a corner between lines)."""
    c = 0 if arriving else 2
    if tangent.shape[0] > 0 and (tangent[v, c] != 0.0 or tangent[v, c + 1] != 0.0):
        return tangent[v, c], tangent[v, c + 1]
    prev = v - 1 if v > a else (b - 1 if closed else -1)
    nxt = v + 1 if v < b - 1 else (a if closed else -1)
    ix = iy = ox = oy = 0.0
    if prev >= 0:
        ix, iy = verts[v, 0] - verts[prev, 0], verts[v, 1] - verts[prev, 1]
        li = math.sqrt(ix * ix + iy * iy)
        if li > 0.0:
            ix, iy = ix / li, iy / li
    if nxt >= 0:
        ox, oy = verts[nxt, 0] - verts[v, 0], verts[nxt, 1] - verts[v, 1]
        lo = math.sqrt(ox * ox + oy * oy)
        if lo > 0.0:
            ox, oy = ox / lo, oy / lo
    if corner[v] == 0 and prev >= 0 and nxt >= 0:
        ix, iy = ix + ox, iy + oy
    elif not arriving and nxt >= 0:
        ix, iy = ox, oy
    length = math.sqrt(ix * ix + iy * iy)
    if length == 0.0:
        return 0.0, 0.0
    return ix / length, iy / length


@kernel
def polyline_tangent(verts, corner, tangent, a, b, closed, i, j, t):
    """A unit tangent estimate of the curve at the point a fraction t along
    the chord from vertex i to vertex j of the polyline verts[a:b] (a dash
    end): the estimates at both vertices (_vertex_tangent) interpolated,
    which follows the curve's turn along the chord where the chord's own
    direction is off by up to half of it.  (0, 0) if nothing is known."""
    ux, uy = _vertex_tangent(verts, corner, tangent, a, b, closed, i, False)
    wx, wy = _vertex_tangent(verts, corner, tangent, a, b, closed, j, True)
    x = (1.0 - t) * ux + t * wx
    y = (1.0 - t) * uy + t * wy
    length = math.sqrt(x * x + y * y)
    if length == 0.0:
        return 0.0, 0.0
    return x / length, y / length


@kernel
def estimate_vertices(verbs, points, tol):
    """A buffer size for flatten_path: Wang counts, each capped at 4096.

    The cap matters only for huge curves, which culling cuts short; a
    buffer found too small is doubled by the caller.
    """
    total = 16
    p = 0
    cx = 0.0
    cy = 0.0
    for verb in verbs:
        if verb == 255:
            continue
        if verb == 0 or verb == 1:
            total += 1
        elif verb == 3:
            total += min(4096, _cubic_wang_count(cx, cy, points[p, 0], points[p, 1],
                                                 points[p + 1, 0], points[p + 1, 1],
                                                 points[p + 2, 0], points[p + 2, 1], tol))
        elif verb == 2:  # as its degree-elevated cubic (flatten_quad)
            qx, qy = points[p, 0], points[p, 1]
            ex, ey = points[p + 1, 0], points[p + 1, 1]
            total += min(4096, _cubic_wang_count(cx, cy, (cx + 2.0 * qx) / 3.0,
                                                 (cy + 2.0 * qy) / 3.0, (2.0 * qx + ex) / 3.0,
                                                 (2.0 * qy + ey) / 3.0, ex, ey, tol))
        else:
            total += 64 * int(verb)
        k = 1 if verb <= 1 else int(verb)
        p += k
        cx = points[p - 1, 0]
        cy = points[p - 1, 1]
    return total


@kernel(inline=True)
def flatten_path_measured(verbs, points, tol, clip, want_tangents, axes, measure,
                          max_vertices):
    """flatten_path into buffers sized by estimate_vertices, grown on demand,
    to at most ``max_vertices`` vertices (-1: no limit).

    Returns (vertices (n, 2), contour_starts (contours + 1,), corner (n,),
    closed (contours,), tangent (n, 4) or (0, 4) when not wanted, lengths
    (n,) or empty unless ``measure``, ok): as flatten_path fills them; ok
    is False, and nothing else meaningful, when the polylines would have
    over max_vertices.
    """
    starts = np.empty(verbs.shape[0] + 1, dtype=np.int64)
    closed = np.zeros(verbs.shape[0] + 1, dtype=np.uint8)
    size = estimate_vertices(verbs, points, tol) + 4 * axes.shape[0] * verbs.shape[0]
    while True:
        if max_vertices >= 0:
            size = min(size, max_vertices)
        out = np.empty((size, 2))
        corner = np.zeros(size, dtype=np.uint8)
        tangent = np.zeros((size if want_tangents else 0, 4))
        lengths = np.zeros(size if measure else 0)
        n, n_contours = flatten_path(verbs, points, tol, clip, out, starts, corner, closed,
                                     tangent, axes, lengths, np.zeros(0), (tol, 0.0, 0.0, 0.0))
        if n != OVERFLOW:
            return (out[:n], starts[:n_contours + 1], corner[:n], closed[:n_contours],
                    tangent[:n] if want_tangents else tangent, lengths[:n], True)
        if size == max_vertices:
            return (out[:0], starts[:1], corner[:0], closed[:0], tangent[:0], lengths[:0],
                    False)
        size *= 4


@kernel
def flatten_path_sized(verbs, points, tol, clip):
    """flatten_path into buffers of the right size: (vertices, contour_starts,
    corner, closed) as flatten_path fills them."""
    verts, starts, corner, closed, _, _, _ = flatten_path_measured(
        verbs, points, tol, clip, False, np.zeros((0, 2)), False, -1)
    return verts, starts, corner, closed


@kernel(inline=True)
def flatten_fill(verbs, points, tol, clip, compensate, loose):
    """The polygons to fill a path with: (vertices, contour_starts).  With
    ``compensate``, chords within ``tol`` of the curve moved to keep its
    area ("Fills" in the module notes); without, flatten_path_sized's."""
    starts = np.empty(verbs.shape[0] + 1, dtype=np.int64)
    # The arrays a fill does not use, and the shift carry, are views of one
    # allocation (a glyph's flattening made a dozen allocations).
    work = np.zeros((2, 4))
    shift = work[0] if compensate else work[1, :0]
    size = estimate_vertices(verbs, points, tol)
    while True:
        work[:] = 0.0
        out = np.empty((size, 2))
        flags = np.zeros(size + verbs.shape[0] + 1, dtype=np.uint8)  # corner, closed
        n, n_contours = flatten_path(verbs, points, tol, clip, out, starts, flags[:size],
                                     flags[size:], work[:0], out[:0], work[1, :0], shift,
                                     loose)
        if n != OVERFLOW:
            return out[:n], starts[:n_contours + 1]
        size *= 4


@kernel
def fill_flatten_into(verbs, points, tol, clip, out, starts, flags, work, stack):
    """fill_flatten into the caller's buffers (kernels/fill.py pools them
    across paths): vertices into ``out`` (cap, 2), contour starts into
    ``starts`` (at least len(verbs) + 1); ``flags`` (at least cap + len(verbs)
    + 1,) uint8 and ``work`` (3, 4) are work space, ``stack`` as for
    flatten_cubic.  Returns (vertex count, contour count), or (OVERFLOW, 0)
    when ``out`` is too small.  The same vertices as fill_flatten: only
    where they are written differs."""
    cap = out.shape[0]
    work[:2] = 0.0
    work[2, 0] = clip[0] - FILL_CULL_MARGIN
    work[2, 1] = clip[1] - FILL_CULL_MARGIN
    work[2, 2] = clip[2] + FILL_CULL_MARGIN
    work[2, 3] = clip[3] + FILL_CULL_MARGIN
    return flatten_path_with(verbs, points, tol, work[2], out, starts, flags[:cap],
                             flags[cap:cap + verbs.shape[0] + 1], work[:0], out[:0],
                             work[1, :0], work[0],
                             (FILL_SAGITTA * tol, FILL_AREA * tol, 0.0, 1.0), stack, work[1, :2])


#: Fills: a compensated chord away from fixed vertices may also be within
#: FILL_SAGITTA * tol of the curve with sagitta x length <= FILL_AREA * tol
#: (px^2), instead of within tol ("Fills" in the module notes; measured in
#: docs/measurements.md).
FILL_SAGITTA = 20.0
FILL_AREA = 4.0


#: Fills cull only pieces this far (px) beyond ``clip``.  A vertex next to
#: a culled piece stays put, where it moves when the piece is drawn, so a
#: canvas drawn as tiles (bezraster.tools.tiles: other clips) would differ
#: near the tiles' culls; a chord reaching FILL_CULL_MARGIN into the canvas
#: has sagitta <= FILL_AREA tol / FILL_CULL_MARGIN, so its moved end shifts
#: it by under 0.0002 px there at the default tolerance.
FILL_CULL_MARGIN = 128.0


@kernel(inline=True)
def fill_flatten(verbs, points, tol, clip):
    """flatten_fill as fills use it (kernels/fill.py): compensated, loosened."""
    box = np.array([clip[0] - FILL_CULL_MARGIN, clip[1] - FILL_CULL_MARGIN,
                    clip[2] + FILL_CULL_MARGIN, clip[3] + FILL_CULL_MARGIN])
    return flatten_fill(verbs, points, tol, box, True,
                        (FILL_SAGITTA * tol, FILL_AREA * tol, 0.0, 1.0))


@kernel
def hairline_axes(matrix):
    """The ``axes`` of flatten_path for a hairline drawn through ``matrix``
    (a, b, c, d, e, f): curves are cut where their device-space tangent
    (a x' + c y', b x' + d y') is at 45 degrees, X' = +-Y', so that every
    chord keeps one minor axis, as the curve does between the cuts
    (kernels/hairline.py)."""
    a, b, c, d = matrix[0], matrix[1], matrix[2], matrix[3]
    return np.array([[a - b, c - d], [a + b, c + d]])
