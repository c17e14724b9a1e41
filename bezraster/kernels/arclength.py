"""Arc length of a Bezier piece, for dashes along culled curves.

Flattening emits a piece that lies wholly beyond one side of the canvas
(and the pen's reach) as its chord (kernels/flatten.py): exact for area,
but not for length, and every dash after it would move.  So a dashed
stroke's culled pieces are measured instead, without subdividing them to
pixel precision: a piece 1e12 px long costs the same as one 10 px long.

The length is the integral of the speed |B'(t)|, by adaptive 8-point
Gauss-Legendre quadrature: an interval whose estimate agrees with the sum
over its halves within its share (by width) of the tolerance is accepted.
The speed has a kink where B'(t) = 0 (a cusp), and a kink just inside an
interval's end hides alike from the interval's rule and its halves', so the
piece is first cut where |B'|^2 is stationary, the roots of B' . B'' (sign
changes over BREAK_SAMPLES samples, refined by bisection): every kink is
then on a cut.  Work is bounded: at most MAX_PANELS intervals a piece;
below the tolerance, rounding (a relative 1e-15 of the length) is the
floor.  A piece whose control polygon is within the tolerance of its chord
needs no quadrature: its length lies between the two.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import kernel

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)

#: Samples of B' . B'' searched for sign changes (stationary speed).
BREAK_SAMPLES = 32

#: Most quadrature intervals for one piece.
MAX_PANELS = 4096

#: Agreement below this fraction of the length is rounding, not error.
RELATIVE_FLOOR = 1e-15


@kernel
def _derivative(xs, ys):
    """Control points of the hodograph B' (degree d - 1)."""
    d = xs.shape[0] - 1
    hx = np.empty(max(d, 1))
    hy = np.empty(max(d, 1))
    for i in range(d):
        hx[i] = d * (xs[i + 1] - xs[i])
        hy[i] = d * (ys[i + 1] - ys[i])
    if d == 0:
        hx[0] = hy[0] = 0.0
    return hx, hy


@kernel
def _at(cx, cy, t, wx, wy):
    """The Bezier with control points (cx, cy) at t (de Casteljau in w)."""
    k = cx.shape[0]
    for i in range(k):
        wx[i] = cx[i]
        wy[i] = cy[i]
    for level in range(k - 1, 0, -1):
        for i in range(level):
            wx[i] += t * (wx[i + 1] - wx[i])
            wy[i] += t * (wy[i + 1] - wy[i])
    return wx[0], wy[0]


@kernel
def _gauss(hx, hy, a, b, wx, wy):
    """8-point Gauss-Legendre estimate of the length over [a, b]."""
    half = 0.5 * (b - a)
    mid = 0.5 * (a + b)
    total = 0.0
    for k in range(_GL_X.shape[0]):
        vx, vy = _at(hx, hy, mid + half * _GL_X[k], wx, wy)
        total += _GL_W[k] * math.hypot(vx, vy)
    return half * total


@kernel
def _slope(hx, hy, gx, gy, t, wx, wy):
    """d/dt |B'|^2 / 2 = B'(t) . B''(t)."""
    vx, vy = _at(hx, hy, t, wx, wy)
    ax, ay = _at(gx, gy, t, wx, wy)
    return vx * ax + vy * ay


@kernel
def _breaks(hx, hy, wx, wy, cuts):
    """0, the parameters in (0, 1) where the speed is stationary, and 1, in
    cuts[:count]; returns count."""
    gx, gy = _derivative(hx, hy)
    cuts[0] = 0.0
    count = 1
    t0 = 0.0
    s0 = _slope(hx, hy, gx, gy, t0, wx, wy)
    for k in range(1, BREAK_SAMPLES + 1):
        t1 = k / BREAK_SAMPLES
        s1 = _slope(hx, hy, gx, gy, t1, wx, wy)
        if s1 == 0.0 and k < BREAK_SAMPLES:
            cuts[count] = t1
            count += 1
        elif s0 < 0.0 < s1 or s1 < 0.0 < s0:
            lo, hi, slo = t0, t1, s0
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                sm = _slope(hx, hy, gx, gy, mid, wx, wy)
                if (sm < 0.0) == (slo < 0.0):
                    lo, slo = mid, sm
                else:
                    hi = mid
            cuts[count] = 0.5 * (lo + hi)
            count += 1
        t0, s0 = t1, s1
    cuts[count] = 1.0
    return count + 1


@kernel
def bezier_length(xs, ys, tol):
    """Arc length of the Bezier with control points (xs, ys), within about
    ``tol`` (absolute) or rounding."""
    k = xs.shape[0]
    chord = math.hypot(xs[k - 1] - xs[0], ys[k - 1] - ys[0])
    poly = 0.0
    for i in range(1, k):
        poly += math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1])
    if poly - chord <= 2.0 * tol:
        return 0.5 * (poly + chord)
    hx, hy = _derivative(xs, ys)
    wx = np.empty(k)
    wy = np.empty(k)
    cuts = np.empty(BREAK_SAMPLES + 2)
    n_cuts = _breaks(hx, hy, wx, wy, cuts)
    stack = np.empty((MAX_PANELS, 3))
    sp = 0
    for c in range(n_cuts - 1, 0, -1):
        stack[sp, 0] = cuts[c - 1]
        stack[sp, 1] = cuts[c]
        stack[sp, 2] = _gauss(hx, hy, cuts[c - 1], cuts[c], wx, wy)
        sp += 1
    total = 0.0
    panels = sp
    while sp > 0:
        sp -= 1
        a, b, whole = stack[sp, 0], stack[sp, 1], stack[sp, 2]
        m = 0.5 * (a + b)
        left = _gauss(hx, hy, a, m, wx, wy)
        right = _gauss(hx, hy, m, b, wx, wy)
        fine = left + right
        if (abs(fine - whole) <= max(tol * (b - a), RELATIVE_FLOOR * poly)
                or panels + 2 > MAX_PANELS or m == a or m == b):
            total += fine
            continue
        stack[sp, 0], stack[sp, 1], stack[sp, 2] = m, b, right
        stack[sp + 1, 0], stack[sp + 1, 1], stack[sp + 1, 2] = a, m, left
        sp += 2
        panels += 2
    return total
