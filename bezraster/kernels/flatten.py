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

Depth is capped at MAX_DEPTH; at the cap the chord is emitted whatever its
error (reached only by pathological input, e.g. 1e300 coordinates).
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel

MAX_DEPTH = 48
_STACK = MAX_DEPTH + 2


@kernel
def _grow(out, n):
    """Return ``out`` with room for at least one more row (doubling)."""
    if n < out.shape[0]:
        return out
    bigger = np.empty((out.shape[0] * 2 + 16, 2))
    bigger[:n] = out[:n]
    return bigger


@kernel
def _emit(out, n, x, y):
    out = _grow(out, n)
    out[n, 0] = x
    out[n, 1] = y
    return out, n + 1


@kernel
def _outside(xs, ys, clip):
    """True when the points lie wholly on the far side of one clip edge."""
    return (xs.max() < clip[0] or ys.max() < clip[1]
            or xs.min() > clip[2] or ys.min() > clip[3])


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
def _chord_is_flat(xs, ys, tol):
    """The tight chord-distance bound for quadratics and cubics."""
    d = xs.shape[0] - 1
    if d == 1:
        return True
    if d == 2:
        ddx = xs[0] - 2.0 * xs[1] + xs[2]
        ddy = ys[0] - 2.0 * ys[1] + ys[2]
        return (ddx * ddx + ddy * ddy) <= 16.0 * tol * tol
    if d == 3:
        ux = 3.0 * xs[1] - 2.0 * xs[0] - xs[3]
        uy = 3.0 * ys[1] - 2.0 * ys[0] - ys[3]
        vx = 3.0 * xs[2] - xs[0] - 2.0 * xs[3]
        vy = 3.0 * ys[2] - ys[0] - 2.0 * ys[3]
        return (max(ux * ux, vx * vx) + max(uy * uy, vy * vy)) <= 16.0 * tol * tol
    return False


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
def flatten_bezier(xs, ys, tol, clip, out, n):
    """Append the polyline of one Bezier (start point excluded) to ``out``.

    ``xs``, ``ys``: control points (degree + 1 each), ``clip``: (xmin, ymin,
    xmax, ymax) beyond which pieces are culled to chords.  Returns the
    (possibly reallocated) ``out`` and the new row count.
    """
    k = xs.shape[0]
    stack_x = np.empty((_STACK, k))
    stack_y = np.empty((_STACK, k))
    depth = np.empty(_STACK, dtype=np.int64)
    stack_x[0] = xs
    stack_y[0] = ys
    depth[0] = 0
    sp = 1
    lx = np.empty(k)
    ly = np.empty(k)
    rx = np.empty(k)
    ry = np.empty(k)
    while sp > 0:
        sp -= 1
        px = stack_x[sp]
        py = stack_y[sp]
        dep = depth[sp]
        if dep >= MAX_DEPTH or _outside(px, py, clip) or _chord_is_flat(px, py, tol):
            out, n = _emit(out, n, px[k - 1], py[k - 1])
            continue
        count = _wang_count(px, py, tol)
        if count <= 1:
            out, n = _emit(out, n, px[k - 1], py[k - 1])
            continue
        t = (count // 2) / count
        _split(px, py, t, lx, ly, rx, ry)
        # Right half below the left so the left comes out first.
        stack_x[sp] = rx
        stack_y[sp] = ry
        depth[sp] = dep + 1
        stack_x[sp + 1] = lx
        stack_y[sp + 1] = ly
        depth[sp + 1] = dep + 1
        sp += 2
    return out, n


@kernel
def flatten_path(verbs, points, tol, clip):
    """Flatten a whole path (verb codes of bezraster.path) to polylines.

    Returns (vertices (n, 2), contour_starts): contour i is
    vertices[contour_starts[i]:contour_starts[i + 1]].  Contours are left
    open; filling closes them implicitly.
    """
    out = np.empty((points.shape[0] * 4 + 16, 2))
    starts = np.empty(verbs.shape[0] + 2, dtype=np.int64)
    n_contours = 0
    n = 0
    p = 0
    cx = 0.0
    cy = 0.0
    for verb in verbs:
        if verb == 0:  # MOVE
            cx = points[p, 0]
            cy = points[p, 1]
            p += 1
            starts[n_contours] = n
            n_contours += 1
            out, n = _emit(out, n, cx, cy)
        elif verb == 255:  # CLOSE: filling closes contours anyway
            continue
        else:  # a Bezier of degree `verb` (1 line, 2 quad, 3 cubic, ...)
            k = int(verb) + 1
            xs = np.empty(k)
            ys = np.empty(k)
            xs[0] = cx
            ys[0] = cy
            for i in range(1, k):
                xs[i] = points[p, 0]
                ys[i] = points[p, 1]
                p += 1
            if k == 2:
                out, n = _emit(out, n, xs[1], ys[1])
            else:
                out, n = flatten_bezier(xs, ys, tol, clip, out, n)
            cx = xs[k - 1]
            cy = ys[k - 1]
    starts[n_contours] = n
    return out[:n], starts[:n_contours + 1]
