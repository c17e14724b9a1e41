"""Bezier curves of any degree >= 1: evaluation, derivatives, splitting,
power-basis coefficients, tight bounds, convex hull, arc length.

A curve of degree n with control points P_0..P_n is

    B(t) = sum_i P_i b_{i,n}(t),   b_{i,n}(t) = C(n, i) t^i (1 - t)^(n - i),

for t in [0, 1].  Evaluation uses de Casteljau's algorithm (repeated linear
interpolation, written (1 - t) a + t b so that t = 0 and t = 1 give the end
points exactly): every step is a convex combination for t in [0, 1], so
rounding errors never grow beyond the size of the control points.

Everything here is ordinary numpy; the hot path of rendering (flattening) is
a numba kernel in bezraster.flatten, which ``Bezier.flatten`` calls.
"""

from __future__ import annotations

import math
from math import comb

import numpy as np

from . import checks

__all__ = ["Bezier", "bernstein_basis"]

# 16-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 31,
# and the speed |B'(t)| is smooth (analytic) wherever it is not zero.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
# Arc-length subdivision stops at this depth, or with this many intervals
# still open, whatever the error estimate (2^-60 is below the spacing of
# doubles near t = 1; the interval cap keeps a tolerance below the rounding
# noise from doubling the work at every level).  Tolerances are floored at
# _MIN_LENGTH_TOLERANCE, about where rounding noise of the sums begins.
_MAX_LENGTH_DEPTH = 60
_MAX_OPEN_INTERVALS = 4096
_MIN_LENGTH_TOLERANCE = 1e-15


def bernstein_basis(degree: int, ts) -> np.ndarray:
    """Bernstein basis values, shape (len(ts), degree + 1).

    Row k holds b_{i,degree}(ts[k]) for i = 0..degree.  On [0, 1] every
    value is >= 0 and each row sums to 1 (binomial theorem:
    (t + (1 - t))^n = 1).
    """
    if degree < 0:
        raise ValueError(f"bernstein_basis: degree={degree} must be >= 0")
    t = np.asarray(ts, dtype=np.float64).reshape(-1, 1)
    i = np.arange(degree + 1)
    binom = np.array([comb(degree, k) for k in i], dtype=np.float64)
    return binom * t ** i * (1.0 - t) ** (degree - i)


