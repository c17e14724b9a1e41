"""What shape a cubic Bezier takes: arch, one bend, two bends, loop, cusp.

Derivations
-----------
Write the cubic with control points P0..P3 in power form

    B(t) = a t^3 + b t^2 + c t + P0,
    a = P3 - 3 P2 + 3 P1 - P0,   b = 3 (P2 - 2 P1 + P0),   c = 3 (P1 - P0),

and let u x v = u_x v_y - u_y v_x (the 2D cross product).  Three numbers
carry all the shape information:

    A = a x b,   B = a x c,   C = b x c.

Inflections.  The signed curvature is (B' x B'') / |B'|^3, so it changes
sign where B' x B'' does.  With B' = 3a t^2 + 2b t + c and B'' = 6a t + 2b
(and u x u = 0):

    B' x B'' = 6 (a x b) t^2 + 12 (b x a) t^2 + 6 (c x a) t + 2 (c x b)
             = -2 (3A t^2 + 3B t + C).

So inflections are the simple roots of 3A t^2 + 3B t + C in (0, 1) (roots
within 1e-12 of an end count as the end and are not reported).  The roots
are found on normalised control points (translated to P0 and divided
by their largest distance from it), so the result does not depend on the
scale, and with the cancellation-free form q = -(b + sign(b) sqrt(D)) / 2,
roots q / a and c / q: when A is 0 (or tiny) the root c / q is still the
accurate linear root and q / a is simply dropped (infinite or far away).
The example (0,0), (30,100), (70,-100), (100,0) has A = 0 exactly.

Self-intersection.  B(s) = B(t) with s != t: divide B(s) - B(t) by s - t,

    a (s^2 + s t + t^2) + b (s + t) + c = 0,

and substitute sigma = s + t, pi = s t (so s^2 + s t + t^2 = sigma^2 - pi):

    a (sigma^2 - pi) + b sigma + c = 0          (two scalar equations).

Crossing with a removes the sigma^2 - pi term: A sigma + B = 0, so
sigma = -B / A.  Crossing with b instead: -A (sigma^2 - pi) + C = 0, so
pi = sigma^2 - C / A.  s and t are the roots of x^2 - sigma x + pi, real and
distinct when

    sigma^2 - 4 pi = (4 A C - 3 B^2) / A^2 > 0.

Since a and b are independent when A != 0, these two cross products are
equivalent to the vector equation.  When A = 0 and the curve is not on a
line there is no solution (A = 0 and B = 0 would force c parallel to a and
b, i.e. a straight curve).  The loop is on the curve when both roots are
in [0, 1].  Note 4AC - 3B^2 = -(discriminant of the inflection quadratic)/3:
a cubic has either a loop-pair or an inflection-pair of parameters, never
both (Stone & DeRose, "A geometric characterization of parametric cubic
curves", 1989).

Cusp.  The boundary case 4AC = 3B^2 makes s = t = sigma / 2 and the
equation above becomes 3a t^2 + 2b t + c = B'(t) = 0: a cusp.  Instead of
testing the discriminant against zero (a number whose scale has no direct
geometric meaning), ``cusp`` finds the parameter in [0, 1] where |B'| is
smallest -- the critical points of |B'|^2, i.e. the real roots of the cubic
B' . B'' = 18 |a|^2 t^3 + 18 (a.b) t^2 + (4 |b|^2 + 6 a.c) t + 2 (b.c),
the end points, and -B / (2A) -- and reports it if |B'| there is at most
``tol`` on the normalised points.  At a cusp |B'|^2 has a double zero, so
B' . B'' has a simple root there, which root finding gets to full precision.
"""

from __future__ import annotations

import math

import numpy as np

from .bezier import _as_control_points, quadratic_roots

__all__ = ["inflections", "self_intersection", "cusp", "classify_cubic", "SHAPES"]

# Parameters within this of 0 or 1 count as the end point itself: a root
# computed from rounded cross products is only that precise (e.g. P3 = P1
# puts an exact inflection at t = 1 that comes out as 1 - 1e-16).
_END_EPS = 1e-12

