"""CSS-style timing functions: ``cubic-bezier(x1, y1, x2, y2)`` and the named
curves (``ease``, ``ease-in``, ...).

A timing curve is the cubic Bezier with control points (0, 0), (x1, y1),
(x2, y2), (1, 1).  Its x coordinate is time, its y coordinate is progress:
to evaluate progress(time) we solve x(t) = time for the curve parameter t and
return y(t).

Power basis.  With u = 1 - t,

    x(t) = 3 u^2 t x1 + 3 u t^2 x2 + t^3
         = a t^3 + b t^2 + c t,   a = 1 + 3 x1 - 3 x2,  b = 3 x2 - 6 x1,  c = 3 x1,

    x'(t) = 3 a t^2 + 2 b t + c.

Why x is monotone for x1, x2 in [0, 1].  Regroup the derivative by x1, x2:

    x'(t) / 3 = x1 (1 - t)(1 - 3t) + x2 t (2 - 3t) + t^2.

This is bilinear in (x1, x2), so on the square [0, 1]^2 it is a convex
combination of its values at the four corners, which are all >= 0 on [0, 1]:

    (0, 0): t^2            (1, 0): (1 - 2t)^2
    (0, 1): 2 t (1 - t)    (1, 1): (1 - t)^2

so x'(t) >= 0, and it vanishes only at isolated points (a non-zero
polynomial), hence x is strictly increasing: every time in [0, 1] has exactly
one t.  With x1 or x2 outside [0, 1] some time can have several t (a loop
in time), which is why CSS refuses such curves and so do we.

Solving.  Newton's method from t = time (exact for the linear curve), kept
inside a bracket [lo, hi] that always contains the root (x is increasing, so
the sign of x(t) - time says on which side t lies).  A Newton step that
leaves the bracket, or meets a zero derivative, is replaced by bisection, so
the iteration always converges; Newton makes it quadratic where x' != 0 at
the root.  It stops when the step, or the bracket, is below 1e-15.

Accuracy.  Where x' is small at the root, t is ill-conditioned: an error e
in the computed x(t) - time moves t by e / x'(t), or by (e / 4)^(1/3) at the
corner x1 = 1, x2 = 0, where x - 1/2 = 4 (t - 1/2)^3 has a triple root.  With
plain doubles (e ~ 1e-16) that is a 3e-7 error in t for times within 1e-15
of 1/2.  So the residual x(t) - time is computed in double-double
arithmetic (e ~ 1e-32, coefficients a, b, c included), which gives about
1e-11 even there and about 1e-15 elsewhere; only the Newton derivative is
plain double, since it only chooses the next point, not which side of the
root a point is on.

Times outside [0, 1] are clamped to [0, 1] (so progress is y(0) = 0 before
and y(1) = 1 after).  CSS Easing Level 1 instead extends the curve along its
end tangents outside [0, 1]; we do not, since an animation's time never
leaves its interval here.  A NaN time is refused (ValueError).
"""

from __future__ import annotations

import math
import numbers
from typing import Callable

import numpy as np

__all__ = ["cubic_bezier", "solve_t", "named", "NAMED", "TimingFunction"]

# CSS named easing keywords and their cubic-bezier control points (x1, y1, x2, y2).
NAMED: dict[str, tuple[float, float, float, float]] = {
    "linear": (0.0, 0.0, 1.0, 1.0),
    "ease": (0.25, 0.1, 0.25, 1.0),
    "ease-in": (0.42, 0.0, 1.0, 1.0),
    "ease-out": (0.0, 0.0, 0.58, 1.0),
    "ease-in-out": (0.42, 0.0, 0.58, 1.0),
}

# Newton + bisection stop when the step or the bracket is this small; 200
# iterations bound the worst case (bisection alone needs about 50, Newton at
# the triple root of the x1 = 1, x2 = 0 corner converges linearly by 2/3).
_T_TOLERANCE = 1e-15
_MAX_ITERATIONS = 200