def _as_control_points(points, where: str) -> np.ndarray:
    """Validated read-only float64 copy of ``points`` with shape (k >= 2, 2)."""
    try:
        raw = np.asarray(points)
    except ValueError:  # ragged nesting
        raise ValueError(f"{where}: control points must have shape (k, 2)") from None
    if raw.dtype.kind not in "biuf":  # None would become nan, "1" would parse
        raise TypeError(f"{where}: control points must be numbers (x, y), got dtype {raw.dtype}")
    arr = np.array(raw, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{where}: control points must have shape (k, 2), got {arr.shape}")
    if arr.shape[0] < 2:
        raise ValueError(f"{where}: a Bezier needs at least 2 control points, got {arr.shape[0]}")
    bad = ~np.isfinite(arr)
    if bad.any():
        i, j = (int(v) for v in np.argwhere(bad)[0])
        raise ValueError(f"{where}: control point {i} {'xy'[j]}={float(arr[i, j])!r} is not finite")
    arr.flags.writeable = False
    return arr


def _number(value, name: str, where: str, positive: bool = False) -> float:
    """``value`` as a finite float (> 0 if ``positive``) by the checks policy:
    bools and strings are refused with a TypeError, like everywhere else."""
    return checks.number(value, name, where, low=0.0 if positive else None, low_open=positive,
                         rule="a positive finite number" if positive else None)


def _de_casteljau(ctrl: np.ndarray, ts: np.ndarray) -> np.ndarray:
    """Points B(ts) of the curve with control points ``ctrl``, shape (n, 2)."""
    t = ts.reshape(-1, 1, 1)
    work = np.broadcast_to(ctrl, (t.shape[0],) + ctrl.shape)
    while work.shape[1] > 1:
        work = (1.0 - t) * work[:, :-1] + t * work[:, 1:]
    return work[:, 0]


# Roots of a polynomial in [0, 1], used for the derivative roots of bounds().
#
# Why derivative roots give tight bounds: x(t) is a polynomial, continuous on
# the closed interval [0, 1], so its extremes are attained at an end (t = 0
# or 1) or at an interior critical point where x'(t) = 0.  Evaluating the
# curve at those few parameters gives the exact extremes (up to rounding),
# unlike the control-point box, which only bounds them.  A spurious candidate
# in [0, 1] is harmless (it is a point of the curve), a missed root is not,
# so the root finders below err on the side of including.

def quadratic_roots(a: float, b: float, c: float) -> list[float]:
    """Real roots of a t^2 + b t + c, stable also when a is tiny or zero.

    The textbook (-b +- sqrt(disc)) / 2a cancels catastrophically for one
    root when b^2 >> 4ac.  With q = -(b + sign(b) sqrt(disc)) / 2 the roots
    are q / a and c / q (Vieta: their product is c / a); c / q stays exact
    as a -> 0, where it tends to the linear root -c / b.  A slightly negative
    discriminant (rounding at a double root) is treated as zero.
    """
    disc = max(b * b - 4.0 * a * c, 0.0)
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
    roots = []
    if a != 0.0:
        roots.append(q / a)
    if q != 0.0:
        roots.append(c / q)
    elif a != 0.0:  # b = c = 0: double root at 0
        roots.append(0.0)
    return roots


def _roots_in_unit_interval(power: np.ndarray) -> list[float]:
    """Real roots in [0, 1] of the polynomial with power coefficients ``power``
    (lowest first); roots of a polynomial that is identically 0 are none."""
    pol = np.polynomial.polynomial
    power = np.asarray(power, dtype=np.float64)
    big = np.abs(power) > 1e-14 * np.abs(power).max(initial=0.0)
    # High coefficients that vanish to rounding only move roots far outside
    # [0, 1]; dropping them keeps polyroots' companion matrix finite.
    trimmed = power[: np.nonzero(big)[0][-1] + 1] if big.any() else power[:1]
    if len(trimmed) == 2:
        roots = [-trimmed[0] / trimmed[1]]
    elif len(trimmed) == 3:
        roots = quadratic_roots(trimmed[2], trimmed[1], trimmed[0])
    elif len(trimmed) > 3:
        # Companion-matrix eigenvalues, nearly real ones too, each kept both
        # as found and after Newton polishing on the full polynomial (Newton
        # may wander off near a double root; a spurious candidate is harmless).
        found = pol.polyroots(trimmed)
        roots, dpow = [], pol.polyder(power)
        for t in found[np.abs(found.imag) <= 1e-6].real:
            roots.append(t)
            with np.errstate(all="ignore"):
                for _ in range(4):
                    t = t - pol.polyval(t, power) / pol.polyval(t, dpow)
            roots.append(t)
    else:
        return []  # a constant (possibly 0): no roots worth having
    eps = 1e-12
    return [min(max(float(r), 0.0), 1.0) for r in roots if -eps <= r <= 1.0 + eps]


# Power basis <-> Bernstein basis.
#
# Bernstein -> power: the j-th derivative of B at 0 is n!/(n-j)! D^j P_0,
# where D^j P_0 = sum_i (-1)^(j-i) C(j, i) P_i is the j-th forward difference
# of the control points.  Taylor's theorem at t = 0 then gives
#     B(t) = sum_j a_j t^j,   a_j = C(n, j) D^j P_0.
# For a cubic: a_1 = 3 (P1 - P0) = c, a_2 = 3 (P0 - 2 P1 + P2)
# = 3 (P2 - P1) - c = b, a_3 = P3 - 3 P2 + 3 P1 - P0 = P3 - P0 - c - b = a,
# exactly PostScript's x(t) = ax t^3 + bx t^2 + cx t + x0.
#
# Power -> Bernstein: the identity t^j = sum_{i >= j} C(i, j) / C(n, j) b_{i,n}(t)
# (expand t^j = t^j (t + 1 - t)^(n-j)) gives
#     P_i = sum_{j <= i} C(i, j) / C(n, j) a_j.
# For a cubic: P1 = x0 + c/3, P2 = x0 + 2c/3 + b/3 = P1 + (c + b)/3,
# P3 = x0 + c + b + a, PostScript's inverse formulas.

def _power_coefficients(ctrl: np.ndarray) -> np.ndarray:
    n = ctrl.shape[0] - 1
    out = np.empty_like(ctrl, dtype=np.float64)
    diff = np.array(ctrl, dtype=np.float64)
    for j in range(n + 1):
        out[j] = comb(n, j) * diff[0]
        diff = diff[1:] - diff[:-1]
    return out


def _bernstein_from_power(coeffs: np.ndarray) -> np.ndarray:
    n = coeffs.shape[0] - 1
    change = np.array([[comb(i, j) / comb(n, j) if j <= i else 0.0
                        for j in range(n + 1)] for i in range(n + 1)])
    return change @ coeffs


class Bezier:
    """An immutable Bezier curve of degree >= 1 in the plane.

    ``Bezier(points)``: ``points`` is a sequence of at least two (x, y)
    pairs, all finite; a read-only float64 copy is kept.  Degenerate curves
    (coincident or collinear points) are allowed.
    """

    __slots__ = ("_points", "_hodograph", "_speed_breaks")

    def __init__(self, points):
        self._points = _as_control_points(points, "Bezier")
        self._hodograph = None
        self._speed_breaks = None

    @property
    def degree(self) -> int:
        return self._points.shape[0] - 1

    @property
    def control_points(self) -> np.ndarray:
        """Control points, read-only float64 array of shape (degree + 1, 2)."""
        return self._points

    def __repr__(self) -> str:
        pts = ", ".join(f"({x:g}, {y:g})" for x, y in self._points)
        return f"Bezier([{pts}])"

    def point(self, t: float) -> tuple[float, float]:
        """B(t) as a tuple of floats (t outside [0, 1] extrapolates)."""
        x, y = _de_casteljau(self._points, np.array([_number(t, "t", "Bezier.point")]))[0]
        return float(x), float(y)

    def points(self, ts) -> np.ndarray:
        """B(t) for every t of ``ts``, shape (len(ts), 2), by de Casteljau."""
        t = np.asarray(ts, dtype=np.float64).reshape(-1)
        if not np.isfinite(t).all():
            raise ValueError("Bezier.points: every t must be finite")
        return _de_casteljau(self._points, t)

    def derivative(self) -> Bezier:
        """The hodograph B'(t), control points n (P_{i+1} - P_i).

        Degree 0 curves do not exist here, so the derivative of a line (a
        constant vector v) is returned as the degree-1 curve [v, v].
        """
        p = self._points
        d = self.degree * (p[1:] - p[:-1])
        return Bezier(d if len(d) > 1 else np.vstack([d, d]))

    def _speed(self, ts: np.ndarray) -> np.ndarray:
        if self._hodograph is None:
            self._hodograph = self.degree * (self._points[1:] - self._points[:-1])
        v = _de_casteljau(self._hodograph, ts)
        return np.hypot(v[:, 0], v[:, 1])

    def _breaks(self) -> list[float]:
        """Parameters in (0, 1) where the speed |B'| is stationary.

        The speed has a kink (like |t - t_c|) where B'(t_c) = 0: a cusp, or a
        turn-back of a curve with collinear points.  Quadrature must not
        straddle it: a kink just inside an interval's end, beyond the
        outermost node, is missed alike by the interval's rule and by its
        halves', so their agreement would hide the error.  Zeros of |B'| are
        minima of |B'|^2, hence roots of d/dt |B'|^2 = 2 B'.B''; splitting
        there puts every kink on an interval boundary.
        """
        if self._speed_breaks is None:
            h = _power_coefficients(self.degree * np.diff(self._points, axis=0))
            pol = np.polynomial.polynomial
            g = pol.polyadd(pol.polymul(h[:, 0], pol.polyder(h[:, 0])),
                            pol.polymul(h[:, 1], pol.polyder(h[:, 1])))
            self._speed_breaks = sorted(set(_roots_in_unit_interval(g)) - {0.0, 1.0})
        return self._speed_breaks

    def split(self, t: float) -> tuple[Bezier, Bezier]:
        """Split at t in [0, 1] into the curves on [0, t] and [t, 1].

        de Casteljau: the first point of each interpolation level is a
        control point of the left piece, the last one of the right piece.
        """
        t = _number(t, "t", "Bezier.split")
        if not 0.0 <= t <= 1.0:
            raise ValueError(f"Bezier.split: t={t!r} must be in [0, 1]")
        work = self._points
        left, right = [work[0]], [work[-1]]
        while len(work) > 1:
            work = (1.0 - t) * work[:-1] + t * work[1:]
            left.append(work[0])
            right.append(work[-1])
        return Bezier(left), Bezier(right[::-1])

    def reversed(self) -> Bezier:
        """The same curve traversed from its last point to its first."""
        return Bezier(self._points[::-1])

    def elevate(self) -> Bezier:
        """The same curve as degree n + 1: Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i."""
        p, n = self._points, self.degree
        a = (np.arange(1, n + 1) / (n + 1)).reshape(-1, 1)
        return Bezier(np.vstack([p[:1], a * p[:-1] + (1.0 - a) * p[1:], p[-1:]]))

    def coefficients(self) -> np.ndarray:
        """Power-basis coefficients, lowest first, shape (degree + 1, 2).

        For a cubic the rows are (x0, y0), (cx, cy), (bx, by), (ax, ay):
        x(t) = ax t^3 + bx t^2 + cx t + x0 (PostScript's form).
        """
        return _power_coefficients(self._points)

    @classmethod
    def from_coefficients(cls, coeffs) -> Bezier:
        """The curve whose power-basis coefficients (lowest first) are ``coeffs``."""
        return cls(_bernstein_from_power(_as_control_points(coeffs, "Bezier.from_coefficients")))

    def bounds(self) -> tuple[float, float, float, float]:
        """Tight (xmin, ymin, xmax, ymax): the curve at ends and derivative roots."""
        # The parameters of the extremes do not change under scaling, so the
        # roots are found for control points scaled to unit size: tiny
        # (subnormal) or huge coordinates would under- or overflow in the
        # quadratic formula and lose a root.
        scale = np.abs(self._points).max(axis=0)
        scale[scale == 0.0] = 1.0
        unit = self._points / scale
        hodo = self.degree * (unit[1:] - unit[:-1])
        ts = [0.0, 1.0]
        if len(hodo) > 1:  # a line's derivative is constant: no interior extremes
            power = _power_coefficients(hodo)
            for axis in (0, 1):
                ts.extend(_roots_in_unit_interval(power[:, axis]))
        pts = _de_casteljau(self._points, np.array(ts))
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def convex_hull(self) -> np.ndarray:
        """Convex hull of the control points, counter-clockwise, shape (k, 2).

        Andrew's monotone chain.  Points on a hull edge are left out, and the
        first vertex is not repeated.  Degenerate input gives a degenerate
        hull: collinear points give their 2 extreme points, coincident points
        give 1 point.  The curve lies in this hull (the Bernstein weights are
        non-negative and sum to 1).
        """
        pts = np.unique(self._points, axis=0)  # sorted by x, then y
        if len(pts) <= 2:
            return pts.copy()

        def cross(o, a, b):
            return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

        def chain(seq):
            out = []
            for p in seq:
                while len(out) >= 2 and cross(out[-2], out[-1], p) <= 0.0:
                    out.pop()
                out.append(p)
            return out

        lower, upper = chain(pts), chain(pts[::-1])
        return np.array(lower[:-1] + upper[:-1])

    def _arc_length(self, t0: float, t1: float, tolerance: float) -> float:
        """Signed integral of |B'(t)| from t0 to t1, adaptive Gauss-Legendre.

        [t0, t1] is first cut at the stationary points of the speed (see
        _breaks).  Each interval's 16-point estimate is then compared with the
        sum over its halves and accepted (the finer value) when they differ
        by less than the interval's share, by width, of tolerance * L_poly;
        the control polygon's length L_poly bounds the arc length from above.
        Smooth stretches converge at once; only intervals next to a near-cusp
        (where the speed dips close to 0) are halved again and again.
        """
        if t0 == t1:
            return 0.0
        sign = 1.0 if t1 > t0 else -1.0
        a0, b0 = min(t0, t1), max(t0, t1)
        poly = float(np.hypot(*np.diff(self._points, axis=0).T).sum())
        if poly == 0.0:
            return 0.0
        # allowed error per unit of t
        budget = max(tolerance, _MIN_LENGTH_TOLERANCE) * poly / (b0 - a0)

        def gauss(a, b):
            half = 0.5 * (b - a)
            nodes = (half[:, None] * _GL_X + (0.5 * (a + b))[:, None]).ravel()
            speed = self._speed(nodes).reshape(len(a), -1)
            return half * (speed @ _GL_W)

        cuts = [a0] + [t for t in self._breaks() if a0 < t < b0] + [b0]
        a, b = np.array(cuts[:-1]), np.array(cuts[1:])
        whole = gauss(a, b)
        pieces = []
        for depth in range(_MAX_LENGTH_DEPTH + 1):
            m = 0.5 * (a + b)
            left, right = gauss(a, m), gauss(m, b)
            fine = left + right
            done = np.abs(fine - whole) <= budget * (b - a)
            if depth == _MAX_LENGTH_DEPTH or len(a) > _MAX_OPEN_INTERVALS:
                done[:] = True
            pieces.extend(fine[done].tolist())
            more = ~done
            if not more.any():
                break
            a = np.concatenate([a[more], m[more]])
            b = np.concatenate([m[more], b[more]])
            whole = np.concatenate([left[more], right[more]])
        return sign * math.fsum(pieces)

    def length(self, tolerance: float = 1e-12) -> float:
        """Arc length, with error estimate below ``tolerance`` relative to the
        control polygon's length (about 1e-12 relative by default)."""
        return self._arc_length(0.0, 1.0, _number(tolerance, "tolerance", "Bezier.length", True))

    def t_at_length(self, s: float, tolerance: float = 1e-12) -> float:
        """The parameter t at which the arc length from B(0) equals ``s``.

        ``s`` must be in [0, length()] (a relative slack of 1e-9 is clamped,
        so that ``t_at_length(length())`` works); otherwise ValueError.
        Newton's method on s(t) - s, whose derivative is the speed, kept
        inside a shrinking bracket by bisection (the speed may be 0 at a
        cusp); each step integrates only from the previous t to the next.
        """
        tolerance = _number(tolerance, "tolerance", "Bezier.t_at_length", True)
        s = _number(s, "s", "Bezier.t_at_length")
        total = self.length(tolerance)
        slack = 1e-9 * total
        if s < -slack or s > total + slack:
            raise ValueError(f"Bezier.t_at_length: s={s!r} is outside [0, {total!r}]")
        if s <= 0.0 or total == 0.0:
            return 0.0
        if s >= total:
            return 1.0
        lo, hi = 0.0, 1.0
        t = s / total
        s_t = self._arc_length(0.0, t, tolerance)
        for _ in range(200):
            err = s_t - s
            if abs(err) <= tolerance * total:
                break
            if err < 0.0:
                lo = t
            else:
                hi = t
            speed = float(self._speed(np.array([t]))[0])
            t_new = t - err / speed if speed > 0.0 else math.nan
            if not lo < t_new < hi:
                t_new = 0.5 * (lo + hi)
            if t_new == t or hi - lo <= 1e-16:
                break
            s_t += self._arc_length(t, t_new, tolerance)
            t = t_new
        return t

    def flatten(self, tolerance: float | None = None) -> np.ndarray:
        """Polyline (n, 2) within ``tolerance`` of the curve, from its first to
        its last control point (bezraster.flatten.flatten_curve; None: that
        module's DEFAULT_TOLERANCE)."""
        from .flatten import flatten_curve  # lazy: geometry needs no kernels at import

        return flatten_curve(self._points, tolerance)