SHAPES = ("collinear", "cusp", "loop", "two bends", "one bend", "arch")


def _cubic_points(points, where: str) -> np.ndarray:
    """Four validated, finite control points as a float64 (4, 2) array."""
    arr = _as_control_points(points, where)
    if arr.shape[0] != 4:
        raise ValueError(f"{where}: a cubic needs exactly 4 control points, got {arr.shape[0]}")
    return arr


def _normalised(ctrl: np.ndarray) -> np.ndarray:
    """Control points moved to P0 and divided by their largest distance from it.

    All shape answers are invariant under translation and uniform scaling, so
    working on O(1) numbers keeps every tolerance relative.  Coincident points
    stay all zero.
    """
    rel = ctrl - ctrl[0]
    scale = float(np.max(np.hypot(rel[:, 0], rel[:, 1])))
    return rel / scale if scale > 0 else rel


def _power_form(q: np.ndarray):
    """Power-basis vectors a, b, c of B(t) = a t^3 + b t^2 + c t + P0."""
    a = q[3] - 3.0 * q[2] + 3.0 * q[1] - q[0]
    b = 3.0 * (q[2] - 2.0 * q[1] + q[0])
    c = 3.0 * (q[1] - q[0])
    return a, b, c


def _cross(u, v) -> float:
    return float(u[0] * v[1] - u[1] * v[0])


def _shape_numbers(q: np.ndarray):
    """(A, B, C) = (a x b, a x c, b x c) of normalised points, plus a, b, c."""
    a, b, c = _power_form(q)
    return _cross(a, b), _cross(a, c), _cross(b, c), (a, b, c)


def _sign_changes(qa: float, qb: float, qc: float) -> list[float]:
    """Where qa x^2 + qb x + qc changes sign, ascending: its distinct real
    roots, without cancellation (bezier.quadratic_roots).

    A double root (zero discriminant) is not returned: there the polynomial
    does not change sign.  A vanishing leading coefficient leaves the linear
    root.
    """
    if qb * qb - 4.0 * qa * qc <= 0.0:
        if qa == 0.0 and qb != 0.0:  # disc = qb^2 > 0 unless qb == 0; defensive
            return [-qc / qb]
        return []
    return sorted(quadratic_roots(qa, qb, qc))


def inflections(points) -> list[float]:
    """Parameters t in (0, 1), ascending, where the curvature changes sign.

    Simple roots of 3A t^2 + 3B t + C (module docstring), on normalised
    points.  A straight curve (B' x B'' identically 0) has none.
    """
    q = _normalised(_cubic_points(points, "inflections"))
    A, B, C, _ = _shape_numbers(q)
    roots = _sign_changes(3.0 * A, 3.0 * B, C)
    return [t for t in roots if _END_EPS < t < 1.0 - _END_EPS]


def self_intersection(points) -> tuple[float, float] | None:
    """(t1, t2) with 0 <= t1 < t2 <= 1 and B(t1) = B(t2), or None.

    From sigma = t1 + t2 = -B / A and (t2 - t1)^2 = (4AC - 3B^2) / A^2
    (module docstring).  A cusp (zero discriminant) is not a crossing; a
    straight curve (A = 0) is reported as None, it overlaps rather than
    crosses itself.
    """
    q = _normalised(_cubic_points(points, "self_intersection"))
    A, B, C, _ = _shape_numbers(q)
    if A == 0.0:
        return None
    sigma = -B / A
    disc = (4.0 * A * C - 3.0 * B * B) / (A * A)
    if not disc > 0.0:
        return None
    half = 0.5 * math.sqrt(disc)
    t1, t2 = 0.5 * sigma - half, 0.5 * sigma + half
    if -_END_EPS <= t1 and t2 <= 1.0 + _END_EPS:
        return (max(t1, 0.0), min(t2, 1.0))
    return None