def _check_number(where: str, name: str, value, unit: bool) -> float:
    """``value`` as a float; finite, and in [0, 1] when ``unit``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{where}: {name}={value!r} must be a real number")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{where}: {name}={v!r} is not finite")
    if unit and not 0.0 <= v <= 1.0:
        raise ValueError(f"{where}: {name}={v!r} must be in [0, 1] (CSS refuses it)")
    return v


def _as_times(where: str, time) -> np.ndarray:
    """``time`` as a float64 array clamped to [0, 1]; NaN refused."""
    raw = np.asarray(time)
    if raw.dtype.kind not in "biuf":
        raise TypeError(f"{where}: time must be a real number or array of them")
    arr = raw.astype(np.float64)
    if np.isnan(arr).any():
        raise ValueError(f"{where}: time=nan is not a number")
    return np.clip(arr, 0.0, 1.0)


# Double-double arithmetic (pairs hi + lo, |lo| <= ulp(hi) / 2) for the
# residual x(t) - time only: error-free transformations of Knuth (two_sum) and
# Dekker (two_prod, by splitting each factor into 26-bit halves; numpy has no
# fused multiply-add).  Values here are below 100, far from overflow.
_SPLIT = 134217729.0  # 2^27 + 1


def _two_sum(a, b):
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def _split(a):
    c = _SPLIT * a
    hi = c - (c - a)
    return hi, a - hi


def _two_prod(a, b):
    p = a * b
    ah, al = _split(a)
    bh, bl = _split(b)
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _dd_add(x, y):
    s, e = _two_sum(x[0], y[0])
    return _two_sum(s, e + (x[1] + y[1]))


def _dd_mul(x, d):
    """Double-double x times double d."""
    p, e = _two_prod(x[0], d)
    return _two_sum(p, e + x[1] * d)


def _dd_coefficients(x1: float, x2: float):
    """Power-basis a, b, c of x(t) as double-doubles, exact to about 1e-32."""
    c = _two_prod(3.0, x1)
    b = _dd_add(_two_prod(3.0, x2), _two_prod(-6.0, x1))
    a = _dd_add(_dd_add((1.0, 0.0), c), _two_prod(-3.0, x2))
    return a, b, c


def _residual(coeffs, t: np.ndarray, time: np.ndarray) -> np.ndarray:
    """x(t) - time by Horner in double-double, rounded to double at the end."""
    a, b, c = coeffs
    r = _dd_add(_dd_mul(a, t), b)
    r = _dd_add(_dd_mul(r, t), c)
    r = _dd_add(_dd_mul(r, t), (-time, np.zeros_like(time)))
    return r[0] + r[1]


def _solve_array(x1: float, x2: float, time: np.ndarray) -> np.ndarray:
    """Curve parameter t for each clamped time: bracketed Newton."""
    coeffs = _dd_coefficients(x1, x2)
    a, b, c = (float(k[0]) for k in coeffs)  # the derivative only steers Newton
    lo = np.zeros_like(time)
    hi = np.ones_like(time)
    t = time.copy()
    active = np.ones(time.shape, dtype=bool)
    for _ in range(_MAX_ITERATIONS):
        f = _residual(coeffs, t, time)
        lo = np.where(f < 0.0, t, lo)
        hi = np.where(f > 0.0, t, hi)
        d = (3.0 * a * t + 2.0 * b) * t + c
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = t - f / d
        # A converged Newton step may round onto the bracket end t itself:
        # that ends the iteration (it is no reason to bisect).
        converged = (d > 0.0) & (np.abs(newton - t) <= _T_TOLERANCE)
        use_newton = (d > 0.0) & (newton > lo) & (newton < hi)
        nxt = np.where(use_newton, newton, 0.5 * (lo + hi))
        nxt = np.where((f == 0.0) | (converged & ~use_newton), t, nxt)
        done = (f == 0.0) | converged | (hi - lo <= _T_TOLERANCE)
        t = np.where(active, nxt, t)
        active &= ~done
        if not active.any():
            break
    # x(0) = 0 and x(1) = 1 exactly: pin the end points against rounding.
    return np.where(time == 0.0, 0.0, np.where(time == 1.0, 1.0, t))


def _bezier_y(y1: float, y2: float, t: np.ndarray) -> np.ndarray:
    """y(t) in Bernstein form: gives y(0) = 0 and y(1) = 1 exactly."""
    u = 1.0 - t
    return 3.0 * u * u * t * y1 + 3.0 * u * t * t * y2 + t * t * t


def _scalar_or_array(raw, result: np.ndarray):
    return float(result) if np.ndim(raw) == 0 else result


def solve_t(x1: float, x2: float, time):
    """Curve parameter t in [0, 1] with x(t) = time, to about 1e-15.

    ``time`` may be a number (returns a float) or an array (returns an
    array of the same shape); it is clamped to [0, 1].
    """
    x1 = _check_number("solve_t", "x1", x1, unit=True)
    x2 = _check_number("solve_t", "x2", x2, unit=True)
    t = _solve_array(x1, x2, _as_times("solve_t", time))
    return _scalar_or_array(time, t)


class TimingFunction:
    """progress(time) of a CSS cubic-bezier timing curve; see ``cubic_bezier``."""

    __slots__ = ("x1", "y1", "x2", "y2")

    def __init__(self, x1: float, y1: float, x2: float, y2: float):
        self.x1, self.y1, self.x2, self.y2 = x1, y1, x2, y2

    def solve_t(self, time):
        """Curve parameter t for ``time`` (number or array)."""
        t = _solve_array(self.x1, self.x2, _as_times("TimingFunction", time))
        return _scalar_or_array(time, t)

    def __call__(self, time):
        t = _solve_array(self.x1, self.x2, _as_times("TimingFunction", time))
        return _scalar_or_array(time, _bezier_y(self.y1, self.y2, t))

    def __repr__(self) -> str:
        return f"cubic_bezier({self.x1!r}, {self.y1!r}, {self.x2!r}, {self.y2!r})"


def cubic_bezier(x1: float, y1: float, x2: float, y2: float) -> Callable:
    """The CSS timing function ``cubic-bezier(x1, y1, x2, y2)``.

    x1 and x2 must be in [0, 1] (so time is monotone along the curve); y1
    and y2 may be any finite numbers (progress then overshoots [0, 1]).
    The result maps a time (number or numpy array, clamped to [0, 1]) to
    progress.
    """
    where = "cubic_bezier"
    return TimingFunction(
        _check_number(where, "x1", x1, unit=True),
        _check_number(where, "y1", y1, unit=False),
        _check_number(where, "x2", x2, unit=True),
        _check_number(where, "y2", y2, unit=False),
    )


def named(name: str) -> Callable:
    """The timing function of a CSS keyword (``"ease"``, ``"ease-in"``, ...)."""
    if name not in NAMED:
        valid = ", ".join(NAMED)
        raise ValueError(f"named: unknown timing function {name!r}; valid names: {valid}")
    return cubic_bezier(*NAMED[name])