def _speed_minimum(q: np.ndarray) -> tuple[float, float]:
    """(t, |B'(t)|) with the smallest |B'| over t in [0, 1], normalised points."""
    A, B, _, (a, b, c) = _shape_numbers(q)
    coeffs = [18.0 * (a @ a), 18.0 * (a @ b), 4.0 * (b @ b) + 6.0 * (a @ c), 2.0 * (b @ c)]
    candidates = [0.0, 1.0]
    if any(coeffs):
        # Real parts of all roots: a nearly double root may come out as a
        # complex pair; extra candidates only cost an evaluation.
        candidates += [float(r.real) for r in np.roots(coeffs)]
    if A != 0.0:
        candidates.append(-B / (2.0 * A))
    best_t, best_speed = 0.0, math.inf
    for t in candidates:
        if not math.isfinite(t):
            continue
        t = min(1.0, max(0.0, t))
        d = 3.0 * a * t * t + 2.0 * b * t + c
        speed = math.hypot(d[0], d[1])
        if speed < best_speed:
            best_t, best_speed = t, speed
    return best_t, best_speed


def cusp(points, tol: float = 1e-9) -> float | None:
    """t in [0, 1] where B'(t) = 0 (within ``tol`` relative), or None.

    ``tol`` bounds |B'(t)| on the normalised points (control points divided
    by their largest distance from P0; |B'| is then at most 6).  t = 0 or 1
    is reported when P1 = P0 or P2 = P3.  Coincident control points (a
    single point, B' = 0 everywhere) give 0.0.
    """
    _check_tol(tol, "cusp")
    q = _normalised(_cubic_points(points, "cusp"))
    t, speed = _speed_minimum(q)
    return t if speed <= tol else None


def _check_tol(tol, where: str) -> float:
    try:
        value = float(tol)
    except (TypeError, ValueError):
        raise TypeError(f"{where}: tol must be a number, got {tol!r}") from None
    if not (math.isfinite(value) and value >= 0.0):
        raise ValueError(f"{where}: tol={tol!r} must be a finite number >= 0")
    return value


def _is_collinear(ctrl: np.ndarray, tol: float) -> bool:
    """All four points within tol * diameter of the line through the farthest pair."""
    diff = ctrl[:, None, :] - ctrl[None, :, :]
    dist = np.hypot(diff[..., 0], diff[..., 1])
    i, j = np.unravel_index(int(np.argmax(dist)), dist.shape)
    diameter = float(dist[i, j])
    if diameter == 0.0:
        return True
    axis = (ctrl[j] - ctrl[i]) / diameter
    offsets = [abs(_cross(axis, p - ctrl[i])) for p in ctrl]
    return max(offsets) <= tol * diameter


def classify_cubic(points, tol: float = 1e-9) -> str:
    """The shape of a cubic Bezier, one of ``SHAPES``.

    Precedence (first that applies):

    1. "collinear": every control point lies within ``tol`` * diameter of the
       line through the two farthest apart (the curve is a segment, possibly
       doubling back; includes four coincident points).
    2. "cusp": |B'(t)| <= ``tol`` (normalised points, see ``cusp``) at some
       t strictly inside (0, 1).  B' = 0 at an end point (P1 = P0 or
       P2 = P3) is a stationary end, not a visible cusp, and is ignored.
    3. "loop": ``self_intersection`` finds 0 <= t1 < t2 <= 1.
    4. "two bends" / "one bend": two or one ``inflections`` in (0, 1).
    5. "arch": none of these; a simple arc whose curvature keeps its sign.

    A loop and inflections exclude each other (module docstring), so only
    the cusp tolerance and the collinear tolerance decide borderline cases.
    """
    tol = _check_tol(tol, "classify_cubic")
    ctrl = _cubic_points(points, "classify_cubic")
    if _is_collinear(ctrl, tol):
        return "collinear"
    t = cusp(ctrl, tol)
    if t is not None and 0.0 < t < 1.0:
        return "cusp"
    if self_intersection(ctrl) is not None:
        return "loop"
    n = len(inflections(ctrl))
    return ("arch", "one bend", "two bends")[n]
